//! PNG export: a picture of the pattern sheet as the editor lays it out (cut and sewing lines,
//! stitched edges in their colours, names, stitch numbers, grainlines) with a scale bar, at a
//! chosen resolution, to send to a client or put in a tech pack. Painted by [`super::raster`],
//! encoded by the `image` crate; a `pHYs` chunk records the resolution, so that the picture
//! prints true to scale.

use image::codecs::png::PngEncoder;
use image::{ExtendedColorType, ImageEncoder};

use super::drawing::draw;
pub use super::raster::SCALE_BAND_CM;
use super::raster::{paint, picture_size};
use super::units::{CM_PER_INCH, Units};
use crate::pattern::Pattern;

/// The most pixels a PNG export may have (about 100 MB of memory while it is painted).
pub const MAX_PIXELS: u64 = 24_000_000;

/// The lowest and highest resolutions taken, in dots per inch.
pub const DPI_RANGE: (f64, f64) = (10.0, 1200.0);

/// The resolution the editor and `tailor render --png` start from.
pub const DEFAULT_DPI: f64 = 50.0;

/// Centimetres per metre (the unit of `pHYs`).
const CM_PER_M: f64 = 100.0;

/// What a PNG export is made with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PngOptions {
    /// The resolution in dots per inch.
    pub dpi: f64,
    /// The seam allowance in cm (0 for none).
    pub seam_allowance_cm: f64,
    /// The unit of the scale bar.
    pub units: Units,
}

impl Default for PngOptions {
    fn default() -> PngOptions {
        PngOptions {
            dpi: DEFAULT_DPI,
            seam_allowance_cm: super::DEFAULT_SEAM_ALLOWANCE_CM,
            units: Units::Cm,
        }
    }
}

/// Why a PNG could not be made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PngError {
    /// The resolution is outside [`DPI_RANGE`] or not a number.
    #[error("a resolution of {0} dpi cannot be used: choose one from 10 to 1200 dpi")]
    Resolution(f64),
    /// The picture would have more than [`MAX_PIXELS`].
    #[error(
        "at {dpi} dpi the picture would be {width} × {height} pixels, more than the {max} million \
         a PNG may have: choose {fits} dpi or less"
    )]
    TooLarge {
        /// The resolution asked for.
        dpi: f64,
        /// The width it would give, in pixels.
        width: u64,
        /// The height it would give, in pixels.
        height: u64,
        /// [`MAX_PIXELS`] in millions.
        max: u64,
        /// The highest whole resolution that fits.
        fits: u64,
    },
    /// The pattern has no panel that can be drawn.
    #[error("the pattern has no panel to draw")]
    Empty,
    /// The encoder failed.
    #[error("the PNG could not be written: {0}")]
    Encode(String),
}

/// The picture's size in pixels for `pattern` with `options`.
pub fn png_size(pattern: &Pattern, options: &PngOptions) -> (u64, u64) {
    let drawing = draw(pattern, options.seam_allowance_cm, options.units);
    picture_size(&drawing, options.dpi / CM_PER_INCH)
}

/// The pattern sheet as PNG bytes (8-bit RGB).
pub fn to_png(pattern: &Pattern, options: &PngOptions) -> Result<Vec<u8>, PngError> {
    let dpi = options.dpi;
    if !(DPI_RANGE.0..=DPI_RANGE.1).contains(&dpi) {
        return Err(PngError::Resolution(dpi));
    }
    let drawing = draw(pattern, options.seam_allowance_cm, options.units);
    if drawing.pieces.is_empty() {
        return Err(PngError::Empty);
    }
    let px_per_cm = dpi / CM_PER_INCH;
    let (width, height) = picture_size(&drawing, px_per_cm);
    if width * height > MAX_PIXELS {
        // Pixels grow with the square of the resolution.
        let fits = dpi * (MAX_PIXELS as f64 / (width * height) as f64).sqrt();
        return Err(PngError::TooLarge {
            dpi,
            width,
            height,
            max: MAX_PIXELS / 1_000_000,
            fits: fits.floor() as u64,
        });
    }
    let pixmap = paint(&drawing, options.units, px_per_cm)
        .ok_or_else(|| PngError::Encode(format!("no {width} × {height} canvas")))?;
    // The background is opaque, so tiny-skia's premultiplied RGBA is plain RGB plus alpha 255.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|px| [px[0], px[1], px[2]])
        .collect();
    let (columns, rows) = (pixmap.width(), pixmap.height());
    drop(pixmap);
    let mut bytes = Vec::new();
    PngEncoder::new(&mut bytes)
        .write_image(&rgb, columns, rows, ExtendedColorType::Rgb8)
        .map_err(|e| PngError::Encode(e.to_string()))?;
    Ok(with_resolution(bytes, dpi))
}

/// `png` with a `pHYs` chunk (pixels per metre) right after its header chunk.
fn with_resolution(png: Vec<u8>, dpi: f64) -> Vec<u8> {
    // The 8-byte signature, then IHDR: length (4), type (4), 13 bytes of data, CRC (4).
    const AFTER_IHDR: usize = 8 + 4 + 4 + 13 + 4;
    if png.len() < AFTER_IHDR || &png[12..16] != b"IHDR" {
        return png;
    }
    let per_metre = (dpi / CM_PER_INCH * CM_PER_M).round() as u32;
    let mut chunk = Vec::with_capacity(21);
    chunk.extend_from_slice(&9u32.to_be_bytes());
    chunk.extend_from_slice(b"pHYs");
    chunk.extend_from_slice(&per_metre.to_be_bytes());
    chunk.extend_from_slice(&per_metre.to_be_bytes());
    chunk.push(1); // the unit is the metre
    let crc = crc32fast::hash(&chunk[4..]);
    chunk.extend_from_slice(&crc.to_be_bytes());
    let mut out = Vec::with_capacity(png.len() + chunk.len());
    out.extend_from_slice(&png[..AFTER_IHDR]);
    out.extend_from_slice(&chunk);
    out.extend_from_slice(&png[AFTER_IHDR..]);
    out
}
