//! Scan imitation: keep only the points a ring of virtual cameras sees, then add noise.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::cloud::PointCloud;
use crate::mesh::TriMesh;
use crate::render::View;
use crate::vec3::Vec3;

/// Settings of a virtual scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanParams {
    /// How many cameras stand evenly round the body.
    pub cameras: u32,
    /// How far (degrees) the cameras look down at the body from the horizontal.
    pub elevation: f32,
    /// The steepest angle (degrees) between a surface's normal and the direction to a camera at
    /// which the camera still sees the surface: depth sensors lose surfaces seen edge-on, such as
    /// the underside of a sleeve or the top of a shoulder from the side.
    pub max_incidence: f32,
    /// The depth-map resolution of each camera (pixels per side).
    pub resolution: u32,
    /// How far (cm) behind the visible surface a point may lie and still count as seen.
    pub depth_tolerance: f32,
    /// The standard deviation (cm) of the Gaussian noise added to every kept point.
    pub noise: f32,
}

impl Default for ScanParams {
    fn default() -> Self {
        ScanParams {
            cameras: 8,
            elevation: 15.0,
            max_incidence: 70.0,
            resolution: 256,
            depth_tolerance: 0.5,
            noise: 0.2,
        }
    }
}

/// The points of `cloud` that some camera sees past the occluders (garment and body), with
/// noise. A point counts as seen when it is the nearest surface at its pixel (within the depth
/// tolerance) and, where the cloud has normals, faces the camera within `max_incidence`
/// (either side of the cloth, which is seen from inside through openings too).
pub fn scan(
    cloud: &PointCloud,
    occluders: &[&TriMesh],
    params: &ScanParams,
    seed: u64,
) -> PointCloud {
    let mut lo = Vec3::new(f32::INFINITY, f32::INFINITY, f32::INFINITY);
    let mut hi = -lo;
    for p in &cloud.points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let centre = (lo + hi) * 0.5;
    let radius = ((hi - lo).length() * 0.5).max(1.0) * 1.05;
    let facing = params.max_incidence.to_radians().cos();
    let mut seen = vec![false; cloud.points.len()];
    for k in 0..params.cameras {
        let view = View {
            yaw: std::f32::consts::TAU * k as f32 / params.cameras as f32,
            pitch: params.elevation.to_radians(),
            centre,
            scale: params.resolution as f32 / (2.0 * radius),
            size: params.resolution,
            left: 0,
        };
        let towards = view.towards_viewer();
        let mut depth = vec![f32::NEG_INFINITY; (params.resolution * params.resolution) as usize];
        for mesh in occluders {
            for t in 0..mesh.triangles.len() {
                view.fill(
                    &mut depth,
                    mesh.corners(t).map(|p| view.project(p)),
                    |_, _| {},
                );
            }
        }
        let max = params.resolution as f32 - 1.0;
        for (i, p) in cloud.points.iter().enumerate() {
            if seen[i]
                || cloud
                    .normals
                    .get(i)
                    .is_some_and(|n| n.dot(towards).abs() < facing)
            {
                continue;
            }
            let q = view.project(*p);
            let (x, y) = (q.x.floor(), q.y.floor());
            if x < 0.0 || y < 0.0 || x > max || y > max {
                continue;
            }
            let d = depth[(y as u32 * params.resolution + x as u32) as usize];
            if q.z >= d - params.depth_tolerance {
                seen[i] = true;
            }
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut gauss = || {
        let (u, v): (f32, f32) = (rng.random::<f32>().max(1e-12), rng.random());
        (-2.0 * u.ln()).sqrt() * (std::f32::consts::TAU * v).cos()
    };
    let mut out = PointCloud::default();
    for (i, p) in cloud.points.iter().enumerate() {
        if seen[i] {
            let n = Vec3::new(gauss(), gauss(), gauss()) * params.noise;
            out.points.push(*p + n);
            out.labels.push(cloud.labels[i]);
            if let Some(&normal) = cloud.normals.get(i) {
                out.normals.push(normal);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cloud::sample_surface;
    use crate::solver::tests::sheet;

    #[test]
    fn hidden_points_are_dropped_and_noise_is_bounded() {
        let mut cloth = sheet(10, 2.0, 0.0);
        for p in &mut cloth.mesh.positions {
            *p = Vec3::new(p.x, p.z, 0.0);
        }
        let front = sample_surface(&cloth, 500, 1);
        let mut cloud = front.clone();
        cloud.normals.extend(front.normals.clone());
        let behind: Vec<Vec3> = front
            .points
            .iter()
            .map(|p| Vec3::new(p.x * 0.5, p.y * 0.5, -3.0))
            .collect();
        cloud.points.extend(behind);
        cloud.labels.extend(std::iter::repeat_n(1, 500));
        let params = ScanParams {
            cameras: 1,
            noise: 0.0,
            ..Default::default()
        };
        let kept = scan(&cloud, &[&cloth.mesh], &params, 3);
        assert_eq!(
            kept.points.len(),
            500,
            "only the front sheet is seen from the front camera"
        );
        assert!(kept.labels.iter().all(|&l| l == 0));
        let ring = ScanParams {
            cameras: 4,
            noise: 0.2,
            ..Default::default()
        };
        let all = scan(&cloud, &[&cloth.mesh], &ring, 3);
        assert_eq!(
            all.points.len(),
            1000,
            "the back camera sees the hidden points"
        );
        let offsets: Vec<f32> = all.points[..500]
            .iter()
            .zip(&front.points)
            .map(|(a, b)| (*a - *b).length())
            .collect();
        let mean = offsets.iter().sum::<f32>() / 500.0;
        assert!(
            mean > 0.1 && mean < 0.6,
            "noise of about 0.2 cm per axis: {mean}"
        );
    }

    #[test]
    fn surfaces_seen_edge_on_are_dropped() {
        let floor = sheet(10, 2.0, 0.0);
        let cloud = sample_surface(&floor, 400, 2);
        let level = ScanParams {
            elevation: 0.0,
            noise: 0.0,
            ..Default::default()
        };
        assert_eq!(scan(&cloud, &[&floor.mesh], &level, 1).points.len(), 0);
        let above = ScanParams {
            elevation: 30.0,
            ..level
        };
        let seen = scan(&cloud, &[&floor.mesh], &above, 1);
        assert_eq!(seen.points.len(), 400, "seen at 60 degrees from its normal");
        assert_eq!(seen.normals.len(), 400);
    }
}
