//! Closing an open front: an instruction that turns off the left front of a garment whose scan
//! shows an open front ("make it a t-shirt" on a jacket) leaves the network's right front, a
//! half front. It is made the whole front, cut on the fold at its centre front: the half and its
//! reflection ([`pattern::fold::unfold`]), each seam of the half reflected onto the free edge of
//! the panel across the body (the back's other side and shoulder, the other sleeve's armhole).

use design::{Instruction, SlotState};
use kurbo::Point;
use pattern::Pattern;
use pattern::classes::mirror_slot_pairs;
use pattern::fold::unfold;
use pattern::stitch::{Stitch, StitchSide};
use pattern::true_seams;

use crate::pattern_predictor::PredictedPattern;
use crate::typical_outline::counterpart_slot;

/// The class slots of the right front (the whole front of a closed garment) and the left front.
const FRONT: usize = 0;
const LEFT_FRONT: usize = 1;
/// The back's class slot, whose middle is the body's.
const BACK: usize = 2;

/// A reflected seam finds its edge only within this distance (cm, in 3D) of where the
/// reflection of the half's seam partner lies.
const REFLECTED_SEAM_REACH_CM: f64 = 10.0;

/// Closes `predicted`'s front when `shown` (the network's vote on the scan) has a left front and
/// the prediction, under `instruction`, has a front but no left front and does not sketch the
/// front; trues the seams. Says what was done, or why the front stayed open.
pub fn close_front(
    predicted: &mut PredictedPattern,
    shown: &[bool],
    instruction: &Instruction,
) -> Option<String> {
    let active = predicted.active_slots();
    let sketched = matches!(instruction.slots.get(FRONT), Some(SlotState::Sketch(_)));
    if !shown.get(LEFT_FRONT).copied().unwrap_or(false)
        || active[LEFT_FRONT]
        || !active[FRONT]
        || sketched
    {
        return None;
    }
    let name = predicted.panel_in_slot(FRONT)?;
    let middle = body_middle(predicted);
    let pattern = &predicted.pattern;
    let half = &pattern.panels[&name];
    // The centre front: the free edge nearest the body's middle.
    let fold = (0..half.edges.len())
        .filter(|&e| pattern.stitch_of(&StitchSide::new(&name, e)).is_none())
        .min_by(|&a, &b| {
            let off = |e: usize| (edge_middle_3d(pattern, &name, e)[0] - middle).abs();
            off(a).total_cmp(&off(b))
        });
    let Some(fold) = fold else {
        return Some(format!(
            "{name}: left open: every edge of the half front is sewn, none is its centre front"
        ));
    };
    let Some(whole) = unfold(half, fold) else {
        return Some(format!("{name}: left open: its centre front has no length"));
    };
    // The half's seams, renumbered, and each reflected onto the free edge across the body.
    let mut stitches = Vec::new();
    let mut reflected = Vec::new();
    for stitch in &pattern.stitches {
        let ours = stitch.sides.iter().position(|s| s.panel == name);
        let Some(i) = ours else {
            stitches.push(stitch.clone());
            continue;
        };
        let (side, partner) = (&stitch.sides[i], &stitch.sides[1 - i]);
        let (Some(kept), Some(image)) = (whole.kept[side.edge], whole.reflected[side.edge]) else {
            continue;
        };
        stitches.push(Stitch::new(StitchSide::new(&name, kept), partner.clone()));
        reflected.push((image, partner.clone()));
    }
    let mut taken: Vec<StitchSide> = Vec::new();
    let mut sewn = 0;
    for (image, partner) in reflected {
        let Some(across) = edge_across(predicted, &partner, middle, &taken) else {
            continue;
        };
        taken.push(across.clone());
        stitches.push(Stitch::new(StitchSide::new(&name, image), across));
        sewn += 1;
    }
    let pattern = &mut predicted.pattern;
    pattern.panels.insert(name.clone(), whole.panel);
    pattern.stitches = stitches;
    predicted.truing = true_seams(pattern, &mirror_slot_pairs());
    Some(format!(
        "{name}: closed at its centre front (the scan shows an open front): the half and its \
         reflection, {sewn} seams reflected across the body"
    ))
}

/// The body's middle (cm, the garment frame's x): the back's, else the frame's origin.
fn body_middle(predicted: &PredictedPattern) -> f64 {
    let Some(back) = predicted.panel_in_slot(BACK) else {
        return 0.0;
    };
    let panel = &predicted.pattern.panels[&back];
    let xs: Vec<f64> = panel
        .vertices
        .iter()
        .map(|v| panel.point_3d(*v)[0])
        .collect();
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        });
    if lo.is_finite() { (lo + hi) / 2.0 } else { 0.0 }
}

/// Where in 3D the middle of edge `edge` of panel `name` lies (the middle of its chord).
fn edge_middle_3d(pattern: &Pattern, name: &str, edge: usize) -> [f64; 3] {
    let panel = &pattern.panels[name];
    let (a, b) = panel.edge_points(edge);
    panel.point_3d(Point::new((a.x + b.x) / 2.0, (a.y + b.y) / 2.0))
}

/// The free edge, not in `taken`, of the panel across the body from `partner`'s (its
/// counterpart's, or its own for a panel across the middle such as the back) whose middle lies
/// nearest the reflection of `partner`'s across the body's middle `middle`, within
/// [`REFLECTED_SEAM_REACH_CM`].
fn edge_across(
    predicted: &PredictedPattern,
    partner: &StitchSide,
    middle: f64,
    taken: &[StitchSide],
) -> Option<StitchSide> {
    let pattern = &predicted.pattern;
    let slot = predicted
        .panel_slots
        .iter()
        .find(|(n, _)| *n == partner.panel)?
        .1;
    let across = counterpart_slot(slot)
        .and_then(|c| predicted.panel_in_slot(c))
        .unwrap_or_else(|| partner.panel.clone());
    let [x, y, z] = edge_middle_3d(pattern, &partner.panel, partner.edge);
    let target = [2.0 * middle - x, y, z];
    let distance = |e: usize| {
        let m = edge_middle_3d(pattern, &across, e);
        ((m[0] - target[0]).powi(2) + (m[1] - target[1]).powi(2) + (m[2] - target[2]).powi(2))
            .sqrt()
    };
    (0..pattern.panels[&across].edges.len())
        .map(|e| StitchSide::new(&across, e))
        .filter(|side| pattern.stitch_of(side).is_none() && !taken.contains(side))
        .map(|side| (distance(side.edge), side))
        .filter(|(d, _)| *d <= REFLECTED_SEAM_REACH_CM)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, side)| side)
}
