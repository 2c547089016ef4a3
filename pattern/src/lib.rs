//! Sewing patterns for PersonalTailor: the data model, the JSON format, template sampling,
//! panel classes, geometry, panel masks, validation and exports (SVG, tiled PDF, DXF-AAMA and
//! DXF-ASTM, PNG).
//!
//! Everything is in cm, in each panel's own 2D frame with y up. The crate knows nothing of
//! the network or the browser and builds for native targets and wasm32.

pub mod body_landmarks;
pub mod classes;
pub mod curve;
pub mod edge;
pub mod export;
pub mod fold;
pub mod garment_sets;
pub mod geometry;
pub mod grading;
pub mod json;
mod linear_solve;
pub mod mask;
pub mod metrics;
pub mod normalize;
pub mod panel;
pub mod parameters;
pub mod pattern;
pub mod reshape;
pub mod rotation;
pub mod sampling;
pub mod seam_truing;
pub mod sketch_fit;
pub mod stitch;
pub mod stitch_lengths;
pub mod templates;
pub mod validation;

pub use curve::Curve;
pub use edge::Edge;
pub use json::FormatError;
pub use panel::Panel;
pub use pattern::{Dialect, Pattern};
pub use rotation::Quaternion;
pub use seam_truing::{TruingReport, true_seams, true_seams_holding};
pub use stitch::{Stitch, StitchSide};
pub use stitch_lengths::{StitchMismatch, stitch_mismatches};
