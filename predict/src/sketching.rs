//! A design's sketches applied to the predicted panels: each sketched panel's outline drawn along
//! its sketch ([`fit_to_silhouette`]), its left or right counterpart along the sketch's mirror
//! image, then the seams trued with the drawn panels held, so that the panels stitched to them
//! adapt.

use design::{Instruction, SlotState};
use kurbo::Point;
use pattern::classes::mirror_slot_pairs;
use pattern::sketch_fit::{fit_to_silhouette, silhouette_iou, silhouette_of_steps};
use pattern::true_seams_holding;

use crate::pattern_predictor::PredictedPattern;

/// Applies the sketches of `instruction` to `predicted` and trues its seams, holding the drawn
/// panels; returns one line per sketch saying what it did or why it could not.
pub fn apply_sketches(predicted: &mut PredictedPattern, instruction: &Instruction) -> Vec<String> {
    let sketches: Vec<(usize, Vec<Point>)> = instruction
        .slots
        .iter()
        .enumerate()
        .filter_map(|(slot, state)| match state {
            SlotState::Sketch(steps) => Some((slot, silhouette_of_steps(steps))),
            _ => None,
        })
        .collect();
    if sketches.is_empty() {
        return Vec::new();
    }
    let mut notes = Vec::new();
    let mut held: Vec<String> = Vec::new();
    for (slot, silhouette) in &sketches {
        let Some(name) = panel_of_slot(predicted, *slot) else {
            notes.push(format!(
                "the sketch of {} is not drawn: the pattern has no such panel",
                slot_key(*slot)
            ));
            continue;
        };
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
        let mirrored: Vec<Point> = silhouette.iter().map(|p| Point::new(-p.x, p.y)).collect();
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
            .find(|(s, _)| panel_of_slot(predicted, *s).as_deref() == Some(*name))
        {
            let after = silhouette_iou(&predicted.pattern.panels[*name], silhouette);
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
    silhouette: &[Point],
) -> Result<(f64, f64), String> {
    let panel = &predicted.pattern.panels[name];
    let fitted = fit_to_silhouette(panel, silhouette).map_err(|e| e.to_string())?;
    let before = silhouette_iou(panel, silhouette);
    let after = silhouette_iou(&fitted, silhouette);
    predicted.pattern.panels.insert(name.to_string(), fitted);
    Ok((before, after))
}

/// The predicted panel of class `slot`, if any.
fn panel_of_slot(predicted: &PredictedPattern, slot: usize) -> Option<String> {
    predicted
        .panel_slots
        .iter()
        .find(|(_, s)| *s == slot)
        .map(|(name, _)| name.clone())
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
