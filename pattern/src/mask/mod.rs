//! Two-channel panel masks in a canonical frame that keeps absolute size, and the way back.
//!
//! # The canonical frame
//!
//! A mask is `height × width` pixels, each [`CM_PER_PIXEL`] cm square. The panel's 2D bounding
//! box centre sits at the mask centre; x runs right along columns, y runs *up* against rows.
//! Pixel (row `r`, column `c`) covers `x ∈ [(c − width/2)·s, (c + 1 − width/2)·s]`,
//! `y ∈ [(height/2 − r − 1)·s, (height/2 − r)·s]` (s = cm per pixel), so its centre is at
//! `x = (c + 0.5 − width/2) · s`, `y = (height/2 − r − 0.5) · s`. [`MASK_SIZE`]² at
//! [`CM_PER_PIXEL`] spans [`MASK_EXTENT_CM`] cm, which holds the largest panel of every
//! template and of its samples. A vectorized panel comes back in this frame: centred on its
//! bounding box, unplaced in 3D.
//!
//! # The two channels
//!
//! * **Fill** (channel 0): the fraction of each pixel's square that lies inside the panel, in
//!   `[0, 1]` (exact area coverage, anti-aliased). The outline is its 0.5 level line.
//! * **Corners** (channel 1): a Gaussian blob of standard deviation [`CORNER_SIGMA_PIXELS`]
//!   pixels and height 1 centred on every vertex of the loop, collinear vertices included;
//!   overlapping blobs combine by their maximum, so each vertex keeps its own peak. A pixel
//!   holds `max_v exp(−|centre − v|² / (2σ²))` with distances in pixels.
//!
//! Both channels are what the network regresses per panel slot (with binary cross-entropy);
//! [`Mask::to_channels`] and [`Mask::from_channels`] give the `2 × H × W` layout.
//!
//! # The round trip
//!
//! [`vectorize`] takes the vertices from the corner channel ([`find_corners`]), orders them
//! along the fill's outline ([`trace_outer_contour`]) and fits each edge. On 2,200 sampled
//! panels (20 seeds of each of the 19 garment types; `examples/mask_round_trip.rs`) the mean
//! Panel L2 is 0.04 cm and 99.7% of panels keep their edge count at 128 px of 1.32 cm, so
//! [`MASK_SIZE`] stays 128. What it cannot recover: two vertices under about 2 px apart merge
//! into one peak, and a vertex within a fifth of a pixel of another part of the outline may be
//! ordered along the wrong part.

mod contour;
mod corners;
mod fit;
mod rasterize;
mod vectorize;

pub use contour::trace_outer_contour;
pub use corners::{CORNER_THRESHOLD, find_corners};
pub use rasterize::{rasterize, rasterize_in};
pub use vectorize::{VectorizeError, vectorize};

/// Rows and columns of a canonical mask.
pub const MASK_SIZE: usize = 128;

/// The side of one pixel in cm.
pub const CM_PER_PIXEL: f64 = 1.32;

/// The side of the canonical mask in cm.
pub const MASK_EXTENT_CM: f64 = MASK_SIZE as f64 * CM_PER_PIXEL;

/// The standard deviation, in pixels, of the corner channel's blob at each vertex.
pub const CORNER_SIGMA_PIXELS: f64 = 1.0;

/// The number of channels of a mask: fill, then corners.
pub const MASK_CHANNELS: usize = 2;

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

/// A two-channel panel mask (see the module docs), each channel row-major with row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// The grid and scale.
    pub frame: MaskFrame,
    /// `height × width` fill coverages in `[0, 1]`.
    pub fill: Vec<f32>,
    /// `height × width` corner heatmap values in `[0, 1]`.
    pub corners: Vec<f32>,
}

impl MaskFrame {
    /// The frame position (cm) of the centre of pixel (row, col); fractional indices
    /// interpolate.
    pub fn pixel_centre(&self, row: f64, col: f64) -> kurbo::Point {
        kurbo::Point::new(
            (col + 0.5 - self.width as f64 / 2.0) * self.cm_per_pixel,
            (self.height as f64 / 2.0 - row - 0.5) * self.cm_per_pixel,
        )
    }

