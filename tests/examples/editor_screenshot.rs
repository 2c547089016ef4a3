//! Writes a screenshot of the editor on a sample: `cargo run -p e2e --example editor_screenshot
//! -- web/docs/editor.png [garment]` after `python3 web/build/build_app.py`.

use e2e::ComputeMode;
use e2e::editor::EditorPage;
use std::time::Duration;

#[tokio::main]
async fn main() {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .unwrap_or_else(|| "web/docs/editor.png".to_string());
    let garment = args.next().unwrap_or_else(|| "tee".to_string());
    let page = EditorPage::open(ComputeMode::WebGpu).await;
    page.client()
        .set_window_size(1280, 1400)
        .await
        .expect("a taller window");
    let panels = match garment.as_str() {
        "tee" => 6,
        other => panic!("give the panel count of {other} here first"),
    };
    page.open_sample(&garment, panels).await;
    page.click("#pattern-svg g[data-panel='top_front'] .sewing-line")
        .await;
    page.type_prompt("no sleeves, add a hood please").await;
    page.script("window.scrollTo(0, 0); return true;").await;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let png = page.client().screenshot().await.expect("a screenshot");
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir).expect("the screenshot's folder");
    }
    std::fs::write(&out, png).expect("the screenshot is written");
    println!("wrote {out}");
    page.close().await;
}
