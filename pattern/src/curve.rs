//! How an edge bends between its two endpoints.

use kurbo::{Arc, BezPath, CubicBez, Point, QuadBez, Vec2};

/// The accuracy (cm) used when circular arcs are turned into cubic Beziers.
pub const ARC_ACCURACY: f64 = 1e-4;

/// The shape of an edge between its start and end vertex.
///
/// Control points are *relative* to the edge (FACTS §4): a point `[cx, cy]` sits at
/// `start + cx·(end - start) + cy·perp`, with `perp` the edge vector turned 90° left.
#[derive(Clone, Debug, PartialEq)]
pub enum Curve {
    /// A straight segment.
    Straight,
    /// A quadratic Bezier with one relative control point.
    Quadratic {
        /// The relative control point.
        control: Point,
    },
    /// A cubic Bezier with two relative control points.
    Cubic {
        /// The relative control point next to the start.
        control1: Point,
        /// The relative control point next to the end.
        control2: Point,
    },
    /// A circular arc (GarmentCode's `circle`).
    Arc {
        /// The radius in cm.
        radius: f64,
        /// Whether the arc takes the long way round (more than half a circle).
        large_arc: bool,
        /// Whether the arc bulges to the right of the direction start → end.
        right: bool,
    },
}

/// Turns a relative point into panel coordinates for the edge `start` → `end`.
pub fn relative_to_absolute(start: Point, end: Point, relative: Point) -> Point {
    let along = end - start;
    let perp = Vec2::new(-along.y, along.x);
    start + along * relative.x + perp * relative.y
}

/// Turns a point in panel coordinates into the relative frame of the edge `start` → `end`.
pub fn absolute_to_relative(start: Point, end: Point, absolute: Point) -> Point {
    let along = end - start;
    let offset = absolute - start;
    let len2 = along.hypot2();
    Point::new(along.dot(offset) / len2, along.cross(offset) / len2)
}

impl Curve {
    /// The curve between `start` and `end` as an open path in panel coordinates.
    pub fn path(&self, start: Point, end: Point) -> BezPath {
        let mut path = BezPath::new();
        path.move_to(start);
        match *self {
            Curve::Straight => path.line_to(end),
            Curve::Quadratic { control } => {
                let quad = QuadBez::new(start, relative_to_absolute(start, end, control), end);
                path.quad_to(quad.p1, quad.p2);
            }
            Curve::Cubic { control1, control2 } => {
                let cubic = CubicBez::new(
                    start,
                    relative_to_absolute(start, end, control1),
                    relative_to_absolute(start, end, control2),
                    end,
                );
                path.curve_to(cubic.p1, cubic.p2, cubic.p3);
            }
            Curve::Arc {
                radius,
                large_arc,
                right,
            } => match circular_arc(start, end, radius, large_arc, right) {
                Some(arc) => {
                    let mut first = true;
                    arc.to_cubic_beziers(ARC_ACCURACY, |p1, p2, p3| {
                        first = false;
                        path.curve_to(p1, p2, p3);
                    });
                    if first {
                        path.line_to(end);
                    }
                    fix_last_point(&mut path, end);
                }
                None => path.line_to(end),
            },
        }
        path
    }

    /// The same curve traversed from `end` to `start`.
    pub fn reversed(&self) -> Curve {
        match *self {
            Curve::Straight => Curve::Straight,
            Curve::Quadratic { control } => Curve::Quadratic {
                control: Point::new(1.0 - control.x, -control.y),
            },
            Curve::Cubic { control1, control2 } => Curve::Cubic {
                control1: Point::new(1.0 - control2.x, -control2.y),
                control2: Point::new(1.0 - control1.x, -control1.y),
            },
            Curve::Arc {
                radius,
                large_arc,
                right,
            } => Curve::Arc {
                radius,
                large_arc,
                right: !right,
            },
        }
    }

    /// The same curve after the panel is mirrored (which swaps left and right of the edge).
    pub fn mirrored(&self) -> Curve {
        match *self {
            Curve::Straight => Curve::Straight,
            Curve::Quadratic { control } => Curve::Quadratic {
                control: Point::new(control.x, -control.y),
            },
            Curve::Cubic { control1, control2 } => Curve::Cubic {
                control1: Point::new(control1.x, -control1.y),
                control2: Point::new(control2.x, -control2.y),
            },
            Curve::Arc {
                radius,
                large_arc,
                right,
            } => Curve::Arc {
                radius,
                large_arc,
                right: !right,
            },
        }
    }
}

/// Snaps the path's final point exactly onto `end` (arc approximation leaves rounding error).
fn fix_last_point(path: &mut BezPath, end: Point) {
    if let Some(kurbo::PathEl::CurveTo(p1, p2, _)) = path.elements().last().copied() {
        path.pop();
        path.curve_to(p1, p2, end);
    }
}

