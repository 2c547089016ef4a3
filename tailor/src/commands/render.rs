//! `tailor render PATTERN.json --svg OUT.svg [--dxf OUT.dxf] [--seam-allowance CM]`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use pattern::export::svg::{SvgOptions, to_svg};
use pattern::export::{DEFAULT_SEAM_ALLOWANCE_CM, Units, dxf::to_dxf};

/// Arguments of `tailor render`.
#[derive(clap::Args)]
pub struct Args {
    /// The pattern file.
    pattern: PathBuf,
    /// Where to write the SVG.
    #[arg(long)]
    svg: PathBuf,
    /// Where to write the DXF-AAMA file, if wanted.
    #[arg(long)]
    dxf: Option<PathBuf>,
    /// Seam allowance width in cm.
    #[arg(long, default_value_t = DEFAULT_SEAM_ALLOWANCE_CM)]
    seam_allowance: f64,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let pattern = super::read_pattern(&args.pattern)?;
    let options = SvgOptions {
        seam_allowance_cm: args.seam_allowance,
        units: Units::Cm,
    };
    std::fs::write(&args.svg, to_svg(&pattern, &options))
        .with_context(|| format!("writing {}", args.svg.display()))?;
    if let Some(path) = &args.dxf {
        std::fs::write(path, to_dxf(&pattern, args.seam_allowance))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}
