//! The mask head: a linear layer to a small feature map, then transposed convolutions doubling
//! it up to the panel mask frame: `outputs` channels of `mask_size` × `mask_size` logits per
//! slot (the pattern crate's masks have two: fill, then corners).

use burn::config::Config;
use burn::module::Module;
use burn::nn::conv::{ConvTranspose2d, ConvTranspose2dConfig};
use burn::nn::{Linear, LinearConfig, Relu};
use burn::tensor::{Device, Tensor};

/// Side of the feature map the up-convolutions start from.
const SEED_SIDE: usize = 8;

/// Configuration of the [`MaskHead`].
#[derive(Config, Debug)]
pub struct MaskHeadConfig {
    /// Width of the slot features (D).
    pub d_model: usize,
    /// Side of the square mask frame; `8 × 2^n` with `n ≥ 1` (the pattern crate's canonical
    /// frame, `pattern::mask::MASK_SIZE`, is 128).
    #[config(default = 128)]
    pub mask_size: usize,
    /// Channels of the mask (`pattern::mask::MASK_CHANNELS`: fill, then corners).
    #[config(default = 2)]
    pub outputs: usize,
    /// Channels of the seed feature map; each up-convolution halves them (down to 8).
    #[config(default = 32)]
    pub channels: usize,
}

/// Up-convolutions from slot features to mask logits.
#[derive(Module, Debug)]
pub struct MaskHead {
    seed: Linear,
    upsampling: Vec<ConvTranspose2d>,
    activation: Relu,
    channels: usize,
}

impl MaskHeadConfig {
    /// Builds the head on `device`; panics unless `mask_size` is `8 × 2^n` with `n ≥ 1`.
    pub fn init(&self, device: &Device) -> MaskHead {
        let doublings = (self.mask_size / SEED_SIDE).trailing_zeros() as usize;
        assert!(
            self.mask_size >= 2 * SEED_SIDE && SEED_SIDE << doublings == self.mask_size,
            "mask size {} is not 8 × 2^n with n ≥ 1",
            self.mask_size
        );
        let mut upsampling = Vec::with_capacity(doublings);
        let mut width = self.channels;
        for step in 0..doublings {
            let next = if step + 1 == doublings {
                self.outputs
            } else {
                (width / 2).max(8)
            };
            upsampling.push(
                ConvTranspose2dConfig::new([width, next], [4, 4])
                    .with_stride([2, 2])
                    .with_padding([1, 1])
                    .init(device),
            );
            width = next;
        }
        MaskHead {
            seed: LinearConfig::new(self.d_model, self.channels * SEED_SIDE * SEED_SIDE)
                .init(device),
            upsampling,
            activation: Relu::new(),
            channels: self.channels,
        }
    }
}

impl MaskHead {
    /// Mask logits `[B, S, C, H, W]` of slot features `[B, S, D]`.
    pub fn forward(&self, slots: Tensor<3>) -> Tensor<5> {
        let [batch, count, d_model] = slots.dims();
        let map = self.forward_rows(slots.reshape([batch * count, d_model]));
        let [_, channels, height, width] = map.dims();
        map.reshape([batch, count, channels, height, width])
    }

    /// Mask logits `[P, C, H, W]` of individual slot features `[P, D]` (training decodes only
    /// the masks of present panels).
    pub fn forward_rows(&self, rows: Tensor<2>) -> Tensor<4> {
        let [count, _] = rows.dims();
        let mut map = self
            .seed
            .forward(rows)
            .reshape([count, self.channels, SEED_SIDE, SEED_SIDE]);
        for conv in &self.upsampling {
            map = conv.forward(self.activation.forward(map));
        }
        map
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_have_the_configured_size() {
        let device = Device::flex();
        for size in [16, 64] {
            let head = MaskHeadConfig::new(8)
                .with_mask_size(size)
                .with_channels(16)
                .init(&device);
            let masks = head.forward(Tensor::zeros([2, 3, 8], &device));
            assert_eq!(masks.dims(), [2, 3, 2, size, size]);
        }
    }

    #[test]
    #[should_panic(expected = "is not 8")]
    fn odd_mask_sizes_are_refused() {
        MaskHeadConfig::new(8)
            .with_mask_size(48)
            .init(&Device::flex());
    }
}
