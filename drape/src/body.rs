//! The mannequin bodies shipped with the crate, aligned to the pattern templates' frame.

use std::sync::OnceLock;

use crate::mesh::TriMesh;
use crate::obj::parse_obj;
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// Where (cm) the bodies' feet are put, so that the pelvis sits at the templates' origin.
pub const BODY_FEET_Y: f32 = -112.0;

/// How the bodies (cm) are scaled along x, y and z towards the body the templates were made for
/// (FACTS §6: y -112..54): GarmentCode's average body is 172 cm tall and broader than the
/// templates allow (84 cm waist against the skirts' 80 cm), so it is made 166 cm tall and slimmer.
pub const BODY_SCALE: [f32; 3] = [0.85, 0.965, 0.85];

/// The SDF node spacing (cm) used for the shipped bodies.
pub const BODY_SDF_CELL: f32 = 1.0;

/// How far (degrees) each leg is turned outwards about its hip, so that the thighs no longer
/// touch and inseams can be sewn between them (the templates' body stands with legs apart).
pub const LEG_SPREAD_DEGREES: f32 = 7.0;

/// The height (cm, after alignment) of the hip pivots the legs turn about.
pub const HIP_PIVOT_Y: f32 = -30.0;

/// The distance (cm) from the body's midline to each hip pivot.
pub const HIP_PIVOT_X: f32 = 9.0;

/// The distance (cm) below the hip pivots over which the spread fades in.
const SPREAD_BLEND: f32 = 12.0;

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

    /// Load a shipped body: metres to cm, scaled by [`BODY_SCALE`], feet at [`BODY_FEET_Y`].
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
    let [sx, sy, sz] = BODY_SCALE.map(|s| s * 100.0);
    for p in &mut mesh.positions {
        *p = Vec3::new(p.x * sx, p.y * sy + BODY_FEET_Y, p.z * sz);
    }
    spread_legs(&mut mesh);
    mesh
}

/// Turn each leg outwards about its hip pivot by [`LEG_SPREAD_DEGREES`], blending in below it.
fn spread_legs(mesh: &mut TriMesh) {
    for p in &mut mesh.positions {
        let below = HIP_PIVOT_Y - p.y;
        if below <= 0.0 {
            continue;
        }
        let blend = (below / SPREAD_BLEND).min(1.0);
        let blend = blend * blend * (3.0 - 2.0 * blend);
        let side = if p.x < 0.0 { -1.0 } else { 1.0 };
        let angle = (LEG_SPREAD_DEGREES * blend).to_radians() * side;
        let (sin, cos) = angle.sin_cos();
        let (dx, dy) = (p.x - side * HIP_PIVOT_X, p.y - HIP_PIVOT_Y);
        p.x = side * HIP_PIVOT_X + dx * cos - dy * sin;
        p.y = HIP_PIVOT_Y + dx * sin + dy * cos;
    }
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
            lo.y > -112.0 && lo.y < -110.0,
            "feet near -112 (legs spread): {lo:?}"
        );
        assert!((hi.y - 54.0).abs() < 0.5, "head top at 54: {hi:?}");
        assert!(
            (lo.x + 75.5).abs() < 1.0 && (hi.x - 75.5).abs() < 1.0,
            "arms reach x = +-75"
        );
        assert!(lo.z > -13.0 && hi.z < 15.0);
    }

    #[test]
    fn thighs_are_apart() {
        let m = aligned_mesh(BodyPose::TPose);
        let gap = |y: f32| {
            let near = m
                .positions
                .iter()
                .filter(|p| (p.y - y).abs() < 1.0 && p.x.abs() < 25.0);
            let (mut right, mut left) = (f32::NEG_INFINITY, f32::INFINITY);
            for p in near {
                if p.x < 0.0 {
                    right = right.max(p.x)
                } else {
                    left = left.min(p.x)
                }
            }
            left - right
        };
        assert!(gap(-50.0) > 3.0, "gap at the thighs {}", gap(-50.0));
        assert!(gap(-70.0) > 8.0, "gap at the knees {}", gap(-70.0));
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
