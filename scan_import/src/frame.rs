//! Bringing a scan to the model's frame (cm, +Y up, widest left to right, front towards +Z):
//! its up axis, its facing, the user's quarter turns and flip, then its unit, each assumed
//! from the scan or as the user chose.

use std::f32::consts::{FRAC_PI_2, PI};

use glam::{Mat3, Vec3};
use serde::{Deserialize, Serialize};

use crate::bounds::Bounds;
use crate::error::ImportError;
use crate::facing::facing_turn;
use crate::hanging::facing_area;
use crate::mesh::ScanMesh;
use crate::rims::rim_run;
use crate::spread::Spread;
use crate::unit::{Extent, Unit, human_unit};

/// One of a file's axes with its sign: the direction that is up, or that the front faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Direction {
    /// +X.
    PlusX,
    /// −X.
    MinusX,
    /// +Y.
    PlusY,
    /// −Y.
    MinusY,
    /// +Z.
    PlusZ,
    /// −Z.
    MinusZ,
}

/// Every direction, in the order the page's selector lists them.
pub const DIRECTIONS: [Direction; 6] = [
    Direction::PlusY,
    Direction::PlusZ,
    Direction::PlusX,
    Direction::MinusY,
    Direction::MinusZ,
    Direction::MinusX,
];

impl Direction {
    /// The unit vector along this direction.
    pub fn vector(self) -> Vec3 {
        match self {
            Direction::PlusX => Vec3::X,
            Direction::MinusX => Vec3::NEG_X,
            Direction::PlusY => Vec3::Y,
            Direction::MinusY => Vec3::NEG_Y,
            Direction::PlusZ => Vec3::Z,
            Direction::MinusZ => Vec3::NEG_Z,
        }
    }

    /// `+X`, `−Y` and so on (with a true minus sign).
    pub fn name(self) -> &'static str {
        match self {
            Direction::PlusX => "+X",
            Direction::MinusX => "−X",
            Direction::PlusY => "+Y",
            Direction::MinusY => "−Y",
            Direction::PlusZ => "+Z",
            Direction::MinusZ => "−Z",
        }
    }

    /// Reads `x`, `+y`, `-z` (any case; `−` too).
    pub fn parse(text: &str) -> Result<Direction, String> {
        let t = text.trim().to_ascii_lowercase().replace('−', "-");
        let (negative, axis) = match t.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, t.strip_prefix('+').unwrap_or(&t)),
        };
        Ok(match (axis, negative) {
            ("x", false) => Direction::PlusX,
            ("x", true) => Direction::MinusX,
            ("y", false) => Direction::PlusY,
            ("y", true) => Direction::MinusY,
            ("z", false) => Direction::PlusZ,
            ("z", true) => Direction::MinusZ,
            _ => {
                return Err(format!(
                    "{text:?} is not an axis: use x, y, z, -x, -y or -z"
                ));
            }
        })
    }

    /// The direction nearest to `v` and the angle between them in degrees.
    fn nearest(v: Vec3) -> (Direction, f32) {
        let v = v.normalize_or_zero();
        DIRECTIONS
            .into_iter()
            .map(|d| (d, v.dot(d.vector()).clamp(-1.0, 1.0).acos().to_degrees()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((Direction::PlusY, 0.0))
    }

    /// The quarter or half turn that brings this direction up (+Y).
    fn to_up(self) -> Mat3 {
        match self {
            Direction::PlusY => Mat3::IDENTITY,
            Direction::PlusZ => Mat3::from_rotation_x(-FRAC_PI_2),
            Direction::MinusZ => Mat3::from_rotation_x(FRAC_PI_2),
            Direction::MinusY => Mat3::from_rotation_x(PI),
            Direction::PlusX => Mat3::from_rotation_z(FRAC_PI_2),
            Direction::MinusX => Mat3::from_rotation_z(-FRAC_PI_2),
        }
    }
}

/// An axis of the model's frame, for a quarter turn about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Axis {
    /// Left to right.
    X,
    /// Up.
    Y,
    /// Back to front.
    Z,
}

