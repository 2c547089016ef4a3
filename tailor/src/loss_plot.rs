//! Loss curves as an SVG picture: one panel per loss term, training and validation, log scale.

use std::fmt::Write as _;
use std::fs;
use std::io;
use std::path::Path;

use training::train_step::LossReport;

/// Reads one loss term off a report.
type Term = fn(&LossReport) -> f32;

/// The terms drawn, with their names.
const TERMS: [(&str, Term); 7] = [
    ("total", |r| r.total),
    ("confidence", |r| r.confidence),
    ("mask", |r| r.mask),
    ("placement", |r| r.placement),
    ("outline", |r| r.outline),
    ("stitch", |r| r.stitch),
    ("association", |r| r.association),
];

const WIDTH: f64 = 300.0;
const HEIGHT: f64 = 180.0;
const COLUMNS: usize = 4;

/// Writes the curves of `history` (step, mean training losses, validation losses) to `path`.
pub fn write_loss_svg(path: &Path, history: &[(usize, LossReport, LossReport)]) -> io::Result<()> {
    fs::write(path, loss_svg(history))
}

/// The SVG text of the curves of `history`.
pub fn loss_svg(history: &[(usize, LossReport, LossReport)]) -> String {
    let rows = TERMS.len().div_ceil(COLUMNS);
    let mut svg = String::new();
    let _ = write!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">"#,
        w = WIDTH * COLUMNS as f64,
        h = HEIGHT * rows as f64
    );
    svg.push_str(r##"<rect width="100%" height="100%" fill="#fff"/>"##);
    let last_step = history.iter().map(|h| h.0).max().unwrap_or(1).max(1) as f64;
    for (index, (name, term)) in TERMS.iter().enumerate() {
        let (x0, y0) = (
            (index % COLUMNS) as f64 * WIDTH,
            (index / COLUMNS) as f64 * HEIGHT,
        );
        let values: Vec<f32> = history
            .iter()
            .flat_map(|(_, t, v)| [term(t), term(v)])
            .filter(|v| *v > 0.0 && v.is_finite())
            .collect();
        let (lo, hi) = values.iter().fold((f32::MAX, f32::MIN), |(lo, hi), v| {
            (lo.min(v.log10()), hi.max(v.log10()))
        });
        let (lo, hi) = if lo < hi {
            (f64::from(lo), f64::from(hi))
        } else {
            (-1.0, 1.0)
        };
        let (left, top, w, h) = (x0 + 40.0, y0 + 20.0, WIDTH - 55.0, HEIGHT - 45.0);
        let _ = write!(
            svg,
            r##"<rect x="{left}" y="{top}" width="{w}" height="{h}" fill="none" stroke="#999"/><text x="{left}" y="{t}">{name} (log scale, 10^{lo:.1} to 10^{hi:.1})</text><text x="{left}" y="{b}">step 0 to {last_step}</text>"##,
            t = top - 6.0,
            b = top + h + 14.0
        );
        for (series, colour, pick) in [
            (
                "train",
                "#1f77b4",
                (|p: &(usize, LossReport, LossReport)| p.1) as fn(&_) -> LossReport,
            ),
            ("valid", "#d62728", |p| p.2),
        ] {
            let points: Vec<String> = history
                .iter()
                .filter_map(|p| {
                    let value = term(&pick(p));
                    (value > 0.0 && value.is_finite()).then(|| {
                        let x = left + w * p.0 as f64 / last_step;
                        let y = top + h * (1.0 - (f64::from(value.log10()) - lo) / (hi - lo));
                        format!("{x:.1},{y:.1}")
                    })
                })
                .collect();
            let _ = write!(
                svg,
                r#"<polyline fill="none" stroke="{colour}" stroke-width="1.5" points="{}"><title>{series}</title></polyline>"#,
                points.join(" ")
            );
        }
    }
    svg.push_str(r##"<text x="8" y="12" fill="#1f77b4">training</text><text x="70" y="12" fill="#d62728">validation</text></svg>"##);
    svg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_term_gets_both_curves() {
        let report = |v: f32| LossReport {
            total: v,
            confidence: v / 2.0,
            mask: v / 3.0,
            placement: v / 4.0,
            association: v / 5.0,
            outline: v / 6.0,
            stitch: v / 7.0,
        };
        let history: Vec<_> = (1..5)
            .map(|i| (i * 10, report(1.0 / i as f32), report(1.2 / i as f32)))
            .collect();
        let svg = loss_svg(&history);
        assert_eq!(svg.matches("<polyline").count(), 2 * TERMS.len());
        assert!(svg.contains("stitch (log scale"));
        assert!(svg.ends_with("</svg>") && !svg.contains("NaN"));
    }
}
