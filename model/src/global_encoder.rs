//! The global encoder: transformer self-attention over the patch tokens, mean-pooled into
//! F_global while keeping the per-token features for the decoder's cross-attention.

use burn::config::Config;
use burn::module::Module;
use burn::nn::transformer::{
    TransformerEncoder, TransformerEncoderConfig, TransformerEncoderInput,
};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`GlobalEncoder`].
#[derive(Config, Debug)]
pub struct GlobalEncoderConfig {
    /// Width of the tokens (D).
    pub d_model: usize,
    /// Attention heads per layer.
    #[config(default = 4)]
    pub n_heads: usize,
    /// Transformer layers.
    #[config(default = 2)]
    pub n_layers: usize,
    /// Width of the feed-forward layers.
    #[config(default = 256)]
    pub d_ff: usize,
}

/// Self-attention over the patch tokens.
#[derive(Module, Debug)]
pub struct GlobalEncoder {
    encoder: TransformerEncoder,
}

/// The global encoder's output.
#[derive(Clone, Debug)]
pub struct GlobalFeatures {
    /// The per-token features after self-attention: `[B, g, D]`.
    pub tokens: Tensor<3>,
    /// Their mean over the tokens, F_global: `[B, D]`.
    pub pooled: Tensor<2>,
}

impl GlobalFeatures {
    /// F_global followed by the tokens, the memory the decoder attends to: `[B, g + 1, D]`.
    pub fn memory(&self) -> Tensor<3> {
        Tensor::cat(
            vec![self.pooled.clone().unsqueeze_dim(1), self.tokens.clone()],
            1,
        )
    }
}

impl GlobalEncoderConfig {
    /// Builds the encoder on `device`.
    pub fn init(&self, device: &Device) -> GlobalEncoder {
        let config =
            TransformerEncoderConfig::new(self.d_model, self.d_ff, self.n_heads, self.n_layers)
                .with_dropout(0.0)
                .with_norm_first(true);
        GlobalEncoder {
            encoder: config.init(device),
        }
    }
}

impl GlobalEncoder {
    /// Attends over the patch tokens `[B, g, D]`.
    pub fn forward(&self, tokens: Tensor<3>) -> GlobalFeatures {
        let tokens = self.encoder.forward(TransformerEncoderInput::new(tokens));
        let pooled = tokens.clone().mean_dim(1).squeeze_dim(1);
        GlobalFeatures { tokens, pooled }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    #[test]
    fn pooled_feature_is_the_token_mean() {
        let device = Device::flex();
        let encoder = GlobalEncoderConfig::new(16).with_n_layers(1).init(&device);
        let tokens = Tensor::<3>::random([2, 6, 16], Distribution::Default, &device);
        let features = encoder.forward(tokens);
        assert_eq!(features.tokens.dims(), [2, 6, 16]);
        assert_eq!(features.pooled.dims(), [2, 16]);
        assert_eq!(features.memory().dims(), [2, 7, 16]);
        let mean = features.tokens.clone().mean_dim(1).squeeze_dim::<2>(1);
        mean.into_data()
            .assert_approx_eq::<f32>(&features.pooled.into_data(), Default::default());
    }

    #[test]
    fn token_order_does_not_change_the_pooled_feature() {
        let device = Device::flex();
        let encoder = GlobalEncoderConfig::new(8).with_n_heads(2).init(&device);
        let tokens = Tensor::<3>::random([1, 4, 8], Distribution::Default, &device);
        let reversed = tokens.clone().flip([1]);
        let pooled = encoder.forward(tokens).pooled;
        let pooled_reversed = encoder.forward(reversed).pooled;
        pooled
            .into_data()
            .assert_approx_eq::<f32>(&pooled_reversed.into_data(), Default::default());
    }
}
