//! A design's sketches applied to the predicted panels: each sketched panel's outline drawn along
//! its sketch (as drawn over the panel, [`fit_as_drawn`], when the sketch has its frame; else by
//! shape, [`fit_to_silhouette`]), its left or right counterpart along the sketch's mirror image,
//! then the seams trued with the drawn panels held, so that the panels stitched to them adapt.

use design::{Instruction, Sketch, SketchFrame, SlotState};
use kurbo::{Point, Vec2};
use model::sketch_strokes::{SKETCH_STEPS, closed_drawing, drawing_box, strokes_in_steps};
use pattern::classes::mirror_slot_pairs;
use pattern::geometry::points_bounds;
use pattern::sketch_fit::{fit_as_drawn, fit_to_silhouette, silhouette_iou, silhouette_of_steps};
use pattern::{Panel, true_seams_holding};

use crate::pattern_predictor::PredictedPattern;

/// The steps a drawing is kept as: four times as fine as the encoder's (it reads them resampled),
/// so that a sharp corner is cut by a few millimetres rather than centimetres.
const DRAWN_SKETCH_STEPS: usize = 4 * SKETCH_STEPS;

/// A drawing (points `[x, y]` in cm in its panel's own frame, y up; closed as
/// [`closed_drawing`] closes it) as a sketch prompt: the network's stroke steps and the size and
/// place it was drawn at. `None` when the drawing has no extent.
pub fn drawn_sketch(points_cm: &[[f32; 2]]) -> Option<Sketch> {
    let outline = closed_drawing(points_cm);
    let steps = strokes_in_steps(&outline, DRAWN_SKETCH_STEPS)?;
    let (centre_cm, extent_cm) = drawing_box(&outline)?;
    Some(Sketch {
        steps,
        frame: Some(SketchFrame {
            centre_cm,
            extent_cm,
        }),
    })
}

/// A sketch's silhouette: in cm in its panel's frame when it has its frame, else in its unit box.
fn silhouette_of(sketch: &Sketch) -> Silhouette {
    let unit = silhouette_of_steps(&sketch.steps);
    match sketch.frame {
        Some(frame) => Silhouette::Drawn(
            unit.iter()
                .map(|p| {
                    let [x, y] = frame.place([p.x, p.y]);
                    Point::new(x, y)
                })
                .collect(),
        ),
        None => Silhouette::Shape(unit),
    }
}

/// A silhouette and what of it counts.
#[derive(Clone)]
enum Silhouette {
    /// Drawn over its panel, in cm in the panel's frame: size and place count.
    Drawn(Vec<Point>),
    /// Only the shape is known.
    Shape(Vec<Point>),
}

impl Silhouette {
    /// Its points.
    fn points(&self) -> &[Point] {
        match self {
            Silhouette::Drawn(points) | Silhouette::Shape(points) => points,
        }
    }

    /// The mirror image for `counterpart`, the left or right twin of `panel`: reflected about
    /// `panel`'s box centre along the panel coordinate that the body's left-right reflection
    /// turns over, and, when drawn, of the same size about the counterpart's box centre.
    fn mirrored(&self, panel: &Panel, counterpart: &Panel) -> Silhouette {
        let (from, to) = (box_centre(panel), box_centre(counterpart));
        let flips_x = reflection_flips_x(panel, counterpart);
        let reflect = |v: Vec2| {
            if flips_x {
                Vec2::new(-v.x, v.y)
            } else {
                Vec2::new(v.x, -v.y)
            }
        };
        match self {
            Silhouette::Drawn(points) => {
                Silhouette::Drawn(points.iter().map(|p| to + reflect(*p - from)).collect())
            }
            Silhouette::Shape(points) => Silhouette::Shape(
                points
                    .iter()
                    .map(|p| reflect(p.to_vec2()).to_point())
                    .collect(),
            ),
        }
    }
}

