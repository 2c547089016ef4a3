//! The committed weights on the committed sample scans: valid patterns with the right panels,
//! and personalization edits that the pattern obeys.

use std::path::{Path, PathBuf};

use design::{Instruction, interpret};
use futures_executor::block_on;
use model::Device;
use model::predictor::Prompt;
use pattern::Pattern;
use pattern::validation::{Severity, validate};
use predict::{PatternPredictor, PredictedPattern, instruction_prompt};
use scan_import::{read_scan, sample_points};

fn public() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../public")
}

fn predictor() -> PatternPredictor {
    let weights = public().join("weights");
    let config = std::fs::read_to_string(weights.join("personaltailor.config.json")).unwrap();
    let bytes = std::fs::read(weights.join("personaltailor.bpk")).unwrap();
    PatternPredictor::from_bytes(&config, &bytes, Device::flex()).unwrap()
}

fn points_of(sample: &str, count: usize) -> Vec<f32> {
    let bytes = std::fs::read(public().join(format!("samples/{sample}.glb"))).unwrap();
    let mesh = read_scan(&bytes).unwrap();
    sample_points(&mesh, count, 0)
        .into_iter()
        .flatten()
        .collect()
}

fn truth(sample: &str) -> Pattern {
    let text = std::fs::read_to_string(public().join(format!("samples/{sample}.json"))).unwrap();
    Pattern::from_json(&text).unwrap()
}

fn slots(predicted: &PredictedPattern) -> Vec<usize> {
    predicted.panel_slots.iter().map(|(_, s)| *s).collect()
}

fn assert_valid(predicted: &PredictedPattern, what: &str) {
    let problems: Vec<String> = validate(&predicted.pattern)
        .into_iter()
        .filter(|p| p.severity == Severity::Error)
        .map(|p| p.to_string())
        .collect();
    assert!(problems.is_empty(), "{what}: {problems:?}");
}

#[test]
fn seen_samples_give_valid_patterns_with_their_panel_count() {
    let predictor = predictor();
    let mut wrong = Vec::new();
    for sample in pattern::templates::SEEN_TYPES {
        let scan = predictor
            .encode(&points_of(sample, predictor.config().points))
            .unwrap();
        let predicted = block_on(predictor.predict(&scan, &Prompt::all_text())).unwrap();
        assert_valid(&predicted, sample);
        if predicted.pattern.panels.len() != truth(sample).panels.len() {
            wrong.push((sample, predicted.panel_slots));
        }
    }
    // The tee must be right; the evaluation's #Panels without instruction is about 95% on seen
    // types, so at most one of the twelve samples may miss a panel or have one too many.
    assert!(wrong.iter().all(|(s, _)| *s != "tee"), "{wrong:?}");
    assert!(wrong.len() <= 1, "{wrong:?}");
}

#[test]
fn no_sleeves_removes_the_sleeves_and_keeps_the_rest() {
    let predictor = predictor();
    let scan = predictor
        .encode(&points_of("tee", predictor.config().points))
        .unwrap();
    let first = block_on(predictor.predict(&scan, &Prompt::all_text())).unwrap();
    let mut active = vec![false; model::SLOT_COUNT];
    for slot in slots(&first) {
        active[slot] = true;
    }
    let understood = interpret("no sleeves");
    assert!(understood.unknown.is_empty());
    let instruction = understood.apply(&Instruction::from_active(&active));
    let edited = block_on(predictor.predict(&scan, &instruction_prompt(&instruction))).unwrap();
    assert_valid(&edited, "tee without sleeves");
    let sleeves = [3, 4, 5, 6];
    assert!(
        slots(&edited).iter().all(|s| !sleeves.contains(s)),
        "{:?}",
        edited.panel_slots
    );
    let kept: Vec<usize> = slots(&first)
        .into_iter()
        .filter(|s| !sleeves.contains(s))
        .collect();
    assert_eq!(slots(&edited), kept);
}
