//! Clouds made like users' scans from a dataset item's clean surface sample: arms lowered from
//! the T-pose (an A-pose, 20° to 90° from the body), a small turn and tilt, what a ring of
//! cameras, a hand-held path or a single side sees, holes, uneven density, noise of 0.2 to
//! 1 cm and stray points.
//!
//! Everything here works in centimetres, in a frame whose origin is the cloud's centre and
//! whose axes are the templates' (+Y up, front towards +Z, the garment's left at +X). The
//! turn and tilt are rotations about that origin and are returned, so that a caller can move
//! the ground-truth placements with the cloud; lowering the arms is not: the pattern's panels
//! keep the placement they are sewn in (the T-pose).

use glam::{Quat, Vec3};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::RngCore;

use crate::training_set::uniform;

/// How scan-like a cloud is made; every figure is the top of a range drawn from uniformly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanLikeParams {
    /// Share of clouds whose arms (the sleeves' points) are lowered.
    pub lowered_arms_share: f32,
    /// The lowest arm angle from the body (degrees); the T-pose is 90.
    pub min_arm_angle: f32,
    /// The largest turn about the vertical (degrees), either way.
    pub max_yaw: f32,
    /// The largest tilt of the vertical (degrees).
    pub max_tilt: f32,
    /// Share of clouds seen from one side only (one or two nearby views).
    pub one_sided_share: f32,
    /// Share of clouds seen along a hand-held path (views over a part of a circle).
    pub hand_held_share: f32,
    /// The most holes (balls of 3 to 10 cm with no points) in one cloud.
    pub max_holes: u32,
    /// Share of clouds whose density falls off along a random direction.
    pub uneven_share: f32,
    /// The range of the noise's standard deviation (cm).
    pub noise: (f32, f32),
    /// The largest share of stray points added.
    pub max_outlier_share: f32,
}

impl Default for ScanLikeParams {
    fn default() -> Self {
        ScanLikeParams {
            lowered_arms_share: 0.6,
            min_arm_angle: 20.0,
            max_yaw: 12.0,
            max_tilt: 8.0,
            one_sided_share: 0.15,
            hand_held_share: 0.3,
            max_holes: 4,
            uneven_share: 0.4,
            noise: (0.2, 1.0),
            max_outlier_share: 0.015,
        }
    }
}

impl ScanLikeParams {
    /// These settings without the turn and tilt, for evaluations whose truths stay put.
    pub fn upright(self) -> Self {
        ScanLikeParams {
            max_yaw: 0.0,
            max_tilt: 0.0,
            ..self
        }
    }
}

/// A scan-like cloud and the rotation applied to it about the origin.
#[derive(Clone, Debug)]
pub struct ScanLike {
    /// The points (cm), as many as the input had: drops are filled up again by points near
    /// the kept ones, as sampling a scan's mesh would give.
    pub points: Vec<[f32; 3]>,
    /// The turn and tilt: a point `p` of the input at the end is near `rotation * p`.
    pub rotation: Quat,
}

/// The side of the body a slot's panel is on, for the sleeves: `Some(+1.0)` left (+X),
/// `Some(-1.0)` right, `None` for any other slot.
fn sleeve_side(slot: u8) -> Option<f32> {
    let name = pattern::classes::CLASS_SLOTS.get(slot as usize)?.0;
    if name.starts_with("sleeve_l") {
        Some(1.0)
    } else if name.starts_with("sleeve_r") {
        Some(-1.0)
    } else {
        None
    }
}

/// A standard normal value (Box–Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> f32 {
    let u = uniform(rng).max(1e-7);
    let v = uniform(rng);
    (-2.0 * u.ln()).sqrt() * (std::f32::consts::TAU * v).cos()
}

/// A value drawn uniformly from `[lo, hi)`.
fn between(rng: &mut ChaCha8Rng, lo: f32, hi: f32) -> f32 {
    lo + (hi - lo) * uniform(rng)
}

/// The distance (cm) along the arm over which lowering blends in from the armhole, so the
/// sleeve bends at the shoulder rather than breaking off the bodice.
const ARM_BLEND_CM: f32 = 8.0;

