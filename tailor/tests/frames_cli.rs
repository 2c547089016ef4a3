//! `tailor frames`, `tailor eval --drape-back` and `tailor transfers` with the committed weights,
//! on the training crate's two-garment fixture dataset (a tee and a two-panel skirt).

mod common;

use std::path::{Path, PathBuf};

use common::{fixture_dataset, scratch, tailor_ok};
use serde_json::Value;

/// The fixture's two garments, both in `split`.
fn fixture(dir: &Path, split: &str) -> PathBuf {
    fixture_dataset(dir, &[split])
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_garment_written_in_centimetres_or_millimetres_predicts_as_in_metres() {
    let dir = scratch("frames", "units");
    let data = fixture(&dir, "valid");
    let table = dir.join("frames.json");
    let out = tailor_ok(&[
        "frames",
        "--data",
        data.to_str().unwrap(),
        "--splits",
        "valid",
        "--json",
        table.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("read as: "), "{stdout}");
    let variants = &read_json(&table)["variants"];
    let canonical = &variants["m, Y up (canonical)"];
    assert_eq!(canonical["garments"], 2, "{variants}");
    assert_eq!(canonical["same_set_pct"], 100.0, "{variants}");
    for unit in ["cm", "mm"] {
        let row = &variants[unit];
        assert_eq!(row["refused"], 0, "{unit}: {row}");
        assert_eq!(row["same_set_pct"], 100.0, "{unit}: {row}");
        // Only the scale differs, which the reader takes out: the clouds, and so the panels,
        // are the canonical file's but for rounding.
        let change = row["l2_change_max_cm"].as_f64().unwrap();
        assert!(change < 0.1, "{unit}: {row}");
        let frames = row["frames"].as_object().unwrap();
        let unit_word = if unit == "cm" {
            "centimetres"
        } else {
            "millimetres"
        };
        assert!(
            frames.keys().all(|f| f.contains(unit_word)),
            "{unit}: {frames:?}"
        );
    }
    for row in variants.as_object().unwrap().values() {
        assert_eq!(row["garments"], 2, "{row}");
    }
}

#[test]
fn eval_drapes_back_each_prediction_and_gives_its_chamfer_distance() {
    let dir = scratch("frames", "drape_back");
    let data = fixture(&dir, "test_seen");
    let weights =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../public/weights/personaltailor.bpk");
    let table = dir.join("eval.json");
    let out = tailor_ok(&[
        "eval",
        "--data",
        data.to_str().unwrap(),
        "--weights",
        weights.to_str().unwrap(),
        "--splits",
        "test_seen",
        "--drape-back",
        "--json",
        table.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("median Chamfer distance"), "{stdout}");
    let back = &read_json(&table)["test_seen"]["drape_back"];
    let draped = back["draped"].as_u64().unwrap();
    let not_sewn = back["not_sewn"].as_u64().unwrap();
    assert_eq!(draped + not_sewn, 2, "{back}");
    assert_eq!(draped, 2, "both predictions sew: {back}");
    // The network's own tee and skirt, draped back, sit within a few centimetres of the
    // clouds it was given; a pattern of the wrong garment is tens of centimetres off.
    let median = back["median_chamfer_cm"].as_f64().unwrap();
    assert!(median > 0.0 && median < 4.0, "{back}");
    // Both were draped in the T-pose, and the arm fit finds them so.
    let angle = back["median_arm_angle_deg"].as_f64().unwrap();
    assert!((80.0..=90.0).contains(&angle), "{back}");
    assert!(
        back["median_t_pose_chamfer_cm"].as_f64().is_some(),
        "{back}"
    );
}

#[test]
fn transfers_switch_the_slots_by_name_and_draw_each_sketched_panel_along_its_sketch() {
    let dir = scratch("frames", "transfers");
    let data = fixture(&dir, "test_seen");
    let table = dir.join("transfers.json");
    let out = tailor_ok(&[
        "transfers",
        "--data",
        data.to_str().unwrap(),
        "--splits",
        "test_seen",
        "--pairs",
        "2",
        "--json",
        table.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("all/sketch"), "{stdout}");
    let table = read_json(&table);
    assert_eq!(table["pairs"], 2, "{table}");
    let rows = &table["rows"];
    // The tee's scan towards the skirt and the skirt's towards the tee: before, neither has a
    // slot of the other; "make it a skirt" / "make it a t-shirt" gives exactly the target's.
    let before = &rows["all/before"];
    assert_eq!(before["right_slots_pct"], 0.0, "{before}");
    assert!(
        before["missing_per_pair"].as_f64().unwrap() >= 2.0,
        "{before}"
    );
    assert_eq!(rows["all/text"]["right_slots_pct"], 100.0, "{rows}");
    // Every panel of the target sketched: each drawn panel follows its (jittered) sketch.
    let sketch = &rows["all/sketch"];
    assert!(sketch["sketched_panels"].as_u64().unwrap() >= 6, "{sketch}");
    let fidelity = sketch["sketch_fidelity_median"].as_f64().unwrap();
    assert!(fidelity >= 0.85, "{sketch}");
    let shape = sketch["shape_iou"].as_f64().unwrap();
    assert!(shape > 0.0 && shape <= 1.0, "{sketch}");
    // One panel of each source's own design drawn differently and sketched: it moves towards
    // the variant and follows its sketch.
    let variant = &table["sketch_variant"];
    assert!(variant["pairs"].as_u64().unwrap() >= 1, "{variant}");
    let iou = |k: &str| variant[k].as_f64().unwrap();
    assert!(
        iou("sketched_shape_iou_after") > iou("sketched_shape_iou_before"),
        "{variant}"
    );
    assert!(iou("sketch_fidelity_median") >= 0.85, "{variant}");
}
