//! Training examples from one item of the drape dataset (`tailor datagen`), read through the
//! formats' own readers: `points.bin` by [`drape::points_file`], `masks.bin` by
//! [`drape::masks_file`], `pattern.json` (the ground-truth pattern) by [`pattern::Pattern`], and
//! `meta.json` for the panel names in the order the two binary files index them.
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
//! - translations: the 3D position of each panel's 2D bounding-box centre (`R·[cx, cy, 0] + t`,
//!   the box of [`pattern::Panel::bounding_box`]), in the unit frame: masks are centred on that box (the pattern crate's canonical frame), so a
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

use drape::masks_file::{self, PatternMasks};
use drape::points_file::{self, LabelledCloud, NO_SLOT};
use kurbo::Point;
use model::SLOT_COUNT;
use model::network::PersonalTailorConfig;
use model::point_views::{strided_index, strided_view};
use model::unit_frame::Normalization;
use pattern::{Curve, Panel, Pattern, Quaternion};
use serde_json::Value;

use crate::batch::{ExampleOutline, TrainingExample};
use crate::transplant::PointOrigins;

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

fn read(path: PathBuf) -> Result<(Vec<u8>, PathBuf), LoadError> {
    match fs::read(&path) {
        Ok(bytes) => Ok((bytes, path)),
        Err(e) => Err(LoadError::Io(path, e)),
    }
}

/// `count` values of `points` (`n × 3`, flat) at evenly spaced indices, cycling when
/// `n < count`: the network's view 0 of the cloud.
pub fn resample_points(points: &[f32], count: usize) -> Vec<f32> {
    strided_view(points.as_chunks::<3>().0, count, 0)
}

/// The positions (cm) of a decoded point file, flat `n × 3`.
pub fn flat_positions(cloud: &LabelledCloud) -> Vec<f32> {
    cloud
        .cloud
        .points
        .iter()
        .flat_map(|p| p.to_array())
        .collect()
}

/// An edge's relative quadratic control point `(u, v)` (see the module docs) between `a`
/// and `b`.
fn relative_control(a: Point, b: Point, curve: &Curve) -> [f64; 2] {
    match *curve {
        Curve::Straight => [0.5, 0.0],
        Curve::Quadratic { control } => [control.x, control.y],
        Curve::Cubic { control1, control2 } => [
            (3.0 * (control1.x + control2.x) - 1.0) / 4.0,
            3.0 * (control1.y + control2.y) / 4.0,
        ],
        Curve::Arc {
            radius,
            large_arc,
            right,
        } => {
            let chord = (b - a).hypot();
            if chord <= 0.0 {
                return [0.5, 0.0];
            }
            let radius = radius.abs().max(chord / 2.0);
            let depth = (radius * radius - chord * chord / 4.0).max(0.0).sqrt();
            let sagitta = if large_arc {
                radius + depth
            } else {
                radius - depth
            };
            let side = if right { -1.0 } else { 1.0 };
            // The quadratic's midpoint (a + 2q + b) / 4 on the apex: v = 2 · sagitta / chord.
            [0.5, side * 2.0 * sagitta / chord]
        }
    }
}

/// A panel's first `max_edges` edges as `(dx, dy, u, v)`, the edge vector in cm.
fn panel_edges(panel: &Panel, max_edges: usize) -> Vec<[f64; 4]> {
    (0..panel.edges.len().min(max_edges))
        .map(|index| {
            let (a, b) = panel.edge_points(index);
            let [u, v] = relative_control(a, b, &panel.edges[index].curve);
            [b.x - a.x, b.y - a.y, u, v]
        })
        .collect()
}

