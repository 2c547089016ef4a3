//! Prints the editor's timings in headless Chromium, on WebGPU (SwiftShader here) and on the
//! CPU: from a sample's click to the drawn pattern (the first click also fetches and loads the
//! weights), and per edit (one sleeve switched off, then on again: a decoder-only re-prediction).
//! Times are measured around WebDriver calls, so they include its polling (tens of ms).
//!
//! `cargo run --release -p e2e --example editor_bench [rounds]` after `trunk build --release`.

use std::time::Instant;

use e2e::ComputeMode;
use e2e::editor::EditorPage;

/// The tee sample's panels, and with one sleeve off.
const TEE_PANELS: usize = 6;

fn summary(name: &str, mode: &str, times: &mut [f64]) {
    times.sort_by(f64::total_cmp);
    println!(
        "{mode:7} {name:34} median {:7.0} ms  min {:7.0}  max {:7.0}  ({} runs)",
        times[times.len() / 2],
        times[0],
        times[times.len() - 1],
        times.len()
    );
}

#[tokio::main]
async fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|r| r.parse().ok())
        .unwrap_or(3);
    for (mode, name) in [(ComputeMode::WebGpu, "webgpu"), (ComputeMode::Cpu, "cpu")] {
        let page = EditorPage::open(mode).await;
        let (mut first, mut later, mut edits) = (Vec::new(), Vec::new(), Vec::new());
        for round in 0..rounds {
            let started = Instant::now();
            page.open_sample("tee", TEE_PANELS).await;
            let ms = started.elapsed().as_secs_f64() * 1e3;
            if round == 0 { &mut first } else { &mut later }.push(ms);
            for (toggle, count) in [(3, TEE_PANELS - 1), (3, TEE_PANELS)] {
                let started = Instant::now();
                page.click(&format!("#slot-toggle-{toggle}")).await;
                page.wait_for_panel_count(count).await;
                edits.push(started.elapsed().as_secs_f64() * 1e3);
            }
            page.click("button[data-sample='skirt_2_panels']").await;
            page.wait_for_scan_state("ready").await;
        }
        summary("sample click to pattern (first)", name, &mut first);
        if !later.is_empty() {
            summary("sample click to pattern (later)", name, &mut later);
        }
        summary("edit (one slot toggled)", name, &mut edits);
        page.close().await;
    }
}
