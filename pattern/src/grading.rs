//! Grading: a pattern made for a body scaled along the body's axes (taller, fuller), as the same
//! garment in another size.
//!
//! The garment as placed in 3D is scaled by `S = diag(sx, sy, sz)` about the origin (the body's
//! pelvis). A placed panel is a plane, and `S` maps it to a plane: its 2D outline goes through the
//! linear map `U` with `S·R·[p, 0] = R'·[U·p, 0]`, where `R'` is a rotation (from the
//! Gram-Schmidt of `S`'s image of the panel's axes) and `U` is upper triangular with a positive
//! diagonal, so that no outline is turned over. Straight edges and Bezier control points follow
//! `U` exactly; a circular arc keeps its shape, its radius scaled with its chord.

use kurbo::Point;

use crate::curve::{absolute_to_relative, relative_to_absolute};
use crate::rotation::{Matrix3, euler_xyz_to_matrix, matrix_to_euler_xyz};
use crate::{Curve, Panel, Pattern};

/// The pattern graded by `scale` (the factors along x, y, z of the garment's 3D frame); the
/// stitches are kept, and the seams are left as the scaling makes them (edges that run in
/// different 3D directions grow by different factors: true them afterwards if they must match).
pub fn graded(pattern: &Pattern, scale: [f64; 3]) -> Pattern {
    let mut out = pattern.clone();
    for panel in out.panels.values_mut() {
        grade_panel(panel, scale);
    }
    out
}

/// One panel through the scaling, see the module's documentation.
fn grade_panel(panel: &mut Panel, scale: [f64; 3]) {
    let r = euler_xyz_to_matrix(panel.rotation);
    let column = |j: usize| [0, 1, 2].map(|i| scale[i] * r[i][j]);
    let (a, b) = (column(0), column(1));
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let u11 = dot(a, a).sqrt();
    let q1 = a.map(|c| c / u11);
    let u12 = dot(q1, b);
    let rest = [0, 1, 2].map(|i| b[i] - u12 * q1[i]);
    let u22 = dot(rest, rest).sqrt();
    let q2 = rest.map(|c| c / u22);
    let q3 = [
        q1[1] * q2[2] - q1[2] * q2[1],
        q1[2] * q2[0] - q1[0] * q2[2],
        q1[0] * q2[1] - q1[1] * q2[0],
    ];
    let rotated: Matrix3 = [0, 1, 2].map(|i| [q1[i], q2[i], q3[i]]);
    let map = |p: Point| Point::new(u11 * p.x + u12 * p.y, u22 * p.y);

    let old = panel.vertices.clone();
    panel.vertices = old.iter().map(|&p| map(p)).collect();
    for edge in &mut panel.edges {
        let [s, e] = edge.endpoints;
        let (new_s, new_e) = (panel.vertices[s], panel.vertices[e]);
        let through = |c: Point| {
            absolute_to_relative(new_s, new_e, map(relative_to_absolute(old[s], old[e], c)))
        };
        edge.curve = match edge.curve {
            Curve::Straight => Curve::Straight,
            Curve::Quadratic { control } => Curve::Quadratic {
                control: through(control),
            },
            Curve::Cubic { control1, control2 } => Curve::Cubic {
                control1: through(control1),
                control2: through(control2),
            },
            Curve::Arc {
                radius,
                large_arc,
                right,
            } => Curve::Arc {
                radius: radius * new_s.distance(new_e) / old[s].distance(old[e]).max(1e-12),
                large_arc,
                right,
            },
        };
    }
    panel.rotation = matrix_to_euler_xyz(&rotated);
    panel.translation = [0, 1, 2].map(|i| scale[i] * panel.translation[i]);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::apply;
    use crate::templates;
    use kurbo::ParamCurve;

    /// Where a panel point sits in 3D.
    fn placed(panel: &Panel, p: Point) -> [f64; 3] {
        let r = euler_xyz_to_matrix(panel.rotation);
        let v = apply(&r, [p.x, p.y, 0.0]);
        [0, 1, 2].map(|i| v[i] + panel.translation[i])
    }

    #[test]
    fn every_placed_vertex_and_curve_point_is_scaled_along_the_body_axes() {
        let scale = [1.12, 0.93, 1.05];
        for name in [
            "tee",
            "jumpsuit_sleeveless",
            "skirt_8_panels",
            "jacket_hood",
        ] {
            let pattern = templates::template(name).expect("bundled template");
            let graded = graded(&pattern, scale);
            for (panel_name, panel) in &pattern.panels {
                let new = &graded.panels[panel_name];
                for (i, edge) in panel.edges.iter().enumerate() {
                    let (s, e) = panel.edge_points(i);
                    let (ns, ne) = new.edge_points(i);
                    let old_path = edge.curve.path(s, e);
                    let new_path = new.edges[i].curve.path(ns, ne);
                    let (old_seg, new_seg) = (
                        old_path.segments().next().expect("one segment"),
                        new_path.segments().next().expect("one segment"),
                    );
                    if matches!(edge.curve, Curve::Arc { .. }) {
                        continue;
                    }
                    for t in [0.0, 0.3, 0.5, 0.8, 1.0] {
                        let old_3d = placed(panel, old_seg.eval(t));
                        let want = [0, 1, 2].map(|k| scale[k] * old_3d[k]);
                        let got = placed(new, new_seg.eval(t));
                        for k in 0..3 {
                            assert!(
                                (got[k] - want[k]).abs() < 1e-6,
                                "{name}/{panel_name} edge {i} at {t}: {got:?} vs {want:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_front_panel_grows_by_the_girth_across_and_the_height_down() {
        let pattern = templates::template("tee").expect("bundled template");
        let graded = graded(&pattern, [1.1, 0.9, 1.1]);
        let size = |p: &Panel| {
            let span = |f: fn(&Point) -> f64| {
                let v: Vec<f64> = p.vertices.iter().map(f).collect();
                v.iter().copied().fold(f64::MIN, f64::max)
                    - v.iter().copied().fold(f64::MAX, f64::min)
            };
            (span(|v| v.x), span(|v| v.y))
        };
        let front = pattern
            .panels
            .keys()
            .find(|n| n.contains("front"))
            .expect("the tee has a front");
        let ((w0, h0), (w1, h1)) = (size(&pattern.panels[front]), size(&graded.panels[front]));
        assert!((w1 / w0 - 1.1).abs() < 1e-9, "width {w0} -> {w1}");
        assert!((h1 / h0 - 0.9).abs() < 1e-9, "height {h0} -> {h1}");
    }

    #[test]
    fn an_arc_keeps_its_shape_with_its_chord() {
        let mut panel = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(5.0, 8.0),
        ]);
        panel.edges[0].curve = Curve::Arc {
            radius: 6.0,
            large_arc: false,
            right: true,
        };
        grade_panel(&mut panel, [2.0, 1.0, 1.0]);
        let Curve::Arc { radius, .. } = panel.edges[0].curve else {
            panic!("still an arc")
        };
        assert!((radius - 12.0).abs() < 1e-9, "radius {radius}");
    }
}
