//! `tailor transfers --data DIR [--splits S...] [--pairs N] [--scan-like] [--weights W]
//! [--json OUT]`: the personalization table on the patterns the app gives.
//!
//! Each transfer pair is a scan of one garment (the source) and a garment of another type (the
//! target) that the user wants instead. The source's scan is predicted as the app does (no
//! instruction, the network's vote), then personalized towards the target three ways, each
//! through the app's own path (`predict_instruction`: the prompt or sketches, then reshapes and
//! drawn panels, seams trued):
//! - `text`: the target's type by name ("make it a hoodie"): slots switched, shapes the network's;
//! - `text_lengths`: the same, then the lengths of its sleeves, skirt and legs said in cm against
//!   the `text` result, as a user who knows the target's measurements would ("sleeves 12 cm
//!   longer");
//! - `text_measures`: the same with the bodice's length too, and the hems of the bodice,
//!   sleeves, skirt and legs said in cm round each opening ("skirt 20 cm wider");
//! - `sketch`: every panel the target has sketched from its own outline, jittered as people draw,
//!   over the pad's guide at the target panel's size give or take 10%.
//!
//! - `sketch_variant` (a table of its own): the source's design with one panel drawn
//!   differently (the parameters acting on it drawn again, [`variant_of`]), that panel sketched
//!   from the variant's outline on the source's scan, as above; scored against the variant's
//!   pattern: the sketched panel's shape IoU and fidelity, and the Panel L2 (centred, cm) of the
//!   panels not sketched, those the variant leaves as they were apart from those it changes too.
//!
//! Per result, against the target's true panels: the shape IoU of each panel both have (outlines
//! centred, in cm: [`centred_shape_iou`]), the target's slots the result lacks and the slots it
//! has that the target does not, reported apart from shape; and the paper's reading, the IoU
//! over every slot either has with a missing or extra one scored 0. For `sketch`, the sketch
//! fidelity: each drawn panel's IoU with the silhouette that was sketched, both scaled to their
//! bounding box ([`silhouette_iou`]).

use std::collections::BTreeMap;
use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use design::garment_types::GARMENT_NAMES;
use design::{Instruction, ReshapedPart, Sketch, SketchFrame, SlotState, interpret};
use futures_executor::block_on;
use indicatif::ProgressBar;
use model::sketch_strokes::{
    SAMPLES_PER_EDGE, jitter_polyline, resample_closed, strokes_from_polyline,
};
use pattern::classes::{CLASS_SLOTS, mirror_slot_pairs};
use pattern::geometry::points_bounds;
use pattern::metrics::{centred_shape_iou, panel_l2};
use pattern::sketch_fit::{silhouette_iou, silhouette_of_steps};
use pattern::templates::UNSEEN_TYPES;
use pattern::{Panel, Pattern};
use predict::{
    EncodedScan, PatternPredictor, PredictedPattern, hem_round, no_pause, panel_length,
    reshaped_part_of,
};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use serde::Serialize;
use serde_json::{Value, json};
use training::example_loader::split_items;
use training::training_set::uniform;

use super::eval::{TestItem, read_item};
use crate::drape_back::median;
use crate::evaluation::TruthPanel;
use crate::predictor_weights::load_predictor;
use crate::variant::variant_of;

/// Arguments of `tailor transfers`.
#[derive(clap::Args)]
pub struct Args {
    /// The dataset folder (from `tailor datagen`).
    #[arg(long)]
    data: PathBuf,
    /// The splits whose garments make the pairs.
    #[arg(long, num_args = 1.., default_values_t = ["test_seen".to_string(), "test_unseen".to_string()])]
    splits: Vec<String>,
    /// How many pairs: each garment in turn is a source, its target drawn among the garments of
    /// other types.
    #[arg(long, default_value_t = 240)]
    pairs: usize,
    /// Give the network scan-like clouds (as `tailor eval --scan-like`), the input a user's scan
    /// gives.
    #[arg(long)]
    scan_like: bool,
    /// Other trained weights; the committed weights, built into `tailor`, by default.
    #[arg(long)]
    weights: Option<PathBuf>,
    /// Write the table as JSON here too.
    #[arg(long)]
    json: Option<PathBuf>,
}

