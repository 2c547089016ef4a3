//! Mask → panel: trace the fill's outline, take the vertices from the corner channel, order
//! them along the outline and fit each piece between them with a line or a Bezier.

use kurbo::{Line, ParamCurveNearest, Point};

use super::Mask;
use super::contour::trace_outer_contour;
use super::corners::find_corners;
use super::fit::{fit_cubic, fit_quadratic, line_rms};
use crate::curve::{Curve, absolute_to_relative};
use crate::edge::Edge;
use crate::normalize::lower_left_edge;
use crate::panel::Panel;

/// Outline points this close to a vertex (pixels) are left out of the edge fits: the fill's
/// level line rounds corners.
const TRIM_PIXELS: f64 = 1.5;

/// An edge is straight when the outline stays this close to its chord (RMS, pixels).
const STRAIGHT_RMS_PIXELS: f64 = 0.2;

/// A curved edge is quadratic when one quadratic explains the outline this well (RMS, pixels)
/// or a cubic does not do clearly better; otherwise it is cubic.
const QUADRATIC_RMS_PIXELS: f64 = 0.2;

/// Why a mask could not be turned into a panel.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VectorizeError {
    /// The fill channel has too little inside to outline a panel.
    #[error("the mask holds no panel (its outline has {0} points)")]
    Empty(usize),
    /// The corner channel marks fewer than three vertices.
    #[error("the mask marks {0} vertices; a panel needs at least three")]
    TooFewCorners(usize),
}

/// The panel outlined by a mask, in the mask's canonical frame (see the module docs).
///
/// Vertices are the corner channel's peaks (see [`find_corners`]), ordered along the fill's
/// outline (see [`trace_outer_contour`]). The loop runs counter-clockwise from the vertex
/// nearest the lower left of the vertices' box, as [`crate::sampling::sample`] normalizes
/// loops; `vertices[k]` starts edge `k`. Each edge is the straight line, quadratic or cubic
/// Bezier that fits the outline between its vertices, the simplest that fits within a fraction
/// of a pixel. The panel has no 3D placement.
pub fn vectorize(mask: &Mask) -> Result<Panel, VectorizeError> {
    let contour = trace_outer_contour(mask);
    if contour.len() < 8 {
        return Err(VectorizeError::Empty(contour.len()));
    }
    let mut corners: Vec<(f64, Point)> = find_corners(mask)
        .into_iter()
        .map(|p| (contour_parameter(&contour, p), p))
        .collect();
    if corners.len() < 3 {
        return Err(VectorizeError::TooFewCorners(corners.len()));
    }
    corners.sort_by(|a, b| a.0.total_cmp(&b.0));
    let pixel = mask.frame.cm_per_pixel;
    let m = corners.len();
    let mut panel = Panel {
        vertices: corners.iter().map(|c| c.1).collect(),
        edges: (0..m)
            .map(|k| {
                let (from, to) = (corners[k], corners[(k + 1) % m]);
                let points = between(&contour, from, to, TRIM_PIXELS * pixel);
                Edge::new(k, (k + 1) % m, fit_edge(from.1, to.1, &points, pixel))
            })
            .collect(),
        rotation: [0.0; 3],
        translation: [0.0; 3],
        label: None,
    };
    let shift = lower_left_edge(&panel);
    panel.vertices.rotate_left(shift);
    panel.edges.rotate_left(shift);
    for (k, e) in panel.edges.iter_mut().enumerate() {
        e.endpoints = [k, (k + 1) % m];
    }
    Ok(panel)
}

/// The simplest curve from `start` to `end` that explains `points`.
fn fit_edge(start: Point, end: Point, points: &[Point], pixel: f64) -> Curve {
    if points.len() < 3 || line_rms(start, end, points) <= STRAIGHT_RMS_PIXELS * pixel {
        return Curve::Straight;
    }
    let (quad, quad_rms) = fit_quadratic(start, end, points);
    let quadratic = Curve::Quadratic {
        control: absolute_to_relative(start, end, quad.p1),
    };
    if quad_rms <= QUADRATIC_RMS_PIXELS * pixel || points.len() < 5 {
        return quadratic;
    }
    let (cubic, cubic_rms) = fit_cubic(start, end, points);
    if cubic_rms > 0.5 * quad_rms {
        return quadratic;
    }
    Curve::Cubic {
        control1: absolute_to_relative(start, end, cubic.p1),
        control2: absolute_to_relative(start, end, cubic.p2),
    }
}

