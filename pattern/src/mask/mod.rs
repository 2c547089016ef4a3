//! Binary panel masks in a canonical frame that keeps absolute size, and the way back.
//!
//! # The canonical frame
//!
//! A mask is `height × width` pixels, each [`CM_PER_PIXEL`] cm square. The panel's 2D bounding
//! box centre sits at the mask centre; x runs right along columns, y runs *up* against rows.
//! Pixel (row `r`, column `c`) has its centre at
//! `x = (c + 0.5 − width/2) · s`, `y = (height/2 − r − 0.5) · s` (s = cm per pixel), and is set
//! when that centre lies inside the panel. [`MASK_SIZE`]² at [`CM_PER_PIXEL`] spans
//! [`MASK_EXTENT_CM`] cm, which holds the largest panel of every template and of its samples.
//! A vectorized panel comes back in this frame: centred on its bounding box, unplaced in 3D.

mod contour;
mod fit;
mod rasterize;
mod segment;
mod vectorize;

pub use contour::trace_outer_contour;
pub use rasterize::{bounding_box_centre, rasterize, rasterize_in};
pub use vectorize::{VectorizeError, vectorize, vectorize_with_edge_count};

/// Rows and columns of a canonical mask.
pub const MASK_SIZE: usize = 128;

/// The side of one pixel in cm.
pub const CM_PER_PIXEL: f64 = 1.32;

/// The side of the canonical mask in cm.
pub const MASK_EXTENT_CM: f64 = MASK_SIZE as f64 * CM_PER_PIXEL;

/// The pixel grid of a mask and its scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaskFrame {
    /// Number of rows.
    pub height: usize,
    /// Number of columns.
    pub width: usize,
    /// The side of one pixel in cm.
    pub cm_per_pixel: f64,
}

/// The canonical frame: [`MASK_SIZE`]² pixels of [`CM_PER_PIXEL`] cm.
pub const CANONICAL_FRAME: MaskFrame = MaskFrame {
    height: MASK_SIZE,
    width: MASK_SIZE,
    cm_per_pixel: CM_PER_PIXEL,
};

/// A binary mask, row-major, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// The grid and scale.
    pub frame: MaskFrame,
    /// `height × width` cells, true inside the panel.
    pub cells: Vec<bool>,
}

impl MaskFrame {
    /// The frame position (cm) of the centre of pixel (row, col).
    pub fn pixel_centre(&self, row: f64, col: f64) -> kurbo::Point {
        kurbo::Point::new(
            (col + 0.5 - self.width as f64 / 2.0) * self.cm_per_pixel,
            (self.height as f64 / 2.0 - row - 0.5) * self.cm_per_pixel,
        )
    }
}

impl Mask {
    /// An empty mask on a frame.
    pub fn empty(frame: MaskFrame) -> Mask {
        Mask {
            frame,
            cells: vec![false; frame.width * frame.height],
        }
    }

    /// Whether pixel (row, col) is set; false outside the grid.
    pub fn get(&self, row: isize, col: isize) -> bool {
        let (h, w) = (self.frame.height as isize, self.frame.width as isize);
        row >= 0 && col >= 0 && row < h && col < w && self.cells[(row * w + col) as usize]
    }

    /// The number of set pixels.
    pub fn count(&self) -> usize {
        self.cells.iter().filter(|&&c| c).count()
    }

    /// Whether any set pixel touches the border (the panel may not fit).
    pub fn touches_border(&self) -> bool {
        let (h, w) = (self.frame.height as isize, self.frame.width as isize);
        (0..w).any(|c| self.get(0, c) || self.get(h - 1, c))
            || (0..h).any(|r| self.get(r, 0) || self.get(r, w - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_centres_are_symmetric_about_the_origin() {
        let f = CANONICAL_FRAME;
        let a = f.pixel_centre(0.0, 0.0);
        let b = f.pixel_centre((f.height - 1) as f64, (f.width - 1) as f64);
        assert!((a.x + b.x).abs() < 1e-12 && (a.y + b.y).abs() < 1e-12);
        assert!(a.y > 0.0 && a.x < 0.0);
    }

    #[test]
    fn canonical_frame_holds_the_widest_sampled_panels() {
        // Jackets and tees have the widest panels (up to 161 cm over 200 samples of each type).
        for name in ["jacket", "tee", "skirt_4_panels"] {
            let t = crate::templates::template(name).unwrap();
            for seed in 0..20 {
                let s = crate::sampling::sample(&t, seed).unwrap();
                for (panel_name, panel) in &s.panels {
                    let mask = rasterize(panel);
                    assert!(!mask.touches_border(), "{name}/{panel_name} seed {seed}");
                }
            }
        }
    }

    #[test]
    fn outside_pixels_read_as_unset() {
        let m = Mask::empty(CANONICAL_FRAME);
        assert!(!m.get(-1, 0) && !m.get(0, MASK_SIZE as isize));
        assert_eq!(m.count(), 0);
        assert!(!m.touches_border());
    }
}
