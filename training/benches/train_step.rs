//! Times one training step (forward, backward, Adam update) and the inference paths (full
//! prediction, decoder-only edit) on flex, for sizing the full training run.
//!
//! `cargo bench -p training --bench train_step`; sizes through the environment: `BATCH` (8),
//! `POINTS` (2048), `PATCHES` (64), `PATCH_SIZE` (32), `D_MODEL` (128), `LAYERS` (2, for the
//! encoder and the decoder each), `MASK` (64), `STEPS` (5 timed steps after one warm-up).

use std::time::Instant;

use burn::tensor::Device;
use futures_executor::block_on;
use model::inference::{Predictor, Prompt};
use model::network::PersonalTailorConfig;
use training::batch::Batch;
use training::synthetic::synthetic_examples;
use training::train_step::{TrainingConfig, adam, train_step};

fn setting(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let batch_size = setting("BATCH", 8);
    let steps = setting("STEPS", 5);
    let layers = setting("LAYERS", 2);
    let config = PersonalTailorConfig::new()
        .with_points(setting("POINTS", 2048))
        .with_patch_count(setting("PATCHES", 64))
        .with_patch_size(setting("PATCH_SIZE", 32))
        .with_d_model(setting("D_MODEL", 128))
        .with_d_ff(2 * setting("D_MODEL", 128))
        .with_encoder_layers(layers)
        .with_decoder_layers(layers)
        .with_mask_size(setting("MASK", 64));
    println!(
        "N={} g={} k={} D={} layers={layers}+{layers} batch={batch_size} mask={}x{} edges={}",
        config.points,
        config.patch_count,
        config.patch_size,
        config.d_model,
        config.mask_size,
        config.mask_size,
        config.max_edges
    );

    let device = Device::flex().autodiff();
    device.seed(1);
    let examples = synthetic_examples(&config, batch_size, 2);
    let started = Instant::now();
    let batch = Batch::from_examples(&examples, &config, &device);
    println!(
        "batch upload with FPS + kNN: {:.3} s",
        started.elapsed().as_secs_f64()
    );

    let training = TrainingConfig::new();
    let mut network = config.init(&device);
    let mut optimizer = adam();
    let mut times = Vec::new();
    for step in 0..=steps {
        let started = Instant::now();
        let (updated, report) = train_step(network, &mut optimizer, &batch, &config, &training);
        network = updated;
        let seconds = started.elapsed().as_secs_f64();
        println!("step {step}: {seconds:.3} s, loss {:.4}", report.total);
        if step > 0 {
            times.push(seconds);
        }
    }
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    println!(
        "mean training step: {mean:.3} s ({:.1} examples/s)",
        batch_size as f64 / mean
    );

    let inference = Device::flex();
    let predictor = Predictor::new(config.clone(), config.init(&inference), inference);
    let points: Vec<f32> = examples[0].points.iter().map(|v| 50.0 * v).collect();
    let prompt = Prompt::all_text();
    let started = Instant::now();
    let scan = predictor.encode(&points);
    block_on(predictor.decode(&scan, &prompt)).expect("decoding works");
    println!("full prediction: {:.3} s", started.elapsed().as_secs_f64());
    let started = Instant::now();
    block_on(predictor.decode(&scan, &prompt)).expect("decoding works");
    println!(
        "decoder-only edit: {:.3} s",
        started.elapsed().as_secs_f64()
    );
}
