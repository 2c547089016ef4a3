//! `tailor predict SCAN.glb [--prompt TEXT] [--sketch SLOT=STROKES.json]... -o PATTERN.json
//! [--svg OUT.svg]`: a scan's pattern;
//! `tailor predict DIR|MANIFEST --out OUTDIR [--svg] [--shard I/N]`: a batch's
//! (`predict_batch.rs`).
//!
//! `--unit`, `--up`, `--flip` and `--turn` replace what the reader assumes about the file's frame,
//! as the page's frame controls do; the frame assumed is printed first.
//!
//! The same inference API as the web app: the scan is read and sampled, encoded once, decoded
//! under the panel set its views vote for, and, given a prompt, decoded again from the cached
//! encoding under the instruction the prompt makes of that first result.

use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use design::{Instruction, Sketch, SlotState, interpret};
use futures_executor::block_on;
use pattern::export::svg::{SvgOptions, to_svg};
use predict::{
    OutlineSource, PatternPredictor, PredictedPattern, SAMPLING_SEED, no_pause, scan_cloud,
};
use scan_import::{Axis, Direction, FrameChoice, ScanMesh, Unit, read_scan_as};

use super::predict_batch::{Batch, is_batch, run_batch};
use super::shard::Shard;
use super::sketch_arg::SketchArg;
use crate::predictor_weights::load_predictor;

/// Arguments of `tailor predict`.
#[derive(clap::Args)]
pub struct Args {
    /// The garment scan (.glb, or .gltf with embedded buffers); or a folder of them, or a
    /// manifest listing them one a line, for a batch.
    scan: PathBuf,
    /// A personalization prompt, such as "no sleeves" or "make it a dress".
    #[arg(long)]
    prompt: Option<String>,
    /// A panel drawn: SLOT=STROKES.json, SLOT a class key (top_front, sleeve_lf, skirt_front,
    /// …), the file a list of strokes, each a list of [x, y] points in cm in the panel's frame
    /// (repeatable). The panel is drawn along the sketch and its seams trued.
    #[arg(long = "sketch", value_parser = SketchArg::parse)]
    sketches: Vec<SketchArg>,
    /// Where the predicted pattern (JSON) goes; for a batch, the output folder.
    #[arg(short = 'o', long = "out")]
    out: PathBuf,
    /// Also draw the pattern as SVG here (for a batch, without a value: one beside each pattern).
    #[arg(long)]
    svg: Option<Option<PathBuf>>,
    /// For a batch, the I-th of N deterministic parts (0/4 … 3/4).
    #[arg(long, value_parser = Shard::parse)]
    shard: Option<Shard>,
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

/// Runs the command: one scan, or a batch when the input is a folder or a manifest.
pub fn run(args: Args) -> Result<ExitCode> {
    let choice = FrameChoice {
        unit: args.unit,
        up: args.up,
        flip: args.flip,
        turns: args.turns.clone(),
    };
    let source = if args.mask_outlines {
        OutlineSource::Mask
    } else {
        OutlineSource::Learned
    };
    if !args.sketches.is_empty() && is_batch(&args.scan) {
        bail!("--sketch draws a panel of one scan: give one .glb or .gltf");
    }
    if is_batch(&args.scan) {
        let predictor = load_predictor(args.weights.as_deref())?.with_outline_source(source);
        return run_batch(
            &predictor,
            &Batch {
                input: &args.scan,
                out: &args.out,
                svg: args.svg.is_some(),
                shard: args.shard.unwrap_or(Shard { index: 0, count: 1 }),
                choice: &choice,
                seed: args.seed,
                prompt: args.prompt.as_deref(),
            },
        );
    }
    if args.shard.is_some() {
        bail!("--shard splits a batch: give a folder of scans or a manifest");
    }
    let svg = match &args.svg {
        Some(None) => bail!("--svg needs a file name for one scan (--svg OUT.svg)"),
        Some(Some(path)) => Some(path.clone()),
        None => None,
    };
    let bytes = fs::read(&args.scan).with_context(|| format!("reading {}", args.scan.display()))?;
    let mesh = read_scan_as(&bytes, &choice).with_context(|| format!("{}", args.scan.display()))?;
    eprintln!("frame: {}", mesh.frame.describe());
    for note in &mesh.notes {
        eprintln!("note: {note}");
    }
    let sketches = args
        .sketches
        .iter()
        .map(|s| Ok((s.slot, s.read_sketch()?)))
        .collect::<Result<Vec<_>>>()?;
    let predictor = load_predictor(args.weights.as_deref())?.with_outline_source(source);
    let result = predict_mesh(
        &predictor,
        &mesh,
        args.seed,
        args.prompt.as_deref(),
        &sketches,
    )?;
    if !result.not_understood.is_empty() {
        eprintln!("not understood: {}", result.not_understood.join(", "));
    }
    if let Some(understood) = &result.understood {
        eprintln!("understood: {understood}");
    }
    let predicted = &result.predicted;
    for line in &predicted.typical {
        eprintln!("typical: {line}");
    }
    for line in &predicted.sketched {
        eprintln!("sketched: {line}");
    }
    for line in &predicted.reshaped {
        eprintln!("reshaped: {line}");
    }
    eprintln!("{}", predicted.truing.describe());
    let pattern = &predicted.pattern;
    fs::write(&args.out, pattern.to_json())
        .with_context(|| format!("writing {}", args.out.display()))?;
    if let Some(svg) = &svg {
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

/// One scan's prediction, and how its prompt was read.
pub struct ScanPrediction {
    /// The pattern.
    pub predicted: PredictedPattern,
    /// The prompt's reading, when there is a prompt.
    pub understood: Option<String>,
    /// The prompt's words that mean nothing known.
    pub not_understood: Vec<String>,
}

/// The pattern of a read scan: the network's vote, then, given a prompt or sketches (slot and
/// sketch), the instruction they make of that first result decoded from the cached
/// encoding.
pub fn predict_mesh(
    predictor: &PatternPredictor,
    mesh: &ScanMesh,
    seed: u64,
    prompt: Option<&str>,
    sketches: &[(usize, Sketch)],
) -> Result<ScanPrediction> {
    let (scan, predicted) = block_on(predictor.predict_cloud(&scan_cloud(mesh, seed), no_pause))?;
    let active = predicted.active_slots();
    let sketched = |instruction: Instruction| {
        sketches.iter().fold(instruction, |i, (slot, sketch)| {
            i.with_slot(*slot, SlotState::Sketch(sketch.clone()))
        })
    };
    let Some(text) = prompt else {
        if sketches.is_empty() {
            return Ok(ScanPrediction {
                predicted,
                understood: None,
                not_understood: Vec::new(),
            });
        }
        let instruction = sketched(Instruction::from_active(&active));
        return Ok(ScanPrediction {
            predicted: block_on(predictor.predict_instruction(&scan, &instruction, no_pause))?,
            understood: None,
            not_understood: Vec::new(),
        });
    };
    let understood = interpret(text);
    if !understood.asks_anything() {
        let unknown = match understood.unknown.as_slice() {
            [] => String::new(),
            words => format!(" (not understood: {})", words.join(", ")),
        };
        bail!(
            "the prompt {text:?} names no garment or panel this network knows, and no length or width of one{unknown}"
        );
    }
    let instruction = sketched(understood.apply(&Instruction::from_active(&active)));
    Ok(ScanPrediction {
        predicted: block_on(predictor.predict_instruction(&scan, &instruction, no_pause))?,
        understood: Some(understood.describe()),
        not_understood: understood.unknown,
    })
}
