//! The evaluation protocol (FACTS §5): a predicted pattern against its ground truth, slot by
//! slot, accumulated into Panel L2, #Panels, #Edges, Rot L2, Transl L2 and stitch precision and
//! recall, and how far the stitched edges' lengths differ; the personalization Panel IoU of a
//! prediction against a target garment's panels; and a dataset item's ground truth.

use std::collections::HashSet;
use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

use pattern::mask::{CM_PER_PIXEL, MASK_SIZE, MaskFrame, rasterize_in};
use pattern::metrics::{panel_l2, placed_panel_l2};
use pattern::seam_truing::TRUE_WITHIN_CM;
use pattern::{Panel, Pattern, Quaternion, stitch_mismatches};
use predict::{OutlineSource, PredictedPattern};
use serde::Serialize;
use serde_json::Value;

/// One ground-truth panel of a test garment.
#[derive(Clone, Debug)]
pub struct TruthPanel {
    /// Its name in the true pattern.
    pub name: String,
    /// Its class slot.
    pub slot: usize,
    /// The panel, placed.
    pub panel: Panel,
}

/// A dataset item's ground truth (see `drape::dataset`).
#[derive(Clone, Debug)]
pub struct GarmentTruth {
    /// Its garment type (the template's name).
    pub garment_type: String,
    /// Its pattern (cm).
    pub pattern: Pattern,
    /// Its true panels by slot, each slot once.
    pub panels: Vec<TruthPanel>,
    /// The item's seed.
    pub seed: u64,
}

