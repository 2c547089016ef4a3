//! Each class slot's typical outline, for the panels a prediction has that its scan does not
//! show: slots a prompt switched on that the network's vote did not find ("make it a dress" on a
//! tee's scan: the skirt). For such a panel the network has only a guess from another garment;
//! the slot's typical panel among the training garments, its outline at its size, centred where
//! the network puts the panel, is nearer what people make (see the README's personalization
//! table): the network's guess is further off in size than in shape.
//!
//! The file `typical_outlines.json` (written by `tailor typical`) is
//! `{"source": TEXT, "slots": [PANEL or null, ...]}`, one entry per class slot in slot order.
//! A PANEL is `{"outline": [[x, y], ...], "size_cm": [width, height]}`: the outline a closed loop
//! in the slot's own panel frame (y up, as the templates draw it), scaled into the unit box
//! centred on the origin (-0.5 to 0.5 along each axis), and the size of the box it is drawn in.

use std::sync::OnceLock;

use design::{Instruction, SlotState};
use kurbo::{Point, Size};
use pattern::classes::mirror_slot_pairs;
use pattern::geometry::points_bounds;
use pattern::sketch_fit::fit_as_drawn;
use pattern::true_seams;
use serde_json::{Value, json};

use crate::pattern_predictor::PredictedPattern;

/// One class slot's typical panel.
#[derive(Clone, Debug, PartialEq)]
pub struct TypicalPanel {
    /// Its outline in the unit box.
    pub outline: Vec<Point>,
    /// The size (cm) of the box it is drawn in.
    pub size_cm: Size,
}

/// The typical panel of each class slot (`None` where no garment had the slot).
#[derive(Clone, Debug, PartialEq)]
pub struct TypicalOutlines {
    /// How the outlines were made (the command and its dataset).
    pub source: String,
    /// Per class slot, its typical panel.
    pub slots: Vec<Option<TypicalPanel>>,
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
            .map(|panel| {
                if panel.is_null() {
                    return Ok(None);
                }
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
                Ok(Some(TypicalPanel {
                    outline,
                    size_cm: Size::new(width, height),
                }))
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(TypicalOutlines { source, slots })
    }

    /// The file format described at the top of this module (coordinates to 1e-4).
    pub fn to_json(&self) -> String {
        let round = |v: f64| (v * 1e4).round() / 1e4;
        let slots: Vec<Value> = self
            .slots
            .iter()
            .map(|panel| match panel {
                Some(panel) => json!({
                    "outline": panel
                        .outline
                        .iter()
                        .map(|p| [round(p.x), round(p.y)])
                        .collect::<Vec<_>>(),
                    "size_cm": [round(panel.size_cm.width), round(panel.size_cm.height)],
                }),
                None => Value::Null,
            })
            .collect();
        json!({"source": self.source, "slots": slots}).to_string()
    }

    /// Slot `slot`'s typical outline at its typical size, centred on `centre` (cm, in the
    /// panel's frame).
    pub fn placed(&self, slot: usize, centre: Point) -> Option<Vec<Point>> {
        let panel = self.slots.get(slot)?.as_ref()?;
        let Size { width, height } = panel.size_cm;
        Some(
            panel
                .outline
                .iter()
                .map(|p| Point::new(centre.x + p.x * width, centre.y + p.y * height))
                .collect(),
        )
    }
}

/// Gives each panel of `predicted` whose slot `shown` (the network's vote on the scan) does not
/// hold, and `instruction` does not sketch, its slot's typical outline at its typical size,
/// centred on the panel's bounding box (its vertices, edges and placement kept), then trues the
/// seams; one line per panel says what was done.
pub fn apply_typical_outlines(
    predicted: &mut PredictedPattern,
    shown: &[bool],
    instruction: &Instruction,
) -> Vec<String> {
    let outlines = TypicalOutlines::bundled();
    let mut notes = Vec::new();
    for (name, slot) in predicted.panel_slots.clone() {
        let sketched = matches!(instruction.slots.get(slot), Some(SlotState::Sketch(_)));
        if shown.get(slot).copied().unwrap_or(true) || sketched {
            continue;
        }
        let panel = &predicted.pattern.panels[&name];
        let centre = points_bounds(&panel.flatten(0.05)).center();
        let Some(silhouette) = outlines.placed(slot, centre) else {
            continue;
        };
        match fit_as_drawn(panel, &silhouette) {
            Ok(fitted) => {
                predicted.pattern.panels.insert(name.clone(), fitted);
                notes.push(format!(
                    "{name}: its slot's typical outline and size (the scan does not show it)"
                ));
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
    fn the_bundled_outlines_read_and_round_trip_with_one_per_slot() {
        let bundled = TypicalOutlines::bundled();
        assert_eq!(bundled.slots.len(), model::SLOT_COUNT);
        assert!(bundled.slots.iter().flatten().all(|p| p.outline.len() >= 3));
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
        let outlines = TypicalOutlines {
            source: String::new(),
            slots: vec![
                None,
                Some(TypicalPanel {
                    outline: square,
                    size_cm: Size::new(40.0, 60.0),
                }),
            ],
        };
        let placed = outlines.placed(1, Point::new(30.0, 30.0)).unwrap();
        assert_eq!(placed[0], Point::new(10.0, 0.0));
        assert_eq!(placed[2], Point::new(50.0, 60.0));
        assert!(outlines.placed(0, Point::ZERO).is_none());
    }
}
