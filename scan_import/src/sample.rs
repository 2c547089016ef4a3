//! Points spread over a mesh's surface, in proportion to area, reproducible by seed.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use crate::mesh::{ScanMesh, triangle_area};

/// A uniform number in [0, 1).
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// `count` points on the surface of `mesh`, area-weighted and the same for the same `seed`;
/// empty when the mesh has no triangle with an area.
pub fn sample_points(mesh: &ScanMesh, count: usize, seed: u64) -> Vec<[f32; 3]> {
    let mut corners = Vec::with_capacity(mesh.triangles.len());
    let mut cumulative = Vec::with_capacity(mesh.triangles.len());
    let mut total = 0.0;
    for c in mesh.triangles.iter().filter_map(|&t| mesh.corners(t)) {
        let area = triangle_area(c);
        if area > 0.0 && area.is_finite() {
            total += area;
            corners.push(c);
            cumulative.push(total);
        }
    }
    if corners.is_empty() {
        return Vec::new();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let r = unit(&mut rng) * total;
            let t = cumulative
                .partition_point(|&c| c <= r)
                .min(corners.len() - 1);
            let [a, b, c] = corners[t];
            let s = unit(&mut rng).sqrt();
            let v = unit(&mut rng);
            let (wa, wb, wc) = (1.0 - s, s * (1.0 - v), s * v);
            [0, 1, 2].map(|k| {
                (wa * f64::from(a[k]) + wb * f64::from(b[k]) + wc * f64::from(c[k])) as f32
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit square at z = 0 (area 1) and a 3×3 square at z = 1 (area 9), plus a zero-area triangle.
    fn two_squares() -> ScanMesh {
        ScanMesh {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
                [3.0, 0.0, 1.0],
                [3.0, 3.0, 1.0],
                [0.0, 3.0, 1.0],
            ],
            triangles: vec![
                [0, 1, 2],
                [0, 2, 3],
                [4, 4, 5],
                [4, 5, 6],
                [4, 6, 7],
                [0, 1, 99],
            ],
            ..ScanMesh::default()
        }
    }

    #[test]
    fn samples_follow_area_and_stay_on_the_surface() {
        let points = sample_points(&two_squares(), 10_000, 7);
        assert_eq!(points.len(), 10_000);
        let upper = points.iter().filter(|p| p[2] == 1.0).count();
        let lower = points.iter().filter(|p| p[2] == 0.0).count();
        assert_eq!(upper + lower, 10_000);
        assert!(
            (8_800..9_200).contains(&upper),
            "{upper} of 10000 on the 90% square"
        );
        assert!(
            points
                .iter()
                .all(|p| p[0] >= 0.0 && p[0] <= 3.0 && p[1] >= 0.0 && p[1] <= 3.0)
        );
        assert!(
            points
                .iter()
                .filter(|p| p[2] == 0.0)
                .all(|p| p[0] <= 1.0 && p[1] <= 1.0)
        );
    }

    #[test]
    fn the_seed_decides_the_points() {
        let m = two_squares();
        assert_eq!(sample_points(&m, 50, 1), sample_points(&m, 50, 1));
        assert_ne!(sample_points(&m, 50, 1), sample_points(&m, 50, 2));
        assert!(sample_points(&ScanMesh::default(), 5, 1).is_empty());
    }
}
