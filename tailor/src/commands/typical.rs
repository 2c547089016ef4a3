//! `tailor typical --data DIR [--split S] [--per-slot N] --out FILE`: each class slot's typical
//! panel in each garment type of a dataset, written as the predict crate's typical outlines file
//! (`predict/src/typical_outlines.json`, the format documented in `predict`'s
//! `typical_outline` module). A slot's typical outline in a type is its medoid: of the type's
//! first N outlines of the slot in the split, each scaled into the unit box, the one whose mean
//! IoU with the others is highest (a real panel's outline, which an average of outlines with
//! different corners is not), kept with its corners; its typical size is the median width and
//! height of all of them.

use std::collections::BTreeMap;
use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use kurbo::Point;
use kurbo::Size;
use pattern::classes::PANEL_CLASS_COUNT;
use pattern::geometry::{points_bounds, polygon_contains};
use predict::{TypicalOutlines, TypicalPanel};
use training::example_loader::split_items;

use super::slotted_panels;
use crate::drape_back::median;

/// Arguments of `tailor typical`.
#[derive(clap::Args)]
pub struct Args {
    /// The dataset folder (from `tailor datagen`).
    #[arg(long)]
    data: PathBuf,
    /// The split whose garments count.
    #[arg(long, default_value = "train")]
    split: String,
    /// How many outlines of each slot and type the medoid is chosen among (the split's first).
    #[arg(long, default_value_t = 200)]
    per_slot: usize,
    /// Where to write the outlines.
    #[arg(long)]
    out: PathBuf,
}

/// One slot's panels of one garment type, as gathered from the split.
#[derive(Clone, Debug, Default)]
struct Gathered {
    /// The first outlines, in the unit box.
    outlines: Vec<Vec<Point>>,
    /// Each outline's corners: the index where each of its panel's edges starts.
    corners: Vec<Vec<usize>>,
    /// Every panel's width and height (cm).
    widths: Vec<f64>,
    heights: Vec<f64>,
}

/// Cells a side of the grid on which outlines are compared.
const GRID: usize = 48;

/// How finely (cm) a panel's curves are flattened into its outline.
const FLATTEN_CM: f64 = 0.1;

/// `points` scaled into the unit box centred on the origin.
fn in_unit_box(points: &[Point]) -> Vec<Point> {
    let r = points_bounds(points);
    let (w, h) = (r.width().max(1e-9), r.height().max(1e-9));
    let c = r.center().to_vec2();
    points
        .iter()
        .map(|p| {
            let d = *p - c;
            Point::new(d.x / w, d.y / h)
        })
        .collect()
}

/// The cells of the unit box's grid that `outline` covers, one bit each. The medoid compares
/// every pair of a group's outlines, so each is rasterized once here rather than per pair as
/// `pattern::sketch_fit::shape_iou` does (200 outlines: 20,000 pairs).
fn covered_cells(outline: &[Point]) -> Vec<u64> {
    let mut bits = vec![0u64; (GRID * GRID).div_ceil(64)];
    for row in 0..GRID {
        for col in 0..GRID {
            let centre = |i: usize| (i as f64 + 0.5) / GRID as f64 - 0.5;
            if polygon_contains(outline, Point::new(centre(col), centre(row))) {
                let k = row * GRID + col;
                bits[k / 64] |= 1 << (k % 64);
            }
        }
    }
    bits
}

/// The intersection over union of two covered-cell sets.
fn cells_iou(a: &[u64], b: &[u64]) -> f64 {
    let (mut both, mut either) = (0u32, 0u32);
    for (x, y) in a.iter().zip(b) {
        both += (x & y).count_ones();
        either += (x | y).count_ones();
    }
    if either == 0 {
        0.0
    } else {
        f64::from(both) / f64::from(either)
    }
}

