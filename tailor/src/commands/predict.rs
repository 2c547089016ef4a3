//! `tailor predict SCAN.glb [--prompt TEXT] -o PATTERN.json [--svg OUT.svg]`: a scan's pattern.
//!
//! `--unit`, `--up`, `--flip` and `--turn` replace what the reader assumes about the file's frame,
//! as the page's frame controls do; the frame assumed is printed first.
//!
//! The same inference API as the web app: the scan is read and sampled, encoded once, decoded
//! with every slot prompted (the network decides the panels), and, given a prompt, decoded
//! again from the cached encoding under the instruction the prompt makes of that first result.

use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use design::{Instruction, interpret};
use futures_executor::block_on;
use pattern::export::svg::{SvgOptions, to_svg};
use predict::{OutlineSource, SAMPLING_SEED, no_pause, scan_cloud};
use scan_import::{Axis, Direction, FrameChoice, Unit, read_scan_as};

use crate::predictor_weights::load_predictor;

/// Arguments of `tailor predict`.
#[derive(clap::Args)]
pub struct Args {
    /// The garment scan (.glb, or .gltf with embedded buffers).
    scan: PathBuf,
    /// A personalization prompt, such as "no sleeves" or "make it a dress".
    #[arg(long)]
    prompt: Option<String>,
    /// Where the predicted pattern (JSON) goes.
    #[arg(short = 'o', long = "out")]
    out: PathBuf,
    /// Also draw the pattern as SVG here.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Other trained weights (their configuration is read from `<weights>.config.json`); the
    /// committed weights, built into `tailor`, by default.
    #[arg(long)]
    weights: Option<PathBuf>,
    /// Take panel outlines from the vectorized masks instead of the learned outline head.
    #[arg(long)]
    mask_outlines: bool,
    /// The seed of the point sampling (the web page's by default).
    #[arg(long, default_value_t = SAMPLING_SEED)]
    seed: u64,
    /// The file's unit: m, dm, cm, mm, in, or the length of one of its units in cm (by
    /// default the one that gives the garment a human size).
    #[arg(long, value_parser = Unit::parse)]
    unit: Option<Unit>,
    /// The file's axis that is up: x, y, z, -x, -y or -z (by default guessed from its shape).
    #[arg(long, value_parser = Direction::parse, allow_hyphen_values = true)]
    up: Option<Direction>,
    /// Swap front and back (a half turn about the vertical) after the reader's facing.
    #[arg(long)]
    flip: bool,
    /// A quarter turn about the model's x, y or z axis, applied last (repeatable, in order).
    #[arg(long = "turn", value_parser = Axis::parse)]
    turns: Vec<Axis>,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let bytes = fs::read(&args.scan).with_context(|| format!("reading {}", args.scan.display()))?;
    let choice = FrameChoice {
        unit: args.unit,
        up: args.up,
        flip: args.flip,
        turns: args.turns.clone(),
    };
    let mesh = read_scan_as(&bytes, &choice).with_context(|| format!("{}", args.scan.display()))?;
    let source = if args.mask_outlines {
        OutlineSource::Mask
    } else {
        OutlineSource::Learned
    };
    eprintln!("frame: {}", mesh.frame.describe());
    for note in &mesh.notes {
        eprintln!("note: {note}");
    }
    let predictor = load_predictor(args.weights.as_deref())?.with_outline_source(source);
    let (scan, mut predicted) =
        block_on(predictor.predict_cloud(&scan_cloud(&mesh, args.seed), no_pause))?;
    if let Some(text) = &args.prompt {
        let understood = interpret(text);
        if !understood.unknown.is_empty() {
            eprintln!("not understood: {}", understood.unknown.join(", "));
        }
        if !understood.asks_anything() {
            bail!(
                "the prompt {text:?} names no garment or panel this network knows, and no length or width of one"
            );
        }
        eprintln!("understood: {}", understood.describe());
        let mut active = vec![false; model::SLOT_COUNT];
        for (_, slot) in &predicted.panel_slots {
            active[*slot] = true;
        }
        let instruction = understood.apply(&Instruction::from_active(&active));
        predicted = block_on(predictor.predict_instruction(&scan, &instruction, no_pause))?;
        for line in &predicted.reshaped {
            eprintln!("reshaped: {line}");
        }
    }
    eprintln!("{}", predicted.truing.describe());
    let pattern = &predicted.pattern;
    fs::write(&args.out, pattern.to_json())
        .with_context(|| format!("writing {}", args.out.display()))?;
    if let Some(svg) = &args.svg {
        fs::write(svg, to_svg(pattern, &SvgOptions::default()))
            .with_context(|| format!("writing {}", svg.display()))?;
    }
    let names: Vec<&str> = predicted
        .panel_slots
        .iter()
        .map(|(n, _)| n.as_str())
        .collect();
    println!(
        "{} panels ({}), {} stitches -> {}",
        names.len(),
        names.join(", "),
        pattern.stitches.len(),
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}
