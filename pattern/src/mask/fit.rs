//! Least-squares fits of contour points between two fixed end points: a line, a quadratic and
//! a cubic Bezier.

use kurbo::{CubicBez, Line, ParamCurveNearest, PathSeg, Point, QuadBez, Vec2};

use crate::linear_solve::solve;

/// Rounds of alternating least squares (fixed parameters) before the Gauss-Newton rounds.
const WARM_UP_ROUNDS: usize = 2;

/// Gauss-Newton rounds on the points' normal distances (they converge quadratically).
const NEWTON_ROUNDS: usize = 8;

/// Accuracy of the nearest-point searches, in the points' units squared.
const NEAREST_ACCURACY: f64 = 1e-9;

/// The root-mean-square distance of `points` from the segment `start` → `end`.
pub(crate) fn line_rms(start: Point, end: Point, points: &[Point]) -> f64 {
    rms(points, |p| {
        Line::new(start, end)
            .nearest(p, NEAREST_ACCURACY)
            .distance_sq
    })
}

/// The quadratic Bezier from `start` to `end` closest to `points` (which lie between them in
/// order), and its RMS distance from them.
pub(crate) fn fit_quadratic(start: Point, end: Point, points: &[Point]) -> (QuadBez, f64) {
    let (c, error) = fit_bezier(&[start, start.midpoint(end), end], points);
    (QuadBez::new(c[0], c[1], c[2]), error)
}

/// The cubic Bezier from `start` to `end` closest to `points` (which lie between them in
/// order), and its RMS distance from them.
pub(crate) fn fit_cubic(start: Point, end: Point, points: &[Point]) -> (CubicBez, f64) {
    let initial = [
        start,
        start.lerp(end, 1.0 / 3.0),
        start.lerp(end, 2.0 / 3.0),
        end,
    ];
    let (c, error) = fit_bezier(&initial, points);
    (CubicBez::new(c[0], c[1], c[2], c[3]), error)
}

/// The Bezier of `initial`'s degree (2 or 3) with `initial`'s end points that is closest to
/// `points` in the least-squares sense, and its RMS distance from them.
fn fit_bezier(initial: &[Point], points: &[Point]) -> (Vec<Point>, f64) {
    let mut control = initial.to_vec();
    let degree = control.len() - 1;
    let inner = degree - 1;
    let segment = |c: &[Point]| match *c {
        [a, b, d] => PathSeg::Quad(QuadBez::new(a, b, d)),
        _ => PathSeg::Cubic(CubicBez::new(c[0], c[1], c[2], c[3])),
    };
    let nearest = |c: &[Point]| -> Vec<f64> {
        let seg = segment(c);
        points
            .iter()
            .map(|&p| seg.nearest(p, NEAREST_ACCURACY).t)
            .collect()
    };
    if points.is_empty() {
        return (control, 0.0);
    }
    // Warm up: least squares of the inner control points at fixed parameters.
    let mut ts = chord_parameters(initial[0], initial[degree], points);
    for round in 0..WARM_UP_ROUNDS {
        if round > 0 {
            ts = nearest(&control);
        }
        let mut normal = [[0.0; 2]; 2];
        let mut right = [Vec2::ZERO; 2];
        for (p, &t) in points.iter().zip(&ts) {
            let b = bernstein(degree, t);
            let mut rest = p.to_vec2() - control[0].to_vec2() * b[0];
            rest -= control[degree].to_vec2() * b[degree];
            for j in 0..inner {
                for k in 0..inner {
                    normal[j][k] += b[j + 1] * b[k + 1];
                }
                right[j] += rest * b[j + 1];
            }
        }
        let mut system: Vec<Vec<f64>> = Vec::new();
        for axis in 0..2 {
            for j in 0..inner {
                let mut row = vec![0.0; 2 * inner + 1];
                row[axis * inner..axis * inner + inner].copy_from_slice(&normal[j][..inner]);
                row[2 * inner] = if axis == 0 { right[j].x } else { right[j].y };
                system.push(row);
            }
        }
        if let Some(x) = solve(system) {
            for j in 0..inner {
                control[j + 1] = Point::new(x[j], x[inner + j]);
            }
        }
    }
    // Gauss-Newton on the normal distances: moving a control point along the normal at a
    // point's nearest parameter moves the curve there by its Bernstein weight.
    for _ in 0..NEWTON_ROUNDS {
        ts = nearest(&control);
        let size = 2 * inner;
        let mut system = vec![vec![0.0; size + 1]; size];
        for (p, &t) in points.iter().zip(&ts) {
            let b = bernstein(degree, t);
            let at = evaluate(&control, &b);
            let tangent = derivative(&control, t);
            if tangent.hypot2() < 1e-18 {
                continue;
            }
            let n = tangent.turn_90().normalize();
            let residual = n.dot(at - p.to_vec2());
            let row: Vec<f64> = (0..size)
                .map(|i| {
                    let (axis, j) = (i / inner, i % inner);
                    b[j + 1] * if axis == 0 { n.x } else { n.y }
                })
                .collect();
            for i in 0..size {
                for k in 0..size {
                    system[i][k] += row[i] * row[k];
                }
                system[i][size] -= row[i] * residual;
            }
        }
        let Some(step) = solve(system) else { break };
        for j in 0..inner {
            control[j + 1] += Vec2::new(step[j], step[inner + j]);
        }
        if step.iter().map(|s| s * s).sum::<f64>() < 1e-16 {
            break;
        }
    }
    let seg = segment(&control);
    let error = rms(points, |p| seg.nearest(p, NEAREST_ACCURACY).distance_sq);
    (control, error)
}

