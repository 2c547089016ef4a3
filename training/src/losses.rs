//! The training losses, each over batch tensors with per-slot presence masks and each a
//! one-element tensor: BCE confidence, BCE + dice masks, MSE placement, L1 outlines (with a BCE
//! on which edges exist), W_D association and BCE stitches.

use burn::tensor::Tensor;
use burn::tensor::activation::{log_sigmoid, sigmoid};

use model::outline_head::Outline;
use model::placement_head::Placement;
use model::sinkhorn::Association;

/// Elementwise binary cross-entropy of `logits` against `targets` in `[0, 1]`.
pub fn binary_cross_entropy_with_logits<const D: usize>(
    logits: Tensor<D>,
    targets: Tensor<D>,
) -> Tensor<D> {
    let positive = log_sigmoid(logits.clone());
    let negative = log_sigmoid(logits.neg());
    (targets.clone() * positive + (targets.neg() + 1.0) * negative).neg()
}

/// The sum of `values` weighted by `mask`, divided by the mask's sum (at least 1).
fn masked_mean<const D: usize>(values: Tensor<D>, mask: Tensor<D>) -> Tensor<1> {
    (values * mask.clone()).sum() / mask.sum().clamp_min(1.0)
}

/// BCE of the presence logits `[B, S]` against the target presence `[B, S]`, over all slots.
pub fn confidence_loss(logits: Tensor<2>, presence: Tensor<2>) -> Tensor<1> {
    binary_cross_entropy_with_logits(logits, presence).mean()
}

/// Per-pixel BCE over every channel plus the dice loss of the first (fill) channel, of the mask
/// logits `[P, C, H, W]` of present panels against their target masks, averaged over panels.
pub fn mask_loss(logits: Tensor<4>, targets: Tensor<4>) -> Tensor<1> {
    let [panels, channels, height, width] = logits.dims();
    let per_slot = |t: Tensor<4>| t.reshape([panels, channels * height * width]);
    let bce = binary_cross_entropy_with_logits(per_slot(logits.clone()), per_slot(targets.clone()))
        .mean_dim(1);
    let fill = |t: Tensor<4>| t.narrow(1, 0, 1).reshape([panels, height * width]);
    let (probabilities, targets) = (sigmoid(fill(logits)), fill(targets));
    let overlap = (probabilities.clone() * targets.clone()).sum_dim(1);
    let total = probabilities.sum_dim(1) + targets.sum_dim(1);
    let dice = ((overlap * 2.0 + 1.0) / (total + 1.0)).neg() + 1.0;
    (bce + dice).mean()
}

/// MSE of the predicted placement against target quaternions `[B, S, 4]` (either sign) and
/// translations `[B, S, 3]`, over the present slots.
pub fn placement_loss(
    predicted: &Placement,
    rotations: Tensor<3>,
    translations: Tensor<3>,
    presence: Tensor<2>,
) -> Tensor<1> {
    let [batch, slots, _] = rotations.dims();
    let same = (predicted.rotation.clone() - rotations.clone())
        .powi_scalar(2)
        .sum_dim(2);
    let flipped = (predicted.rotation.clone() + rotations)
        .powi_scalar(2)
        .sum_dim(2);
    let rotation = same.min_pair(flipped).reshape([batch, slots]) / 4.0;
    let translation = (predicted.translation.clone() - translations)
        .powi_scalar(2)
        .mean_dim(2)
        .reshape([batch, slots]);
    masked_mean(rotation + translation, presence)
}

/// L1 of the predicted edges `[B, S, E, 4]` against target edges over the existing edges
/// (`edge_mask` `[B, S, E]`), plus the BCE of the edge-existence logits over the present slots.
pub fn outline_loss(
    predicted: &Outline,
    edges: Tensor<4>,
    edge_mask: Tensor<3>,
    presence: Tensor<2>,
) -> Tensor<1> {
    let [batch, slots, count, values] = edges.dims();
    let l1 = (predicted.edges.clone() - edges).abs().sum_dim(3) / values as f32;
    let geometry = masked_mean(l1.reshape([batch, slots, count]), edge_mask.clone());
    let existence = binary_cross_entropy_with_logits(predicted.edge_logits.clone(), edge_mask);
    let present = presence.unsqueeze_dim::<3>(2).repeat_dim(2, count);
    geometry + masked_mean(existence, present)
}