/// The kurbo arc through `start` and `end` with the given radius and flags, if it exists.
fn circular_arc(
    start: Point,
    end: Point,
    radius: f64,
    large_arc: bool,
    right: bool,
) -> Option<Arc> {
    let chord = end - start;
    let d = chord.hypot();
    if d < 1e-12 || !radius.is_finite() || radius <= 0.0 {
        return None;
    }
    let r = radius.max(d / 2.0);
    let h = (r * r - d * d / 4.0).max(0.0).sqrt();
    let left = Vec2::new(-chord.y, chord.x) / d;
    let side = if right { -1.0 } else { 1.0 };
    let sagitta = if large_arc { r + h } else { r - h };
    let bulge = start.midpoint(end) + left * (side * sagitta);
    let centre = bulge + left * (-side * r);
    let start_angle = (start - centre).atan2();
    let small = 2.0 * (d / (2.0 * r)).min(1.0).asin();
    let magnitude = if large_arc {
        2.0 * std::f64::consts::PI - small
    } else {
        small
    };
    let through_bulge = |sweep: f64| {
        let mid = centre + Vec2::from_angle(start_angle + sweep / 2.0) * r;
        (mid - bulge).hypot()
    };
    let sweep = if through_bulge(magnitude) <= through_bulge(-magnitude) {
        magnitude
    } else {
        -magnitude
    };
    Some(Arc::new(centre, (r, r), start_angle, sweep, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{ParamCurve, Shape};

    #[test]
    fn relative_frame_round_trips() {
        let (a, b) = (Point::new(1.0, 2.0), Point::new(4.0, 6.0));
        let rel = Point::new(0.3, -0.2);
        let back = absolute_to_relative(a, b, relative_to_absolute(a, b, rel));
        assert!((back - rel).hypot() < 1e-12);
    }

    #[test]
    fn positive_relative_y_is_left_of_the_edge() {
        let p = relative_to_absolute(Point::ZERO, Point::new(10.0, 0.0), Point::new(0.5, 0.2));
        assert_eq!(p, Point::new(5.0, 2.0));
    }

    #[test]
    fn half_circle_arc_has_half_circumference() {
        let arc = Curve::Arc {
            radius: 5.0,
            large_arc: false,
            right: true,
        };
        let path = arc.path(Point::ZERO, Point::new(10.0, 0.0));
        assert!((path.perimeter(1e-6) - 5.0 * std::f64::consts::PI).abs() < 1e-3);
    }

    #[test]
    fn right_arc_bulges_right_and_ends_on_end() {
        let arc = Curve::Arc {
            radius: 8.0,
            large_arc: false,
            right: true,
        };
        let end = Point::new(10.0, 0.0);
        let path = arc.path(Point::ZERO, end);
        let segs: Vec<_> = path.segments().collect();
        assert_eq!(segs.last().unwrap().end(), end);
        assert!(path.bounding_box().y0 < -1.0);
        assert!(path.bounding_box().y1 < 1e-9);
    }

    #[test]
    fn circle_edges_bulge_to_the_requested_side() {
        let (a, b) = (Point::new(-1.0, 0.0), Point::new(1.0, 0.0));
        let arc = |right| Curve::Arc {
            radius: 1.0,
            large_arc: false,
            right,
        };
        // A half circle bulging left of (-1,0) → (1,0): upwards, to y = 1.
        let top = arc(false).path(a, b).bounding_box().y1;
        assert!((top - 1.0).abs() < 1e-3, "{top}");
        let bottom = arc(true).path(a, b).bounding_box().y0;
        assert!((bottom + 1.0).abs() < 1e-3, "{bottom}");
    }

    #[test]
    fn large_arc_is_longer_than_small_arc() {
        let len = |large_arc| {
            Curve::Arc {
                radius: 6.0,
                large_arc,
                right: false,
            }
            .path(Point::ZERO, Point::new(10.0, 0.0))
            .perimeter(1e-6)
        };
        assert!(len(true) > len(false) + 10.0);
    }

    #[test]
    fn reversed_quadratic_traces_the_same_points() {
        let curve = Curve::Quadratic {
            control: Point::new(0.3, 0.4),
        };
        let (a, b) = (Point::new(0.0, 0.0), Point::new(10.0, 3.0));
        let forward = curve.path(a, b).segments().next().unwrap();
        let backward = curve.reversed().path(b, a).segments().next().unwrap();
        for t in [0.1, 0.5, 0.8] {
            assert!((forward.eval(t) - backward.eval(1.0 - t)).hypot() < 1e-9);
        }
    }
}
