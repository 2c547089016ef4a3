//! The panel decoder: a transformer decoder whose queries are F_cm plus a learned positional
//! encoding of each slot; self-attention among the prompted slots, then cross-attention to the
//! global features.

use burn::config::Config;
use burn::module::Module;
use burn::nn::transformer::{
    TransformerDecoder, TransformerDecoderConfig, TransformerDecoderInput,
};
use burn::nn::{Embedding, EmbeddingConfig, LayerNorm, LayerNormConfig};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`PanelDecoder`].
#[derive(Config, Debug)]
pub struct PanelDecoderConfig {
    /// Width of the features (D).
    pub d_model: usize,
    /// Number of slots.
    pub slots: usize,
    /// Attention heads per layer.
    #[config(default = 4)]
    pub n_heads: usize,
    /// Decoder layers.
    #[config(default = 2)]
    pub n_layers: usize,
    /// Width of the feed-forward layers.
    #[config(default = 256)]
    pub d_ff: usize,
}

/// A transformer decoder over the slot queries.
#[derive(Module, Debug)]
pub struct PanelDecoder {
    slot_encoding: Embedding,
    decoder: TransformerDecoder,
    norm: LayerNorm,
}

impl PanelDecoderConfig {
    /// Builds the decoder on `device`.
    pub fn init(&self, device: &Device) -> PanelDecoder {
        let decoder =
            TransformerDecoderConfig::new(self.d_model, self.d_ff, self.n_heads, self.n_layers)
                .with_dropout(0.0)
                .with_norm_first(true);
        PanelDecoder {
            slot_encoding: EmbeddingConfig::new(self.slots, self.d_model).init(device),
            decoder: decoder.init(device),
            norm: LayerNormConfig::new(self.d_model).init(device),
        }
    }
}

impl PanelDecoder {
    /// The slot features `[B, S, D]` from F_cm `[B, S, D]`, the instruction mask `[B, S]` (only
    /// active slots are attended to by the other slots) and the global memory `[B, M, D]`.
    pub fn forward(&self, fused: Tensor<3>, active: Tensor<2>, memory: Tensor<3>) -> Tensor<3> {
        let queries = fused + self.slot_encoding.weight.val().unsqueeze_dim::<3>(0);
        let inactive = active.lower_elem(0.5);
        let input = TransformerDecoderInput::new(queries, memory).target_mask_pad(inactive);
        self.norm.forward(self.decoder.forward(input))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::{Distribution, TensorData};

    #[test]
    fn inactive_slots_do_not_influence_active_ones() {
        let device = Device::flex();
        let decoder = PanelDecoderConfig::new(8, 3).with_n_heads(2).init(&device);
        let memory = Tensor::<3>::random([1, 4, 8], Distribution::Default, &device);
        let active = Tensor::<2>::from_data(TensorData::new(vec![1.0, 1.0, 0.0], [1, 3]), &device);
        let fused = Tensor::<3>::random([1, 3, 8], Distribution::Default, &device);
        let out = decoder.forward(fused.clone(), active.clone(), memory.clone());
        assert_eq!(out.dims(), [1, 3, 8]);
        let edited = Tensor::cat(
            vec![fused.slice([0..1, 0..2]), Tensor::ones([1, 1, 8], &device)],
            1,
        );
        let again = decoder.forward(edited, active, memory);
        out.slice([0..1, 0..2])
            .into_data()
            .assert_approx_eq::<f32>(&again.slice([0..1, 0..2]).into_data(), Default::default());
    }

    #[test]
    fn slots_with_equal_queries_differ_by_position() {
        let device = Device::flex();
        let decoder = PanelDecoderConfig::new(8, 2).with_n_heads(2).init(&device);
        let memory = Tensor::<3>::random([1, 4, 8], Distribution::Default, &device);
        let out = decoder.forward(
            Tensor::zeros([1, 2, 8], &device),
            Tensor::ones([1, 2], &device),
            memory,
        );
        let difference = (out.clone().slice([0..1, 0..1]) - out.slice([0..1, 1..2]))
            .abs()
            .sum()
            .into_scalar::<f32>();
        assert!(difference > 1e-3);
    }
}
