//! `tailor frames --data DIR [--splits S...] [--limit N] [--weights W.bpk] [--json OUT]`: how
//! much the frame a file is given in changes its prediction.
//!
//! Each garment's true pattern is draped on its T-pose body and written as a .glb in metres,
//! Y up, front towards +Z (the canonical file), and again in other units (cm, mm, inches), with
//! Z up, and turned about the vertical (see [`VARIANTS`]). Every file goes the app's way: the
//! reader decides its frame, the network votes the panels with no instruction. Per variant, the
//! share of garments with the canonical file's slot set, the share with the true slot set, the
//! mean Panel L2 (centred, cm) and its difference from the canonical file's, garment by garment.

use std::collections::BTreeMap;
use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use drape::body::{BodyPose, body_for};
use drape::drape::{DrapeParams, drape};
use drape::glb::write_glb;
use drape::{TriMesh, Vec3};
use indicatif::ProgressBar;
use pattern::metrics::panel_l2;
use predict::{PredictedPattern, SAMPLING_SEED};
use scan_import::{FrameChoice, read_scan_as};
use serde::Serialize;
use serde_json::{Value, json};
use training::example_loader::split_items;

use super::predict::predict_mesh;
use crate::evaluation::{TruthPanel, read_truth};
use crate::predictor_weights::load_predictor;

/// Arguments of `tailor frames`.
#[derive(clap::Args)]
pub struct Args {
    /// The dataset folder (from `tailor datagen`).
    #[arg(long)]
    data: PathBuf,
    /// The splits whose garments are used.
    #[arg(long, num_args = 1.., default_values_t = ["valid".to_string(), "valid_unseen".to_string()])]
    splits: Vec<String>,
    /// Use at most this many garments per split.
    #[arg(long)]
    limit: Option<usize>,
    /// Other trained weights; the committed weights, built into `tailor`, by default.
    #[arg(long)]
    weights: Option<PathBuf>,
    /// Write the table as JSON here too.
    #[arg(long)]
    json: Option<PathBuf>,
}

/// One way of writing a garment's file.
#[derive(Clone, Copy, Debug)]
pub struct Variant {
    /// Its name in the table.
    pub name: &'static str,
    /// The file's units in a metre (glTF's own is 1).
    pub per_metre: f32,
    /// Whether +Z is up (and the front towards −Y) instead of +Y.
    pub z_up: bool,
    /// The turn about the vertical, degrees, right-handed about up.
    pub yaw_deg: f32,
}

/// The canonical file first, then the variants measured against it.
pub const VARIANTS: [Variant; 11] = [
    variant("m, Y up (canonical)", 1.0, false, 0.0),
    variant("cm", 100.0, false, 0.0),
    variant("mm", 1000.0, false, 0.0),
    variant("inches", 100.0 / 2.54, false, 0.0),
    variant("Z up", 1.0, true, 0.0),
    variant("cm, Z up", 100.0, true, 0.0),
    variant("yaw 35°", 1.0, false, 35.0),
    variant("yaw 90°", 1.0, false, 90.0),
    variant("yaw -60°", 1.0, false, -60.0),
    variant("yaw 180°", 1.0, false, 180.0),
    variant("mm, Z up, yaw 120°", 1000.0, true, 120.0),
];

const fn variant(name: &'static str, per_metre: f32, z_up: bool, yaw_deg: f32) -> Variant {
    Variant {
        name,
        per_metre,
        z_up,
        yaw_deg,
    }
}

/// A Panel L2 difference from the canonical file's at most this (cm) counts as the same.
const SAME_L2_CM: f64 = 0.5;

impl Variant {
    /// `cloth` (cm, Y up, front +Z) moved into this variant's frame, still in cm per unit of
    /// the file: [`write_glb`] divides by 100, so a point `per_metre` times further out reads
    /// as that many file units a metre.
    pub fn apply(&self, mesh: &TriMesh) -> TriMesh {
        let (sin, cos) = self.yaw_deg.to_radians().sin_cos();
        let positions = mesh
            .positions
            .iter()
            .map(|p| {
                // Right-handed turn about +Y, then Y up → Z up (up becomes +Z, front +Z → −Y).
                let (x, z) = (p.x * cos + p.z * sin, -p.x * sin + p.z * cos);
                let turned = if self.z_up {
                    Vec3::new(x, -z, p.y)
                } else {
                    Vec3::new(x, p.y, z)
                };
                turned * self.per_metre
            })
            .collect();
        TriMesh {
            positions,
            triangles: mesh.triangles.clone(),
        }
    }
}

