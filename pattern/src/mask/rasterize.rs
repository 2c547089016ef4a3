//! Panel → mask: exact area coverage of the flattened outline, and a Gaussian blob per vertex.

use kurbo::{Point, Vec2};

use super::{CANONICAL_FRAME, CORNER_SIGMA_PIXELS, Mask, MaskFrame};
use crate::panel::Panel;

/// Flattening tolerance as a fraction of a pixel.
const FLATTEN_PIXELS: f64 = 0.02;

/// Coverages this close to 0 or 1 are rounding errors and read as 0 or 1.
const ROUNDING: f64 = 1e-9;

/// Blobs are drawn out to this many standard deviations (beyond, values are below 1.2e-4).
const BLOB_REACH_SIGMAS: f64 = 4.25;

/// The panel's mask in the canonical frame.
pub fn rasterize(panel: &Panel) -> Mask {
    rasterize_in(panel, CANONICAL_FRAME)
}

/// The panel's mask in `frame`, its bounding-box centre on the mask centre (see the module docs).
pub fn rasterize_in(panel: &Panel, frame: MaskFrame) -> Mask {
    let offset: Vec2 = panel.bounding_box().center().to_vec2();
    // Continuous pixel coordinates: u along columns, v down rows, pixel (r, c) = [c, c+1]×[r, r+1].
    let to_pixels = |p: Point| {
        let (row, col) = frame.pixel_of(p - offset);
        Point::new(col + 0.5, row + 0.5)
    };
    let polygon: Vec<Point> = panel
        .flatten(FLATTEN_PIXELS * frame.cm_per_pixel)
        .into_iter()
        .map(to_pixels)
        .collect();
    let mut mask = Mask::empty(frame);
    fill_coverage(&polygon, frame, &mut mask.fill);
    for vertex in panel.loop_points() {
        draw_blob(to_pixels(vertex), frame, &mut mask.corners);
    }
    mask
}

/// Accumulates the signed area each side leaves to its right, row by row, then takes running
/// sums along each row (the winding number's coverage; nonzero fill).
fn fill_coverage(polygon: &[Point], frame: MaskFrame, out: &mut [f32]) {
    let (h, w) = (frame.height, frame.width);
    // One extra column per row takes what falls right of the grid.
    let mut acc = vec![0.0f64; h * (w + 1)];
    let n = polygon.len();
    let clamp_x = |p: Point| Point::new(p.x.clamp(0.0, w as f64), p.y);
    for i in 0..n {
        let (a, b) = (clamp_x(polygon[i]), clamp_x(polygon[(i + 1) % n]));
        if a.y == b.y {
            continue;
        }
        let (dir, top, bottom) = if a.y < b.y { (1.0, a, b) } else { (-1.0, b, a) };
        let dxdy = (bottom.x - top.x) / (bottom.y - top.y);
        let first = top.y.max(0.0).floor() as usize;
        let last = (bottom.y.ceil().max(0.0) as usize).min(h);
        for row in first..last {
            let y0 = top.y.max(row as f64);
            let y1 = bottom.y.min(row as f64 + 1.0);
            if y1 <= y0 {
                continue;
            }
            let xa = top.x + (y0 - top.y) * dxdy;
            let xb = top.x + (y1 - top.y) * dxdy;
            add_piece(
                &mut acc[row * (w + 1)..(row + 1) * (w + 1)],
                xa.min(xb),
                xa.max(xb),
                dir * (y1 - y0),
            );
        }
    }
    for row in 0..h {
        let mut sum = 0.0;
        for col in 0..w {
            sum += acc[row * (w + 1) + col];
            // Rounding leaves traces of the order of 1e-16 where the coverage is 0 or 1.
            let v = sum.abs();
            out[row * w + col] = if v < ROUNDING {
                0.0
            } else if v > 1.0 - ROUNDING {
                1.0
            } else {
                v as f32
            };
        }
    }
}

/// Adds a side's piece within one row, spanning `x0 ≤ x1` and `height` rows (signed): pixel
/// `i` gains `height` times the mean over the piece of the part of `[i, i+1]` right of it.
fn add_piece(row: &mut [f64], x0: f64, x1: f64, height: f64) {
    // ∫_{-∞}^{v} clamp(s, 0, 1) ds.
    let ramp = |v: f64| {
        if v <= 0.0 {
            0.0
        } else if v <= 1.0 {
            0.5 * v * v
        } else {
            v - 0.5
        }
    };
    let width = x1 - x0;
    let covered = |u: f64| {
        if width < 1e-9 {
            (u - 0.5 * (x0 + x1)).clamp(0.0, 1.0)
        } else {
            (ramp(u - x0) - ramp(u - x1)) / width
        }
    };
    let last = row.len() - 1;
    let mut before = 0.0;
    let start = (x0.floor() as usize).min(last);
    let end = (x1.ceil() as usize).min(last);
    for (i, cell) in row.iter_mut().enumerate().take(end + 1).skip(start) {
        let now = if i == last {
            1.0
        } else {
            covered(i as f64 + 1.0)
        };
        *cell += height * (now - before);
        before = now;
    }
}

