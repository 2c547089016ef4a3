//! Bodies of other shapes: GarmentCode's female and male average bodies beside the average one,
//! each at other heights and girths, so that the training garments are not all worn by one body.
//!
//! A shape is a build (whose proportions it takes) and two factors, applied about the pelvis
//! (the templates' origin): `height` along y, `girth` along x and z. A garment is fitted to it by
//! grading its pattern with the same factors (`pattern::grading`), so that it is the same design
//! in the wearer's size; the build's own proportions are left for the cloth to meet.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::obj::parse_obj;
use crate::vec3::Vec3;

/// The heights a shape is scaled to, as factors of the average body's (about 157 to 183 cm for
/// its 169 cm in the templates' frame).
pub const HEIGHT_RANGE: (f32, f32) = (0.92, 1.08);

/// The proportions a shape is given: its girth factor (chest, waist, hips alike) over its height
/// factor. With the heights, girths range from 0.85 to 1.21 of the average body's.
pub const PROPORTION_RANGE: (f32, f32) = (0.92, 1.12);

/// The step the height is drawn at.
pub const HEIGHT_STEP: f32 = 0.02;

/// The step the proportion is drawn at: each build has only a few proportions, so that their
/// bodies (and distance grids) are built once and shared, and every height is an exact scaling
/// of one of them.
pub const PROPORTION_STEP: f32 = 0.04;

/// How far (degrees) the A-pose bodies' arms hang below the T-pose's (GarmentCode's
/// `arm_pose_angle`, 45.2 to 45.5 for the three builds).
const A_POSE_ARM_DEGREES: f32 = 45.0;

/// Whose proportions a body has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Build {
    /// GarmentCode's average body (the shipped body).
    Average,
    /// GarmentCode's female average body (bust 97, waist 80, hips 104 cm at 166 cm).
    Female,
    /// GarmentCode's male average body (bust 103, waist 89, hips 103 cm at 179 cm).
    Male,
}

impl Build {
    /// Every build, in the order a shape is drawn from.
    pub const ALL: [Build; 3] = [Build::Average, Build::Female, Build::Male];

    /// The name written in a dataset item's record.
    pub fn name(self) -> &'static str {
        match self {
            Build::Average => "average",
            Build::Female => "female",
            Build::Male => "male",
        }
    }

    /// The vertices (metres, feet at y = 0, A-pose) of this build; the average's faces fit them.
    fn a_pose_text(self) -> &'static str {
        match self {
            Build::Average => crate::body::BodyPose::APose.obj_text(),
            Build::Female => include_str!("../data/bodies/mean_female_vertices.obj"),
            Build::Male => include_str!("../data/bodies/mean_male_vertices.obj"),
        }
    }
}

/// A body's shape: its build, and its height and girth as factors of the average body's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyShape {
    /// Whose proportions.
    pub build: Build,
    /// The height factor (y).
    pub height: f32,
    /// The girth factor (x and z).
    pub girth: f32,
}

impl BodyShape {
    /// The shipped body as it is.
    pub const AVERAGE: BodyShape = BodyShape {
        build: Build::Average,
        height: 1.0,
        girth: 1.0,
    };

    /// A shape drawn from `seed`: any build, height and proportion uniform over their ranges
    /// at their steps.
    pub fn sample(seed: u64) -> BodyShape {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xB0D7_5A4E);
        let mut factor = |(lo, hi): (f32, f32), step: f32| {
            let steps = ((hi - lo) / step).round() as u32;
            lo + step * rng.random_range(0..=steps) as f32
        };
        let height = factor(HEIGHT_RANGE, HEIGHT_STEP);
        let proportion = factor(PROPORTION_RANGE, PROPORTION_STEP);
        BodyShape {
            build: Build::ALL[rng.random_range(0..Build::ALL.len())],
            height,
            girth: height * proportion,
        }
    }

    /// The same build and proportions at the average height.
    pub fn proportions(self) -> BodyShape {
        BodyShape {
            build: self.build,
            height: 1.0,
            girth: self.girth / self.height,
        }
    }

    /// The factors along x, y and z that grade a garment to this shape.
    pub fn scale(self) -> [f64; 3] {
        let (g, h) = (f64::from(self.girth), f64::from(self.height));
        [g, h, g]
    }

    /// A key that tells shapes apart at [`HEIGHT_STEP`] and [`PROPORTION_STEP`].
    pub fn key(self) -> (Build, i32, i32) {
        let step = |f: f32, step: f32| (f / step).round() as i32;
        (
            self.build,
            step(self.height, HEIGHT_STEP),
            step(self.girth / self.height, PROPORTION_STEP),
        )
    }

    /// Moves a point of the average body in the templates' frame (cm) to this shape's size.
    pub fn resize(self, p: Vec3) -> Vec3 {
        Vec3::new(p.x * self.girth, p.y * self.height, p.z * self.girth)
    }
}

