//! Panel → mask: scanline filling of the flattened outline at pixel centres.

use kurbo::{Point, Vec2};

use super::{CANONICAL_FRAME, Mask, MaskFrame};
use crate::panel::Panel;

/// Flattening tolerance as a fraction of a pixel.
const FLATTEN_PIXELS: f64 = 0.02;

/// The centre of the panel's bounding box: the point that lands on the mask centre.
pub fn bounding_box_centre(panel: &Panel) -> Point {
    panel.bounding_box().center()
}

/// The panel's mask in the canonical frame.
pub fn rasterize(panel: &Panel) -> Mask {
    rasterize_in(panel, CANONICAL_FRAME)
}

/// The panel's mask in `frame`, its bounding-box centre on the mask centre (even-odd fill).
pub fn rasterize_in(panel: &Panel, frame: MaskFrame) -> Mask {
    let offset: Vec2 = bounding_box_centre(panel).to_vec2();
    let polygon: Vec<Point> = panel
        .flatten(FLATTEN_PIXELS * frame.cm_per_pixel)
        .into_iter()
        .map(|p| p - offset)
        .collect();
    let mut mask = Mask::empty(frame);
    let n = polygon.len();
    let mut crossings = Vec::new();
    for row in 0..frame.height {
        let y = frame.pixel_centre(row as f64, 0.0).y;
        crossings.clear();
        for i in 0..n {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            if (a.y <= y) != (b.y <= y) {
                crossings.push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
            }
        }
        crossings.sort_by(f64::total_cmp);
        for pair in crossings.chunks_exact(2) {
            let s = frame.cm_per_pixel;
            let first = (pair[0] / s + frame.width as f64 / 2.0 - 0.5)
                .ceil()
                .max(0.0) as usize;
            let last = (pair[1] / s + frame.width as f64 / 2.0 - 0.5).floor();
            if last < 0.0 {
                continue;
            }
            let last = (last as usize).min(frame.width - 1);
            for col in first..=last {
                mask.cells[row * frame.width + col] = true;
            }
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_fills_its_area_in_pixels() {
        let side = 33.0;
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(side, 0.0),
            Point::new(side, side),
            Point::new(0.0, side),
        ]);
        let m = rasterize(&p);
        let expected = (side / CANONICAL_FRAME.cm_per_pixel).powi(2);
        assert!((m.count() as f64 - expected).abs() < 2.0 * side / CANONICAL_FRAME.cm_per_pixel);
        assert!(!m.touches_border());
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
                if m.cells[r * m.frame.width + c] {
                    sum_r += r as f64;
                    sum_c += c as f64;
                    n += 1.0;
                }
            }
        }
        // The triangle's centroid sits right of and below its box centre.
        let centroid = m.frame.pixel_centre(sum_r / n, sum_c / n);
        assert!(centroid.x > 0.0 && centroid.y < 0.0);
        assert!(centroid.x < 10.0 && centroid.y > -5.0);
    }
}