/// The centre of a panel's bounding box in its own frame.
fn box_centre(panel: &Panel) -> Point {
    points_bounds(&panel.flatten(0.05)).center()
}

/// Whether the body's left-right reflection (x to -x in the garment's frame) takes `panel`'s
/// own x axis to minus `twin`'s (else it takes its y axis to minus `twin`'s): the two panels'
/// frames may differ by a half turn as well as by the reflection.
fn reflection_flips_x(panel: &Panel, twin: &Panel) -> bool {
    let x_axis_3d = |p: &Panel| {
        let (a, b) = (p.point_3d(Point::ZERO), p.point_3d(Point::new(1.0, 0.0)));
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
    };
    let (x, twin_x) = (x_axis_3d(panel), x_axis_3d(twin));
    -x[0] * twin_x[0] + x[1] * twin_x[1] + x[2] * twin_x[2] < 0.0
}

/// Applies the sketches of `instruction` to `predicted` and trues its seams, holding the drawn
/// panels; returns one line per sketch saying what it did or why it could not.
pub fn apply_sketches(predicted: &mut PredictedPattern, instruction: &Instruction) -> Vec<String> {
    let sketches: Vec<(usize, Silhouette)> = instruction
        .slots
        .iter()
        .enumerate()
        .filter_map(|(slot, state)| match state {
            SlotState::Sketch(sketch) => Some((slot, silhouette_of(sketch))),
            _ => None,
        })
        .collect();
    if sketches.is_empty() {
        return Vec::new();
    }
    let mut notes = Vec::new();
    let mut held: Vec<String> = Vec::new();
    for (slot, silhouette) in &sketches {
        let Some(name) = predicted.panel_in_slot(*slot) else {
            notes.push(format!(
                "the sketch of {} is not drawn: the pattern has no such panel",
                slot_key(*slot)
            ));
            continue;
        };
        // The panel before it is drawn: the guide its sketch was drawn over.
        let guide = predicted.pattern.panels[&name].clone();
        match draw_along(predicted, &name, silhouette) {
            Ok((before, after)) => {
                notes.push(format!(
                    "{name} drawn along its sketch: its outline's IoU with the sketch {before:.2} -> {after:.2}"
                ));
                held.push(name.clone());
            }
            Err(why) => notes.push(format!("{name} not drawn along its sketch: {why}")),
        }
        // The counterpart, unless sketched itself, along the mirror image.
        let Some(partner) = counterpart(&name).filter(|p| predicted.pattern.panels.contains_key(p))
        else {
            continue;
        };
        if sketches.iter().any(|(s, _)| slot_key(*s) == partner) || !held.contains(&name) {
            continue;
        }
        let mirrored = silhouette.mirrored(&guide, &predicted.pattern.panels[&partner]);
        if draw_along(predicted, &partner, &mirrored).is_ok() {
            notes.push(format!("{partner} drawn as its mirror image"));
            held.push(partner);
        }
    }
    // The stitches that were flat before the drawing stay flat, however long it made an edge.
    let flat: Vec<usize> = (0..predicted.pattern.stitches.len())
        .filter(|s| !predicted.truing.gathered.contains(s))
        .collect();
    let held: Vec<&str> = held.iter().map(String::as_str).collect();
    predicted.truing =
        true_seams_holding(&mut predicted.pattern, &mirror_slot_pairs(), &held, &flat);
    for name in &held {
        if let Some((slot, silhouette)) = sketches
            .iter()
            .find(|(s, _)| predicted.panel_in_slot(*s).as_deref() == Some(*name))
        {
            let after = silhouette_iou(&predicted.pattern.panels[*name], silhouette.points());
            notes.push(format!(
                "{} after the seams were trued: IoU {after:.2}",
                slot_key(*slot)
            ));
        }
    }
    notes
}

