//! The steps of one prediction, reported as each ends so that a caller can time them, show
//! progress, or hand its thread back to the browser in between.

use std::fmt;

/// A step of a prediction that has just ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// One view of the cloud encoded and its panel vote read (`view` counts from 0).
    Encoded {
        /// Which view.
        view: usize,
    },
    /// The decoder's outputs (masks, outlines, placements, stitches) read back.
    Decoded,
    /// The decoder's outputs for a prompt already decoded, read from the scan's memo instead.
    Recalled,
    /// The panels' outlines fitted, placed in 3D and their stitches assigned: the pattern exists.
    Assembled,
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stage::Encoded { view } => write!(f, "encode view {view}"),
            Stage::Decoded => f.write_str("decode"),
            Stage::Recalled => f.write_str("decoder output recalled"),
            Stage::Assembled => f.write_str("outlines and stitches"),
        }
    }
}

/// The hook of a caller that needs neither timings nor pauses between steps.
pub async fn no_pause(_: Stage) {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stages_name_themselves_for_a_timing_table() {
        assert_eq!(Stage::Encoded { view: 2 }.to_string(), "encode view 2");
        assert_eq!(Stage::Decoded.to_string(), "decode");
        assert_eq!(Stage::Recalled.to_string(), "decoder output recalled");
        assert_eq!(Stage::Assembled.to_string(), "outlines and stitches");
    }
}
