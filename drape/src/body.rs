//! The mannequin bodies shipped with the crate, aligned to the pattern templates' frame.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use pattern::{Pattern, rotation};

use crate::body_shape::{BodyShape, Build, build_positions};
use crate::mesh::TriMesh;
use crate::obj::parse_obj;
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// Where (cm) the bodies' feet are put, so that the pelvis sits at the templates' origin.
pub const BODY_FEET_Y: f32 = -112.0;

/// How the bodies' height is scaled (after metres to cm): GarmentCode's average body is 172 cm
/// tall, the templates' body (FACTS §6) 166 cm; 0.95 also puts the shoulders where the
/// templates' shoulder seams (y = 29.4) leave them a few cm of room.
pub const BODY_HEIGHT_SCALE: f32 = 0.95;

/// The girth profile: at each height (cm, aligned frame, descending) the factor the body's
/// horizontal section is scaled by, interpolated linearly between the points. GarmentCode's
/// average body (bust 100, waist 84, hips 103 cm) is much fuller than the slim body the
/// templates were drafted for (tee chest 87, dress waist 68, skirt waists 77-81 cm), whose
/// hips are clearly wider than its waist so that skirts hang on them.
pub const GIRTH_PROFILE: [(f32, f32); 6] = [
    (30.0, 0.80),
    (10.0, 0.76),
    (-5.0, 0.76),
    (-20.0, 0.88),
    (-30.0, 0.90),
    (-60.0, 0.90),
];

/// The depth (z, cm) about which horizontal sections are scaled.
pub const GIRTH_CENTRE_Z: f32 = 1.5;

/// How far (cm) from the midline the shoulder joint starts: beyond it the arms are moved in
/// with the shoulders but keep their length, and are thinned about their own axis.
pub const SHOULDER_X: f32 = 17.0;

/// The factor the arms' sections are scaled by about their axis.
pub const ARM_GIRTH_SCALE: f32 = 0.85;

/// The arms' axis (y, z in cm, aligned frame) in T-pose.
pub const ARM_AXIS: (f32, f32) = (20.0, -2.0);

/// The SDF node spacing (cm) used for the shipped bodies.
pub const BODY_SDF_CELL: f32 = 1.0;

/// How far (degrees) each leg is turned outwards about its hip, so that the thighs no longer
/// touch and inseams can be sewn between them (the templates' body stands with legs apart).
pub const LEG_SPREAD_DEGREES: f32 = 10.0;

/// The height (cm, after alignment) of the hip pivots the legs turn about.
pub const HIP_PIVOT_Y: f32 = -30.0;

/// The distance (cm) from the body's midline to each hip pivot.
pub const HIP_PIVOT_X: f32 = 9.0;

/// The distance (cm) below the hip pivots over which the spread fades in.
const SPREAD_BLEND: f32 = 12.0;

/// How far (cm) the crotch and legs are raised: GarmentCode's body has longer legs than the
/// templates' body, whose trousers put the crotch point at y = -35 (jumpsuits -41.5); at its
/// own height (-38.6 on the midline, -40.4 just in front) the crotch seams of 45-60% of the
/// trousers and jumpsuits were stretched by 30-130% under it.
pub const CROTCH_RAISE: f32 = 3.5;

