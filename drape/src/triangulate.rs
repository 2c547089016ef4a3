//! Near-uniform triangulation of a 2D polygon: a hexagonal lattice inside a resampled boundary,
//! joined by spade's constrained Delaunay triangulation and refined.

use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};

/// A triangulated 2D polygon; its first `boundary` vertices are the input outline, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonMesh {
    /// Vertex positions (cm): the boundary first, then the interior points.
    pub vertices: Vec<[f64; 2]>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
    /// How many leading vertices are the boundary.
    pub boundary: usize,
}

/// Why a polygon could not be triangulated.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TriangulateError {
    /// The outline has fewer than three distinct points.
    #[error("outline has fewer than 3 points")]
    TooFewPoints,
    /// Two outline points coincide or outline segments cross.
    #[error("outline intersects itself")]
    SelfIntersecting,
    /// A coordinate is not finite.
    #[error("outline has a non-finite coordinate")]
    NonFinite,
}

/// Triangulate the closed outline `boundary` (no repeated end point) with interior points spaced
/// about `edge` cm apart; boundary points are kept exactly and no new ones are added on it.
pub fn triangulate(boundary: &[[f64; 2]], edge: f64) -> Result<PolygonMesh, TriangulateError> {
    let n = boundary.len();
    if n < 3 {
        return Err(TriangulateError::TooFewPoints);
    }
    if boundary.iter().flatten().any(|c| !c.is_finite()) {
        return Err(TriangulateError::NonFinite);
    }
    let mut points: Vec<Point2<f64>> = boundary.iter().map(|p| Point2::new(p[0], p[1])).collect();
    points.extend(
        hex_lattice(boundary, edge)
            .into_iter()
            .map(|p| Point2::new(p[0], p[1])),
    );
    let total = points.len();
    let constraints: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let mut conflict = false;
    let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
        ConstrainedDelaunayTriangulation::try_bulk_load_cdt(points, constraints, |_| {
            conflict = true
        })
        .map_err(|_| TriangulateError::NonFinite)?;
    if conflict || cdt.num_vertices() != total {
        return Err(TriangulateError::SelfIntersecting);
    }
    let ideal_area = 3f64.sqrt() / 4.0 * edge * edge;
    let result = cdt.refine(
        RefinementParameters::<f64>::new()
            .exclude_outer_faces(true)
            .keep_constraint_edges()
            .with_angle_limit(AngleLimit::from_deg(25.0))
            .with_max_allowed_area(1.8 * ideal_area)
            .with_min_required_area(0.2 * ideal_area)
            .with_max_additional_vertices(total),
    );
    let excluded: std::collections::HashSet<_> = result.excluded_faces.into_iter().collect();
    let vertices: Vec<[f64; 2]> = cdt
        .vertices()
        .map(|v| [v.position().x, v.position().y])
        .collect();
    let triangles = cdt
        .inner_faces()
        .filter(|f| !excluded.contains(&f.fix()))
        .map(|f| f.vertices().map(|v| v.fix().index() as u32))
        .collect();
    Ok(PolygonMesh {
        vertices,
        triangles,
        boundary: n,
    })
}

/// Points of a hexagonal lattice of spacing `edge` inside `outline`, at least `0.55 * edge` from it.
fn hex_lattice(outline: &[[f64; 2]], edge: f64) -> Vec<[f64; 2]> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in outline {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let row = edge * 3f64.sqrt() / 2.0;
    let clearance = 0.55 * edge;
    let mut out = Vec::new();
    let mut y = lo[1] + 0.5 * row;
    let mut r = 0;
    while y < hi[1] {
        let mut x = lo[0] + if r % 2 == 0 { 0.5 * edge } else { edge };
        while x < hi[0] {
            let p = [x, y];
            if inside(outline, p) && distance_to_outline(outline, p) >= clearance {
                out.push(p);
            }
            x += edge;
        }
        y += row;
        r += 1;
    }
    out
}

/// Whether `p` lies inside the closed polygon `poly` (even-odd rule).
pub fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inside = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
        {
            inside = !inside;
        }
        j = i;
    }
    inside
}

fn distance_to_outline(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    (0..poly.len())
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let len2 = ex * ex + ey * ey;
            let t = if len2 > 0.0 {
                (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            ((a[0] + t * ex - p[0]).powi(2) + (a[1] + t * ey - p[1]).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resampled_rect(w: f64, h: f64, step: f64) -> Vec<[f64; 2]> {
        let corners = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]];
        let mut out = Vec::new();
        for i in 0..4 {
            let (a, b): ([f64; 2], [f64; 2]) = (corners[i], corners[(i + 1) % 4]);
            let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            let n = (len / step).round() as usize;
            for k in 0..n {
                let t = k as f64 / n as f64;
                out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
        }
        out
    }

    fn area(m: &PolygonMesh, t: &[u32; 3]) -> f64 {
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    }

    #[test]
    fn covers_the_polygon_with_near_uniform_ccw_triangles() {
        let outline = resampled_rect(40.0, 30.0, 2.0);
        let m = triangulate(&outline, 2.0).unwrap();
        assert_eq!(&m.vertices[..m.boundary], &outline[..]);
        let total: f64 = m.triangles.iter().map(|t| area(&m, t)).sum();
        assert!((total - 1200.0).abs() < 1e-6, "area {total}");
        assert!(m.triangles.iter().all(|t| area(&m, t) > 0.0));
        let mut lengths = Vec::new();
        for t in &m.triangles {
            for k in 0..3 {
                let (a, b) = (
                    m.vertices[t[k] as usize],
                    m.vertices[t[(k + 1) % 3] as usize],
                );
                lengths.push(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt());
            }
        }
        let mean = lengths.iter().sum::<f64>() / lengths.len() as f64;
        assert!((mean - 2.0).abs() < 0.25, "mean edge {mean}");
        assert!(lengths.iter().all(|&l| l > 0.6 && l < 3.6), "edge range");
    }

    #[test]
    fn boundary_is_never_split_and_concave_parts_stay_empty() {
        let outline = vec![
            [0.0, 0.0],
            [20.0, 0.0],
            [20.0, 20.0],
            [10.0, 5.0],
            [0.0, 20.0],
        ];
        let m = triangulate(&outline, 2.0).unwrap();
        assert_eq!(m.boundary, 5);
        let total: f64 = m.triangles.iter().map(|t| area(&m, t)).sum();
        assert!(
            (total - 250.0).abs() < 1e-6,
            "the notch is not filled: {total}"
        );
        for v in &m.vertices[5..] {
            assert!(inside(&outline, *v));
        }
    }

    #[test]
    fn rejects_bad_outlines() {
        assert_eq!(
            triangulate(&[[0.0, 0.0], [1.0, 0.0]], 1.0),
            Err(TriangulateError::TooFewPoints)
        );
        let bow = [[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
        assert_eq!(
            triangulate(&bow, 1.0),
            Err(TriangulateError::SelfIntersecting)
        );
        let nan = [[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]];
        assert_eq!(triangulate(&nan, 1.0), Err(TriangulateError::NonFinite));
    }
}
