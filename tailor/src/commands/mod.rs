//! One module per subcommand, and what they share.

pub mod datagen;
pub mod drape;
pub mod eval;
pub mod frames;
pub mod merge;
pub mod predict;
pub mod predict_batch;
pub mod quantize;
pub mod render;
pub mod sample;
pub mod shard;
pub mod sketch_arg;
pub mod train;
pub mod transfers;
pub mod validate;
pub mod wild;

use std::path::Path;

use anyhow::{Context, Result};
use pattern::Pattern;

/// Reads a pattern file (JSON).
pub fn read_pattern(path: &Path) -> Result<Pattern> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    Pattern::from_json(&text).with_context(|| format!("parsing {}", path.display()))
}
