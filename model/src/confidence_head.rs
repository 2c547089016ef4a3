//! The confidence head: the logit of a slot's panel being present (sigmoid gives the
//! confidence).

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

/// Configuration of the [`ConfidenceHead`].
#[derive(Config, Debug)]
pub struct ConfidenceHeadConfig {
    /// Width of the slot features (D).
    pub d_model: usize,
}

/// A linear presence classifier per slot.
#[derive(Module, Debug)]
pub struct ConfidenceHead {
    output: Linear,
}

impl ConfidenceHeadConfig {
    /// Builds the head on `device`.
    pub fn init(&self, device: &Device) -> ConfidenceHead {
        ConfidenceHead {
            output: LinearConfig::new(self.d_model, 1).init(device),
        }
    }
}

impl ConfidenceHead {
    /// Presence logits `[B, S]` of slot features `[B, S, D]`.
    pub fn forward(&self, slots: Tensor<3>) -> Tensor<2> {
        self.output.forward(slots).squeeze_dim(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_logit_per_slot() {
        let device = Device::flex();
        let head = ConfidenceHeadConfig::new(8).init(&device);
        assert_eq!(
            head.forward(Tensor::zeros([2, 23, 8], &device)).dims(),
            [2, 23]
        );
    }
}
