//! Which weights `tailor` predicts with: a file named by `--weights` (its configuration in
//! `<weights>.config.json` beside it), or the committed weights built into the binary, so that
//! `tailor predict` works from any directory.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};
use predict::{Device, PatternPredictor};

/// The committed network configuration (`public/weights/personaltailor.config.json`).
const BUILT_IN_CONFIG: &str = include_str!("../../public/weights/personaltailor.config.json");

/// The committed weights (`public/weights/personaltailor.bpk`: burnpack, f16).
const BUILT_IN_WEIGHTS: &[u8] = include_bytes!("../../public/weights/personaltailor.bpk");

/// The predictor of `weights` and the configuration beside them, or of the built-in weights
/// when `weights` is `None`; on the CPU.
pub fn load_predictor(weights: Option<&Path>) -> Result<PatternPredictor> {
    let Some(weights) = weights else {
        return Ok(PatternPredictor::from_bytes(
            BUILT_IN_CONFIG,
            BUILT_IN_WEIGHTS,
            Device::flex(),
        )?);
    };
    let config_path = weights.with_extension("config.json");
    let config = fs::read_to_string(&config_path)
        .with_context(|| format!("reading {}", config_path.display()))?;
    let bytes = fs::read(weights).with_context(|| format!("reading {}", weights.display()))?;
    Ok(PatternPredictor::from_bytes(
        &config,
        &bytes,
        Device::flex(),
    )?)
}
