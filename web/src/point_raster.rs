//! The scan's points as pixels: each projected point a small square in one of the depth shades,
//! written into an RGBA buffer far points first, so that the canvas takes all of them in one
//! `putImageData` in place of a `fillRect` call per point.

use crate::orbit::Projected;

/// An RGBA image, row by row from the top left, 4 bytes a pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct PointRaster {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// The pixels; a pixel no point covers is transparent (all zero).
    pub rgba: Vec<u8>,
}

/// Draws `projected` (sorted far to near) as squares of `size` pixels centred on each point,
/// in `shades` (far to near, one per equal share of the points), on a transparent
/// `width` × `height` image. Squares are snapped to whole pixels; the parts off the image are
/// cut.
pub fn raster_points(
    projected: &[Projected],
    width: usize,
    height: usize,
    size: f64,
    shades: &[[u8; 3]],
) -> PointRaster {
    let mut rgba = vec![0; width * height * 4];
    let side = size.round().max(1.0) as i64;
    let bucket = projected.len().div_ceil(shades.len().max(1)).max(1);
    for (shade, chunk) in projected.chunks(bucket).enumerate() {
        let [r, g, b] = shades[shade.min(shades.len() - 1)];
        for p in chunk {
            let (x0, y0) = (
                (p.x - size / 2.0).round() as i64,
                (p.y - size / 2.0).round() as i64,
            );
            for y in y0.max(0)..(y0 + side).min(height as i64) {
                for x in x0.max(0)..(x0 + side).min(width as i64) {
                    let at = (y as usize * width + x as usize) * 4;
                    rgba[at..at + 4].copy_from_slice(&[r, g, b, 255]);
                }
            }
        }
    }
    PointRaster {
        width,
        height,
        rgba,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    fn at(x: f64, y: f64, depth: f64) -> Projected {
        Projected { x, y, depth }
    }

    fn pixel(raster: &PointRaster, x: usize, y: usize) -> [u8; 4] {
        let i = (y * raster.width + x) * 4;
        raster.rgba[i..i + 4].try_into().unwrap()
    }

    #[wasm_bindgen_test]
    fn a_point_covers_its_square_and_nothing_else() {
        let raster = raster_points(&[at(2.0, 3.0, 0.0)], 6, 6, 2.0, &[[10, 20, 30]]);
        let covered: Vec<(usize, usize)> = (0..6)
            .flat_map(|y| (0..6).map(move |x| (x, y)))
            .filter(|&(x, y)| pixel(&raster, x, y)[3] == 255)
            .collect();
        assert_eq!(covered, [(1, 2), (2, 2), (1, 3), (2, 3)]);
        assert_eq!(pixel(&raster, 1, 2), [10, 20, 30, 255]);
        assert_eq!(pixel(&raster, 0, 0), [0, 0, 0, 0]);
    }

    #[wasm_bindgen_test]
    fn nearer_points_cover_farther_ones_in_their_own_shade() {
        let far_to_near = [at(2.0, 2.0, -1.0), at(2.0, 2.0, 1.0)];
        let raster = raster_points(&far_to_near, 4, 4, 2.0, &[[1, 1, 1], [9, 9, 9]]);
        assert_eq!(pixel(&raster, 2, 2), [9, 9, 9, 255]);
    }

    #[wasm_bindgen_test]
    fn points_at_the_edge_are_cut_not_wrapped() {
        let raster = raster_points(
            &[at(0.0, 0.0, 0.0), at(4.0, 4.0, 0.0)],
            4,
            4,
            2.0,
            &[[5, 5, 5]],
        );
        let count = raster.rgba.chunks(4).filter(|p| p[3] == 255).count();
        assert_eq!(count, 2, "one pixel of each corner point");
        assert_eq!(pixel(&raster, 0, 0)[3], 255);
        assert_eq!(pixel(&raster, 3, 3)[3], 255);
    }
}
