//! One training step: the forward pass over a batch, the weighted sum of the losses, backward
//! and an Adam update. The network and the batch must live on an autodiff device.

use burn::config::Config;
use burn::grad_clipping::GradientClippingConfig;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::Tensor;

use crate::batch::Batch;
use crate::losses::{
    association_loss, confidence_loss, mask_loss, outline_loss, placement_loss, stitch_loss,
};
use model::network::{PersonalTailor, PersonalTailorConfig};

/// The weight of each loss in the total.
#[derive(Config, Debug)]
pub struct LossWeights {
    /// BCE of the confidences.
    #[config(default = 1.0)]
    pub confidence: f32,
    /// BCE plus dice of the masks.
    #[config(default = 1.0)]
    pub mask: f32,
    /// MSE of the rotations and translations.
    #[config(default = 1.0)]
    pub placement: f32,
    /// L1 of the outlines plus BCE of their edge existence.
    #[config(default = 1.0)]
    pub outline: f32,
    /// W_D of the prompt-to-patch association.
    #[config(default = 0.1)]
    pub association: f32,
    /// BCE of the stitches.
    #[config(default = 1.0)]
    pub stitch: f32,
}

/// Settings of the optimisation.
#[derive(Config, Debug)]
pub struct TrainingConfig {
    /// Adam's learning rate.
    #[config(default = 1e-3)]
    pub learning_rate: f64,
    /// The loss weights.
    #[config(default = "LossWeights::new()")]
    pub weights: LossWeights,
}

/// The losses of one batch as one-element tensors (still attached to the autodiff graph).
#[derive(Clone, Debug)]
pub struct LossTerms {
    /// The weighted total, what is minimised.
    pub total: Tensor<1>,
    /// Confidence BCE.
    pub confidence: Tensor<1>,
    /// Mask BCE + dice, when the batch has present panels.
    pub mask: Option<Tensor<1>>,
    /// Placement MSE.
    pub placement: Tensor<1>,
    /// Association W_D.
    pub association: Tensor<1>,
    /// Outline L1 + edge BCE, when the network and the batch have outlines.
    pub outline: Option<Tensor<1>>,
    /// Stitch BCE, when the batch has outlines.
    pub stitch: Option<Tensor<1>>,
}

/// The losses of one step read back as numbers.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LossReport {
    /// The weighted total.
    pub total: f32,
    /// Confidence BCE.
    pub confidence: f32,
    /// Mask BCE + dice (0 when absent).
    pub mask: f32,
    /// Placement MSE.
    pub placement: f32,
    /// Association W_D.
    pub association: f32,
    /// Outline L1 + edge BCE (0 when absent).
    pub outline: f32,
    /// Stitch BCE (0 when absent).
    pub stitch: f32,
}

impl LossTerms {
    /// Reads the losses back (synchronously: training runs natively, never on WebGPU).
    pub fn report(&self) -> LossReport {
        let read = |t: &Tensor<1>| t.clone().into_scalar::<f32>();
        LossReport {
            total: read(&self.total),
            confidence: read(&self.confidence),
            mask: self.mask.as_ref().map_or(0.0, read),
            placement: read(&self.placement),
            association: read(&self.association),
            outline: self.outline.as_ref().map_or(0.0, read),
            stitch: self.stitch.as_ref().map_or(0.0, read),
        }
    }
}

/// The losses of `model` on `batch`. The stitch graph sees the target panels' edges and
/// placements (teacher forcing), so its loss does not depend on the outline head's errors.
pub fn compute_losses(
    model: &PersonalTailor,
    batch: &Batch,
    config: &PersonalTailorConfig,
    weights: &LossWeights,
) -> LossTerms {
    let scene = model.encode(batch.points.clone(), &batch.patches);
    let features = model.prompt_features(&batch.prompts);
    let active = batch.prompts.active.clone();
    let association = model.associate(&scene, features.clone(), active.clone(), &config.sinkhorn);
    let slots = model.decode(&scene, features, active);
    let presence = batch.presence.clone();
    let confidence = confidence_loss(slots.confidence_logits.clone(), presence.clone());
    let mask = batch.masks.as_ref().map(|targets| {
        let [b, s, d] = slots.features.dims();
        let rows = slots.features.clone().reshape([b * s, d]);
        let present = rows.select(0, targets.rows.clone());
        mask_loss(model.masks_of_rows(present), targets.masks.clone())
    });
    let placement = placement_loss(
        &slots.placement,
        batch.rotations.clone(),
        batch.translations.clone(),
        presence.clone(),
    );
    let association = association_loss(&association);
    let outline = slots
        .outline
        .as_ref()
        .zip(batch.outlines.as_ref())
        .map(|(predicted, target)| {
            outline_loss(
                predicted,
                target.edges.clone(),
                target.edge_mask.clone(),
                presence.clone(),
            )
        });
    let stitch = batch
        .target_edges()
        .zip(batch.outlines.as_ref())
        .map(|(edges, target)| {
            let [b, s, e] = target.edge_mask.dims();
            let logits = model.stitch_logits(&edges);
            stitch_loss(
                logits,
                target.stitches.clone(),
                target.edge_mask.clone().reshape([b, s * e]),
            )
        });
    let mut total = confidence.clone() * weights.confidence
        + placement.clone() * weights.placement
        + association.clone() * weights.association;
    if let Some(mask) = &mask {
        total = total + mask.clone() * weights.mask;
    }
    if let Some(outline) = &outline {
        total = total + outline.clone() * weights.outline;
    }
    if let Some(stitch) = &stitch {
        total = total + stitch.clone() * weights.stitch;
    }
    LossTerms {
        total,
        confidence,
        mask,
        placement,
        association,
        outline,
        stitch,
    }
}

/// Adam, as the training step expects it, with gradients clipped to a norm of 1.
pub fn adam() -> ModuleOptimizer {
    AdamConfig::new()
        .with_grad_clipping(Some(GradientClippingConfig::Norm(1.0)))
        .init()
}

/// One optimisation step on `batch`: returns the updated network and the step's losses
/// (measured before the update).
pub fn train_step(
    model: PersonalTailor,
    optimizer: &mut ModuleOptimizer,
    batch: &Batch,
    config: &PersonalTailorConfig,
    training: &TrainingConfig,
) -> (PersonalTailor, LossReport) {
    let terms = compute_losses(&model, batch, config, &training.weights);
    let report = terms.report();
    let gradients = GradientsParams::from_grads(terms.total.backward(), &model);
    let model = optimizer.step(training.learning_rate, model, gradients);
    (model, report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::synthetic_examples;
    use burn::tensor::Device;

    #[test]
    fn a_tiny_training_run_lowers_the_loss() {
        let device = Device::flex().autodiff();
        device.seed(5);
        let config = PersonalTailorConfig::tiny();
        let training = TrainingConfig::new().with_learning_rate(3e-3);
        let batch = Batch::from_examples(&synthetic_examples(&config, 4, 11), &config, &device);
        let mut model = config.init(&device);
        let mut optimizer = adam();
        let mut reports = Vec::new();
        for _ in 0..25 {
            let (updated, report) = train_step(model, &mut optimizer, &batch, &config, &training);
            model = updated;
            reports.push(report);
        }
        let (first, last) = (reports[0], reports[reports.len() - 1]);
        assert!(reports.iter().all(|r| r.total.is_finite()), "{reports:?}");
        assert!(
            last.total < 0.6 * first.total,
            "loss went from {first:?} to {last:?}"
        );
        assert!(last.mask < first.mask && last.confidence < first.confidence);
        assert!(last.stitch < first.stitch && last.outline < first.outline);
    }
}