/// The ways a source is personalized, in the table's order (`before`: not at all).
const MODES: [&str; 5] = ["before", "text", "text_lengths", "text_measures", "sketch"];

/// Parts whose lengths `text_lengths` says.
const SAID_PARTS: [ReshapedPart; 3] = [
    ReshapedPart::Sleeves,
    ReshapedPart::Skirt,
    ReshapedPart::Legs,
];
/// Parts whose lengths and hems `text_measures` says.
const MEASURED_PARTS: [ReshapedPart; 4] = [
    ReshapedPart::Bodice,
    ReshapedPart::Sleeves,
    ReshapedPart::Skirt,
    ReshapedPart::Legs,
];
/// The least difference (cm) of a length or a hem worth saying.
const SAID_LENGTH_CM: f64 = 2.0;

/// One personalized result against its target.
#[derive(Clone, Debug, Default)]
struct TransferScore {
    /// The mean shape IoU over the slots both have (NaN when they share none).
    shape_iou: f64,
    /// The IoU over every slot either has, a missing or extra one scored 0.
    union_iou: f64,
    /// The target's slots the result lacks.
    missing: usize,
    /// The result's slots the target lacks.
    extra: usize,
    /// Each sketched panel's IoU with its sketch (sketch mode only).
    fidelity: Vec<f64>,
}

/// `result`'s panels with their class slots.
fn panels_by_slot(result: &PredictedPattern) -> impl Iterator<Item = (usize, &Panel)> {
    result
        .panel_slots
        .iter()
        .filter_map(|(name, slot)| Some((*slot, result.pattern.panels.get(name)?)))
}

/// `result` against the `target`'s true panels.
fn score(result: &PredictedPattern, target: &[TruthPanel]) -> TransferScore {
    let ours: BTreeMap<usize, &Panel> = panels_by_slot(result).collect();
    let ious: Vec<f64> = target
        .iter()
        .filter_map(|t| Some(centred_shape_iou(ours.get(&t.slot)?, &t.panel)))
        .collect();
    let missing = target
        .iter()
        .filter(|t| !ours.contains_key(&t.slot))
        .count();
    let extra = ours
        .keys()
        .filter(|slot| !target.iter().any(|t| t.slot == **slot))
        .count();
    let union = ious.len() + missing + extra;
    TransferScore {
        shape_iou: if ious.is_empty() {
            f64::NAN
        } else {
            ious.iter().sum::<f64>() / ious.len() as f64
        },
        union_iou: ious.iter().sum::<f64>() / union.max(1) as f64,
        missing,
        extra,
        fidelity: Vec::new(),
    }
}

/// The name a user calls a garment type by ("hoodie" for `jacket_hood`).
fn everyday_name(garment_type: &str) -> String {
    GARMENT_NAMES
        .iter()
        .find(|(t, _)| *t == garment_type)
        .map_or_else(
            || garment_type.replace('_', " "),
            |(_, names)| names[0].to_string(),
        )
}

/// The mean length (cm) of `part`'s panels in `pattern` (`panel_slots` giving each panel's
/// slot), if it has any.
fn part_length(
    pattern: &Pattern,
    panel_slots: &[(String, usize)],
    part: ReshapedPart,
) -> Option<f64> {
    let lengths: Vec<f64> = panel_slots
        .iter()
        .filter(|(_, slot)| reshaped_part_of(*slot) == Some(part))
        .filter_map(|(name, _)| panel_length(pattern, panel_slots, name, part))
        .collect();
    (!lengths.is_empty()).then(|| lengths.iter().sum::<f64>() / lengths.len() as f64)
}

/// A part's measure in `pattern` (`panel_slots` giving each panel's slot), if it has one.
type Measure = fn(&Pattern, &[(String, usize)], ReshapedPart) -> Option<f64>;

