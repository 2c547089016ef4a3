//! StitchGraph: a message-passing network over the edges of the predicted panels. Each edge is
//! a node (edge vector, curvature, its panel's placement, slot and position in the loop); rounds
//! of messages from the edge's panel and from the whole garment refine the nodes, and a
//! symmetric bilinear score gives the stitch logit of every edge pair.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{Embedding, EmbeddingConfig, Gelu, Linear, LinearConfig};
use burn::tensor::{Device, Tensor};

use crate::outline_head::EDGE_VALUES;

/// Values per node: the edge's 4 values, the panel's quaternion and translation.
const NODE_INPUT: usize = EDGE_VALUES + 4 + 3;

/// Configuration of the [`StitchGraph`].
#[derive(Config, Debug)]
pub struct StitchGraphConfig {
    /// Number of slots.
    pub slots: usize,
    /// Edges per panel loop (padded).
    pub max_edges: usize,
    /// Width of the node features.
    #[config(default = 64)]
    pub hidden: usize,
    /// Message-passing rounds.
    #[config(default = 2)]
    pub rounds: usize,
}

/// One round of message passing: node, panel and garment features to a node update.
#[derive(Module, Debug)]
pub struct MessageRound {
    combine: Linear,
    update: Linear,
    activation: Gelu,
}

/// The stitch graph network.
#[derive(Module, Debug)]
pub struct StitchGraph {
    node_input: Linear,
    slot_encoding: Embedding,
    position_encoding: Embedding,
    rounds: Vec<MessageRound>,
    query: Linear,
    key: Linear,
    node_bias: Linear,
    hidden: usize,
}

/// The edges of a batch of panels, the graph's input.
#[derive(Clone, Debug)]
pub struct PanelEdges {
    /// Edge vectors and curvatures `[B, S, E, 4]`.
    pub edges: Tensor<4>,
    /// 1 for an existing edge of a present panel, 0 for padding, `[B, S, E]`.
    pub edge_mask: Tensor<3>,
    /// Panel rotations (unit quaternions) `[B, S, 4]`.
    pub rotation: Tensor<3>,
    /// Panel translations `[B, S, 3]`.
    pub translation: Tensor<3>,
}

impl StitchGraphConfig {
    /// Builds the network on `device`.
    pub fn init(&self, device: &Device) -> StitchGraph {
        let rounds = (0..self.rounds)
            .map(|_| MessageRound {
                combine: LinearConfig::new(3 * self.hidden, self.hidden).init(device),
                update: LinearConfig::new(self.hidden, self.hidden).init(device),
                activation: Gelu::new(),
            })
            .collect();
        StitchGraph {
            node_input: LinearConfig::new(NODE_INPUT, self.hidden).init(device),
            slot_encoding: EmbeddingConfig::new(self.slots, self.hidden).init(device),
            position_encoding: EmbeddingConfig::new(self.max_edges, self.hidden).init(device),
            rounds,
            query: LinearConfig::new(self.hidden, self.hidden).init(device),
            key: LinearConfig::new(self.hidden, self.hidden).init(device),
            node_bias: LinearConfig::new(self.hidden, 1).init(device),
            hidden: self.hidden,
        }
    }
}

/// The mean of `nodes` `[B, S, E, H]` over the edges where `mask` `[B, S, E, 1]` is 1, taken
/// over the panel (`[B, S, 1, H]`) or, with `whole_garment`, over all panels (`[B, 1, 1, H]`).
fn masked_mean(nodes: Tensor<4>, mask: Tensor<4>, whole_garment: bool) -> Tensor<4> {
    let (sum, count) = (nodes * mask.clone(), mask);
    if whole_garment {
        sum.sum_dim(2).sum_dim(1) / count.sum_dim(2).sum_dim(1).clamp_min(1.0)
    } else {
        sum.sum_dim(2) / count.sum_dim(2).clamp_min(1.0)
    }
}

