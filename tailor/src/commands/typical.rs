//! `tailor typical --data DIR [--split S] [--per-slot N] --out FILE`: each class slot's typical
//! outline among a dataset's garments, written as the predict crate's typical outlines file
//! (`predict/src/typical_outlines.json`, the format documented in `predict`'s
//! `typical_outline` module). A slot's typical outline is its medoid: of the slot's first N
//! outlines in the split, each scaled into the unit box, the one whose mean IoU with the others
//! is highest (a real panel's outline, which an average of outlines with different corners is
//! not); its typical size is the median width and height of all the slot's panels in the split.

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
    /// How many outlines of each slot the medoid is chosen among (the split's first).
    #[arg(long, default_value_t = 200)]
    per_slot: usize,
    /// Where to write the outlines.
    #[arg(long)]
    out: PathBuf,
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

/// The cells of the unit box's grid that `outline` covers, one bit each.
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

/// The outline whose mean IoU with the others is highest.
fn medoid(outlines: &[Vec<Point>]) -> Option<Vec<Point>> {
    let cells: Vec<Vec<u64>> = outlines.iter().map(|o| covered_cells(o)).collect();
    let score = |i: usize| -> f64 { cells.iter().map(|c| cells_iou(&cells[i], c)).sum() };
    (0..outlines.len())
        .map(|i| (i, score(i)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| outlines[i].clone())
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let mut by_slot: Vec<Vec<Vec<Point>>> = vec![Vec::new(); PANEL_CLASS_COUNT];
    let mut sizes: Vec<(Vec<f64>, Vec<f64>)> = vec![Default::default(); PANEL_CLASS_COUNT];
    for dir in split_items(&args.data, &args.split)? {
        for (slot, panel) in slotted_panels(&dir)? {
            let (Some(outlines), Some((widths, heights))) =
                (by_slot.get_mut(slot), sizes.get_mut(slot))
            else {
                continue;
            };
            let outline = panel.flatten(FLATTEN_CM);
            let r = points_bounds(&outline);
            widths.push(r.width());
            heights.push(r.height());
            if outlines.len() < args.per_slot {
                outlines.push(in_unit_box(&outline));
            }
        }
    }
    if by_slot.iter().all(Vec::is_empty) {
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
            .zip(&sizes)
            .map(|(outlines, (widths, heights))| {
                Some(TypicalPanel {
                    outline: medoid(outlines)?,
                    size_cm: Size::new(median(widths)?, median(heights)?),
                })
            })
            .collect(),
    };
    for (slot, outlines) in by_slot.iter().enumerate() {
        println!("slot {slot:2}: the medoid of {} outlines", outlines.len());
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
        assert_eq!(chosen, outlines[1]);
        let full = covered_cells(&in_unit_box(&square(3.0)));
        let half = covered_cells(&outlines[0]);
        let iou = cells_iou(&full, &half);
        // The triangle covers the cells below the diagonal: about half.
        assert!((iou - 0.5).abs() < 0.03, "{iou}");
    }
}
