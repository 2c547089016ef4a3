//! `tailor eval --data DIR --weights WEIGHTS [--json OUT]`: the evaluation table.
//!
//! For the seen and unseen test splits: Panel L2 (centred, and "placed": uncentred, where the
//! panels sit in 3D), #Panels (the right slot set), #Edges, Rot L2, Transl L2 and stitch
//! precision and recall, and the stitched edges' length mismatch (Seam: the worst stitch per
//! pattern, mean; SeamMax; ≤1mm: patterns whose every stitch matches to 1 mm), with each
//! garment's own panels prompted by text and by sketches of
//! their outlines, outlines from the masks and from the learned head; with every slot prompted
//! ("no instruction", the network alone deciding the panels); text prompts with learned outlines
//! per garment type too; the no-instruction rows before their seams are trued too
//! (`…/untrued`); the template-mean baseline beside them (`no_instruction/template_mean`: each
//! slot's mean training panel placed where the network puts the slot's panel); the unseen
//! garments' no-instruction row apart for the types whose slot sets transplants build and for
//! the one(s) nothing in training builds (`…:built_by_transplant`, `…:not_built_by_training`);
//! with `--drape-back`, each no-instruction prediction sewn and draped back and its Chamfer
//! distance to the input (see [`crate::drape_back`]); and the personalization Panel IoU of the paper's 6 transfer cases before
//! and after the prompt.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use futures_executor::block_on;
use indicatif::ProgressBar;
use model::inference::{Prompt, SlotPrompt};
use model::sketch_strokes::{jitter_polyline, outline_polyline, strokes_from_polyline};
use pattern::Pattern;
use pattern::templates::UNSEEN_TYPES;
use predict::{
    OutlineSource, PatternPredictor, PredictedPattern, RecognizedScan, no_pause,
    prediction_to_pattern, prediction_to_untrued_pattern,
};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use serde_json::{Value, json};
use training::example_loader::{load_example, read_points, split_items};
use training::scan_like::ScanLikeParams;
use training::transplant::built_by_training;

use crate::body_fit::template_slots;
use crate::drape_back::{DrapeBack, drape_back, median};
use crate::evaluation::{GarmentTruth, Tally, TruthPanel, panel_iou, read_truth};
use crate::predictor_weights::load_predictor;
use crate::template_mean::TemplateMeans;

/// Arguments of `tailor eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The dataset folder (from `tailor datagen`).
    #[arg(long)]
    data: PathBuf,
    /// The trained weights; the configuration is read from `<weights>.config.json` beside them.
    #[arg(long)]
    weights: PathBuf,
    /// Write the table as JSON here too.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Evaluate at most this many garments per split.
    #[arg(long)]
    limit: Option<usize>,
    /// The splits evaluated.
    #[arg(long, num_args = 1.., default_values_t = ["test_seen".to_string(), "test_unseen".to_string()])]
    splits: Vec<String>,
    /// The weights are the baseline's (`tailor train --baseline`), which takes no instruction:
    /// without one it predicts with every slot asked for (one view) and keeps the slots it is
    /// confident of, instead of the voted slot set asked for as an instruction.
    #[arg(long)]
    baseline: bool,
    /// Tally text prompts with learned outlines per garment type and slot too, as
    /// `text/learned:<type>/<slot>` (the panel figures only: no stitches, #Panels meaningless).
    #[arg(long)]
    by_slot: bool,
    /// Give the network scan-like clouds instead of the clean surface sample: arms lowered,
    /// partly seen, holes, noise and strays as in training (`training::scan_like`, upright so
    /// that the true placements hold), drawn from each garment's seed.
    #[arg(long)]
    scan_like: bool,
    /// Drape back each garment's no-instruction prediction (learned outlines), moved onto its
    /// T-pose body, and give the symmetric Chamfer distance (cm) to the cloud the network was
    /// given, the sleeves turned down to the arm angle that fits it: per split, `drape_back` in
    /// the JSON (median, mean, the medians with the arms in the T-pose and of the angles found,
    /// how many draped and passed); `drape_back_truth` beside it, the same for the garments'
    /// true patterns, the floor that scan-like input leaves the check.
    #[arg(long)]
    drape_back: bool,
}

