//! Fitting the drape-back to its scan: the predicted pattern moved onto our body, and the arms
//! of the draped garment turned down to the scan's pose.
//!
//! The network places panels in the scan's own frame (cm), and a file made elsewhere puts the
//! garment anywhere: feet at the origin, or centred, where our body has its pelvis at the
//! origin. Sewn where the network put them, such panels land round the body's head. The shift
//! that puts them on our body is found per panel from the templates: each class slot's panel
//! has a usual place on the body (its top and its centre across and front to back, averaged
//! over the bundled templates), and the median over the predicted panels of the distance to it
//! moves the whole pattern.
//!
//! The network gives sleeves their T-pose placement whatever the scan's arms do, so the
//! garment is sewn in the T-pose; a scan whose arms hang lower is compared with the draped
//! sleeves turned down about the shoulders to the angles, from [`ARM_ANGLES_DEG`], that bring
//! the two closest: first both arms alike, then the left and then the right on its own.

use std::sync::OnceLock;

use drape::Vec3;
use drape::cloud::symmetric_chamfer;
use pattern::classes::{PANEL_CLASS_COUNT, class_slot};
use pattern::templates::{GARMENT_TYPES, template};
use pattern::{Panel, Pattern};
use training::scan_like::lower_arms;

/// The arm angles from the body (degrees) tried for the scan's pose, every 5 degrees: 90 is the
/// T-pose, 20 arms nearly down.
pub const ARM_ANGLES_DEG: [f32; 15] = [
    90.0, 85.0, 80.0, 75.0, 70.0, 65.0, 60.0, 55.0, 50.0, 45.0, 40.0, 35.0, 30.0, 25.0, 20.0,
];

/// How far (degrees) each arm's angle may be fitted from the angle that fits both alike.
const ARM_SPREAD_DEG: f32 = 15.0;

/// The flattening tolerance (cm) of outlines whose 3D extent is measured.
const OUTLINE_TOLERANCE_CM: f64 = 0.5;

/// Where a panel sits in 3D (cm): the centre of its box across (x) and front to back (z), and
/// its top (y).
fn anchor(panel: &Panel) -> [f64; 3] {
    let points: Vec<[f64; 3]> = panel
        .flatten(OUTLINE_TOLERANCE_CM)
        .into_iter()
        .map(|p| panel.point_3d(p))
        .collect();
    let range = |i: usize| {
        points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[i]), hi.max(p[i]))
            })
    };
    let ((x0, x1), (_, y1), (z0, z1)) = (range(0), range(1), range(2));
    [(x0 + x1) / 2.0, y1, (z0 + z1) / 2.0]
}

/// Each slot's usual anchor on our body: the mean over the bundled templates' panels of that
/// slot (`None` for a slot no template has).
fn slot_anchors() -> &'static [Option<[f64; 3]>; PANEL_CLASS_COUNT] {
    static ANCHORS: OnceLock<[Option<[f64; 3]>; PANEL_CLASS_COUNT]> = OnceLock::new();
    ANCHORS.get_or_init(|| {
        let mut sums = [([0.0f64; 3], 0usize); PANEL_CLASS_COUNT];
        for garment_type in GARMENT_TYPES {
            let pattern = template(garment_type).expect("every garment type has a template");
            for (name, panel) in &pattern.panels {
                if let Some(slot) = class_slot(garment_type, name) {
                    let a = anchor(panel);
                    let (sum, count) = &mut sums[slot];
                    (0..3).for_each(|i| sum[i] += a[i]);
                    *count += 1;
                }
            }
        }
        sums.map(|(sum, count)| (count > 0).then(|| sum.map(|s| s / count as f64)))
    })
}

/// The class slot of each of `pattern`'s panels, as template `garment_type` names them (a
/// panel no class holds is left out).
pub fn template_slots(pattern: &Pattern, garment_type: &str) -> Vec<(String, usize)> {
    pattern
        .panels
        .keys()
        .filter_map(|name| Some((name.clone(), class_slot(garment_type, name)?)))
        .collect()
}