/// Where `p` projects onto the closed polyline `contour`: segment index plus fraction.
fn contour_parameter(contour: &[Point], p: Point) -> f64 {
    let n = contour.len();
    (0..n)
        .map(|i| {
            let nearest = Line::new(contour[i], contour[(i + 1) % n]).nearest(p, 0.0);
            (nearest.distance_sq, i as f64 + nearest.t)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(0.0, |(_, t)| t)
}

/// The contour points after parameter `from.0` and before `to.0` (cyclic), leaving out those
/// within `trim` of either end point.
fn between(contour: &[Point], from: (f64, Point), to: (f64, Point), trim: f64) -> Vec<Point> {
    let n = contour.len();
    let (a, b) = (from.0.floor() as usize, to.0.floor() as usize);
    let span = if to.0 >= from.0 { b - a } else { b + n - a };
    (0..span)
        .map(|i| contour[(a + 1 + i) % n])
        .filter(|p| (*p - from.1).hypot() > trim && (*p - to.1).hypot() > trim)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mask::{CANONICAL_FRAME, Mask, rasterize};
    use crate::metrics::panel_l2;
    use crate::sampling::sample;
    use crate::templates::{GARMENT_TYPES, template};
    use proptest::prelude::*;

    fn centred(panel: &Panel) -> Panel {
        let c = panel.bounding_box().center().to_vec2();
        let mut p = panel.clone();
        p.vertices.iter_mut().for_each(|v| *v -= c);
        p
    }

    #[test]
    fn a_rectangle_comes_back_straight_from_its_lower_left_corner() {
        let p = Panel::rectangle(50.0, 30.0);
        let back = vectorize(&rasterize(&p)).unwrap();
        assert_eq!(back.edges.len(), 4);
        assert!(back.edges.iter().all(|e| e.curve == Curve::Straight));
        assert!(panel_l2(&back, &centred(&p)) < 0.02);
        assert!(back.signed_area() > 0.0);
        assert_eq!(lower_left_edge(&back), 0);
        assert!((back.vertices[0] - Point::new(-25.0, -15.0)).hypot() < 0.02);
    }

    #[test]
    fn collinear_vertices_are_kept() {
        let mut p = Panel::rectangle(60.0, 30.0);
        p = Panel::polygon(vec![
            p.vertices[0],
            Point::new(25.0, 0.0),
            p.vertices[1],
            p.vertices[2],
            Point::new(30.0, 30.0),
            p.vertices[3],
        ]);
        let back = vectorize(&rasterize(&p)).unwrap();
        assert_eq!(back.edges.len(), 6);
        assert!(panel_l2(&back, &centred(&p)) < 0.02);
    }

    #[test]
    fn curved_edges_come_back_curved_and_in_place() {
        let mut p = Panel::rectangle(60.0, 40.0);
        p.edges[2].curve = Curve::Quadratic {
            control: Point::new(0.3, 0.25),
        };
        p.edges[0].curve = Curve::Cubic {
            control1: Point::new(0.3, 0.15),
            control2: Point::new(0.7, -0.15),
        };
        let back = vectorize(&rasterize(&p)).unwrap();
        assert_eq!(back.edges.len(), 4);
        assert!(matches!(back.edges[0].curve, Curve::Cubic { .. }));
        assert!(matches!(back.edges[2].curve, Curve::Quadratic { .. }));
        assert!(back.edges[1].curve == Curve::Straight && back.edges[3].curve == Curve::Straight);
        // The curves trace the same outline: points of one are near the other.
        let s = CANONICAL_FRAME.cm_per_pixel;
        let truth = centred(&p);
        for k in [0, 2] {
            let (a, b) = (truth.edge_path(k), back.edge_path(k));
            let mut worst: f64 = 0.0;
            kurbo::flatten(a, 0.01, |el| {
                if let kurbo::PathEl::LineTo(q) = el {
                    let d = b
                        .segments()
                        .map(|seg| seg.nearest(q, 1e-6).distance_sq.sqrt())
                        .fold(f64::INFINITY, f64::min);
                    worst = worst.max(d);
                }
            });
            assert!(worst < 0.25 * s, "edge {k}: {worst} cm");
        }
    }

    #[test]
    fn every_garment_type_round_trips() {
        for name in GARMENT_TYPES {
            let t = template(name).unwrap();
            for (panel_name, panel) in &sample(&t, 3).unwrap().panels {
                let back = vectorize(&rasterize(panel)).unwrap();
                assert_eq!(back.edges.len(), panel.edges.len(), "{name}/{panel_name}");
                let l2 = panel_l2(&back, &centred(panel));
                assert!(l2 < 0.1, "{name}/{panel_name}: {l2} cm");
            }
        }
    }

    #[test]
    fn empty_masks_and_missing_corners_are_errors() {
        let mut m = Mask::empty(CANONICAL_FRAME);
        assert_eq!(vectorize(&m), Err(VectorizeError::Empty(0)));
        m.fill = rasterize(&Panel::rectangle(30.0, 30.0)).fill;
        assert_eq!(vectorize(&m), Err(VectorizeError::TooFewCorners(0)));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn random_quadrilaterals_with_a_bulge_round_trip(
            corners in proptest::collection::vec((-0.15..0.15f64, -0.15..0.15f64), 4),
            size in (20.0..120.0f64, 10.0..120.0f64),
            bulge in -0.2..0.2f64,
        ) {
            let base = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
            let mut p = Panel::polygon(
                base.iter()
                    .zip(&corners)
                    .map(|(b, d)| Point::new((b.0 + d.0) * size.0, (b.1 + d.1) * size.1))
                    .collect(),
            );
            p.edges[1].curve = Curve::Quadratic { control: Point::new(0.5, bulge) };
            let back = vectorize(&rasterize(&p)).unwrap();
            prop_assert_eq!(back.edges.len(), 4);
            prop_assert!(panel_l2(&back, &centred(&p)) < 0.05);
        }
    }
}