    /// The fractional (row, col) whose pixel centre is at frame position `p` (cm).
    pub fn pixel_of(&self, p: kurbo::Point) -> (f64, f64) {
        (
            self.height as f64 / 2.0 - 0.5 - p.y / self.cm_per_pixel,
            p.x / self.cm_per_pixel + self.width as f64 / 2.0 - 0.5,
        )
    }

    /// The number of pixels of one channel.
    pub fn len(&self) -> usize {
        self.height * self.width
    }

    /// Whether the grid has no pixels.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Mask {
    /// A mask with both channels zero.
    pub fn empty(frame: MaskFrame) -> Mask {
        Mask {
            frame,
            fill: vec![0.0; frame.len()],
            corners: vec![0.0; frame.len()],
        }
    }

    /// A mask from `2 × height × width` values (fill, then corners), e.g. a network output.
    ///
    /// Returns `None` when the length does not match the frame.
    pub fn from_channels(frame: MaskFrame, values: &[f32]) -> Option<Mask> {
        if values.len() != MASK_CHANNELS * frame.len() {
            return None;
        }
        let (fill, corners) = values.split_at(frame.len());
        Some(Mask {
            frame,
            fill: fill.to_vec(),
            corners: corners.to_vec(),
        })
    }

    /// The `2 × height × width` values: the fill channel, then the corner channel.
    pub fn to_channels(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(MASK_CHANNELS * self.frame.len());
        out.extend_from_slice(&self.fill);
        out.extend_from_slice(&self.corners);
        out
    }

    /// The fill coverage of pixel (row, col); 0 outside the grid.
    pub fn fill_at(&self, row: isize, col: isize) -> f32 {
        self.index(row, col).map_or(0.0, |i| self.fill[i])
    }

    /// The corner heatmap value of pixel (row, col); 0 outside the grid.
    pub fn corner_at(&self, row: isize, col: isize) -> f32 {
        self.index(row, col).map_or(0.0, |i| self.corners[i])
    }

    /// The panel's area in cm² as the fill channel measures it.
    pub fn fill_area(&self) -> f64 {
        let s = self.frame.cm_per_pixel;
        self.fill.iter().map(|&v| v as f64).sum::<f64>() * s * s
    }

    /// Whether any pixel on the border has fill (the panel may not fit).
    pub fn touches_border(&self) -> bool {
        let (h, w) = (self.frame.height as isize, self.frame.width as isize);
        let set = |r, c| self.fill_at(r, c) > 0.0;
        (0..w).any(|c| set(0, c) || set(h - 1, c)) || (0..h).any(|r| set(r, 0) || set(r, w - 1))
    }

    fn index(&self, row: isize, col: isize) -> Option<usize> {
        let (h, w) = (self.frame.height as isize, self.frame.width as isize);
        (row >= 0 && col >= 0 && row < h && col < w).then(|| (row * w + col) as usize)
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
        let (r, c) = f.pixel_of(f.pixel_centre(3.25, 7.5));
        assert!((r - 3.25).abs() < 1e-12 && (c - 7.5).abs() < 1e-12);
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
    fn outside_pixels_read_as_zero() {
        let m = Mask::empty(CANONICAL_FRAME);
        assert_eq!(m.fill_at(-1, 0), 0.0);
        assert_eq!(m.corner_at(0, MASK_SIZE as isize), 0.0);
        assert_eq!(m.fill_area(), 0.0);
        assert!(!m.touches_border());
    }

    #[test]
    fn channels_round_trip() {
        let mut m = Mask::empty(CANONICAL_FRAME);
        m.fill[5] = 0.25;
        m.corners[7] = 1.0;
        let values = m.to_channels();
        assert_eq!(values.len(), MASK_CHANNELS * MASK_SIZE * MASK_SIZE);
        assert_eq!(Mask::from_channels(CANONICAL_FRAME, &values), Some(m));
        assert_eq!(Mask::from_channels(CANONICAL_FRAME, &values[1..]), None);
    }
}
