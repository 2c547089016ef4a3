//! Exports for cutting and printing: SVG and DXF-AAMA (the JSON format lives in [`crate::json`]).

pub mod dxf;
mod layout;
mod seam;
pub mod svg;

pub use layout::{LaidOutPanel, lay_out};
pub use seam::{DEFAULT_SEAM_ALLOWANCE_CM, seam_allowance_outline};
