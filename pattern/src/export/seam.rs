//! The seam-allowance (cut) line: the sewing line offset outwards, with mitred corners.

use kurbo::{Point, Vec2};

use crate::panel::Panel;

/// The default seam allowance in cm.
pub const DEFAULT_SEAM_ALLOWANCE_CM: f64 = 1.0;

/// The widest seam allowance an export draws, in cm.
pub const MAX_SEAM_ALLOWANCE_CM: f64 = 10.0;

/// Flattening tolerance (cm) of the sewing line before offsetting.
const FLATTEN_CM: f64 = 0.02;

/// A mitre longer than this many widths is cut off square (two points).
const MITRE_LIMIT: f64 = 4.0;

/// A requested seam allowance made usable: negative or not-a-number gives none, and it is
/// capped at [`MAX_SEAM_ALLOWANCE_CM`].
pub fn usable_seam_allowance(cm: f64) -> f64 {
    if cm > 0.0 {
        cm.min(MAX_SEAM_ALLOWANCE_CM)
    } else {
        0.0
    }
}

/// How close (cm) a flattened point must be to a panel vertex to count as that corner.
const CORNER_MATCH_CM: f64 = 1e-6;

/// One point of a flattened outline, with what it is (the turn and curve points of DXF-ASTM).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutlinePoint {
    /// Where it is, in panel coordinates (cm).
    pub at: Point,
    /// Whether it comes from a panel corner (a turn point) rather than from inside a curve.
    pub turn: bool,
}

/// The outline offset outwards by `width` cm, as a closed polygon in panel coordinates.
pub fn seam_allowance_outline(panel: &Panel, width: f64) -> Vec<Point> {
    seam_allowance_points(panel, width)
        .into_iter()
        .map(|p| p.at)
        .collect()
}

/// [`seam_allowance_outline`] with each point marked as a turn point (made from a panel corner)
/// or a curve point; `width` 0 gives the flattened sewing line, counter-clockwise.
pub fn seam_allowance_points(panel: &Panel, width: f64) -> Vec<OutlinePoint> {
    let mut points = panel.flatten(FLATTEN_CM);
    points.dedup_by(|a, b| (*a - *b).hypot() < 1e-9);
    if panel.signed_area() < 0.0 {
        points.reverse();
    }
    let turn = |p: Point| {
        panel
            .vertices
            .iter()
            .any(|v| (*v - p).hypot() < CORNER_MATCH_CM)
    };
    let n = points.len();
    if n < 3 || width == 0.0 {
        return points
            .into_iter()
            .map(|at| OutlinePoint { at, turn: turn(at) })
            .collect();
    }
    let outward = |i: usize| {
        let d = (points[(i + 1) % n] - points[i]).normalize();
        Vec2::new(d.y, -d.x)
    };
    let mut out = Vec::with_capacity(n);
    for (i, &corner) in points.iter().enumerate() {
        let (a, b) = (outward((i + n - 1) % n), outward(i));
        let bisector = a + b;
        let cos_half = (bisector.hypot() / 2.0).max(1e-9);
        let mitre = bisector.normalize() * (width / cos_half);
        let turn = turn(corner);
        if bisector.hypot() < 1e-9 || 1.0 / cos_half > MITRE_LIMIT {
            out.push(OutlinePoint {
                at: corner + a * width,
                turn,
            });
            out.push(OutlinePoint {
                at: corner + b * width,
                turn,
            });
        } else {
            out.push(OutlinePoint {
                at: corner + mitre,
                turn,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unusable_allowances_become_none_or_the_cap() {
        assert_eq!(usable_seam_allowance(f64::NAN), 0.0);
        assert_eq!(usable_seam_allowance(-1.0), 0.0);
        assert_eq!(usable_seam_allowance(1e9), MAX_SEAM_ALLOWANCE_CM);
        assert_eq!(usable_seam_allowance(1.5), 1.5);
    }

    #[test]
    fn square_allowance_has_mitred_corners() {
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ]);
        let out = seam_allowance_outline(&p, 1.0);
        assert_eq!(out.len(), 4);
        let near = |q: Point| out.iter().any(|p| (*p - q).hypot() < 1e-9);
        assert!(near(Point::new(-1.0, -1.0)));
        assert!(near(Point::new(11.0, 11.0)));
    }

    #[test]
    fn corners_are_turn_points_and_curve_insides_are_not() {
        let mut p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ]);
        p.edges[2].curve = crate::curve::Curve::Arc {
            radius: 6.0,
            large_arc: false,
            right: false,
        };
        for width in [0.0, 1.0] {
            let points = seam_allowance_points(&p, width);
            let turns = points.iter().filter(|q| q.turn).count();
            assert_eq!(turns, 4, "width {width}: one turn point per corner");
            assert!(points.len() > 8, "the arc adds curve points");
        }
    }

    #[test]
    fn allowance_grows_the_area_by_about_perimeter_times_width() {
        let mut p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(20.0, 0.0),
            Point::new(20.0, 10.0),
            Point::new(0.0, 10.0),
        ]);
        p.vertices.reverse();
        let out = seam_allowance_outline(&p, 1.5);
        let area = crate::geometry::polygon_signed_area(&out);
        let expected = 200.0 + 60.0 * 1.5 + 4.0 * 1.5 * 1.5;
        assert!((area - expected).abs() < 1e-6, "{area}");
    }
}