/// Lowers each sleeve's points to `angle` degrees from the body (90 leaves them): a rotation
/// about the front-to-back axis through the top of the armhole, blended in over
/// [`ARM_BLEND_CM`] from the sleeve's innermost points.
pub fn lower_arms(points: &mut [[f32; 3]], slots: &[u8], angle: [f32; 2]) {
    for (side, angle) in [1.0f32, -1.0].into_iter().zip(angle) {
        let on_side: Vec<usize> = (0..points.len().min(slots.len()))
            .filter(|&i| sleeve_side(slots[i]) == Some(side))
            .collect();
        if on_side.is_empty() || angle >= 90.0 {
            continue;
        }
        let inner = on_side
            .iter()
            .map(|&i| side * points[i][0])
            .fold(f32::INFINITY, f32::min);
        let near: Vec<[f32; 3]> = on_side
            .iter()
            .map(|&i| points[i])
            .filter(|p| side * p[0] < inner + 2.0)
            .collect();
        let (lo, hi) = near
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            });
        // The shoulder joint: a third of the armhole's height below its top.
        let pivot = [side * inner, hi - (hi - lo) / 3.0];
        let drop = (90.0 - angle).to_radians();
        for &i in &on_side {
            let p = &mut points[i];
            let along = ((side * p[0] - inner) / ARM_BLEND_CM).clamp(0.0, 1.0);
            let weight = along * along * (3.0 - 2.0 * along);
            let (sin, cos) = (-side * drop * weight).sin_cos();
            let (dx, dy) = (p[0] - pivot[0], p[1] - pivot[1]);
            p[0] = pivot[0] + dx * cos - dy * sin;
            p[1] = pivot[1] + dx * sin + dy * cos;
        }
    }
}

/// The side (cm) of the cells in which a view keeps only the nearest points.
const VIEW_CELL_CM: f32 = 3.0;

/// How far (cm) behind the nearest point of its cell a point is still seen.
const VIEW_DEPTH_TOLERANCE_CM: f32 = 2.0;

/// Marks in `seen` the points that a view along `towards_viewer` (a unit vector from the cloud
/// to the camera) sees: the nearest in each cell of the image plane, within the tolerance.
fn mark_visible(points: &[[f32; 3]], towards_viewer: Vec3, seen: &mut [bool]) {
    let right = Vec3::Y.cross(towards_viewer).normalize_or(Vec3::X);
    let up = towards_viewer.cross(right);
    let cell = |p: Vec3| {
        (
            (p.dot(right) / VIEW_CELL_CM).floor() as i32,
            (p.dot(up) / VIEW_CELL_CM).floor() as i32,
        )
    };
    let mut nearest: std::collections::HashMap<(i32, i32), f32> = Default::default();
    for p in points.iter().map(|&p| Vec3::from(p)) {
        let depth = p.dot(towards_viewer);
        let entry = nearest.entry(cell(p)).or_insert(f32::NEG_INFINITY);
        *entry = entry.max(depth);
    }
    for (i, p) in points.iter().map(|&p| Vec3::from(p)).enumerate() {
        if p.dot(towards_viewer) >= nearest[&cell(p)] - VIEW_DEPTH_TOLERANCE_CM {
            seen[i] = true;
        }
    }
}

/// The points seen by cameras at `yaws` (radians about +Y from +Z) looking down by `pitch`.
fn visible_from(points: &[[f32; 3]], yaws: &[f32], pitch: f32) -> Vec<bool> {
    let mut seen = vec![false; points.len()];
    for &yaw in yaws {
        let towards = Vec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        );
        mark_visible(points, towards, &mut seen);
    }
    seen
}

/// The fewest points a drop may leave, as a share of the input: a drop that would leave
/// fewer is not made.
const MIN_KEPT_SHARE: f32 = 0.3;

/// `keep` applied to `points` when it leaves enough of them.
fn drop_unless_too_many(points: &mut Vec<[f32; 3]>, keep: &[bool], floor: usize) {
    if keep.iter().filter(|&&k| k).count() >= floor {
        let mut flags = keep.iter();
        points.retain(|_| *flags.next().unwrap_or(&true));
    }
}

