//! End-to-end tests of the `tailor` binary.

use std::path::PathBuf;
use std::process::{Command, Output};

fn tailor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tailor-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn sample_then_validate_then_render() {
    let sample = scratch("tee.json");
    let out = tailor(&[
        "sample",
        "tee",
        "--seed",
        "4",
        "-o",
        sample.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let out = tailor(&["validate", sample.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );

    let (svg, dxf, pdf) = (scratch("tee.svg"), scratch("tee.dxf"), scratch("tee.pdf"));
    let out = tailor(&[
        "render",
        sample.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--dxf",
        dxf.to_str().unwrap(),
        "--pdf",
        pdf.to_str().unwrap(),
        "--paper",
        "letter",
        "--seam-allowance",
        "1.5",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .contains("data-panel=\"front\"")
    );
    assert!(
        std::fs::read_to_string(&dxf)
            .unwrap()
            .contains("Piece Name: front")
    );
    let pdf = std::fs::read(&pdf).unwrap();
    assert!(pdf.starts_with(b"%PDF-1.4") && pdf.ends_with(b"%%EOF\n"));
    let text = String::from_utf8_lossy(&pdf);
    assert!(
        text.contains("/MediaBox [0 0 612.00 792.00]"),
        "US Letter pages"
    );
}

#[test]
fn render_writes_dxf_astm_and_a_png_at_the_chosen_resolution() {
    let sample = scratch("jacket.json");
    let out = tailor(&[
        "sample",
        "jacket",
        "--seed",
        "2",
        "-o",
        sample.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let (astm, png) = (scratch("jacket-astm.dxf"), scratch("jacket.png"));
    let out = tailor(&[
        "render",
        sample.to_str().unwrap(),
        "--dxf-astm",
        astm.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--dpi",
        "36",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&astm).unwrap();
    assert!(text.contains("Style Name: jacket") && text.contains("Piece Name: front"));
    let pattern = pattern::Pattern::from_json(&std::fs::read_to_string(&sample).unwrap()).unwrap();
    let options = pattern::export::png::PngOptions {
        dpi: 36.0,
        ..Default::default()
    };
    let image = image::open(&png).expect("a PNG").to_rgb8();
    let size = (u64::from(image.width()), u64::from(image.height()));
    assert_eq!(size, pattern::export::png::png_size(&pattern, &options));

    let out = tailor(&[
        "render",
        sample.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--dpi",
        "1200",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("dpi or less"), "{err}");
    let out = tailor(&["render", sample.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("nothing to write"));
}

#[test]
fn same_seed_writes_the_same_sample() {
    let (a, b) = (scratch("a.json"), scratch("b.json"));
    for path in [&a, &b] {
        let out = tailor(&[
            "sample",
            "skirt_2_panels",
            "--seed",
            "9",
            "-o",
            path.to_str().unwrap(),
        ]);
        assert!(out.status.success());
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn an_invalid_pattern_exits_1_and_names_the_problem() {
    let bad = scratch("bad.json");
    std::fs::write(
        &bad,
        r#"{"pattern": {"panels": {"p": {"vertices": [[0, 0], [1, 0], [0, 1]],
            "edges": [{"endpoints": [0, 1]}, {"endpoints": [1, 2]}, {"endpoints": [2, 0]}]}},
          "stitches": [[{"panel": "p", "edge": 0}, {"panel": "q", "edge": 1}]]}}"#,
    )
    .unwrap();
    let out = tailor(&["validate", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("panel \"q\" does not exist"));
}

#[test]
fn an_unknown_template_is_an_error() {
    let out = tailor(&[
        "sample",
        "kilt",
        "-o",
        scratch("kilt.json").to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bundled template"));
}
