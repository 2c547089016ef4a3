//! A panel's outline fitted to a drawn silhouette, keeping its edges (so its stitches), and the
//! fidelity of an outline to a silhouette.
//!
//! The fit: the silhouette is taken as drawn, in cm in the panel's frame ([`fit_as_drawn`]), or,
//! when only its shape is known, centred on the panel's bounding box and scaled so that its
//! larger side is the panel's larger side ([`fit_to_silhouette`]: the panel keeps its size); it is
//! oriented as the panel's loop. Both loops are resampled by arc length and the silhouette turned (a
//! cyclic shift) to where it lies closest to the panel; each corner of the panel then moves to the
//! silhouette's point at the corner's share of the loop's length, and each edge follows the piece
//! of silhouette between its corners: straight where that piece is, else the cubic through its
//! points at a third and two thirds of its length.

use kurbo::{CubicBez, ParamCurve, Point, Rect, Vec2};

use crate::curve::{Curve, absolute_to_relative};
use crate::geometry::{
    points_bounds, polygon_iou_in, polygon_self_intersects, polygon_signed_area,
};
use crate::panel::Panel;

/// Points to which both loops are resampled for the turn and the corners' places.
const LOOP_SAMPLES: usize = 256;

/// A piece of silhouette whose points stray from their chord by less than this share of the
/// chord is drawn as a straight edge.
const STRAIGHT_SHARE: f64 = 0.02;

/// How far round the loop a corner looks for a sharp turn of the silhouette: this share of the
/// way to its nearer neighbour corner.
const CORNER_REACH: f64 = 0.45;

/// The least turn (degrees) of the silhouette that takes a corner.
const CORNER_TURN_DEGREES: f64 = 25.0;

/// The grid (cells a side) on which [`silhouette_iou`] compares two shapes.
const IOU_GRID: usize = 96;

/// Why a silhouette could not shape a panel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SketchFitError {
    /// Fewer than three distinct points, or no extent.
    TooSmall,
    /// The fitted outline would cross itself (the sketch crosses itself, or folds where the
    /// panel's corners fall).
    CrossesItself,
    /// An outline with known corners has another number of them than the panel has edges.
    OtherCorners {
        /// The panel's edges.
        edges: usize,
        /// The outline's corners.
        corners: usize,
    },
}

impl std::fmt::Display for SketchFitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SketchFitError::TooSmall => write!(f, "the sketch has no area to shape a panel with"),
            SketchFitError::CrossesItself => write!(
                f,
                "the panel drawn along the sketch would cross itself: draw one closed outline"
            ),
            SketchFitError::OtherCorners { edges, corners } => write!(
                f,
                "the outline has {corners} corners and the panel {edges} edges"
            ),
        }
    }
}

/// `panel` reshaped along the closed `silhouette` (any size and place: it is fitted to the
/// panel's bounding box), with the same vertices, edges and placement in 3D.
pub fn fit_to_silhouette(panel: &Panel, silhouette: &[Point]) -> Result<Panel, SketchFitError> {
    let mut sketch = usable_points(silhouette)?;
    // The silhouette in the panel's place and size.
    let extent = |r: Rect| r.width().max(r.height());
    let (sketch_box, panel_box) = (points_bounds(&sketch), points_bounds(&panel.flatten(0.05)));
    let scale = extent(panel_box) / extent(sketch_box);
    let (from, to) = (sketch_box.center(), panel_box.center());
    for p in &mut sketch {
        *p = to + (*p - from) * scale;
    }
    fit_in_place(panel, sketch)
}

/// `panel` reshaped along the closed `silhouette` as it lies, in cm in the panel's own frame
/// (drawn over the panel as a guide: its size and place count), with the same vertices, edges
/// and placement in 3D.
pub fn fit_as_drawn(panel: &Panel, silhouette: &[Point]) -> Result<Panel, SketchFitError> {
    fit_in_place(panel, usable_points(silhouette)?)
}