/// The build's vertices in `average` (metres, feet at y = 0, the pose of `average`): the
/// average body's, moved by how the build differs from the average in the A-pose, at the
/// average's height (the height is the shape's `height`, not the build's). In the T-pose the
/// difference is turned with the arms, about z, blended in across the shoulder as the arm's
/// reshaping is (`body::arm_share`).
pub fn build_positions(build: Build, average: &[Vec3], t_pose: bool) -> Vec<Vec3> {
    if build == Build::Average {
        return average.to_vec();
    }
    let read = |b: Build| parse_obj(b.a_pose_text()).expect("shipped body OBJ is valid");
    let (mean_a, build_a) = (read(Build::Average), read(build));
    let tall = |ps: &[Vec3]| ps.iter().map(|p| p.y).fold(f32::MIN, f32::max);
    let stretch = tall(&mean_a.positions) / tall(&build_a.positions);
    average
        .iter()
        .zip(mean_a.positions.iter().zip(&build_a.positions))
        .map(|(&p, (&a, &b))| {
            let d = Vec3::new(b.x - a.x, b.y * stretch - a.y, b.z - a.z);
            if !t_pose {
                return p + d;
            }
            let arm = crate::body::arm_share(p.x * 100.0);
            let angle = arm * A_POSE_ARM_DEGREES.to_radians() * p.x.signum();
            let (s, c) = angle.sin_cos();
            p + Vec3::new(d.x * c - d.y * s, d.x * s + d.y * c, d.z)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{BodyPose, girth_at, girth_scale, shaped_mesh_with};
    use crate::mesh::TriMesh;

    /// The mesh's height (cm) and its narrowest girth (cm) between the hips and the chest,
    /// and its widest girth at the hips.
    fn measures(mesh: &TriMesh) -> (f32, f32, f32) {
        let ys = mesh.positions.iter().map(|p| p.y);
        let height = ys.clone().fold(f32::MIN, f32::max) - ys.fold(f32::MAX, f32::min);
        let at = |lo: i32, hi: i32| (lo..=hi).map(|y| girth_at(mesh, y as f32));
        let waist = at(-5, 10).fold(f32::MAX, f32::min);
        let hips = at(-25, -12).fold(f32::MIN, f32::max);
        (height, waist, hips)
    }

    #[test]
    fn a_shaped_body_is_as_tall_and_as_full_as_its_factors_say() {
        let average = measures(&shaped_mesh_with(
            BodyPose::TPose,
            BodyShape::AVERAGE,
            &girth_scale,
        ));
        let shape = BodyShape {
            build: Build::Average,
            height: 1.06,
            girth: 0.9,
        };
        let shaped = measures(&shaped_mesh_with(BodyPose::TPose, shape, &girth_scale));
        assert!(
            (shaped.0 / average.0 - 1.06).abs() < 0.002,
            "height {average:?} -> {shaped:?}"
        );
        assert!(
            (shaped.1 / average.1 - 0.9).abs() < 0.02,
            "waist {average:?} -> {shaped:?}"
        );
    }

    #[test]
    fn the_female_and_male_builds_keep_their_proportions_in_both_poses() {
        for pose in [BodyPose::TPose, BodyPose::APose] {
            let m = |build| {
                measures(&shaped_mesh_with(
                    pose,
                    BodyShape {
                        build,
                        height: 1.0,
                        girth: 1.0,
                    },
                    &girth_scale,
                ))
            };
            let (average, female, male) = (m(Build::Average), m(Build::Female), m(Build::Male));
            // At one height, the female build has the narrowest waist for its hips, the male the widest.
            let ratio = |(_, w, h): (f32, f32, f32)| w / h;
            assert!(
                ratio(female) < ratio(average) && ratio(average) < ratio(male),
                "{pose:?}: {female:?} {average:?} {male:?}"
            );
            for b in [female, male] {
                assert!(
                    (b.0 / average.0 - 1.0).abs() < 0.01,
                    "{pose:?}: heights {average:?} vs {b:?}"
                );
            }
        }
    }

    #[test]
    fn a_body_scaled_to_its_height_is_as_exact_as_one_built_at_that_height() {
        use crate::body::Body;
        use crate::closest::closest_point_on_triangle;
        let shape = BodyShape {
            build: Build::Male,
            height: 1.06,
            girth: 1.06 * 0.96,
        };
        let scaled = Body::proportioned(BodyPose::TPose, shape).scaled(shape.height);
        let built = Body::from_mesh(shaped_mesh_with(BodyPose::TPose, shape, &girth_scale), 1.0);
        let mesh = &built.mesh;
        let normals = mesh.vertex_normals();
        let exact = |q: Vec3| {
            (0..mesh.triangles.len())
                .map(|t| {
                    let [a, b, c] = mesh.corners(t);
                    (q - closest_point_on_triangle(q, a, b, c)).length()
                })
                .fold(f32::MAX, f32::min)
        };
        let (mut worst_scaled, mut worst_built) = (0.0f32, 0.0f32);
        for (p, n) in mesh.positions.iter().zip(&normals).step_by(211) {
            for offset in [-0.5, 0.5, 2.0, 5.0] {
                let q = *p + *n * offset;
                let d = exact(q);
                worst_scaled = worst_scaled.max((scaled.sdf.distance(q).abs() - d).abs());
                worst_built = worst_built.max((built.sdf.distance(q).abs() - d).abs());
            }
        }
        // The scaled grid's nodes are 6% further apart, so it may be a little less exact.
        assert!(
            worst_scaled <= worst_built * 1.2 + 0.02,
            "scaled grid off by up to {worst_scaled} cm, built grid by up to {worst_built} cm"
        );
    }

    #[test]
    fn drawn_shapes_cover_every_build_and_both_ranges_at_their_steps() {
        let shapes: Vec<BodyShape> = (0..600).map(BodyShape::sample).collect();
        for build in Build::ALL {
            let n = shapes.iter().filter(|s| s.build == build).count();
            assert!((150..250).contains(&n), "{build:?}: {n} of 600");
        }
        let span = |f: &dyn Fn(&BodyShape) -> f32| {
            let v: Vec<f32> = shapes.iter().map(f).collect();
            let lo = v.iter().copied().fold(f32::MAX, f32::min);
            (lo, v.iter().copied().fold(f32::MIN, f32::max))
        };
        let proportion = |s: &BodyShape| s.girth / s.height;
        for (found, range) in [
            (span(&|s| s.height), HEIGHT_RANGE),
            (span(&proportion), PROPORTION_RANGE),
        ] {
            let close = |a: f32, b: f32| (a - b).abs() < 1e-5;
            assert!(
                close(found.0, range.0) && close(found.1, range.1),
                "{found:?} vs {range:?}"
            );
        }
        let on_step = |f: f32, lo: f32, step: f32| {
            let n = (f - lo) / step;
            (n - n.round()).abs() < 1e-3
        };
        for s in &shapes {
            assert!(on_step(s.height, HEIGHT_RANGE.0, HEIGHT_STEP), "{s:?}");
            assert!(
                on_step(proportion(s), PROPORTION_RANGE.0, PROPORTION_STEP),
                "{s:?}"
            );
        }
    }
}
