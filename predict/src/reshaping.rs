//! A design's reshapes ("sleeves 10 cm longer", "knee-length skirt", "wider legs") applied to
//! the predicted panels of their part, then the seams trued again.
//!
//! Each panel is changed along its own length: skirts, legs and bodices downwards, sleeves from
//! their armhole towards their cuff. A hem put at a landmark of the body ("knee-length")
//! finds the body from the garment: a bodice's top is at the templates' shoulder seam, a skirt's
//! or trousers' top at their waist.

use design::{Change, Landmark, Reshape, ReshapedPart};
use kurbo::{Point, Vec2};
use pattern::body_landmarks::{
    ANKLE_Y, FLOOR_Y, KNEE_Y, MID_CALF_Y, MID_THIGH_Y, SHOULDER_SEAM_Y, WAIST_TOP_Y,
};
use pattern::classes::{CLASS_SLOTS, mirror_slot_pairs};
use pattern::reshape::{
    HEM_FACTORS, Span, away_from_sewn_edges, hem_length, hem_width, lengthen, longest_direction,
    panel_direction, scale_hem, width_below_top,
};
use pattern::{Panel, Pattern, true_seams};

use crate::pattern_predictor::PredictedPattern;

/// The class slots of each part.
fn part_slots(part: ReshapedPart) -> std::ops::RangeInclusive<usize> {
    match part {
        ReshapedPart::Bodice => 0..=2,
        ReshapedPart::Sleeves => 3..=6,
        ReshapedPart::Skirt => 9..=16,
        ReshapedPart::Legs => 19..=22,
    }
}

/// The height (templates' frame) of a landmark.
fn landmark_y(landmark: Landmark) -> f64 {
    match landmark {
        Landmark::MidThigh => MID_THIGH_Y,
        Landmark::Knee => KNEE_Y,
        Landmark::MidCalf => MID_CALF_Y,
        Landmark::Ankle => ANKLE_Y,
        Landmark::Floor => FLOOR_Y,
    }
}

/// Applies `reshapes` in order to `predicted`'s panels and trues its seams again; returns one
/// line per reshape saying what it did or why it could not.
pub fn apply_reshapes(predicted: &mut PredictedPattern, reshapes: &[Reshape]) -> Vec<String> {
    if reshapes.is_empty() {
        return Vec::new();
    }
    let notes = reshapes
        .iter()
        .map(|r| match reshape(predicted, r) {
            Ok(done) => format!("{}: {done}", r.describe()),
            Err(why) => format!("{}: not done: {why}", r.describe()),
        })
        .collect();
    predicted.truing = true_seams(&mut predicted.pattern, &mirror_slot_pairs());
    notes
}

/// The panels (names) of `part` in the prediction.
fn panels_of(predicted: &PredictedPattern, part: ReshapedPart) -> Vec<String> {
    predicted
        .panel_slots
        .iter()
        .filter(|(_, slot)| part_slots(part).contains(slot))
        .map(|(name, _)| name.clone())
        .collect()
}

/// One reshape; on failure the pattern is as it was.
fn reshape(predicted: &mut PredictedPattern, r: &Reshape) -> Result<String, String> {
    let part = match r.part {
        Some(part) => part,
        None => [ReshapedPart::Skirt, ReshapedPart::Legs]
            .into_iter()
            .find(|p| !panels_of(predicted, *p).is_empty())
            .ok_or("the garment has no skirt or legs")?,
    };
    let names = panels_of(predicted, part);
    if names.is_empty() {
        return Err(format!("the garment has no {}", part.name()));
    }
    let offset = body_offset(predicted);
    let widened = match r.change {
        Change::HemWiderBy(cm) => Some(widening_factor(predicted, part, cm)?),
        _ => None,
    };
    let before = predicted.pattern.clone();
    let mut measured = Vec::new();
    for name in &names {
        let along = length_direction(&predicted.pattern, &predicted.panel_slots, name, part)
            .ok_or_else(|| format!("{name} lies across its own length"))?;
        let panel = predicted
            .pattern
            .panels
            .get_mut(name)
            .expect("a predicted slot's panel");
        let result = match r.change {
            Change::LengthBy(cm) => lengthen(panel, along, cm).map(|_| format!("{cm:+.1} cm")),
            Change::LengthTo(landmark) => {
                let target = landmark_y(landmark) + offset;
                let drop = drop_per_cm(panel, along);
                if drop < 0.2 {
                    return Err(format!("{name} does not hang down"));
                }
                let cm = (height_range(panel).0 - target) / drop;
                lengthen(panel, along, cm).map(|_| format!("{cm:+.1} cm"))
            }
            Change::HemBy(factor) => {
                scale_hem(panel, along, factor).map(|_| format!("hem ×{factor:.2}"))
            }
            Change::HemWiderBy(cm) => {
                let factor = widened.expect("the factor of a hem widened by cm");
                scale_hem(panel, along, factor)
                    .map(|_| format!("hem ×{factor:.2} ({cm:+.1} cm round)"))
            }
            Change::StraightHem => {
                let factor = width_below_top(panel, along) / hem_width(panel, along);
                scale_hem(panel, along, factor).map(|_| format!("hem ×{factor:.2}"))
            }
        };
        match result {
            Ok(what) if panel.self_intersects() => {
                predicted.pattern = before;
                return Err(format!("{name} {what} would cross its own outline"));
            }
            Ok(what) => measured.push(format!("{name} {what}")),
            Err(e) => {
                predicted.pattern = before;
                return Err(format!("{name}: {}", e.0));
            }
        }
    }
    Ok(measured.join(", "))
}

