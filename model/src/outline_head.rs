//! The outline head: a learned alternative to vectorizing the mask. Each slot's panel is a loop
//! of up to `max_edges` edges, each an edge vector `(dx, dy)` and a curvature control point
//! `(u, v)` relative to the edge (Korosteleva's format), with a logit of the edge existing.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Gelu, Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

/// Values per predicted edge: `dx`, `dy`, `u`, `v`.
pub const EDGE_VALUES: usize = 4;

/// Configuration of the [`OutlineHead`].
#[derive(Config, Debug)]
pub struct OutlineHeadConfig {
    /// Width of the slot features (D).
    pub d_model: usize,
    /// Edges per panel loop (padded).
    #[config(default = 14)]
    pub max_edges: usize,
}

/// An MLP from slot features to padded edge loops.
#[derive(Module, Debug)]
pub struct OutlineHead {
    hidden: Linear,
    output: Linear,
    activation: Gelu,
    max_edges: usize,
}

/// Predicted panel outlines.
#[derive(Clone, Debug)]
pub struct Outline {
    /// Edges `[B, S, E, 4]`: edge vector and curvature, in the unit frame's scale.
    pub edges: Tensor<4>,
    /// Logits of each edge existing, `[B, S, E]`; a loop's edges are its first existing ones.
    pub edge_logits: Tensor<3>,
}

impl OutlineHeadConfig {
    /// Builds the head on `device`.
    pub fn init(&self, device: &Device) -> OutlineHead {
        OutlineHead {
            hidden: LinearConfig::new(self.d_model, 2 * self.d_model).init(device),
            output: LinearConfig::new(2 * self.d_model, self.max_edges * (EDGE_VALUES + 1))
                .init(device),
            activation: Gelu::new(),
            max_edges: self.max_edges,
        }
    }
}

impl OutlineHead {
    /// The outlines of slot features `[B, S, D]`.
    pub fn forward(&self, slots: Tensor<3>) -> Outline {
        let [batch, count, _] = slots.dims();
        let out = self
            .output
            .forward(self.activation.forward(self.hidden.forward(slots)))
            .reshape([batch, count, self.max_edges, EDGE_VALUES + 1]);
        let edges = out
            .clone()
            .slice([0..batch, 0..count, 0..self.max_edges, 0..EDGE_VALUES]);
        let edge_logits = out
            .slice([
                0..batch,
                0..count,
                0..self.max_edges,
                EDGE_VALUES..EDGE_VALUES + 1,
            ])
            .squeeze_dim(3);
        Outline { edges, edge_logits }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outlines_are_padded_edge_loops() {
        let device = Device::flex();
        let head = OutlineHeadConfig::new(8).with_max_edges(6).init(&device);
        let outline = head.forward(Tensor::zeros([2, 3, 8], &device));
        assert_eq!(outline.edges.dims(), [2, 3, 6, 4]);
        assert_eq!(outline.edge_logits.dims(), [2, 3, 6]);
    }
}
