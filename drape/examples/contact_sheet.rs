//! Drape every garment type's template on the T-pose body; write the contact sheet
//! (`drape/docs/contact_sheet.png`) and one sample scan per type in `public/samples/`
//! (`<type>.glb` beside its ground-truth `<type>.json`).
//!
//! Run from the workspace root: `cargo run -p drape --release --example contact_sheet`.

use std::fs;

use drape::body::{Body, BodyPose};
use drape::drape::{DrapeParams, drape};
use drape::glb::write_glb;
use drape::render::render_views;
use image::{GenericImage, RgbImage};
use pattern::templates::{GARMENT_TYPES, template};

fn main() -> std::io::Result<()> {
    let body = Body::shared(BodyPose::TPose);
    let (cols, tile) = (4u32, 240u32);
    let rows = (GARMENT_TYPES.len() as u32).div_ceil(cols);
    let mut sheet = RgbImage::from_pixel(cols * tile * 2, rows * tile, image::Rgb([255, 255, 255]));
    fs::create_dir_all("public/samples")?;
    fs::create_dir_all("drape/docs")?;
    for (k, name) in GARMENT_TYPES.iter().enumerate() {
        let pattern = template(name).expect("bundled template");
        let d = drape(&pattern, body, &DrapeParams::default()).expect("template drapes");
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
            "{name}: {} vertices, {verdict}",
            d.cloth.mesh.positions.len()
        );
        let views = render_views(&body.mesh, &d.cloth, &[0.0, 180.0], tile);
        let (x, y) = ((k as u32 % cols) * tile * 2, (k as u32 / cols) * tile);
        sheet.copy_from(&views, x, y).expect("tile fits");
        fs::write(format!("public/samples/{name}.glb"), write_glb(&d.cloth))?;
        fs::write(format!("public/samples/{name}.json"), pattern.to_json())?;
    }
    sheet
        .save("drape/docs/contact_sheet.png")
        .expect("PNG written");
    Ok(())
}
