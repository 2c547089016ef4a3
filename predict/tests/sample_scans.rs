//! The committed weights on the committed sample scans: valid patterns with the right panels,
//! and personalization edits that the pattern obeys.

use std::path::{Path, PathBuf};

use design::{Instruction, interpret};
use futures_executor::block_on;
use model::Device;
use pattern::Pattern;
use pattern::seam_truing::TRUE_WITHIN_CM;
use pattern::validation::{Severity, validate};
use predict::{DecodeMemo, EncodedScan, SAMPLING_SEED, Stage, no_pause, scan_cloud};
use predict::{PatternPredictor, PredictedPattern, instruction_prompt};
use scan_import::read_scan;

fn public() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../public")
}

fn predictor() -> PatternPredictor {
    let weights = public().join("weights");
    let config = std::fs::read_to_string(weights.join("personaltailor.config.json")).unwrap();
    let bytes = std::fs::read(weights.join("personaltailor.bpk")).unwrap();
    PatternPredictor::from_bytes(&config, &bytes, Device::flex()).unwrap()
}

/// The sample's cloud sampled with `seed` (the page uses [`SAMPLING_SEED`]).
fn cloud_of(sample: &str, seed: u64) -> Vec<[f32; 3]> {
    let bytes = std::fs::read(public().join(format!("samples/{sample}.glb"))).unwrap();
    let mesh = read_scan(&bytes).unwrap();
    scan_cloud(&mesh, seed)
}

