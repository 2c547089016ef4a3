//! The prompts of the 23 slots: each active slot gets a text or a sketch prompt feature, each
//! inactive slot a zero vector. That instruction mask is how a user adds and removes panels.

use burn::config::Config;
use burn::module::Module;
use burn::tensor::{Device, Tensor};

use crate::sketch_encoder::{SketchEncoder, SketchEncoderConfig};
use crate::text_projector::{TextProjector, TextProjectorConfig};

/// The prompts of a batch as device tensors.
#[derive(Clone, Debug)]
pub struct PromptBatch {
    /// The instruction mask: 1 for a slot the user asks for, 0 otherwise, `[B, S]`.
    pub active: Tensor<2>,
    /// 1 where the slot's prompt is its sketch, 0 where it is its text, `[B, S]`.
    pub use_sketch: Tensor<2>,
    /// The text embedding of every slot, `[B, S, d_text]`.
    pub text: Tensor<3>,
    /// The stroke sequence of every slot, `[B, S, T, 3]`; `None` when no slot uses a sketch.
    pub sketches: Option<Tensor<4>>,
}

/// Configuration of the [`PromptEncoder`].
#[derive(Config, Debug)]
pub struct PromptEncoderConfig {
    /// Width of the sentence embeddings.
    pub d_text: usize,
    /// Width of the prompt features (D).
    pub d_model: usize,
    /// Hidden width of each sketch LSTM direction.
    #[config(default = 64)]
    pub sketch_hidden: usize,
    /// Width of the sketch latent code.
    #[config(default = 64)]
    pub sketch_latent: usize,
}

/// Text and sketch prompt branches under the instruction mask.
#[derive(Module, Debug)]
pub struct PromptEncoder {
    text: TextProjector,
    sketch: SketchEncoder,
}

impl PromptEncoderConfig {
    /// Builds the prompt encoder on `device`.
    pub fn init(&self, device: &Device) -> PromptEncoder {
        PromptEncoder {
            text: TextProjectorConfig::new(self.d_text, self.d_model).init(device),
            sketch: SketchEncoderConfig::new(self.d_model)
                .with_hidden(self.sketch_hidden)
                .with_latent(self.sketch_latent)
                .init(device),
        }
    }
}

impl PromptEncoder {
    /// The prompt features `[B, S, D]`, zero for inactive slots.
    pub fn forward(&self, prompts: &PromptBatch) -> Tensor<3> {
        let text = self.text.forward(prompts.text.clone());
        let chosen = match &prompts.sketches {
            Some(sketches) => {
                let [batch, slots, steps, step] = sketches.dims();
                let flat = sketches.clone().reshape([batch * slots, steps, step]);
                let sketch = self
                    .sketch
                    .forward(flat)
                    .reshape([batch, slots, text.dims()[2]]);
                let weight = prompts.use_sketch.clone().unsqueeze_dim::<3>(2);
                text * (weight.clone().neg() + 1.0) + sketch * weight
            }
            None => text,
        };
        chosen * prompts.active.clone().unsqueeze_dim::<3>(2)
    }

    /// The sketch encoder, for computing latent codes of training sketches.
    pub fn sketch_encoder(&self) -> &SketchEncoder {
        &self.sketch
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::{Distribution, TensorData};

    fn prompts(device: &Device, active: Vec<f32>, sketch_scale: f32) -> PromptBatch {
        let slots = active.len();
        PromptBatch {
            active: Tensor::from_data(TensorData::new(active, [1, slots]), device),
            use_sketch: Tensor::from_data(
                TensorData::new((0..slots).map(|s| (s % 2) as f32).collect(), [1, slots]),
                device,
            ),
            text: Tensor::ones([1, slots, 6], device),
            sketches: Some(Tensor::ones([1, slots, 5, 3], device) * sketch_scale),
        }
    }

    #[test]
    fn inactive_slots_get_zero_prompts() {
        let device = Device::flex();
        let encoder = PromptEncoderConfig::new(6, 8)
            .with_sketch_hidden(4)
            .init(&device);
        let features = encoder.forward(&prompts(&device, vec![1.0, 0.0, 1.0, 0.0], 0.5));
        assert_eq!(features.dims(), [1, 4, 8]);
        let norms = features
            .abs()
            .sum_dim(2)
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        assert!(norms[0] > 0.0 && norms[2] > 0.0);
        assert_eq!((norms[1], norms[3]), (0.0, 0.0));
    }

    #[test]
    fn a_slot_prompt_does_not_leak_into_other_slots() {
        let device = Device::flex();
        let encoder = PromptEncoderConfig::new(6, 8)
            .with_sketch_hidden(4)
            .init(&device);
        let base = prompts(&device, vec![1.0, 1.0, 1.0], 0.5);
        let mut edited = base.clone();
        let noise = Tensor::<3>::random([1, 1, 6], Distribution::Default, &device);
        edited.text = Tensor::cat(vec![base.text.clone().slice([0..1, 0..2]), noise], 1);
        let before = encoder.forward(&base).slice([0..1, 0..2]);
        let after = encoder.forward(&edited).slice([0..1, 0..2]);
        before
            .into_data()
            .assert_approx_eq::<f32>(&after.into_data(), Default::default());
    }

    #[test]
    fn text_only_batches_need_no_sketches() {
        let device = Device::flex();
        let encoder = PromptEncoderConfig::new(6, 8).init(&device);
        let mut batch = prompts(&device, vec![1.0, 1.0], 0.0);
        batch.sketches = None;
        assert_eq!(encoder.forward(&batch).dims(), [1, 2, 8]);
    }
}
