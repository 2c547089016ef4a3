//! Corner finding on the corner channel: local maxima above a threshold, placed sub-pixel.

use kurbo::Point;

use super::{CORNER_SIGMA_PIXELS, Mask};

/// A local maximum of the corner channel counts as a vertex from this value up.
pub const CORNER_THRESHOLD: f32 = 0.4;

/// Heatmap values are floored here before taking logarithms.
const LOG_FLOOR: f32 = 1e-4;

/// The vertices marked in the corner channel, in frame coordinates (cm), in raster order.
///
/// A vertex is a pixel at least [`CORNER_THRESHOLD`] that is no lower than its eight
/// neighbours (ties go to the first in raster order). Its sub-pixel position along each axis
/// comes from a parabola through the logarithms of the peak and its two neighbours — exact for
/// an isolated Gaussian blob. Where one of those neighbours lies nearer another vertex (blobs
/// combine by their maximum, so its value belongs to that vertex), the position comes from the
/// peak and its other neighbour with the blob's known width [`CORNER_SIGMA_PIXELS`]. Positions
/// stay within one pixel of the peak.
pub fn find_corners(mask: &Mask) -> Vec<Point> {
    let (h, w) = (mask.frame.height as isize, mask.frame.width as isize);
    let at = |r, c| mask.corner_at(r, c);
    let log = |r, c| at(r, c).max(LOG_FLOOR).ln() as f64;
    let mut peaks = Vec::new();
    for r in 0..h {
        for c in 0..w {
            let v = at(r, c);
            if v < CORNER_THRESHOLD {
                continue;
            }
            let is_peak = (-1..=1).all(|dr| {
                (-1..=1).all(|dc| {
                    let u = at(r + dr, c + dc);
                    // Earlier neighbours must be strictly lower, later ones no higher.
                    if (dr, dc) < (0, 0) { u < v } else { u <= v }
                })
            });
            if is_peak {
                peaks.push((r, c));
            }
        }
    }
    // Sub-pixel offsets (rows, columns) from three pixels along each axis.
    let parabola = |minus: f64, centre: f64, plus: f64| {
        let curvature = minus - 2.0 * centre + plus;
        if curvature < -1e-9 {
            (0.5 * (minus - plus) / curvature).clamp(-1.0, 1.0)
        } else {
            0.0
        }
    };
    let three_point: Vec<(f64, f64)> = peaks
        .iter()
        .map(|&(r, c)| {
            let centre = log(r, c);
            (
                r as f64 + parabola(log(r - 1, c), centre, log(r + 1, c)),
                c as f64 + parabola(log(r, c - 1), centre, log(r, c + 1)),
            )
        })
        .collect();
    let sigma2 = CORNER_SIGMA_PIXELS * CORNER_SIGMA_PIXELS;
    peaks
        .iter()
        .enumerate()
        .map(|(k, &(r, c))| {
            let own = three_point[k];
            // Whether pixel (pr, pc) is nearer another vertex than this one.
            let foreign = |pr: isize, pc: isize| {
                let d2 = |p: (f64, f64)| (p.0 - pr as f64).powi(2) + (p.1 - pc as f64).powi(2);
                let mine = d2(own);
                three_point
                    .iter()
                    .enumerate()
                    .any(|(j, &p)| j != k && d2(p) < mine)
            };
            let centre = log(r, c);
            let axis = |(mr, mc): (isize, isize),
                        (pr, pc): (isize, isize),
                        fallback: f64,
                        at: f64| {
                match (foreign(mr, mc), foreign(pr, pc)) {
                    (true, false) => at + (0.5 + sigma2 * (log(pr, pc) - centre)).clamp(-1.0, 1.0),
                    (false, true) => at - (0.5 + sigma2 * (log(mr, mc) - centre)).clamp(-1.0, 1.0),
                    _ => fallback,
                }
            };
            let row = axis((r - 1, c), (r + 1, c), own.0, r as f64);
            let col = axis((r, c - 1), (r, c + 1), own.1, c as f64);
            mask.frame.pixel_centre(row, col)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mask::{CANONICAL_FRAME, rasterize};
    use crate::panel::Panel;

    /// Rasterizes the polygon `truth` and checks that each vertex is found within 0.01 px.
    fn assert_corners_recovered(truth: [(f64, f64); 4]) {
        let s = CANONICAL_FRAME.cm_per_pixel;
        let truth = truth.map(|(x, y)| Point::new(x, y));
        let found = find_corners(&rasterize(&Panel::polygon(truth.to_vec())));
        assert_eq!(found.len(), 4);
        for t in truth {
            let nearest = found
                .iter()
                .map(|p| (*p - t).hypot())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 0.01 * s, "{t:?}: {nearest}");
        }
    }

    #[test]
    fn a_square_has_its_four_corners_in_place() {
        assert_corners_recovered([(-20.3, -20.3), (20.3, -20.3), (20.3, 20.3), (-20.3, 20.3)]);
    }

    #[test]
    fn weak_and_flat_regions_are_not_corners() {
        let mut m = crate::mask::Mask::empty(CANONICAL_FRAME);
        m.corners[10 * 128 + 10] = CORNER_THRESHOLD * 0.9;
        // A plateau of equal values yields one corner, not four.
        for i in [50 * 128 + 50, 50 * 128 + 51, 51 * 128 + 50, 51 * 128 + 51] {
            m.corners[i] = 0.8;
        }
        assert_eq!(find_corners(&m).len(), 1);
    }

    #[test]
    fn two_close_vertices_keep_their_positions() {
        // Two vertices 2.2 pixels apart on the short side of a long thin quadrilateral.
        assert_corners_recovered([(-30.0, -1.45), (30.0, -1.45), (30.0, 1.46), (-29.7, 1.46)]);
    }
}
