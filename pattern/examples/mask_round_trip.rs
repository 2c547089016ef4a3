//! Mask round trip over every panel of sampled templates, scored with Panel L2.
//!
//! `cargo run --release -p pattern --example mask_round_trip -- [SEEDS] [--noise A]` (default
//! 20 seeds of every garment type; `--noise A` adds uniform noise in `[-A, A]` to both channels,
//! clamped to `[0, 1]`, as a stand-in for a network's imprecision). Prints, per type and overall, the mean, median and 95th percentile of
//! Panel L2 between each sampled panel and its rasterized-then-vectorized copy, the share of
//! panels that come back with the same number of edges, the share of edges (of those
//! panels) whose kind — straight, quadratic, cubic — comes back the same, and the panels that
//! failed to vectorize.

use pattern::mask::{Mask, rasterize, vectorize};
use pattern::metrics::panel_l2;
use pattern::sampling::sample;
use pattern::templates::{GARMENT_TYPES, template};
use pattern::{Curve, Panel};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// The round-trip figures of a set of panels.
#[derive(Default)]
struct Tally {
    l2: Vec<f64>,
    same_count: usize,
    edges: usize,
    same_kind: usize,
    failed: usize,
}

impl Tally {
    fn add(&mut self, truth: &Panel, back: Option<Panel>) {
        let Some(back) = back else {
            self.l2.push(f64::NAN);
            self.failed += 1;
            return;
        };
        let centre = truth.bounding_box().center().to_vec2();
        let mut centred = truth.clone();
        centred.vertices.iter_mut().for_each(|v| *v -= centre);
        self.l2.push(panel_l2(&back, &centred));
        if back.edges.len() == truth.edges.len() {
            self.same_count += 1;
            let kind = |c: &Curve| std::mem::discriminant(c);
            self.edges += truth.edges.len();
            self.same_kind += truth
                .edges
                .iter()
                .zip(&back.edges)
                .filter(|(a, b)| kind(&a.curve) == kind(&b.curve))
                .count();
        }
    }

    fn merge(&mut self, other: &Tally) {
        self.l2.extend_from_slice(&other.l2);
        self.same_count += other.same_count;
        self.edges += other.edges;
        self.same_kind += other.same_kind;
        self.failed += other.failed;
    }

    fn line(&self, name: &str) -> String {
        let mut sorted: Vec<f64> = self.l2.iter().copied().filter(|v| !v.is_nan()).collect();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len().max(1);
        let quantile = |q: f64| sorted[((q * (n - 1) as f64).round() as usize).min(n - 1)];
        format!(
            "{name:24} {:5} panels  Panel L2 mean {:6.3} median {:6.3} p95 {:6.3} cm  \
             same edge count {:5.1}%  same edge kind {:5.1}%  failed {}",
            self.l2.len(),
            sorted.iter().sum::<f64>() / n as f64,
            quantile(0.5),
            quantile(0.95),
            self.same_count as f64 * 100.0 / self.l2.len().max(1) as f64,
            self.same_kind as f64 * 100.0 / self.edges.max(1) as f64,
            self.failed,
        )
    }
}

/// Adds uniform noise in `[-amplitude, amplitude]` to both channels, clamped to `[0, 1]`.
fn add_noise(mask: &mut Mask, amplitude: f32, rng: &mut ChaCha8Rng) {
    for v in mask.fill.iter_mut().chain(mask.corners.iter_mut()) {
        let u = rng.next_u32() as f32 / u32::MAX as f32;
        *v = (*v + amplitude * (2.0 * u - 1.0)).clamp(0.0, 1.0);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let noise: f32 = args
        .iter()
        .position(|a| a == "--noise")
        .and_then(|i| args.get(i + 1)?.parse().ok())
        .unwrap_or(0.0);
    let seeds: u64 = args
        .iter()
        .take_while(|a| *a != "--noise")
        .find_map(|a| a.parse().ok())
        .unwrap_or(20);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut all = Tally::default();
    for name in GARMENT_TYPES {
        let t = template(name).expect("bundled");
        let mut tally = Tally::default();
        for seed in 0..seeds {
            for panel in sample(&t, seed).expect("samples").panels.values() {
                let mut mask = rasterize(panel);
                if noise > 0.0 {
                    add_noise(&mut mask, noise, &mut rng);
                }
                tally.add(panel, vectorize(&mask).ok());
            }
        }
        println!("{}", tally.line(name));
        all.merge(&tally);
    }
    println!("{}", all.line("all"));
    if noise > 0.0 {
        println!("(with uniform noise of ±{noise} on both channels)");
    }
}
