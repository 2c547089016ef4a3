//! Resampling a panel edge's curve at uniform arc length.

use kurbo::Point;

/// How closely (cm) curves are flattened before resampling.
pub const FLATTEN_TOLERANCE: f64 = 0.02;

/// The length of a polyline.
pub fn polyline_length(line: &[Point]) -> f64 {
    line.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// `segments + 1` points at equal arc-length steps along `line`, both ends included.
pub fn resample(line: &[Point], segments: usize) -> Vec<Point> {
    let total = polyline_length(line);
    let mut out = Vec::with_capacity(segments + 1);
    out.push(line[0]);
    let mut seg = 0;
    let mut walked = 0.0;
    for k in 1..segments {
        let target = total * k as f64 / segments as f64;
        while seg + 2 < line.len() && walked + line[seg].distance(line[seg + 1]) < target {
            walked += line[seg].distance(line[seg + 1]);
            seg += 1;
        }
        let len = line[seg].distance(line[seg + 1]);
        let t = if len > 0.0 {
            ((target - walked) / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(line[seg].lerp(line[seg + 1], t));
    }
    out.push(*line.last().expect("polyline has points"));
    out
}

/// How many segments an edge of `length` cm gets for a target segment length `edge`.
pub fn segment_count(length: f64, edge: f64) -> usize {
    ((length / edge).round() as usize).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{BezPath, Shape};
    use pattern::geometry::flatten_path;

    #[test]
    fn resampled_points_are_evenly_spaced_on_a_curve() {
        let mut path = BezPath::new();
        path.move_to((0.0, 0.0));
        path.quad_to((10.0, 10.0), (20.0, 0.0));
        let line = flatten_path(&path, FLATTEN_TOLERANCE);
        let total = polyline_length(&line);
        assert!((total - path.perimeter(1e-6)).abs() < 0.01);
        let pts = resample(&line, 10);
        assert_eq!(pts.len(), 11);
        assert_eq!(pts[0], Point::new(0.0, 0.0));
        assert_eq!(pts[10], Point::new(20.0, 0.0));
        for w in pts.windows(2) {
            assert!((w[0].distance(w[1]) - total / 10.0).abs() < 0.02);
        }
    }

    #[test]
    fn segment_counts_round_and_never_vanish() {
        assert_eq!(segment_count(10.9, 2.0), 5);
        assert_eq!(segment_count(0.3, 2.0), 1);
    }
}