/// The heights (cm) between which the raise fades in: nothing above the first moves, everything
/// below the second moves by the full [`CROTCH_RAISE`].
pub const CROTCH_RAISE_SPAN: (f32, f32) = (-22.0, -40.0);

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

    /// Load a shipped body fitted to the templates' frame, see [`aligned_mesh`].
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

    /// The shipped body in the proportions of `shape` ([`BodyShape::proportions`]: its
    /// build, and its girth for its height), at the average height; built once per process for
    /// each, and the shipped body itself for [`BodyShape::AVERAGE`].
    pub fn proportioned(pose: BodyPose, shape: BodyShape) -> &'static Body {
        let shape = shape.proportions();
        if shape == BodyShape::AVERAGE {
            return Body::shared(pose);
        }
        type Slot = Arc<OnceLock<&'static Body>>;
        static SHAPED: OnceLock<Mutex<HashMap<(BodyPose, ShapeKey), Slot>>> = OnceLock::new();
        let slot = SHAPED
            .get_or_init(Default::default)
            .lock()
            .expect("shaped-body cache")
            .entry((pose, shape.key()))
            .or_default()
            .clone();
        slot.get_or_init(|| {
            let mesh = shaped_mesh_with(pose, shape, &girth_scale);
            Box::leak(Box::new(Body::from_mesh(mesh, BODY_SDF_CELL)))
        })
    }

    /// This body scaled by `s` about the origin, with its distance grid scaled exactly
    /// ([`SdfGrid::scaled`]) rather than built again.
    pub fn scaled(&self, s: f32) -> Body {
        let mut mesh = self.mesh.clone();
        mesh.scale(s);
        Body {
            mesh,
            sdf: self.sdf.scaled(s),
        }
    }
}

/// What tells body shapes apart, see [`BodyShape::key`].
type ShapeKey = (Build, i32, i32);

/// The shipped body's surface in the templates' frame, without a distance grid: metres to cm,
/// height scaled by [`BODY_HEIGHT_SCALE`] with the feet at [`BODY_FEET_Y`], sections reshaped
/// by [`GIRTH_PROFILE`] (arms by [`ARM_GIRTH_SCALE`]), legs spread by [`LEG_SPREAD_DEGREES`],
/// crotch and legs raised by [`CROTCH_RAISE`].
pub fn aligned_mesh(pose: BodyPose) -> TriMesh {
    aligned_mesh_with(pose, &girth_scale)
}

/// [`aligned_mesh`] with the girth profile `scale` (height to factor) instead of
/// [`GIRTH_PROFILE`]; the arms keep the profile's shoulder width.
pub fn aligned_mesh_with(pose: BodyPose, scale: &dyn Fn(f32) -> f32) -> TriMesh {
    shaped_mesh_with(pose, BodyShape::AVERAGE, scale)
}

/// [`aligned_mesh_with`] for a body of another shape: the build's proportions
/// ([`build_positions`]) before the alignment, its height and girth after
/// ([`BodyShape::resize`]; the T-pose's arms, along x, grow with the girth as the graded
/// sleeves do).
pub fn shaped_mesh_with(pose: BodyPose, shape: BodyShape, scale: &dyn Fn(f32) -> f32) -> TriMesh {
    let mut mesh = parse_obj(pose.obj_text()).expect("shipped body OBJ is valid");
    if shape.build != Build::Average {
        mesh.positions = build_positions(shape.build, &mesh.positions, pose == BodyPose::TPose);
    }
    for p in &mut mesh.positions {
        *p = fit_girth(
            Vec3::new(
                p.x * 100.0,
                p.y * 100.0 * BODY_HEIGHT_SCALE + BODY_FEET_Y,
                p.z * 100.0,
            ),
            scale,
        );
    }
    spread_legs(&mut mesh);
    raise_crotch(&mut mesh);
    if shape != BodyShape::AVERAGE {
        for p in &mut mesh.positions {
            *p = shape.resize(*p);
        }
    }
    mesh
}

/// The share of a waistband's length the fitted body's girth at the waistband is given: the
/// band closes round it with room for the collision offset (2π · 0.3 cm) and for the gathered
/// cloth sewn to it (the templates gather skirts and trousers of up to twice the band's length
/// into it), without stretching. 0.93 left 57-88% of the waistband drapes stretched beyond
/// 10% just under the band; 0.85 leaves 0-40%.
pub const WAIST_FIT_SHARE: f32 = 0.85;

/// How fast (factor per cm) a waist fitted to a waistband widens back to the girth profile
/// above and below the band.
pub const WAIST_FIT_SLOPE: f32 = 0.015;