/// The index of the outline whose mean IoU with the others is highest.
fn medoid(outlines: &[Vec<Point>]) -> Option<usize> {
    let cells: Vec<Vec<u64>> = outlines.iter().map(|o| covered_cells(o)).collect();
    let score = |i: usize| -> f64 { cells.iter().map(|c| cells_iou(&cells[i], c)).sum() };
    (0..outlines.len())
        .map(|i| (i, score(i)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    // Per slot and garment type: the outlines the medoid is chosen among, and every size.
    let mut by_slot: Vec<BTreeMap<String, Gathered>> = vec![BTreeMap::new(); PANEL_CLASS_COUNT];
    for dir in split_items(&args.data, &args.split)? {
        let (garment_type, panels) = slotted_panels(&dir)?;
        for (slot, panel) in panels {
            let Some(types) = by_slot.get_mut(slot) else {
                continue;
            };
            let gathered = types.entry(garment_type.clone()).or_default();
            let (outline, corners) = panel.flatten_with_corners(FLATTEN_CM);
            let r = points_bounds(&outline);
            gathered.widths.push(r.width());
            gathered.heights.push(r.height());
            if gathered.outlines.len() < args.per_slot {
                gathered.corners.push(corners);
                gathered.outlines.push(in_unit_box(&outline));
            }
        }
    }
    if by_slot.iter().all(BTreeMap::is_empty) {
        anyhow::bail!(
            "the split {:?} of {} has no panels",
            args.split,
            args.data.display()
        );
    }
    let dataset = args.data.file_name().map_or_else(
        || args.data.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let outlines = TypicalOutlines {
        source: format!(
            "tailor typical --data {dataset} --split {} --per-slot {}",
            args.split, args.per_slot
        ),
        slots: by_slot
            .iter()
            .map(|types| {
                types
                    .iter()
                    .filter_map(|(garment_type, g)| {
                        let m = medoid(&g.outlines)?;
                        Some(TypicalPanel {
                            garment_type: garment_type.clone(),
                            outline: g.outlines[m].clone(),
                            corners: g.corners[m].clone(),
                            size_cm: Size::new(median(&g.widths)?, median(&g.heights)?),
                        })
                    })
                    .collect()
            })
            .collect(),
    };
    for (slot, types) in by_slot.iter().enumerate() {
        let counts: Vec<String> = types
            .iter()
            .map(|(t, g)| format!("{t} {}", g.widths.len()))
            .collect();
        println!("slot {slot:2}: {}", counts.join(", "));
    }
    fs::write(&args.out, outlines.to_json())
        .with_context(|| format!("writing {}", args.out.display()))?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(side: f64) -> Vec<Point> {
        [(0.0, 0.0), (side, 0.0), (side, side), (0.0, side)]
            .map(|(x, y)| Point::new(x, y))
            .to_vec()
    }

    #[test]
    fn the_medoid_is_the_outline_most_like_the_others() {
        // Two rectangles' shapes and one triangle: the rectangle 40 × 60 cm and its double are
        // the same shape in the unit box, the triangle covers half of it.
        let rectangle = vec![
            Point::new(0.0, 0.0),
            Point::new(40.0, 0.0),
            Point::new(40.0, 60.0),
            Point::new(0.0, 60.0),
        ];
        let double: Vec<Point> = rectangle
            .iter()
            .map(|p| (p.to_vec2() * 2.0).to_point())
            .collect();
        let triangle = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ];
        let outlines: Vec<Vec<Point>> = [triangle, rectangle, double]
            .iter()
            .map(|o| in_unit_box(o))
            .collect();
        let chosen = medoid(&outlines).unwrap();
        assert_eq!(outlines[chosen], outlines[1]);
        let full = covered_cells(&in_unit_box(&square(3.0)));
        let half = covered_cells(&outlines[0]);
        let iou = cells_iou(&full, &half);
        // The triangle covers the cells below the diagonal: about half.
        assert!((iou - 0.5).abs() < 0.03, "{iou}");
    }
}
