//! `tailor render PATTERN.json [--svg OUT.svg] [--dxf OUT.dxf] [--dxf-astm OUT.dxf]
//! [--pdf OUT.pdf --paper a4|letter] [--png OUT.png --dpi N] [--inches] [--seam-allowance CM]`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use pattern::export::dxf::{AstmOptions, to_astm_dxf, to_dxf};
use pattern::export::pdf::{Paper, PdfOptions, to_tiled_pdf};
use pattern::export::png::{DEFAULT_DPI, PngOptions, to_png};
use pattern::export::svg::{SvgOptions, to_svg};
use pattern::export::{DEFAULT_SEAM_ALLOWANCE_CM, Units};

/// Arguments of `tailor render`.
#[derive(clap::Args)]
pub struct Args {
    /// The pattern file.
    pattern: PathBuf,
    /// Where to write the SVG, if wanted.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Where to write the DXF-AAMA file, if wanted.
    #[arg(long)]
    dxf: Option<PathBuf>,
    /// Where to write the DXF-ASTM (D6673-10) file, if wanted; its style name is the pattern
    /// file's name.
    #[arg(long)]
    dxf_astm: Option<PathBuf>,
    /// Where to write a PNG picture of the sheet, if wanted.
    #[arg(long)]
    png: Option<PathBuf>,
    /// The PNG's resolution in dots per inch.
    #[arg(long, default_value_t = DEFAULT_DPI)]
    dpi: f64,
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
    let outputs = [&args.svg, &args.dxf, &args.dxf_astm, &args.pdf, &args.png];
    if outputs.iter().all(|o| o.is_none()) {
        bail!("nothing to write: give --svg, --dxf, --dxf-astm, --pdf or --png");
    }
    let pattern = super::read_pattern(&args.pattern)?;
    let units = if args.inches { Units::Inch } else { Units::Cm };
    if let Some(path) = &args.svg {
        let options = SvgOptions {
            seam_allowance_cm: args.seam_allowance,
            units,
        };
        write(path, to_svg(&pattern, &options))?;
    }
    if let Some(path) = &args.dxf {
        write(path, to_dxf(&pattern, args.seam_allowance))?;
    }
    if let Some(path) = &args.dxf_astm {
        let style_name = args
            .pattern
            .file_stem()
            .map_or("pattern".into(), |s| s.to_string_lossy().into_owned());
        let options = AstmOptions {
            seam_allowance_cm: args.seam_allowance,
            style_name,
        };
        write(path, to_astm_dxf(&pattern, &options))?;
    }
    if let Some(path) = &args.png {
        let options = PngOptions {
            dpi: args.dpi,
            seam_allowance_cm: args.seam_allowance,
            units,
        };
        write(path, to_png(&pattern, &options).context("making the PNG")?)?;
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
        write(
            path,
            to_tiled_pdf(&pattern, &options).context("making the PDF")?,
        )?;
    }
    Ok(ExitCode::SUCCESS)
}

fn write(path: &std::path::Path, bytes: impl AsRef<[u8]>) -> Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}