/// What one variant gave over the garments.
#[derive(Clone, Debug, Default, Serialize)]
struct VariantFigures {
    /// Garments tried.
    garments: usize,
    /// Files the reader refused.
    refused: usize,
    /// Garments with the canonical file's slot set (%).
    same_set_pct: f64,
    /// Garments with the true slot set (%).
    right_set_pct: f64,
    /// Mean Panel L2 over the garments' matched panels (cm).
    panel_l2_cm: f64,
    /// Mean |Panel L2 − the canonical file's| per garment (cm).
    l2_change_cm: f64,
    /// The largest such change (cm).
    l2_change_max_cm: f64,
    /// Garments with the canonical set and Panel L2 within 0.5 cm of it (%).
    same_pct: f64,
    /// How the reader described the frames, and how often.
    frames: BTreeMap<String, usize>,
}

/// One file's prediction: its slot set and Panel L2 against the truth.
#[derive(Clone, Debug, PartialEq)]
struct Outcome {
    slots: Vec<usize>,
    right_set: bool,
    panel_l2_cm: f64,
}

/// `predicted`'s slot set and mean Panel L2 over the true panels it has (NaN for none).
fn outcome(predicted: &PredictedPattern, truth: &[TruthPanel]) -> Outcome {
    let mut slots: Vec<usize> = predicted.panel_slots.iter().map(|(_, s)| *s).collect();
    slots.sort_unstable();
    let mut true_slots: Vec<usize> = truth.iter().map(|t| t.slot).collect();
    true_slots.sort_unstable();
    let l2s: Vec<f64> = truth
        .iter()
        .filter_map(|t| {
            let (name, _) = predicted.panel_slots.iter().find(|(_, s)| *s == t.slot)?;
            Some(panel_l2(predicted.pattern.panels.get(name)?, &t.panel))
        })
        .collect();
    Outcome {
        right_set: slots == true_slots,
        slots,
        panel_l2_cm: if l2s.is_empty() {
            f64::NAN
        } else {
            l2s.iter().sum::<f64>() / l2s.len() as f64
        },
    }
}

/// Sums for one variant.
#[derive(Default)]
struct VariantTally {
    figures: VariantFigures,
    same_set: usize,
    right_set: usize,
    l2_sum: f64,
    l2_count: usize,
    change_sum: f64,
    change_count: usize,
    same: usize,
}

impl VariantTally {
    fn add(&mut self, outcome: Option<&Outcome>, canonical: Option<&Outcome>) {
        self.figures.garments += 1;
        let Some(outcome) = outcome else {
            self.figures.refused += 1;
            return;
        };
        self.right_set += usize::from(outcome.right_set);
        if outcome.panel_l2_cm.is_finite() {
            self.l2_sum += outcome.panel_l2_cm;
            self.l2_count += 1;
        }
        let Some(canonical) = canonical else { return };
        let same_set = outcome.slots == canonical.slots;
        self.same_set += usize::from(same_set);
        let change = (outcome.panel_l2_cm - canonical.panel_l2_cm).abs();
        if change.is_finite() {
            self.change_sum += change;
            self.change_count += 1;
            self.figures.l2_change_max_cm = self.figures.l2_change_max_cm.max(change);
        }
        self.same += usize::from(same_set && change <= SAME_L2_CM);
    }