/// The clauses that say how much longer or shorter than in `result` the target's `parts` are
/// and, `with_hems`, how much wider or narrower their hems are round each opening, where both
/// have the part and it differs by [`SAID_LENGTH_CM`] or more.
fn measure_clauses(
    result: &PredictedPattern,
    target: &TestItem,
    parts: &[ReshapedPart],
    with_hems: bool,
) -> Vec<String> {
    let target_slots: Vec<(String, usize)> = target
        .truth
        .iter()
        .map(|t| (t.name.clone(), t.slot))
        .collect();
    let hem: Measure = |pattern, slots, part| hem_round(pattern, slots, part).ok();
    let mut measures: Vec<(Measure, [&str; 2])> = vec![(part_length, ["longer", "shorter"])];
    if with_hems {
        measures.push((hem, ["wider", "narrower"]));
    }
    let mut clauses = Vec::new();
    for &part in parts {
        for (measure, [more, less]) in &measures {
            let (Some(have), Some(want)) = (
                measure(&result.pattern, &result.panel_slots, part),
                measure(&target.truth_pattern, &target_slots, part),
            ) else {
                continue;
            };
            let by = (want - have).round();
            if by.abs() >= SAID_LENGTH_CM {
                let way = if by > 0.0 { more } else { less };
                clauses.push(format!("{} {:.0} cm {way}", part.name(), by.abs()));
            }
        }
    }
    clauses
}

/// How far off (a share, either way) a sketch's size is from the target panel's: people draw
/// over the guide by eye.
const DRAWN_SIZE_ERROR: f64 = 0.10;

/// The instruction that sketches every panel `target` has from its own (jittered) outline, and
/// switches every other slot off; a slot without an outline is asked for by text. Each sketch is
/// drawn as a user draws over the pad's guide: centred on it (the predicted panels are centred on
/// their boxes) and as large as the target's panel, give or take [`DRAWN_SIZE_ERROR`] (drawn by
/// `rng`).
fn sketch_instruction(target: &TestItem, rng: &mut ChaCha8Rng) -> Instruction {
    let mut instruction = Instruction::from_active(&target.presence);
    for (slot, sketch) in target.sketches.iter().enumerate() {
        let (true, Some(steps)) = (target.presence[slot], sketch) else {
            continue;
        };
        let frame = target.truth.iter().find(|t| t.slot == slot).map(|t| {
            let r = points_bounds(&t.panel.flatten(0.05));
            let by_eye = 1.0 + DRAWN_SIZE_ERROR * (2.0 * f64::from(uniform(rng)) - 1.0);
            SketchFrame {
                centre_cm: [0.0, 0.0],
                extent_cm: (r.width().max(r.height()) * by_eye) as f32,
            }
        });
        let sketch = Sketch {
            steps: steps.clone(),
            frame,
        };
        instruction = instruction.with_slot(slot, SlotState::Sketch(sketch));
    }
    instruction
}

/// One sketch of a variant panel on its own garment's scan, against the variant.
#[derive(Clone, Debug, Default)]
struct VariantScore {
    /// The sketched panel's shape IoU with the variant's, before and after the sketch.
    sketched_iou: [f64; 2],
    /// The sketched panel's IoU with its sketch.
    fidelity: f64,
    /// Panel L2 (cm) of each panel not sketched that the variant leaves as it was, before and
    /// after.
    kept_l2: Vec<[f64; 2]>,
    /// The same for the panels the variant changes too (the sketched panel's partners).
    changed_l2: Vec<[f64; 2]>,
}

