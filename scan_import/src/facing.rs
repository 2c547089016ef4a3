//! Turning a scan about its vertical so that its widest horizontal direction runs along X, as
//! in every garment the network learned from (sleeves and legs spread left to right, the front
//! towards +Z). A file turned a quarter, or by any yaw, comes back to within a half turn: which
//! of the two opposite directions is the front, the shape of the spread cannot tell.

use crate::mesh::{ScanMesh, triangle_area};

/// The widest horizontal spread must be this many times the narrowest (in standard deviation)
/// before the scan is turned; a rounder spread (a skirt) says nothing about its facing.
const CLEAR_SPREAD_RATIO: f64 = 1.3;

/// Turns smaller than this many degrees are left alone: the garment already faces the model.
const TURN_TOLERANCE_DEG: f64 = 10.0;

/// The angle in radians, from +X towards +Z, of the mesh's widest horizontal direction (the
/// major axis of its area-weighted surface in the XZ plane), and how many times wider than the
/// narrowest it is; `None` for a mesh with no area.
fn widest_direction(mesh: &ScanMesh) -> Option<(f64, f64)> {
    // The surface's area, first and second moments in (x, z), exact per triangle:
    // the integral of p pᵀ over a triangle is A/12 (Σ vᵢ vᵢᵀ + s sᵀ), s = Σ vᵢ.
    let (mut area, mut first, mut second) = (0.0, [0.0f64; 2], [0.0f64; 3]);
    for &t in &mesh.triangles {
        let Some(c) = mesh.corners(t) else { continue };
        let a = triangle_area(c);
        let v = c.map(|p| [p[0] as f64, p[2] as f64]);
        let sum = [0, 1].map(|k| v[0][k] + v[1][k] + v[2][k]);
        let moment = |i: usize, j: usize| {
            a / 12.0 * (v.iter().map(|p| p[i] * p[j]).sum::<f64>() + sum[i] * sum[j])
        };
        area += a;
        first[0] += a * sum[0] / 3.0;
        first[1] += a * sum[1] / 3.0;
        second[0] += moment(0, 0);
        second[1] += moment(1, 1);
        second[2] += moment(0, 1);
    }
    if area <= 0.0 {
        return None;
    }
    let mean = first.map(|m| m / area);
    let xx = second[0] / area - mean[0] * mean[0];
    let zz = second[1] / area - mean[1] * mean[1];
    let xz = second[2] / area - mean[0] * mean[1];
    // The eigenvalues of the 2x2 covariance and the major axis's angle.
    let half_trace = (xx + zz) / 2.0;
    let spread = (((xx - zz) / 2.0).powi(2) + xz * xz).sqrt();
    let (major, minor) = (half_trace + spread, (half_trace - spread).max(1e-12));
    let angle = 0.5 * (2.0 * xz).atan2(xx - zz);
    Some((angle, (major / minor).sqrt()))
}

/// Turns `mesh` about +Y so that its widest horizontal direction runs along X, when that
/// direction is clear and more than [`TURN_TOLERANCE_DEG`] off, noting what was done.
pub fn face_the_model(mesh: &mut ScanMesh, notes: &mut Vec<String>) {
    let Some((angle, ratio)) = widest_direction(mesh) else {
        return;
    };
    let degrees = angle.to_degrees();
    if ratio < CLEAR_SPREAD_RATIO {
        notes.push(format!(
            "facing: as in the file (its horizontal spread is nearly round, {ratio:.2} to 1)"
        ));
        return;
    }
    if degrees.abs() <= TURN_TOLERANCE_DEG {
        notes.push("facing: as in the file (widest left to right, front towards +Z)".into());
        return;
    }
    // Rotating by -angle about +Y brings the widest direction onto +X: x' = x cos + z sin,
    // z' = -x sin + z cos, where the angle runs from +X towards +Z.
    let (sin, cos) = angle.sin_cos();
    for p in &mut mesh.positions {
        let (x, z) = (p[0] as f64, p[2] as f64);
        p[0] = (x * cos + z * sin) as f32;
        p[2] = (z * cos - x * sin) as f32;
    }
    notes.push(format!(
        "facing: turned {:.0}° about the vertical so that its widest direction runs left to right (the front may still be the back: the flip says so)",
        -degrees
    ));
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
            notes: vec![],
        }
    }

    #[test]
    fn a_scan_turned_a_quarter_is_turned_back_to_run_left_to_right() {
        for direction in [90.0, -90.0, 35.0, -60.0, 135.0] {
            let mut mesh = cross(direction, 160.0, 30.0);
            let mut notes = vec![];
            face_the_model(&mut mesh, &mut notes);
            let (angle, _) = widest_direction(&mesh).unwrap();
            assert!(
                angle.to_degrees().abs() < 1.0,
                "{direction}: {}",
                angle.to_degrees()
            );
            assert!(notes[0].starts_with("facing: turned"), "{notes:?}");
        }
    }

    #[test]
    fn a_scan_facing_the_model_is_left_as_it_is() {
        let mut mesh = cross(4.0, 160.0, 30.0);
        let before = mesh.positions.clone();
        let mut notes = vec![];
        face_the_model(&mut mesh, &mut notes);
        assert_eq!(mesh.positions, before);
        assert!(notes[0].starts_with("facing: as in the file"), "{notes:?}");
    }

    #[test]
    fn a_round_spread_is_not_turned() {
        let mut mesh = cross(50.0, 120.0, 120.0);
        let before = mesh.positions.clone();
        let mut notes = vec![];
        face_the_model(&mut mesh, &mut notes);
        assert_eq!(mesh.positions, before);
        assert!(notes[0].contains("nearly round"), "{notes:?}");
    }
}