/// A mask's channels (`from × from` each) brought to `to × to`: the first channel (fill)
/// averaged over each block, the others max-pooled; channel-major.
fn resample_mask(channels: &[Vec<f32>], from: usize, to: usize) -> Vec<f32> {
    if from == to {
        return channels.concat();
    }
    let factor = from / to;
    let mut out = Vec::with_capacity(channels.len() * to * to);
    for (channel, values) in channels.iter().enumerate() {
        for row in 0..to {
            for column in 0..to {
                let block = (0..factor).flat_map(|r| {
                    (0..factor)
                        .map(move |c| values[(row * factor + r) * from + column * factor + c])
                });
                out.push(if channel == 0 {
                    block.sum::<f32>() / (factor * factor) as f32
                } else {
                    block.fold(0.0, f32::max)
                });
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
pub fn read_points(item_dir: &Path) -> Result<LabelledCloud, LoadError> {
    let (bytes, path) = read(item_dir.join("points.bin"))?;
    points_file::decode(&bytes).map_err(|e| LoadError::Format(path, e.to_string()))
}

/// The decoded `masks.bin` of the item in `item_dir`.
fn read_masks(item_dir: &Path) -> Result<PatternMasks, LoadError> {
    let (bytes, path) = read(item_dir.join("masks.bin"))?;
    masks_file::decode(&bytes).map_err(|e| LoadError::Format(path, e.to_string()))
}

/// The panel names of `meta.json`, in the order `points.bin` and `masks.bin` index them.
fn read_panel_names(item_dir: &Path) -> Result<Vec<String>, LoadError> {
    let (bytes, path) = read(item_dir.join("meta.json"))?;
    let meta: Value =
        serde_json::from_slice(&bytes).map_err(|e| LoadError::Json(path.clone(), e))?;
    meta.get("panels")
        .and_then(Value::as_array)
        .map(|list| {
            list.iter()
                .filter_map(Value::as_str)
                .map(String::from)
                .collect()
        })
        .ok_or_else(|| LoadError::Format(path, "no panel list".into()))
}

/// The ground-truth `pattern.json` of the item in `item_dir`, in cm.
fn read_pattern(item_dir: &Path) -> Result<(Pattern, PathBuf), LoadError> {
    let (bytes, path) = read(item_dir.join("pattern.json"))?;
    let text = String::from_utf8_lossy(&bytes);
    match Pattern::from_json(&text) {
        Ok(pattern) => Ok((pattern, path)),
        Err(e) => Err(LoadError::Format(path, e.to_string())),
    }
}

/// The [`PointOrigins`] of the cloud that [`load_example`] takes from the item in `item_dir`
/// for a network of `config`: its centre and each point's slot.
pub fn load_point_origins(
    item_dir: &Path,
    config: &PersonalTailorConfig,
) -> Result<PointOrigins, LoadError> {
    let points = read_points(item_dir)?;
    let n = points.slots.len();
    let cloud = resample_points(&flat_positions(&points), config.points);
    let slots = (0..config.points)
        .map(|i| match n {
            0 => NO_SLOT,
            _ => points.slots[strided_index(i, n, config.points)],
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
    let masks = read_masks(item_dir)?;
    let names = read_panel_names(item_dir)?;
    let (pattern, pattern_path) = read_pattern(item_dir)?;
    let side = config.mask_size;
    let channels = config.mask_channels;
    let file_channels = masks.panels.first().map_or(0, |m| m.channels.len());
    if masks.height != masks.width
        || side == 0
        || masks.height % side != 0
        || channels > file_channels
    {
        return Err(LoadError::MaskShape(format!(
            "{file_channels} channels of {}×{} cannot give {channels} of {side}×{side}",
            masks.height, masks.width
        )));
    }

    let cloud = resample_points(&flat_positions(&points), config.points);
    let normalization = Normalization::fit(&cloud);
    let unit = normalization.to_unit(&cloud);

    let mut presence = vec![false; SLOT_COUNT];
    let mut slot_masks: Vec<Option<Vec<f32>>> = vec![None; SLOT_COUNT];
    let mut rotations = Quaternion::IDENTITY.to_xyzw().repeat(SLOT_COUNT);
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
        let panel = pattern
            .panel(name)
            .ok_or_else(|| format(format!("no panel {name}")))?;
        let position = panel
            .point_3d(panel.bounding_box().center())
            .map(|v| v as f32);
        for (edge, values) in panel_edges(panel, max_edges).iter().enumerate() {
            let at = (slot * max_edges + edge) * 4;
            edges[at] = (values[0] / f64::from(normalization.scale)) as f32;
            edges[at + 1] = (values[1] / f64::from(normalization.scale)) as f32;
            edges[at + 2] = values[2] as f32;
            edges[at + 3] = values[3] as f32;
            edge_mask[slot * max_edges + edge] = true;
        }
        slot_of.push((name, slot));
        presence[slot] = true;
        rotations[slot * 4..slot * 4 + 4]
            .copy_from_slice(&Quaternion::from_euler_xyz(panel.rotation).to_xyzw());
        translations[slot * 3..slot * 3 + 3]
            .copy_from_slice(&normalization.point_to_unit(position));
        slot_masks[slot] = Some(resample_mask(
            &mask.channels[..channels],
            masks.height,
            side,
        ));
    }
    let flat = |side: &pattern::StitchSide| -> Option<usize> {
        let &(_, slot) = slot_of.iter().find(|(n, _)| *n == side.panel)?;
        (side.edge < max_edges).then_some(slot * max_edges + side.edge)
    };
    let stitches = pattern
        .stitches
        .iter()
        .filter_map(|stitch| Some((flat(&stitch.sides[0])?, flat(&stitch.sides[1])?)))
        .collect();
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
    fn points_are_resampled_evenly_or_cycled() {
        let points: Vec<f32> = (0..12).map(|v| v as f32).collect();
        assert_eq!(resample_points(&points, 2), vec![0., 1., 2., 6., 7., 8.]);
        assert_eq!(resample_points(&points, 5)[12..], [0., 1., 2.]);
    }

    #[test]
    fn curves_become_relative_quadratic_controls() {
        let (a, b) = (Point::new(-1.0, 0.0), Point::new(1.0, 0.0));
        assert_eq!(relative_control(a, b, &Curve::Straight), [0.5, 0.0]);
        let quadratic = Curve::Quadratic {
            control: Point::new(0.3, 0.2),
        };
        assert_eq!(relative_control(a, b, &quadratic), [0.3, 0.2]);
        // A half circle to the right: apex 1 below the chord of 2, so v = -2 · 1 / 2.
        let arc = Curve::Arc {
            radius: 1.0,
            large_arc: false,
            right: true,
        };
        let [u, v] = relative_control(a, b, &arc);
        assert!((u - 0.5).abs() < 1e-12 && (v + 1.0).abs() < 1e-9);
        // A cubic that is an elevated quadratic of control (0.5, 0.3) comes back to it.
        let cubic = Curve::Cubic {
            control1: Point::new(1.0 / 3.0, 0.2),
            control2: Point::new(2.0 / 3.0, 0.2),
        };
        let [u, v] = relative_control(a, b, &cubic);
        assert!(
            (u - 0.5).abs() < 1e-12 && (v - 0.3).abs() < 1e-12,
            "{u} {v}"
        );
    }
}