    fn figures(mut self) -> VariantFigures {
        let share = |n: usize, of: usize| 100.0 * n as f64 / of.max(1) as f64;
        let garments = self.figures.garments;
        self.figures.same_set_pct = share(self.same_set, garments);
        self.figures.right_set_pct = share(self.right_set, garments);
        self.figures.same_pct = share(self.same, garments);
        self.figures.panel_l2_cm = self.l2_sum / self.l2_count.max(1) as f64;
        self.figures.l2_change_cm = self.change_sum / self.change_count.max(1) as f64;
        self.figures
    }
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let predictor = load_predictor(args.weights.as_deref())?;
    let mut dirs = Vec::new();
    for split in &args.splits {
        let mut items = split_items(&args.data, split)?;
        if let Some(limit) = args.limit {
            items.truncate(limit);
        }
        dirs.extend(items);
    }
    let mut tallies: Vec<VariantTally> = VARIANTS.iter().map(|_| VariantTally::default()).collect();
    let bar = ProgressBar::new(dirs.len() as u64);
    for dir in &dirs {
        let truth = read_truth(dir)?;
        let body = body_for(&truth.pattern, BodyPose::TPose);
        let draped = drape(&truth.pattern, body, &DrapeParams::default())
            .with_context(|| format!("{}: draping its pattern", dir.display()))?;
        let outcomes: Vec<Option<(Outcome, String)>> = VARIANTS
            .iter()
            .map(|v| {
                let mut cloth = draped.cloth.clone();
                cloth.mesh = v.apply(&cloth.mesh);
                let mesh = read_scan_as(&write_glb(&cloth), &FrameChoice::default()).ok()?;
                let predicted = predict_mesh(&predictor, &mesh, SAMPLING_SEED, None, &[])
                    .ok()?
                    .predicted;
                Some((outcome(&predicted, &truth.panels), mesh.frame.describe()))
            })
            .collect();
        let canonical = outcomes[0].as_ref().map(|(o, _)| o);
        for (tally, outcome) in tallies.iter_mut().zip(&outcomes) {
            tally.add(outcome.as_ref().map(|(o, _)| o), canonical);
            if let Some((_, frame)) = outcome {
                *tally.figures.frames.entry(frame.clone()).or_default() += 1;
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    let figures: Vec<VariantFigures> = tallies.into_iter().map(VariantTally::figures).collect();
    print_table(&figures);
    if let Some(path) = &args.json {
        let rows: serde_json::Map<String, Value> = VARIANTS
            .iter()
            .zip(&figures)
            .map(|(v, f)| {
                (
                    v.name.to_string(),
                    serde_json::to_value(f).unwrap_or_default(),
                )
            })
            .collect();
        let table = json!({"splits": args.splits, "garments": dirs.len(), "variants": rows});
        fs::write(path, serde_json::to_string_pretty(&table)?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(figures: &[VariantFigures]) {
    println!(
        "{:22} {:>5} {:>7} {:>9} {:>9} {:>8} {:>8} {:>8} {:>9}",
        "file", "n", "refused", "same set", "true set", "PanelL2", "ΔL2", "ΔL2 max", "same"
    );
    for (v, f) in VARIANTS.iter().zip(figures) {
        println!(
            "{:22} {:>5} {:>7} {:>8.1}% {:>8.1}% {:>8.2} {:>8.2} {:>8.2} {:>8.1}%",
            v.name,
            f.garments,
            f.refused,
            f.same_set_pct,
            f.right_set_pct,
            f.panel_l2_cm,
            f.l2_change_cm,
            f.l2_change_max_cm,
            f.same_pct
        );
        let frames: Vec<String> = f.frames.iter().map(|(k, n)| format!("{k} ({n})")).collect();
        println!("{:22} read as: {}", "", frames.join("; "));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_point(p: Vec3) -> TriMesh {
        TriMesh {
            positions: vec![p],
            triangles: Vec::new(),
        }
    }

    #[test]
    fn z_up_takes_up_to_z_and_the_front_to_minus_y() {
        let moved = variant("", 1.0, true, 0.0).apply(&one_point(Vec3::new(1.0, 2.0, 3.0)));
        assert_eq!(moved.positions[0], Vec3::new(1.0, -3.0, 2.0));
    }

    #[test]
    fn a_quarter_yaw_turns_the_front_onto_plus_x_and_units_scale() {
        // A right-handed quarter turn about +Y takes +Z (the front) to +X.
        let moved = variant("", 10.0, false, 90.0).apply(&one_point(Vec3::new(0.0, 1.0, 1.0)));
        let p = moved.positions[0];
        assert!((p.x - 10.0).abs() < 1e-5 && (p.y - 10.0).abs() < 1e-5 && p.z.abs() < 1e-5);
    }
}
