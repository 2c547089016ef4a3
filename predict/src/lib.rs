//! Turns the network's raw prediction into a sewing pattern: each predicted slot's outline (from
//! its mask by the pattern crate's vectorizer, or from the learned outline head), placed in 3D by
//! its predicted rotation and translation, with the predicted stitches between their edges.
//! [`PatternPredictor`] is the inference API the command line and the web app share.

mod decode_memo;
mod front_closing;
mod garment_vote;
mod instruction_prompt;
mod outline;
mod pattern_predictor;
mod reshaping;
mod scan_cloud;
mod sketching;
mod stage;
mod typical_outline;

pub use decode_memo::{DECODE_MEMO_CAPACITY, DecodeMemo};
pub use front_closing::close_front;
pub use garment_vote::garment_vote;
pub use instruction_prompt::instruction_prompt;
pub use outline::{OutlineSource, learned_panel, mask_panel};
pub use pattern_predictor::{
    PatternPredictor, PredictError, PredictedPattern, RecognizedScan, prediction_to_pattern,
    prediction_to_untrued_pattern,
};
pub use reshaping::{apply_reshapes, hem_round, panel_length, reshaped_part_of};
pub use scan_cloud::{PRESENCE_VIEWS, SAMPLING_SEED, SCAN_POINTS, scan_cloud};
pub use sketching::{apply_sketches, drawn_sketch};
pub use stage::{Stage, no_pause};
pub use typical_outline::{TypicalOutlines, TypicalPanel, apply_typical_outlines};

/// The device the network runs on (flex on the CPU, wgpu/WebGPU on the GPU).
pub use model::Device;
/// Choosing and testing the compute device at start-up.
pub use model::compute;
/// A scan after the network's encoders; every edit decodes it again.
pub use model::inference::EncodedScan;
/// A drawn silhouette as the network's stroke sequence, and a hand drawing's strokes joined and
/// closed as one outline.
pub use model::sketch_strokes::{closed_drawing, joined_strokes, strokes_from_polyline};