/// The Bernstein weights of degree 1, 2 or 3 at `t` (unused entries are zero).
fn bernstein(degree: usize, t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    match degree {
        1 => [s, t, 0.0, 0.0],
        2 => [s * s, 2.0 * s * t, t * t, 0.0],
        _ => [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t],
    }
}

/// The point of the Bezier `control` with Bernstein weights `b`.
fn evaluate(control: &[Point], b: &[f64; 4]) -> Vec2 {
    control
        .iter()
        .zip(b)
        .fold(Vec2::ZERO, |a, (p, w)| a + p.to_vec2() * *w)
}

/// The derivative of the Bezier `control` (degree 2 or 3) at `t`.
fn derivative(control: &[Point], t: f64) -> Vec2 {
    let degree = control.len() - 1;
    let b = bernstein(degree - 1, t);
    (0..degree).fold(Vec2::ZERO, |a, i| {
        a + (control[i + 1] - control[i]) * (degree as f64 * b[i])
    })
}

/// The square root of the mean of `distance_sq` over `points` (0 for none).
fn rms(points: &[Point], distance_sq: impl Fn(Point) -> f64) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    (points.iter().map(|&p| distance_sq(p)).sum::<f64>() / points.len() as f64).sqrt()
}

/// Parameters proportional to the distance along the polyline start → points → end.
fn chord_parameters(start: Point, end: Point, points: &[Point]) -> Vec<f64> {
    let mut acc = Vec::with_capacity(points.len());
    let mut total = 0.0;
    let mut last = start;
    for p in points {
        total += (*p - last).hypot();
        acc.push(total);
        last = *p;
    }
    total += (end - last).hypot();
    acc.into_iter().map(|d| d / total.max(1e-12)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::ParamCurve;

    #[test]
    fn quadratic_fit_recovers_a_sampled_quadratic() {
        let truth = QuadBez::new(Point::ZERO, Point::new(5.0, 4.0), Point::new(10.0, 0.0));
        let points: Vec<Point> = (1..40).map(|i| truth.eval(i as f64 / 40.0)).collect();
        let (curve, error) = fit_quadratic(truth.p0, truth.p2, &points);
        assert!((curve.p1 - truth.p1).hypot() < 1e-3);
        assert!(error < 1e-4);
        assert!(line_rms(truth.p0, truth.p2, &points) > 1.0);
    }

    #[test]
    fn cubic_fit_recovers_an_s_curve_that_a_quadratic_cannot() {
        let truth = CubicBez::new(
            Point::ZERO,
            Point::new(3.0, 5.0),
            Point::new(7.0, -5.0),
            Point::new(10.0, 0.0),
        );
        let points: Vec<Point> = (1..60).map(|i| truth.eval(i as f64 / 60.0)).collect();
        let (curve, error) = fit_cubic(truth.p0, truth.p3, &points);
        assert!(error < 1e-9, "{error}");
        assert!((curve.p1 - truth.p1).hypot() < 1e-2 && (curve.p2 - truth.p2).hypot() < 1e-2);
        assert!(fit_quadratic(truth.p0, truth.p3, &points).1 > 0.3);
    }

    #[test]
    fn points_on_the_chord_fit_a_line_exactly() {
        let points: Vec<Point> = (1..10)
            .map(|i| Point::new(i as f64, 0.5 * i as f64))
            .collect();
        assert!(line_rms(Point::ZERO, Point::new(10.0, 5.0), &points) < 1e-9);
        assert_eq!(line_rms(Point::ZERO, Point::new(1.0, 0.0), &[]), 0.0);
    }
}
