//! The mannequin bodies shipped with the crate, aligned to the pattern templates' frame.

use std::sync::OnceLock;

use crate::mesh::TriMesh;
use crate::obj::parse_obj;
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// How far (cm) the bodies are moved in y so that their pelvis sits at the templates' origin.
pub const BODY_Y_OFFSET: f32 = -112.0;

/// The SDF node spacing (cm) used for the shipped bodies.
pub const BODY_SDF_CELL: f32 = 1.0;

/// Which shipped body to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BodyPose {
    /// GarmentCode's average body in T-pose (arms horizontal); the templates are made for it.
    TPose,
    /// GarmentCode's average body in A-pose (arms at about 45 degrees).
    APose,
}

impl BodyPose {
    /// The OBJ text of this body (metres, feet at y = 0).
    pub fn obj_text(self) -> &'static str {
        match self {
            BodyPose::TPose => include_str!("../data/bodies/mean_all_tpose.obj"),
            BodyPose::APose => include_str!("../data/bodies/mean_all.obj"),
        }
    }

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            BodyPose::TPose => "tpose",
            BodyPose::APose => "apose",
        }
    }
}

/// A body mesh with its collision representation.
#[derive(Clone, Debug)]
pub struct Body {
    /// The surface, in cm, in the templates' frame.
    pub mesh: TriMesh,
    /// The signed distance grid of `mesh`.
    pub sdf: SdfGrid,
}

impl Body {
    /// A body from a closed mesh already in the templates' frame; builds its distance grid.
    pub fn from_mesh(mesh: TriMesh, cell: f32) -> Self {
        let sdf = SdfGrid::build(&mesh, cell, 6.0 * cell);
        Body { mesh, sdf }
    }

    /// Load a shipped body: metres to cm, then shifted by [`BODY_Y_OFFSET`].
    pub fn load(pose: BodyPose) -> Self {
        Body::from_mesh(aligned_mesh(pose), BODY_SDF_CELL)
    }

    /// The shipped body, loaded once per process.
    pub fn shared(pose: BodyPose) -> &'static Body {
        static TPOSE: OnceLock<Body> = OnceLock::new();
        static APOSE: OnceLock<Body> = OnceLock::new();
        let cell = match pose {
            BodyPose::TPose => &TPOSE,
            BodyPose::APose => &APOSE,
        };
        cell.get_or_init(|| Body::load(pose))
    }
}

/// The shipped body's surface in the templates' frame, without a distance grid.
pub fn aligned_mesh(pose: BodyPose) -> TriMesh {
    let mut mesh = parse_obj(pose.obj_text()).expect("shipped body OBJ is valid");
    mesh.scale(100.0);
    mesh.translate(Vec3::new(0.0, BODY_Y_OFFSET, 0.0));
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tpose_spans_the_templates_frame() {
        let m = aligned_mesh(BodyPose::TPose);
        assert_eq!(m.positions.len(), 23_752);
        let (lo, hi) = m.bounds();
        assert!(
            (lo.y + 112.0).abs() < 0.5 && (hi.y - 60.0).abs() < 0.5,
            "{lo:?} {hi:?}"
        );
        assert!(lo.x < -85.0 && hi.x > 85.0, "T-pose arms reach x = +-85");
        assert!(lo.z > -16.0 && hi.z < 18.0);
    }

    #[test]
    fn bodies_are_closed_meshes() {
        for pose in [BodyPose::TPose, BodyPose::APose] {
            let m = aligned_mesh(pose);
            let mut edges = std::collections::HashMap::new();
            for t in &m.triangles {
                for k in 0..3 {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            assert!(
                edges.values().all(|&n| n == 2),
                "{} has open edges",
                pose.name()
            );
        }
    }
}
