//! `tailor datagen --out DIR --per-type N --seed S [--types ...] [--shard I/N]`: the training
//! dataset.
//!
//! Runs [`drape::dataset::run`] in parallel with a progress bar; an interrupted run resumes
//! where it stopped (finished items keep their `meta.json`), and the same seed gives the same
//! dataset. The layout and file formats are documented in `drape::dataset`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, bail};
use drape::dataset::{DatagenConfig, run as generate};
use pattern::templates::GARMENT_TYPES;

use super::shard::Shard;
use crate::peak_memory::peak_memory_clause;

/// Arguments of `tailor datagen`.
#[derive(clap::Args)]
pub struct Args {
    /// The output folder.
    #[arg(long)]
    out: PathBuf,
    /// Garments per type.
    #[arg(long)]
    per_type: usize,
    /// Garments per unseen type (test only); `--per-type` by default.
    #[arg(long)]
    per_unseen: Option<usize>,
    /// The run's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Garment types (template names); all 19 by default.
    #[arg(long, num_args = 1..)]
    types: Vec<String>,
    /// Points per cloud.
    #[arg(long, default_value_t = 4096)]
    points: usize,
    /// Grade each garment to a body of its own shape (female, male or average build, height
    /// and girth drawn over a human range) and drape it on that body.
    #[arg(long)]
    body_shapes: bool,
    /// Hide the progress bar.
    #[arg(long)]
    quiet: bool,
    /// Make only the I-th of N deterministic parts of the items (join them with `tailor
    /// merge`): the same files as one run, byte for byte, but the `*.log` times.
    #[arg(long, value_parser = Shard::parse)]
    shard: Option<Shard>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let mut cfg = DatagenConfig::new(&args.out, args.per_type, args.seed);
    cfg.points = args.points;
    cfg.body_shapes = args.body_shapes;
    cfg.per_unseen = args.per_unseen;
    cfg.shard = args.shard.map(|s| (s.index, s.count));
    if !args.types.is_empty() {
        if let Some(bad) = args
            .types
            .iter()
            .find(|t| !GARMENT_TYPES.contains(&t.as_str()))
        {
            bail!(
                "unknown garment type {bad}; known: {}",
                GARMENT_TYPES.join(", ")
            );
        }
        cfg.types = args.types;
    }
    let stats = generate(&cfg, !args.quiet)?;
    let num = |k: &str| stats[k].as_f64().unwrap_or(0.0);
    println!(
        "{} of {} items accepted; {} drapes, {:.0} ms each; {:.1} accepted garments/min, {:.1} drapes/min; scans keep {:.1}% of the points{}",
        stats["accepted"],
        stats["items"],
        stats["drapes"],
        num("mean_drape_ms"),
        num("accepted_per_minute"),
        num("drapes_per_minute"),
        100.0 * num("scan_kept_share"),
        peak_memory_clause()
    );
    for (t, s) in stats["per_type"].as_object().into_iter().flatten() {
        println!(
            "{t:24} accepted {}/{}  rejected attempts {:.0}%  {}",
            s["accepted"],
            s["items"],
            100.0 * s["rejection_rate"].as_f64().unwrap_or(0.0),
            s["reasons"]
        );
    }
    Ok(ExitCode::SUCCESS)
}