/// One test garment read from the dataset.
pub(crate) struct TestItem {
    pub(crate) garment_type: String,
    pub(crate) cloud: Vec<[f32; 3]>,
    pub(crate) truth: Vec<TruthPanel>,
    /// The true pattern, stitches and all.
    pub(crate) truth_pattern: Pattern,
    pub(crate) presence: Vec<bool>,
    pub(crate) stitches: Vec<(usize, usize)>,
    pub(crate) sketches: Vec<Option<Vec<[f32; 3]>>>,
}

/// The transfer cases of the personalization table: (scan's type, prompted type).
const TRANSFERS: [(&str, &str); 6] = [
    ("jacket", "tee"),
    ("tee", "jacket"),
    ("jumpsuit", "dress"),
    ("dress", "jumpsuit"),
    ("jacket", "jacket_sleeveless"),
    ("jacket_sleeveless", "jacket"),
];

/// The prompt and outline source also tallied per garment type, as `text/learned:<type>`, and
/// with `--by-slot` per type and slot.
const BY_TYPE_KEY: &str = "text/learned";

/// The app's own row: no instruction, learned outlines; for the unseen types also tallied as
/// `…:built_by_transplant` and `…:not_built_by_training` (see [`training_reach_row`]).
const NO_INSTRUCTION_KEY: &str = "no_instruction/learned";

/// The outline source of the baseline row: each slot's mean training panel, placed by the
/// network (see [`TemplateMeans`]).
const TEMPLATE_MEAN_KEY: &str = "template_mean";

