//! Point clouds sampled from a draped garment, with a panel label per point.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rstar::RTree;

use crate::cloth::Cloth;
use crate::vec3::Vec3;

/// Points on a garment's surface (cm) with the panel each lies on.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointCloud {
    /// The points.
    pub points: Vec<Vec3>,
    /// The panel of each point, as an index into the cloth's `panel_names`.
    pub labels: Vec<u16>,
    /// The unit normal of the surface at each point; empty for clouds read from files.
    pub normals: Vec<Vec3>,
}

/// `n` points drawn uniformly by area over the cloth's triangles, deterministic by `seed`.
pub fn sample_surface(cloth: &Cloth, n: usize, seed: u64) -> PointCloud {
    let mesh = &cloth.mesh;
    let mut cumulative = Vec::with_capacity(mesh.triangles.len());
    let mut total = 0.0f64;
    for t in 0..mesh.triangles.len() {
        total += mesh.triangle_area(t) as f64;
        cumulative.push(total);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cloud = PointCloud::default();
    if total <= 0.0 {
        return cloud;
    }
    for _ in 0..n {
        let r = rng.random::<f64>() * total;
        let t = cumulative
            .partition_point(|&c| c < r)
            .min(mesh.triangles.len() - 1);
        let [a, b, c] = mesh.corners(t);
        let (mut u, mut v) = (rng.random::<f32>(), rng.random::<f32>());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        cloud.points.push(a + (b - a) * u + (c - a) * v);
        cloud.normals.push((b - a).cross(c - a).normalized());
        cloud
            .labels
            .push(cloth.labels[mesh.triangles[t][0] as usize]);
    }
    cloud
}

/// The symmetric Chamfer distance between two clouds (in their unit, cm here): the mean over
/// `a`'s points of the distance to the nearest point of `b`, and the same from `b` to `a`,
/// averaged. `None` when either cloud is empty.
pub fn symmetric_chamfer(a: &[Vec3], b: &[Vec3]) -> Option<f64> {
    if a.is_empty() || b.is_empty() {
        return None;
    }
    // An R-tree over each cloud: the clouds compared have thousands of points each.
    let mean_nearest = |from: &[Vec3], to: &[Vec3]| {
        let tree = RTree::bulk_load(to.iter().map(|q| [q.x, q.y, q.z]).collect());
        let sum: f64 = from
            .iter()
            .map(|p| {
                tree.nearest_neighbor(&[p.x, p.y, p.z])
                    .map_or(f64::INFINITY, |q| {
                        f64::from((*p - Vec3::new(q[0], q[1], q[2])).length())
                    })
            })
            .sum();
        sum / from.len() as f64
    };
    Some(0.5 * (mean_nearest(a, b) + mean_nearest(b, a)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::sheet;

    #[test]
    fn the_chamfer_distance_averages_both_ways_nearest_distances() {
        let a = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(4.0, 0.0, 0.0)];
        // From a: 1 (to (0,1,0)) and 3 (to (4,3,0)), mean 2. From b: 1, 3 and, for (0,2,0), 2:
        // mean 2. Symmetric: 2.
        let b = [
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(4.0, 3.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
        ];
        assert!((symmetric_chamfer(&a, &b).unwrap() - 2.0).abs() < 1e-6);
        assert_eq!(symmetric_chamfer(&a, &a), Some(0.0));
        assert_eq!(symmetric_chamfer(&a, &[]), None);
    }

    #[test]
    fn samples_are_area_weighted_labelled_and_deterministic() {
        let mut cloth = sheet(10, 1.0, 0.0);
        for (i, p) in cloth.mesh.positions.iter().enumerate() {
            cloth.labels[i] = u16::from(p.x >= 2.0);
        }
        cloth.panel_names.push("right".into());
        let cloud = sample_surface(&cloth, 4000, 7);
        assert_eq!(cloud, sample_surface(&cloth, 4000, 7));
        assert_ne!(cloud, sample_surface(&cloth, 4000, 8));
        assert!(
            cloud
                .points
                .iter()
                .all(|p| p.x.abs() <= 5.0 && p.z.abs() <= 5.0 && p.y == 0.0)
        );
        assert!(cloud.normals.iter().all(|n| n.y.abs() > 0.999));
        let left = cloud.points.iter().filter(|p| p.x < 0.0).count() as f32 / 4000.0;
        assert!(
            (left - 0.5).abs() < 0.03,
            "half the area, half the points: {left}"
        );
        for (p, &l) in cloud.points.iter().zip(&cloud.labels) {
            if p.x < 0.99 {
                assert_eq!(l, 0);
            }
        }
    }
}
