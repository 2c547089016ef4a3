//! `tailor merge --out DIR SHARD_DIR...`: joins the outputs of `--shard I/N` runs.
//!
//! Shards of `tailor datagen` (they hold `manifest.json`) become one dataset with its splits and
//! stats ([`drape::dataset::merge`]); shards of a batch `tailor predict` (they hold
//! `summary.csv`) become one folder of patterns with one summary in path order. Either way the
//! result is the single run's, file for file, but for times.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};

use super::predict_batch::{read_summary, write_summary};

/// Arguments of `tailor merge`.
#[derive(clap::Args)]
pub struct Args {
    /// The joined output folder.
    #[arg(long)]
    out: PathBuf,
    /// The shards' output folders.
    #[arg(required = true, num_args = 1..)]
    shards: Vec<PathBuf>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let all = |file: &str| args.shards.iter().all(|s| s.join(file).is_file());
    if all("manifest.json") {
        let stats = drape::dataset::merge(&args.out, &args.shards)
            .with_context(|| format!("merging into {}", args.out.display()))?;
        println!(
            "{} items ({} accepted) from {} shards -> {}",
            stats["items"],
            stats["accepted"],
            args.shards.len(),
            args.out.display()
        );
    } else if all("summary.csv") {
        let rows = merge_batches(&args.out, &args.shards)?;
        println!(
            "{rows} scans from {} shards -> {}",
            args.shards.len(),
            args.out.join("summary.csv").display()
        );
    } else {
        bail!(
            "each shard folder must hold a dataset's manifest.json (tailor datagen --shard) or a batch's summary.csv (tailor predict --shard)"
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// Copies every shard's patterns and drawings into `out` and writes their rows as one summary,
/// in path order; returns the number of rows.
fn merge_batches(out: &Path, shards: &[PathBuf]) -> Result<usize> {
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut rows = Vec::new();
    for shard in shards {
        for entry in fs::read_dir(shard).with_context(|| format!("reading {}", shard.display()))? {
            let path = entry?.path();
            let extension = path.extension().and_then(|e| e.to_str());
            if matches!(extension, Some("json" | "svg")) {
                let name = path.file_name().unwrap_or_default();
                fs::copy(&path, out.join(name))
                    .with_context(|| format!("copying {}", path.display()))?;
            }
        }
        rows.extend(read_summary(&shard.join("summary.csv")).into_values());
    }
    rows.sort_by(|a, b| Path::new(&a.file).cmp(Path::new(&b.file)));
    write_summary(&out.join("summary.csv"), &rows)?;
    Ok(rows.len())
}