/// Mixed into each garment's seed for its scan-like cloud, so that it differs from the
/// garment's sketches' draws.
const SCAN_LIKE_SEED: u64 = 0x5CA4_11CE;

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let predictor = load_predictor(Some(&args.weights))?;
    let config = predictor.config().clone();
    let means = match TemplateMeans::from_training(&args.data) {
        Ok(means) if !means.is_empty() => Some(means),
        Ok(_) => None,
        Err(e) => {
            eprintln!("no template-mean row: the train split could not be read ({e:#})");
            None
        }
    };
    let mut table = serde_json::Map::new();
    let mut items_by_type: BTreeMap<String, Vec<TestItem>> = BTreeMap::new();
    for split in &args.splits {
        let mut dirs = split_items(&args.data, split)?;
        if let Some(limit) = args.limit {
            dirs.truncate(limit);
        }
        let bar = ProgressBar::new(dirs.len() as u64);
        let mut tallies: BTreeMap<String, Tally> = BTreeMap::new();
        let mut drapes = DrapeBackTally::default();
        let mut truth_drapes = DrapeBackTally::default();
        for dir in &dirs {
            let item = read_item(dir, &config, args.scan_like)?;
            if args.drape_back {
                truth_drapes.add(drape_back(
                    &item.truth_pattern,
                    &template_slots(&item.truth_pattern, &item.garment_type),
                    &item.cloud,
                ));
            }
            let recognized = block_on(predictor.recognize(&item.cloud, no_pause))?;
            let prompts = [
                ("text", Prompt::text(&to_array(&item.presence))),
                ("sketch", sketch_prompt(&item)),
                ("no_instruction", uninstructed(&recognized, args.baseline)),
            ];
            for (name, prompt) in &prompts {
                let prediction = block_on(predictor.predict(&recognized.scan, prompt))?.output;
                for (source_name, source) in [
                    ("mask", OutlineSource::Mask),
                    ("learned", OutlineSource::Learned),
                ] {
                    let pattern = prediction_to_pattern(prediction.clone(), prompt, source);
                    let key = format!("{name}/{source_name}");
                    if *name == "no_instruction"
                        && source == OutlineSource::Learned
                        && let Some(means) = &means
                    {
                        tallies
                            .entry(format!("{name}/{TEMPLATE_MEAN_KEY}"))
                            .or_default()
                            .add(
                                &means.applied_to(&pattern),
                                source,
                                &item.truth,
                                &item.stitches,
                            );
                    }
                    if *name == "no_instruction" {
                        let untrued =
                            prediction_to_untrued_pattern(prediction.clone(), prompt, source);
                        tallies.entry(format!("{key}/untrued")).or_default().add(
                            &untrued,
                            source,
                            &item.truth,
                            &item.stitches,
                        );
                    }
                    if key == NO_INSTRUCTION_KEY && args.drape_back {
                        drapes.add(drape_back(
                            &pattern.pattern,
                            &pattern.panel_slots,
                            &item.cloud,
                        ));
                    }
                    if key == NO_INSTRUCTION_KEY
                        && let Some(row) = training_reach_row(&item.garment_type)
                    {
                        tallies.entry(format!("{key}:{row}")).or_default().add(
                            &pattern,
                            source,
                            &item.truth,
                            &item.stitches,
                        );
                    }
                    if key == BY_TYPE_KEY {
                        let mut tally =
                            |name: String, truth: &[TruthPanel], stitches: &[(usize, usize)]| {
                                tallies
                                    .entry(format!("{key}:{name}"))
                                    .or_default()
                                    .add(&pattern, source, truth, stitches);
                            };
                        tally(item.garment_type.clone(), &item.truth, &item.stitches[..]);
                        if args.by_slot {
                            for t in &item.truth {
                                let slot = pattern::classes::CLASS_SLOTS[t.slot].0;
                                tally(
                                    format!("{}/{slot}", item.garment_type),
                                    std::slice::from_ref(t),
                                    &[],
                                );
                            }
                        }
                    }
                    tallies.entry(key).or_default().add(
                        &pattern,
                        source,
                        &item.truth,
                        &item.stitches,
                    );
                }
            }
            items_by_type
                .entry(item.garment_type.clone())
                .or_default()
                .push(item);
            bar.inc(1);
        }
        bar.finish_and_clear();
        let mut summaries: serde_json::Map<String, Value> = tallies
            .iter()
            .map(|(k, t)| {
                (
                    k.clone(),
                    serde_json::to_value(t.summary()).unwrap_or_default(),
                )
            })
            .collect();
        print_split(split, &summaries);
        if args.drape_back {
            let figures = drapes.summary();
            println!("drape-back of {NO_INSTRUCTION_KEY}: {}", drapes.describe());
            summaries.insert("drape_back".into(), figures);
            println!(
                "drape-back of the true patterns (the check's floor on this input): {}",
                truth_drapes.describe()
            );
            summaries.insert("drape_back_truth".into(), truth_drapes.summary());
        }
        table.insert(split.clone(), Value::Object(summaries));
    }
    table.insert("unseen_built_by_transplant".into(), training_reach());
    let personalization = personalize(&predictor, &items_by_type, args.baseline)?;
    print_personalization(&personalization);
    table.insert("personalization".into(), personalization);
    if let Some(path) = &args.json {
        fs::write(path, serde_json::to_string_pretty(&Value::Object(table))?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The drape-back figures of one split: each garment's Chamfer distance, and the drapes that
/// failed their checks or could not be sewn.
#[derive(Default)]
struct DrapeBackTally {
    chamfers_cm: Vec<f64>,
    t_pose_chamfers_cm: Vec<f64>,
    arm_angles_deg: Vec<f64>,
    failed_checks: usize,
    not_sewn: usize,
}

impl DrapeBackTally {
    /// Adds one garment's drape-back.
    fn add(&mut self, back: Result<DrapeBack>) {
        match back {
            Ok(back) => {
                self.chamfers_cm.extend(back.chamfer_cm);
                self.t_pose_chamfers_cm.extend(back.t_pose_chamfer_cm);
                self.arm_angles_deg
                    .extend(back.arm_angles_deg.map(|[l, r]| f64::from(l + r) / 2.0));
                self.failed_checks += usize::from(!back.passed);
            }
            Err(_) => self.not_sewn += 1,
        }
    }

    /// The JSON figures: median and mean Chamfer distance (cm), garments draped, drapes that
    /// failed the simulator's checks, predictions that could not be sewn.
    fn summary(&self) -> Value {
        let n = self.chamfers_cm.len();
        json!({
            "median_chamfer_cm": median(&self.chamfers_cm),
            "mean_chamfer_cm": (n > 0).then(|| self.chamfers_cm.iter().sum::<f64>() / n as f64),
            "median_t_pose_chamfer_cm": median(&self.t_pose_chamfers_cm),
            "median_arm_angle_deg": median(&self.arm_angles_deg),
            "draped": n,
            "failed_checks": self.failed_checks,
            "not_sewn": self.not_sewn,
        })
    }

    /// One line for the terminal.
    fn describe(&self) -> String {
        let median_cm = |v: &[f64]| median(v).map_or("none".into(), |m| format!("{m:.2} cm"));
        let (median, t_pose) = (
            median_cm(&self.chamfers_cm),
            median_cm(&self.t_pose_chamfers_cm),
        );
        format!(
            "median Chamfer distance {median} ({t_pose} with the arms in the T-pose) over {} garments ({} failed the drape checks, {} could not be sewn)",
            self.chamfers_cm.len(),
            self.failed_checks,
            self.not_sewn
        )
    }
}

/// The row an unseen type's garments are tallied in besides their split's: whether one part
/// transplant of the seen types' garments builds its slot set (`training::transplant`), so that
/// training shows the network its panel set, or nothing does; `None` for a seen type.
fn training_reach_row(garment_type: &str) -> Option<&'static str> {
    if !UNSEEN_TYPES.contains(&garment_type) {
        return None;
    }
    Some(match built_by_training(garment_type)? {
        true => "built_by_transplant",
        false => "not_built_by_training",
    })
}

/// Which unseen types' slot sets training builds by transplants, printed and kept in the JSON.
fn training_reach() -> Value {
    let reach: serde_json::Map<String, Value> = UNSEEN_TYPES
        .iter()
        .map(|t| (t.to_string(), json!(built_by_training(t).unwrap_or(false))))
        .collect();
    let list = |built: bool| -> Vec<&str> {
        UNSEEN_TYPES
            .iter()
            .copied()
            .filter(|t| built_by_training(t) == Some(built))
            .collect()
    };
    println!(
        "\nunseen types whose slot sets training builds by transplants: {}; not built: {}",
        list(true).join(", "),
        list(false).join(", ")
    );
    Value::Object(reach)
}

/// The prompt of a prediction without instruction: the voted slots asked for, or every slot
/// for the baseline.
fn uninstructed(recognized: &RecognizedScan, baseline: bool) -> Prompt {
    if baseline {
        Prompt::all_text()
    } else {
        recognized.prompt()
    }
}

fn to_array(flags: &[bool]) -> [bool; model::SLOT_COUNT] {
    let mut out = [false; model::SLOT_COUNT];
    for (o, f) in out.iter_mut().zip(flags) {
        *o = *f;
    }
    out
}

/// Sketch prompts drawn from the garment's own outlines, text where a slot has none.
fn sketch_prompt(item: &TestItem) -> Prompt {
    Prompt {
        slots: (0..model::SLOT_COUNT)
            .map(|slot| match (&item.sketches[slot], item.presence[slot]) {
                (Some(strokes), true) => SlotPrompt::Sketch(strokes.clone()),
                (None, true) => SlotPrompt::Text,
                _ => SlotPrompt::Inactive,
            })
            .collect(),
    }
}

/// Reads a test garment: its cloud in cm, its ground-truth panels by slot, its stitches as the
/// network's flat edge indices, and a seeded sketch of each panel.
pub(crate) fn read_item(
    dir: &Path,
    config: &model::network::PersonalTailorConfig,
    scan_like: bool,
) -> Result<TestItem> {
    let example = load_example(dir, config)?;
    let points_file = read_points(dir)?;
    let GarmentTruth {
        garment_type,
        panels: truth,
        seed,
        pattern: truth_pattern,
    } = read_truth(dir)?;
    let outline = example.outline.as_ref();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut random = || training::training_set::uniform(&mut rng);
    let sketches = (0..model::SLOT_COUNT)
        .map(|slot| {
            let outline = outline?;
            let e = outline.edge_mask.len() / model::SLOT_COUNT;
            let polyline = outline_polyline(
                &outline.edges[slot * e * 4..(slot + 1) * e * 4],
                &outline.edge_mask[slot * e..(slot + 1) * e],
            );
            strokes_from_polyline(&jitter_polyline(&polyline, &mut random))
        })
        .collect();
    let mut cloud: Vec<[f32; 3]> = points_file
        .cloud
        .points
        .iter()
        .map(|p| p.to_array())
        .collect();
    if scan_like {
        let params = ScanLikeParams::default().upright();
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ SCAN_LIKE_SEED);
        cloud =
            training::scan_like::scan_like(&cloud, &points_file.slots, &params, &mut rng).points;
    }
    Ok(TestItem {
        garment_type,
        cloud,
        truth,
        truth_pattern,
        presence: example.presence.clone(),
        stitches: example.outline.map(|o| o.stitches).unwrap_or_default(),
        sketches,
    })
}

