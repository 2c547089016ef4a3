//! Rasterize and vectorize time per panel, over every panel of a sample of each garment type.
//!
//! Each iteration handles the next panel of the set in turn, so the times criterion prints
//! are per panel, averaged over the mix of garment types.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pattern::Panel;
use pattern::mask::{MASK_SIZE, rasterize, vectorize};
use pattern::sampling::sample;
use pattern::templates::{GARMENT_TYPES, template};

fn panels() -> Vec<Panel> {
    GARMENT_TYPES
        .iter()
        .flat_map(|name| {
            let t = template(name).expect("bundled");
            sample(&t, 1).expect("samples").panels.into_values()
        })
        .collect()
}

fn masks(c: &mut Criterion) {
    let panels = panels();
    let masks: Vec<_> = panels.iter().map(rasterize).collect();
    println!(
        "{} panels of {} garment types, {MASK_SIZE}×{MASK_SIZE} two-channel masks; times are per panel",
        panels.len(),
        GARMENT_TYPES.len()
    );
    let mut group = c.benchmark_group("masks");
    let mut next = 0;
    group.bench_function("rasterize", |b| {
        b.iter(|| {
            next = (next + 1) % panels.len();
            rasterize(black_box(&panels[next]))
        })
    });
    group.bench_function("vectorize", |b| {
        b.iter(|| {
            next = (next + 1) % masks.len();
            vectorize(black_box(&masks[next])).expect("a panel")
        })
    });
    group.finish();
}

criterion_group!(benches, masks);
criterion_main!(benches);