/// Pair `pair`'s variant sketch: one of `source`'s panels (drawn by the pair's seed) drawn
/// differently ([`variant_of`]) and sketched on the source's `scan` (`before` its prediction)
/// as [`sketch_instruction`] draws, jittered, at the variant panel's size give or take
/// [`DRAWN_SIZE_ERROR`]. `None` when no variant is drawn.
fn sketch_variant(
    predictor: &PatternPredictor,
    (scan, before): (&EncodedScan, &PredictedPattern),
    pair: usize,
    source: &TestItem,
) -> Result<Option<VariantScore>> {
    let mut rng = ChaCha8Rng::seed_from_u64((pair as u64) | (2 << 32));
    if source.truth.is_empty() {
        return Ok(None);
    }
    let chosen = &source.truth[rng.next_u64() as usize % source.truth.len()];
    let Some(variant) = variant_of(
        &source.truth_pattern,
        &source.garment_type,
        &chosen.name,
        &may_follow(source, chosen),
        &mut rng,
    ) else {
        return Ok(None);
    };
    let drawn = &variant.pattern.panels[&chosen.name];
    let flat = drawn.flatten(0.05);
    let r = points_bounds(&flat);
    let centre = r.center();
    let outline: Vec<[f32; 2]> = flat
        .iter()
        .map(|p| [(p.x - centre.x) as f32, (p.y - centre.y) as f32])
        .collect();
    let outline = resample_closed(&outline, SAMPLES_PER_EDGE * drawn.edges.len());
    let mut random = || uniform(&mut rng);
    let Some(steps) = strokes_from_polyline(&jitter_polyline(&outline, &mut random)) else {
        return Ok(None);
    };
    let by_eye = 1.0 + DRAWN_SIZE_ERROR * (2.0 * f64::from(uniform(&mut rng)) - 1.0);
    let sketch = Sketch {
        steps,
        frame: Some(SketchFrame {
            centre_cm: [0.0, 0.0],
            extent_cm: (r.width().max(r.height()) * by_eye) as f32,
        }),
    };
    let instruction = Instruction::from_active(&before.active_slots())
        .with_slot(chosen.slot, SlotState::Sketch(sketch.clone()));
    let after = block_on(predictor.predict_instruction(scan, &instruction, no_pause))?;
    let (ours_before, ours_after): (BTreeMap<usize, &Panel>, BTreeMap<usize, &Panel>) = (
        panels_by_slot(before).collect(),
        panels_by_slot(&after).collect(),
    );
    let mut score = VariantScore::default();
    for t in &source.truth {
        let Some(truth) = variant.pattern.panels.get(&t.name) else {
            continue;
        };
        let (Some(b), Some(a)) = (ours_before.get(&t.slot), ours_after.get(&t.slot)) else {
            continue;
        };
        if t.slot == chosen.slot {
            score.sketched_iou = [centred_shape_iou(b, truth), centred_shape_iou(a, truth)];
            score.fidelity = silhouette_iou(a, &silhouette_of_steps(&sketch.steps));
        } else if variant.changed.contains(&t.name) {
            score
                .changed_l2
                .push([panel_l2(b, truth), panel_l2(a, truth)]);
        } else {
            score.kept_l2.push([panel_l2(b, truth), panel_l2(a, truth)]);
        }
    }
    Ok(Some(score))
}

/// The panels of `source` allowed to change with its panel `chosen` in a variant: its
/// counterpart on the other side (the app mirrors it after a sketch) and the panels sewn to
/// either (whose seams follow).
fn may_follow(source: &TestItem, chosen: &TruthPanel) -> Vec<String> {
    let key = |slot: usize| CLASS_SLOTS.get(slot).map(|(k, _)| *k);
    let mirror_key = mirror_slot_pairs()
        .into_iter()
        .find_map(|(l, r)| match key(chosen.slot) {
            Some(k) if k == l => Some(r),
            Some(k) if k == r => Some(l),
            _ => None,
        });
    let mut names: Vec<String> = source
        .truth
        .iter()
        .filter(|t| mirror_key.is_some() && key(t.slot) == mirror_key)
        .map(|t| t.name.clone())
        .collect();
    let sides: Vec<String> = std::iter::once(chosen.name.clone())
        .chain(names.clone())
        .collect();
    for stitch in &source.truth_pattern.stitches {
        let [a, b] = &stitch.sides;
        for (one, other) in [(a, b), (b, a)] {
            if sides.contains(&one.panel) && !names.contains(&other.panel) {
                names.push(other.panel.clone());
            }
        }
    }
    names.retain(|n| *n != chosen.name);
    names
}

