//! Turning a scan about its vertical so that its widest horizontal direction runs along X, as
//! in every garment the network learned from (sleeves and legs spread left to right, the front
//! towards +Z). A file turned a quarter, or by any yaw, comes back to within a half turn: which
//! of the two opposite directions is the front, the shape of the spread cannot tell.

use glam::Mat3;

use crate::mesh::ScanMesh;
use crate::spread::Spread;

/// The widest horizontal spread must be this many times the narrowest (in standard deviation)
/// before the scan is turned; a rounder spread says nothing about its facing. This was 1.3, and
/// 9 of the 44 validation garments of val9001 were left as the file had them, so they reached
/// the network turned when the file was. At 1.05 (with [`LOOSE_TURN_TOLERANCE_DEG`]), of the
/// validation garments written turned 35° and −60° (`tailor frames`, val9001 and val9002, splits
/// `valid` and `valid_unseen`, 143 garments), 99 to 100% give the slot set of the unturned file
/// (82.8 to 92.9% at 1.3); 1.02 and 1.0 gave the same figures.
const ROUND_SPREAD_RATIO: f64 = 1.05;

/// A spread at least this many times as wide as deep has a clear widest direction; a rounder
/// one's runs up to 19° off its garment's left-to-right in the validation garments' own files.
const CLEAR_SPREAD_RATIO: f64 = 1.3;

/// Turns smaller than this many degrees are left alone: the garment already faces the model.
const TURN_TOLERANCE_DEG: f64 = 10.0;

/// The same for a spread rounder than [`CLEAR_SPREAD_RATIO`], whose widest direction is less
/// sure: above the 19° by which such garments' widest directions ran off in their own files
/// (val9001 and val9002 validation splits), so that none of them is turned.
const LOOSE_TURN_TOLERANCE_DEG: f64 = 20.0;

/// The angle in radians, from +X towards +Z, of the mesh's widest horizontal direction (the
/// major axis of its area-weighted surface in the XZ plane), and how many times wider than the
/// narrowest it is; `None` for a mesh with no area.
fn widest_direction(mesh: &ScanMesh) -> Option<(f64, f64)> {
    let c = Spread::of(mesh)?.covariance;
    let (xx, zz, xz) = (c.x_axis.x, c.z_axis.z, c.x_axis.z);
    // The eigenvalues of the 2x2 covariance and the major axis's angle.
    let half_trace = (xx + zz) / 2.0;
    let spread = (((xx - zz) / 2.0).powi(2) + xz * xz).sqrt();
    let (major, minor) = (half_trace + spread, (half_trace - spread).max(1e-12));
    let angle = 0.5 * (2.0 * xz).atan2(xx - zz);
    Some((angle, (major / minor).sqrt()))
}

/// The turn about +Y that brings `mesh`'s widest horizontal direction onto X, when the spread
/// is not round and that direction is more than [`TURN_TOLERANCE_DEG`] off
/// ([`LOOSE_TURN_TOLERANCE_DEG`] for a spread that is not clearly wider than deep), else none,
/// and a note on it.
pub fn facing_turn(mesh: &ScanMesh) -> (Mat3, String) {
    let Some((angle, ratio)) = widest_direction(mesh) else {
        return (
            Mat3::IDENTITY,
            "facing: as in the file (it has no area)".into(),
        );
    };
    let degrees = angle.to_degrees();
    if ratio < ROUND_SPREAD_RATIO {
        let note = format!(
            "facing: as in the file (its horizontal spread is nearly round, {ratio:.2} to 1)"
        );
        return (Mat3::IDENTITY, note);
    }
    let tolerance = if ratio < CLEAR_SPREAD_RATIO {
        LOOSE_TURN_TOLERANCE_DEG
    } else {
        TURN_TOLERANCE_DEG
    };
    if degrees.abs() <= tolerance {
        let note = "facing: as in the file (widest left to right, front towards +Z)".into();
        return (Mat3::IDENTITY, note);
    }
    // A right-handed turn by `angle` about +Y takes the direction `angle` from +X towards +Z
    // onto +X: x' = x cos + z sin, z' = -x sin + z cos.
    let note = format!(
        "facing: turned {:.0}° about the vertical so that its widest direction runs left to right (the front may still be the back: the flip says so)",
        -degrees
    );
    (Mat3::from_rotation_y(angle as f32), note)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat cross seen from above: a bar `long` cm by 20 cm along `direction` (degrees from
    /// +X towards +Z) and a bar 20 cm by `across` cm across it, like a T-posed top.
    fn cross(direction: f64, long: f64, across: f64) -> ScanMesh {
        let (s, c) = direction.to_radians().sin_cos();
        let turn = |x: f64, z: f64| [(x * c - z * s) as f32, 0.0, (x * s + z * c) as f32];
        let bar = |w: f64, d: f64| [turn(-w, -d), turn(w, -d), turn(w, d), turn(-w, d)];
        let positions = [bar(long / 2.0, 10.0), bar(10.0, across / 2.0)].concat();
        ScanMesh {
            positions,
            triangles: vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]],
            ..ScanMesh::default()
        }
    }

    fn turn_mesh(mesh: &mut ScanMesh, turn: Mat3) {
        for p in &mut mesh.positions {
            *p = (turn * glam::Vec3::from_array(*p)).to_array();
        }
    }

    #[test]
    fn a_scan_turned_a_quarter_is_turned_back_to_run_left_to_right() {
        for direction in [90.0, -90.0, 35.0, -60.0, 135.0] {
            let mut mesh = cross(direction, 160.0, 30.0);
            let (turn, note) = facing_turn(&mesh);
            turn_mesh(&mut mesh, turn);
            let (angle, _) = widest_direction(&mesh).unwrap();
            assert!(
                angle.to_degrees().abs() < 1.0,
                "{direction}: {}",
                angle.to_degrees()
            );
            assert!(note.starts_with("facing: turned"), "{note}");
        }
    }

    #[test]
    fn a_scan_facing_the_model_is_left_as_it_is() {
        let (turn, note) = facing_turn(&cross(4.0, 160.0, 30.0));
        assert_eq!(turn, Mat3::IDENTITY);
        assert!(note.starts_with("facing: as in the file"), "{note}");
    }

    #[test]
    fn a_spread_a_little_wider_than_deep_is_turned_when_far_enough_off() {
        let (_, ratio) = widest_direction(&cross(50.0, 140.0, 120.0)).unwrap();
        assert!(
            (ROUND_SPREAD_RATIO..CLEAR_SPREAD_RATIO).contains(&ratio),
            "{ratio}"
        );
        let mut mesh = cross(50.0, 140.0, 120.0);
        let (turn, note) = facing_turn(&mesh);
        turn_mesh(&mut mesh, turn);
        let (angle, _) = widest_direction(&mesh).unwrap();
        assert!(angle.to_degrees().abs() < 1.0, "{}", angle.to_degrees());
        assert!(note.starts_with("facing: turned"), "{note}");
        // 15° off is within the looser tolerance of a spread this round, not that of a long one.
        let (turn, note) = facing_turn(&cross(15.0, 140.0, 120.0));
        assert_eq!(turn, Mat3::IDENTITY, "{note}");
        let (turn, _) = facing_turn(&cross(15.0, 160.0, 30.0));
        assert_ne!(turn, Mat3::IDENTITY);
    }

    #[test]
    fn a_round_spread_is_not_turned() {
        let (turn, note) = facing_turn(&cross(50.0, 120.0, 120.0));
        assert_eq!(turn, Mat3::IDENTITY);
        assert!(note.contains("nearly round"), "{note}");
    }
}
