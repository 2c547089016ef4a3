//! Exports in a real browser: each button downloads the shown pattern, and each file reads back
//! with the panels the editor shows.

use e2e::ComputeMode;
use e2e::downloads::downloaded;
use e2e::editor::{EditorPage, TEE_SLOTS};
use pattern::export::pdf::{Paper, PdfOptions, page_plan, printed_drawing};
use std::path::Path;

/// The MediaBox sizes of a PDF's pages, as written.
fn media_boxes(pdf: &str) -> Vec<String> {
    pdf.match_indices("/MediaBox [")
        .map(|(at, _)| {
            let rest = &pdf[at + "/MediaBox [".len()..];
            rest[..rest.find(']').unwrap()].trim().to_string()
        })
        .collect()
}

/// How many `/Type /Page` objects (not `/Pages`) a PDF has.
fn page_count(pdf: &str) -> usize {
    pdf.match_indices("/Type /Page")
        .filter(|(at, m)| !pdf[at + m.len()..].starts_with('s'))
        .count()
}

/// The PDF at `path` has an overview page and one page per inked tile of `pattern` laid out for
/// `paper` (with the editor's default seam allowance), each of `size` points.
fn check_pdf(path: &Path, pattern: &pattern::Pattern, paper: Paper, size: &str) {
    let bytes = std::fs::read(path).unwrap();
    assert!(bytes.starts_with(b"%PDF"), "{}", path.display());
    let text = String::from_utf8_lossy(&bytes);
    let options = PdfOptions {
        paper,
        ..PdfOptions::default()
    };
    let (_, tiles) = page_plan(&printed_drawing(pattern, &options), paper).unwrap();
    assert!(tiles.len() >= 2, "the tee spans several pages: {tiles:?}");
    assert_eq!(page_count(&text), tiles.len() + 1, "{}", path.display());
    let boxes = media_boxes(&text);
    assert_eq!(boxes.len(), page_count(&text), "{boxes:?}");
    for b in &boxes {
        let numbers: Vec<f64> = b.split_whitespace().map(|n| n.parse().unwrap()).collect();
        let want: Vec<f64> = size
            .split_whitespace()
            .map(|n| n.parse().unwrap())
            .collect();
        assert_eq!(numbers.len(), 4, "{b}");
        assert!(
            numbers[2..]
                .iter()
                .zip(&want)
                .all(|(a, b)| (a - b).abs() < 0.01),
            "{}: {b} is not {size}",
            path.display()
        );
    }
}

async fn every_export_reads_back(mode: ComputeMode) {
    let dir = tempfile::tempdir().unwrap();
    let page = EditorPage::open_with(mode, "", Some(dir.path())).await;
    page.open_sample("tee", TEE_SLOTS.len()).await;
    let mut names: Vec<String> = page.panels().await.into_iter().map(|p| p.0).collect();
    names.sort();
    for id in ["svg", "json", "dxf", "pdf-a4", "pdf-letter"] {
        page.click(&format!("#export-{id}")).await;
    }

    let svg = std::fs::read_to_string(downloaded(dir.path(), ".svg").await).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let mut drawn: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("g"))
        .filter_map(|n| n.attribute("data-panel"))
        .collect();
    drawn.sort_unstable();
    assert_eq!(drawn, names);

    let json = std::fs::read_to_string(downloaded(dir.path(), ".json").await).unwrap();
    let pattern = pattern::Pattern::from_json(&json).unwrap();
    let mut read: Vec<&String> = pattern.panels.keys().collect();
    read.sort();
    assert_eq!(read, names.iter().collect::<Vec<_>>());

    let dxf_path = downloaded(dir.path(), ".dxf").await;
    let drawing = dxf::Drawing::load_file(dxf_path.to_str().unwrap()).unwrap();
    assert_eq!(drawing.blocks().count(), names.len());

    let a4 = downloaded(dir.path(), "-a4.pdf").await;
    check_pdf(&a4, &pattern, Paper::A4, "595.28 841.89");
    let letter = downloaded(dir.path(), "-letter.pdf").await;
    check_pdf(&letter, &pattern, Paper::Letter, "612 792");
    page.close().await;
}

e2e::in_both_modes!(
    every_export_reads_back:
    webgpu_every_export_reads_back,
    cpu_every_export_reads_back
);