/// The variant sketches' table: the sketched panel's shape IoU before and after, its fidelity,
/// and the mean Panel L2 (cm) of the panels not sketched, before and after.
fn variant_row(scores: &[VariantScore], skipped: usize) -> Value {
    let mean = |values: &[f64]| values.iter().sum::<f64>() / values.len().max(1) as f64;
    let column = |pick: fn(&VariantScore) -> f64| -> Vec<f64> { scores.iter().map(pick).collect() };
    let l2 = |pick: fn(&VariantScore) -> &Vec<[f64; 2]>, k: usize| -> Vec<f64> {
        scores
            .iter()
            .flat_map(|s| pick(s).iter().map(move |v| v[k]))
            .collect()
    };
    let fidelity = column(|s| s.fidelity);
    json!({
        "pairs": scores.len(),
        "no_variant": skipped,
        "sketched_shape_iou_before": mean(&column(|s| s.sketched_iou[0])),
        "sketched_shape_iou_after": mean(&column(|s| s.sketched_iou[1])),
        "sketch_fidelity_median": median(&fidelity),
        "sketch_fidelity_mean": mean(&fidelity),
        "kept_panels": l2(|s| &s.kept_l2, 0).len(),
        "kept_panel_l2_before_cm": mean(&l2(|s| &s.kept_l2, 0)),
        "kept_panel_l2_after_cm": mean(&l2(|s| &s.kept_l2, 1)),
        "changed_panels": l2(|s| &s.changed_l2, 0).len(),
        "changed_panel_l2_before_cm": mean(&l2(|s| &s.changed_l2, 0)),
        "changed_panel_l2_after_cm": mean(&l2(|s| &s.changed_l2, 1)),
    })
}

/// The results of pair number `pair`, in [`MODES`]' order: before (`before`, the source's
/// `scan` predicted as the app does), and after each way of personalizing towards `target`.
fn transfer(
    predictor: &PatternPredictor,
    (scan, before): (&EncodedScan, &PredictedPattern),
    pair: usize,
    target: &TestItem,
) -> Result<[TransferScore; MODES.len()]> {
    let from_active = Instruction::from_active(&before.active_slots());
    let said = |text: &str| -> Result<PredictedPattern> {
        let instruction = interpret(text).apply(&from_active);
        Ok(block_on(predictor.predict_instruction(
            scan,
            &instruction,
            no_pause,
        ))?)
    };
    let named = format!("make it a {}", everyday_name(&target.garment_type));
    let text = said(&named)?;
    let said_with = |clauses: Vec<String>| -> Result<PredictedPattern> {
        if clauses.is_empty() {
            Ok(text.clone())
        } else {
            said(&format!("{named}, {}", clauses.join(", ")))
        }
    };
    let text_lengths = said_with(measure_clauses(&text, target, &SAID_PARTS, false))?;
    let text_measures = said_with(measure_clauses(&text, target, &MEASURED_PARTS, true))?;
    // The drawing's own seed, apart from the pair's pick of target (seeded by the pair's number).
    let mut by_eye = ChaCha8Rng::seed_from_u64((pair as u64) | (1 << 32));
    let instruction = sketch_instruction(target, &mut by_eye);
    let sketch = block_on(predictor.predict_instruction(scan, &instruction, no_pause))?;
    let mut sketch_score = score(&sketch, &target.truth);
    sketch_score.fidelity = instruction
        .slots
        .iter()
        .enumerate()
        .filter_map(|(slot, state)| {
            let SlotState::Sketch(drawn) = state else {
                return None;
            };
            let (_, panel) = panels_by_slot(&sketch).find(|(s, _)| *s == slot)?;
            Some(silhouette_iou(panel, &silhouette_of_steps(&drawn.steps)))
        })
        .collect();
    Ok([
        score(before, &target.truth),
        score(&text, &target.truth),
        score(&text_lengths, &target.truth),
        score(&text_measures, &target.truth),
        sketch_score,
    ])
}

/// A row of the table: one way of personalizing over a group of pairs.
#[derive(Clone, Debug, Default, Serialize)]
struct TransferRow {
    /// Pairs in the group.
    pairs: usize,
    /// Mean over the pairs of their mean shape IoU (pairs sharing no slot left out).
    shape_iou: f64,
    /// Its median.
    shape_iou_median: f64,
    /// Pairs whose result has exactly the target's slots (%).
    right_slots_pct: f64,
    /// The target's slots missing from the result, per pair.
    missing_per_pair: f64,
    /// The result's slots the target lacks, per pair.
    extra_per_pair: f64,
    /// Mean IoU over every slot either side has, missing and extra ones scored 0.
    union_iou: f64,
    /// Median sketch fidelity over the sketched panels (sketch mode only).
    #[serde(skip_serializing_if = "Option::is_none")]
    sketch_fidelity_median: Option<f64>,
    /// Mean sketch fidelity.
    #[serde(skip_serializing_if = "Option::is_none")]
    sketch_fidelity_mean: Option<f64>,
    /// Sketched panels drawn.
    #[serde(skip_serializing_if = "Option::is_none")]
    sketched_panels: Option<usize>,
}

