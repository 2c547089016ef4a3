//! Inference timings with the committed weights on a committed sample scan (native, flex):
//! a full prediction (sampling, encoder, decoder, pattern) and a decoder-only edit (the sleeves
//! switched off on the cached encoding), both with their seams trued; and seam truing alone on
//! the dress sample's prediction (18 stitches). Prints the median and spread of each.
//!
//! `cargo bench -p predict --bench inference` (`ROUNDS=N` for more rounds).

use std::path::Path;
use std::time::Instant;

use futures_executor::block_on;
use model::Device;
use model::inference::{Prompt, SlotPrompt};
use pattern::classes::mirror_slot_pairs;
use pattern::true_seams;
use predict::{
    OutlineSource, PatternPredictor, no_pause, prediction_to_untrued_pattern, scan_cloud,
};
use scan_import::read_scan;

fn median_ms(mut times: Vec<f64>) -> (f64, f64, f64) {
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], times[0], times[times.len() - 1])
}

fn main() {
    let rounds: usize = std::env::var("ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10);
    let public = Path::new(env!("CARGO_MANIFEST_DIR")).join("../public");
    let config = std::fs::read_to_string(public.join("weights/personaltailor.config.json"))
        .expect("committed configuration");
    let weights = std::fs::read(public.join("weights/personaltailor.bpk")).expect("weights");
    let started = Instant::now();
    let predictor = PatternPredictor::from_bytes(&config, &weights, Device::flex()).unwrap();
    println!(
        "weights: {:.2} MB, loaded in {:.1} ms",
        weights.len() as f64 / 1e6,
        started.elapsed().as_secs_f64() * 1e3
    );
    let scan_bytes = std::fs::read(public.join("samples/tee.glb")).expect("sample scan");
    let mut full = Vec::new();
    let mut edit = Vec::new();
    for round in 0..rounds {
        let started = Instant::now();
        let mesh = read_scan(&scan_bytes).unwrap();
        let (scan, first) =
            block_on(predictor.predict_cloud(&scan_cloud(&mesh, round as u64), no_pause)).unwrap();
        full.push(started.elapsed().as_secs_f64() * 1e3);
        let mut prompt = Prompt::text(&[false; model::SLOT_COUNT]);
        for (_, slot) in &first.panel_slots {
            prompt.slots[*slot] = SlotPrompt::Text;
        }
        for sleeve in 3..7 {
            prompt.slots[sleeve] = SlotPrompt::Inactive;
        }
        let started = Instant::now();
        let edited = block_on(predictor.predict(&scan, &prompt)).unwrap();
        edit.push(started.elapsed().as_secs_f64() * 1e3);
        assert!(edited.pattern.panels.len() <= first.pattern.panels.len());
    }
    let dress = read_scan(&std::fs::read(public.join("samples/dress.glb")).expect("sample"))
        .expect("the dress sample reads");
    let (_, predicted) =
        block_on(predictor.predict_cloud(&scan_cloud(&dress, 0), no_pause)).unwrap();
    let mut prompt = Prompt::text(&[false; model::SLOT_COUNT]);
    for (_, slot) in &predicted.panel_slots {
        prompt.slots[*slot] = SlotPrompt::Text;
    }
    let untrued = prediction_to_untrued_pattern(predicted.output, &prompt, OutlineSource::Learned);
    let pairs = mirror_slot_pairs();
    let mut truing = Vec::new();
    for _ in 0..rounds {
        let mut pattern = untrued.pattern.clone();
        let started = Instant::now();
        let report = true_seams(&mut pattern, &pairs);
        truing.push(started.elapsed().as_secs_f64() * 1e3);
        assert!(report.worst_after_cm <= pattern::seam_truing::TRUE_WITHIN_CM);
    }
    for (name, times) in [
        ("full prediction", full),
        ("decoder-only edit", edit),
        ("seam truing of the dress", truing),
    ] {
        let (median, low, high) = median_ms(times);
        println!(
            "{name}: median {median:.1} ms (min {low:.1}, max {high:.1}) over {rounds} rounds"
        );
    }
}
