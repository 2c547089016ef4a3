//! Rasterize and vectorize time per panel, over every panel of a sample of each garment type.

use criterion::{Criterion, criterion_group, criterion_main};
use pattern::Panel;
use pattern::mask::{rasterize, vectorize};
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
    let per_panel = panels.len() as u64;
    let mut group = c.benchmark_group("masks");
    group.throughput(criterion::Throughput::Elements(per_panel));
    group.bench_function("rasterize", |b| {
        b.iter(|| {
            panels
                .iter()
                .map(rasterize)
                .map(|m| m.count())
                .sum::<usize>()
        })
    });
    group.bench_function("vectorize", |b| {
        b.iter(|| {
            masks
                .iter()
                .map(|m| vectorize(m).expect("a panel").edges.len())
                .sum::<usize>()
        })
    });
    group.finish();
    println!(
        "{per_panel} panels per iteration: divide the times above by {per_panel} for one panel"
    );
}

criterion_group!(benches, masks);
criterion_main!(benches);