/// Makes `points` (cm, see the module docs; `slots` each point's class slot) look like a scan.
pub fn scan_like(
    points: &[[f32; 3]],
    slots: &[u8],
    params: &ScanLikeParams,
    rng: &mut ChaCha8Rng,
) -> ScanLike {
    let count = points.len();
    let floor = ((count as f32) * MIN_KEPT_SHARE).ceil() as usize;
    let mut cloud = points.to_vec();
    // 1. The pose: arms lowered, each by its own amount within a few degrees of the other.
    if uniform(rng) < params.lowered_arms_share {
        let angle = between(rng, params.min_arm_angle, 90.0);
        let other = (angle + between(rng, -5.0, 5.0)).clamp(params.min_arm_angle, 90.0);
        lower_arms(&mut cloud, slots, [angle, other]);
    }
    // 2. What the cameras see: a ring sees nearly everything, a path or one side less.
    let pick = uniform(rng);
    let start = between(rng, 0.0, std::f32::consts::TAU);
    let pitch = between(rng, 0.0, 25.0).to_radians();
    let yaws: Vec<f32> = if pick < params.one_sided_share {
        vec![start, start + between(rng, 0.0, 0.6)]
    } else if pick < params.one_sided_share + params.hand_held_share {
        let arc = between(rng, 1.5, 4.7);
        (0..6).map(|k| start + arc * k as f32 / 5.0).collect()
    } else {
        (0..8)
            .map(|k| start + std::f32::consts::TAU * k as f32 / 8.0)
            .collect()
    };
    let seen = visible_from(&cloud, &yaws, pitch);
    drop_unless_too_many(&mut cloud, &seen, floor);
    // 3. Holes where the scanner lost the surface.
    for _ in 0..(rng.next_u32() % (params.max_holes + 1)) {
        let centre = Vec3::from(cloud[(rng.next_u32() as usize) % cloud.len()]);
        let radius = between(rng, 3.0, 10.0);
        let keep: Vec<bool> = cloud
            .iter()
            .map(|&p| Vec3::from(p).distance(centre) > radius)
            .collect();
        drop_unless_too_many(&mut cloud, &keep, floor);
    }
    // 4. Uneven density: fewer points towards one side.
    if uniform(rng) < params.uneven_share {
        let direction =
            Vec3::new(gaussian(rng), gaussian(rng), gaussian(rng)).normalize_or(Vec3::X);
        let along: Vec<f32> = cloud
            .iter()
            .map(|&p| Vec3::from(p).dot(direction))
            .collect();
        let (lo, hi) = along
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &a| {
                (lo.min(a), hi.max(a))
            });
        let strength = between(rng, 0.3, 0.8);
        let keep: Vec<bool> = along
            .iter()
            .map(|&a| uniform(rng) >= strength * (a - lo) / (hi - lo).max(1e-3))
            .collect();
        drop_unless_too_many(&mut cloud, &keep, floor);
    }
    // 5. Back to the input's count: new points near kept ones, as a denser sampling gives.
    let kept = cloud.len();
    while cloud.len() < count && kept > 0 {
        let p = cloud[(rng.next_u32() as usize) % kept];
        let q = [0, 1, 2].map(|axis| p[axis] + 0.5 * gaussian(rng));
        cloud.push(q);
    }
    // 6. Noise, then stray points within the cloud's box grown by 10 cm.
    let sigma = between(rng, params.noise.0, params.noise.1);
    for p in &mut cloud {
        for v in p.iter_mut() {
            *v += sigma * gaussian(rng);
        }
    }
    let (lo, hi) = cloud.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(Vec3::from(p)), hi.max(Vec3::from(p))),
    );
    let strays = (count as f32 * between(rng, 0.0, params.max_outlier_share)) as usize;
    for _ in 0..strays.min(cloud.len()) {
        let at = (rng.next_u32() as usize) % cloud.len();
        let t = Vec3::new(uniform(rng), uniform(rng), uniform(rng));
        cloud[at] = (lo - 10.0 + (hi - lo + 20.0) * t).to_array();
    }
    // 7. The turn and tilt, about the origin.
    let yaw = between(rng, -params.max_yaw, params.max_yaw).to_radians();
    let tilt_axis = between(rng, 0.0, std::f32::consts::TAU);
    let tilt = between(rng, 0.0, params.max_tilt).to_radians();
    let rotation = Quat::from_axis_angle(Vec3::Y, yaw)
        * Quat::from_axis_angle(Vec3::new(tilt_axis.cos(), 0.0, tilt_axis.sin()), tilt);
    for p in &mut cloud {
        *p = (rotation * Vec3::from(*p)).to_array();
    }
    ScanLike {
        points: cloud,
        rotation,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_chacha::rand_core::SeedableRng;

    /// The first slot of a left sleeve.
    fn left_sleeve() -> u8 {
        pattern::classes::CLASS_SLOTS
            .iter()
            .position(|(name, _)| name.starts_with("sleeve_l"))
            .unwrap() as u8
    }

    #[test]
    fn a_lowered_arm_hangs_at_the_angle_asked_for() {
        // A horizontal left arm from x = 20 to 80 cm at shoulder height 0, its armhole 10 cm tall.
        let mut points: Vec<[f32; 3]> = (0..=60)
            .flat_map(|k| [[20.0 + k as f32, 5.0, 0.0], [20.0 + k as f32, -5.0, 0.0]])
            .collect();
        let slots = vec![left_sleeve(); points.len()];
        lower_arms(&mut points, &slots, [45.0, 90.0]);
        // Beyond the blend the arm turns whole: its top line from x = 70 to 80 now points 45
        // degrees from straight down, and keeps its 10 cm.
        let (from, to) = (points[100], points[120]);
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let angle_from_body = dx.atan2(-dy).to_degrees();
        assert!(
            (angle_from_body - 45.0).abs() < 0.1,
            "the arm hangs at {angle_from_body} degrees from the body"
        );
        assert!((dx.hypot(dy) - 10.0).abs() < 1e-3, "lowering keeps lengths");
        let armhole = points[0];
        assert!(
            (armhole[0] - 20.0).abs() < 1e-4 && (armhole[1] - 5.0).abs() < 1e-4,
            "the armhole stays sewn to the bodice: {armhole:?}"
        );
    }

    #[test]
    fn a_one_sided_view_sees_the_front_of_a_box_and_not_its_back() {
        // Two parallel sheets 20 cm apart: the front one at z = 10, the back at z = -10.
        let points: Vec<[f32; 3]> = (0..400)
            .map(|k| {
                let (x, y) = ((k % 20) as f32 * 2.0, (k / 20 % 10) as f32 * 2.0);
                [x, y, if k < 200 { 10.0 } else { -10.0 }]
            })
            .collect();
        let seen = visible_from(&points, &[0.0], 0.0);
        assert!(seen[..200].iter().all(|&s| s), "the front sheet is seen");
        assert!(seen[200..].iter().all(|&s| !s), "the back sheet is hidden");
        let both = visible_from(&points, &[0.0, std::f32::consts::PI], 0.0);
        assert!(both.iter().all(|&s| s), "a camera behind sees the back");
    }

    #[test]
    fn a_scan_keeps_the_count_and_stays_near_the_surface() {
        let points: Vec<[f32; 3]> = (0..2000)
            .map(|k| {
                let a = k as f32 * 0.01;
                [30.0 * a.cos(), (k % 50) as f32 - 25.0, 20.0 * a.sin()]
            })
            .collect();
        let slots = vec![0u8; points.len()];
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let params = ScanLikeParams::default().upright();
        let scan = scan_like(&points, &slots, &params, &mut rng);
        assert_eq!(scan.points.len(), points.len());
        assert_eq!(
            scan.rotation,
            Quat::IDENTITY,
            "upright scans are not turned"
        );
        let near = scan
            .points
            .iter()
            .filter(|p| {
                points
                    .iter()
                    .any(|q| Vec3::from(**p).distance(Vec3::from(*q)) < 4.0)
            })
            .count();
        assert!(
            near as f32 > 0.95 * points.len() as f32,
            "all but the strays lie within 4 cm of the surface: {near}"
        );
    }
}
