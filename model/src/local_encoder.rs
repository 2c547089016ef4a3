//! The local encoder: each patch, centred on its centre point, is embedded by a mini-PointNet
//! (a shared per-point MLP and a max-pool), and the centre's position is added: F_loc.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Linear, LinearConfig, Relu};
use burn::tensor::{Device, Tensor};

use crate::patch_tensors::PatchTensors;

/// Configuration of the [`LocalEncoder`].
#[derive(Config, Debug)]
pub struct LocalEncoderConfig {
    /// Width of the patch tokens (D).
    pub d_model: usize,
    /// Width of the per-point hidden layer.
    #[config(default = 64)]
    pub hidden: usize,
}

/// A mini-PointNet over centred patches.
#[derive(Module, Debug)]
pub struct LocalEncoder {
    point_in: Linear,
    point_out: Linear,
    patch_out: Linear,
    centre_embedding: Linear,
    activation: Relu,
}

/// The local encoder's output.
#[derive(Clone, Debug)]
pub struct LocalFeatures {
    /// One token per patch, F_loc: `[B, g, D]`.
    pub tokens: Tensor<3>,
    /// The patch centres in the unit frame: `[B, g, 3]`.
    pub centres: Tensor<3>,
}

impl LocalEncoderConfig {
    /// Builds the encoder on `device`.
    pub fn init(&self, device: &Device) -> LocalEncoder {
        LocalEncoder {
            point_in: LinearConfig::new(3, self.hidden).init(device),
            point_out: LinearConfig::new(self.hidden, self.d_model).init(device),
            patch_out: LinearConfig::new(self.d_model, self.d_model).init(device),
            centre_embedding: LinearConfig::new(3, self.d_model).init(device),
            activation: Relu::new(),
        }
    }
}

impl LocalEncoder {
    /// Embeds the patches of `points` (`[B, N, 3]`, unit frame) into F_loc.
    pub fn forward(&self, points: Tensor<3>, patches: &PatchTensors) -> LocalFeatures {
        let [batch, count, _] = points.dims();
        let (g, k) = (patches.patch_count, patches.patch_size);
        let flat = points.reshape([batch * count, 3]);
        let centres = flat
            .clone()
            .select(0, patches.centres.clone())
            .reshape([batch, g, 3]);
        let members = flat
            .select(0, patches.neighbours.clone())
            .reshape([batch, g, k, 3]);
        let centred = members - centres.clone().unsqueeze_dim::<4>(2);
        let hidden = self.activation.forward(self.point_in.forward(centred));
        let per_point = self.point_out.forward(hidden);
        let pooled = per_point.max_dim(2).squeeze_dim::<3>(2);
        let tokens = self.patch_out.forward(self.activation.forward(pooled))
            + self.centre_embedding.forward(centres.clone());
        LocalFeatures { tokens, centres }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patches::PatchIndices;
    use burn::tensor::{Distribution, TensorData};

    fn cloud(seed: f32, count: usize) -> Vec<f32> {
        (0..count * 3)
            .map(|i| ((i as f32 + seed) * 0.731).sin())
            .collect()
    }

    #[test]
    fn tokens_have_one_row_per_patch() {
        let device = Device::flex();
        let encoder = LocalEncoderConfig::new(16).with_hidden(8).init(&device);
        let clouds = [cloud(0.0, 40), cloud(1.0, 40)];
        let patches: Vec<_> = clouds
            .iter()
            .map(|c| PatchIndices::compute(c, 5, 4))
            .collect();
        let tensors = PatchTensors::new(&patches, 40, &device);
        let points = Tensor::<3>::from_data(TensorData::new(clouds.concat(), [2, 40, 3]), &device);
        let features = encoder.forward(points, &tensors);
        assert_eq!(features.tokens.dims(), [2, 5, 16]);
        assert_eq!(features.centres.dims(), [2, 5, 3]);
    }

    #[test]
    fn patch_tokens_ignore_points_outside_the_patch() {
        let device = Device::flex();
        let encoder = LocalEncoderConfig::new(8).init(&device);
        let mut values = cloud(2.0, 30);
        let patches = PatchIndices::compute(&values, 3, 5);
        let tensors = PatchTensors::new(std::slice::from_ref(&patches), 30, &device);
        let tokens = |values: &[f32]| {
            let points =
                Tensor::<3>::from_data(TensorData::new(values.to_vec(), [1, 30, 3]), &device);
            encoder.forward(points, &tensors).tokens
        };
        let before = tokens(&values);
        let outside = (0..30)
            .find(|i| !patches.neighbours.contains(i))
            .expect("some point lies in no patch");
        let noise = Tensor::<1>::random([3], Distribution::Default, &device).into_data();
        values[3 * outside..3 * outside + 3].copy_from_slice(&noise.try_to_vec::<f32>().unwrap());
        let after = tokens(&values);
        before
            .into_data()
            .assert_approx_eq::<f32>(&after.into_data(), Default::default());
    }
}
