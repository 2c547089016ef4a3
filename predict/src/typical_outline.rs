//! Each class slot's typical outline, for the panels a prediction has that its scan does not
//! show: slots a prompt switched on that the network's vote did not find ("make it a dress" on a
//! tee's scan: the skirt). For such a panel the network has only a guess from another garment;
//! the slot's typical panel among the training garments of the type nearest the one asked for,
//! its outline at its size, centred where the network puts the panel, is nearer what people make
//! (see the README's personalization table): the network's guess is further off in size than in
//! shape, and a slot's size differs from type to type (a tee's front is twice a dress's bodice).
//!
//! The file `typical_outlines.json` (written by `tailor typical`) is
//! `{"source": TEXT, "slots": [[PANEL, ...], ...]}`, one list per class slot in slot order, a
//! PANEL for each garment type of the training set that has the slot. A PANEL is
//! `{"type": NAME, "outline": [[x, y], ...], "corners": [k, ...], "size_cm": [width, height]}`:
//! the outline a closed loop in the slot's own panel frame (y up, as the templates draw it,
//! counter-clockwise), scaled into the unit box centred on the origin (-0.5 to 0.5 along each
//! axis); `corners` the index in `outline` where each of the panel's edges starts, in loop order
//! (optional: without it the outline's corners are found as a sketch's are); and the size of the
//! box it is drawn in.

use std::sync::OnceLock;

use design::{Instruction, SlotState};
use kurbo::{Point, Size};
use pattern::Panel;
use pattern::classes::{CLASS_SLOTS, mirror_slot_pairs};
use pattern::garment_sets::template_slot_set;
use pattern::geometry::points_bounds;
use pattern::sketch_fit::{fit_as_drawn, fit_to_corners, shape_iou};
use pattern::true_seams;
use serde_json::{Value, json};

use crate::pattern_predictor::PredictedPattern;

/// One class slot's typical panel in the garments of one type.
#[derive(Clone, Debug, PartialEq)]
pub struct TypicalPanel {
    /// The garment type (a template's name).
    pub garment_type: String,
    /// Its outline in the unit box.
    pub outline: Vec<Point>,
    /// The index in `outline` where each of its edges starts, in loop order (empty when not
    /// known).
    pub corners: Vec<usize>,
    /// The size (cm) of the box it is drawn in.
    pub size_cm: Size,
}

impl TypicalPanel {
    /// The outline at its size, centred on `centre` (cm, in the panel's frame).
    pub fn placed(&self, centre: Point) -> Vec<Point> {
        let Size { width, height } = self.size_cm;
        self.outline
            .iter()
            .map(|p| Point::new(centre.x + p.x * width, centre.y + p.y * height))
            .collect()
    }
}

/// The typical panels of each class slot, one per garment type that has it.
#[derive(Clone, Debug, PartialEq)]
pub struct TypicalOutlines {
    /// How the outlines were made (the command and its dataset).
    pub source: String,
    /// Per class slot, its typical panels.
    pub slots: Vec<Vec<TypicalPanel>>,
}

