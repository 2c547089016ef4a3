//! Cross-modal fusion: each slot's prompt feature queries the local patch features by
//! cross-attention (keys and values: F_loc), giving F_cm. Slots are fused independently.

use burn::config::Config;
use burn::module::Module;
use burn::nn::attention::{MhaInput, MultiHeadAttention, MultiHeadAttentionConfig};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`CrossModalFusion`].
#[derive(Config, Debug)]
pub struct CrossModalFusionConfig {
    /// Width of the features (D).
    pub d_model: usize,
    /// Attention heads.
    #[config(default = 4)]
    pub n_heads: usize,
}

/// Cross-attention from prompt features to local features, with a residual connection.
#[derive(Module, Debug)]
pub struct CrossModalFusion {
    attention: MultiHeadAttention,
}

impl CrossModalFusionConfig {
    /// Builds the fusion block on `device`.
    pub fn init(&self, device: &Device) -> CrossModalFusion {
        CrossModalFusion {
            attention: MultiHeadAttentionConfig::new(self.d_model, self.n_heads)
                .with_dropout(0.0)
                .init(device),
        }
    }
}

impl CrossModalFusion {
    /// F_cm `[B, S, D]` from prompt features `[B, S, D]` and F_loc `[B, g, D]`.
    pub fn forward(&self, prompts: Tensor<3>, local: Tensor<3>) -> Tensor<3> {
        let input = MhaInput::new(prompts.clone(), local.clone(), local);
        prompts + self.attention.forward(input).context
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    #[test]
    fn each_slot_is_fused_independently() {
        let device = Device::flex();
        let fusion = CrossModalFusionConfig::new(8).with_n_heads(2).init(&device);
        let prompts = Tensor::<3>::random([1, 3, 8], Distribution::Default, &device);
        let local = Tensor::<3>::random([1, 5, 8], Distribution::Default, &device);
        let fused = fusion.forward(prompts.clone(), local.clone());
        assert_eq!(fused.dims(), [1, 3, 8]);
        let edited = Tensor::cat(
            vec![
                prompts.slice([0..1, 0..2]),
                Tensor::zeros([1, 1, 8], &device),
            ],
            1,
        );
        let refused = fusion.forward(edited, local);
        fused
            .slice([0..1, 0..2])
            .into_data()
            .assert_approx_eq::<f32>(&refused.slice([0..1, 0..2]).into_data(), Default::default());
    }
}
