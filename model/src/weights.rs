//! Saving and loading the network's weights in burn's burnpack format, in memory (the web app
//! fetches the bytes; the CLI reads and writes files). Weights may be stored in f16 to halve
//! their size, or with the weight matrices in 8 bits to quarter it; they are always loaded back
//! as f32, the precision every device computes in.
//!
//! The 8-bit form is a plain burnpack that burn itself reads: a matrix `W` of shape `[rows,
//! columns]` (a linear layer's `[inputs, outputs]`) is stored as an `I8` tensor under its own
//! name, `round(W[r][c] / scale[c])`, and its column scales (one per output, `max |W[.][c]| /
//! 127`) as an `F32` tensor named `<name>.int8_scale`. Every other tensor (biases, norms,
//! convolution kernels) and matrices too small to gain are stored in f16.

use std::fmt;

use burn::store::burn_pack::{Reader, Tensor as PackTensor, Writer};
use burn::store::{BurnpackStore, FloatCastAdapter, ModuleSnapshot};
use burn::tensor::{Bytes, DType, TensorData};

use crate::network::PersonalTailor;

/// The float precision weights are stored in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WeightPrecision {
    /// 32-bit floats: bit-exact round trips.
    Full,
    /// 16-bit floats: half the size, about three significant digits.
    Half,
    /// Weight matrices in 8-bit integers with one scale per output column, the rest in f16:
    /// about a quarter of the size.
    Int8,
}

/// The name suffix of a quantized matrix's column scales.
const SCALE_SUFFIX: &str = ".int8_scale";

/// Matrices with fewer values than this stay in f16: their scales would eat the saving.
const MIN_QUANTIZED_VALUES: usize = 1024;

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
    if precision == WeightPrecision::Int8 {
        return int8_weights_to_bytes(model);
    }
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

/// The burnpack bytes of `model` with its matrices in 8 bits (see the module's doc).
fn int8_weights_to_bytes(model: &PersonalTailor) -> Result<Vec<u8>, WeightsError> {
    let mut stored = Vec::new();
    for tensor in model.collect(None, None, false) {
        let (name, dtype, shape, param_id, bytes) = tensor.into_parts().map_err(weights_error)?;
        let data = TensorData::from_bytes(bytes, shape.clone(), dtype).convert_dtype(DType::F32);
        let values: Vec<f32> = data.try_to_vec().map_err(weights_error)?;
        if shape.num_dims() == 2 && values.len() >= MIN_QUANTIZED_VALUES {
            let columns = shape[1];
            let (codes, scales) = quantize_columns(&values, columns);
            let codes = codes.iter().map(|&c| c as u8).collect();
            stored.push(PackTensor::new(
                format!("{name}{SCALE_SUFFIX}"),
                DType::F32,
                [columns],
                None,
                TensorData::new(scales, [columns]).into_bytes(),
            ));
            stored.push(PackTensor::new(
                name,
                DType::I8,
                shape,
                param_id,
                Bytes::from_bytes_vec(codes),
            ));
        } else {
            let half = TensorData::new(values, shape.clone()).convert_dtype(DType::F16);
            stored.push(PackTensor::new(
                name,
                DType::F16,
                shape,
                param_id,
                half.into_bytes(),
            ));
        }
    }
    let bytes = Writer::new(stored).into_bytes().map_err(weights_error)?;
    Ok(bytes.to_vec())
}

/// A row-major `[rows, columns]` matrix as 8-bit codes and one scale per column, such that
/// `value ≈ code * scale`.
fn quantize_columns(values: &[f32], columns: usize) -> (Vec<i8>, Vec<f32>) {
    let mut scales = vec![0.0f32; columns];
    for row in values.chunks(columns) {
        for (scale, value) in scales.iter_mut().zip(row) {
            *scale = scale.max(value.abs());
        }
    }
    for scale in &mut scales {
        *scale = if *scale > 0.0 { *scale / 127.0 } else { 1.0 };
    }
    let codes = values
        .chunks(columns)
        .flat_map(|row| {
            row.iter()
                .zip(&scales)
                .map(|(value, scale)| (value / scale).round().clamp(-127.0, 127.0) as i8)
        })
        .collect();
    (codes, scales)
}

/// `model` with its weights replaced by those in the burnpack `bytes` (f32, f16 or with 8-bit
/// matrices). Every parameter of the architecture must be in the file with the right shape.
pub fn load_weights(model: PersonalTailor, bytes: &[u8]) -> Result<PersonalTailor, WeightsError> {
    let tensors = Reader::from_bytes(Bytes::from_bytes_vec(bytes.to_vec()))
        .and_then(Reader::into_tensors)
        .map_err(weights_error)?;
    if tensors.iter().any(|t| t.dtype == DType::I8) {
        load_int8_weights(model, tensors)
    } else {
        load_float_weights(model, bytes)
    }
}

