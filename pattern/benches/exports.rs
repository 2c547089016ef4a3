//! Time to make each export of a tee and a jumpsuit template: the tiled PDF on A4 and US Letter
//! (with its size and page count printed first), the SVG and the DXF.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pattern::export::Units;
use pattern::export::dxf::to_dxf;
use pattern::export::pdf::{Paper, PdfOptions, page_plan, printed_drawing, to_tiled_pdf};
use pattern::export::svg::{SvgOptions, to_svg};
use pattern::templates::template;

fn exports(c: &mut Criterion) {
    let mut group = c.benchmark_group("exports");
    for name in ["tee", "jumpsuit"] {
        let t = template(name).expect("bundled");
        for paper in [Paper::A4, Paper::Letter] {
            let options = PdfOptions {
                paper,
                ..PdfOptions::default()
            };
            let bytes = to_tiled_pdf(&t, &options).expect("fits");
            let (grid, printed) = page_plan(&printed_drawing(&t, &options), paper).expect("fits");
            println!(
                "{name} on {}: {} pages ({} of {}×{} tiles printed), {} bytes",
                paper.name(),
                printed.len() + 1,
                printed.len(),
                grid.rows,
                grid.cols,
                bytes.len()
            );
            group.bench_function(format!("pdf {name} {}", paper.name()), |b| {
                b.iter(|| to_tiled_pdf(black_box(&t), &options))
            });
        }
        let svg = SvgOptions {
            units: Units::Cm,
            ..SvgOptions::default()
        };
        group.bench_function(format!("svg {name}"), |b| {
            b.iter(|| to_svg(black_box(&t), &svg))
        });
        group.bench_function(format!("dxf {name}"), |b| {
            b.iter(|| to_dxf(black_box(&t), 1.0))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = exports
}
criterion_main!(benches);