/// The sample's pattern predicted without instruction from its cloud sampled with `seed`.
fn predict_sample(predictor: &PatternPredictor, sample: &str, seed: u64) -> PredictedPattern {
    block_on(predictor.predict_cloud(&cloud_of(sample, seed), no_pause))
        .unwrap()
        .1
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
        let predicted = predict_sample(&predictor, sample, SAMPLING_SEED);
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
    let (scan, first, plain) = predicted_as_page_does(&predictor, "tee");
    let understood = interpret("no sleeves");
    assert!(understood.unknown.is_empty());
    let instruction = understood.apply(&plain);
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

#[test]
fn the_tee_and_the_jacket_keep_their_panels_whatever_the_sampling() {
    // They differ by the jacket's split front (slot 1), the choice a single view wavers on. A
    // panel of the wrong kind is about 20 cm off: a tee's front once came out as a jacket's half
    // front at half the seeds (21 cm Panel L2), where a right one is 1-5 cm off.
    let predictor = predictor();
    let mut far_off = Vec::new();
    for sample in ["tee", "jacket"] {
        let want = truth(sample).panels.len();
        for seed in 0..6 {
            let predicted = predict_sample(&predictor, sample, seed);
            assert_eq!(
                predicted.pattern.panels.len(),
                want,
                "{sample} sampled with seed {seed}: {:?}",
                predicted.panel_slots
            );
            far_off.extend(
                panel_errors(sample, &predicted)
                    .iter()
                    .filter(|e| e.1 > 12.0)
                    .map(|e| (sample, seed, e.0, e.1)),
            );
        }
    }
    assert!(
        far_off.is_empty(),
        "(sample, seed, slot, Panel L2): {far_off:?}"
    );
}

/// Each panel of `sample`'s ground truth that `predicted` has: its slot, Panel L2 (cm) and
/// whether its edge count is right. The truth's loops are normalized as the dataset's are.
fn panel_errors(sample: &str, predicted: &PredictedPattern) -> Vec<(usize, f64, bool)> {
    let mut truth = truth(sample);
    pattern::normalize::normalize_edge_loops(&mut truth);
    truth
        .panels
        .iter()
        .filter_map(|(name, panel)| {
            let slot = pattern::classes::class_slot(sample, name)?;
            let (predicted_name, _) = predicted.panel_slots.iter().find(|(_, s)| *s == slot)?;
            let guess = &predicted.pattern.panels[predicted_name];
            let l2 = pattern::metrics::panel_l2(guess, panel);
            Some((slot, l2, guess.edges.len() == panel.edges.len()))
        })
        .collect()
}

#[test]
fn seen_samples_get_their_panel_shapes() {
    // On the test split the seen types average 0.7-3.4 cm Panel L2 per type with 99.8-100% of
    // the edge counts right; one sample at one sampling may do worse, but not by much.
    let predictor = predictor();
    let mut means = Vec::new();
    for sample in pattern::templates::SEEN_TYPES {
        let predicted = predict_sample(&predictor, sample, SAMPLING_SEED);
        let errors = panel_errors(sample, &predicted);
        let mean = errors.iter().map(|e| e.1).sum::<f64>() / errors.len().max(1) as f64;
        let wrong_edges: Vec<usize> = errors.iter().filter(|e| !e.2).map(|e| e.0).collect();
        assert!(
            wrong_edges.is_empty(),
            "{sample}: slots {wrong_edges:?} have the wrong edge count"
        );
        means.push((sample, mean));
    }
    let overall = means.iter().map(|m| m.1).sum::<f64>() / means.len() as f64;
    assert!(overall < 4.0, "mean Panel L2 {overall:.2} cm: {means:?}");
    assert!(means.iter().all(|m| m.1 < 7.0), "{means:?}");
}

#[test]
fn the_unseen_dress_and_jumpsuit_samples_get_their_panels_without_instruction() {
    // A dress or jumpsuit with sleeves is no seen type: sleeves only came with tees and jackets.
    let predictor = predictor();
    for sample in ["dress", "jumpsuit"] {
        let predicted = predict_sample(&predictor, sample, SAMPLING_SEED);
        assert_valid(&predicted, sample);
        let mut want: Vec<usize> = truth(sample)
            .panels
            .keys()
            .filter_map(|name| pattern::classes::class_slot(sample, name))
            .collect();
        want.sort_unstable();
        let mut got = slots(&predicted);
        got.sort_unstable();
        assert_eq!(got, want, "{sample}");
        let errors = panel_errors(sample, &predicted);
        let mean = errors.iter().map(|e| e.1).sum::<f64>() / errors.len() as f64;
        assert!(
            mean < 6.0,
            "{sample}: mean Panel L2 {mean:.2} cm: {errors:?}"
        );
    }
}

#[test]
fn every_sample_is_predicted_with_its_seams_trued_to_a_millimetre_and_its_sides_mirrored() {
    let predictor = predictor();
    let mut samples: Vec<String> = std::fs::read_dir(public().join("samples"))
        .unwrap()
        .filter_map(|e| {
            let name = e.unwrap().file_name().into_string().unwrap();
            name.strip_suffix(".glb").map(str::to_string)
        })
        .collect();
    samples.sort();
    assert!(samples.len() >= 19, "{samples:?}");
    for sample in &samples {
        let predicted = predict_sample(&predictor, sample, SAMPLING_SEED);
        let report = &predicted.truing;
        assert!(
            report.not_applied.is_none(),
            "{sample}: {}",
            report.describe()
        );
        assert_valid(&predicted, sample);
        let left: Vec<_> = pattern::stitch_mismatches(&predicted.pattern, TRUE_WITHIN_CM)
            .into_iter()
            .filter(|m| !m.is_gathered())
            .collect();
        assert!(left.is_empty(), "{sample}: {left:?}; {}", report.describe());
        for (l, r) in &report.mirrored {
            let lengths = |name: &str| {
                let panel = &predicted.pattern.panels[name];
                let mut all: Vec<f64> = (0..panel.edges.len())
                    .map(|k| panel.edge_length(k))
                    .collect();
                all.sort_by(f64::total_cmp);
                (all, panel.area())
            };
            let ((a, area_a), (b, area_b)) = (lengths(l), lengths(r));
            assert!((area_a - area_b).abs() < 1e-6 * area_a, "{sample} {l}/{r}");
            assert!(
                a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6),
                "{sample} {l}/{r}"
            );
        }
        if sample == "tee" || sample == "dress" {
            // The network alone leaves these centimetres apart (2.4 and 5.9 cm when measured).
            assert!(
                report.worst_before_cm > 1.0,
                "{sample}: {}",
                report.describe()
            );
            assert!(
                report.mirrored.len() >= 2,
                "{sample}: {}",
                report.describe()
            );
        }
    }
}

