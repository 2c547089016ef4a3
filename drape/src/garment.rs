//! From a sewing pattern to a cloth ready to sew: resample every edge (stitched pairs to the same
//! count), triangulate every panel, place it in 3D and pair the stitched boundary vertices.

use std::collections::HashMap;

use kurbo::Point;
use pattern::{Pattern, rotation};

use crate::cloth::Cloth;
use crate::resample::{flatten, polyline_length, resample, segment_count};
use crate::triangulate::{TriangulateError, triangulate};
use crate::vec3::Vec3;

/// Why a pattern could not be turned into a cloth.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum GarmentError {
    /// A panel's outline could not be triangulated.
    #[error("panel {panel}: {source}")]
    Triangulation {
        /// The panel's name.
        panel: String,
        /// Why.
        source: TriangulateError,
    },
    /// A stitch names a panel or edge that does not exist.
    #[error("stitch {0} names a missing panel or edge")]
    BadStitch(usize),
    /// There are more panels than labels can hold.
    #[error("too many panels")]
    TooManyPanels,
}

/// The boundary vertices of one edge of a panel in the cloth, from its start to its end.
type EdgeVertices = Vec<u32>;

/// Build the flat, placed cloth of `pattern` with a target triangle edge of `edge` cm.
pub fn build_cloth(pattern: &Pattern, edge: f64) -> Result<Cloth, GarmentError> {
    let names = pattern.ordered_panel_names();
    if names.len() > u16::MAX as usize {
        return Err(GarmentError::TooManyPanels);
    }
    let lines = edge_lines(pattern, &names);
    let counts = segment_counts(pattern, &lines, edge);
    let mut cloth = Cloth {
        panel_names: names.iter().map(|n| n.to_string()).collect(),
        ..Cloth::default()
    };
    let mut edge_vertices: HashMap<(&str, usize), EdgeVertices> = HashMap::new();
    for (label, &name) in names.iter().enumerate() {
        let panel = &pattern.panels[name];
        let mut outline: Vec<[f64; 2]> = Vec::new();
        let mut starts = Vec::new();
        for (e, line) in lines[name].iter().enumerate() {
            starts.push(outline.len());
            let pts = resample(line, counts[&(name, e)]);
            outline.extend(pts[..pts.len() - 1].iter().map(|p| [p.x, p.y]));
        }
        let mesh = triangulate(&outline, edge).map_err(|source| GarmentError::Triangulation {
            panel: name.to_string(),
            source,
        })?;
        let base = cloth.mesh.positions.len() as u32;
        let r = rotation::euler_xyz_to_matrix(panel.rotation);
        let t = panel.translation;
        for v in &mesh.vertices {
            let p = rotation::apply(&r, [v[0], v[1], 0.0]);
            cloth.mesh.positions.push(Vec3::new(
                (p[0] + t[0]) as f32,
                (p[1] + t[1]) as f32,
                (p[2] + t[2]) as f32,
            ));
            cloth.labels.push(label as u16);
        }
        cloth
            .mesh
            .triangles
            .extend(mesh.triangles.iter().map(|tri| tri.map(|i| i + base)));
        let n = outline.len();
        for (e, &start) in starts.iter().enumerate() {
            let len = counts[&(name, e)];
            let ids = (0..=len).map(|k| base + ((start + k) % n) as u32).collect();
            edge_vertices.insert((name, e), ids);
        }
    }
    for (s, stitch) in pattern.stitches.iter().enumerate() {
        let [a, b] = &stitch.sides;
        let (Some(va), Some(vb)) = (
            edge_vertices.get(&(a.panel.as_str(), a.edge)),
            edge_vertices.get(&(b.panel.as_str(), b.edge)),
        ) else {
            return Err(GarmentError::BadStitch(s));
        };
        cloth
            .stitches
            .extend(pair_vertices(&cloth.mesh.positions, va, vb));
    }
    Ok(cloth)
}

