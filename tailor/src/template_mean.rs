//! The template-mean baseline of `tailor eval`: each slot's mean training panel in place of the
//! network's outline, placed where the network puts that slot's panel, so that the table shows
//! what the network's outlines add over knowing only which panels a garment has.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::Result;
use kurbo::{Point, Vec2};
use pattern::Panel;
use predict::PredictedPattern;
use training::example_loader::split_items;

use crate::commands::slotted_panels;

/// Each slot's mean panel outline, centred on its bounding box.
#[derive(Clone, Debug, Default)]
pub struct TemplateMeans {
    loops: BTreeMap<usize, Vec<Point>>,
}

/// The loop points of `panel`, centred on their bounding box.
fn centred_loop(panel: &Panel) -> Vec<Point> {
    let centre = panel.bounding_box().center().to_vec2();
    panel
        .loop_points()
        .into_iter()
        .map(|p| p - centre)
        .collect()
}

impl TemplateMeans {
    /// The means over the panels of the `train` split of the dataset in `data_dir`: for each
    /// slot, the loops with the slot's most common vertex count, averaged vertex by vertex
    /// (datagen starts every loop at its lower-left vertex and runs it counter-clockwise).
    pub fn from_training(data_dir: &Path) -> Result<Self> {
        let mut by_slot: BTreeMap<usize, BTreeMap<usize, Vec<Vec<Point>>>> = BTreeMap::new();
        for dir in split_items(data_dir, "train")? {
            for (slot, panel) in slotted_panels(&dir)?.1 {
                let points = centred_loop(&panel);
                by_slot
                    .entry(slot)
                    .or_default()
                    .entry(points.len())
                    .or_default()
                    .push(points);
            }
        }
        let loops = by_slot
            .into_iter()
            .filter_map(|(slot, by_count)| {
                let (_, group) = by_count.into_iter().max_by_key(|(_, g)| g.len())?;
                let n = group.first()?.len();
                let mean = (0..n)
                    .map(|i| {
                        let sum = group.iter().fold(Vec2::ZERO, |s, l| s + l[i].to_vec2());
                        (sum / group.len() as f64).to_point()
                    })
                    .collect();
                Some((slot, mean))
            })
            .collect();
        Ok(TemplateMeans { loops })
    }

    /// Whether no slot has a mean panel.
    pub fn is_empty(&self) -> bool {
        self.loops.is_empty()
    }

    /// `predicted` with each panel's outline replaced by its slot's mean (straight edges,
    /// centred where the network's panel's box is, placed as the network placed it); stitches
    /// of edges the mean does not have are dropped. Panels of slots without a mean stay.
    pub fn applied_to(&self, predicted: &PredictedPattern) -> PredictedPattern {
        let mut out = predicted.clone();
        for (name, slot) in &predicted.panel_slots {
            let (Some(mean), Some(panel)) =
                (self.loops.get(slot), out.pattern.panels.get_mut(name))
            else {
                continue;
            };
            let centre = panel.bounding_box().center().to_vec2();
            let mut replaced = Panel::polygon(mean.iter().map(|&p| p + centre).collect());
            replaced.rotation = panel.rotation;
            replaced.translation = panel.translation;
            replaced.label = panel.label.clone();
            *panel = replaced;
        }
        let panels = &out.pattern.panels;
        out.pattern.stitches.retain(|stitch| {
            stitch.sides.iter().all(|side| {
                panels
                    .get(&side.panel)
                    .is_some_and(|p| side.edge < p.edges.len())
            })
        });
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centred_loops_average_vertex_by_vertex() {
        let square = |side: f64, at: f64| {
            Panel::polygon(vec![
                Point::new(at, at),
                Point::new(at + side, at),
                Point::new(at + side, at + side),
                Point::new(at, at + side),
            ])
        };
        // Squares of side 2 and 4 anywhere: their centred loops average to the square of side 3.
        let (a, b) = (
            centred_loop(&square(2.0, 5.0)),
            centred_loop(&square(4.0, -1.0)),
        );
        let mean: Vec<Point> = a.iter().zip(&b).map(|(p, q)| p.midpoint(*q)).collect();
        assert_eq!(mean, centred_loop(&square(3.0, 0.0)));
        assert_eq!(a[0], Point::new(-1.0, -1.0));
    }
}
