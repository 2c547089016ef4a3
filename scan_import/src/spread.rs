//! How a scan's surface spreads in space: the covariance of its area-weighted points, and its
//! principal axes (the longest, middle and thinnest directions of the spread).

use glam::{DMat3, DVec3};

use crate::mesh::{ScanMesh, triangle_area};

/// The area-weighted covariance of a surface's points (its spread about its centroid).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The covariance matrix, in the mesh's units squared.
    pub covariance: DMat3,
}

impl Spread {
    /// The spread of `mesh`'s triangles, exact per triangle; `None` for a mesh with no area.
    pub fn of(mesh: &ScanMesh) -> Option<Spread> {
        // The integral of p pᵀ over a triangle of area A and corners vᵢ is
        // A/12 (Σ vᵢ vᵢᵀ + s sᵀ), s = Σ vᵢ; its centroid is s / 3.
        let (mut area, mut first, mut second) = (0.0, DVec3::ZERO, DMat3::ZERO);
        for &t in &mesh.triangles {
            let Some(c) = mesh.corners(t) else { continue };
            let a = triangle_area(c);
            let v = c.map(|p| DVec3::from_array(p.map(f64::from)));
            let s = v[0] + v[1] + v[2];
            let outer = |u: DVec3| DMat3::from_cols(u * u.x, u * u.y, u * u.z);
            area += a;
            first += s * (a / 3.0);
            second += (outer(v[0]) + outer(v[1]) + outer(v[2]) + outer(s)) * (a / 12.0);
        }
        if area <= 0.0 {
            return None;
        }
        let mean = first / area;
        let centred =
            second * (1.0 / area) - DMat3::from_cols(mean * mean.x, mean * mean.y, mean * mean.z);
        Some(Spread {
            covariance: centred,
        })
    }

    /// The principal axes, longest first: each variance (units squared) and its unit direction.
    pub fn principal_axes(&self) -> [(f64, DVec3); 3] {
        let (values, vectors) = symmetric_eigen(self.covariance);
        let mut axes = [0, 1, 2].map(|k| (values[k], vectors.col(k)));
        axes.sort_by(|a, b| b.0.total_cmp(&a.0));
        axes
    }
}

/// The eigenvalues and eigenvectors (as columns) of the symmetric matrix `m`, by cyclic Jacobi
/// rotations (exact enough after a few sweeps for a 3×3).
fn symmetric_eigen(m: DMat3) -> ([f64; 3], DMat3) {
    let mut a = m.to_cols_array_2d();
    let mut v = DMat3::IDENTITY.to_cols_array_2d();
    for _sweep in 0..32 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        if off < 1e-24 * (a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2)).max(1e-300) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-300 {
                continue;
            }
            // The rotation in the (p, q) plane that zeroes a[p][q].
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (row_p, row_q) = (a[p], a[q]);
            a[p] = [0, 1, 2].map(|k| c * row_p[k] - s * row_q[k]);
            a[q] = [0, 1, 2].map(|k| s * row_p[k] + c * row_q[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    // `v` holds columns as its outer index (glam's column-major 2D arrays).
    let vectors = DMat3::from_cols_array_2d(&v).transpose();
    ([a[0][0], a[1][1], a[2][2]], vectors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvectors_of_a_rotated_diagonal_are_its_axes() {
        let turn = DMat3::from_rotation_y(0.6) * DMat3::from_rotation_x(0.3);
        let m = turn * DMat3::from_diagonal(DVec3::new(9.0, 4.0, 1.0)) * turn.transpose();
        let (values, vectors) = symmetric_eigen(m);
        for (k, &value) in values.iter().enumerate() {
            let vector = vectors.col(k);
            assert!(
                (m * vector - vector * value).length() < 1e-9,
                "{k}: {value}"
            );
            assert!((vector.length() - 1.0).abs() < 1e-9);
        }
        let mut sorted = values;
        sorted.sort_by(f64::total_cmp);
        assert!((sorted[0] - 1.0).abs() < 1e-9 && (sorted[2] - 9.0).abs() < 1e-9);
    }

    #[test]
    fn a_long_flat_sheet_spreads_along_its_length() {
        // A 4 × 2 rectangle in the XZ plane, as two triangles.
        let mesh = ScanMesh {
            positions: vec![
                [-2.0, 0.0, -1.0],
                [2.0, 0.0, -1.0],
                [2.0, 0.0, 1.0],
                [-2.0, 0.0, 1.0],
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..ScanMesh::default()
        };
        let axes = Spread::of(&mesh).unwrap().principal_axes();
        // A uniform rectangle's variance along a side of length L is L² / 12.
        assert!((axes[0].0 - 16.0 / 12.0).abs() < 1e-9, "{axes:?}");
        assert!((axes[1].0 - 4.0 / 12.0).abs() < 1e-9, "{axes:?}");
        assert!(axes[2].0.abs() < 1e-9, "{axes:?}");
        assert!(
            axes[0].1.x.abs() > 0.999 && axes[2].1.y.abs() > 0.999,
            "{axes:?}"
        );
    }
}