impl Axis {
    /// Reads `x`, `y` or `z` (any case).
    pub fn parse(text: &str) -> Result<Axis, String> {
        match text.trim().to_ascii_lowercase().as_str() {
            "x" => Ok(Axis::X),
            "y" => Ok(Axis::Y),
            "z" => Ok(Axis::Z),
            _ => Err(format!(
                "{text:?} is not an axis to turn about: use x, y or z"
            )),
        }
    }

    /// `X`, `Y` or `Z`.
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "X",
            Axis::Y => "Y",
            Axis::Z => "Z",
        }
    }

    /// A quarter turn about this axis (counter-clockwise looking down it, right-handed).
    fn quarter_turn(self) -> Mat3 {
        match self {
            Axis::X => Mat3::from_rotation_x(FRAC_PI_2),
            Axis::Y => Mat3::from_rotation_y(FRAC_PI_2),
            Axis::Z => Mat3::from_rotation_z(FRAC_PI_2),
        }
    }
}

/// What the user chose in place of the reader's assumptions; the default assumes everything.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FrameChoice {
    /// The file's unit, or `None` to take the one that gives a garment a human size.
    pub unit: Option<Unit>,
    /// The file's direction that is up, or `None` to assume it from the scan (+Y or +Z).
    pub up: Option<Direction>,
    /// Whether to swap front and back: a half turn about the vertical, applied last, so that it
    /// turns the garment as it stands after the quarter turns.
    pub flip: bool,
    /// Quarter turns about the model's axes, in order, after facing and before the flip.
    pub turns: Vec<Axis>,
}

impl FrameChoice {
    /// Whether the user chose nothing: every assumption is the reader's own.
    pub fn is_automatic(&self) -> bool {
        *self == FrameChoice::default()
    }
}

/// What the reader assumed: the file's unit and the rotation from its axes to the model's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The file's unit.
    pub unit: Unit,
    /// Takes a direction in the file's axes to the model's (+Y up, front towards +Z).
    pub rotation: Mat3,
}

impl Default for Frame {
    fn default() -> Self {
        Frame {
            unit: Unit::Metres,
            rotation: Mat3::IDENTITY,
        }
    }
}

/// Directions this many degrees from a file axis are named by that axis alone.
const AXIS_TOLERANCE_DEG: f32 = 1.0;

impl Frame {
    /// The file's direction that became up (+Y).
    pub fn up(&self) -> Vec3 {
        self.rotation.transpose() * Vec3::Y
    }

    /// The file's direction that became the front (+Z).
    pub fn front(&self) -> Vec3 {
        self.rotation.transpose() * Vec3::Z
    }

    /// One line for the page and `tailor predict`: "read as decimetres, Z up, front towards −Y".
    pub fn describe(&self) -> String {
        let (up, up_off) = Direction::nearest(self.up());
        let up = match up {
            Direction::PlusX | Direction::PlusY | Direction::PlusZ => &up.name()[1..],
            _ => up.name(),
        };
        let up = if up_off <= AXIS_TOLERANCE_DEG {
            format!("{up} up")
        } else {
            format!("up {up_off:.0}° from {up}")
        };
        let (front, front_off) = Direction::nearest(self.front());
        let front = if front_off <= AXIS_TOLERANCE_DEG {
            format!("front towards {}", front.name())
        } else {
            format!("front {front_off:.0}° from {}", front.name())
        };
        format!("read as {}, {up}, {front}", self.unit)
    }
}

/// The thinnest principal spread (variance) must be this share of the middle one to be taken
/// for the garment's depth, which is horizontal.
const THIN_SHARE: f64 = 0.5;

/// When the largest principal spread (variance) is less than this many times the middle one,
/// the thinnest may be a round garment's axis (a wide skirt's vertical) rather than its depth.
const ROUND_RATIO: f64 = 1.69;

/// How close to horizontal (|cos| to an up axis) the thinnest direction must be under the up
/// axis it suggests, and how far from it under the other.
const HORIZONTAL_COS: f64 = 0.25;
const TILTED_COS: f64 = 0.4;