/// `panel` drawn along `outline` as it lies (cm, in the panel's frame), an outline whose
/// corners are known (`corners`: the index in `outline` where each of its edges starts, in loop
/// order): each of the panel's edges runs from one of those corners to the next, with the same
/// vertices, edges and placement in 3D. The panel's corners go to the outline's in the cyclic
/// order that puts them nearest where they are (the least sum of squared distances), each edge
/// follows its piece of outline as [`fit_as_drawn`]'s do. Refused when the counts differ or the
/// loops run opposite ways.
pub fn fit_to_corners(
    panel: &Panel,
    outline: &[Point],
    corners: &[usize],
) -> Result<Panel, SketchFitError> {
    let n = panel.edges.len();
    if corners.len() != n || corners.iter().any(|&c| c >= outline.len()) {
        return Err(SketchFitError::OtherCorners {
            edges: n,
            corners: corners.len(),
        });
    }
    if n < 3 || polygon_signed_area(outline).signum() != panel.signed_area().signum() {
        return Err(SketchFitError::TooSmall);
    }
    let starts: Vec<Point> = panel
        .edges
        .iter()
        .map(|e| panel.vertices[e.start()])
        .collect();
    let misfit = |shift: usize| -> f64 {
        (0..n)
            .map(|i| starts[i].distance_squared(outline[corners[(i + shift) % n]]))
            .sum()
    };
    let shift = (0..n)
        .min_by(|&a, &b| misfit(a).total_cmp(&misfit(b)))
        .unwrap_or(0);
    let outline_loop = LoopByLength::new(outline);
    let whole = outline_loop.walked[outline.len()].max(1e-12);
    let share = |k: usize| outline_loop.walked[k] / whole;
    let mut fitted = panel.clone();
    for i in 0..n {
        let (from, to) = (corners[(i + shift) % n], corners[(i + shift + 1) % n]);
        let (s0, span) = (share(from), (share(to) - share(from)).rem_euclid(1.0));
        fitted.vertices[panel.edges[i].start()] = outline[from];
        fitted.edges[i].curve = curve_along(|t| outline_loop.at(s0 + span * t));
    }
    let flat = fitted.flatten(0.05);
    if polygon_self_intersects(&flat) || polygon_signed_area(&flat).abs() < 1e-9 {
        return Err(SketchFitError::CrossesItself);
    }
    Ok(fitted)
}

/// The finite, distinct points of a silhouette, refused when they enclose no area.
fn usable_points(silhouette: &[Point]) -> Result<Vec<Point>, SketchFitError> {
    let mut sketch: Vec<Point> = silhouette
        .iter()
        .copied()
        .filter(|p| p.x.is_finite() && p.y.is_finite())
        .collect();
    sketch.dedup_by(|a, b| a.distance(*b) < 1e-9);
    let r = points_bounds(&sketch);
    if sketch.len() < 3
        || r.width().max(r.height()) < 1e-9
        || polygon_signed_area(&sketch).abs() < 1e-12
    {
        return Err(SketchFitError::TooSmall);
    }
    Ok(sketch)
}

