//! `tailor`: the native command-line tool for batch and data work on sewing patterns.

mod body_fit;
mod commands;
mod drape_back;
mod evaluation;
mod loss_plot;
mod peak_memory;
mod predictor_weights;
mod template_mean;
mod variant;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Batch and data work on sewing patterns.
#[derive(Parser)]
#[command(name = "tailor", version, about)]
struct Cli {
    /// What to do.
    #[command(subcommand)]
    command: Command,
}

/// The subcommands, one module each in `commands/`.
#[derive(Subcommand)]
enum Command {
    /// Check a pattern; exits with status 1 and lists the problems when it is invalid.
    Validate(commands::validate::Args),
    /// Export a pattern as SVG (and optionally DXF-AAMA) for printing and cutting.
    Render(commands::render::Args),
    /// Draw a random sample of a template.
    Sample(commands::sample::Args),
    /// Sew and drape a pattern on a body; exits with status 1 when the drape fails the checks.
    Drape(commands::drape::Args),
    /// Generate the synthetic training dataset.
    Datagen(commands::datagen::Args),
    /// Train the network on a generated dataset.
    Train(commands::train::Args),
    /// Evaluate trained weights on the test splits of a dataset.
    Eval(commands::eval::Args),
    /// Measure how the frame a garment's file is given in (units, up axis, yaw) changes its
    /// prediction.
    Frames(commands::frames::Args),
    /// The personalization table: scans of test garments turned towards garments of other
    /// types by name, by name and lengths, and by sketches, scored on the patterns the app gives.
    Transfers(commands::transfers::Args),
    /// Each class slot's typical outline among a dataset's garments, for the panels a scan
    /// does not show.
    Typical(commands::typical::Args),
    /// Store trained weights with their matrices in 8 bits (a third of the f16 file).
    Quantize(commands::quantize::Args),
    /// Predict the sewing pattern of a garment scan, optionally personalized by a prompt.
    Predict(commands::predict::Args),
    /// Join the outputs of `datagen --shard` or batch `predict --shard` runs.
    Merge(commands::merge::Args),
    /// Drape back the predictions of a folder of garment meshes made elsewhere: per file the
    /// frame assumed, the panel kinds, the Chamfer distance and a picture.
    Wild(commands::wild::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Validate(args) => commands::validate::run(args),
        Command::Render(args) => commands::render::run(args),
        Command::Sample(args) => commands::sample::run(args),
        Command::Drape(args) => commands::drape::run(args),
        Command::Datagen(args) => commands::datagen::run(args),
        Command::Train(args) => commands::train::run(args),
        Command::Frames(args) => commands::frames::run(args),
        Command::Transfers(args) => commands::transfers::run(args),
        Command::Typical(args) => commands::typical::run(args),
        Command::Quantize(args) => commands::quantize::run(args),
        Command::Eval(args) => commands::eval::run(args),
        Command::Predict(args) => commands::predict::run(args),
        Command::Merge(args) => commands::merge::run(args),
        Command::Wild(args) => commands::wild::run(args),
    };
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("tailor: {error:#}");
            ExitCode::from(2)
        }
    }
}
