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
pub mod typical;
pub mod validate;
pub mod wild;

use std::path::Path;

use anyhow::{Context, Result};
use pattern::{Panel, Pattern};
use serde_json::Value;

/// The garment type of the dataset garment in `item_dir` and each of its panels with its class
/// slot (from its `meta.json` and `pattern.json`), in the order `meta.json` lists them.
pub fn slotted_panels(item_dir: &Path) -> Result<(String, Vec<(usize, Panel)>)> {
    let meta_path = item_dir.join("meta.json");
    let meta: Value = serde_json::from_str(
        &std::fs::read_to_string(&meta_path)
            .with_context(|| format!("reading {}", meta_path.display()))?,
    )
    .with_context(|| format!("{}: bad meta.json", item_dir.display()))?;
    let mut pattern = read_pattern(&item_dir.join("pattern.json"))?;
    let names = meta["panels"].as_array().cloned().unwrap_or_default();
    let slots = meta["slots"].as_array().cloned().unwrap_or_default();
    let garment_type = meta["type"].as_str().unwrap_or_default().to_string();
    let panels = names
        .iter()
        .zip(&slots)
        .filter_map(|(name, slot)| {
            let panel = pattern.panels.remove(name.as_str()?)?;
            Some((usize::try_from(slot.as_u64()?).ok()?, panel))
        })
        .collect();
    Ok((garment_type, panels))
}

/// Reads a pattern file (JSON).
pub fn read_pattern(path: &Path) -> Result<Pattern> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    Pattern::from_json(&text).with_context(|| format!("parsing {}", path.display()))
}