/// The sample predicted as the page predicts an opened scan (no instruction, the views' vote),
/// with its encoding for later edits and the instruction of the slots it found.
fn predicted_as_page_does(
    predictor: &PatternPredictor,
    sample: &str,
) -> (EncodedScan, PredictedPattern, Instruction) {
    let (scan, first) =
        block_on(predictor.predict_cloud(&cloud_of(sample, SAMPLING_SEED), no_pause)).unwrap();
    let instruction = Instruction::from_active(&first.active_slots());
    (scan, first, instruction)
}

/// The sample's pattern before and after `prompt`, as the page and `tailor predict --prompt`
/// make them: predicted without instruction, then decoded under the edited instruction.
fn before_and_after(
    predictor: &PatternPredictor,
    sample: &str,
    prompt: &str,
) -> (PredictedPattern, PredictedPattern) {
    let (scan, first, plain) = predicted_as_page_does(predictor, sample);
    let understood = interpret(prompt);
    assert!(understood.unknown.is_empty(), "{prompt}: {understood:?}");
    assert!(!understood.reshapes.is_empty(), "{prompt}: {understood:?}");
    let instruction = understood.apply(&plain);
    let edited = block_on(predictor.predict_instruction(&scan, &instruction, no_pause)).unwrap();
    assert_valid(&edited, prompt);
    let apart: Vec<_> = pattern::stitch_mismatches(&edited.pattern, TRUE_WITHIN_CM)
        .into_iter()
        .filter(|m| !m.is_gathered())
        .collect();
    assert!(apart.is_empty(), "{prompt}: seams trued: {apart:?}");
    assert!(
        edited.reshaped.iter().all(|r| !r.contains("not done")),
        "{prompt}: {:?}",
        edited.reshaped
    );
    (first, edited)
}

/// The panels of `predicted` in `slots`.
fn panels_in(
    predicted: &PredictedPattern,
    slots: std::ops::RangeInclusive<usize>,
) -> Vec<&pattern::Panel> {
    predicted
        .panel_slots
        .iter()
        .filter(|(_, s)| slots.contains(s))
        .map(|(name, _)| &predicted.pattern.panels[name])
        .collect()
}

/// The heights of a panel's lowest and highest corner in the garment's frame (cm).
fn vertical_span(panel: &pattern::Panel) -> (f64, f64) {
    panel
        .vertices
        .iter()
        .map(|v| panel.point_3d(*v)[1])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        })
}

/// Each sleeve panel's length, from its armhole to its cuff (cm).
fn sleeve_lengths(predicted: &PredictedPattern) -> Vec<f64> {
    predicted
        .panel_slots
        .iter()
        .filter(|(_, slot)| (3..=6).contains(slot))
        .map(|(name, _)| {
            let sleeves = design::ReshapedPart::Sleeves;
            predict::panel_length(&predicted.pattern, &predicted.panel_slots, name, sleeves)
                .expect("a sleeve has a length")
        })
        .collect()
}

