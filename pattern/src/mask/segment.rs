//! Corner finding on a traced contour: split it finely, then merge neighbouring pieces while a
//! single quadratic Bezier still explains them.

use kurbo::Point;

use super::fit::fit_quadratic;

/// The split tolerance of the first, fine polygon, in pixels.
const SPLIT_PIXELS: f64 = 0.6;

/// Two pieces merge while one quadratic fits their points within this RMS, in pixels.
const MERGE_RMS_PIXELS: f64 = 0.5;

/// Points this close (pixels) to a piece's ends are left out of its fit: corners round them.
pub(crate) const TRIM_PIXELS: f64 = 1.2;

/// The indices of the corners of a closed contour, in order (at least three).
///
/// With `edge_count`, pieces merge (cheapest first) until exactly that many remain; without,
/// they merge while one quadratic explains both.
pub(crate) fn find_corners(contour: &[Point], pixel: f64, edge_count: Option<usize>) -> Vec<usize> {
    let n = contour.len();
    if n < 3 {
        return (0..n).collect();
    }
    let mut corners = initial_split(contour, SPLIT_PIXELS * pixel);
    let mut costs: Vec<f64> = (0..corners.len())
        .map(|k| merge_cost(contour, &corners, k, pixel))
        .collect();
    let wanted = edge_count.unwrap_or(3).max(3);
    while corners.len() > wanted {
        let (k, &cost) = costs
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .expect("more than three corners");
        if edge_count.is_none() && cost > MERGE_RMS_PIXELS * pixel {
            break;
        }
        corners.remove(k);
        costs.remove(k);
        let m = corners.len();
        let before = (k + m - 1) % m;
        let after = k % m;
        costs[before] = merge_cost(contour, &corners, before, pixel);
        costs[after] = merge_cost(contour, &corners, after, pixel);
    }
    corners
}

/// The contour points strictly between indices `from` and `to` (cyclic), trimmed near both ends.
pub(crate) fn inner_points(contour: &[Point], from: usize, to: usize, trim: f64) -> Vec<Point> {
    let n = contour.len();
    let count = (to + n - from) % n;
    let (a, b) = (contour[from], contour[to]);
    (1..count)
        .map(|i| contour[(from + i) % n])
        .filter(|p| (*p - a).hypot() > trim && (*p - b).hypot() > trim)
        .collect()
}

/// How badly one quadratic fits the two pieces that meet at corner `k`.
fn merge_cost(contour: &[Point], corners: &[usize], k: usize, pixel: f64) -> f64 {
    let m = corners.len();
    let from = corners[(k + m - 1) % m];
    let to = corners[(k + 1) % m];
    let points = inner_points(contour, from, to, TRIM_PIXELS * pixel);
    fit_quadratic(contour[from], contour[to], &points).rms
}

/// A fine polygon (Douglas-Peucker) of the closed contour, as sorted indices.
fn initial_split(contour: &[Point], tolerance: f64) -> Vec<usize> {
    let n = contour.len();
    let far = (0..n)
        .max_by(|&a, &b| {
            (contour[a] - contour[0])
                .hypot2()
                .total_cmp(&(contour[b] - contour[0]).hypot2())
        })
        .unwrap_or(0);
    let mut out = vec![0];
    split(contour, 0, far, tolerance, &mut out);
    out.push(far);
    split(contour, far, n, tolerance, &mut out);
    out.sort_unstable();
    out.dedup();
    out
}

fn split(contour: &[Point], from: usize, to: usize, tolerance: f64, out: &mut Vec<usize>) {
    let n = contour.len();
    if to <= from + 1 {
        return;
    }
    let (a, b) = (contour[from % n], contour[to % n]);
    let chord = b - a;
    let len = chord.hypot().max(1e-12);
    let (index, distance) = (from + 1..to)
        .map(|i| (i, (chord.cross(contour[i % n] - a) / len).abs()))
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .expect("at least one point between");
    if distance > tolerance {
        split(contour, from, index, tolerance, out);
        out.push(index % n);
        split(contour, index, to, tolerance, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polygon_contour(corners: &[Point], step: f64) -> Vec<Point> {
        let mut out = Vec::new();
        for i in 0..corners.len() {
            let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
            let steps = ((b - a).hypot() / step).ceil() as usize;
            out.extend((0..steps).map(|k| a.lerp(b, k as f64 / steps as f64)));
        }
        out
    }

    #[test]
    fn a_clean_pentagon_has_five_corners() {
        let corners: Vec<Point> = (0..5)
            .map(|i| Point::new(0.0, 0.0) + kurbo::Vec2::from_angle(i as f64 * 1.2566) * 30.0)
            .collect();
        let contour = polygon_contour(&corners, 0.5);
        assert_eq!(find_corners(&contour, 1.0, None).len(), 5);
    }

    #[test]
    fn a_circle_keeps_only_a_few_corners() {
        let contour: Vec<Point> = (0..400)
            .map(|i| {
                (kurbo::Vec2::from_angle(i as f64 / 400.0 * std::f64::consts::TAU) * 30.0)
                    .to_point()
            })
            .collect();
        assert!(find_corners(&contour, 1.0, None).len() <= 8);
        assert_eq!(find_corners(&contour, 1.0, Some(5)).len(), 5);
    }
}
