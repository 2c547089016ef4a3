//! The placement head: each panel's 3D rotation (a unit quaternion, `[x, y, z, w]`) and
//! translation (in the unit frame of the normalized scan).

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Gelu, Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`PlacementHead`].
#[derive(Config, Debug)]
pub struct PlacementHeadConfig {
    /// Width of the slot features (D).
    pub d_model: usize,
}

/// An MLP from slot features to a rotation and a translation.
#[derive(Module, Debug)]
pub struct PlacementHead {
    hidden: Linear,
    output: Linear,
    activation: Gelu,
}

/// Predicted panel placements.
#[derive(Clone, Debug)]
pub struct Placement {
    /// Unit quaternions `[x, y, z, w]`, `[B, S, 4]`.
    pub rotation: Tensor<3>,
    /// Translations in the unit frame, `[B, S, 3]`.
    pub translation: Tensor<3>,
}

impl PlacementHeadConfig {
    /// Builds the head on `device`.
    pub fn init(&self, device: &Device) -> PlacementHead {
        PlacementHead {
            hidden: LinearConfig::new(self.d_model, self.d_model).init(device),
            output: LinearConfig::new(self.d_model, 7).init(device),
            activation: Gelu::new(),
        }
    }
}

impl PlacementHead {
    /// The placements of slot features `[B, S, D]`.
    pub fn forward(&self, slots: Tensor<3>) -> Placement {
        let [batch, count, _] = slots.dims();
        let out = self
            .output
            .forward(self.activation.forward(self.hidden.forward(slots)));
        let raw = out.clone().slice([0..batch, 0..count, 0..4]);
        let length = (raw.clone().powi_scalar(2).sum_dim(2) + 1e-12).sqrt();
        Placement {
            rotation: raw / length,
            translation: out.slice([0..batch, 0..count, 4..7]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    #[test]
    fn rotations_are_unit_quaternions() {
        let device = Device::flex();
        let head = PlacementHeadConfig::new(8).init(&device);
        let placement = head.forward(Tensor::random([2, 5, 8], Distribution::Default, &device));
        assert_eq!(placement.translation.dims(), [2, 5, 3]);
        let norms = placement.rotation.powi_scalar(2).sum_dim(2).into_data();
        for norm in norms.try_to_vec::<f32>().unwrap() {
            assert!((norm - 1.0).abs() < 1e-4);
        }
    }
}
