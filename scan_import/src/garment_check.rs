//! Whether a mesh in cm could be a garment: enough triangles with area, and not flat.

use crate::bounds::Bounds;
use crate::error::ImportError;
use crate::limits::{MIN_TRIANGLES, MIN_VERTICES};
use crate::mesh::{ScanMesh, triangle_area};

/// The thinnest a garment's smallest side may be, in cm.
const MIN_THICKNESS_CM: f32 = 0.5;
/// The thinnest a garment's smallest side may be, as a share of its longest side.
const MIN_THICKNESS_SHARE: f32 = 0.01;
/// The narrowest a garment's middle side may be, as a share of its longest side.
const MIN_WIDTH_SHARE: f32 = 0.05;

/// Fails when `mesh` has too few vertices or triangles with area to be a garment scan.
pub fn check_counts(mesh: &ScanMesh) -> Result<(), ImportError> {
    let with_area = mesh
        .triangles
        .iter()
        .filter_map(|&t| mesh.corners(t))
        .filter(|&c| triangle_area(c) > 0.0)
        .count();
    if with_area < MIN_TRIANGLES {
        return Err(ImportError::NotGarmentLike(format!(
            "it has only {with_area} triangle(s) with an area; a garment scan has at least {MIN_TRIANGLES}"
        )));
    }
    if mesh.positions.len() < MIN_VERTICES {
        return Err(ImportError::NotGarmentLike(format!(
            "it has only {} vertices; a garment scan has at least {MIN_VERTICES}",
            mesh.positions.len()
        )));
    }
    Ok(())
}

/// Fails when `bounds` (in cm) are flat or needle-like.
pub fn check_shape(bounds: &Bounds) -> Result<(), ImportError> {
    check_sides(bounds, MIN_THICKNESS_CM, "cm")
}

/// Fails when `bounds` (in the file's units, before any unit is chosen) are flat or
/// needle-like in proportion.
pub fn check_proportions(bounds: &Bounds) -> Result<(), ImportError> {
    check_sides(bounds, 0.0, "in the file's units")
}

/// Fails when the smallest side of `bounds` is under `min_thickness` or a small share of the
/// longest, or the middle side is, sizes given in `unit`.
fn check_sides(bounds: &Bounds, min_thickness: f32, unit: &str) -> Result<(), ImportError> {
    let mut s = bounds.size();
    s.sort_by(f32::total_cmp);
    let sizes = format!("{:.1} × {:.1} × {:.1} {unit}", s[2], s[1], s[0]);
    if s[0] < min_thickness.max(MIN_THICKNESS_SHARE * s[2]) {
        return Err(ImportError::NotGarmentLike(format!("it is flat ({sizes})")));
    }
    if s[1] < MIN_WIDTH_SHARE * s[2] {
        return Err(ImportError::NotGarmentLike(format!(
            "it is long and thin ({sizes})"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fan(n: u32) -> ScanMesh {
        let mut positions = vec![[0.0; 3]];
        positions.extend((0..n + 1).map(|i| {
            let a = i as f32 * 0.01;
            [a.cos(), a.sin(), 0.0]
        }));
        ScanMesh {
            positions,
            triangles: (1..=n).map(|i| [0, i, i + 1]).collect(),
            ..ScanMesh::default()
        }
    }

    #[test]
    fn counts_need_triangles_with_area() {
        assert!(check_counts(&fan(120)).is_ok());
        let mut flat = fan(120);
        flat.positions.iter_mut().for_each(|p| p[1] = 0.0);
        assert_eq!(
            check_counts(&flat).unwrap_err().to_string(),
            "this does not look like a garment: it has only 0 triangle(s) with an area; a garment scan has at least 100"
        );
    }

    #[test]
    fn flat_and_thin_boxes_are_refused() {
        let b = |max| Bounds { min: [0.0; 3], max };
        assert!(check_shape(&b([80.0, 60.0, 25.0])).is_ok());
        assert_eq!(
            check_shape(&b([80.0, 60.0, 0.2])).unwrap_err().to_string(),
            "this does not look like a garment: it is flat (80.0 × 60.0 × 0.2 cm)"
        );
        assert!(
            check_shape(&b([80.0, 2.0, 2.0]))
                .unwrap_err()
                .to_string()
                .contains("long and thin")
        );
    }
}
