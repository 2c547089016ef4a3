//! `tailor render PATTERN.json --svg OUT.svg [--dxf OUT.dxf] [--pdf OUT.pdf --paper a4|letter]
//! [--inches] [--seam-allowance CM]`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use pattern::export::pdf::{Paper, PdfOptions, to_tiled_pdf};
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
    /// Where to write the tiled PDF for home printing, if wanted.
    #[arg(long)]
    pdf: Option<PathBuf>,
    /// The printer paper of the PDF.
    #[arg(long, value_enum, default_value_t = PaperArg::A4)]
    paper: PaperArg,
    /// Label lengths in inches (and print a 4 in test square) instead of cm.
    #[arg(long)]
    inches: bool,
    /// Seam allowance width in cm.
    #[arg(long, default_value_t = DEFAULT_SEAM_ALLOWANCE_CM)]
    seam_allowance: f64,
}

/// The papers `--paper` takes.
#[derive(Clone, Copy, clap::ValueEnum)]
enum PaperArg {
    /// ISO A4.
    A4,
    /// US Letter.
    Letter,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let pattern = super::read_pattern(&args.pattern)?;
    let units = if args.inches { Units::Inch } else { Units::Cm };
    let options = SvgOptions {
        seam_allowance_cm: args.seam_allowance,
        units,
    };
    std::fs::write(&args.svg, to_svg(&pattern, &options))
        .with_context(|| format!("writing {}", args.svg.display()))?;
    if let Some(path) = &args.dxf {
        std::fs::write(path, to_dxf(&pattern, args.seam_allowance))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if let Some(path) = &args.pdf {
        let paper = match args.paper {
            PaperArg::A4 => Paper::A4,
            PaperArg::Letter => Paper::Letter,
        };
        let options = PdfOptions {
            paper,
            seam_allowance_cm: args.seam_allowance,
            units,
        };
        let bytes = to_tiled_pdf(&pattern, &options).context("making the PDF")?;
        std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}