/// Panel IoU before (no instruction) and after the prompt (the target type's slots by text,
/// or by sketches of a target garment's panels) for each transfer case, up to 10 scans each.
fn personalize(
    predictor: &PatternPredictor,
    items_by_type: &BTreeMap<String, Vec<TestItem>>,
    baseline: bool,
) -> Result<Value> {
    let mut cases = serde_json::Map::new();
    let mut means = [0.0f64; 3];
    let mut counted = 0usize;
    for (from, to) in TRANSFERS {
        let (Some(scans), Some(targets)) = (items_by_type.get(from), items_by_type.get(to)) else {
            continue;
        };
        let mut sums = [0.0f64; 3];
        let count = scans.len().min(10);
        for (index, item) in scans.iter().take(count).enumerate() {
            let target = &targets[index % targets.len()];
            let recognized = block_on(predictor.recognize(&item.cloud, no_pause))?;
            let predict = |prompt: &Prompt| -> Result<PredictedPattern> {
                Ok(block_on(predictor.predict(&recognized.scan, prompt))?)
            };
            let before = predict(&uninstructed(&recognized, baseline))?;
            let text = predict(&Prompt::text(&to_array(&target.presence)))?;
            let sketch = predict(&sketch_prompt(target))?;
            for (sum, p) in sums.iter_mut().zip([&before, &text, &sketch]) {
                *sum += panel_iou(p, &target.truth);
            }
        }
        let [before, text, sketch] = sums.map(|s| s / count.max(1) as f64);
        cases.insert(
            format!("{from}->{to}"),
            json!({"scans": count, "before": before, "after_text": text, "after_sketch": sketch}),
        );
        for (m, v) in means.iter_mut().zip([before, text, sketch]) {
            *m += v;
        }
        counted += 1;
    }
    let [before, text, sketch] = means.map(|m| m / counted.max(1) as f64);
    Ok(json!({
        "cases": cases,
        "mean": {"before": before, "after_text": text, "after_sketch": sketch},
    }))
}

