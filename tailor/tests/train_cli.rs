//! `tailor train` and `tailor eval` on the two-garment fixture dataset with the tiny network.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use common::{fixture_dataset, tailor};

/// The fixture dataset with both garments in every split.
fn fixture(dir: &Path) -> PathBuf {
    fixture_dataset(dir, &["train", "valid", "test_seen", "test_unseen"])
}

fn check(out: &Output) -> String {
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn a_tiny_run_trains_resumes_and_evaluates() {
    let dir = std::env::temp_dir().join(format!("tailor-train-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let weights = dir.join("tiny.bpk");
    let data = fixture(&dir);
    let train_with = |extra: &[&str]| {
        let mut args = vec![
            "train",
            "--data",
            data.to_str().unwrap(),
            "--out",
            weights.to_str().unwrap(),
            "--size",
            "tiny",
            "--quiet",
        ];
        args.extend_from_slice(extra);
        tailor(&args)
    };
    let train = |steps: &str| {
        train_with(&[
            "--batch",
            "2",
            "--steps",
            steps,
            "--checkpoint-every",
            "2",
            "--seed",
            "3",
        ])
    };
    check(&train("2"));
    let state = std::fs::read_to_string(dir.join("tiny.bpk.checkpoints/state.json")).unwrap();
    assert!(state.contains("\"step\": 2"), "{state}");
    let out = train("4");
    assert!(String::from_utf8_lossy(&out.stderr).contains("resuming at step 2"));
    check(&out);
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("tiny.train.json")).unwrap())
            .unwrap();
    assert_eq!(record["steps"], 4);
    assert_eq!(record["history"].as_array().unwrap().len(), 2);
    assert!(record["history"][1]["train"]["total"].as_f64().unwrap() > 0.0);
    let svg = std::fs::read_to_string(dir.join("tiny.loss.svg")).unwrap();
    assert_eq!(svg.matches("<polyline").count(), 14);

    let table = dir.join("eval.json");
    let stdout = check(&tailor(&[
        "eval",
        "--data",
        data.to_str().unwrap(),
        "--weights",
        weights.to_str().unwrap(),
        "--splits",
        "train",
        "--json",
        table.to_str().unwrap(),
    ]));
    assert!(stdout.contains("text/mask"), "{stdout}");
    let table: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&table).unwrap()).unwrap();
    for key in [
        "text/mask",
        "text/learned",
        "sketch/mask",
        "no_instruction/learned",
    ] {
        assert_eq!(table["train"][key]["patterns"], 2, "{key}: {table}");
    }
    // Scan-like input, and the template-mean row beside the network's (the fixture's train
    // split gives the means).
    let scan_like = dir.join("eval_scan_like.json");
    check(&tailor(&[
        "eval",
        "--data",
        data.to_str().unwrap(),
        "--weights",
        weights.to_str().unwrap(),
        "--splits",
        "train",
        "--scan-like",
        "--json",
        scan_like.to_str().unwrap(),
    ]));
    let scan_like: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&scan_like).unwrap()).unwrap();
    let rows = &scan_like["train"];
    assert_eq!(
        rows["no_instruction/template_mean"]["patterns"], 2,
        "{rows}"
    );
    for key in ["no_instruction/learned", "no_instruction/template_mean"] {
        let placed = rows[key]["placed_panel_l2_cm"].as_f64().unwrap_or(f64::NAN);
        assert!(placed.is_finite() && placed >= 0.0, "{key}: {placed}");
    }
    // Another seed must not resume this run's checkpoint.
    let other = train_with(&["--steps", "6"]);
    assert!(!other.status.success());
    assert!(String::from_utf8_lossy(&other.stderr).contains("another seed"));
}