/// The one hem factor for all of `part`'s panels that makes its hem `cm` longer round each
/// opening ([`hem_round`]), found by the secant method: a slanted or curved hem does not grow in
/// proportion.
fn widening_factor(
    predicted: &PredictedPattern,
    part: ReshapedPart,
    cm: f64,
) -> Result<f64, String> {
    let (pattern, slots) = (&predicted.pattern, &predicted.panel_slots);
    let now = hem_round(pattern, slots, part)?;
    let want = now + cm;
    if want < 1.0 {
        return Err(format!(
            "its hem is {now:.1} cm round: it cannot be {:.1} cm narrower",
            -cm
        ));
    }
    let round_at = |factor: f64| -> Result<f64, String> {
        let mut scaled = pattern.clone();
        for (name, _) in slots.iter().filter(|(_, s)| part_slots(part).contains(s)) {
            let along = length_direction(pattern, slots, name, part)
                .ok_or_else(|| format!("{name} lies across its own length"))?;
            let panel = scaled
                .panels
                .get_mut(name)
                .expect("a predicted slot's panel");
            scale_hem(panel, along, factor).map_err(|e| format!("{name}: {}", e.0))?;
        }
        hem_round(&scaled, slots, part)
    };
    let (mut a, mut round_a) = (1.0, now);
    let mut b = (want / now).clamp(*HEM_FACTORS.start(), *HEM_FACTORS.end());
    for _ in 0..8 {
        let round_b = round_at(b)?;
        if (round_b - want).abs() < 0.05 || (round_b - round_a).abs() < 1e-9 {
            break;
        }
        let next = (b + (want - round_b) * (b - a) / (round_b - round_a))
            .clamp(*HEM_FACTORS.start(), *HEM_FACTORS.end());
        (a, round_a, b) = (b, round_b, next);
    }
    Ok(b)
}

/// How many openings the panels of `part` go round (`panel_slots` giving each panel's class
/// slot): a skirt or a bodice goes once round the body; sleeves and legs once round each side
/// that has panels.
fn openings(panel_slots: &[(String, usize)], part: ReshapedPart) -> f64 {
    if matches!(part, ReshapedPart::Skirt | ReshapedPart::Bodice) {
        return 1.0;
    }
    let side_of = |slot: usize| CLASS_SLOTS[slot].1.split(' ').next();
    let mut sides: Vec<_> = panel_slots
        .iter()
        .filter(|(_, slot)| part_slots(part).contains(slot))
        .filter_map(|(_, slot)| side_of(*slot))
        .collect();
    sides.sort_unstable();
    sides.dedup();
    sides.len().max(1) as f64
}

/// How long (cm) the hem of `part` is round one of its [`openings`] (the skirt's hem round the
/// body, one sleeve's cuff, one leg's hem): its panels' hem lengths ([`hem_length`]) added up,
/// over the openings. `Err` says why it cannot be measured. `panel_slots` gives each panel's
/// class slot.
pub fn hem_round(
    pattern: &Pattern,
    panel_slots: &[(String, usize)],
    part: ReshapedPart,
) -> Result<f64, String> {
    let mut total = 0.0;
    let mut any = false;
    for (name, slot) in panel_slots {
        let Some(panel) = pattern
            .panels
            .get(name)
            .filter(|_| part_slots(part).contains(slot))
        else {
            continue;
        };
        let along = length_direction(pattern, panel_slots, name, part)
            .ok_or_else(|| format!("{name} lies across its own length"))?;
        total += hem_length(panel, along);
        any = true;
    }
    if !any {
        return Err(format!("the garment has no {}", part.name()));
    }
    let round = total / openings(panel_slots, part);
    if round < 1.0 {
        return Err(format!(
            "its hem is {round:.1} cm round: too narrow to measure"
        ));
    }
    Ok(round)
}