#[test]
fn sleeves_10_cm_longer_are_10_cm_longer_and_a_skirt_15_cm_shorter_is_15_cm_shorter() {
    let predictor = predictor();
    let (tee, longer) = before_and_after(&predictor, "tee", "sleeves 10 cm longer");
    let change = |measure: fn(&PredictedPattern) -> Vec<f64>| -> Vec<f64> {
        let (a, b) = (measure(&tee), measure(&longer));
        a.iter().zip(&b).map(|(a, b)| b - a).collect()
    };
    let gained = change(sleeve_lengths);
    assert_eq!(gained.len(), 4);
    assert!(gained.iter().all(|g| (g - 10.0).abs() <= 1.0), "{gained:?}");
    // The tee's sleeves are wider round the arm than they are long: the cuff keeps its round
    // (taken along the longest side, as before stop 31, they widened by 9.6 cm).
    let sleeves = design::ReshapedPart::Sleeves;
    let widened = hem_round(&longer, sleeves) - hem_round(&tee, sleeves);
    assert!(widened.abs() <= 0.5, "the cuff {widened:+.2} cm round");
    let (dress, shorter) = before_and_after(&predictor, "dress", "skirt 15 cm shorter");
    let lost: Vec<f64> = panels_in(&dress, 9..=16)
        .iter()
        .zip(panels_in(&shorter, 9..=16))
        .map(|(a, b)| {
            let ((a0, a1), (b0, b1)) = (vertical_span(a), vertical_span(b));
            (a1 - a0) - (b1 - b0)
        })
        .collect();
    assert_eq!(lost.len(), 2);
    assert!(lost.iter().all(|l| (l - 15.0).abs() <= 1.0), "{lost:?}");
}

#[test]
fn a_knee_length_skirt_ends_at_the_body_s_knee_and_wider_legs_widen_their_hems() {
    let predictor = predictor();
    let (dress, knee) = before_and_after(&predictor, "dress", "make the skirt knee-length");
    for (before, after) in panels_in(&dress, 9..=16)
        .iter()
        .zip(panels_in(&knee, 9..=16))
    {
        let (hem, _) = vertical_span(after);
        // The samples were draped on the templates' body: its knee is where the landmark says.
        assert!(
            (hem - pattern::body_landmarks::KNEE_Y).abs() <= 5.0,
            "hem at {hem:.1}, the knee at {:.1}",
            pattern::body_landmarks::KNEE_Y
        );
        assert!(
            vertical_span(before).0 < hem,
            "the dress's skirt ends below the knee"
        );
    }
    let (pants, wider) = before_and_after(&predictor, "pants_straight_sides", "wider legs");
    let down = |p: &pattern::Panel| pattern::reshape::panel_direction(p, [0.0, -1.0, 0.0]).unwrap();
    let widened: Vec<f64> = panels_in(&pants, 19..=22)
        .iter()
        .zip(panels_in(&wider, 19..=22))
        .map(|(a, b)| {
            pattern::reshape::hem_width(b, down(b)) / pattern::reshape::hem_width(a, down(a))
        })
        .collect();
    assert_eq!(widened.len(), 4);
    assert!(widened.iter().all(|w| *w >= 1.15), "{widened:?}");
}