impl TransferRow {
    fn of(scores: &[&TransferScore]) -> TransferRow {
        let n = scores.len().max(1) as f64;
        let shapes: Vec<f64> = scores
            .iter()
            .map(|s| s.shape_iou)
            .filter(|v| v.is_finite())
            .collect();
        let fidelity: Vec<f64> = scores.iter().flat_map(|s| s.fidelity.clone()).collect();
        let shape_iou = shapes.iter().sum::<f64>() / shapes.len().max(1) as f64;
        let right = scores.iter().filter(|s| s.missing + s.extra == 0).count();
        TransferRow {
            pairs: scores.len(),
            shape_iou,
            shape_iou_median: median(&shapes).unwrap_or(f64::NAN),
            right_slots_pct: 100.0 * right as f64 / n,
            missing_per_pair: scores.iter().map(|s| s.missing).sum::<usize>() as f64 / n,
            extra_per_pair: scores.iter().map(|s| s.extra).sum::<usize>() as f64 / n,
            union_iou: scores.iter().map(|s| s.union_iou).sum::<f64>() / n,
            sketched_panels: (!fidelity.is_empty()).then_some(fidelity.len()),
            sketch_fidelity_mean: (!fidelity.is_empty())
                .then(|| fidelity.iter().sum::<f64>() / fidelity.len() as f64),
            sketch_fidelity_median: median(&fidelity),
        }
    }
}