/// The rims must run this share or less along one of Y and Z of what they run along the other
/// to say which is up: 0.5 let the long open fronts of two coats turned a quarter (their rims
/// run down the front) read as Z up among the validation garments (`tailor frames`), 0.35 none.
const RIM_RATIO: f64 = 0.35;

/// Rims shorter in all than the garment's smaller extent along Y and Z (a few stray holes of a
/// scan) say nothing.
const RIM_SHARE_OF_HEIGHT: f64 = 1.0;

/// The up axis of `mesh` (file axes), +Y or +Z, and why: a garment's thinnest spread (its
/// depth, front to back) is horizontal, so the up axis is the one it lies across; where that
/// does not decide, the one its open rims (waist, hems, which hang level) run across; failing
/// both, the one less of its surface faces along, since cloth hangs ([`facing_area`]; before,
/// +Z for a box much longer along Z than along Y, which read a short wide skirt lying down);
/// +Y (glTF's standard) for a surface that faces both ways alike.
fn assumed_up(mesh: &ScanMesh, size: [f32; 3]) -> (Direction, &'static str) {
    if let Some(spread) = Spread::of(mesh) {
        let [(longest, _), (middle, _), (thinnest, depth)] = spread.principal_axes();
        if thinnest < THIN_SHARE * middle && longest >= ROUND_RATIO * middle {
            let (on_y, on_z) = (depth.y.abs(), depth.z.abs());
            if on_z < HORIZONTAL_COS && on_y > TILTED_COS {
                return (
                    Direction::PlusZ,
                    "its thinnest spread, its depth, lies across Z",
                );
            }
            if on_y < HORIZONTAL_COS && on_z > TILTED_COS {
                return (
                    Direction::PlusY,
                    "its thinnest spread, its depth, lies across Y",
                );
            }
        }
    }
    if let Some(run) = rim_run(mesh)
        && run.length >= RIM_SHARE_OF_HEIGHT * f64::from(size[1].min(size[2]))
    {
        let (on_y, on_z) = (run.along.y, run.along.z);
        if on_y <= RIM_RATIO * on_z {
            return (
                Direction::PlusY,
                "its open rims (waist, hems) run level across Y",
            );
        }
        if on_z <= RIM_RATIO * on_y {
            return (
                Direction::PlusZ,
                "its open rims (waist, hems) run level across Z",
            );
        }
    }
    let facing = facing_area(mesh);
    if facing.z < facing.y {
        (
            Direction::PlusZ,
            "its surface hangs: less of it faces along Z than along Y",
        )
    } else if facing.y < facing.z {
        (
            Direction::PlusY,
            "its surface hangs: less of it faces along Y than along Z",
        )
    } else {
        (Direction::PlusY, "glTF's standard")
    }
}

/// Turns every position of `mesh` by `rotation`.
fn rotate(mesh: &mut ScanMesh, rotation: Mat3) {
    for p in &mut mesh.positions {
        *p = (rotation * Vec3::from_array(*p)).to_array();
    }
}

/// The box around `mesh`, or why it has none.
fn bounds_of(mesh: &ScanMesh) -> Result<Bounds, ImportError> {
    mesh.bounds()
        .ok_or_else(|| ImportError::NoTriangles(String::new()))
}