/// `panel` drawn along `sketch`, a silhouette already in the panel's frame.
fn fit_in_place(panel: &Panel, mut sketch: Vec<Point>) -> Result<Panel, SketchFitError> {
    // 1. The silhouette going round the same way as the panel.
    if polygon_signed_area(&sketch).signum() != panel.signed_area().signum() {
        sketch.reverse();
    }
    // 2. Both loops by arc length, from the panel's first corner; the silhouette turned to fit.
    let (panel_samples, corner_shares) = panel_loop_by_length(panel);
    let sketch_loop = LoopByLength::new(&sketch);
    let misfit = |shift: f64| -> f64 {
        panel_samples
            .iter()
            .enumerate()
            .map(|(k, p)| {
                p.distance_squared(sketch_loop.at(k as f64 / LOOP_SAMPLES as f64 + shift))
            })
            .sum()
    };
    let shift = (0..LOOP_SAMPLES)
        .map(|s| s as f64 / LOOP_SAMPLES as f64)
        .map(|shift| (shift, misfit(shift)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0.0, |(shift, _)| shift);
    // 3. Each corner at its share of the turned silhouette, or at the sharpest turn of the
    // silhouette near there (where the drawer put a corner).
    let edge_count = panel.edges.len();
    let shares: Vec<f64> = (0..edge_count)
        .map(|i| {
            let here = corner_shares[i] + shift;
            let gap = |j: usize| (corner_shares[j] - corner_shares[i]).rem_euclid(1.0);
            let (next, previous) = (
                gap((i + 1) % edge_count),
                1.0 - gap((i + edge_count - 1) % edge_count),
            );
            let reach = CORNER_REACH * next.min(previous).min(0.5);
            sketch_loop.sharpest_turn_near(here, reach).unwrap_or(here)
        })
        .collect();
    // 4. Corners onto the silhouette, edges along it.
    let mut fitted = panel.clone();
    for (i, edge) in panel.edges.iter().enumerate() {
        fitted.vertices[edge.start()] = sketch_loop.at(shares[i]);
    }
    for (i, edge) in fitted.edges.iter_mut().enumerate() {
        let (s0, s1) = (shares[i], shares[(i + 1) % edge_count]);
        let span = (s1 - s0).rem_euclid(1.0);
        let span = if span == 0.0 { 1.0 } else { span };
        let at = |t: f64| sketch_loop.at(s0 + span * t);
        edge.curve = curve_along(at);
    }
    let outline = fitted.flatten(0.05);
    if polygon_self_intersects(&outline) || polygon_signed_area(&outline).abs() < 1e-9 {
        return Err(SketchFitError::CrossesItself);
    }
    Ok(fitted)
}

/// How well `panel`'s outline follows `silhouette`: the intersection over union of the two
/// shapes, each scaled to fill the unit square by its bounding box (so position and size do not
/// count, proportions do), on a 96 × 96 grid. 0 when either has no extent.
pub fn silhouette_iou(panel: &Panel, silhouette: &[Point]) -> f64 {
    shape_iou(&panel.flatten(0.05), silhouette)
}

/// [`silhouette_iou`] of two closed polygons.
pub fn shape_iou(outline: &[Point], silhouette: &[Point]) -> f64 {
    let unit = |points: &[Point]| -> Option<Vec<Point>> {
        let r = points_bounds(points);
        (points.len() >= 3 && r.width() > 1e-9 && r.height() > 1e-9).then(|| {
            points
                .iter()
                .map(|p| Point::new((p.x - r.x0) / r.width(), (p.y - r.y0) / r.height()))
                .collect()
        })
    };
    let (Some(a), Some(b)) = (unit(outline), unit(silhouette)) else {
        return 0.0;
    };
    polygon_iou_in(&a, &b, Rect::new(0.0, 0.0, 1.0, 1.0), IOU_GRID)
}

/// The closed polyline of a sketch given as stroke steps (`dx, dy, pen`, as the sketch encoder
/// reads them: each step moves from the previous point), y up.
pub fn silhouette_of_steps(steps: &[[f32; 3]]) -> Vec<Point> {
    let mut at = Point::ZERO;
    steps
        .iter()
        .map(|s| {
            at += Vec2::new(f64::from(s[0]), f64::from(s[1]));
            at
        })
        .collect()
}

/// The edge along the piece of silhouette `along(t)`, t from 0 to 1: straight where the piece
/// keeps to its chord, else the cubic through its points at t = 0, 1/3, 2/3 and 1.
fn curve_along(along: impl Fn(f64) -> Point) -> Curve {
    let (a, p1, p2, b) = (along(0.0), along(1.0 / 3.0), along(2.0 / 3.0), along(1.0));
    let chord = b - a;
    let length = chord.hypot();
    if length < 1e-9 {
        return Curve::Straight;
    }
    let stray = (1..16)
        .map(|k| {
            let p = along(k as f64 / 16.0);
            ((p - a).cross(chord) / length).abs()
        })
        .fold(0.0, f64::max);
    if stray < STRAIGHT_SHARE * length {
        return Curve::Straight;
    }
    // B(1/3) = (8a + 12c1 + 6c2 + b) / 27 and B(2/3) = (a + 6c1 + 12c2 + 8b) / 27, solved.
    let r1 = p1.to_vec2() * 27.0 - a.to_vec2() * 8.0 - b.to_vec2();
    let r2 = p2.to_vec2() * 27.0 - a.to_vec2() - b.to_vec2() * 8.0;
    let c1 = ((r1 * 2.0 - r2) / 18.0).to_point();
    let c2 = ((r2 * 2.0 - r1) / 18.0).to_point();
    debug_assert!(CubicBez::new(a, c1, c2, b).eval(1.0 / 3.0).distance(p1) < 1e-6);
    Curve::Cubic {
        control1: absolute_to_relative(a, b, c1),
        control2: absolute_to_relative(a, b, c2),
    }
}

/// The panel's loop resampled at [`LOOP_SAMPLES`] points by arc length from its first corner,
/// and each edge's start as a share of the loop's length.
fn panel_loop_by_length(panel: &Panel) -> (Vec<Point>, Vec<f64>) {
    let mut points = Vec::new();
    let mut corner_lengths = Vec::new();
    let mut walked = 0.0;
    for i in 0..panel.edges.len() {
        corner_lengths.push(walked);
        let flat = crate::geometry::flatten_path(&panel.edge_path(i), 0.02);
        for pair in flat.windows(2) {
            walked += pair[0].distance(pair[1]);
        }
        let keep = flat.len().saturating_sub(1);
        points.extend_from_slice(&flat[..keep]);
    }
    let whole = LoopByLength::new(&points);
    let samples = (0..LOOP_SAMPLES)
        .map(|k| whole.at(k as f64 / LOOP_SAMPLES as f64))
        .collect();
    let shares = corner_lengths
        .iter()
        .map(|l| l / walked.max(1e-12))
        .collect();
    (samples, shares)
}

/// A closed polyline read by the share of its length.
struct LoopByLength {
    points: Vec<Point>,
    /// The length walked to each point, from the first; the last entry is the whole loop.
    walked: Vec<f64>,
}

impl LoopByLength {
    fn new(points: &[Point]) -> LoopByLength {
        let mut walked = vec![0.0];
        for i in 0..points.len() {
            let next = points[(i + 1) % points.len()];
            walked.push(walked[i] + points[i].distance(next));
        }
        LoopByLength {
            points: points.to_vec(),
            walked,
        }
    }

    /// The share (within `reach` of `share`, either way) where the loop turns most sharply, if
    /// it turns there by [`CORNER_TURN_DEGREES`] or more; the turn at a point is measured over
    /// a hundredth of the loop's length each side.
    fn sharpest_turn_near(&self, share: f64, reach: f64) -> Option<f64> {
        const STEPS: usize = 48;
        let arm = 0.01;
        let turn = |at: f64| {
            let (before, here, after) = (self.at(at - arm), self.at(at), self.at(at + arm));
            let (a, b) = (here - before, after - here);
            a.cross(b).atan2(a.dot(b)).abs().to_degrees()
        };
        (0..=2 * STEPS)
            .map(|k| share + reach * (k as f64 / STEPS as f64 - 1.0))
            .map(|at| (at, turn(at)))
            .filter(|(_, t)| *t >= CORNER_TURN_DEGREES)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(at, _)| at)
    }

    /// The point at `share` of the length (any real number: the loop repeats).
    fn at(&self, share: f64) -> Point {
        let whole = *self.walked.last().unwrap_or(&0.0);
        if self.points.is_empty() || whole <= 0.0 {
            return self.points.first().copied().unwrap_or(Point::ZERO);
        }
        let target = share.rem_euclid(1.0) * whole;
        let i = self
            .walked
            .partition_point(|w| *w <= target)
            .saturating_sub(1)
            .min(self.points.len() - 1);
        let piece = self.walked[i + 1] - self.walked[i];
        let t = if piece > 0.0 {
            (target - self.walked[i]) / piece
        } else {
            0.0
        };
        self.points[i].lerp(self.points[(i + 1) % self.points.len()], t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A trapezoid narrow at the top, as a dense polyline drawn clockwise from the top.
    fn trapezoid() -> Vec<Point> {
        let corners = [(4.0, 10.0), (6.0, 10.0), (9.0, 0.0), (1.0, 0.0)];
        let mut out = Vec::new();
        for i in 0..4 {
            let (a, b) = (corners[i], corners[(i + 1) % 4]);
            for k in 0..10 {
                let t = k as f64 / 10.0;
                out.push(Point::new(a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t));
            }
        }
        out
    }

    #[test]
    fn a_rectangle_sketched_as_a_trapezoid_becomes_one_and_keeps_its_size_and_edges() {
        let panel = Panel::rectangle(40.0, 60.0);
        let sketch = trapezoid();
        let before = silhouette_iou(&panel, &sketch);
        let fitted = fit_to_silhouette(&panel, &sketch).unwrap();
        let after = silhouette_iou(&fitted, &sketch);
        assert!(
            before < 0.75 && after > 0.95,
            "IoU {before:.3} -> {after:.3}"
        );
        assert_eq!(fitted.edges.len(), 4);
        let r = fitted.bounding_box();
        assert!((r.height() - 60.0).abs() < 0.5, "{r:?}");
        assert!(fitted.edges.iter().all(|e| e.curve == Curve::Straight));
    }

    #[test]
    fn an_outline_with_known_corners_puts_each_corner_on_the_nearest_one_and_bends_an_edge_along_its_arc()
     {
        // A 40 × 60 rectangle from the origin; the outline: a 30 × 50 box whose top bulges
        // (a half circle of radius 15 sampled in 12 steps), counter-clockwise from its top right
        // corner, so the panel's first corner goes to the outline's second.
        let mut outline = vec![Point::new(35.0, 55.0)];
        outline.extend((1..12).map(|k| {
            let a = std::f64::consts::PI * k as f64 / 12.0;
            Point::new(20.0 + 15.0 * a.cos(), 55.0 + 15.0 * a.sin())
        }));
        outline.extend([
            Point::new(5.0, 55.0),
            Point::new(5.0, 5.0),
            Point::new(35.0, 5.0),
        ]);
        let corners = [0, 12, 13, 14];
        let panel = Panel::rectangle(40.0, 60.0);
        let fitted = fit_to_corners(&panel, &outline, &corners).unwrap();
        let at = |v: usize| fitted.vertices[v];
        assert_eq!(
            [at(0), at(1), at(2), at(3)],
            [(5.0, 5.0), (35.0, 5.0), (35.0, 55.0), (5.0, 55.0)].map(|(x, y)| Point::new(x, y))
        );
        assert_eq!(fitted.edges[0].curve, Curve::Straight);
        assert!(matches!(fitted.edges[2].curve, Curve::Cubic { .. }));
        // The top edge's middle on the arc's top, 15 cm above the corners.
        let top = crate::geometry::flatten_path(&fitted.edge_path(2), 0.01);
        let highest = top.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        assert!((highest - 70.0).abs() < 0.5, "{highest}");
        assert_eq!(
            fit_to_corners(&panel, &outline, &[0, 12, 13]),
            Err(SketchFitError::OtherCorners {
                edges: 4,
                corners: 3
            })
        );
    }

    #[test]
    fn a_rounded_sketch_bends_the_edges_and_a_crossed_one_is_refused() {
        let panel = Panel::rectangle(30.0, 30.0);
        let circle: Vec<Point> = (0..64)
            .map(|k| {
                let a = k as f64 / 64.0 * std::f64::consts::TAU;
                Point::new(a.cos(), a.sin())
            })
            .collect();
        let fitted = fit_to_silhouette(&panel, &circle).unwrap();
        assert!(silhouette_iou(&fitted, &circle) > 0.95);
        assert!(
            fitted
                .edges
                .iter()
                .all(|e| matches!(e.curve, Curve::Cubic { .. }))
        );
        let bow_tie =
            [(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)].map(|(x, y)| Point::new(x, y));
        assert!(fit_to_silhouette(&panel, &bow_tie).is_err());
        assert_eq!(
            fit_to_silhouette(&panel, &[Point::ZERO, Point::new(1.0, 0.0)]),
            Err(SketchFitError::TooSmall)
        );
    }

    #[test]
    fn a_sketch_drawn_over_the_panel_keeps_its_size_and_place() {
        // The 40 x 60 rectangle from the origin, drawn half as long again upwards.
        let panel = Panel::rectangle(40.0, 60.0);
        let drawn: Vec<Point> = [(0.0, 0.0), (40.0, 0.0), (40.0, 90.0), (0.0, 90.0)]
            .map(|(x, y)| Point::new(x, y))
            .to_vec();
        let fitted = fit_as_drawn(&panel, &drawn).unwrap();
        let r = fitted.bounding_box();
        for (got, want) in [(r.x0, 0.0), (r.y0, 0.0), (r.x1, 40.0), (r.y1, 90.0)] {
            assert!((got - want).abs() < 0.5, "{r:?}");
        }
        assert_eq!(fitted.edges.len(), 4);
        // Shape only, the same drawing keeps the panel's 60 cm.
        let shaped = fit_to_silhouette(&panel, &drawn).unwrap().bounding_box();
        assert!((shaped.height() - 60.0).abs() < 0.5, "{shaped:?}");
        assert!(
            (shaped.width() - 40.0 * 60.0 / 90.0).abs() < 0.5,
            "{shaped:?}"
        );
    }

    #[test]
    fn steps_walk_back_to_the_drawn_points() {
        let steps = [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [-0.5, 0.0, 1.0]];
        let points = silhouette_of_steps(&steps);
        assert_eq!(points[1], Point::new(0.5, 0.5));
        assert_eq!(points[2], Point::new(0.0, 0.5));
    }
}
