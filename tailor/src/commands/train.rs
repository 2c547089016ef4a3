//! `tailor train --data DIR [DIR ...] --out WEIGHTS`: trains the network on `tailor datagen`
//! datasets.
//!
//! Autodiff on flex (the CPU), seeded; a progress bar; a checkpoint (f32 weights and the run's
//! state) every `--checkpoint-every` steps and when `--minutes` runs out, from which the same
//! command resumes (Adam's moments restart, with a short warm-up). At the end it writes the
//! weights (f16 unless `--full-precision`), the network's configuration beside them
//! (`<out>.config.json`), the loss curves (`<out>.loss.svg`) and the run's record
//! (`<out>.train.json`: command, seed, figures).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use model::Device;
use model::network::{PersonalTailor, PersonalTailorConfig};
use model::weights::{WeightPrecision, load_weights, weights_to_bytes};
use serde::{Deserialize, Serialize};
use training::prompt_mixing::PromptMixing;
use training::scan_like::ScanLikeParams;
use training::train_step::{
    LossReport, LossWeights, TrainingConfig, adam, compute_losses, train_step,
};
use training::training_set::TrainingSet;

use crate::loss_plot::write_loss_svg;

/// Arguments of `tailor train`.
#[derive(clap::Args)]
pub struct Args {
    /// The dataset folders (from `tailor datagen`): their train splits are pooled; the first's
    /// valid split gives the validation losses.
    #[arg(long, num_args = 1.., required = true)]
    data: Vec<PathBuf>,
    /// Where the trained weights go (burnpack).
    #[arg(long)]
    out: PathBuf,
    /// Optimisation steps in all.
    #[arg(long, default_value_t = 6000)]
    steps: usize,
    /// Examples per step.
    #[arg(long, default_value_t = 8)]
    batch: usize,
    /// Peak learning rate (linear warm-up, then cosine decay to 5%).
    #[arg(long, default_value_t = 1e-3)]
    lr: f64,
    /// The run's seed: initial weights, batch order, clouds and prompts.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The network's size.
    #[arg(long, value_enum, default_value_t = Size::Standard)]
    size: Size,
    /// Steps between checkpoints (and validation losses).
    #[arg(long, default_value_t = 200)]
    checkpoint_every: usize,
    /// End at this step of the `--steps` schedule, writing the weights as at the end: the run
    /// cut short, reproducibly.
    #[arg(long)]
    until: Option<usize>,
    /// Stop (with a checkpoint) after this many minutes; run the command again to resume.
    #[arg(long)]
    minutes: Option<f64>,
    /// Validation examples evaluated at each checkpoint.
    #[arg(long, default_value_t = 32)]
    valid_examples: usize,
    /// Train the paper's baseline instead: no prompts (every slot always asked for by its fixed
    /// text, so the slot queries are constant) and no association loss.
    #[arg(long)]
    baseline: bool,
    /// Start from these trained weights (fine-tuning) instead of fresh ones.
    #[arg(long)]
    init: Option<PathBuf>,
    /// Share of examples that ask for every slot and leave the network to decide which panels
    /// the scan has (the rest obey an instruction).
    #[arg(long, default_value_t = 0.3)]
    auto_share: f32,
    /// Share of training examples given a part transplant first: sleeves, hood, waistband or
    /// the whole top taken off, or put on from another garment (see `training::transplant`).
    #[arg(long, default_value_t = 0.0)]
    transplant_share: f32,
    /// Share of training examples whose cloud is made like a user's scan first: arms lowered,
    /// turned and tilted a little, partly seen, holes, noise (see `training::scan_like`).
    #[arg(long, default_value_t = 0.0)]
    scan_like_share: f32,
    /// Write f32 weights instead of f16.
    #[arg(long)]
    full_precision: bool,
    /// Hide the progress bar.
    #[arg(long)]
    quiet: bool,
}

/// The network sizes `tailor train` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
pub enum Size {
    /// The shipped network: N = 2048 points, 64 patches of 32, D = 128, 2 + 2 layers, 64² masks.
    Standard,
    /// A small network for tests and smoke runs.
    Tiny,
}

impl Size {
    /// The network configuration of this size.
    pub fn config(self) -> PersonalTailorConfig {
        match self {
            Size::Standard => PersonalTailorConfig::new().with_mask_size(64),
            Size::Tiny => PersonalTailorConfig::tiny().with_mask_size(16),
        }
    }
}

/// Mean losses over an interval of steps, and on the validation examples.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct HistoryPoint {
    step: usize,
    train: LossReport,
    valid: LossReport,
}

