//! `tailor predict` with the committed weights on a committed sample scan.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::LazyLock;

use common::tailor;

/// The bundled tee sample, by its full path (the tests run in the crate's folder).
static TEE: LazyLock<String> = LazyLock::new(|| {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../public/samples/tee.glb")
        .to_string_lossy()
        .into_owned()
});

/// A path for file `name` in a new folder of its own.
fn scratch(name: &str) -> PathBuf {
    common::scratch("predict", name).join(name)
}

#[test]
fn a_sample_scan_gives_a_pattern_and_a_prompt_edits_it() {
    let (json, svg) = (scratch("tee.json"), scratch("tee.svg"));
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "-o",
        json.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let out = tailor(&["validate", json.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let pattern = std::fs::read_to_string(&json).unwrap();
    assert!(pattern.contains("\"sleeve_lf\""), "{pattern}");
    assert!(stderr.contains("seams trued: "), "{stderr}");
    let written = pattern::Pattern::from_json(&pattern).unwrap();
    let apart = pattern::stitch_mismatches(&written, pattern::seam_truing::TRUE_WITHIN_CM);
    assert!(
        apart.is_empty(),
        "the file's stitched edges match: {apart:?}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));

    let edited = scratch("tee-sleeveless.json");
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--prompt",
        "No sleeves, please!",
        "-o",
        edited.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("understood: remove"), "{stderr}");
    let pattern = std::fs::read_to_string(&edited).unwrap();
    assert!(!pattern.contains("sleeve"), "{pattern}");
    assert!(pattern.contains("\"top_front\""), "{pattern}");

    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--prompt",
        "blorp zint",
        "-o",
        scratch("nothing.json").to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("not understood: blorp, zint"), "{stderr}");
    assert!(stderr.contains("names no garment or panel"), "{stderr}");
}

#[test]
fn predict_works_from_any_directory_with_its_built_in_weights() {
    let elsewhere = common::scratch("predict", "elsewhere");
    let json = elsewhere.join("tee.json");
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .current_dir(&elsewhere)
        .args(["predict", TEE.as_str(), "-o", "tee.json"])
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let pattern = pattern::Pattern::from_json(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(pattern.panels.len(), 6, "{:?}", pattern.panels.keys());

    // Weights named on the command line are read from there, and a wrong path says so.
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .current_dir(&elsewhere)
        .args(["predict", TEE.as_str(), "-o", "x.json"])
        .args(["--weights", "missing.bpk"])
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("missing.config.json"), "{stderr}");
}

#[test]
fn frame_flags_replace_the_readers_assumptions_and_the_frame_is_printed() {
    let out = tailor(&["predict", TEE.as_str(), "-o", "/dev/null"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("frame: read as metres, Y up, front towards +Z\n"),
        "{stderr}"
    );
    // The tee read as decimetres is 7 cm across: no garment is that size, and it says so.
    let out = tailor(&["predict", TEE.as_str(), "--unit", "dm", "-o", "/dev/null"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("frame: read as decimetres, Y up, front towards +Z\n"),
        "{stderr}"
    );
    assert!(stderr.contains("unit: decimetres, as chosen"), "{stderr}");
    assert!(stderr.contains("the scan is 7.4"), "{stderr}");
    assert!(stderr.contains("no garment is that size"), "{stderr}");
    assert!(stderr.contains("in the units assumed?"), "{stderr}");
    // Up given, front and back swapped, then a quarter turn about the vertical.
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--up",
        "-y",
        "--flip",
        "--turn",
        "y",
        "-o",
        "/dev/null",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("frame: read as metres, −Y up, front towards +X\n"),
        "{stderr}"
    );
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--unit",
        "furlongs",
        "-o",
        "/dev/null",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("\"furlongs\" is not a unit: use m, dm, cm, mm, in"),
        "{stderr}"
    );
}

#[test]
fn a_broken_scan_is_refused_with_its_reason() {
    let broken = scratch("broken.glb");
    std::fs::write(&broken, b"glTF\x02\x00\x00\x00\xff\xff\x00\x00").unwrap();
    let out = tailor(&["predict", broken.to_str().unwrap(), "-o", "/dev/null"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("truncated"), "{stderr}");
}

#[test]
fn quantized_weights_are_about_half_the_file_and_still_predict_the_tee() {
    let weights =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../public/weights/personaltailor.bpk");
    let quantized = scratch("int8.bpk");
    let out = tailor(&[
        "quantize",
        weights.to_str().unwrap(),
        "-o",
        quantized.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let (full, small) = (
        std::fs::metadata(&weights).unwrap().len(),
        std::fs::metadata(&quantized).unwrap().len(),
    );
    assert!(small * 10 < full * 6, "{small} B from {full} B");
    assert!(quantized.with_extension("config.json").exists());

    let json = scratch("tee-int8.json");
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--weights",
        quantized.to_str().unwrap(),
        "-o",
        json.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let pattern = pattern::Pattern::from_json(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let mut names: Vec<&str> = pattern.panels.keys().map(String::as_str).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "sleeve_lb",
            "sleeve_lf",
            "sleeve_rb",
            "sleeve_rf",
            "top_back",
            "top_front"
        ]
    );
}

#[test]
fn a_sketched_panel_follows_its_sketch_and_its_seams_stay_trued() {
    // A front with a V neck, 56 cm wide and 62 cm long, drawn as two strokes in cm (y up) over
    // the predicted front, which is centred on its box.
    let sketch = [
        vec![
            [0.0, 0.0],
            [56.0, 0.0],
            [50.0, 45.0],
            [44.0, 62.0],
            [34.0, 62.0],
        ],
        vec![
            [34.0, 62.0],
            [28.0, 46.0],
            [22.0, 62.0],
            [12.0, 62.0],
            [6.0, 45.0],
        ],
    ]
    .map(|stroke| {
        stroke
            .iter()
            .map(|[x, y]| [x - 28.0, y - 31.0])
            .collect::<Vec<_>>()
    });
    let strokes = scratch("v-neck.json");
    std::fs::write(&strokes, serde_json::to_string(&sketch).unwrap()).unwrap();
    let silhouette: Vec<kurbo::Point> = sketch
        .concat()
        .iter()
        .map(|p| kurbo::Point::new(p[0], p[1]))
        .collect();
    let front = |file: &Path| {
        let text = std::fs::read_to_string(file).unwrap();
        let pattern = pattern::Pattern::from_json(&text).unwrap();
        let apart = pattern::stitch_mismatches(&pattern, pattern::seam_truing::TRUE_WITHIN_CM);
        assert!(apart.is_empty(), "stitched edges match: {apart:?}");
        let front = &pattern.panels["top_front"];
        let r = front.bounding_box();
        let iou = pattern::sketch_fit::silhouette_iou(front, &silhouette);
        (iou, [r.width(), r.height()])
    };
    let (plain, sketched) = (scratch("plain.json"), scratch("sketched.json"));
    let out = tailor(&["predict", TEE.as_str(), "-o", plain.to_str().unwrap()]);
    assert!(out.status.success());
    let sketch_arg = format!("top_front={}", strokes.display());
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--sketch",
        &sketch_arg,
        "-o",
        sketched.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("top_front drawn along its sketch"),
        "{stderr}"
    );
    let ((before, plain_size), (after, size)) = (front(&plain), front(&sketched));
    assert!(
        after >= 0.85 && after > before + 0.05,
        "the front's IoU with the sketch: {before:.3} unsketched, {after:.3} sketched"
    );
    // The front is as large as it was drawn.
    assert!(
        (size[0] - 56.0).abs() < 1.5 && (size[1] - 62.0).abs() < 1.5,
        "the sketched front is {size:.1?} cm, drawn 56 x 62 (unsketched {plain_size:.1?})"
    );
    let out = tailor(&["validate", sketched.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );

    // A slot that does not exist is refused with the list of those that do.
    let out = tailor(&[
        "predict",
        TEE.as_str(),
        "--sketch",
        "front=x.json",
        "-o",
        sketched.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("sleeve_lf"),
        "{stderr}"
    );
}
