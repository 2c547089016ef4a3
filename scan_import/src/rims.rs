//! A garment's open rims (waist, hem, neck, cuffs): the edges of its surface that only one
//! triangle uses, once vertices at the same place are taken as one (a file often repeats a
//! vertex along a seam or a texture's edge). Waists, hems and leg openings hang level, so the
//! rims run across the vertical: how little they run along an axis says it is up when the
//! garment's spread cannot (a wide skirt is as deep as it is wide).

use std::collections::HashMap;

use glam::DVec3;

use crate::mesh::ScanMesh;

/// Vertices closer than this share of the box's diagonal are one.
const WELD_SHARE: f64 = 1e-5;

/// A rim counts when it is at least this share of the box's longest side long: a waist, a hem,
/// a neckline or a leg opening, not a hole the scanner left or a sleeve's cuff.
const MIN_RIM_SHARE: f64 = 0.3;

/// How far a mesh's rims run along each axis: the sum over its rim edges of the absolute value
/// of each coordinate of the edge (file units), and their total length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RimRun {
    /// Σ |Δx|, Σ |Δy|, Σ |Δz| over the rim edges.
    pub along: DVec3,
    /// The rims' total length.
    pub length: f64,
}

impl RimRun {
    /// No rim at all.
    const NONE: RimRun = RimRun {
        along: DVec3::ZERO,
        length: 0.0,
    };
}

/// How far the rims of `mesh` that go round the body run along each axis, or `None` when it
/// has none (a closed surface, small holes only) or no vertices.
pub fn rim_run(mesh: &ScanMesh) -> Option<RimRun> {
    let bounds = mesh.bounds()?;
    let diagonal = bounds
        .size()
        .iter()
        .map(|&s| f64::from(s).powi(2))
        .sum::<f64>()
        .sqrt();
    let cell = (diagonal * WELD_SHARE).max(f64::MIN_POSITIVE);
    // One id per place: positions rounded to the weld cell.
    let mut ids: HashMap<[i64; 3], u32> = HashMap::new();
    let welded: Vec<u32> = mesh
        .positions
        .iter()
        .map(|p| {
            let key = p.map(|c| (f64::from(c) / cell).round() as i64);
            let next = ids.len() as u32;
            *ids.entry(key).or_insert(next)
        })
        .collect();
    // How many triangles use each edge, by its welded ends (and the edge's own two vertices).
    let mut uses: HashMap<(u32, u32), (u32, [u32; 2])> = HashMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let (wa, wb) = (welded[a as usize], welded[b as usize]);
            if wa != wb {
                uses.entry((wa.min(wb), wa.max(wb)))
                    .or_insert((0, [a, b]))
                    .0 += 1;
            }
        }
    }
    // Rims are the connected groups of rim edges; only those long enough to go round the body
    // count (a scanner's holes and a cuff do not).
    let rim_edges: Vec<((u32, u32), [u32; 2])> = uses
        .into_iter()
        .filter(|(_, (count, _))| *count == 1)
        .map(|(welded_ends, (_, ends))| (welded_ends, ends))
        .collect();
    let mut parent: Vec<u32> = (0..ids.len() as u32).collect();
    for &((wa, wb), _) in &rim_edges {
        let (ra, rb) = (root(&mut parent, wa), root(&mut parent, wb));
        parent[ra as usize] = rb;
    }
    let position = |i: u32| DVec3::from_array(mesh.positions[i as usize].map(f64::from));
    let mut rims: HashMap<u32, RimRun> = HashMap::new();
    for &((wa, _), [a, b]) in &rim_edges {
        let d = position(b) - position(a);
        let rim = rims.entry(root(&mut parent, wa)).or_insert(RimRun::NONE);
        rim.along += d.abs();
        rim.length += d.length();
    }
    let largest = f64::from(bounds.longest_side());
    let mut run = RimRun::NONE;
    for rim in rims
        .values()
        .filter(|r| r.length >= MIN_RIM_SHARE * largest)
    {
        run.along += rim.along;
        run.length += rim.length;
    }
    (run.length > 0.0).then_some(run)
}

/// The root of `i`'s group, halving the path to it on the way.
fn root(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        parent[i as usize] = parent[parent[i as usize] as usize];
        i = parent[i as usize];
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An open tube of `around` × `rings` quads about the axis `axis` (0, 1 or 2), radius 30,
    /// length 60, with each quad's corners repeated (as files split vertices along seams).
    fn tube(axis: usize, rings: u32, around: u32) -> ScanMesh {
        let mut mesh = ScanMesh::default();
        for r in 0..rings {
            for k in 0..around {
                let corner = |r: u32, k: u32| {
                    let angle = std::f32::consts::TAU * k as f32 / around as f32;
                    let (s, c) = angle.sin_cos();
                    let mut p = [30.0 * c, 30.0 * s, 0.0];
                    p[2] = 60.0 * r as f32 / rings as f32;
                    // Put the tube's length along `axis`.
                    p.rotate_right((axis + 1) % 3);
                    p
                };
                let base = mesh.positions.len() as u32;
                mesh.positions.extend([
                    corner(r, k),
                    corner(r, k + 1),
                    corner(r + 1, k + 1),
                    corner(r + 1, k),
                ]);
                mesh.triangles
                    .extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
            }
        }
        mesh
    }

    #[test]
    fn a_tube_s_rims_run_round_its_axis_whatever_the_seams() {
        for axis in 0..3 {
            let run = rim_run(&tube(axis, 6, 24)).unwrap();
            // Two rims of 24 edges each, about 2π·30 cm round, level across the axis.
            let round = 2.0 * 24.0 * 2.0 * 30.0 * (std::f64::consts::PI / 24.0).sin();
            assert!((run.length - round).abs() < 1e-2, "{run:?}");
            assert!(run.along[axis] < 1e-3, "{axis}: {run:?}");
        }
    }

    #[test]
    fn a_tube_cut_open_along_its_length_runs_along_it_too() {
        let mut mesh = tube(1, 6, 24);
        let kept: Vec<[u32; 3]> = mesh
            .triangles
            .iter()
            .enumerate()
            .filter(|(i, _)| (i / 2) % 24 != 23)
            .map(|(_, t)| *t)
            .collect();
        mesh.triangles = kept;
        // The cut's two sides, 60 cm each, run along the axis.
        let run = rim_run(&mesh).unwrap();
        assert!((run.along.y - 120.0).abs() < 1e-2, "{run:?}");
    }

    #[test]
    fn short_rims_are_holes_not_openings() {
        // A 60 cm tube with rims 2π·30 cm round counts them; one 20 times thinner does not.
        let thin = tube(1, 6, 24);
        let mut thin_mesh = thin.clone();
        for p in &mut thin_mesh.positions {
            p[0] /= 20.0;
            p[2] /= 20.0;
        }
        assert!(rim_run(&thin).is_some());
        assert_eq!(rim_run(&thin_mesh), None);
    }

    #[test]
    fn a_closed_surface_has_no_rims() {
        let mut mesh = tube(1, 2, 8);
        // A second copy of every triangle, the other way round, uses each rim edge twice.
        let flipped: Vec<[u32; 3]> = mesh.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect();
        mesh.triangles.extend(flipped);
        assert_eq!(rim_run(&mesh), None);
        assert_eq!(rim_run(&ScanMesh::default()), None);
    }
}
