//! `tailor sample TEMPLATE.json --seed N -o OUT.json` (TEMPLATE may be a bundled template name).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use pattern::Pattern;
use pattern::sampling::sample;
use pattern::templates::{TEMPLATES, template_json};

/// Arguments of `tailor sample`.
#[derive(clap::Args)]
pub struct Args {
    /// A template file, or the name of a bundled template (e.g. `tee`).
    template: String,
    /// The random seed; the same seed gives the same sample.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where to write the sample.
    #[arg(short, long)]
    output: PathBuf,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let path = PathBuf::from(&args.template);
    let template = if path.is_file() {
        super::read_pattern(&path)?
    } else {
        let text = template_json(&args.template).ok_or_else(|| {
            let names: Vec<&str> = TEMPLATES.iter().map(|(n, _)| *n).collect();
            anyhow!(
                "{} is neither a file nor a bundled template ({})",
                args.template,
                names.join(", ")
            )
        })?;
        Pattern::from_json(text)?
    };
    let drawn = sample(&template, args.seed)?;
    std::fs::write(&args.output, drawn.to_json())
        .with_context(|| format!("writing {}", args.output.display()))?;
    Ok(ExitCode::SUCCESS)
}
