//! Training examples from one item of the drape dataset (`tailor datagen`), with small decoders
//! of its files so that this crate needs neither the drape nor the pattern crate.
//!
//! An item folder holds `points.bin` (PTPC v1: magic, `u32` version, `u32` n, `n × 3` `f32` cm,
//! `n` `u16` panel indices, `n` `u8` class slots, 255 for none), `masks.bin` (PTMK v1, see
//! [`decode_masks`]), `meta.json` (the panel names in the pattern's panel order) and
//! `pattern.json` (the ground-truth pattern, Korosteleva JSON).
//!
//! [`load_example`] turns it into a [`TrainingExample`]:
//! - points: `config.points` of the surface sample, chosen at evenly spaced indices (cycling
//!   when the file has fewer), mapped into the unit frame by [`Normalization::fit`] on exactly
//!   those points, as the predictor does at inference;
//! - presence and the instruction mask: the slots of the pattern's panels (a slot's first
//!   panel wins should two share one); every prompt is text, no sketches;
//! - masks: each present slot's mask in slot order, resampled to `config.mask_size` when the
//!   file's grid is an integer multiple of it (fill averaged so it stays area coverage, the
//!   other channels max-pooled so corner peaks stay 1);
//! - rotations: unit quaternions `[x, y, z, w]` (`w ≥ 0`) of the panels' XYZ Euler angles in
//!   degrees, R = Rz·Ry·Rx;
//! - translations: the 3D position of each panel's 2D bounding-box centre (`R·[cx, cy, 0] + t`),
//!   in the unit frame: masks are centred on that box (the pattern crate's canonical frame), so a
//!   vectorized mask placed there lands where the panel was;
//! - outlines: each present panel's edge loop in the file's order (datagen normalizes loops:
//!   counter-clockwise from the lower-left vertex), the first `config.max_edges` edges, each its
//!   edge vector in the unit frame's scale and its curvature as Korosteleva's relative quadratic
//!   control point `(u, v)`: `(0.5, 0)` for a straight edge; a cubic by its degree-reduced
//!   quadratic (control `(3(c₁ + c₂) − (a + b)) / 4`), a circular arc by the quadratic whose
//!   midpoint is the arc's apex; longer loops are cut at `max_edges`;
//! - stitches: the pattern's stitches between edges of present slots within `max_edges`, as
//!   flat indices `slot × max_edges + edge`.

use std::fmt;
use std::fs;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::SLOT_COUNT;
use crate::batch::{ExampleOutline, TrainingExample};
use crate::network::PersonalTailorConfig;
use crate::normalize::Normalization;
use crate::transplant::PointOrigins;

/// The class slot written for a panel without one.
pub const NO_SLOT: u8 = 255;

/// Why an item could not be loaded.
#[derive(Debug)]
pub enum LoadError {
    /// A file could not be read.
    Io(PathBuf, std::io::Error),
    /// A JSON file is not valid JSON.
    Json(PathBuf, serde_json::Error),
    /// A file does not have the expected layout.
    Format(PathBuf, String),
    /// The masks cannot be brought to the configured size or channels.
    MaskShape(String),
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Io(path, e) => write!(f, "{}: {e}", path.display()),
            LoadError::Json(path, e) => write!(f, "{}: {e}", path.display()),
            LoadError::Format(path, why) => write!(f, "{}: {why}", path.display()),
            LoadError::MaskShape(why) => write!(f, "masks: {why}"),
        }
    }
}

impl std::error::Error for LoadError {}

/// A decoded `points.bin`.
#[derive(Clone, Debug, PartialEq)]
pub struct PointsFile {
    /// Positions in cm, `n × 3` values.
    pub positions: Vec<f32>,
    /// Each point's panel index in the pattern's panel order.
    pub panels: Vec<u16>,
    /// Each point's class slot ([`NO_SLOT`] where none).
    pub slots: Vec<u8>,
}

