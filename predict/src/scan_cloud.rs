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
