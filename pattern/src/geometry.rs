//! Panel geometry on kurbo curves: edge paths and lengths, area, outline, flattening,
//! 3D placement and self-intersection.

use kurbo::{BezPath, PathEl, Point, Rect, Shape};

use crate::panel::Panel;
use crate::rotation::{apply, euler_xyz_to_matrix};

/// The accuracy (cm) of arc-length computations.
pub const LENGTH_ACCURACY: f64 = 1e-4;

/// The flattening tolerance (cm) used by the self-intersection test.
pub const INTERSECTION_TOLERANCE: f64 = 0.05;

impl Panel {
    /// Edge `index` as an open path from its start to its end vertex.
    pub fn edge_path(&self, index: usize) -> BezPath {
        let (start, end) = self.edge_points(index);
        self.edges[index].curve.path(start, end)
    }

    /// The length of edge `index` along its curve, in cm.
    pub fn edge_length(&self, index: usize) -> f64 {
        self.edge_path(index).perimeter(LENGTH_ACCURACY)
    }

    /// The closed outline: every edge in loop order.
    pub fn outline(&self) -> BezPath {
        let mut path = BezPath::new();
        for index in 0..self.edges.len() {
            for (k, el) in self.edge_path(index).elements().iter().enumerate() {
                match el {
                    PathEl::MoveTo(p) if index == 0 && k == 0 => path.move_to(*p),
                    PathEl::MoveTo(_) => {}
                    other => path.push(*other),
                }
            }
        }
        path.close_path();
        path
    }

    /// The signed area in cm² (positive when the loop runs counter-clockwise).
    pub fn signed_area(&self) -> f64 {
        self.outline().area()
    }

    /// The enclosed area in cm².
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// The tight bounding box of the outline.
    pub fn bounding_box(&self) -> Rect {
        self.outline().bounding_box()
    }

    /// The outline as a polygon whose points lie within `tolerance` cm of the curves.
    ///
    /// The polygon starts at the loop's first vertex and is not repeated at the end.
    pub fn flatten(&self, tolerance: f64) -> Vec<Point> {
        let mut points = flatten_path(&self.outline(), tolerance);
        if points.len() > 1 && points.first() == points.last() {
            points.pop();
        }
        points
    }

    /// [`Panel::flatten`] and the index in it where each edge starts, in loop order: the
    /// flattening passes through every corner, from the first.
    pub fn flatten_with_corners(&self, tolerance: f64) -> (Vec<Point>, Vec<usize>) {
        let points = self.flatten(tolerance);
        let mut from = 0;
        let corners = self
            .edges
            .iter()
            .filter_map(|edge| {
                let corner = self.vertices[edge.start()];
                let k = from
                    + points[from..]
                        .iter()
                        .position(|p| p.distance(corner) < 1e-9)?;
                from = k + 1;
                Some(k)
            })
            .collect();
        (points, corners)
    }

    /// The 3D position (cm) of panel point `p`: R·[x, y, 0] + translation.
    pub fn point_3d(&self, p: Point) -> [f64; 3] {
        let r = euler_xyz_to_matrix(self.rotation);
        let v = apply(&r, [p.x, p.y, 0.0]);
        [0, 1, 2].map(|i| v[i] + self.translation[i])
    }

    /// Whether the outline crosses itself (tested on a fine flattening).
    pub fn self_intersects(&self) -> bool {
        polygon_self_intersects(&self.flatten(INTERSECTION_TOLERANCE))
    }
}

/// The points of `path` flattened to lines within `tolerance` (cm) of its curves, every
/// subpath's start included (a closing segment adds no point).
pub fn flatten_path(path: &BezPath, tolerance: f64) -> Vec<Point> {
    let mut points = Vec::new();
    kurbo::flatten(path, tolerance, |el| match el {
        PathEl::MoveTo(p) | PathEl::LineTo(p) => points.push(p),
        _ => {}
    });
    points
}

/// The shoelace area of a closed polygon (positive when counter-clockwise).
pub fn polygon_signed_area(points: &[Point]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| points[i].to_vec2().cross(points[(i + 1) % n].to_vec2()))
        .sum::<f64>()
        / 2.0
}

/// Whether the closed polygon `points` holds `p` (even-odd rule).
pub fn polygon_contains(points: &[Point], p: Point) -> bool {
    let n = points.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// The intersection over union of two closed polygons, sampled at the centres of a
/// `grid` × `grid` lattice of cells over `frame` (a polygon's part outside it is not counted);
/// 0 when neither holds a sample.
pub fn polygon_iou_in(a: &[Point], b: &[Point], frame: Rect, grid: usize) -> f64 {
    let (mut both, mut either) = (0usize, 0usize);
    for row in 0..grid {
        for col in 0..grid {
            let p = Point::new(
                frame.x0 + (col as f64 + 0.5) / grid as f64 * frame.width(),
                frame.y0 + (row as f64 + 0.5) / grid as f64 * frame.height(),
            );
            let (in_a, in_b) = (polygon_contains(a, p), polygon_contains(b, p));
            both += usize::from(in_a && in_b);
            either += usize::from(in_a || in_b);
        }
    }
    if either == 0 {
        0.0
    } else {
        both as f64 / either as f64
    }
}

/// The bounding box of some points (a point at the origin for none).
pub fn points_bounds(points: &[Point]) -> Rect {
    let first = points.first().copied().unwrap_or(Point::ZERO);
    points
        .iter()
        .fold(Rect::from_points(first, first), |r, p| r.union_pt(*p))
}

/// Whether two non-neighbouring sides of a closed polygon cross each other.
pub fn polygon_self_intersects(points: &[Point]) -> bool {
    let n = points.len();
    if n < 4 {
        return false;
    }
    let side = |i: usize| (points[i], points[(i + 1) % n]);
    let bounds: Vec<Rect> = (0..n)
        .map(|i| {
            let (a, b) = side(i);
            Rect::from_points(a, b)
        })
        .collect();
    for i in 0..n {
        for j in (i + 2)..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if !overlaps(bounds[i], bounds[j]) {
                continue;
            }
            let (a, b) = side(i);
            let (c, d) = side(j);
            if segments_cross(a, b, c, d) {
                return true;
            }
        }
    }
    false
}

