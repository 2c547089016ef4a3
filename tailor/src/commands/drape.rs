//! `tailor drape PATTERN.json --glb OUT.glb [--body tpose|apose] [--png OUT.png]`.
//!
//! Sews and drapes the pattern on the chosen body and runs the quality checks. The outputs are
//! written whether or not the drape passes, so that a failed drape can be looked at; the exit
//! status is 0 when it passes and 1 (with the reasons on stderr) when it fails.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use drape::body::BodyPose;
use drape::drape::{DrapeParams, drape};
use drape::glb::write_glb;
use drape::render::render_views;

/// The body to drape on.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum BodyChoice {
    /// The T-pose body (arms horizontal), which the templates are made for.
    Tpose,
    /// The A-pose body (arms at about 45 degrees).
    Apose,
}

/// Arguments of `tailor drape`.
#[derive(clap::Args)]
pub struct Args {
    /// The pattern file (Korosteleva or GarmentCode JSON).
    pattern: PathBuf,
    /// Where to write the draped garment as binary glTF.
    #[arg(long)]
    glb: PathBuf,
    /// The body.
    #[arg(long, value_enum, default_value = "tpose")]
    body: BodyChoice,
    /// Where to write a quick front/side/back rendering, if wanted.
    #[arg(long)]
    png: Option<PathBuf>,
    /// The target triangle edge length in cm.
    #[arg(long, default_value_t = DrapeParams::default().edge)]
    edge: f64,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let pattern = super::read_pattern(&args.pattern)?;
    let pose = match args.body {
        BodyChoice::Tpose => BodyPose::TPose,
        BodyChoice::Apose => BodyPose::APose,
    };
    let body = drape::body::body_for(&pattern, pose);
    let params = DrapeParams {
        edge: args.edge,
        ..DrapeParams::default()
    };
    let draped = drape(&pattern, body, &params).context("building the cloth")?;
    std::fs::write(&args.glb, write_glb(&draped.cloth))
        .with_context(|| format!("writing {}", args.glb.display()))?;
    if let Some(path) = &args.png {
        render_views(&body.mesh, &draped.cloth, &[0.0, 90.0, 180.0], 400)
            .save(path)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    let q = draped.quality;
    println!(
        "{} vertices; stitch gap mean {:.2} cm, max {:.2} cm; {:.2}% inside the body; max stretch {:.1}%",
        draped.cloth.mesh.positions.len(),
        q.mean_stitch_gap,
        q.max_stitch_gap,
        100.0 * q.inside_share,
        100.0 * (q.max_strain - 1.0)
    );
    if draped.accepted() {
        return Ok(ExitCode::SUCCESS);
    }
    for r in &draped.rejections {
        eprintln!("tailor: drape fails the checks: {r}");
    }
    Ok(ExitCode::from(1))
}
