//! From a sewing pattern to a cloth ready to sew: resample every edge (stitched pairs to the same
//! count), triangulate every panel, place it in 3D and pair the stitched boundary vertices.

use std::collections::HashMap;

use kurbo::Point;
use pattern::geometry::flatten_path;
use pattern::{Pattern, rotation};

use crate::cloth::Cloth;
use crate::resample::{FLATTEN_TOLERANCE, polyline_length, resample, segment_count};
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
    let mut sewn = Vec::with_capacity(pattern.stitches.len());
    for (s, stitch) in pattern.stitches.iter().enumerate() {
        let [a, b] = &stitch.sides;
        let (Some(va), Some(vb)) = (
            edge_vertices.get(&(a.panel.as_str(), a.edge)),
            edge_vertices.get(&(b.panel.as_str(), b.edge)),
        ) else {
            return Err(GarmentError::BadStitch(s));
        };
        sewn.push((va.as_slice(), vb.as_slice()));
    }
    let reversed = orient_stitches(&cloth.mesh.positions, &cloth.labels, &sewn);
    for (&(va, vb), rev) in sewn.iter().zip(reversed) {
        cloth.stitches.extend(pair_vertices(va, vb, rev));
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
                    flatten_path(&panel.edges[e].curve.path(s, t), FLATTEN_TOLERANCE)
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

/// How many of the least clear-cut stitches [`orient_stitches`] decides jointly.
const JOINT_STITCHES: usize = 10;

/// For each stitched edge pair, whether the second edge runs against the first. Each stitch
/// prefers the direction that puts its pairs closest in 3D, but where panels are placed far
/// from where they end up (a hood above the head) that guess can twist a seam, so the least
/// clear-cut stitches are decided jointly: the directions that glue the fewest distinct corners
/// of one panel together (a twisted seam glues, say, the back's neck point to its shoulder
/// point through the hood), then the closest.
fn orient_stitches(x: &[Vec3], labels: &[u16], sewn: &[(&[u32], &[u32])]) -> Vec<bool> {
    let cost = |a: &[u32], b: &[u32], rev: bool| -> f32 {
        a.iter()
            .enumerate()
            .map(|(i, &va)| {
                let vb = if rev { b[b.len() - 1 - i] } else { b[i] };
                (x[va as usize] - x[vb as usize]).length()
            })
            .sum()
    };
    let costs: Vec<[f32; 2]> = sewn
        .iter()
        .map(|&(a, b)| [cost(a, b, false), cost(a, b, true)])
        .collect();
    let mut reversed: Vec<bool> = costs.iter().map(|c| c[1] < c[0]).collect();
    let mut order: Vec<usize> = (0..sewn.len()).collect();
    let clarity = |c: &[f32; 2]| (c[0] - c[1]).abs() / (c[0] + c[1]).max(1e-6);
    order.sort_by(|&i, &j| clarity(&costs[i]).total_cmp(&clarity(&costs[j])));
    let open = &order[..order.len().min(JOINT_STITCHES)];
    let mut best = (usize::MAX, f32::INFINITY, 0u32);
    for choice in 0..1u32 << open.len() {
        let mut trial = reversed.clone();
        let mut total = 0.0;
        for (bit, &s) in open.iter().enumerate() {
            trial[s] = (choice >> bit) & 1 == 1;
            total += costs[s][usize::from(trial[s])];
        }
        let glued = glued_corners(labels, sewn, &trial);
        if (glued, total) < (best.0, best.1) {
            best = (glued, total, choice);
        }
    }
    for (bit, &s) in open.iter().enumerate() {
        reversed[s] = (best.2 >> bit) & 1 == 1;
    }
    reversed
}

/// How many distinct corners of one panel the stitches, in the given directions, glue together.
fn glued_corners(labels: &[u16], sewn: &[(&[u32], &[u32])], reversed: &[bool]) -> usize {
    let mut parent: HashMap<u32, u32> = HashMap::new();
    fn root(parent: &mut HashMap<u32, u32>, i: u32) -> u32 {
        let mut r = i;
        while let Some(&p) = parent.get(&r).filter(|&&p| p != r) {
            r = p;
        }
        parent.insert(i, r);
        r
    }
    for (&(a, b), &rev) in sewn.iter().zip(reversed) {
        let (b0, b1) = if rev {
            (b[b.len() - 1], b[0])
        } else {
            (b[0], b[b.len() - 1])
        };
        for (p, q) in [(a[0], b0), (a[a.len() - 1], b1)] {
            let (rp, rq) = (root(&mut parent, p), root(&mut parent, q));
            if rp != rq {
                parent.insert(rp.max(rq), rp.min(rq));
            }
        }
    }
    let corners: Vec<u32> = parent.keys().copied().collect();
    let mut classes: HashMap<(u32, u16), Vec<u32>> = HashMap::new();
    for c in corners {
        let r = root(&mut parent, c);
        classes.entry((r, labels[c as usize])).or_default().push(c);
    }
    classes.values().map(|c| c.len() - 1).sum()
}

/// Pair two stitched edges' vertices, the second edge backwards when `rev`.
fn pair_vertices(a: &[u32], b: &[u32], rev: bool) -> Vec<[u32; 2]> {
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
    fn hood_seams_are_not_twisted() {
        let hood = pattern::templates::template("tee_hood").unwrap();
        let cloth = build_cloth(&hood, 2.5).unwrap();
        let label = |name: &str| cloth.panel_names.iter().position(|n| n == name).unwrap() as u16;
        let (front, rhood) = (label("front"), label("Rhood"));
        let x = &cloth.mesh.positions;
        let v_point = (0..x.len())
            .filter(|&i| cloth.labels[i] == front)
            .filter(|&i| x[i].x.abs() < 0.5)
            .max_by(|&a, &b| x[a].y.total_cmp(&x[b].y))
            .unwrap() as u32;
        let partner = cloth
            .stitches
            .iter()
            .find_map(|&[a, b]| match () {
                _ if a == v_point => Some(b),
                _ if b == v_point => Some(a),
                _ => None,
            })
            .unwrap();
        assert!([rhood, label("Lhood")].contains(&cloth.labels[partner as usize]));
        let lowest_hood = (0..x.len())
            .filter(|&i| cloth.labels[i] == cloth.labels[partner as usize])
            .min_by(|&a, &b| x[a].y.total_cmp(&x[b].y))
            .unwrap();
        assert_eq!(
            partner as usize, lowest_hood,
            "the front's V-point is sewn to the hood's lowest point, not to its neck point"
        );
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
