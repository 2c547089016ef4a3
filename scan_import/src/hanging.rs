//! How much of a surface faces along each axis. Cloth hangs: a garment's surface faces
//! sideways, front, back and out to the sides, and little of it faces up or down, so of two
//! axes that could be up, the one less of the surface faces along is. Over the canonical and
//! Z-up files of the validation garments (`tailor frames`: val9001, val9002 and ds3, splits
//! `valid` and `valid_unseen`, 638 files) this picked the true up axis of 632; where the
//! garment's spread and rims do not decide (228 files), of 222, where the box's proportions
//! and glTF's standard had it for 204.

use glam::DVec3;

use crate::mesh::ScanMesh;

/// The area of `mesh`'s surface projected on the plane across each axis (file units squared):
/// Σ |nₐ| A over its triangles, n the unit normal and A the area.
pub fn facing_area(mesh: &ScanMesh) -> DVec3 {
    mesh.triangles
        .iter()
        .filter_map(|&t| mesh.corners(t))
        .map(|c| {
            let [a, b, c] = c.map(|p| DVec3::from_array(p.map(f64::from)));
            // |(b − a) × (c − a)| is twice the area, along the normal.
            ((b - a).cross(c - a) / 2.0).abs()
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tube_faces_sideways_and_its_ends_face_along_it() {
        // An open square tube 10 wide, 10 deep and 40 tall along Y: four walls of 10 × 40.
        let corners = [[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]];
        let mut positions = Vec::new();
        for [x, z] in corners {
            positions.push([x, 0.0, z]);
            positions.push([x, 40.0, z]);
        }
        let mut triangles = Vec::new();
        for side in 0..4u32 {
            let (a, b) = (2 * side, 2 * ((side + 1) % 4));
            triangles.push([a, b, b + 1]);
            triangles.push([a, b + 1, a + 1]);
        }
        let tube = ScanMesh {
            positions,
            triangles,
            ..ScanMesh::default()
        };
        let area = facing_area(&tube);
        // Two walls face along X and two along Z, 400 each; none faces along Y.
        assert!((area.x - 800.0).abs() < 1e-9, "{area}");
        assert!((area.z - 800.0).abs() < 1e-9, "{area}");
        assert!(area.y.abs() < 1e-9, "{area}");
    }
}
