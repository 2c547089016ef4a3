//! `tailor validate PATTERN.json`: print the pattern's problems; status 1 when it is invalid.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use pattern::validation::{has_errors, validate};

/// Arguments of `tailor validate`.
#[derive(clap::Args)]
pub struct Args {
    /// The pattern file.
    pattern: PathBuf,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let pattern = super::read_pattern(&args.pattern)?;
    let problems = validate(&pattern);
    for problem in &problems {
        println!("{problem}");
    }
    if has_errors(&problems) {
        Ok(ExitCode::from(1))
    } else {
        println!("{}: valid", args.pattern.display());
        Ok(ExitCode::SUCCESS)
    }
}
