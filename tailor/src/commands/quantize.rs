//! `tailor quantize WEIGHTS.bpk -o OUT.bpk`: the same weights with the network's matrices in 8
//! bits (one scale per output column, the rest in f16), about a third of the f16 file; the
//! configuration is copied beside them.

use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use model::network::PersonalTailorConfig;
use model::weights::{WeightPrecision, load_weights, weights_to_bytes};
use predict::Device;

/// Arguments of `tailor quantize`.
#[derive(clap::Args)]
pub struct Args {
    /// The weights (f32 or f16), with `<weights>.config.json` beside them.
    weights: PathBuf,
    /// Where the 8-bit weights are written (their configuration beside them).
    #[arg(short, long)]
    out: PathBuf,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let config_path = args.weights.with_extension("config.json");
    let config_json = fs::read_to_string(&config_path)
        .with_context(|| format!("reading {}", config_path.display()))?;
    let config: PersonalTailorConfig = serde_json::from_str(&config_json)
        .with_context(|| format!("parsing {}", config_path.display()))?;
    let bytes =
        fs::read(&args.weights).with_context(|| format!("reading {}", args.weights.display()))?;
    let model = load_weights(config.init(&Device::flex()), &bytes)
        .with_context(|| format!("loading {}", args.weights.display()))?;
    let quantized = weights_to_bytes(&model, WeightPrecision::Int8)?;
    fs::write(&args.out, &quantized).with_context(|| format!("writing {}", args.out.display()))?;
    let out_config = args.out.with_extension("config.json");
    if out_config != config_path {
        fs::write(&out_config, &config_json)
            .with_context(|| format!("writing {}", out_config.display()))?;
    }
    println!(
        "{}: {} bytes, from {} bytes",
        args.out.display(),
        quantized.len(),
        bytes.len()
    );
    Ok(ExitCode::SUCCESS)
}