/// The middle value of `values` (the mean of the two middle ones), 0 for none.
fn middle(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    match values.len() {
        0 => 0.0,
        n if n % 2 == 1 => values[n / 2],
        n => (values[n / 2 - 1] + values[n / 2]) / 2.0,
    }
}

/// The shift (cm) that puts `pattern` on our body: per axis, the median over its panels
/// (`panel_slots` gives each one's class slot) of the distance from the panel's anchor to its
/// slot's usual one; zero when no panel has a slot.
pub fn shift_onto_body(pattern: &Pattern, panel_slots: &[(String, usize)]) -> [f64; 3] {
    let anchors = slot_anchors();
    let mut offsets: [Vec<f64>; 3] = Default::default();
    for (name, slot) in panel_slots {
        let (Some(panel), Some(Some(usual))) = (pattern.panels.get(name), anchors.get(*slot))
        else {
            continue;
        };
        let here = anchor(panel);
        (0..3).for_each(|i| offsets[i].push(usual[i] - here[i]));
    }
    offsets.map(|mut o| middle(&mut o))
}

/// `pattern` moved by `shift` (cm).
pub fn shifted(pattern: &Pattern, shift: [f64; 3]) -> Pattern {
    let mut moved = pattern.clone();
    for panel in moved.panels.values_mut() {
        (0..3).for_each(|i| panel.translation[i] += shift[i]);
    }
    moved
}

/// `points` with their centroid moved onto `onto`'s.
fn centred_on(points: &[Vec3], onto: &[Vec3]) -> Vec<Vec3> {
    let offset = centroid(onto) - centroid(points);
    points.iter().map(|p| *p + offset).collect()
}

/// The mean of `points` (the origin for none).
fn centroid(points: &[Vec3]) -> Vec3 {
    let sum = points.iter().fold(Vec3::new(0.0, 0.0, 0.0), |s, p| s + *p);
    sum * (1.0 / points.len().max(1) as f32)
}

/// The symmetric Chamfer distance (cm) from `input` to `surface` (each point's class slot in
/// `slots`) with its arms turned down to `angles` (left, right; degrees from the body),
/// centroids put together.
fn posed_chamfer(surface: &[Vec3], slots: &[u8], input: &[Vec3], angles: [f32; 2]) -> Option<f64> {
    let mut points: Vec<[f32; 3]> = surface.iter().map(|p| [p.x, p.y, p.z]).collect();
    lower_arms(&mut points, slots, angles);
    let posed: Vec<Vec3> = points.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect();
    symmetric_chamfer(&centred_on(input, &posed), &posed)
}

/// How the draped garment's arms fit the scan best, and how far it is from the scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmFit {
    /// The arm angles from the body (left, right; degrees, 90 the T-pose).
    pub angles_deg: [f32; 2],
    /// The symmetric Chamfer distance (cm) at those angles.
    pub chamfer_cm: f64,
    /// The same distance with the arms in the T-pose.
    pub t_pose_chamfer_cm: f64,
}