#[test]
fn a_hood_the_tee_s_scan_does_not_show_takes_its_slot_s_typical_outline_and_size_and_its_left_front_the_right_one_reflected()
 {
    let predictor = predictor();
    let (scan, first, plain) = predicted_as_page_does(&predictor, "tee");
    let hoods = 7..=8;
    assert!(
        panels_in(&first, hoods.clone()).is_empty(),
        "the tee has no hood"
    );
    let instruction = interpret("make it a hoodie").apply(&plain);
    let hoodie = block_on(predictor.predict_instruction(&scan, &instruction, no_pause)).unwrap();
    assert_valid(&hoodie, "make it a hoodie");
    // The network's own guess at the hood, decoded under the same prompt.
    let guessed = block_on(predictor.predict(&scan, &instruction_prompt(&instruction))).unwrap();
    let typical = predict::TypicalOutlines::bundled();
    for slot in hoods {
        let hood = typical
            .nearest(slot, &hoodie.active_slots())
            .expect("a typical hood");
        let panel = |p: &PredictedPattern| panels_in(p, slot..=slot)[0].clone();
        let likeness =
            |p: &PredictedPattern| pattern::sketch_fit::silhouette_iou(&panel(p), &hood.outline);
        let (now, guess) = (likeness(&hoodie), likeness(&guessed));
        assert!(
            now >= 0.85,
            "slot {slot}: IoU {now:.2} with its typical outline"
        );
        assert!(
            now > guess,
            "slot {slot}: {now:.2}, the network's guess {guess:.2}"
        );
        // At its typical size, give or take what truing the seams moved.
        let size = panel(&hoodie).bounding_box().size();
        let off = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(
            off(size.width, hood.size_cm.width) < 0.15
                && off(size.height, hood.size_cm.height) < 0.15,
            "slot {slot}: {size:?} against {:?}",
            hood.size_cm
        );
    }
    // The left front, which the scan does not show either, is the right front reflected (not
    // a typical jacket's, 80 cm long on the tee's 56): the same size and area, give or take
    // what truing moved.
    let front = |slot: usize| panels_in(&hoodie, slot..=slot)[0].clone();
    let (right, left) = (front(0), front(1));
    let (a, b) = (right.area(), left.area());
    assert!((a / b - 1.0).abs() < 0.02, "{a:.0} against {b:.0} cm²");
    let (r, l) = (right.bounding_box().size(), left.bounding_box().size());
    assert!(
        (r.width / l.width - 1.0).abs() < 0.02 && (r.height / l.height - 1.0).abs() < 0.02,
        "{r:?} against {l:?}"
    );
    // Exactly the panels whose slots the tee's own prediction lacks (the hood, the hoodie's
    // open front).
    let (had, now) = (first.active_slots(), hoodie.active_slots());
    let unshown = (0..now.len()).filter(|&s| now[s] && !had[s]).count();
    assert_eq!(hoodie.typical.len(), unshown, "{:?}", hoodie.typical);
}

#[test]
fn a_jacket_made_a_t_shirt_gets_a_whole_front_sewn_to_both_sides_of_the_back_and_both_sleeves() {
    let predictor = predictor();
    let (scan, first, plain) = predicted_as_page_does(&predictor, "jacket");
    assert!(
        !panels_in(&first, 1..=1).is_empty(),
        "the jacket's open front"
    );
    let half_width = panels_in(&first, 0..=0)[0].bounding_box().width();
    let instruction = interpret("make it a t-shirt").apply(&plain);
    let tee = block_on(predictor.predict_instruction(&scan, &instruction, no_pause)).unwrap();
    assert_valid(&tee, "make it a t-shirt");
    assert!(panels_in(&tee, 1..=1).is_empty(), "no left front");
    // The front as wide as the back (the network's own front was a half, 25 cm beside a 45 cm
    // back) and twice the jacket's right front, give or take 15%.
    let width = |slot: usize| panels_in(&tee, slot..=slot)[0].bounding_box().width();
    let (front, back) = (width(0), width(2));
    assert!(
        (front / back - 1.0).abs() < 0.15,
        "front {front:.1} cm, back {back:.1} cm"
    );
    assert!(
        (front / (2.0 * half_width) - 1.0).abs() < 0.15,
        "front {front:.1} cm, the jacket's half {half_width:.1} cm"
    );
    // Sewn at both shoulders, both sides and both armholes, the seams trued.
    let sewn_to_front: Vec<&str> = tee
        .pattern
        .stitches
        .iter()
        .filter(|s| s.sides.iter().any(|side| side.panel == "top_front"))
        .flat_map(|s| s.sides.iter().map(|side| side.panel.as_str()))
        .filter(|p| *p != "top_front")
        .collect();
    let count = |panel: &str| sewn_to_front.iter().filter(|p| **p == panel).count();
    assert_eq!(count("top_back"), 4, "{sewn_to_front:?}");
    assert_eq!(
        count("sleeve_lf") + count("sleeve_rf"),
        2,
        "{sewn_to_front:?}"
    );
    assert!(
        tee.truing.worst_after_cm <= TRUE_WITHIN_CM,
        "{:?}",
        tee.truing
    );
    assert!(
        tee.typical
            .iter()
            .any(|l| l.starts_with("top_front: closed")),
        "{:?}",
        tee.typical
    );
}