/// What a checkpoint remembers besides the weights.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct RunState {
    step: usize,
    seed: u64,
    size: Size,
    batch: usize,
    seconds: f64,
    #[serde(default)]
    baseline: bool,
    history: Vec<HistoryPoint>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let config = args.size.config();
    let checkpoints = checkpoint_dir(&args.out);
    fs::create_dir_all(&checkpoints)
        .with_context(|| format!("creating {}", checkpoints.display()))?;
    let device = Device::flex().autodiff();
    device.seed(args.seed);
    let load_start = Instant::now();
    let mut train = TrainingSet::load(&args.data[0], "train", &config)?;
    for more in &args.data[1..] {
        train = train.pooled_with(TrainingSet::load(more, "train", &config)?);
    }
    let train = train
        .with_transplant_share(args.transplant_share)
        .with_scan_like(args.scan_like_share, ScanLikeParams::default());
    let valid = TrainingSet::load(&args.data[0], "valid", &config)?;
    if train.examples.is_empty() {
        bail!("the train split of {} is empty", args.data[0].display());
    }
    eprintln!(
        "loaded {} training and {} validation examples in {:.1} s",
        train.examples.len(),
        valid.examples.len(),
        load_start.elapsed().as_secs_f64()
    );
    let (mut model, mut state) = resume_or_start(&checkpoints, &args, &config, &device)?;
    let mut optimizer = adam();
    let (mixing, weights) = if args.baseline {
        (
            PromptMixing::new().with_auto_share(1.0),
            LossWeights::new().with_association(0.0),
        )
    } else {
        (
            PromptMixing::new().with_auto_share(args.auto_share),
            LossWeights::new(),
        )
    };
    let resumed_at = state.step;
    let bar = progress(&args, state.step);
    let started = Instant::now();
    let seconds_before = state.seconds;
    let mut window: Vec<LossReport> = Vec::new();
    let end = args.until.map_or(args.steps, |until| until.min(args.steps));
    while state.step < end {
        let lr = learning_rate(&args, state.step, resumed_at);
        let batch = train.batch(args.seed, state.step, args.batch, &mixing, &config, &device);
        let training = TrainingConfig::new()
            .with_learning_rate(lr)
            .with_weights(weights.clone());
        let (updated, report) = train_step(model, &mut optimizer, &batch, &config, &training);
        model = updated;
        if !report.total.is_finite() {
            bail!(
                "the loss became {} at step {}: {report:?}",
                report.total,
                state.step
            );
        }
        window.push(report);
        state.step += 1;
        state.seconds = seconds_before + started.elapsed().as_secs_f64();
        bar.set_position(state.step as u64);
        bar.set_message(format!("loss {:.3}", report.total));
        let out_of_time = args
            .minutes
            .is_some_and(|m| started.elapsed().as_secs_f64() > m * 60.0);
        if state.step % args.checkpoint_every == 0 || state.step == end || out_of_time {
            let valid_report = validate(
                &model,
                &valid,
                &config,
                &weights,
                args.baseline,
                &device,
                args.valid_examples,
            );
            state.history.push(HistoryPoint {
                step: state.step,
                train: mean(&window),
                valid: valid_report,
            });
            window.clear();
            save_checkpoint(&checkpoints, &model, &state)?;
            bar.println(format!(
                "step {}: train {:.4}, valid {:.4} ({:.2} s/step)",
                state.step,
                state.history.last().map_or(0.0, |h| h.train.total),
                valid_report.total,
                state.seconds / state.step.max(1) as f64
            ));
        }
        if out_of_time && state.step < end {
            bar.finish_and_clear();
            eprintln!(
                "stopped at step {} of {} after {:.1} min; run the same command to resume",
                state.step,
                args.steps,
                started.elapsed().as_secs_f64() / 60.0
            );
            return Ok(ExitCode::SUCCESS);
        }
    }
    bar.finish_and_clear();
    finish(&args, &config, &model, &state)?;
    Ok(ExitCode::SUCCESS)
}

/// The checkpoint folder of a run writing `out`.
fn checkpoint_dir(out: &Path) -> PathBuf {
    let mut name = out.file_name().unwrap_or_default().to_os_string();
    name.push(".checkpoints");
    out.with_file_name(name)
}

/// A sibling of `out` with `suffix` in place of its extension.
fn sibling(out: &Path, suffix: &str) -> PathBuf {
    out.with_extension(suffix)
}

/// The network and state of the checkpoint in `dir` if it belongs to this run, else fresh ones.
fn resume_or_start(
    dir: &Path,
    args: &Args,
    config: &PersonalTailorConfig,
    device: &Device,
) -> Result<(PersonalTailor, RunState)> {
    let fresh = RunState {
        step: 0,
        seed: args.seed,
        size: args.size,
        batch: args.batch,
        seconds: 0.0,
        baseline: args.baseline,
        history: Vec::new(),
    };
    let state_path = dir.join("state.json");
    let Ok(text) = fs::read_to_string(&state_path) else {
        let model = match &args.init {
            Some(path) => {
                let bytes =
                    fs::read(path).with_context(|| format!("reading {}", path.display()))?;
                load_weights(config.init(device), &bytes)?
            }
            None => config.init(device),
        };
        return Ok((model, fresh));
    };
    let state: RunState =
        serde_json::from_str(&text).with_context(|| format!("reading {}", state_path.display()))?;
    if state.seed != args.seed
        || state.batch != args.batch
        || state.size != args.size
        || state.baseline != args.baseline
    {
        bail!(
            "{} holds a run with another seed, batch, size or kind; remove it or pick another --out",
            dir.display()
        );
    }
    let bytes = fs::read(dir.join("model.bpk"))?;
    let model = load_weights(config.init(device), &bytes)?;
    eprintln!("resuming at step {}", state.step);
    Ok((model, state))
}

