//! Exports in a real browser: each button downloads the shown pattern, and each file reads back
//! with the panels the editor shows (the PNG at the resolution chosen beside its button).

use e2e::ComputeMode;
use e2e::downloads::downloaded;
use e2e::editor::{EditorPage, TEE_SLOTS};
use pattern::export::dxf::astm;
use pattern::export::pdf::{Paper, PdfOptions, page_plan, printed_drawing};
use pattern::export::png::{PngOptions, png_size};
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
    page.click("#png-dpi option[value='25']").await;
    for id in [
        "svg",
        "json",
        "dxf",
        "dxf-astm",
        "pdf-a4",
        "pdf-letter",
        "png",
    ] {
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

    let dxf_path = downloaded(dir.path(), "-aama.dxf").await;
    let drawing = dxf::Drawing::load_file(dxf_path.to_str().unwrap()).unwrap();
    assert_eq!(drawing.blocks().count(), names.len());

    let astm_path = downloaded(dir.path(), "-astm.dxf").await;
    let drawing = dxf::Drawing::load_file(astm_path.to_str().unwrap()).unwrap();
    let mut blocks: Vec<String> = drawing.blocks().map(|b| b.name.clone()).collect();
    blocks.sort();
    assert_eq!(blocks, names, "one ASTM block per piece");
    for block in drawing.blocks() {
        let layers: Vec<&str> = block
            .entities
            .iter()
            .map(|e| e.common.layer.as_str())
            .collect();
        for layer in [
            astm::LAYER_BOUNDARY,
            astm::LAYER_TURN_POINTS,
            astm::LAYER_NOTCHES,
            astm::LAYER_GRAIN,
            astm::LAYER_SEW,
            astm::LAYER_ANNOTATION,
            astm::LAYER_BOUNDARY_QUALITY,
            astm::LAYER_SEW_QUALITY,
        ] {
            assert!(layers.contains(&layer), "{}: layer {layer}", block.name);
        }
    }

    let png_path = downloaded(dir.path(), ".png").await;
    let image = image::open(&png_path).expect("the PNG decodes").to_rgb8();

    let options = PngOptions {
        dpi: 25.0,
        ..PngOptions::default()
    };
    let size = (u64::from(image.width()), u64::from(image.height()));
    assert_eq!(size, png_size(&pattern, &options), "the sheet at 25 dpi");
    let inked = image.pixels().filter(|p| p.0 != [255, 255, 255]).count();
    assert!(inked > 1000, "{inked} inked pixels");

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