/// The scan's pose as the draped garment's surface `surface` (each point's class slot in
/// `slots`) best matches `input`: the arm angles (left, right) of [`ARM_ANGLES_DEG`] whose
/// turned-down surface has the least symmetric Chamfer distance (cm) to `input`, centroids put
/// together; `None` when either cloud is empty. Both arms are fitted alike first, then the two
/// together within [`ARM_SPREAD_DEG`] of that angle.
pub fn fitted_arms(surface: &[Vec3], slots: &[u8], input: &[Vec3]) -> Option<ArmFit> {
    let alike: Vec<([f32; 2], f64)> = ARM_ANGLES_DEG
        .iter()
        .map(|&a| Some(([a, a], posed_chamfer(surface, slots, input, [a, a])?)))
        .collect::<Option<_>>()?;
    // The first angle tried is the T-pose.
    let t_pose_chamfer_cm = alike.first()?.1;
    let least =
        |tried: &mut dyn Iterator<Item = ([f32; 2], f64)>| tried.min_by(|a, b| a.1.total_cmp(&b.1));
    let ([best, _], _) = least(&mut alike.iter().copied())?;
    let near: Vec<f32> = ARM_ANGLES_DEG
        .into_iter()
        .filter(|a| (a - best).abs() <= ARM_SPREAD_DEG)
        .collect();
    let (angles_deg, chamfer_cm) = least(&mut near.iter().flat_map(|&l| {
        near.iter().filter_map(move |&r| {
            let angles = [l, r];
            Some((angles, posed_chamfer(surface, slots, input, angles)?))
        })
    }))?;
    Some(ArmFit {
        angles_deg,
        chamfer_cm,
        t_pose_chamfer_cm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::CLASS_SLOTS;

    #[test]
    fn a_template_on_the_body_needs_almost_no_shift_and_a_moved_one_is_moved_back() {
        let tee = template("tee").unwrap();
        let slots = template_slots(&tee, "tee");
        let own = shift_onto_body(&tee, &slots);
        assert!(own.iter().all(|d| d.abs() < 3.0), "{own:?}");
        // As a file with the feet at the origin would put it: 112 cm up, and off to one side.
        let moved = shifted(&tee, [4.0, 112.0, -6.0]);
        let back = shift_onto_body(&moved, &slots);
        for i in 0..3 {
            assert!((back[i] - (own[i] - [4.0, 112.0, -6.0][i])).abs() < 1e-6);
        }
    }

    #[test]
    fn the_centroid_is_the_mean_point() {
        let points = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 4.0, -6.0)];
        assert_eq!(centroid(&points), Vec3::new(1.0, 2.0, -3.0));
    }

    #[test]
    fn panels_without_a_slot_leave_the_pattern_where_it_is() {
        let tee = template("tee").unwrap();
        assert_eq!(shift_onto_body(&tee, &[]), [0.0; 3]);
    }

    #[test]
    fn every_slot_has_a_usual_place_and_fronts_lie_before_backs() {
        let anchors = slot_anchors();
        assert!(anchors.iter().all(Option::is_some));
        let z = |key: &str| {
            let slot = CLASS_SLOTS.iter().position(|(k, _)| *k == key).unwrap();
            anchors[slot].unwrap()[2]
        };
        assert!(z("top_front") > z("top_back") + 10.0);
        assert!(z("skirt_front") > z("skirt_back") + 10.0);
    }

    #[test]
    fn the_arm_angle_found_is_the_one_the_scan_was_posed_at() {
        // A T-shaped cloud: a torso column and two horizontal arms, the arms' points in the
        // sleeve slots; the "scan" is the same cloud with the left arm turned down to 50
        // degrees from the body and the right to 35.
        let slot = |key: &str| CLASS_SLOTS.iter().position(|(k, _)| *k == key).unwrap() as u8;
        let mut points = Vec::new();
        let mut slots = Vec::new();
        for i in 0..40 {
            for j in 0..10 {
                points.push([j as f32 * 3.0 - 15.0, i as f32 * 2.0 - 40.0, 0.0]);
                slots.push(slot("top_front"));
            }
        }
        for side in [1.0f32, -1.0] {
            for i in 0..30 {
                for j in 0..5 {
                    points.push([side * (16.0 + i as f32 * 2.0), 30.0 + j as f32 * 2.0, 0.0]);
                    slots.push(slot(if side > 0.0 { "sleeve_lf" } else { "sleeve_rf" }));
                }
            }
        }
        let mut scan = points.clone();
        lower_arms(&mut scan, &slots, [50.0, 35.0]);
        let as_vec = |p: &[[f32; 3]]| -> Vec<Vec3> {
            p.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect()
        };
        let fit = fitted_arms(&as_vec(&points), &slots, &as_vec(&scan)).unwrap();
        assert_eq!(fit.angles_deg, [50.0, 35.0]);
        assert!(fit.chamfer_cm < 1e-3, "{fit:?}");
        assert!(fit.t_pose_chamfer_cm > 1.0, "{fit:?}");
        let t_pose = fitted_arms(&as_vec(&points), &slots, &as_vec(&points)).unwrap();
        assert_eq!(t_pose.angles_deg, [90.0; 2]);
    }
}
