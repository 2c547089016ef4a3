//! The sketch branch of the prompts: a SketchRNN-style bidirectional LSTM over stroke
//! sequences of `(dx, dy, pen)` steps, whose final states give a latent code, projected to D.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{BiLstm, BiLstmConfig, Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

/// Values per stroke step: the pen offset `dx`, `dy` and the pen-lifted flag.
pub const STROKE_STEP: usize = 3;

/// Configuration of the [`SketchEncoder`].
#[derive(Config, Debug)]
pub struct SketchEncoderConfig {
    /// Width of the prompt features (D).
    pub d_model: usize,
    /// Hidden width of each LSTM direction.
    #[config(default = 64)]
    pub hidden: usize,
    /// Width of the latent code.
    #[config(default = 64)]
    pub latent: usize,
}

/// A bidirectional LSTM sketch encoder.
#[derive(Module, Debug)]
pub struct SketchEncoder {
    lstm: BiLstm,
    to_latent: Linear,
    to_model: Linear,
}

impl SketchEncoderConfig {
    /// Builds the encoder on `device`.
    pub fn init(&self, device: &Device) -> SketchEncoder {
        SketchEncoder {
            lstm: BiLstmConfig::new(STROKE_STEP, self.hidden, true)
                .with_batch_first(true)
                .init(device),
            to_latent: LinearConfig::new(2 * self.hidden, self.latent).init(device),
            to_model: LinearConfig::new(self.latent, self.d_model).init(device),
        }
    }
}

impl SketchEncoder {
    /// The latent codes of stroke sequences `[B, T, 3]`: `[B, latent]`.
    pub fn latent(&self, strokes: Tensor<3>) -> Tensor<2> {
        let [batch, _, _] = strokes.dims();
        let (_, state) = self.lstm.forward(strokes, None);
        let hidden = state
            .hidden
            .swap_dims(0, 1)
            .reshape([batch, 2 * self.lstm.d_hidden]);
        self.to_latent.forward(hidden)
    }

    /// Latent codes `[B, latent]` projected to prompt features `[B, D]`.
    pub fn project(&self, latent: Tensor<2>) -> Tensor<2> {
        self.to_model.forward(latent)
    }

    /// The prompt features of stroke sequences `[B, T, 3]`: `[B, D]`.
    pub fn forward(&self, strokes: Tensor<3>) -> Tensor<2> {
        self.project(self.latent(strokes))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    #[test]
    fn encodes_each_sequence_to_one_feature() {
        let device = Device::flex();
        let encoder = SketchEncoderConfig::new(16)
            .with_hidden(8)
            .with_latent(4)
            .init(&device);
        let strokes = Tensor::<3>::random([5, 12, 3], Distribution::Default, &device);
        assert_eq!(encoder.latent(strokes.clone()).dims(), [5, 4]);
        assert_eq!(encoder.forward(strokes).dims(), [5, 16]);
    }

    #[test]
    fn sequences_are_encoded_independently() {
        let device = Device::flex();
        let encoder = SketchEncoderConfig::new(8).with_hidden(4).init(&device);
        let strokes = Tensor::<3>::random([2, 6, 3], Distribution::Default, &device);
        let both = encoder.forward(strokes.clone());
        let first = encoder.forward(strokes.narrow(0, 0, 1));
        both.narrow(0, 0, 1)
            .into_data()
            .assert_approx_eq::<f32>(&first.into_data(), Default::default());
    }
}