/// Brings `mesh` (in the file's units and axes) to the model's frame as `choice` says and the
/// scan suggests, noting each assumption: unit, up axis, facing, then any turns and flip.
pub fn to_model_frame(
    mesh: &mut ScanMesh,
    choice: &FrameChoice,
    notes: &mut Vec<String>,
) -> Result<Frame, ImportError> {
    let mut steps = Vec::new();
    // 1. Up: chosen, or from the box's proportions.
    let file_size = bounds_of(mesh)?.size();
    let up = match choice.up {
        Some(up) => {
            steps.push(format!(
                "up axis: {}, as chosen; rotated to +Y up",
                up.name()
            ));
            up
        }
        None => {
            let (up, why) = assumed_up(mesh, file_size);
            steps.push(match up {
                Direction::PlusY => format!("up axis: +Y ({why})"),
                _ => format!("up axis: {} assumed ({why}); rotated to +Y up", up.name()),
            });
            up
        }
    };
    let mut rotation = up.to_up();
    rotate(mesh, rotation);
    // 2. Facing: the widest horizontal direction turned to run left to right.
    let (yaw, facing_note) = facing_turn(mesh);
    steps.push(facing_note);
    let mut later = yaw;
    // 3. The user's quarter turns, about the model's axes, then the flip about the vertical
    // the garment has after them (before them, a garment stood up by a turn about X was
    // flipped upside down).
    for axis in &choice.turns {
        later = axis.quarter_turn() * later;
    }
    if !choice.turns.is_empty() {
        let names: Vec<&str> = choice.turns.iter().map(|a| a.name()).collect();
        steps.push(format!(
            "turned a quarter about {}, as chosen",
            names.join(", then ")
        ));
    }
    if choice.flip {
        later = Mat3::from_rotation_y(PI) * later;
        steps.push("front and back: swapped, as chosen".into());
    }
    rotate(mesh, later);
    rotation = later * rotation;
    // 4. Unit: chosen, or the one that gives the garment as it now stands a human size.
    let extent = Extent::of_box(bounds_of(mesh)?.size());
    let unit = match choice.unit {
        Some(unit) => {
            steps.insert(
                0,
                format!("unit: {unit}, as chosen; rescaled to centimetres"),
            );
            unit
        }
        None => {
            let unit = human_unit(extent).map_err(ImportError::NotGarmentLike)?;
            steps.insert(0, unit_note(unit, extent));
            unit
        }
    };
    let cm = unit.cm();
    for p in &mut mesh.positions {
        *p = p.map(|c| c * cm);
    }
    notes.append(&mut steps);
    Ok(Frame { unit, rotation })
}