/// Linear warm-up over 100 steps (again after a resume), then cosine decay to 5% of the peak.
fn learning_rate(args: &Args, step: usize, resumed_at: usize) -> f64 {
    let warm = ((step - resumed_at + 1) as f64 / 100.0).min(1.0);
    let progress = step as f64 / args.steps.max(1) as f64;
    let cosine = 0.05 + 0.95 * 0.5 * (1.0 + (std::f64::consts::PI * progress).cos());
    args.lr * warm * cosine
}

fn progress(args: &Args, at: usize) -> ProgressBar {
    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(args.steps as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {per_sec}, eta {eta}  {msg}")
            .expect("valid template"),
    );
    bar.set_position(at as u64);
    bar
}

/// The mean of each loss over `reports`.
fn mean(reports: &[LossReport]) -> LossReport {
    let n = reports.len().max(1) as f32;
    let sum = |f: fn(&LossReport) -> f32| reports.iter().map(f).sum::<f32>() / n;
    LossReport {
        total: sum(|r| r.total),
        confidence: sum(|r| r.confidence),
        mask: sum(|r| r.mask),
        placement: sum(|r| r.placement),
        association: sum(|r| r.association),
        outline: sum(|r| r.outline),
        stitch: sum(|r| r.stitch),
    }
}

/// The losses on the first `count` validation examples, their own panels prompted by text (or
/// every slot, when `ask_all`).
fn validate(
    model: &PersonalTailor,
    valid: &TrainingSet,
    config: &PersonalTailorConfig,
    weights: &LossWeights,
    ask_all: bool,
    device: &Device,
    count: usize,
) -> LossReport {
    let count = count.min(valid.examples.len());
    let reports: Vec<LossReport> = (0..count)
        .step_by(8)
        .map(|start| {
            let batch = valid.fixed_batch(start..(start + 8).min(count), ask_all, config, device);
            compute_losses(model, &batch, config, weights).report()
        })
        .collect();
    mean(&reports)
}

fn save_checkpoint(dir: &Path, model: &PersonalTailor, state: &RunState) -> Result<()> {
    let weights = weights_to_bytes(model, WeightPrecision::Full)?;
    let temp = dir.join("model.bpk.partial");
    fs::write(&temp, weights)?;
    fs::rename(&temp, dir.join("model.bpk"))?;
    fs::write(dir.join("state.json"), serde_json::to_string_pretty(state)?)?;
    Ok(())
}

/// Writes the weights, the configuration, the loss curves and the run's record.
fn finish(
    args: &Args,
    config: &PersonalTailorConfig,
    model: &PersonalTailor,
    state: &RunState,
) -> Result<()> {
    let precision = if args.full_precision {
        WeightPrecision::Full
    } else {
        WeightPrecision::Half
    };
    let weights = weights_to_bytes(model, precision)?;
    fs::write(&args.out, &weights).with_context(|| format!("writing {}", args.out.display()))?;
    fs::write(
        sibling(&args.out, "config.json"),
        serde_json::to_string_pretty(config)?,
    )?;
    write_loss_svg(
        &sibling(&args.out, "loss.svg"),
        &state
            .history
            .iter()
            .map(|h| (h.step, h.train, h.valid))
            .collect::<Vec<_>>(),
    )?;
    let command: Vec<String> = std::env::args().collect();
    fs::write(
        sibling(&args.out, "train.json"),
        serde_json::to_string_pretty(&serde_json::json!({
            "command": command.join(" "),
            "seed": args.seed,
            "steps": state.step,
            "batch": args.batch,
            "learning_rate": args.lr,
            "size": args.size,
            "baseline": args.baseline,
            "init": args.init,
            "auto_share": args.auto_share,
            "transplant_share": args.transplant_share,
            "scan_like_share": args.scan_like_share,
            "training_seconds": state.seconds,
            "seconds_per_step": state.seconds / state.step.max(1) as f64,
            "weights_bytes": weights.len(),
            "precision": if args.full_precision { "f32" } else { "f16" },
            "history": state.history,
        }))?,
    )?;
    println!(
        "trained {} steps in {:.1} min; weights {} ({:.1} MB)",
        state.step,
        state.seconds / 60.0,
        args.out.display(),
        weights.len() as f64 / 1e6
    );
    Ok(())
}
