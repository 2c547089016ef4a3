//! Least-squares fits of contour points: a quadratic Bezier between fixed ends, and a line.

use kurbo::{ParamCurve, ParamCurveDeriv, Point, QuadBez, Vec2};

/// Reparameterization rounds of the quadratic fit.
const REFINEMENTS: usize = 4;

/// A quadratic Bezier fitted between two fixed end points.
#[derive(Clone, Copy, Debug)]
pub(crate) struct QuadraticFit {
    /// The fitted curve.
    pub curve: QuadBez,
    /// Root-mean-square distance of the points from the curve.
    pub rms: f64,
}

/// The quadratic Bezier from `start` to `end` closest to `points` (which lie between them).
pub(crate) fn fit_quadratic(start: Point, end: Point, points: &[Point]) -> QuadraticFit {
    let straight = QuadBez::new(start, start.midpoint(end), end);
    if points.is_empty() {
        return QuadraticFit {
            curve: straight,
            rms: 0.0,
        };
    }
    let mut ts = chord_parameters(start, end, points);
    let mut curve = straight;
    for round in 0..=REFINEMENTS {
        let (mut num, mut den) = (Vec2::ZERO, 0.0);
        for (p, &t) in points.iter().zip(&ts) {
            let w = 2.0 * t * (1.0 - t);
            let fixed = start.to_vec2() * (1.0 - t).powi(2) + end.to_vec2() * (t * t);
            num += (p.to_vec2() - fixed) * w;
            den += w * w;
        }
        if den > 1e-12 {
            curve = QuadBez::new(start, (num / den).to_point(), end);
        }
        if round < REFINEMENTS {
            for (p, t) in points.iter().zip(ts.iter_mut()) {
                *t = project(curve, *p, *t);
            }
        }
    }
    let sum: f64 = points
        .iter()
        .zip(&ts)
        .map(|(p, &t)| (curve.eval(t) - *p).hypot2())
        .sum();
    QuadraticFit {
        curve,
        rms: (sum / points.len() as f64).sqrt(),
    }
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

/// The parameter of the point on `curve` nearest `p`, by Newton steps from `t`.
fn project(curve: QuadBez, p: Point, mut t: f64) -> f64 {
    let d1 = curve.deriv();
    let d2 = d1.deriv();
    for _ in 0..3 {
        let diff = curve.eval(t) - p;
        let tangent = d1.eval(t).to_vec2();
        let numerator = diff.dot(tangent);
        let denominator = tangent.hypot2() + diff.dot(d2.eval(t).to_vec2());
        if denominator.abs() < 1e-12 {
            break;
        }
        t = (t - numerator / denominator).clamp(0.0, 1.0);
    }
    t
}

/// The least-squares line through points: a point on it and its unit direction.
pub(crate) fn fit_line(points: &[Point]) -> Option<(Point, Vec2)> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let mean = points.iter().fold(Vec2::ZERO, |a, p| a + p.to_vec2()) / n;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in points {
        let d = p.to_vec2() - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Some((mean.to_point(), Vec2::from_angle(angle)))
}

/// Where two lines (point, direction) meet, unless they are nearly parallel.
pub(crate) fn intersect_lines(a: (Point, Vec2), b: (Point, Vec2)) -> Option<Point> {
    let denom = a.1.cross(b.1);
    if denom.abs() < 1e-9 {
        return None;
    }
    let t = (b.0 - a.0).cross(b.1) / denom;
    Some(a.0 + a.1 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_fit_recovers_a_sampled_quadratic() {
        let truth = QuadBez::new(Point::ZERO, Point::new(5.0, 4.0), Point::new(10.0, 0.0));
        let points: Vec<Point> = (1..40).map(|i| truth.eval(i as f64 / 40.0)).collect();
        let fit = fit_quadratic(truth.p0, truth.p2, &points);
        assert!((fit.curve.p1 - truth.p1).hypot() < 1e-3);
        assert!(fit.rms < 1e-4);
    }

    #[test]
    fn quadratic_fit_of_a_kinked_line_leaves_residuals() {
        let points: Vec<Point> = (1..20)
            .map(|i| Point::new(i as f64, 0.0))
            .chain((0..20).map(|i| Point::new(20.0 + i as f64, i as f64)))
            .collect();
        let fit = fit_quadratic(Point::ZERO, Point::new(40.0, 20.0), &points);
        assert!(fit.rms > 0.5);
    }

    #[test]
    fn lines_meet_at_their_crossing() {
        let a = fit_line(&[
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 2.0),
        ])
        .unwrap();
        let b = (Point::new(0.0, 2.0), Vec2::new(1.0, 0.0));
        let p = intersect_lines(a, b).unwrap();
        assert!((p - Point::new(2.0, 2.0)).hypot() < 1e-9);
        assert!(intersect_lines(b, b).is_none());
    }
}