/// Raises the corner channel to a unit Gaussian blob centred at pixel position `centre`.
fn draw_blob(centre: Point, frame: MaskFrame, out: &mut [f32]) {
    let sigma = CORNER_SIGMA_PIXELS;
    let reach = BLOB_REACH_SIGMAS * sigma;
    // Pixel centres are at (c + 0.5, r + 0.5).
    let range = |at: f64, size: usize| {
        let lo = (at - 0.5 - reach).ceil().max(0.0) as usize;
        let hi = ((at - 0.5 + reach).floor() + 1.0).clamp(0.0, size as f64) as usize;
        lo..hi
    };
    for row in range(centre.y, frame.height) {
        for col in range(centre.x, frame.width) {
            let d2 = (Point::new(col as f64 + 0.5, row as f64 + 0.5) - centre).hypot2();
            let value = (-d2 / (2.0 * sigma * sigma)).exp() as f32;
            let cell = &mut out[row * frame.width + col];
            *cell = cell.max(value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rectangle(x0: f64, y0: f64, x1: f64, y1: f64) -> Panel {
        Panel::polygon(vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ])
    }

    #[test]
    fn coverage_sums_to_the_area() {
        let s = CANONICAL_FRAME.cm_per_pixel;
        for panel in [
            rectangle(0.0, 0.0, 33.3, 21.7),
            Panel::polygon(vec![
                Point::new(0.0, 0.0),
                Point::new(40.0, 3.0),
                Point::new(17.0, 29.0),
            ]),
        ] {
            let m = rasterize(&panel);
            assert!((m.fill_area() - panel.area()).abs() < 1e-3 * s * s);
            assert!(m.fill.iter().all(|&v| (0.0..=1.0).contains(&v)));
        }
    }

    #[test]
    fn an_edge_through_a_pixel_covers_its_share() {
        // 10.25 pixels wide: the last column is a quarter covered, inner columns full.
        let s = CANONICAL_FRAME.cm_per_pixel;
        let m = rasterize(&rectangle(0.0, 0.0, 10.25 * s, 10.0 * s));
        let row = 64;
        let values: Vec<f32> = (0..128)
            .map(|c| m.fill_at(row, c))
            .filter(|&v| v > 0.0)
            .collect();
        assert_eq!(values.len(), 12);
        let partial: f32 = values.iter().filter(|&&v| v < 1.0).sum();
        assert!((partial - 0.25).abs() < 1e-5, "{values:?}");
    }

    #[test]
    fn a_clockwise_panel_fills_the_same() {
        let ccw = rectangle(0.0, 0.0, 30.0, 20.0);
        let mut cw = ccw.clone();
        cw.vertices.reverse();
        assert_eq!(rasterize(&ccw).fill, rasterize(&cw).fill);
    }

    #[test]
    fn every_vertex_gets_a_unit_peak() {
        let s = CANONICAL_FRAME.cm_per_pixel;
        // Vertices 10 and 5 pixels from the box centre fall on pixel boundaries.
        let p = rectangle(0.0, 0.0, 20.0 * s, 10.0 * s);
        let m = rasterize(&p);
        let (frame, centre) = (m.frame, p.bounding_box().center().to_vec2());
        for v in p.vertices {
            let (r, c) = frame.pixel_of(v - centre);
            // The four pixels around the vertex share the peak, half a pixel off in x and y.
            let value = m.corner_at((r - 0.5).round() as isize, (c - 0.5).round() as isize);
            assert!((value - (-0.25f32).exp()).abs() < 1e-5, "{value}");
        }
        assert!(m.corners.iter().all(|&v| (0.0..=1.0).contains(&v)));
    }

    #[test]
    fn mask_is_centred_on_the_bounding_box() {
        let p = Panel::polygon(vec![
            Point::new(100.0, 50.0),
            Point::new(120.0, 50.0),
            Point::new(120.0, 60.0),
        ]);
        let m = rasterize(&p);
        let (mut sum_r, mut sum_c, mut n) = (0.0, 0.0, 0.0);
        for r in 0..m.frame.height {
            for c in 0..m.frame.width {
                let v = m.fill[r * m.frame.width + c] as f64;
                sum_r += v * r as f64;
                sum_c += v * c as f64;
                n += v;
            }
        }
        // The triangle's centroid sits right of and below its box centre, at (10/3, -5/3) cm.
        let centroid = m.frame.pixel_centre(sum_r / n, sum_c / n);
        assert!((centroid.x - 10.0 / 3.0).abs() < 0.02, "{centroid:?}");
        assert!((centroid.y + 5.0 / 3.0).abs() < 0.02, "{centroid:?}");
    }
}