/// The note on a unit the reader assumed for a garment of `extent` (file units).
fn unit_note(unit: Unit, extent: Extent) -> String {
    if unit == Unit::Metres {
        return "unit: metres (glTF's standard), converted to centimetres".into();
    }
    let cm = extent.in_cm(unit);
    format!(
        "unit: {unit} assumed, since read as metres the scan would be {:.1} m tall, and in {unit} it has a garment's size ({:.0} × {:.0} × {:.0} cm); rescaled to centimetres",
        extent.tall, cm.across, cm.tall, cm.deep
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two crossed boxes' corners (a T seen from the front, 1.2 × 0.7 × 0.3 in some unit) as
    /// triangles enough to have a box and a facing.
    fn tee_like(transform: impl Fn([f32; 3]) -> [f32; 3]) -> ScanMesh {
        let corners = |w: f32, h: f32, d: f32, y0: f32| {
            let mut c = Vec::new();
            for x in [-w, w] {
                for y in [y0, y0 + h] {
                    for z in [-d, d] {
                        c.push(transform([x, y, z]));
                    }
                }
            }
            c
        };
        let positions = [corners(0.6, 0.15, 0.1, 0.55), corners(0.25, 0.7, 0.15, 0.0)].concat();
        let faces = |o: u32| {
            [
                [0, 1, 3],
                [0, 3, 2],
                [4, 6, 7],
                [4, 7, 5],
                [0, 4, 5],
                [0, 5, 1],
                [2, 3, 7],
                [2, 7, 6],
                [0, 2, 6],
                [0, 6, 4],
                [1, 5, 7],
                [1, 7, 3],
            ]
            .map(|t: [u32; 3]| t.map(|i| i + o))
        };
        ScanMesh {
            positions,
            triangles: [faces(0), faces(8)].concat(),
            ..ScanMesh::default()
        }
    }

    /// Asserts that `mesh` is [`tee_like`] as the model's frame has it, in cm.
    fn assert_is_the_shape_in_cm(mesh: &ScanMesh) {
        let expected = tee_like(|p| p.map(|c| c * 100.0));
        for (p, q) in mesh.positions.iter().zip(&expected.positions) {
            assert!(
                Vec3::from(*p).distance(Vec3::from(*q)) < 1e-3,
                "{p:?} {q:?}"
            );
        }
    }

    #[test]
    fn a_z_up_file_is_turned_y_up_and_read_in_metres() {
        let mut mesh = tee_like(|[x, y, z]| [x, -z, y]);
        let mut notes = vec![];
        let frame = to_model_frame(&mut mesh, &FrameChoice::default(), &mut notes).unwrap();
        assert_eq!(frame.describe(), "read as metres, Z up, front towards −Y");
        assert!(notes[1].starts_with("up axis: +Z assumed"), "{notes:?}");
        assert_is_the_shape_in_cm(&mesh);
    }

    #[test]
    fn a_y_up_file_in_metres_keeps_its_axes() {
        let mut mesh = tee_like(|p| p);
        let mut notes = vec![];
        let frame = to_model_frame(&mut mesh, &FrameChoice::default(), &mut notes).unwrap();
        assert_eq!(frame.describe(), "read as metres, Y up, front towards +Z");
        assert_eq!(
            notes[..2],
            [
                "unit: metres (glTF's standard), converted to centimetres",
                "up axis: +Y (its surface hangs: less of it faces along Y than along Z)"
            ]
        );
    }

    #[test]
    fn chosen_unit_up_flip_and_turns_are_applied_as_chosen() {
        let mut mesh = tee_like(|[x, y, z]| [y, -x, z].map(|c| c * 10.0));
        let choice = FrameChoice {
            unit: Some(Unit::Decimetres),
            up: Some(Direction::PlusX),
            flip: true,
            turns: vec![Axis::Y, Axis::Y],
        };
        let mut notes = vec![];
        let frame = to_model_frame(&mut mesh, &choice, &mut notes).unwrap();
        // The flip and the two quarter turns about Y cancel: the front is +Z again.
        assert_eq!(
            frame.describe(),
            "read as decimetres, X up, front towards +Z"
        );
        assert_eq!(
            notes[0],
            "unit: decimetres, as chosen; rescaled to centimetres"
        );
        assert_eq!(notes[1], "up axis: +X, as chosen; rotated to +Y up");
        assert_eq!(notes[3], "turned a quarter about Y, then Y, as chosen");
        assert_eq!(notes[4], "front and back: swapped, as chosen");
        assert_is_the_shape_in_cm(&mesh);
    }

    #[test]
    fn a_garment_stood_up_by_a_turn_is_flipped_about_its_new_vertical() {
        // Lying on its back: the tee's front faces the file's +Y and its top the file's −Z.
        let lying = tee_like(|[x, y, z]| [x, z, -y]);
        let stood = FrameChoice {
            up: Some(Direction::PlusY),
            turns: vec![Axis::X],
            ..FrameChoice::default()
        };
        let flipped = FrameChoice {
            flip: true,
            ..stood.clone()
        };
        let (mut unflipped_mesh, mut flipped_mesh) = (lying.clone(), lying);
        to_model_frame(&mut unflipped_mesh, &stood, &mut vec![]).unwrap();
        to_model_frame(&mut flipped_mesh, &flipped, &mut vec![]).unwrap();
        // The flip keeps every point's height and swaps left with right and front with back.
        for (p, q) in unflipped_mesh.positions.iter().zip(&flipped_mesh.positions) {
            let swapped = Vec3::new(-p[0], p[1], -p[2]);
            assert!(swapped.distance(Vec3::from(*q)) < 1e-3, "{p:?} {q:?}");
        }
    }

    #[test]
    fn directions_and_axes_read_from_text() {
        assert_eq!(Direction::parse("-z"), Ok(Direction::MinusZ));
        assert_eq!(Direction::parse("+Y"), Ok(Direction::PlusY));
        assert_eq!(Direction::parse("−x"), Ok(Direction::MinusX));
        assert!(Direction::parse("up").is_err());
        assert_eq!(Axis::parse("Z"), Ok(Axis::Z));
        assert!(Axis::parse("w").is_err());
    }
}
