//! Turns the network's raw prediction into a sewing pattern: each predicted slot's outline (from
//! its mask by the pattern crate's vectorizer, or from the learned outline head), placed in 3D by
//! its predicted rotation and translation, with the predicted stitches between their edges.
//! [`PatternPredictor`] is the inference API the command line and the web app share.

mod instruction;
mod outline;
mod predictor;
mod scan_cloud;

pub use instruction::instruction_prompt;
pub use outline::{OutlineSource, learned_panel, mask_panel};
pub use predictor::{
    PatternPredictor, PredictError, PredictedPattern, RecognizedScan, no_pause,
    prediction_to_pattern,
};
pub use scan_cloud::{PRESENCE_VIEWS, SAMPLING_SEED, SCAN_POINTS, scan_cloud};