/// The half height (cm) around the waistband's centre over which the fitted girth is held.
pub const WAIST_FIT_HALF_HEIGHT: f32 = 2.5;

/// The girth steps (cm) fitted bodies are built at (rounded down), so that they can be shared.
pub const WAIST_FIT_STEP: f32 = 2.0;

/// The perimeter (cm) of the convex hull of the torso's horizontal section at height `y`, an
/// estimate of the girth a band round it must have (the arms and, below the crotch, the gap
/// between the legs are bridged as a tape measure would).
pub fn girth_at(mesh: &TriMesh, y: f32) -> f32 {
    let mut pts: Vec<(f32, f32)> = mesh
        .positions
        .iter()
        .filter(|p| (p.y - y).abs() < 0.75 && p.x.abs() < SHOULDER_X + 5.0)
        .map(|p| (p.x, p.z))
        .collect();
    if pts.len() < 3 {
        return 0.0;
    }
    pts.sort_by(|a, b| a.partial_cmp(b).expect("finite body coordinates"));
    let cross = |o: (f32, f32), a: (f32, f32), b: (f32, f32)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f32, f32)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f32, f32)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    (0..hull.len())
        .map(|i| {
            let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
            ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
        })
        .sum()
}

/// A pattern's waistband: the height (cm) of its centre and its length (cm), the summed widths
/// of the panels named `wb_*` or `waistband*`; `None` when it has none.
pub fn waistband_of(pattern: &Pattern) -> Option<(f32, f32)> {
    let (mut length, mut y_sum, mut count) = (0.0f64, 0.0f64, 0usize);
    for (name, panel) in &pattern.panels {
        let lower = name.to_ascii_lowercase();
        if !(lower.starts_with("wb_") || lower.starts_with("waistband"))
            || panel.vertices.is_empty()
        {
            continue;
        }
        let (lo, hi) = panel
            .vertices
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v.x), hi.max(v.x))
            });
        length += hi - lo;
        let r = rotation::euler_xyz_to_matrix(panel.rotation);
        for v in &panel.vertices {
            y_sum += rotation::apply(&r, [v.x, v.y, 0.0])[1] + panel.translation[1];
            count += 1;
        }
    }
    (count > 0).then(|| ((y_sum / count as f64) as f32, length as f32))
}

/// The body a pattern is draped on: the shipped body, or, when the pattern has a waistband
/// shorter than the body's girth at the band's height allows ([`WAIST_FIT_SHARE`]), the
/// shipped body with its waist taken in there to fit the band (a per-garment body fit: real
/// scans come from bodies of many sizes, and a waistband is made for its wearer's waist).
/// The girth is taken in from [`GIRTH_PROFILE`] at the band and widens back at
/// [`WAIST_FIT_SLOPE`] above and below. Fitted bodies are built once per process for each
/// band height (1 cm steps) and girth ([`WAIST_FIT_STEP`]).
pub fn body_for(pattern: &Pattern, pose: BodyPose) -> &'static Body {
    let Some((y, length)) = waistband_of(pattern) else {
        return Body::shared(pose);
    };
    fitted_to_band(pose, BodyShape::AVERAGE, y, length)
}

/// [`body_for`] on a body of another shape: the body in the shape's proportions
/// ([`Body::proportioned`]), its waist taken in to the pattern's waistband (the pattern graded
/// to the shape) when that is too short for it, then scaled to the shape's height.
pub fn body_of_shape_for(pattern: &Pattern, pose: BodyPose, shape: BodyShape) -> Body {
    let s = shape.height;
    let proportioned = match waistband_of(pattern) {
        None => Body::proportioned(pose, shape),
        Some((y, length)) => fitted_to_band(pose, shape, y / s, length / s),
    };
    proportioned.scaled(s)
}