/// The pairs: garment `p mod n` as the source of pair `p`, its target drawn (seeded by `p`)
/// among the garments of other types.
fn pairs(items: &[TestItem], count: usize) -> Vec<(usize, usize)> {
    (0..count)
        .filter_map(|p| {
            let source = p % items.len().max(1);
            let others: Vec<usize> = (0..items.len())
                .filter(|&j| items[j].garment_type != items[source].garment_type)
                .collect();
            let mut rng = ChaCha8Rng::seed_from_u64(p as u64);
            let pick = *others.get(rng.next_u64() as usize % others.len().max(1))?;
            Some((source, pick))
        })
        .collect()
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let predictor = load_predictor(args.weights.as_deref())?;
    let config = predictor.config().clone();
    let mut items = Vec::new();
    for split in &args.splits {
        for dir in split_items(&args.data, split)? {
            items.push(read_item(&dir, &config, args.scan_like)?);
        }
    }
    let pairs = pairs(&items, args.pairs);
    if pairs.is_empty() {
        anyhow::bail!(
            "no transfer pairs: the splits {:?} of {} need garments of two types or more",
            args.splits,
            args.data.display()
        );
    }
    let bar = ProgressBar::new(pairs.len() as u64);
    let mut scored: Vec<(bool, [TransferScore; MODES.len()])> = Vec::new();
    let (mut variants, mut no_variant) = (Vec::new(), 0);
    for (pair, &(source, target)) in pairs.iter().enumerate() {
        // The source's scan predicted as the app does, once for both tables.
        let (scan, before) = block_on(predictor.predict_cloud(&items[source].cloud, no_pause))
            .with_context(|| format!("predicting {source}"))?;
        let predicted = (&scan, &before);
        let scores = transfer(&predictor, predicted, pair, &items[target])
            .with_context(|| format!("the pair {source} -> {target}"))?;
        match sketch_variant(&predictor, predicted, pair, &items[source])
            .with_context(|| format!("the variant sketch of {source}"))?
        {
            Some(score) => variants.push(score),
            None => no_variant += 1,
        }
        let unseen = UNSEEN_TYPES.contains(&items[target].garment_type.as_str());
        scored.push((unseen, scores));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mut rows = serde_json::Map::new();
    for (group, keep) in [
        ("all", None),
        ("target_seen", Some(false)),
        ("target_unseen", Some(true)),
    ] {
        for (m, mode) in MODES.iter().enumerate() {
            let scores: Vec<&TransferScore> = scored
                .iter()
                .filter(|(unseen, _)| keep.is_none_or(|k| k == *unseen))
                .map(|(_, s)| &s[m])
                .collect();
            let row = TransferRow::of(&scores);
            rows.insert(format!("{group}/{mode}"), serde_json::to_value(row)?);
        }
    }
    print_table(&rows);
    let variant = variant_row(&variants, no_variant);
    print_variant_row(&variant);
    if let Some(path) = &args.json {
        let table = json!({
            "splits": args.splits, "garments": items.len(), "pairs": pairs.len(),
            "scan_like": args.scan_like, "rows": rows, "sketch_variant": variant,
        });
        fs::write(path, serde_json::to_string_pretty(&table)?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(rows: &serde_json::Map<String, Value>) {
    println!(
        "{:28} {:>5} {:>9} {:>8} {:>8} {:>8} {:>7} {:>9} {:>9}",
        "pairs/way", "n", "shapeIoU", "median", "slots", "missing", "extra", "unionIoU", "fidelity"
    );
    for (key, r) in rows {
        let f = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
        let fidelity = r["sketch_fidelity_median"]
            .as_f64()
            .map_or(String::new(), |v| format!("{v:.3}"));
        println!(
            "{key:28} {:>5} {:>9.3} {:>8.3} {:>7.1}% {:>8.2} {:>7.2} {:>9.3} {:>9}",
            r["pairs"],
            f("shape_iou"),
            f("shape_iou_median"),
            f("right_slots_pct"),
            f("missing_per_pair"),
            f("extra_per_pair"),
            f("union_iou"),
            fidelity
        );
    }
}

fn print_variant_row(row: &Value) {
    let f = |k: &str| row[k].as_f64().unwrap_or(f64::NAN);
    println!(
        "sketch_variant: {} pairs ({} without a variant); sketched panel shape IoU {:.3} -> {:.3}, \
         fidelity median {:.3}; Panel L2 of the {} panels not sketched that the variant keeps \
         {:.2} -> {:.2} cm, of the {} it changes too {:.2} -> {:.2} cm",
        row["pairs"],
        row["no_variant"],
        f("sketched_shape_iou_before"),
        f("sketched_shape_iou_after"),
        f("sketch_fidelity_median"),
        row["kept_panels"],
        f("kept_panel_l2_before_cm"),
        f("kept_panel_l2_after_cm"),
        row["changed_panels"],
        f("changed_panel_l2_before_cm"),
        f("changed_panel_l2_after_cm"),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::garment_sets::template_slot_set;
    use pattern::templates::GARMENT_TYPES;

    #[test]
    fn a_sleeve_s_variant_may_change_its_counterpart_and_the_panels_sewn_to_either() {
        let pattern =
            pattern::sampling::sample(&pattern::templates::template("tee").unwrap(), 5).unwrap();
        let truth: Vec<TruthPanel> = pattern
            .panels
            .iter()
            .map(|(name, panel)| TruthPanel {
                name: name.clone(),
                slot: pattern::classes::class_slot("tee", name).unwrap(),
                panel: panel.clone(),
            })
            .collect();
        let tee = TestItem {
            garment_type: "tee".into(),
            cloud: Vec::new(),
            truth: truth.clone(),
            truth_pattern: pattern,
            presence: Vec::new(),
            stitches: Vec::new(),
            sketches: Vec::new(),
        };
        let sleeve = truth.iter().find(|t| t.name == "lfsleeve").unwrap();
        let mut follow = may_follow(&tee, sleeve);
        follow.sort();
        assert_eq!(follow, ["front", "lbsleeve", "rbsleeve", "rfsleeve"]);
        let front = truth.iter().find(|t| t.name == "front").unwrap();
        let mut follow = may_follow(&tee, front);
        follow.sort();
        assert_eq!(follow, ["back", "lfsleeve", "rfsleeve"]);
    }

    #[test]
    fn every_garment_type_is_asked_for_by_its_everyday_name() {
        let tee = Instruction::from_active(&template_slot_set("tee").expect("the tee"));
        for garment_type in GARMENT_TYPES {
            let name = everyday_name(garment_type);
            let read = interpret(&format!("make it a {name}"));
            assert!(
                read.unknown.is_empty(),
                "{garment_type}: {:?}",
                read.unknown
            );
            let asked = read.apply(&tee).active();
            let want = template_slot_set(garment_type).expect("a template");
            assert_eq!(asked, want.to_vec(), "{garment_type}: {name:?}");
        }
    }
}
