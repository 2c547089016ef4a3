//! Mask round trip over every panel of sampled templates, scored with Panel L2.
//!
//! `cargo run --release -p pattern --example mask_round_trip -- [SEEDS] [--edge-count]`
//! (`--edge-count` gives the vectorizer the true number of edges).

use pattern::mask::{rasterize, vectorize, vectorize_with_edge_count};
use pattern::metrics::panel_l2;
use pattern::sampling::sample;
use pattern::templates::{GARMENT_TYPES, template};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seeds: u64 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(10);
    let hinted = args.iter().any(|a| a == "--edge-count");
    let (mut total, mut count, mut same) = (0.0, 0usize, 0usize);
    for name in GARMENT_TYPES {
        let t = template(name).expect("bundled");
        let (mut l2_sum, mut n, mut matched) = (0.0, 0usize, 0usize);
        for seed in 0..seeds {
            for panel in sample(&t, seed).expect("samples").panels.values() {
                let mask = rasterize(panel);
                let back = if hinted {
                    vectorize_with_edge_count(&mask, panel.edges.len())
                } else {
                    vectorize(&mask)
                }
                .expect("a panel");
                let centre = panel.bounding_box().center().to_vec2();
                let mut truth = panel.clone();
                truth.vertices.iter_mut().for_each(|v| *v -= centre);
                l2_sum += panel_l2(&back, &truth);
                matched += (back.edges.len() == panel.edges.len()) as usize;
                n += 1;
            }
        }
        println!(
            "{name:24} Panel L2 {:6.2} cm   same edge count {:5.1}%",
            l2_sum / n as f64,
            matched as f64 * 100.0 / n as f64
        );
        total += l2_sum;
        count += n;
        same += matched;
    }
    println!(
        "all {count} panels: mean Panel L2 {:.2} cm, same edge count {:.1}%",
        total / count as f64,
        same as f64 * 100.0 / count as f64
    );
}