/// How far (cm) the garment's body stands above the templates' body: a bodice's top against
/// the templates' shoulder seam, else the top of the skirt, legs or waistband against their
/// waist.
fn body_offset(predicted: &PredictedPattern) -> f64 {
    let top_of = |slots: &[std::ops::RangeInclusive<usize>]| {
        predicted
            .panel_slots
            .iter()
            .filter(|(_, s)| slots.iter().any(|r| r.contains(s)))
            .filter_map(|(name, _)| predicted.pattern.panels.get(name))
            .map(|p| height_range(p).1)
            .fold(None, |m: Option<f64>, y| Some(m.map_or(y, |m| m.max(y))))
    };
    if let Some(shoulder) = top_of(&[part_slots(ReshapedPart::Bodice)]) {
        return shoulder - SHOULDER_SEAM_Y;
    }
    top_of(&[
        part_slots(ReshapedPart::Skirt),
        part_slots(ReshapedPart::Legs),
        17..=18,
    ])
    .map_or(0.0, |waist| waist - WAIST_TOP_Y)
}

/// How long (cm) panel `name` of `part` is as a reshape of that part reads it: its extent from
/// top to hem along [`length_direction`]; `None` for a panel that lies across its own length.
/// `panel_slots` gives each panel's class slot.
pub fn panel_length(
    pattern: &Pattern,
    panel_slots: &[(String, usize)],
    name: &str,
    part: ReshapedPart,
) -> Option<f64> {
    let along = length_direction(pattern, panel_slots, name, part)?;
    Some(Span::of(pattern.panels.get(name)?, along).length())
}

/// The part a slot belongs to for reshapes, if any.
pub fn reshaped_part_of(slot: usize) -> Option<ReshapedPart> {
    [
        ReshapedPart::Bodice,
        ReshapedPart::Sleeves,
        ReshapedPart::Skirt,
        ReshapedPart::Legs,
    ]
    .into_iter()
    .find(|part| part_slots(*part).contains(&slot))
}

/// The direction in panel `name`'s frame from its top to its hem: down for skirts, legs and
/// bodices; for a sleeve from its armhole (its edges sewn to the bodice) to its cuff, along the
/// frame's axis nearest the way away from the armhole, or, when no edge is sewn to the bodice,
/// along its longest extent away from the body's middle.
fn length_direction(
    pattern: &Pattern,
    panel_slots: &[(String, usize)],
    name: &str,
    part: ReshapedPart,
) -> Option<Vec2> {
    let panel = pattern.panels.get(name)?;
    if part != ReshapedPart::Sleeves {
        return panel_direction(panel, [0.0, -1.0, 0.0]);
    }
    let on_bodice = |other: &str| {
        panel_slots
            .iter()
            .any(|(n, slot)| n == other && part_slots(ReshapedPart::Bodice).contains(slot))
    };
    if let Some(along) = away_from_sewn_edges(pattern, name, on_bodice) {
        // Sleeves are drawn on the grain, their length along an axis of the panel's frame; the
        // perpendicular from a slanted sleeve cap leans off it (10° on the typical tee sleeve).
        return Some(if along.x.abs() >= along.y.abs() {
            Vec2::new(along.x.signum(), 0.0)
        } else {
            Vec2::new(0.0, along.y.signum())
        });
    }
    let axis = longest_direction(panel);
    let centre = panel.point_3d(Point::ZERO);
    let along_3d = panel.point_3d(axis.to_point());
    let outward = (along_3d[0] - centre[0]) * centre[0].signum();
    Some(if outward >= 0.0 { axis } else { -axis })
}

/// How far down (cm) the garment's frame moves per cm along `along` in the panel.
fn drop_per_cm(panel: &Panel, along: Vec2) -> f64 {
    let (a, b) = (
        panel.point_3d(Point::ZERO),
        panel.point_3d(along.to_point()),
    );
    a[1] - b[1]
}

/// The heights of a panel's lowest and highest corner in the garment's frame.
fn height_range(panel: &Panel) -> (f64, f64) {
    panel
        .vertices
        .iter()
        .map(|v| panel.point_3d(*v)[1])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        })
}
