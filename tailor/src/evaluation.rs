//! The evaluation protocol (FACTS §5): a predicted pattern against its ground truth, slot by
//! slot, accumulated into Panel L2, #Panels, #Edges, Rot L2, Transl L2 and stitch precision and
//! recall, and how far the stitched edges' lengths differ; and the personalization Panel IoU of a prediction against a target garment's panels.

use std::collections::HashSet;

use pattern::mask::{CM_PER_PIXEL, MASK_SIZE, MaskFrame, rasterize_in};
use pattern::metrics::{panel_l2, placed_panel_l2};
use pattern::seam_truing::TRUE_WITHIN_CM;
use pattern::{Panel, Quaternion, stitch_mismatches};
use predict::{OutlineSource, PredictedPattern};
use serde::Serialize;

/// One ground-truth panel of a test garment.
#[derive(Clone, Debug)]
pub struct TruthPanel {
    /// Its class slot.
    pub slot: usize,
    /// The panel, placed.
    pub panel: Panel,
}

/// Sums over a test set, turned into the table's figures by [`Tally::summary`].
#[derive(Clone, Debug, Default)]
pub struct Tally {
    patterns: usize,
    right_slot_set: usize,
    right_panel_count: usize,
    matched_panels: usize,
    right_edge_count: usize,
    panel_l2: f64,
    placed_panel_l2: f64,
    rotation_l2: f64,
    translation_l2: f64,
    stitches_predicted: usize,
    stitches_true: usize,
    stitches_right: usize,
    panels: usize,
    panels_from_source: usize,
    seam_worst: f64,
    seam_worst_max: f64,
    seams_within: usize,
}

/// The table's figures for one test set.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Garments evaluated.
    pub patterns: usize,
    /// Mean Panel L2 over the panels present in both (cm), each loop centred.
    pub panel_l2_cm: f64,
    /// Mean Panel L2 without centring, each loop where its panel sits in 3D (cm).
    pub placed_panel_l2_cm: f64,
    /// Share of patterns with the right slot set: every true panel's slot and no other (%).
    pub panels_pct: f64,
    /// Share of patterns with the right number of panels, whatever their slots (%).
    pub panel_count_pct: f64,
    /// Share of matched panels with the right number of edges (%).
    pub edges_pct: f64,
    /// Mean quaternion L2 of the matched panels.
    pub rotation_l2: f64,
    /// Mean distance of the matched panels' box centres (cm).
    pub translation_l2_cm: f64,
    /// Stitch precision over edge pairs (%).
    pub stitch_precision_pct: f64,
    /// Stitch recall over edge pairs (%).
    pub stitch_recall_pct: f64,
    /// Share of predicted panels whose outline came from the requested source (%); the others
    /// fell back to the other source.
    pub from_requested_source_pct: f64,
    /// Mean over the patterns of the largest length difference of a stitch's two edges (cm),
    /// gathered seams left out.
    pub seam_mismatch_cm: f64,
    /// The largest length difference of a stitch's two edges in any pattern (cm).
    pub seam_mismatch_max_cm: f64,
    /// Share of patterns whose every stitch matches to 1 mm (%).
    pub seams_within_1mm_pct: f64,
}

/// The 3D position of a panel's 2D bounding-box centre.
fn box_centre_3d(panel: &Panel) -> [f64; 3] {
    panel.point_3d(panel.bounding_box().center())
}