/// How long (cm) the hem of `part` of `predicted` is round one opening.
fn hem_round(predicted: &PredictedPattern, part: design::ReshapedPart) -> f64 {
    predict::hem_round(&predicted.pattern, &predicted.panel_slots, part).expect("a hem")
}

#[test]
fn a_hem_said_20_cm_wider_is_20_cm_wider_round_the_body_and_legs_4_cm_wider_round_each_leg() {
    let predictor = predictor();
    // Each prompt on its sample, the part and what its hem must gain round one opening (cm).
    let widened = |sample: &str, prompt: &str, part: design::ReshapedPart, want: f64| {
        let (before, after) = before_and_after(&predictor, sample, prompt);
        let gained = hem_round(&after, part) - hem_round(&before, part);
        assert!(
            (gained - want).abs() <= 1.0,
            "{prompt}: the hem gained {gained:.1} cm round"
        );
        (before, after)
    };
    widened(
        "dress",
        "skirt hem 20 cm wider",
        design::ReshapedPart::Skirt,
        20.0,
    );
    let (pants, wider) = widened(
        "pants_straight_sides",
        "legs 4 cm wider",
        design::ReshapedPart::Legs,
        4.0,
    );
    // Two legs: the four leg panels' hems together gained twice as much.
    let down = |p: &pattern::Panel| pattern::reshape::panel_direction(p, [0.0, -1.0, 0.0]).unwrap();
    let hems = |p: &PredictedPattern| -> f64 {
        panels_in(p, 19..=22)
            .iter()
            .map(|q| pattern::reshape::hem_length(q, down(q)))
            .sum()
    };
    let all = hems(&wider) - hems(&pants);
    assert!(
        (all - 8.0).abs() <= 2.0,
        "the legs' hems gained {all:.1} cm in all"
    );
}

#[test]
fn an_edit_back_to_a_decoded_prompt_recalls_the_decoder_output_and_gives_the_same_pattern() {
    let predictor = predictor();
    let (scan, _, plain) = predicted_as_page_does(&predictor, "tee");
    // A reshape hands the decoder the same prompt as the plain instruction.
    let longer = interpret("sleeves 10 cm longer").apply(&plain);
    let memo = DecodeMemo::new();
    let stages = std::cell::RefCell::new(Vec::new());
    let record = async |stage: Stage| stages.borrow_mut().push(stage);
    let decoded =
        block_on(predictor.predict_instruction_remembered(&scan, &plain, &memo, record)).unwrap();
    let recalled =
        block_on(predictor.predict_instruction_remembered(&scan, &longer, &memo, record)).unwrap();
    assert_eq!(
        stages.take(),
        [
            Stage::Decoded,
            Stage::Assembled,
            Stage::Recalled,
            Stage::Assembled
        ]
    );
    assert_eq!(memo.len(), 1);
    assert_eq!(
        decoded.pattern,
        block_on(predictor.predict_instruction(&scan, &plain, no_pause))
            .unwrap()
            .pattern
    );
    let fresh = block_on(predictor.predict_instruction(&scan, &longer, no_pause)).unwrap();
    assert_eq!(recalled.pattern, fresh.pattern);
    assert_eq!(recalled.reshaped, fresh.reshaped);
    let gained: Vec<f64> = sleeve_lengths(&recalled)
        .iter()
        .zip(sleeve_lengths(&decoded))
        .map(|(after, before)| after - before)
        .collect();
    assert!(gained.iter().all(|g| (g - 10.0).abs() < 1.0), "{gained:?}");
}