fn overlaps(a: Rect, b: Rect) -> bool {
    a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1
}

/// Whether segments ab and cd cross at a point interior to both.
fn segments_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let orient = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
    let (d1, d2) = (orient(a, b, c), orient(a, b, d));
    let (d3, d4) = (orient(c, d, a), orient(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Curve;
    use proptest::prelude::*;

    fn square(side: f64) -> Panel {
        Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(side, 0.0),
            Point::new(side, side),
            Point::new(0.0, side),
        ])
    }

    #[test]
    fn square_has_side_lengths_and_area() {
        let p = square(10.0);
        assert!((p.edge_length(0) - 10.0).abs() < 1e-9);
        assert!((p.signed_area() - 100.0).abs() < 1e-9);
        assert_eq!(p.bounding_box(), Rect::new(0.0, 0.0, 10.0, 10.0));
    }

    #[test]
    fn a_flattened_panel_s_corners_are_found_past_the_points_of_its_curved_edge() {
        // A 40 cm square whose second edge bows out: its flattening puts points between the
        // second and third corners.
        let mut panel = square(40.0);
        panel.edges[1].curve = Curve::Quadratic {
            control: Point::new(0.5, 0.3),
        };
        let (outline, corners) = panel.flatten_with_corners(0.1);
        assert_eq!(corners.len(), 4);
        assert!(corners[2] > corners[1] + 1, "{corners:?}");
        for (corner, vertex) in corners.iter().zip(&panel.vertices) {
            assert_eq!(outline[*corner], *vertex);
        }
    }

    #[test]
    fn clockwise_loop_has_negative_signed_area() {
        let mut p = square(2.0);
        p.vertices.reverse();
        assert!(p.signed_area() < 0.0);
        assert!((p.area() - 4.0).abs() < 1e-9);
    }

    #[test]
    fn outward_quadratic_adds_two_thirds_of_its_triangle() {
        let mut p = square(10.0);
        // The bottom edge bulges downwards (to its right) by a control point 4 cm below.
        p.edges[0].curve = Curve::Quadratic {
            control: Point::new(0.5, -0.4),
        };
        let triangle = 0.5 * 10.0 * 4.0;
        assert!((p.area() - (100.0 + 2.0 / 3.0 * triangle)).abs() < 1e-6);
    }

    #[test]
    fn flattening_stays_within_tolerance_of_an_arc() {
        let mut p = square(10.0);
        p.edges[0].curve = Curve::Arc {
            radius: 5.0,
            large_arc: false,
            right: true,
        };
        let centre = Point::new(5.0, 0.0);
        let points = p.flatten(0.01);
        let below: Vec<_> = points.iter().filter(|q| q.y < -1e-9).collect();
        assert!(below.len() > 5);
        for q in below {
            assert!(((*q - centre).hypot() - 5.0).abs() < 0.011);
        }
    }

    #[test]
    fn point_3d_rotates_then_translates() {
        let mut p = square(1.0);
        p.rotation = [0.0, 90.0, 0.0];
        p.translation = [1.0, 2.0, 3.0];
        let q = p.point_3d(Point::new(1.0, 0.0));
        let expected = [1.0, 2.0, 2.0];
        assert!(q.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn bow_tie_intersects_itself_and_square_does_not() {
        let bow_tie = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ]);
        assert!(bow_tie.self_intersects());
        assert!(!square(1.0).self_intersects());
    }

    #[test]
    fn curve_crossing_the_opposite_side_intersects() {
        let mut p = square(10.0);
        p.edges[0].curve = Curve::Quadratic {
            control: Point::new(0.5, 3.0),
        };
        assert!(p.self_intersects());
    }

    #[test]
    fn templates_do_not_intersect_themselves() {
        for (name, _) in crate::templates::TEMPLATES {
            let t = crate::templates::template(name).unwrap();
            for (panel_name, panel) in &t.panels {
                assert!(!panel.self_intersects(), "{name}/{panel_name}");
            }
        }
    }

    proptest! {
        #[test]
        fn scaling_a_polygon_scales_lengths_and_areas(
            points in proptest::collection::vec((-50.0..50.0f64, -50.0..50.0f64), 3..8),
            factor in 0.1..5.0f64,
        ) {
            let panel = Panel::polygon(points.iter().copied().map(Point::from).collect());
            let scaled = Panel::polygon(
                points.iter().map(|&(x, y)| Point::new(x * factor, y * factor)).collect(),
            );
            for i in 0..panel.edges.len() {
                prop_assert!((scaled.edge_length(i) - factor * panel.edge_length(i)).abs() < 1e-6);
            }
            prop_assert!((scaled.signed_area() - factor * factor * panel.signed_area()).abs() < 1e-6);
        }

        #[test]
        fn edge_lengths_sum_to_the_perimeter(
            cy in -0.5..0.5f64,
            side in 1.0..50.0f64,
        ) {
            let mut panel = square(side);
            panel.edges[1].curve = Curve::Quadratic { control: Point::new(0.5, cy) };
            let total: f64 = (0..4).map(|i| panel.edge_length(i)).sum();
            prop_assert!((total - panel.outline().perimeter(1e-6)).abs() < 1e-3);
            prop_assert!(panel.edge_length(1) >= side - 1e-9);
        }
    }
}