/// Decodes a PTPC v1 point file; `None` when the header or size is wrong.
pub fn decode_points(bytes: &[u8]) -> Option<PointsFile> {
    if bytes.len() < 12 || &bytes[..4] != b"PTPC" || bytes[4..8] != 1u32.to_le_bytes() {
        return None;
    }
    let n = u32::from_le_bytes(bytes[8..12].try_into().ok()?) as usize;
    if bytes.len() != 12 + n * 15 {
        return None;
    }
    let positions = bytes[12..12 + 12 * n]
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let lo = 12 + 12 * n;
    let panels = bytes[lo..lo + 2 * n]
        .chunks_exact(2)
        .map(|b| u16::from_le_bytes([b[0], b[1]]))
        .collect();
    Some(PointsFile {
        positions,
        panels,
        slots: bytes[lo + 2 * n..].to_vec(),
    })
}

/// One panel of a decoded `masks.bin`.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelMask {
    /// The panel's class slot ([`NO_SLOT`] where none).
    pub slot: u8,
    /// The panel's index in the pattern's panel order.
    pub panel: u16,
    /// `channels × height × width` values in `[0, 1]`, channel-major.
    pub values: Vec<f32>,
}

/// A decoded `masks.bin`.
#[derive(Clone, Debug, PartialEq)]
pub struct MasksFile {
    /// Channels of every mask (fill, then corners).
    pub channels: usize,
    /// Rows of every grid.
    pub height: usize,
    /// Columns of every grid.
    pub width: usize,
    /// One per panel, in panel order.
    pub panels: Vec<PanelMask>,
}

/// Decodes a PTMK v1 mask file: the magic, `u32` version, panel count, channels, height and
/// width; per panel a `u8` slot, a `u8` zero, `u16` panel index, first row, first column, rows
/// and columns of the crop, then `channels × rows × columns` bytes (`value · 255`), zero
/// outside the crop. `None` when the file is malformed.
pub fn decode_masks(bytes: &[u8]) -> Option<MasksFile> {
    let u32_at = |i: usize| -> Option<usize> {
        Some(u32::from_le_bytes(bytes.get(i..i + 4)?.try_into().ok()?) as usize)
    };
    if bytes.get(..4)? != b"PTMK" || u32_at(4)? != 1 {
        return None;
    }
    let (count, channels, height, width) = (u32_at(8)?, u32_at(12)?, u32_at(16)?, u32_at(20)?);
    let mut at = 24;
    let mut panels = Vec::with_capacity(count.min(1024));
    for _ in 0..count {
        let head = bytes.get(at..at + 12)?;
        let u16_at = |i: usize| u16::from_le_bytes([head[i], head[i + 1]]) as usize;
        let (r0, c0, rows, cols) = (u16_at(4), u16_at(6), u16_at(8), u16_at(10));
        if r0 + rows > height || c0 + cols > width {
            return None;
        }
        at += 12;
        let mut values = vec![0.0f32; channels * height * width];
        for channel in 0..channels {
            let data = bytes.get(at..at + rows * cols)?;
            for r in 0..rows {
                for c in 0..cols {
                    values[(channel * height + r0 + r) * width + c0 + c] =
                        data[r * cols + c] as f32 / 255.0;
                }
            }
            at += rows * cols;
        }
        panels.push(PanelMask {
            slot: head[0],
            panel: u16_at(2) as u16,
            values,
        });
    }
    (at == bytes.len()).then_some(MasksFile {
        channels,
        height,
        width,
        panels,
    })
}

fn read(path: PathBuf) -> Result<(Vec<u8>, PathBuf), LoadError> {
    match fs::read(&path) {
        Ok(bytes) => Ok((bytes, path)),
        Err(e) => Err(LoadError::Io(path, e)),
    }
}

fn read_json(path: PathBuf) -> Result<(Value, PathBuf), LoadError> {
    let (bytes, path) = read(path)?;
    match serde_json::from_slice(&bytes) {
        Ok(value) => Ok((value, path)),
        Err(e) => Err(LoadError::Json(path, e)),
    }
}

/// `count` values of `points` (`n × 3`) at evenly spaced indices, cycling when `n < count`.
pub fn resample_points(points: &[f32], count: usize) -> Vec<f32> {
    let n = points.len() / 3;
    if n == 0 {
        return vec![0.0; count * 3];
    }
    (0..count)
        .flat_map(|i| {
            let k = resampled_index(i, n, count);
            [points[3 * k], points[3 * k + 1], points[3 * k + 2]]
        })
        .collect()
}

