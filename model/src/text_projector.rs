//! The text branch of the prompts: an MLP projecting sentence embeddings to the model width.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Gelu, Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`TextProjector`].
#[derive(Config, Debug)]
pub struct TextProjectorConfig {
    /// Width of the sentence embeddings.
    pub d_text: usize,
    /// Width of the prompt features (D).
    pub d_model: usize,
}

/// A two-layer MLP from sentence embeddings to prompt features.
#[derive(Module, Debug)]
pub struct TextProjector {
    hidden: Linear,
    output: Linear,
    activation: Gelu,
}

impl TextProjectorConfig {
    /// Builds the projector on `device`.
    pub fn init(&self, device: &Device) -> TextProjector {
        TextProjector {
            hidden: LinearConfig::new(self.d_text, self.d_model).init(device),
            output: LinearConfig::new(self.d_model, self.d_model).init(device),
            activation: Gelu::new(),
        }
    }
}

impl TextProjector {
    /// Projects embeddings `[B, S, d_text]` to `[B, S, D]`.
    pub fn forward(&self, embeddings: Tensor<3>) -> Tensor<3> {
        self.output
            .forward(self.activation.forward(self.hidden.forward(embeddings)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projects_to_the_model_width() {
        let device = Device::flex();
        let projector = TextProjectorConfig::new(384, 32).init(&device);
        let out = projector.forward(Tensor::zeros([2, 23, 384], &device));
        assert_eq!(out.dims(), [2, 23, 32]);
    }
}