/// The mean Wasserstein distance W_D of the association over the batch.
pub fn association_loss(association: &Association) -> Tensor<1> {
    association.distance.clone().mean()
}

/// BCE of the stitch logits `[B, M, M]` against the target stitch matrix, over the pairs of two
/// different existing edges (`edge_mask` `[B, M]`).
pub fn stitch_loss(logits: Tensor<3>, targets: Tensor<3>, edge_mask: Tensor<2>) -> Tensor<1> {
    let [_, nodes, _] = logits.dims();
    let pairs = edge_mask.clone().unsqueeze_dim::<3>(2) * edge_mask.unsqueeze_dim::<3>(1);
    let off_diagonal = Tensor::<2>::eye(nodes, &logits.device()).neg() + 1.0;
    let pairs = pairs * off_diagonal.unsqueeze_dim::<3>(0);
    masked_mean(binary_cross_entropy_with_logits(logits, targets), pairs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::{Device, TensorData};

    fn tensor<const D: usize>(values: Vec<f32>, shape: [usize; D]) -> Tensor<D> {
        Tensor::from_data(TensorData::new(values, shape), &Device::flex())
    }

    fn value(t: Tensor<1>) -> f32 {
        t.into_scalar::<f32>()
    }

    #[test]
    fn bce_matches_its_definition() {
        let loss = binary_cross_entropy_with_logits(
            tensor(vec![0.0, 2.0], [2]),
            tensor(vec![1.0, 0.0], [2]),
        );
        let values = loss.into_data().try_to_vec::<f32>().unwrap();
        assert!((values[0] - 2f32.ln()).abs() < 1e-5);
        assert!((values[1] - (1.0 + 2f32.exp()).ln()).abs() < 1e-4);
    }

    #[test]
    fn mask_loss_is_low_for_right_masks_only() {
        let target = tensor(vec![1.0, 1.0, 0.0, 0.0], [1, 1, 2, 2]);
        let right = tensor(vec![10.0, 10.0, -10.0, -10.0], [1, 1, 2, 2]);
        let wrong = tensor(vec![-10.0, -10.0, 10.0, 10.0], [1, 1, 2, 2]);
        assert!(value(mask_loss(right, target.clone())) < 1e-3);
        assert!(value(mask_loss(wrong, target)) > 1.0);
    }

    #[test]
    fn placement_loss_ignores_the_quaternion_sign() {
        let predicted = Placement {
            rotation: tensor(vec![0.0, 0.0, 0.0, 1.0], [1, 1, 4]),
            translation: tensor(vec![1.0, 2.0, 3.0], [1, 1, 3]),
        };
        let loss = placement_loss(
            &predicted,
            tensor(vec![0.0, 0.0, 0.0, -1.0], [1, 1, 4]),
            tensor(vec![1.0, 2.0, 3.0], [1, 1, 3]),
            tensor(vec![1.0], [1, 1]),
        );
        assert!(value(loss).abs() < 1e-6);
    }

    #[test]
    fn outline_loss_counts_only_existing_edges() {
        let predicted = Outline {
            edges: tensor(vec![1.0, 1.0, 1.0, 1.0, 5.0, 5.0, 5.0, 5.0], [1, 1, 2, 4]),
            edge_logits: tensor(vec![20.0, -20.0], [1, 1, 2]),
        };
        let loss = outline_loss(
            &predicted,
            tensor(vec![1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0], [1, 1, 2, 4]),
            tensor(vec![1.0, 0.0], [1, 1, 2]),
            tensor(vec![1.0], [1, 1]),
        );
        assert!(value(loss) < 1e-6);
    }

    #[test]
    fn stitch_loss_skips_padding_and_self_pairs() {
        let logits = tensor(
            vec![100.0, -20.0, 7.0, -20.0, 100.0, 7.0, 7.0, 7.0, 7.0],
            [1, 3, 3],
        );
        let targets = tensor(vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], [1, 3, 3]);
        let loss = stitch_loss(logits, targets, tensor(vec![1.0, 1.0, 0.0], [1, 3]));
        assert!(value(loss) < 1e-6);
    }

    #[test]
    fn confidence_loss_is_low_for_confident_right_answers() {
        let loss = confidence_loss(
            tensor(vec![20.0, -20.0], [1, 2]),
            tensor(vec![1.0, 0.0], [1, 2]),
        );
        assert!(value(loss) < 1e-6);
    }
}
