//! Drape every garment type on the T-pose body; write the contact sheet
//! (`drape/docs/contact_sheet.png`) and one sample scan per type in `public/samples/`
//! (`<type>.glb` beside its ground-truth `<type>.json`).
//!
//! Each type shows its template when that passes the checks, else the first of its seeded
//! samples (`pattern::sampling::sample(template, seed)`, seeds 1 to 12) that does; a type
//! with none is drawn from its best try and reported. A garment with a waistband is draped on
//! (and drawn with) the body fitted to its band, `drape::body::body_for`.
//!
//! Run from the workspace root: `cargo run -p drape --release --example contact_sheet`; with
//! `-- --sheet-only` it writes the contact sheet and leaves `public/samples/` as it is.

use std::fs;

use drape::body::{Body, BodyPose, body_for};
use drape::drape::{DrapeParams, Draped, drape};
use drape::glb::write_glb;
use drape::render::render_views;
use image::{GenericImage, RgbImage};
use pattern::Pattern;
use pattern::sampling::sample;
use pattern::templates::{GARMENT_TYPES, template};
use rayon::prelude::*;

/// The most seeded samples tried per type.
const MAX_SEED: u64 = 12;

/// The template or the first accepted sample, else the try with the fewest broken limits.
fn first_accepted(name: &str) -> (u64, Pattern, Draped, &'static Body) {
    let base = template(name).expect("bundled template");
    let mut best: Option<(u64, Pattern, Draped, &'static Body)> = None;
    for seed in 0..=MAX_SEED {
        let pattern = if seed == 0 {
            base.clone()
        } else {
            match sample(&base, seed) {
                Ok(p) => p,
                Err(_) => continue,
            }
        };
        let body = body_for(&pattern, BodyPose::TPose);
        let Ok(d) = drape(&pattern, body, &DrapeParams::default()) else {
            continue;
        };
        if d.accepted() {
            return (seed, pattern, d, body);
        }
        if best
            .as_ref()
            .is_none_or(|b| d.rejections.len() < b.2.rejections.len())
        {
            best = Some((seed, pattern, d, body));
        }
    }
    best.expect("some try drapes")
}

fn main() -> std::io::Result<()> {
    let (cols, tile) = (4u32, 240u32);
    let rows = (GARMENT_TYPES.len() as u32).div_ceil(cols);
    let mut sheet = RgbImage::from_pixel(cols * tile * 2, rows * tile, image::Rgb([255, 255, 255]));
    let samples = !std::env::args().any(|a| a == "--sheet-only");
    if samples {
        fs::create_dir_all("public/samples")?;
    }
    fs::create_dir_all("drape/docs")?;
    let results: Vec<_> = GARMENT_TYPES
        .par_iter()
        .map(|name| (name, first_accepted(name)))
        .collect();
    for (k, (name, (seed, pattern, d, body))) in results.iter().enumerate() {
        let verdict = if d.accepted() {
            "accepted".to_string()
        } else {
            d.rejections
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>()
                .join("; ")
        };
        println!(
            "{name}: seed {seed}, {} vertices, {verdict}",
            d.cloth.mesh.positions.len()
        );
        let views = render_views(&body.mesh, &d.cloth, &[0.0, 180.0], tile);
        let (x, y) = ((k as u32 % cols) * tile * 2, (k as u32 / cols) * tile);
        sheet.copy_from(&views, x, y).expect("tile fits");
        if samples {
            fs::write(format!("public/samples/{name}.glb"), write_glb(&d.cloth))?;
            fs::write(format!("public/samples/{name}.json"), pattern.to_json())?;
        }
    }
    sheet
        .save("drape/docs/contact_sheet.png")
        .expect("PNG written");
    Ok(())
}