/// The body in the proportions of `shape` at the average height, with its waist taken in to a
/// band at height `y` of `length` (cm, both at the average height) when the band is too short
/// for it, see [`body_for`].
fn fitted_to_band(pose: BodyPose, shape: BodyShape, y: f32, length: f32) -> &'static Body {
    let base_body = Body::proportioned(pose, shape);
    let y = y.round();
    let base = girth_at(&base_body.mesh, y);
    let target = ((WAIST_FIT_SHARE * length) / WAIST_FIT_STEP).floor() * WAIST_FIT_STEP;
    if base <= 0.0 || target >= base {
        return base_body;
    }
    type Key = (BodyPose, ShapeKey, i32, i32);
    type Slot = Arc<OnceLock<&'static Body>>;
    static FITTED: OnceLock<Mutex<HashMap<Key, Slot>>> = OnceLock::new();
    let shape = shape.proportions();
    let slot = FITTED
        .get_or_init(Default::default)
        .lock()
        .expect("fitted-body cache")
        .entry((pose, shape.key(), y as i32, target as i32))
        .or_default()
        .clone();
    slot.get_or_init(|| Box::leak(Box::new(waist_fitted(pose, shape, y, target / base))))
}

/// The body in the proportions of `shape` (at the average height) with its girth at height `y`
/// scaled by `factor` (< 1) relative to [`GIRTH_PROFILE`], see [`body_for`].
pub fn waist_fitted(pose: BodyPose, shape: BodyShape, y: f32, factor: f32) -> Body {
    let scale = move |h: f32| {
        let reach = (h - y - WAIST_FIT_HALF_HEIGHT).max(0.0);
        girth_scale(h) * (factor + WAIST_FIT_SLOPE * reach).min(1.0)
    };
    Body::from_mesh(
        shaped_mesh_with(pose, shape.proportions(), &scale),
        BODY_SDF_CELL,
    )
}

/// The girth factor at height `y`, from [`GIRTH_PROFILE`].
pub fn girth_scale(y: f32) -> f32 {
    let pts = GIRTH_PROFILE;
    if y >= pts[0].0 {
        return pts[0].1;
    }
    for w in pts.windows(2) {
        let ((y0, s0), (y1, s1)) = (w[0], w[1]);
        if y >= y1 {
            return s1 + (s0 - s1) * (y - y1) / (y0 - y1);
        }
    }
    pts[pts.len() - 1].1
}

/// Reshape one point: the torso and legs scaled horizontally by [`girth_scale`]; past the
/// shoulder joint the arm moved in with the shoulder and thinned about its axis, blended in
/// over 6 cm.
fn fit_girth(p: Vec3, scale: &dyn Fn(f32) -> f32) -> Vec3 {
    let s = scale(p.y);
    let torso = Vec3::new(p.x * s, p.y, GIRTH_CENTRE_Z + (p.z - GIRTH_CENTRE_Z) * s);
    let reach = p.x.abs() - SHOULDER_X;
    if reach <= -3.0 || p.y < ARM_AXIS.0 - 15.0 {
        return torso;
    }
    let top = girth_scale(ARM_AXIS.0);
    let (ay, az) = ARM_AXIS;
    let arm = Vec3::new(
        p.x.signum() * (SHOULDER_X * top + reach),
        ay + (p.y - ay) * ARM_GIRTH_SCALE,
        az + (p.z - az) * ARM_GIRTH_SCALE,
    );
    torso + (arm - torso) * arm_share(p.x)
}

