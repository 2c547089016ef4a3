//! The point cloud of a scan: sampled once from its mesh (the 3D view shows it), and the views
//! of it that the network reads. The page, the command line and the tests all take this one
//! path, so that a scan gives the same pattern everywhere.

use scan_import::{ScanMesh, sample_points};

/// How many disjoint views of a scan's cloud vote on its panel set.
pub const PRESENCE_VIEWS: usize = 4;

/// Points sampled from a scan's surface: [`PRESENCE_VIEWS`] views of the 2048 points the
/// shipped network reads.
pub const SCAN_POINTS: usize = 2048 * PRESENCE_VIEWS;

/// The default seed of the sampling, so that a scan always gives the same cloud.
pub const SAMPLING_SEED: u64 = 7;

/// [`SCAN_POINTS`] points (cm) sampled independently from `mesh`'s surface with `seed`.
pub fn scan_cloud(mesh: &ScanMesh, seed: u64) -> Vec<[f32; 3]> {
    sample_points(mesh, SCAN_POINTS, seed)
}

/// View `view` of `cloud`: `count` of its points, evenly strided from the `view`-th, flattened
/// to `[x, y, z, ...]`. Views below `cloud.len() / count` share no point, so the views of a
/// [`scan_cloud`] are independent samples of the surface.
pub fn network_points(cloud: &[[f32; 3]], count: usize, view: usize) -> Vec<f32> {
    let n = cloud.len();
    if n == 0 {
        return vec![0.0; 3 * count];
    }
    (0..count)
        .flat_map(|i| {
            let k = if n >= count { i * n / count } else { i % n };
            cloud[(k + view) % n]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize) -> Vec<[f32; 3]> {
        (0..n).map(|i| [i as f32, 0.0, 0.0]).collect()
    }

    fn xs(flat: &[f32]) -> Vec<f32> {
        flat.chunks(3).map(|p| p[0]).collect()
    }

    #[test]
    fn views_stride_through_the_cloud_without_sharing_points() {
        let cloud = line(8);
        assert_eq!(xs(&network_points(&cloud, 4, 0)), [0.0, 2.0, 4.0, 6.0]);
        assert_eq!(xs(&network_points(&cloud, 4, 1)), [1.0, 3.0, 5.0, 7.0]);
    }

    #[test]
    fn a_small_cloud_repeats_its_points() {
        assert_eq!(
            xs(&network_points(&line(3), 5, 0)),
            [0.0, 1.0, 2.0, 0.0, 1.0]
        );
        assert_eq!(network_points(&[], 2, 0), [0.0; 6]);
    }
}