impl TypicalOutlines {
    /// The outlines built into the crate (`typical_outlines.json`).
    pub fn bundled() -> &'static TypicalOutlines {
        static BUNDLED: OnceLock<TypicalOutlines> = OnceLock::new();
        BUNDLED.get_or_init(|| {
            TypicalOutlines::from_json(include_str!("typical_outlines.json"))
                .expect("the bundled typical outlines follow their format")
        })
    }

    /// Reads the file format described at the top of this module.
    pub fn from_json(text: &str) -> Result<TypicalOutlines, String> {
        let value: Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
        let source = value["source"].as_str().unwrap_or_default().to_string();
        let slots = value["slots"]
            .as_array()
            .ok_or("no \"slots\" list")?
            .iter()
            .map(|panels| {
                panels
                    .as_array()
                    .ok_or_else(|| format!("a slot's entry is not a list: {panels}"))?
                    .iter()
                    .map(read_panel)
                    .collect::<Result<Vec<_>, String>>()
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(TypicalOutlines { source, slots })
    }

    /// The file format described at the top of this module (coordinates to 1e-4).
    pub fn to_json(&self) -> String {
        let round = |v: f64| (v * 1e4).round() / 1e4;
        let slots: Vec<Value> =
            self.slots
                .iter()
                .map(|panels| {
                    json!(panels.iter().map(|panel| json!({
                    "type": panel.garment_type,
                    "outline": panel
                        .outline
                        .iter()
                        .map(|p| [round(p.x), round(p.y)])
                        .collect::<Vec<_>>(),
                    "corners": panel.corners,
                    "size_cm": [round(panel.size_cm.width), round(panel.size_cm.height)],
                })).collect::<Vec<_>>())
                })
                .collect();
        json!({"source": self.source, "slots": slots}).to_string()
    }

    /// Slot `slot`'s typical panel in the garment type nearest a garment with the slots `active`:
    /// the type whose template's slot set shares the most with it (intersection over union; the
    /// first type in name order on a tie).
    pub fn nearest(&self, slot: usize, active: &[bool]) -> Option<&TypicalPanel> {
        let likeness = |panel: &TypicalPanel| -> f64 {
            let Some(set) = template_slot_set(&panel.garment_type) else {
                return 0.0;
            };
            let both = set.iter().zip(active).filter(|(a, b)| **a && **b).count();
            let either = set.iter().zip(active).filter(|(a, b)| **a || **b).count();
            both as f64 / either.max(1) as f64
        };
        self.slots
            .get(slot)?
            .iter()
            .fold(None, |best, panel| match best {
                Some(b) if likeness(b) >= likeness(panel) => Some(b),
                _ => Some(panel),
            })
    }
}

/// One PANEL of the file format described at the top of this module.
fn read_panel(panel: &Value) -> Result<TypicalPanel, String> {
    let pair = |p: &Value| match (p[0].as_f64(), p[1].as_f64()) {
        (Some(x), Some(y)) => Ok((x, y)),
        _ => Err(format!("not a pair [x, y]: {p}")),
    };
    let outline = panel["outline"]
        .as_array()
        .ok_or_else(|| format!("a panel without its outline: {panel}"))?
        .iter()
        .map(|p| pair(p).map(|(x, y)| Point::new(x, y)))
        .collect::<Result<Vec<Point>, String>>()?;
    let (width, height) = pair(&panel["size_cm"])?;
    let corners = match &panel["corners"] {
        Value::Null => Vec::new(),
        list => list
            .as_array()
            .into_iter()
            .flatten()
            .map(|k| {
                k.as_u64()
                    .map(|k| k as usize)
                    .filter(|&k| k < outline.len())
                    .ok_or_else(|| format!("not a corner of the outline: {k}"))
            })
            .collect::<Result<Vec<usize>, String>>()?,
    };
    Ok(TypicalPanel {
        garment_type: panel["type"].as_str().unwrap_or_default().to_string(),
        outline,
        corners,
        size_cm: Size::new(width, height),
    })
}

/// The slot whose panel is the reflection of slot `slot`'s: its left or right counterpart, or
/// for a jacket's front halves the other half.
pub fn counterpart_slot(slot: usize) -> Option<usize> {
    let key = CLASS_SLOTS.get(slot)?.0;
    let index = |k: &str| CLASS_SLOTS.iter().position(|(other, _)| *other == k);
    mirror_slot_pairs()
        .into_iter()
        .chain([FRONT_HALVES])
        .find_map(|(left, right)| match key {
            k if k == left => index(right),
            k if k == right => index(left),
            _ => None,
        })
}

/// A jacket's left and right front halves (class keys), reflections of each other.
const FRONT_HALVES: (&str, &str) = ("top_front_left", "top_front");

/// The outline a panel the scan does not show is drawn along: points and corners in the panel's
/// frame, with the size of their box, and what it is for the note.
struct Guide {
    outline: Vec<Point>,
    corners: Vec<usize>,
    size_cm: Size,
    what: String,
}

/// `panel`'s outline reflected (x negated for `axis` 0, y for 1), centred on the origin, with
/// its corners.
fn reflected(panel: &Panel, axis: usize) -> (Vec<Point>, Vec<usize>) {
    let (points, corners) = panel.flatten_with_corners(0.05);
    let centre = points_bounds(&points).center();
    let n = points.len();
    // Reflected, the loop runs the other way round: read it backwards to keep its sense.
    let outline = (0..n)
        .map(|i| {
            let d = points[n - 1 - i] - centre;
            match axis {
                0 => Point::new(-d.x, d.y),
                _ => Point::new(d.x, -d.y),
            }
        })
        .collect();
    let mut corners: Vec<usize> = corners.iter().map(|k| n - 1 - k).collect();
    corners.sort_unstable();
    (outline, corners)
}

/// `counterpart`'s outline reflected onto `guess` (both centred on the origin): in whichever
/// axis gives the shape nearer the guess's, since templates draw some counterparts reflected
/// left to right in their frames (a jacket's fronts) and some upside down (sleeves).
fn reflected_onto(counterpart: &Panel, guess: &Panel) -> (Vec<Point>, Vec<usize>) {
    let guess_outline = guess.flatten(0.05);
    let [x, y] = [0, 1].map(|axis| reflected(counterpart, axis));
    if shape_iou(&guess_outline, &y.0) > shape_iou(&guess_outline, &x.0) {
        y
    } else {
        x
    }
}

/// Gives each panel of `predicted` whose slot `shown` (the network's vote on the scan) does not
/// hold, and `instruction` does not sketch, the outline of its counterpart reflected where the
/// scan shows that ([`counterpart_slot`]: a one-sided scan's hidden sleeve is the shown one's
/// image), else its slot's typical outline at its typical size in the garment type nearest the
/// prediction's slots ([`TypicalOutlines::nearest`]); centred on the panel's bounding box, its
/// vertices, edges and placement kept; then trues the seams. One line per panel says what was
/// done.
pub fn apply_typical_outlines(
    predicted: &mut PredictedPattern,
    shown: &[bool],
    instruction: &Instruction,
) -> Vec<String> {
    let outlines = TypicalOutlines::bundled();
    let active = predicted.active_slots();
    let is_shown = |slot: usize| shown.get(slot).copied().unwrap_or(true);
    let mut notes = Vec::new();
    for (name, slot) in predicted.panel_slots.clone() {
        let sketched = matches!(instruction.slots.get(slot), Some(SlotState::Sketch(_)));
        if is_shown(slot) || sketched {
            continue;
        }
        let counterpart = counterpart_slot(slot)
            .filter(|&other| shown.get(other).copied().unwrap_or(false))
            .and_then(|other| predicted.panel_in_slot(other));
        let guide = if let Some(other) = counterpart {
            let (outline, corners) = reflected_onto(
                &predicted.pattern.panels[&other],
                &predicted.pattern.panels[&name],
            );
            Guide {
                size_cm: points_bounds(&outline).size(),
                outline,
                corners,
                what: format!("{other}'s outline reflected (the scan shows it, not this one)"),
            }
        } else if let Some(typical) = outlines.nearest(slot, &active) {
            Guide {
                outline: typical.placed(Point::ZERO),
                corners: typical.corners.clone(),
                size_cm: typical.size_cm,
                what: format!(
                    "its slot's typical outline and size in a {} (the scan does not show it)",
                    typical.garment_type
                ),
            }
        } else {
            continue;
        };
        // The guess first stretched over the guide's box, so that the fit turns the outline
        // to match like with like (a sleeve's armhole with the guide's).
        let mut panel = predicted.pattern.panels[&name].clone();
        let r = points_bounds(&panel.flatten(0.05));
        let centre = r.center();
        let (sx, sy) = (
            guide.size_cm.width / r.width().max(1e-9),
            guide.size_cm.height / r.height().max(1e-9),
        );
        for v in &mut panel.vertices {
            *v = Point::new(
                centre.x + (v.x - centre.x) * sx,
                centre.y + (v.y - centre.y) * sy,
            );
        }
        let silhouette: Vec<Point> = guide.outline.iter().map(|p| centre + p.to_vec2()).collect();
        // Along the guide's own corners where it has as many as the panel has edges (edge
        // loops start at the same corner in both: the lower left), else as a sketch.
        let fitted = if guide.corners.len() == panel.edges.len() {
            fit_to_corners(&panel, &silhouette, &guide.corners)
        } else {
            fit_as_drawn(&panel, &silhouette)
        };
        match fitted {
            Ok(fitted) => {
                predicted.pattern.panels.insert(name.clone(), fitted);
                notes.push(format!("{name}: {}", guide.what));
            }
            Err(why) => notes.push(format!("{name}: kept as predicted: {why}")),
        }
    }
    if !notes.is_empty() {
        predicted.truing = true_seams(&mut predicted.pattern, &mirror_slot_pairs());
    }
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundled_outlines_read_and_round_trip_with_one_per_slot_and_their_corners() {
        let bundled = TypicalOutlines::bundled();
        assert_eq!(bundled.slots.len(), model::SLOT_COUNT);
        assert!(bundled.slots.iter().all(|panels| !panels.is_empty()));
        assert!(bundled.slots.iter().flatten().all(|p| p.outline.len() >= 3));
        // Every outline with its corners, in loop order from the first point.
        assert!(bundled.slots.iter().flatten().all(|p| p.corners.len() >= 3
            && p.corners[0] == 0
            && p.corners.windows(2).all(|w| w[0] < w[1])));
        let again = TypicalOutlines::from_json(&bundled.to_json()).unwrap();
        assert_eq!(&again, bundled);
    }

    #[test]
    fn an_outline_is_placed_at_its_size_round_the_centre_it_is_given() {
        let square = vec![
            Point::new(-0.5, -0.5),
            Point::new(0.5, -0.5),
            Point::new(0.5, 0.5),
            Point::new(-0.5, 0.5),
        ];
        let panel = TypicalPanel {
            garment_type: "tee".into(),
            outline: square,
            corners: vec![0, 1, 2, 3],
            size_cm: Size::new(40.0, 60.0),
        };
        let placed = panel.placed(Point::new(30.0, 30.0));
        assert_eq!(placed[0], Point::new(10.0, 0.0));
        assert_eq!(placed[2], Point::new(50.0, 60.0));
    }

    #[test]
    fn a_sleeve_s_counterpart_is_the_other_side_s_and_a_front_half_s_the_other_half() {
        let slot = |key: &str| CLASS_SLOTS.iter().position(|(k, _)| *k == key).unwrap();
        assert_eq!(counterpart_slot(slot("sleeve_lf")), Some(slot("sleeve_rf")));
        assert_eq!(counterpart_slot(slot("sleeve_rb")), Some(slot("sleeve_lb")));
        assert_eq!(
            counterpart_slot(slot("top_front")),
            Some(slot("top_front_left"))
        );
        assert_eq!(
            counterpart_slot(slot("top_front_left")),
            Some(slot("top_front"))
        );
        assert_eq!(counterpart_slot(slot("top_back")), None);
    }

    #[test]
    fn a_reflected_outline_keeps_its_sense_and_its_corners() {
        // A right trapezoid, counter-clockwise: reflected either way it still runs
        // counter-clockwise, centred, with a corner at each of its four reflected vertices.
        let panel = Panel::polygon(
            [(0.0, 0.0), (40.0, 0.0), (30.0, 60.0), (0.0, 60.0)]
                .map(|(x, y)| Point::new(x, y))
                .to_vec(),
        );
        for (axis, image) in [
            (
                0,
                [(20.0, -30.0), (-20.0, -30.0), (-10.0, 30.0), (20.0, 30.0)],
            ),
            (
                1,
                [(-20.0, 30.0), (20.0, 30.0), (10.0, -30.0), (-20.0, -30.0)],
            ),
        ] {
            let (outline, corners) = reflected(&panel, axis);
            assert!(pattern::geometry::polygon_signed_area(&outline) > 0.0);
            let mut at: Vec<(f64, f64)> = corners
                .iter()
                .map(|&k| (outline[k].x, outline[k].y))
                .collect();
            let mut want = image.to_vec();
            at.sort_by(|a, b| a.partial_cmp(b).unwrap());
            want.sort_by(|a, b| a.partial_cmp(b).unwrap());
            assert_eq!(at, want, "axis {axis}");
        }
    }

    #[test]
    fn the_panel_comes_from_the_type_whose_slots_are_nearest() {
        let of = |garment_type: &str, width: f64| TypicalPanel {
            garment_type: garment_type.into(),
            outline: Vec::new(),
            corners: Vec::new(),
            size_cm: Size::new(width, 1.0),
        };
        let outlines = TypicalOutlines {
            source: String::new(),
            slots: vec![vec![of("jacket", 45.0), of("tee", 85.0)]],
        };
        let tee_hood = template_slot_set("tee_hood").unwrap();
        assert_eq!(outlines.nearest(0, &tee_hood).unwrap().garment_type, "tee");
        let jacket_hood = template_slot_set("jacket_hood").unwrap();
        assert_eq!(
            outlines.nearest(0, &jacket_hood).unwrap().garment_type,
            "jacket"
        );
        assert!(outlines.nearest(1, &tee_hood).is_none());
    }
}