/// `model` with the f32 or f16 weights of burnpack `bytes`.
fn load_float_weights(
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

/// `model` with the weights of `tensors`, read from a burnpack with 8-bit matrices: each
/// matrix is restored from its codes and column scales, every tensor is cast to f32.
fn load_int8_weights(
    mut model: PersonalTailor,
    tensors: Vec<PackTensor>,
) -> Result<PersonalTailor, WeightsError> {
    let mut scales = std::collections::HashMap::new();
    let mut others = Vec::new();
    for tensor in tensors {
        match tensor.name.strip_suffix(SCALE_SUFFIX) {
            Some(matrix) => {
                let matrix = matrix.to_string();
                let (_, dtype, shape, _, bytes) = tensor.into_parts().map_err(weights_error)?;
                let data = TensorData::from_bytes(bytes, shape, dtype);
                scales.insert(matrix, data.try_to_vec::<f32>().map_err(weights_error)?);
            }
            None => others.push(tensor),
        }
    }
    let mut restored = Vec::with_capacity(others.len());
    for tensor in others {
        let (name, dtype, shape, param_id, bytes) = tensor.into_parts().map_err(weights_error)?;
        let values: Vec<f32> = if dtype == DType::I8 {
            let column_scales = scales
                .get(&name)
                .ok_or_else(|| WeightsError(format!("{name} is 8-bit but has no scales")))?;
            if shape.num_dims() != 2 || shape[1] != column_scales.len() {
                return Err(WeightsError(format!(
                    "{name}: {} scales for shape {shape:?}",
                    column_scales.len()
                )));
            }
            bytes
                .iter()
                .zip(column_scales.iter().cycle())
                .map(|(&code, scale)| code as i8 as f32 * scale)
                .collect()
        } else {
            let data = TensorData::from_bytes(bytes, shape.clone(), dtype);
            data.convert_dtype(DType::F32)
                .try_to_vec()
                .map_err(weights_error)?
        };
        let data = TensorData::new(values, shape.clone());
        restored.push(PackTensor::new(
            name,
            DType::F32,
            shape,
            param_id,
            data.into_bytes(),
        ));
    }
    let result = model.apply(restored, None, None, false);
    if !result.errors.is_empty() || !result.missing.is_empty() {
        return Err(WeightsError(format!(
            "{:?}; missing {:?}",
            result.errors, result.missing
        )));
    }
    Ok(model)
}

/// A burnpack or tensor data error as a [`WeightsError`].
fn weights_error(error: impl fmt::Debug) -> WeightsError {
    WeightsError(format!("{error:?}"))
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
    fn int8_weights_are_a_third_of_half_and_close() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let trained = config.init(&device);
        let half = weights_to_bytes(&trained, WeightPrecision::Half).unwrap();
        let int8 = weights_to_bytes(&trained, WeightPrecision::Int8).unwrap();
        assert!(
            int8.len() * 10 < half.len() * 7,
            "{} vs {}",
            int8.len(),
            half.len()
        );
        let loaded = load_weights(config.init(&device), &int8).unwrap();
        let expected = output(&trained, &device).into_data();
        let got = output(&loaded, &device).into_data();
        got.assert_approx_eq::<f32>(&expected, Tolerance::absolute(5e-2));
    }

    #[test]
    fn a_column_is_restored_within_half_a_step_of_its_scale() {
        let values = [0.5, -2.0, 0.1, 1.0, 0.25, -0.003];
        let (codes, scales) = quantize_columns(&values, 3);
        assert_eq!(scales, [1.0 / 127.0, 2.0 / 127.0, 0.1 / 127.0]);
        for (i, (&code, value)) in codes.iter().zip(values).enumerate() {
            let restored = code as f32 * scales[i % 3];
            assert!(
                (restored - value).abs() <= scales[i % 3] / 2.0 + 1e-7,
                "{i}: {restored}"
            );
        }
    }

    #[test]
    fn int8_weights_of_another_architecture_are_refused() {
        let device = Device::flex();
        let small = PersonalTailorConfig::tiny().with_d_model(16).init(&device);
        let bytes = weights_to_bytes(&small, WeightPrecision::Int8).unwrap();
        assert!(load_weights(PersonalTailorConfig::tiny().init(&device), &bytes).is_err());
    }

    #[test]
    fn weights_of_another_architecture_are_refused() {
        let device = Device::flex();
        let small = PersonalTailorConfig::tiny().with_d_model(16).init(&device);
        let bytes = weights_to_bytes(&small, WeightPrecision::Full).unwrap();
        assert!(load_weights(PersonalTailorConfig::tiny().init(&device), &bytes).is_err());
    }
}
