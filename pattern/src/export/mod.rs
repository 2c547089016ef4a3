//! Exports for cutting and printing, all made in memory (bytes or text, no file system), so the
//! command line and the browser share them:
//! - [`svg`]: what the editor shows, true to scale, for viewing and for plotters or laser cutters;
//! - [`pdf`]: a tiled PDF to print at home on A4 or US Letter and tape together;
//! - [`dxf`]: DXF-AAMA, for pattern-making and CAD software and industrial cutters;
//! - the pattern JSON itself lives in [`crate::json`] (it opens again in the app).

pub mod drawing;
pub mod dxf;
pub mod layout;
pub mod pdf;
pub mod seam;
pub mod svg;
mod units;

pub use layout::{LaidOutPanel, is_drawable, lay_out};
pub use seam::{
    DEFAULT_SEAM_ALLOWANCE_CM, MAX_SEAM_ALLOWANCE_CM, seam_allowance_outline, usable_seam_allowance,
};
pub use units::{CM_PER_INCH, Units};
