//! Mask → panel: trace the contour, find the corners, place them where the neighbouring edges
//! meet, and fit each edge with a line or a quadratic Bezier.

use kurbo::Point;

use super::Mask;
use super::contour::trace_outer_contour;
use super::fit::{fit_line, fit_quadratic, intersect_lines};
use super::segment::{TRIM_PIXELS, find_corners, inner_points};
use crate::curve::{Curve, absolute_to_relative};
use crate::edge::Edge;
use crate::normalize::lower_left_edge;
use crate::panel::Panel;

/// Contour length (pixels) next to a corner used to estimate each side's direction.
const TANGENT_PIXELS: f64 = 5.0;

/// Sides meeting at less than this turn (degrees) keep the traced corner point.
const MIN_TURN_DEGREES: f64 = 12.0;

/// A refined corner may move at most this far (pixels) from the traced one.
const MAX_CORNER_SHIFT_PIXELS: f64 = 2.5;

/// An edge whose control point is nearer its chord than this (pixels) is straight.
const STRAIGHT_PIXELS: f64 = 0.35;

/// Why a mask could not be turned into a panel.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VectorizeError {
    /// The mask has too few pixels to outline a panel.
    #[error("the mask holds no panel (it has {0} contour points)")]
    Empty(usize),
}

/// The panel outlined by a mask, in the mask's canonical frame (see the module docs).
///
/// The loop runs counter-clockwise from the corner nearest the lower left, like
/// normalized templates; the panel has no 3D placement. Corners are where one quadratic
/// Bezier no longer explains the outline on both sides.
pub fn vectorize(mask: &Mask) -> Result<Panel, VectorizeError> {
    vectorize_outline(mask, None)
}

/// [`vectorize`] with a known number of edges (e.g. predicted per class slot): the outline is
/// cut at the `edge_count` strongest corners.
pub fn vectorize_with_edge_count(mask: &Mask, edge_count: usize) -> Result<Panel, VectorizeError> {
    vectorize_outline(mask, Some(edge_count))
}

fn vectorize_outline(mask: &Mask, edge_count: Option<usize>) -> Result<Panel, VectorizeError> {
    let contour = trace_outer_contour(mask);
    if contour.len() < 8 {
        return Err(VectorizeError::Empty(contour.len()));
    }
    let pixel = mask.frame.cm_per_pixel;
    let corner_ids = find_corners(&contour, pixel, edge_count);
    let corners: Vec<Point> = (0..corner_ids.len())
        .map(|k| refine_corner(&contour, &corner_ids, k, pixel))
        .collect();
    let m = corners.len();
    let edges = (0..m)
        .map(|k| {
            let (start, end) = (corners[k], corners[(k + 1) % m]);
            let points = inner_points(
                &contour,
                corner_ids[k],
                corner_ids[(k + 1) % m],
                TRIM_PIXELS * pixel,
            );
            let fit = fit_quadratic(start, end, &points);
            let control = absolute_to_relative(start, end, fit.curve.p1);
            let bulge = control.y.abs() * (end - start).hypot();
            let curve = if bulge < STRAIGHT_PIXELS * pixel {
                Curve::Straight
            } else {
                Curve::Quadratic { control }
            };
            Edge::new(k, (k + 1) % m, curve)
        })
        .collect();
    let mut panel = Panel {
        vertices: corners,
        edges,
        rotation: [0.0; 3],
        translation: [0.0; 3],
        label: None,
    };
    let shift = lower_left_edge(&panel);
    panel.edges.rotate_left(shift);
    Ok(panel)
}

/// Corner `k` moved to where lines fitted to its two sides meet, when they meet clearly.
fn refine_corner(contour: &[Point], ids: &[usize], k: usize, pixel: f64) -> Point {
    let n = contour.len();
    let m = ids.len();
    let here = contour[ids[k]];
    let side = |from: usize, to: usize, forward: bool| {
        let count = (to + n - from) % n;
        let reach = (TANGENT_PIXELS + TRIM_PIXELS) * pixel;
        let points: Vec<Point> = (1..count)
            .map(|i| {
                if forward {
                    contour[(from + i) % n]
                } else {
                    contour[(to + n - i) % n]
                }
            })
            .filter(|p| {
                let d = (*p - here).hypot();
                d > TRIM_PIXELS * pixel && d < reach
            })
            .collect();
        fit_line(&points)
    };
    let before = side(ids[(k + m - 1) % m], ids[k], false);
    let after = side(ids[k], ids[(k + 1) % m], true);
    let (Some(a), Some(b)) = (before, after) else {
        return here;
    };
    let turn = a.1.cross(b.1).atan2(a.1.dot(b.1)).abs().to_degrees();
    let turn = turn.min(180.0 - turn);
    if turn < MIN_TURN_DEGREES {
        return here;
    }
    match intersect_lines(a, b) {
        Some(p) if (p - here).hypot() < MAX_CORNER_SHIFT_PIXELS * pixel => p,
        _ => here,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mask::{Mask, rasterize};
    use crate::metrics::panel_l2;

    fn centred(panel: &Panel) -> Panel {
        let c = panel.bounding_box().center().to_vec2();
        let mut p = panel.clone();
        p.vertices.iter_mut().for_each(|v| *v -= c);
        p
    }

    #[test]
    fn a_rectangle_comes_back_with_four_corners_in_place() {
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(50.0, 0.0),
            Point::new(50.0, 30.0),
            Point::new(0.0, 30.0),
        ]);
        let back = vectorize(&rasterize(&p)).unwrap();
        assert_eq!(back.edges.len(), 4);
        assert!(panel_l2(&back, &centred(&p)) < 0.5);
        assert!(back.signed_area() > 0.0);
    }

    #[test]
    fn a_curved_edge_comes_back_curved() {
        let mut p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(60.0, 0.0),
            Point::new(60.0, 40.0),
            Point::new(0.0, 40.0),
        ]);
        p.edges[2].curve = Curve::Quadratic {
            control: Point::new(0.5, 0.3),
        };
        let back = vectorize(&rasterize(&p)).unwrap();
        assert_eq!(back.edges.len(), 4);
        assert!(
            back.edges
                .iter()
                .any(|e| matches!(e.curve, Curve::Quadratic { .. }))
        );
        assert!((back.area() - p.area()).abs() / p.area() < 0.03);
    }

    #[test]
    fn an_empty_mask_is_an_error() {
        let m = Mask::empty(crate::mask::CANONICAL_FRAME);
        assert_eq!(vectorize(&m), Err(VectorizeError::Empty(0)));
    }
}