fn print_split(split: &str, summaries: &serde_json::Map<String, Value>) {
    println!("\n{split}");
    println!(
        "{:38} {:>6} {:>9} {:>8} {:>8} {:>8} {:>7} {:>9} {:>7} {:>7} {:>7} {:>7} {:>7} {:>6}",
        "prompt/outline",
        "n",
        "PanelL2",
        "placed",
        "#Panels",
        "#Edges",
        "RotL2",
        "TranslL2",
        "St.P",
        "St.R",
        "source",
        "Seam",
        "SeamMax",
        "≤1mm"
    );
    for (key, s) in summaries {
        let f = |k: &str| s[k].as_f64().unwrap_or(f64::NAN);
        println!(
            "{key:38} {:>6} {:>9.2} {:>8.2} {:>7.1}% {:>7.1}% {:>7.3} {:>9.2} {:>6.1}% {:>6.1}% {:>6.1}% {:>7.2} {:>7.2} {:>5.0}%",
            s["patterns"],
            f("panel_l2_cm"),
            f("placed_panel_l2_cm"),
            f("panels_pct"),
            f("edges_pct"),
            f("rotation_l2"),
            f("translation_l2_cm"),
            f("stitch_precision_pct"),
            f("stitch_recall_pct"),
            f("from_requested_source_pct"),
            f("seam_mismatch_cm"),
            f("seam_mismatch_max_cm"),
            f("seams_within_1mm_pct")
        );
    }
}

fn print_personalization(value: &Value) {
    println!("\npersonalization Panel IoU (before -> after text / after sketch)");
    if let Some(cases) = value["cases"].as_object() {
        for (case, v) in cases {
            println!(
                "{case:32} {:.3} -> {:.3} / {:.3}",
                v["before"].as_f64().unwrap_or(0.0),
                v["after_text"].as_f64().unwrap_or(0.0),
                v["after_sketch"].as_f64().unwrap_or(0.0)
            );
        }
    }
    let m = &value["mean"];
    println!(
        "{:32} {:.3} -> {:.3} / {:.3}",
        "mean",
        m["before"].as_f64().unwrap_or(0.0),
        m["after_text"].as_f64().unwrap_or(0.0),
        m["after_sketch"].as_f64().unwrap_or(0.0)
    );
}