/// How much of a point `x` cm from the midline (aligned frame) moves as the arm rather than
/// the torso: 0 up to 3 cm inside the shoulder joint ([`SHOULDER_X`]), 1 from 3 cm past it,
/// smoothly between.
pub(crate) fn arm_share(x: f32) -> f32 {
    let t = ((x.abs() - SHOULDER_X + 3.0) / 6.0).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Move the crotch and legs up by [`CROTCH_RAISE`], fading in over [`CROTCH_RAISE_SPAN`].
fn raise_crotch(mesh: &mut TriMesh) {
    let (top, full) = CROTCH_RAISE_SPAN;
    for p in &mut mesh.positions {
        let t = ((top - p.y) / (top - full)).clamp(0.0, 1.0);
        p.y += CROTCH_RAISE * t * t * (3.0 - 2.0 * t);
    }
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
            lo.y > -112.0 + CROTCH_RAISE && lo.y < -109.0 + CROTCH_RAISE,
            "feet near -112, raised with the legs: {lo:?}"
        );
        assert!((hi.y - 51.4).abs() < 0.5, "head top at 51.4: {hi:?}");
        assert!(
            (lo.x + 85.5).abs() < 1.0 && (hi.x - 85.5).abs() < 1.0,
            "arms keep their length: {lo:?} {hi:?}"
        );
        assert!(lo.z > -13.0 && hi.z < 16.0);
    }

    #[test]
    fn the_landmarks_length_words_aim_at_are_this_body_s() {
        use pattern::body_landmarks::{FLOOR_Y, STATURE_CM};
        assert_eq!(FLOOR_Y, f64::from(BODY_FEET_Y));
        let (_, hi) = aligned_mesh(BodyPose::TPose).bounds();
        let stature = f64::from(hi.y) - FLOOR_Y;
        assert!((stature - STATURE_CM).abs() < 0.5, "{stature}");
    }

    #[test]
    fn girth_profile_narrows_the_waist_below_the_hips() {
        assert_eq!(girth_scale(40.0), GIRTH_PROFILE[0].1);
        assert_eq!(girth_scale(-100.0), 0.90);
        assert!((girth_scale(-12.5) - 0.82).abs() < 1e-6, "halfway -5..-20");
        assert!(girth_scale(-5.0) < girth_scale(-25.0));
    }

    #[test]
    fn waistband_templates_get_a_waist_that_fits_their_band() {
        let shared = aligned_mesh(BodyPose::TPose);
        for name in ["wb_pants_straight", "skirt_waistband"] {
            let t = pattern::templates::template(name).unwrap();
            let (y, length) = waistband_of(&t).unwrap();
            assert!((-16.0..2.0).contains(&y), "{name} band at {y}");
            let base = girth_at(&shared, y.round());
            assert!(base > length, "{name}: body {base} cm, band {length} cm");
            let factor = (WAIST_FIT_SHARE * length) / base;
            let scale = |h: f32| {
                let reach = (h - y.round() - WAIST_FIT_HALF_HEIGHT).max(0.0);
                girth_scale(h) * (factor + WAIST_FIT_SLOPE * reach).min(1.0)
            };
            let fitted = aligned_mesh_with(BodyPose::TPose, &scale);
            let girth = girth_at(&fitted, y.round());
            assert!(
                (girth - WAIST_FIT_SHARE * length).abs() < 1.0,
                "{name}: fitted waist {girth} cm for a {length} cm band"
            );
            let above = y.round() + WAIST_FIT_HALF_HEIGHT + (1.0 - factor) / WAIST_FIT_SLOPE + 1.0;
            let (kept, was) = (girth_at(&fitted, above), girth_at(&shared, above));
            assert!(
                (kept - was).abs() < 0.5,
                "{name}: {kept} cm at {above}, was {was}"
            );
        }
        assert!(waistband_of(&pattern::templates::template("tee").unwrap()).is_none());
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
    fn crotch_sits_above_the_templates_crotch_points() {
        let body = Body::load(BodyPose::TPose);
        let lowest_inside = |z: f32| {
            (0..400)
                .map(|k| -50.0 + 0.05 * k as f32)
                .find(|&y| body.sdf.distance(Vec3::new(0.0, y, z)) < 0.0)
                .unwrap()
        };
        let crotch = [-3.0, 0.0, 3.0].map(lowest_inside);
        assert!(
            crotch.iter().all(|&y| (-37.5..-33.5).contains(&y)),
            "crotch heights {crotch:?}"
        );
        assert!(
            body.sdf.distance(Vec3::new(0.0, -20.0, 1.5)) < -5.0,
            "the hips above stay where they were"
        );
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