impl MessageRound {
    /// Nodes `[B, S, E, H]` updated by messages from their panel and the garment.
    pub fn forward(&self, nodes: Tensor<4>, mask: Tensor<4>) -> Tensor<4> {
        let shape = nodes.dims();
        let panel = masked_mean(nodes.clone(), mask.clone(), false).expand(shape);
        let garment = masked_mean(nodes.clone(), mask, true).expand(shape);
        let message = self.activation.forward(
            self.combine
                .forward(Tensor::cat(vec![nodes.clone(), panel, garment], 3)),
        );
        nodes + self.update.forward(message)
    }
}

impl StitchGraph {
    /// Stitch logits `[B, S·E, S·E]` between every pair of edges (symmetric; pairs involving a
    /// padding edge are meaningless and are masked by the loss and the assignment).
    pub fn forward(&self, input: &PanelEdges) -> Tensor<3> {
        let [batch, slots, edges, _] = input.edges.dims();
        let per_edge = |t: Tensor<3>| t.unsqueeze_dim::<4>(2).repeat_dim(2, edges);
        let features = Tensor::cat(
            vec![
                input.edges.clone(),
                per_edge(input.rotation.clone()),
                per_edge(input.translation.clone()),
            ],
            3,
        );
        let slot = self
            .slot_encoding
            .weight
            .val()
            .reshape([1, slots, 1, self.hidden]);
        let position = self
            .position_encoding
            .weight
            .val()
            .reshape([1, 1, edges, self.hidden]);
        let mut nodes = self.node_input.forward(features) + slot + position;
        let mask = input.edge_mask.clone().unsqueeze_dim::<4>(3);
        for round in &self.rounds {
            nodes = round.forward(nodes, mask.clone());
        }
        let flat = nodes.reshape([batch, slots * edges, self.hidden]);
        let query = self.query.forward(flat.clone());
        let key = self.key.forward(flat.clone());
        let bias = self.node_bias.forward(flat);
        let scale = 1.0 / (2.0 * (self.hidden as f32).sqrt());
        let bilinear =
            query.clone().matmul(key.clone().swap_dims(1, 2)) + key.matmul(query.swap_dims(1, 2));
        bilinear * scale + bias.clone() + bias.swap_dims(1, 2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    fn edges(device: &Device) -> PanelEdges {
        PanelEdges {
            edges: Tensor::random([2, 3, 4, 4], Distribution::Default, device),
            edge_mask: Tensor::ones([2, 3, 4], device),
            rotation: Tensor::random([2, 3, 4], Distribution::Default, device),
            translation: Tensor::random([2, 3, 3], Distribution::Default, device),
        }
    }

    #[test]
    fn logits_cover_every_edge_pair_symmetrically() {
        let device = Device::flex();
        let graph = StitchGraphConfig::new(3, 4).with_hidden(16).init(&device);
        let logits = graph.forward(&edges(&device));
        assert_eq!(logits.dims(), [2, 12, 12]);
        logits
            .clone()
            .into_data()
            .assert_approx_eq::<f32>(&logits.swap_dims(1, 2).into_data(), Default::default());
    }

    #[test]
    fn padding_edges_send_no_messages() {
        let device = Device::flex();
        let graph = StitchGraphConfig::new(3, 4).with_hidden(16).init(&device);
        let mut input = edges(&device);
        let mask = Tensor::<3>::ones([2, 3, 3], &device);
        input.edge_mask = Tensor::cat(vec![mask, Tensor::zeros([2, 3, 1], &device)], 2);
        let before = graph.forward(&input);
        let noise = Tensor::<4>::random([2, 3, 1, 4], Distribution::Default, &device);
        input.edges = Tensor::cat(vec![input.edges.slice([0..2, 0..3, 0..3]), noise], 2);
        let after = graph.forward(&input);
        let valid = [0, 1, 2, 4, 5, 6, 8, 9, 10].map(|i| i as i64);
        let pick = |t: Tensor<3>| {
            let index =
                Tensor::from_data(burn::tensor::TensorData::new(valid.to_vec(), [9]), &device);
            t.select(1, index.clone()).select(2, index)
        };
        pick(before)
            .into_data()
            .assert_approx_eq::<f32>(&pick(after).into_data(), Default::default());
    }
}
