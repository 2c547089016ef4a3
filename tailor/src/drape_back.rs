//! The drape-back check (issue 15): a predicted pattern sewn and draped with our simulator on
//! the T-pose body that fits it, and the symmetric Chamfer distance (cm) between the cloud the
//! network was given and the draped garment's surface, the two clouds' centroids put together
//! (the draped garment sits on our body, the input wherever its file put it). It tells a user
//! "this pattern makes your garment" when no true pattern exists.

use anyhow::{Context, Result};
use drape::Vec3;
use drape::body::{Body, BodyPose, body_for};
use drape::cloth::Cloth;
use drape::cloud::{sample_surface, symmetric_chamfer};
use drape::drape::{DrapeParams, drape};
use pattern::Pattern;
use predict::SAMPLING_SEED;

/// Points of each cloud that the Chamfer distance compares.
pub const CHAMFER_POINTS: usize = 2048;

/// A pattern draped back and how far it lands from its input.
pub struct DrapeBack {
    /// The body it was draped on.
    pub body: &'static Body,
    /// The draped garment (cm).
    pub cloth: Cloth,
    /// Whether the drape passed the simulator's quality checks.
    pub passed: bool,
    /// The symmetric Chamfer distance (cm), `None` when either cloud is empty.
    pub chamfer_cm: Option<f64>,
}

/// Drapes `pattern` on its T-pose body and measures it against `cloud` (cm), of which at most
/// [`CHAMFER_POINTS`] evenly spread points are compared.
pub fn drape_back(pattern: &Pattern, cloud: &[[f32; 3]]) -> Result<DrapeBack> {
    let body = body_for(pattern, BodyPose::TPose);
    let draped = drape(pattern, body, &DrapeParams::default()).context("sewing the prediction")?;
    let input: Vec<Vec3> = cloud
        .iter()
        .step_by((cloud.len() / CHAMFER_POINTS).max(1))
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    let surface = sample_surface(&draped.cloth, CHAMFER_POINTS, SAMPLING_SEED).points;
    let offset = centroid(&surface) - centroid(&input);
    let moved: Vec<Vec3> = input.iter().map(|p| *p + offset).collect();
    Ok(DrapeBack {
        body,
        passed: draped.accepted(),
        chamfer_cm: symmetric_chamfer(&moved, &surface),
        cloth: draped.cloth,
    })
}

/// The middle value of `values` (the upper of the two middle ones), `None` for none.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied()
}

/// The mean of `points` (the origin for none).
fn centroid(points: &[Vec3]) -> Vec3 {
    let sum = points.iter().fold(Vec3::new(0.0, 0.0, 0.0), |s, p| s + *p);
    sum * (1.0 / points.len().max(1) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::templates::template;

    #[test]
    fn the_centroid_is_the_mean_point() {
        let points = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 4.0, -6.0)];
        assert_eq!(centroid(&points), Vec3::new(1.0, 2.0, -3.0));
    }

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
        let own = drape_back(&skirt, &[]).unwrap();
        let cloud: Vec<[f32; 3]> = sample_surface(&own.cloth, 4096, 7)
            .points
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect();
        let near = drape_back(&skirt, &cloud).unwrap().chamfer_cm.unwrap();
        let wide: Vec<[f32; 3]> = cloud.iter().map(|p| [p[0] * 1.5, p[1], p[2]]).collect();
        let far = drape_back(&skirt, &wide).unwrap().chamfer_cm.unwrap();
        assert!(near < 1.0, "{near}");
        assert!(far > 2.0 * near + 1.0, "{near} {far}");
    }
}
