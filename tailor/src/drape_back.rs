//! The drape-back check (issue 15): a predicted pattern moved onto our body, sewn and draped
//! with our simulator on the T-pose body that fits it, and the symmetric Chamfer distance (cm)
//! between the cloud the network was given and the draped garment's surface, its arms turned
//! down to the scan's pose and the two clouds' centroids put together (the draped garment
//! sits on our body, the input wherever its file put it; see [`crate::body_fit`]). It tells a
//! user "this pattern makes your garment" when no true pattern exists.

use anyhow::{Context, Result};
use drape::Vec3;
use drape::body::{Body, BodyPose, body_for};
use drape::cloth::Cloth;
use drape::cloud::sample_surface;
use drape::drape::{DrapeParams, drape};
use drape::points_file::NO_SLOT;
use pattern::Pattern;
use predict::SAMPLING_SEED;

use crate::body_fit::{fitted_arms, shift_onto_body, shifted};

/// Points of each cloud that the Chamfer distance compares: as many as the network is given of
/// a scan, so that the spacing of the draped garment's sample (about 1.5 cm on a tee) adds
/// little to the distance.
pub const CHAMFER_POINTS: usize = predict::SCAN_POINTS;

/// A pattern draped back and how far it lands from its input.
pub struct DrapeBack {
    /// The body it was draped on.
    pub body: &'static Body,
    /// The draped garment (cm).
    pub cloth: Cloth,
    /// Whether the drape passed the simulator's quality checks.
    pub passed: bool,
    /// The checks it failed, each with its figure ("some edge stretched …").
    pub failed_checks: Vec<String>,
    /// The shift (cm) that moved the prediction onto the body.
    pub shift_cm: [f64; 3],
    /// The arm angles from the body (left, right; degrees, 90 the T-pose) at which the draped
    /// garment is closest to the input; `None` when either cloud is empty.
    pub arm_angles_deg: Option<[f32; 2]>,
    /// The symmetric Chamfer distance (cm) at those angles, `None` when either cloud is empty.
    pub chamfer_cm: Option<f64>,
    /// The same distance with the arms left in the T-pose.
    pub t_pose_chamfer_cm: Option<f64>,
}

/// Moves `pattern` (`panel_slots` gives each panel's class slot) onto its T-pose body, drapes it
/// there and measures it against `cloud` (cm), of which at most [`CHAMFER_POINTS`] evenly
/// spread points are compared.
pub fn drape_back(
    pattern: &Pattern,
    panel_slots: &[(String, usize)],
    cloud: &[[f32; 3]],
) -> Result<DrapeBack> {
    let shift_cm = shift_onto_body(pattern, panel_slots);
    let pattern = shifted(pattern, shift_cm);
    let body = body_for(&pattern, BodyPose::TPose);
    let draped = drape(&pattern, body, &DrapeParams::default()).context("sewing the prediction")?;
    let input: Vec<Vec3> = cloud
        .iter()
        .step_by((cloud.len() / CHAMFER_POINTS).max(1))
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    let sample = sample_surface(&draped.cloth, CHAMFER_POINTS, SAMPLING_SEED);
    let slot_of_panel: Vec<u8> = draped
        .cloth
        .panel_names
        .iter()
        .map(|name| {
            panel_slots
                .iter()
                .find(|(n, _)| n == name)
                .map_or(NO_SLOT, |&(_, slot)| slot as u8)
        })
        .collect();
    let slots: Vec<u8> = sample
        .labels
        .iter()
        .map(|&l| slot_of_panel[l as usize])
        .collect();
    let fitted = fitted_arms(&sample.points, &slots, &input);
    Ok(DrapeBack {
        body,
        passed: draped.accepted(),
        failed_checks: draped.rejections.iter().map(|r| r.to_string()).collect(),
        shift_cm,
        arm_angles_deg: fitted.map(|f| f.angles_deg),
        chamfer_cm: fitted.map(|f| f.chamfer_cm),
        t_pose_chamfer_cm: fitted.map(|f| f.t_pose_chamfer_cm),
        cloth: draped.cloth,
    })
}

/// The middle value of `values` (the upper of the two middle ones), `None` for none.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body_fit::template_slots;
    use pattern::templates::template;

    #[test]
    fn the_median_is_the_middle_value() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(3.0));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn a_skirt_draped_back_lands_near_its_own_drape_and_far_from_a_moved_one() {
        // The skirt's own drape, sampled, is its input: the distance is the two samplings'
        // spread (well under a centimetre); the same cloud stretched to 1.5 times its width is
        // centimetres off.
        let skirt = template("skirt_2_panels").unwrap();
        let slots = template_slots(&skirt, "skirt_2_panels");
        let own = drape_back(&skirt, &slots, &[]).unwrap();
        let cloud: Vec<[f32; 3]> = sample_surface(&own.cloth, 4096, 7)
            .points
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect();
        let near = drape_back(&skirt, &slots, &cloud)
            .unwrap()
            .chamfer_cm
            .unwrap();
        let wide: Vec<[f32; 3]> = cloud.iter().map(|p| [p[0] * 1.5, p[1], p[2]]).collect();
        let far = drape_back(&skirt, &slots, &wide)
            .unwrap()
            .chamfer_cm
            .unwrap();
        assert!(near < 1.0, "{near}");
        assert!(far > 2.0 * near + 1.0, "{near} {far}");
    }
}