/// The index in `0..n` that [`resample_points`] takes as the `i`-th of `count`.
fn resampled_index(i: usize, n: usize, count: usize) -> usize {
    if n >= count { i * n / count } else { i % n }
}

/// The unit quaternion `[x, y, z, w]` (`w ≥ 0`) of XYZ Euler angles in degrees, R = Rz·Ry·Rx.
pub fn euler_xyz_to_quaternion(degrees: [f64; 3]) -> [f32; 4] {
    let half = degrees.map(|d| d.to_radians() / 2.0);
    let (sx, cx) = half[0].sin_cos();
    let (sy, cy) = half[1].sin_cos();
    let (sz, cz) = half[2].sin_cos();
    // qz · qy · qx (Hamilton products).
    let mut q = [
        cz * cy * sx - sz * sy * cx,
        cz * sy * cx + sz * cy * sx,
        sz * cy * cx - cz * sy * sx,
        cz * cy * cx + sz * sy * sx,
    ];
    if q[3] < 0.0 {
        q = q.map(|v| -v);
    }
    q.map(|v| v as f32)
}

/// The row-major rotation matrix of the quaternion `[x, y, z, w]` (normalized first; the
/// identity when it is zero).
pub fn quaternion_to_matrix(q: [f32; 4]) -> [[f64; 3]; 3] {
    let norm = q.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>().sqrt();
    if norm.is_nan() || norm <= 1e-9 {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    }
    let [x, y, z, w] = q.map(|v| f64::from(v) / norm);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The row-major matrix R = Rz·Ry·Rx of XYZ Euler angles in degrees.
fn euler_xyz_to_matrix(degrees: [f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = degrees.map(f64::to_radians);
    let (sx, cx) = x.sin_cos();
    let (sy, cy) = y.sin_cos();
    let (sz, cz) = z.sin_cos();
    [
        [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
        [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
        [-sy, cy * sx, cy * cx],
    ]
}

fn triple(value: &Value) -> Option<[f64; 3]> {
    let list = value.as_array()?;
    (list.len() == 3).then_some(())?;
    Some([list[0].as_f64()?, list[1].as_f64()?, list[2].as_f64()?])
}

fn pair(value: &Value) -> Option<[f64; 2]> {
    let list = value.as_array()?;
    (list.len() == 2).then_some(())?;
    Some([list[0].as_f64()?, list[1].as_f64()?])
}

/// Points along one edge from `a` to `b` (sampled curves), `a` included, `b` left out.
fn edge_samples(a: [f64; 2], b: [f64; 2], curvature: Option<&Value>) -> Option<Vec<[f64; 2]>> {
    const STEPS: usize = 32;
    let along = [b[0] - a[0], b[1] - a[1]];
    let relative = |p: [f64; 2]| {
        [
            a[0] + along[0] * p[0] - along[1] * p[1],
            a[1] + along[1] * p[0] + along[0] * p[1],
        ]
    };
    let ts = (0..STEPS).map(|i| i as f64 / STEPS as f64);
    let bezier = |controls: Vec<[f64; 2]>| -> Vec<[f64; 2]> {
        let mut nodes = vec![a];
        nodes.extend(controls);
        nodes.push(b);
        ts.clone()
            .map(|t| {
                let mut level = nodes.clone();
                while level.len() > 1 {
                    level = level
                        .windows(2)
                        .map(|w| {
                            [
                                w[0][0] + t * (w[1][0] - w[0][0]),
                                w[0][1] + t * (w[1][1] - w[0][1]),
                            ]
                        })
                        .collect();
                }
                level[0]
            })
            .collect()
    };
    let Some(curvature) = curvature else {
        return Some(vec![a]);
    };
    if let Some(control) = pair(curvature) {
        return Some(bezier(vec![relative(control)]));
    }
    let params = curvature.get("params")?.as_array()?;
    match curvature.get("type")?.as_str()? {
        "quadratic" | "cubic" => Some(bezier(
            params
                .iter()
                .map(|p| pair(p).map(relative))
                .collect::<Option<Vec<_>>>()?,
        )),
        "circle" => {
            let radius = params.first()?.as_f64()?;
            let large = params.get(1)?.as_f64()? != 0.0;
            let right = params.get(2)?.as_f64()? != 0.0;
            let chord = along[0].hypot(along[1]);
            if chord <= 0.0 {
                return Some(vec![a]);
            }
            let radius = radius.abs().max(chord / 2.0);
            // The unit normal towards the bulge, and the circle's centre opposite it (small arc)
            // or beyond it (large arc).
            let left = [-along[1] / chord, along[0] / chord];
            let bulge = if right { [-left[0], -left[1]] } else { left };
            let depth = (radius * radius - chord * chord / 4.0).max(0.0).sqrt();
            let towards = if large { depth } else { -depth };
            let middle = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
            let centre = [
                middle[0] + bulge[0] * towards,
                middle[1] + bulge[1] * towards,
            ];
            let angle = |p: [f64; 2]| (p[1] - centre[1]).atan2(p[0] - centre[0]);
            let (start, end) = (angle(a), angle(b));
            let tau = std::f64::consts::TAU;
            // Counter-clockwise sweep from start to end, or clockwise: the one through the bulge.
            let ccw = (end - start).rem_euclid(tau);
            let apex = angle([centre[0] + bulge[0] * radius, centre[1] + bulge[1] * radius]);
            let sweep = if (apex - start).rem_euclid(tau) <= ccw {
                ccw
            } else {
                ccw - tau
            };
            Some(
                ts.map(|t| {
                    let phi = start + t * sweep;
                    [
                        centre[0] + radius * phi.cos(),
                        centre[1] + radius * phi.sin(),
                    ]
                })
                .collect(),
            )
        }
        _ => None,
    }
}

/// An edge's relative quadratic control point `(u, v)` (see the module docs).
fn relative_control(a: [f64; 2], b: [f64; 2], curvature: Option<&Value>) -> Option<[f64; 2]> {
    let Some(curvature) = curvature else {
        return Some([0.5, 0.0]);
    };
    if let Some(control) = pair(curvature) {
        return Some(control);
    }
    let params = curvature.get("params")?.as_array()?;
    match curvature.get("type")?.as_str()? {
        "quadratic" => pair(params.first()?),
        "cubic" => {
            let (c1, c2) = (pair(params.first()?)?, pair(params.get(1)?)?);
            Some([
                (3.0 * (c1[0] + c2[0]) - 1.0) / 4.0,
                3.0 * (c1[1] + c2[1]) / 4.0,
            ])
        }
        "circle" => {
            let radius = params.first()?.as_f64()?.abs();
            let large = params.get(1)?.as_f64()? != 0.0;
            let right = params.get(2)?.as_f64()? != 0.0;
            let chord = (b[0] - a[0]).hypot(b[1] - a[1]);
            if chord <= 0.0 {
                return Some([0.5, 0.0]);
            }
            let radius = radius.max(chord / 2.0);
            let depth = (radius * radius - chord * chord / 4.0).max(0.0).sqrt();
            let sagitta = if large {
                radius + depth
            } else {
                radius - depth
            };
            let side = if right { -1.0 } else { 1.0 };
            // The quadratic's midpoint (a + 2q + b) / 4 on the apex: v = 2 · sagitta / chord.
            Some([0.5, side * 2.0 * sagitta / chord])
        }
        _ => None,
    }
}

/// A panel's vertices in cm.
fn panel_vertices(panel: &Value, scale: f64) -> Option<Vec<[f64; 2]>> {
    panel
        .get("vertices")?
        .as_array()?
        .iter()
        .map(|v| pair(v).map(|p| p.map(|x| x * scale)))
        .collect()
}

/// A panel's first `max_edges` edges as `(dx, dy, u, v)`, the edge vector in cm.
fn panel_edges(panel: &Value, scale: f64, max_edges: usize) -> Option<Vec<[f64; 4]>> {
    let vertices = panel_vertices(panel, scale)?;
    panel
        .get("edges")?
        .as_array()?
        .iter()
        .take(max_edges)
        .map(|edge| {
            let ends = edge.get("endpoints")?.as_array()?;
            let index = |i: usize| -> Option<[f64; 2]> {
                vertices.get(ends.get(i)?.as_u64()? as usize).copied()
            };
            let (a, b) = (index(0)?, index(1)?);
            let [u, v] = relative_control(a, b, edge.get("curvature"))?;
            Some([b[0] - a[0], b[1] - a[1], u, v])
        })
        .collect()
}

/// The centre of a panel's 2D bounding box (cm, panel coordinates), curves included.
fn bounding_box_centre(panel: &Value, scale: f64) -> Option<[f64; 2]> {
    let vertices = panel_vertices(panel, scale)?;
    let mut low = [f64::INFINITY; 2];
    let mut high = [f64::NEG_INFINITY; 2];
    for edge in panel.get("edges")?.as_array()? {
        let ends = edge.get("endpoints")?.as_array()?;
        let index = |i: usize| -> Option<[f64; 2]> {
            vertices.get(ends.get(i)?.as_u64()? as usize).copied()
        };
        let (a, b) = (index(0)?, index(1)?);
        for point in edge_samples(a, b, edge.get("curvature"))?
            .into_iter()
            .chain([b])
        {
            for axis in 0..2 {
                low[axis] = low[axis].min(point[axis]);
                high[axis] = high[axis].max(point[axis]);
            }
        }
    }
    low[0]
        .is_finite()
        .then(|| [(low[0] + high[0]) / 2.0, (low[1] + high[1]) / 2.0])
}

/// A mask `channels × from × from` brought to `channels × to × to`: the first channel
/// (fill) averaged over each block, the others max-pooled.
fn resample_mask(values: &[f32], channels: usize, from: usize, to: usize) -> Vec<f32> {
    if from == to {
        return values[..channels * to * to].to_vec();
    }
    let factor = from / to;
    let mut out = vec![0.0f32; channels * to * to];
    for channel in 0..channels {
        for row in 0..to {
            for column in 0..to {
                let block = (0..factor).flat_map(|r| {
                    (0..factor).map(move |c| {
                        values[(channel * from + row * factor + r) * from + column * factor + c]
                    })
                });
                out[(channel * to + row) * to + column] = if channel == 0 {
                    block.sum::<f32>() / (factor * factor) as f32
                } else {
                    block.fold(0.0, f32::max)
                };
            }
        }
    }
    out
}

/// The item folders of split `name` (`train`, `valid`, `test_seen`, `test_unseen`) of the
/// dataset in `data_dir`, from `splits/<name>.txt` (one folder relative to `data_dir` a line).
pub fn split_items(data_dir: &Path, name: &str) -> Result<Vec<PathBuf>, LoadError> {
    let path = data_dir.join("splits").join(format!("{name}.txt"));
    let text = fs::read_to_string(&path).map_err(|e| LoadError::Io(path, e))?;
    Ok(text
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .map(|line| data_dir.join(line))
        .collect())
}

/// Every item of split `name` of the dataset in `data_dir`, loaded by [`load_example`].
pub fn load_split(
    data_dir: &Path,
    name: &str,
    config: &PersonalTailorConfig,
) -> Result<Vec<TrainingExample>, LoadError> {
    split_items(data_dir, name)?
        .iter()
        .map(|dir| load_example(dir, config))
        .collect()
}

/// The decoded `points.bin` of the item in `item_dir`.
fn read_points(item_dir: &Path) -> Result<PointsFile, LoadError> {
    let (bytes, path) = read(item_dir.join("points.bin"))?;
    decode_points(&bytes)
        .ok_or_else(|| LoadError::Format(path, "not a version-1 PTPC point file".into()))
}

/// The [`PointOrigins`] of the cloud that [`load_example`] takes from the item in `item_dir`
/// for a network of `config`: its centre and each point's slot.
pub fn load_point_origins(
    item_dir: &Path,
    config: &PersonalTailorConfig,
) -> Result<PointOrigins, LoadError> {
    let points = read_points(item_dir)?;
    let n = points.slots.len();
    let cloud = resample_points(&points.positions, config.points);
    let slots = (0..config.points)
        .map(|i| match n {
            0 => NO_SLOT,
            _ => points.slots[resampled_index(i, n, config.points)],
        })
        .collect();
    Ok(PointOrigins {
        centre: Normalization::fit(&cloud).centre,
        slots,
    })
}

/// Loads the dataset item in `item_dir` as a training example for a network of `config`; see
/// the module docs for what each part holds.
pub fn load_example(
    item_dir: &Path,
    config: &PersonalTailorConfig,
) -> Result<TrainingExample, LoadError> {
    let points = read_points(item_dir)?;
    let (bytes, path) = read(item_dir.join("masks.bin"))?;
    let masks = decode_masks(&bytes)
        .ok_or_else(|| LoadError::Format(path, "not a valid version-1 PTMK mask file".into()))?;
    let (meta, meta_path) = read_json(item_dir.join("meta.json"))?;
    let (pattern, pattern_path) = read_json(item_dir.join("pattern.json"))?;
    let names: Vec<&str> = meta
        .get("panels")
        .and_then(Value::as_array)
        .map(|list| list.iter().filter_map(Value::as_str).collect())
        .ok_or_else(|| LoadError::Format(meta_path, "no panel list".into()))?;
    let side = config.mask_size;
    let channels = config.mask_channels;
    if masks.height != masks.width
        || side == 0
        || masks.height % side != 0
        || channels > masks.channels
    {
        return Err(LoadError::MaskShape(format!(
            "{} channels of {}×{} cannot give {channels} of {side}×{side}",
            masks.channels, masks.height, masks.width
        )));
    }

    let cloud = resample_points(&points.positions, config.points);
    let normalization = Normalization::fit(&cloud);
    let unit = normalization.to_unit(&cloud);

    let scale = pattern
        .get("properties")
        .and_then(|p| p.get("units_in_meter"))
        .and_then(Value::as_f64)
        .map_or(1.0, |units| 100.0 / units);
    let panels = pattern.get("pattern").and_then(|p| p.get("panels"));
    let mut presence = vec![false; SLOT_COUNT];
    let mut slot_masks: Vec<Option<Vec<f32>>> = vec![None; SLOT_COUNT];
    let mut rotations = vec![0.0; SLOT_COUNT * 4];
    for slot in 0..SLOT_COUNT {
        rotations[slot * 4 + 3] = 1.0;
    }
    let mut translations = vec![0.0; SLOT_COUNT * 3];
    let max_edges = config.max_edges;
    let mut edges = vec![0.0f32; SLOT_COUNT * max_edges * 4];
    let mut edge_mask = vec![false; SLOT_COUNT * max_edges];
    let mut slot_of: Vec<(&str, usize)> = Vec::new();
    for mask in &masks.panels {
        let slot = mask.slot as usize;
        if slot >= SLOT_COUNT || presence[slot] {
            continue;
        }
        let format = |why: String| LoadError::Format(pattern_path.clone(), why);
        let name = names
            .get(mask.panel as usize)
            .ok_or_else(|| format(format!("no panel {} in meta.json", mask.panel)))?;
        let panel = panels
            .and_then(|p| p.get(*name))
            .ok_or_else(|| format(format!("no panel {name}")))?;
        let rotation = panel
            .get("rotation")
            .map_or(Some([0.0; 3]), triple)
            .ok_or_else(|| format(format!("panel {name}: bad rotation")))?;
        let translation = panel
            .get("translation")
            .map_or(Some([0.0; 3]), triple)
            .ok_or_else(|| format(format!("panel {name}: bad translation")))?;
        let centre = bounding_box_centre(panel, scale)
            .ok_or_else(|| format(format!("panel {name}: bad outline")))?;
        let matrix = euler_xyz_to_matrix(rotation);
        let position: [f32; 3] = [0, 1, 2].map(|i| {
            (matrix[i][0] * centre[0] + matrix[i][1] * centre[1] + translation[i] * scale) as f32
        });
        let loop_edges = panel_edges(panel, scale, max_edges)
            .ok_or_else(|| format(format!("panel {name}: bad edges")))?;
        for (edge, values) in loop_edges.iter().enumerate() {
            let at = (slot * max_edges + edge) * 4;
            edges[at] = (values[0] / f64::from(normalization.scale)) as f32;
            edges[at + 1] = (values[1] / f64::from(normalization.scale)) as f32;
            edges[at + 2] = values[2] as f32;
            edges[at + 3] = values[3] as f32;
            edge_mask[slot * max_edges + edge] = true;
        }
        slot_of.push((name, slot));
        presence[slot] = true;
        rotations[slot * 4..slot * 4 + 4].copy_from_slice(&euler_xyz_to_quaternion(rotation));
        translations[slot * 3..slot * 3 + 3]
            .copy_from_slice(&normalization.point_to_unit(position));
        slot_masks[slot] = Some(resample_mask(&mask.values, channels, masks.height, side));
    }
    let flat = |side: &Value| -> Option<usize> {
        let name = side.get("panel")?.as_str()?;
        let edge = side.get("edge")?.as_u64()? as usize;
        let &(_, slot) = slot_of.iter().find(|(n, _)| *n == name)?;
        (edge < max_edges).then_some(slot * max_edges + edge)
    };
    let stitches = pattern
        .get("pattern")
        .and_then(|p| p.get("stitches"))
        .and_then(Value::as_array)
        .map(|list| {
            list.iter()
                .filter_map(|stitch| {
                    let sides = stitch.as_array()?;
                    (sides.len() == 2).then_some(())?;
                    Some((flat(&sides[0])?, flat(&sides[1])?))
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(TrainingExample {
        points: unit,
        presence: presence.clone(),
        active: presence,
        use_sketch: vec![false; SLOT_COUNT],
        sketches: None,
        masks: slot_masks.into_iter().flatten().flatten().collect(),
        rotations,
        translations,
        outline: Some(ExampleOutline {
            edges,
            edge_mask,
            stitches,
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternions_follow_rz_ry_rx() {
        // Rz(180)·Rx(180) is a half turn about y.
        let q = euler_xyz_to_quaternion([180.0, 0.0, 180.0]);
        let expected = [0.0, 1.0, 0.0, 0.0];
        for (a, b) in q.iter().zip(expected) {
            assert!((a.abs() - b).abs() < 1e-6, "{q:?}");
        }
        // Compare a general rotation with the matrix.
        let angles = [30.0, -50.0, 70.0];
        let from_q = quaternion_to_matrix(euler_xyz_to_quaternion(angles));
        let m = euler_xyz_to_matrix(angles);
        for i in 0..3 {
            for j in 0..3 {
                assert!((m[i][j] - from_q[i][j]).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn points_are_resampled_evenly_or_cycled() {
        let points: Vec<f32> = (0..12).map(|v| v as f32).collect();
        assert_eq!(resample_points(&points, 2), vec![0., 1., 2., 6., 7., 8.]);
        assert_eq!(resample_points(&points, 5)[12..], [0., 1., 2.]);
    }

    #[test]
    fn curves_become_relative_quadratic_controls() {
        let (a, b) = ([-1.0, 0.0], [1.0, 0.0]);
        assert_eq!(relative_control(a, b, None), Some([0.5, 0.0]));
        let list = serde_json::json!([0.3, 0.2]);
        assert_eq!(relative_control(a, b, Some(&list)), Some([0.3, 0.2]));
        // A half circle to the right: apex 1 below the chord of 2, so v = -2 · 1 / 2.
        let arc = serde_json::json!({"type": "circle", "params": [1.0, 0, 1]});
        let [u, v] = relative_control(a, b, Some(&arc)).unwrap();
        assert!((u - 0.5).abs() < 1e-12 && (v + 1.0).abs() < 1e-9);
        // A cubic that is an elevated quadratic of control (0.5, 0.3) comes back to it.
        let cubic =
            serde_json::json!({"type": "cubic", "params": [[1.0 / 3.0, 0.2], [2.0 / 3.0, 0.2]]});
        let [u, v] = relative_control(a, b, Some(&cubic)).unwrap();
        assert!(
            (u - 0.5).abs() < 1e-12 && (v - 0.3).abs() < 1e-12,
            "{u} {v}"
        );
    }

    #[test]
    fn circle_edges_bulge_to_the_requested_side() {
        let arc = serde_json::json!({"type": "circle", "params": [1.0, 0, 0]});
        let samples = edge_samples([-1.0, 0.0], [1.0, 0.0], Some(&arc)).unwrap();
        // A half circle bulging left of (-1,0) → (1,0): upwards, to y = 1.
        let top = samples.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        assert!((top - 1.0).abs() < 1e-3, "{top}");
        let arc = serde_json::json!({"type": "circle", "params": [1.0, 0, 1]});
        let samples = edge_samples([-1.0, 0.0], [1.0, 0.0], Some(&arc)).unwrap();
        let bottom = samples.iter().map(|p| p[1]).fold(f64::MAX, f64::min);
        assert!((bottom + 1.0).abs() < 1e-3, "{bottom}");
    }
}