/// Every panel's edges as flattened polylines in panel coordinates.
fn edge_lines<'a>(pattern: &'a Pattern, names: &[&'a str]) -> HashMap<&'a str, Vec<Vec<Point>>> {
    names
        .iter()
        .map(|&name| {
            let panel = &pattern.panels[name];
            let lines = (0..panel.edges.len())
                .map(|e| {
                    let (s, t) = panel.edge_points(e);
                    flatten(&panel.edges[e].curve.path(s, t))
                })
                .collect();
            (name, lines)
        })
        .collect()
}

/// Segments per edge: from its length, and the same for both edges of a stitch.
fn segment_counts<'a>(
    pattern: &'a Pattern,
    lines: &HashMap<&'a str, Vec<Vec<Point>>>,
    edge: f64,
) -> HashMap<(&'a str, usize), usize> {
    let mut counts: HashMap<(&str, usize), usize> = HashMap::new();
    for (&name, edges) in lines {
        for (e, line) in edges.iter().enumerate() {
            counts.insert((name, e), segment_count(polyline_length(line), edge));
        }
    }
    for stitch in &pattern.stitches {
        let [a, b] = &stitch.sides;
        let length = |panel: &str, e: usize| {
            lines
                .get(panel)
                .and_then(|l| l.get(e))
                .map(|l| polyline_length(l))
        };
        if let (Some(la), Some(lb)) = (length(&a.panel, a.edge), length(&b.panel, b.edge)) {
            let n = segment_count(0.5 * (la + lb), edge);
            for side in [a, b] {
                if let Some((key, _)) = counts.get_key_value(&(side.panel.as_str(), side.edge)) {
                    let key = *key;
                    counts.insert(key, n);
                }
            }
        }
    }
    counts
}

/// Pair two stitched edges' vertices, in the direction that puts the pairs closest in 3D.
fn pair_vertices(x: &[Vec3], a: &[u32], b: &[u32]) -> Vec<[u32; 2]> {
    let cost = |rev: bool| -> f32 {
        a.iter()
            .enumerate()
            .map(|(i, &va)| {
                let vb = if rev { b[b.len() - 1 - i] } else { b[i] };
                (x[va as usize] - x[vb as usize]).length()
            })
            .sum()
    };
    let rev = cost(true) < cost(false);
    a.iter()
        .enumerate()
        .map(|(i, &va)| [va, if rev { b[b.len() - 1 - i] } else { b[i] }])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::{Panel, Stitch, StitchSide};

    /// Two 20 × 30 cm rectangles facing each other 10 cm apart, sewn along both long sides.
    pub(crate) fn tube() -> Pattern {
        let rect = || {
            Panel::polygon(vec![
                Point::new(0.0, 0.0),
                Point::new(20.0, 0.0),
                Point::new(20.0, 30.0),
                Point::new(0.0, 30.0),
            ])
        };
        let mut front = rect();
        front.translation = [-10.0, 0.0, 5.0];
        let mut back = rect();
        back.rotation = [0.0, 180.0, 0.0];
        back.translation = [10.0, 0.0, -5.0];
        let mut p = Pattern::default();
        p.panels.insert("front".into(), front);
        p.panels.insert("back".into(), back);
        p.stitches = vec![
            Stitch::new(StitchSide::new("front", 1), StitchSide::new("back", 3)),
            Stitch::new(StitchSide::new("front", 3), StitchSide::new("back", 1)),
        ];
        p
    }

    #[test]
    fn stitched_edges_get_matching_vertices_paired_by_proximity() {
        let cloth = build_cloth(&tube(), 2.0).unwrap();
        assert_eq!(cloth.panel_names, vec!["back", "front"]);
        assert_eq!(
            cloth.stitches.len(),
            2 * 16,
            "30 cm edges get 15 segments, 16 vertices"
        );
        for &[a, b] in &cloth.stitches {
            let (pa, pb) = (
                cloth.mesh.positions[a as usize],
                cloth.mesh.positions[b as usize],
            );
            assert_ne!(cloth.labels[a as usize], cloth.labels[b as usize]);
            assert!((pa.y - pb.y).abs() < 1e-4, "paired at the same height");
            assert!((pa.x - pb.x).abs() < 1e-4 && (pa.z - pb.z).abs() > 9.9);
        }
    }

    #[test]
    fn panels_are_placed_by_rotation_and_translation() {
        let cloth = build_cloth(&tube(), 2.0).unwrap();
        let back = cloth.labels.iter().position(|&l| l == 0).unwrap();
        let front = cloth.labels.iter().position(|&l| l == 1).unwrap();
        assert_eq!(cloth.mesh.positions[front], Vec3::new(-10.0, 0.0, 5.0));
        let p = cloth.mesh.positions[back];
        assert!((p - Vec3::new(10.0, 0.0, -5.0)).length() < 1e-4, "{p:?}");
        assert!(cloth.labels.iter().all(|&l| l < 2));
    }

    #[test]
    fn sewing_the_tube_closes_it() {
        let cloth = build_cloth(&tube(), 2.0).unwrap();
        let mut sim = crate::solver::Simulation::new(&cloth);
        let p = crate::solver::SimParams {
            max_drape_frames: 0,
            ..Default::default()
        };
        let stats = sim.run(None, &p);
        assert!(stats.sewn, "gap {}", sim.max_stitch_gap());
    }
}
