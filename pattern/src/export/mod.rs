//! Exports for cutting and printing, all made in memory (bytes or text, no file system), so the
//! command line and the browser share them:
//! - [`svg`]: what the editor shows, true to scale, for viewing and for plotters or laser cutters;
//! - [`pdf`]: a tiled PDF to print at home on A4 or US Letter and tape together;
//! - [`dxf`]: DXF-AAMA and DXF-ASTM, for pattern-making and CAD software and industrial cutters;
//! - [`png`]: a picture of the sheet at a chosen resolution, to send or put in a tech pack;
//! - the pattern JSON itself lives in [`crate::json`] (it opens again in the app).

pub mod drawing;
pub mod dxf;
mod font;
pub mod layout;
pub mod pdf;
pub mod png;
mod raster;
pub mod seam;
pub mod svg;
mod units;

pub use layout::{LaidOutPanel, is_drawable, lay_out};
pub use seam::{
    DEFAULT_SEAM_ALLOWANCE_CM, MAX_SEAM_ALLOWANCE_CM, OutlinePoint, seam_allowance_outline,
    seam_allowance_points, usable_seam_allowance,
};
pub use units::{CM_PER_INCH, Units};