/// Redraws panel `name` along `silhouette`; returns its outline's IoU with it before and after.
fn draw_along(
    predicted: &mut PredictedPattern,
    name: &str,
    silhouette: &Silhouette,
) -> Result<(f64, f64), String> {
    let panel = &predicted.pattern.panels[name];
    let fitted = match silhouette {
        Silhouette::Drawn(points) => fit_as_drawn(panel, points),
        Silhouette::Shape(points) => fit_to_silhouette(panel, points),
    }
    .map_err(|e| e.to_string())?;
    let before = silhouette_iou(panel, silhouette.points());
    let after = silhouette_iou(&fitted, silhouette.points());
    predicted.pattern.panels.insert(name.to_string(), fitted);
    Ok((before, after))
}

/// The class key of `slot` (`top_front`, `sleeve_lf`, …).
fn slot_key(slot: usize) -> String {
    pattern::classes::panel_classes()
        .get(slot)
        .map_or_else(|| format!("slot {slot}"), |c| c.key.to_string())
}

/// The left or right counterpart of panel `name`.
fn counterpart(name: &str) -> Option<String> {
    mirror_slot_pairs().into_iter().find_map(|(l, r)| {
        if l == name {
            Some(r.to_string())
        } else if r == name {
            Some(l.to_string())
        } else {
            None
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A left sleeve turned half round in its frame, as the network places the tee's front
    /// sleeves, and its right twin unturned.
    fn sleeves() -> (Panel, Panel) {
        let square = || {
            Panel::polygon(
                [(-5.0, -20.0), (5.0, -20.0), (5.0, 20.0), (-5.0, 20.0)]
                    .map(|(x, y)| Point::new(x, y))
                    .to_vec(),
            )
        };
        let (mut left, mut right) = (square(), square());
        left.rotation = [0.0, 0.0, 180.0];
        left.translation = [35.0, 5.0, 12.0];
        right.translation = [-35.0, 5.0, 12.0];
        (left, right)
    }

    #[test]
    fn the_twin_of_a_half_turned_panel_is_reflected_top_to_bottom() {
        let (left, right) = sleeves();
        assert!(!reflection_flips_x(&left, &right));
        let (mut unturned, _) = sleeves();
        unturned.rotation = [0.0, 0.0, 0.0];
        assert!(reflection_flips_x(&unturned, &right));
        // A drawn corner at the left sleeve's top right lands at the twin's bottom right.
        let drawn = Silhouette::Drawn(vec![Point::new(5.0, 20.0)]);
        let Silhouette::Drawn(twin) = drawn.mirrored(&left, &right) else {
            unreachable!()
        };
        assert_eq!(twin, [Point::new(5.0, -20.0)]);
        let three_d = |p: &Panel, at: Point| p.point_3d(at).map(|v| (v * 1e6).round() / 1e6);
        let [x, y, z] = three_d(&left, Point::new(5.0, 20.0));
        assert_eq!(three_d(&right, twin[0]), [-x, y, z]);
    }

    #[test]
    fn a_drawing_keeps_its_size_and_place_as_a_sketch() {
        let sketch = drawn_sketch(&[[-10.0, -30.0], [30.0, -30.0], [30.0, 50.0]]).unwrap();
        let frame = sketch.frame.unwrap();
        assert_eq!((frame.centre_cm, frame.extent_cm), ([10.0, 10.0], 80.0));
        let Silhouette::Drawn(points) = silhouette_of(&sketch) else {
            panic!("a framed sketch is drawn in cm")
        };
        // The 128 steps, evenly spaced along the 209 cm outline, cut the sharp top corner by
        // less than half their spacing.
        let r = points_bounds(&points);
        assert_eq!(points.len(), DRAWN_SKETCH_STEPS);
        assert!(
            (r.x0 + 10.0).abs() < 0.5 && (r.y0 + 30.0).abs() < 0.5,
            "{r:?}"
        );
        assert!((r.y1 - 50.0).abs() < 0.9, "{r:?}");
    }
}
