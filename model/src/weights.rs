//! Saving and loading the network's weights in burn's burnpack format, in memory (the web app
//! fetches the bytes; the CLI reads and writes files). Weights may be stored in f16 to halve
//! their size; they are always loaded back as f32, the precision every device computes in.

use std::fmt;

use burn::store::{BurnpackStore, FloatCastAdapter, ModuleSnapshot};
use burn::tensor::{Bytes, DType};

use crate::network::PersonalTailor;

/// The float precision weights are stored in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WeightPrecision {
    /// 32-bit floats: bit-exact round trips.
    Full,
    /// 16-bit floats: half the size, about three significant digits.
    Half,
}

/// Why weights could not be saved or loaded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WeightsError(pub String);

impl fmt::Display for WeightsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "weights: {}", self.0)
    }
}

impl std::error::Error for WeightsError {}

/// The burnpack bytes of `model`'s weights in `precision`.
pub fn weights_to_bytes(
    model: &PersonalTailor,
    precision: WeightPrecision,
) -> Result<Vec<u8>, WeightsError> {
    let mut store = BurnpackStore::from_bytes(None);
    if precision == WeightPrecision::Half {
        store = store.with_to_adapter(FloatCastAdapter::to(DType::F16));
    }
    model
        .save_into(&mut store)
        .map_err(|e| WeightsError(e.to_string()))?;
    let bytes = store.get_bytes().map_err(|e| WeightsError(e.to_string()))?;
    Ok(bytes.to_vec())
}

/// `model` with its weights replaced by those in the burnpack `bytes` (f32 or f16). Every
/// parameter of the architecture must be in the file with the right shape.
pub fn load_weights(
    mut model: PersonalTailor,
    bytes: &[u8],
) -> Result<PersonalTailor, WeightsError> {
    let mut store = BurnpackStore::from_bytes(Some(Bytes::from_bytes_vec(bytes.to_vec())))
        .with_from_adapter(FloatCastAdapter::to(DType::F32));
    let result = model
        .load_from(&mut store)
        .map_err(|e| WeightsError(e.to_string()))?;
    if !result.errors.is_empty() {
        return Err(WeightsError(format!("{:?}", result.errors)));
    }
    Ok(model)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::PersonalTailorConfig;
    use burn::module::Module;
    use burn::tensor::{Device, Distribution, Tensor, Tolerance};

    fn output(model: &PersonalTailor, device: &Device) -> Tensor<3> {
        device.seed(9);
        let input = Tensor::random([1, 23, 32], Distribution::Default, device);
        let memory = Tensor::random([1, 5, 32], Distribution::Default, device);
        let scene = crate::network::SceneEncoding {
            local: memory.clone(),
            memory,
        };
        model
            .decode(&scene, input, Tensor::ones([1, 23], device))
            .placement
            .rotation
    }

    #[test]
    fn saved_weights_load_back_into_the_architecture() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let trained = config.init(&device);
        let bytes = weights_to_bytes(&trained, WeightPrecision::Full).unwrap();
        let loaded = load_weights(config.init(&device), &bytes).unwrap();
        assert_eq!(loaded.num_params(), trained.num_params());
        output(&trained, &device)
            .into_data()
            .assert_eq(&output(&loaded, &device).into_data(), true);
    }

    #[test]
    fn half_precision_weights_are_smaller_and_close() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let trained = config.init(&device);
        let full = weights_to_bytes(&trained, WeightPrecision::Full).unwrap();
        let half = weights_to_bytes(&trained, WeightPrecision::Half).unwrap();
        assert!(
            half.len() * 10 < full.len() * 6,
            "{} vs {}",
            half.len(),
            full.len()
        );
        let loaded = load_weights(config.init(&device), &half).unwrap();
        let expected = output(&trained, &device).into_data();
        let got = output(&loaded, &device).into_data();
        got.assert_approx_eq::<f32>(&expected, Tolerance::absolute(2e-2));
    }

    #[test]
    fn weights_of_another_architecture_are_refused() {
        let device = Device::flex();
        let small = PersonalTailorConfig::tiny().with_d_model(16).init(&device);
        let bytes = weights_to_bytes(&small, WeightPrecision::Full).unwrap();
        assert!(load_weights(PersonalTailorConfig::tiny().init(&device), &bytes).is_err());
    }
}