/// Reads the ground truth of the dataset item in `dir`: `pattern.json`'s panels, each with the
/// class slot `meta.json` gives it.
pub fn read_truth(dir: &Path) -> Result<GarmentTruth> {
    let read = |name: &str| {
        fs::read_to_string(dir.join(name))
            .with_context(|| format!("reading {}", dir.join(name).display()))
    };
    let meta: Value = serde_json::from_str(&read("meta.json")?)
        .with_context(|| format!("{}: bad meta.json", dir.display()))?;
    let pattern = Pattern::from_json(&read("pattern.json")?)
        .with_context(|| format!("{}: bad pattern.json", dir.display()))?;
    let names: Vec<&str> = meta["panels"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let slots: Vec<Option<usize>> = meta["slots"]
        .as_array()
        .map(|a| a.iter().map(|s| s.as_u64().map(|v| v as usize)).collect())
        .unwrap_or_default();
    let mut panels: Vec<TruthPanel> = Vec::new();
    for (name, slot) in names.iter().zip(&slots) {
        if let (Some(slot), Some(panel)) = (slot, pattern.panels.get(*name))
            && !panels.iter().any(|t| t.slot == *slot)
        {
            panels.push(TruthPanel {
                name: name.to_string(),
                slot: *slot,
                panel: panel.clone(),
            });
        }
    }
    Ok(GarmentTruth {
        garment_type: meta["type"].as_str().unwrap_or_default().to_string(),
        panels,
        seed: meta["seed"].as_u64().unwrap_or(0),
        pattern,
    })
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

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Point;
    use model::SLOT_COUNT;
    use model::inference::NetworkOutput;
    use model::stitch_assignment::Stitch as EdgePair;
    use pattern::{Stitch, StitchSide, TruingReport};

    /// The masks' side in these tests: 8 pixels of 21.12 cm (the 128-pixel frame's 1.32 cm × 16).
    const SIDE: usize = 8;

    /// A `width` × `height` cm rectangle centred on its origin, placed at `at` (cm); edge 0 runs
    /// along the bottom.
    fn rectangle(width: f64, height: f64, at: [f64; 3]) -> Panel {
        let (w, h) = (width / 2.0, height / 2.0);
        Panel {
            translation: at,
            ..Panel::polygon(vec![
                Point::new(-w, -h),
                Point::new(w, -h),
                Point::new(w, h),
                Point::new(-w, h),
            ])
        }
    }

    /// A prediction of `panels` (name, slot, panel), every outline from the learned head, the
    /// network's rotations all the identity, its stitches `pairs` and its masks empty.
    fn prediction(panels: Vec<(&str, usize, Panel)>, pairs: &[(usize, usize)]) -> PredictedPattern {
        let mut pattern = Pattern::default();
        let mut panel_slots = Vec::new();
        for (name, slot, panel) in panels {
            pattern.panels.insert(name.to_string(), panel);
            panel_slots.push((name.to_string(), slot));
        }
        PredictedPattern {
            pattern,
            outline_sources: vec![OutlineSource::Learned; panel_slots.len()],
            panel_slots,
            confidences: vec![1.0; SLOT_COUNT],
            output: NetworkOutput {
                confidences: vec![1.0; SLOT_COUNT],
                rotations: vec![[0.0, 0.0, 0.0, 1.0]; SLOT_COUNT],
                translations: vec![[0.0; 3]; SLOT_COUNT],
                mask_size: SIDE,
                mask_channels: 1,
                masks: vec![0.0; SLOT_COUNT * SIDE * SIDE],
                outlines: None,
                stitches: pairs
                    .iter()
                    .map(|&(first, second)| EdgePair {
                        first,
                        second,
                        probability: 1.0,
                    })
                    .collect(),
            },
            truing: TruingReport::default(),
            reshaped: Vec::new(),
            sketched: Vec::new(),
            typical: Vec::new(),
        }
    }

    fn truth(slot: usize, panel: Panel) -> TruthPanel {
        TruthPanel {
            name: format!("panel_{slot}"),
            slot,
            panel,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-6
    }

    #[test]
    fn a_swapped_panel_counts_for_the_panel_count_but_not_the_slot_set() {
        let square = rectangle(10.0, 10.0, [0.0; 3]);
        let predicted = prediction(
            vec![("front", 0, square.clone()), ("sleeve", 3, square.clone())],
            &[],
        );
        let mut tally = Tally::default();
        let truths = [truth(0, square.clone()), truth(2, square)];
        tally.add(&predicted, OutlineSource::Learned, &truths, &[]);
        let s = tally.summary();
        assert_eq!(s.patterns, 1);
        assert!(close(s.panels_pct, 0.0), "{}", s.panels_pct);
        assert!(close(s.panel_count_pct, 100.0), "{}", s.panel_count_pct);
        // Only slot 0 is in both, and its 4 edges are right.
        assert!(close(s.edges_pct, 100.0));
        assert!(close(s.panel_l2_cm, 0.0));
    }

    #[test]
    fn panel_l2_ignores_placement_and_placed_l2_and_translation_measure_it() {
        // A 12 cm square against a 10 cm one: centred, each corner is √2 cm off; the predicted
        // square also sits 3 cm right and 4 cm up, so placed, each corner is (±1, ±1) + (3, 4)
        // cm off.
        let predicted = prediction(
            vec![("front", 0, rectangle(12.0, 12.0, [3.0, 4.0, 0.0]))],
            &[],
        );
        let mut tally = Tally::default();
        let truths = [truth(0, rectangle(10.0, 10.0, [0.0; 3]))];
        tally.add(&predicted, OutlineSource::Learned, &truths, &[]);
        let s = tally.summary();
        assert!(close(s.panels_pct, 100.0));
        assert!(close(s.panel_l2_cm, 2f64.sqrt()), "{}", s.panel_l2_cm);
        // Corner (6, 6) + (3, 4) against (5, 5): (4, 5) off, √41 cm; (−6, 6) + (3, 4) against
        // (−5, 5): (2, 5) off; and so on for each corner.
        let expected = [(4.0f64, 5.0f64), (2.0, 5.0), (2.0, 3.0), (4.0, 3.0)]
            .iter()
            .map(|(x, y)| x.hypot(*y))
            .sum::<f64>()
            / 4.0;
        assert!(
            close(s.placed_panel_l2_cm, expected),
            "{}",
            s.placed_panel_l2_cm
        );
        assert!(close(s.translation_l2_cm, 5.0), "{}", s.translation_l2_cm);
        assert!(close(s.rotation_l2, 0.0));
    }

    #[test]
    fn rotation_l2_compares_the_networks_quaternion_with_the_true_angles() {
        // The truth is turned 90° about z; the network says the identity. The unit quaternions
        // (0, 0, sin 45°, cos 45°) and (0, 0, 0, 1) are √(2 − √2) apart.
        let mut turned = rectangle(10.0, 10.0, [0.0; 3]);
        turned.rotation = [0.0, 0.0, 90.0];
        let predicted = prediction(vec![("front", 0, turned.clone())], &[]);
        let mut tally = Tally::default();
        tally.add(&predicted, OutlineSource::Learned, &[truth(0, turned)], &[]);
        let s = tally.summary();
        assert!(
            close(s.rotation_l2, (2.0 - 2f64.sqrt()).sqrt()),
            "{}",
            s.rotation_l2
        );
    }

    #[test]
    fn stitch_precision_and_recall_count_unordered_edge_pairs() {
        let square = rectangle(10.0, 10.0, [0.0; 3]);
        // (5, 0) is (0, 5) written the other way round; (3, 9) is wrong; (2, 7) is missed.
        let predicted = prediction(
            vec![("front", 0, square.clone())],
            &[(5, 0), (1, 6), (3, 9)],
        );
        let mut tally = Tally::default();
        tally.add(
            &predicted,
            OutlineSource::Learned,
            &[truth(0, square)],
            &[(0, 5), (1, 6), (2, 7), (7, 2)],
        );
        let s = tally.summary();
        assert!(
            close(s.stitch_precision_pct, 200.0 / 3.0),
            "{}",
            s.stitch_precision_pct
        );
        assert!(
            close(s.stitch_recall_pct, 200.0 / 3.0),
            "{}",
            s.stitch_recall_pct
        );
    }

    /// A prediction of two panels in slots 0 and 2, a 10 cm square and a rectangle `width` cm
    /// wide, their first (bottom) edges stitched.
    fn sewn_to_a_10_cm_edge(width: f64) -> PredictedPattern {
        let mut sewn = prediction(
            vec![
                ("a", 0, rectangle(10.0, 10.0, [0.0; 3])),
                ("b", 2, rectangle(width, 10.0, [0.0; 3])),
            ],
            &[],
        );
        sewn.pattern.stitches.push(Stitch {
            sides: [StitchSide::new("a", 0), StitchSide::new("b", 0)],
            kind: None,
        });
        sewn
    }

    #[test]
    fn seam_mismatch_is_the_worst_stitch_per_pattern_averaged_over_patterns() {
        // A 10 cm edge sewn to a 12 cm one: 2 cm apart, not a gather (under half of 10 cm).
        let stitched = sewn_to_a_10_cm_edge(12.0);
        // And a 10 cm edge gathered into a 30 cm one, which does not count.
        let gathered = sewn_to_a_10_cm_edge(30.0);
        let truths = [
            truth(0, rectangle(10.0, 10.0, [0.0; 3])),
            truth(2, rectangle(10.0, 10.0, [0.0; 3])),
        ];
        let mut tally = Tally::default();
        tally.add(&stitched, OutlineSource::Learned, &truths, &[]);
        tally.add(&gathered, OutlineSource::Learned, &truths, &[]);
        let s = tally.summary();
        assert!(close(s.seam_mismatch_cm, 1.0), "{}", s.seam_mismatch_cm);
        assert!(
            close(s.seam_mismatch_max_cm, 2.0),
            "{}",
            s.seam_mismatch_max_cm
        );
        assert!(
            close(s.seams_within_1mm_pct, 50.0),
            "{}",
            s.seams_within_1mm_pct
        );
    }

    #[test]
    fn outlines_from_the_other_source_lower_the_requested_share() {
        let square = rectangle(10.0, 10.0, [0.0; 3]);
        let mut predicted = prediction(
            vec![("front", 0, square.clone()), ("back", 2, square.clone())],
            &[],
        );
        predicted.outline_sources[1] = OutlineSource::Mask;
        let mut tally = Tally::default();
        tally.add(
            &predicted,
            OutlineSource::Learned,
            &[truth(0, square.clone()), truth(2, square)],
            &[],
        );
        assert!(close(tally.summary().from_requested_source_pct, 50.0));
    }

    /// A truth square of 4 pixels' side (84.48 cm) covers the 16 pixels of rows and columns 2–5
    /// of the 8-pixel mask exactly.
    fn four_pixel_square() -> Panel {
        let side = 4.0 * CM_PER_PIXEL * MASK_SIZE as f64 / SIDE as f64;
        rectangle(side, side, [40.0, 0.0, 0.0])
    }

    /// Sets slot `slot`'s fill to 1 in the columns `columns`, every row.
    fn fill_columns(
        predicted: &mut PredictedPattern,
        slot: usize,
        columns: std::ops::Range<usize>,
    ) {
        for row in 0..SIDE {
            for col in columns.clone() {
                predicted.output.masks[slot * SIDE * SIDE + row * SIDE + col] = 1.0;
            }
        }
    }

    #[test]
    fn panel_iou_of_a_half_filled_mask_against_a_centred_square() {
        // Columns 0–3 filled (32 pixels) against the square's 16: 8 in both, 40 in either.
        let mut predicted = prediction(vec![("front", 0, four_pixel_square())], &[]);
        fill_columns(&mut predicted, 0, 0..4);
        let iou = panel_iou(&predicted, &[truth(0, four_pixel_square())]);
        assert!(close(iou, 0.2), "{iou}");
    }

    #[test]
    fn panel_iou_scores_a_slot_only_one_side_has_as_zero() {
        // Slot 0 filled everywhere: 16 of 64 pixels. Slot 3 predicted but not in the target: 0.
        let mut predicted = prediction(
            vec![
                ("front", 0, four_pixel_square()),
                ("sleeve", 3, four_pixel_square()),
            ],
            &[],
        );
        fill_columns(&mut predicted, 0, 0..SIDE);
        fill_columns(&mut predicted, 3, 0..SIDE);
        let iou = panel_iou(&predicted, &[truth(0, four_pixel_square())]);
        assert!(close(iou, 0.25 / 2.0), "{iou}");
        assert!(close(panel_iou(&prediction(vec![], &[]), &[]), 0.0));
    }
}