impl Tally {
    /// Adds one garment: `predicted` under a prompt, against `truth` and its stitches as flat
    /// edge indices of the network (`slot × max_edges + edge`).
    pub fn add(
        &mut self,
        predicted: &PredictedPattern,
        requested: OutlineSource,
        truth: &[TruthPanel],
        true_stitches: &[(usize, usize)],
    ) {
        self.patterns += 1;
        self.panels += predicted.outline_sources.len();
        self.panels_from_source += predicted
            .outline_sources
            .iter()
            .filter(|s| **s == requested)
            .count();
        if predicted.panel_slots.len() == truth.len() {
            self.right_panel_count += 1;
        }
        let predicted_slots: HashSet<usize> =
            predicted.panel_slots.iter().map(|(_, s)| *s).collect();
        let true_slots: HashSet<usize> = truth.iter().map(|t| t.slot).collect();
        if predicted_slots == true_slots {
            self.right_slot_set += 1;
        }
        for t in truth {
            let Some((name, _)) = predicted.panel_slots.iter().find(|(_, s)| *s == t.slot) else {
                continue;
            };
            let Some(panel) = predicted.pattern.panels.get(name) else {
                continue;
            };
            self.matched_panels += 1;
            if panel.edges.len() == t.panel.edges.len() {
                self.right_edge_count += 1;
            }
            self.panel_l2 += panel_l2(panel, &t.panel);
            self.placed_panel_l2 += placed_panel_l2(panel, &t.panel);
            let truth_rotation = Quaternion::from_euler_xyz(t.panel.rotation);
            self.rotation_l2 += Quaternion::from_xyzw(predicted.output.rotations[t.slot])
                .distance_to(truth_rotation);
            let (p, q) = (box_centre_3d(panel), box_centre_3d(&t.panel));
            self.translation_l2 += (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt();
        }
        let key = |a: usize, b: usize| (a.min(b), a.max(b));
        let truth_set: HashSet<(usize, usize)> =
            true_stitches.iter().map(|&(a, b)| key(a, b)).collect();
        let predicted_set: HashSet<(usize, usize)> = predicted
            .output
            .stitches
            .iter()
            .map(|s| key(s.first, s.second))
            .collect();
        self.stitches_true += truth_set.len();
        self.stitches_predicted += predicted_set.len();
        self.stitches_right += predicted_set.intersection(&truth_set).count();
        let worst_seam = stitch_mismatches(&predicted.pattern, 0.0)
            .iter()
            .filter(|m| !m.is_gathered())
            .map(|m| m.difference_cm())
            .fold(0.0, f64::max);
        self.seam_worst += worst_seam;
        self.seam_worst_max = self.seam_worst_max.max(worst_seam);
        if worst_seam <= TRUE_WITHIN_CM {
            self.seams_within += 1;
        }
    }

    /// The figures.
    pub fn summary(&self) -> Summary {
        let share = |n: usize, of: usize| 100.0 * n as f64 / of.max(1) as f64;
        let per_panel = |sum: f64| sum / self.matched_panels.max(1) as f64;
        Summary {
            patterns: self.patterns,
            panel_l2_cm: per_panel(self.panel_l2),
            placed_panel_l2_cm: per_panel(self.placed_panel_l2),
            panels_pct: share(self.right_slot_set, self.patterns),
            panel_count_pct: share(self.right_panel_count, self.patterns),
            edges_pct: share(self.right_edge_count, self.matched_panels),
            rotation_l2: per_panel(self.rotation_l2),
            translation_l2_cm: per_panel(self.translation_l2),
            stitch_precision_pct: share(self.stitches_right, self.stitches_predicted),
            stitch_recall_pct: share(self.stitches_right, self.stitches_true),
            from_requested_source_pct: share(self.panels_from_source, self.panels),
            seam_mismatch_cm: self.seam_worst / self.patterns.max(1) as f64,
            seam_mismatch_max_cm: self.seam_worst_max,
            seams_within_1mm_pct: share(self.seams_within, self.patterns),
        }
    }
}

/// The personalization Panel IoU: the mean, over the slots either side has, of the IoU of the
/// predicted panel's mask (fill above one half) with the target garment's panel rasterized in
/// the same frame; a slot only one side has scores 0.
pub fn panel_iou(predicted: &PredictedPattern, target: &[TruthPanel]) -> f64 {
    let side = predicted.output.mask_size;
    let frame = MaskFrame {
        height: side,
        width: side,
        cm_per_pixel: CM_PER_PIXEL * MASK_SIZE as f64 / side as f64,
    };
    let per_mask = predicted.output.mask_channels * side * side;
    let mut slots: Vec<usize> = predicted
        .panel_slots
        .iter()
        .map(|(_, s)| *s)
        .chain(target.iter().map(|t| t.slot))
        .collect();
    slots.sort_unstable();
    slots.dedup();
    if slots.is_empty() {
        return 0.0;
    }
    let total: f64 = slots
        .iter()
        .map(|&slot| {
            let ours = predicted.panel_slots.iter().any(|(_, s)| *s == slot);
            let Some(theirs) = target.iter().find(|t| t.slot == slot) else {
                return 0.0;
            };
            if !ours {
                return 0.0;
            }
            let mut centred = theirs.panel.clone();
            let centre = centred.bounding_box().center().to_vec2();
            for v in &mut centred.vertices {
                *v -= centre;
            }
            let truth = rasterize_in(&centred, frame);
            let fill = &predicted.output.masks[slot * per_mask..slot * per_mask + side * side];
            let (mut both, mut either) = (0usize, 0usize);
            for (p, t) in fill.iter().zip(&truth.fill) {
                let (a, b) = (*p > 0.5, *t > 0.5);
                both += usize::from(a && b);
                either += usize::from(a || b);
            }
            both as f64 / either.max(1) as f64
        })
        .sum();
    total / slots.len() as f64
}
