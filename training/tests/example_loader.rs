//! The dataset loader on two real items, with the run's manifest and splits, written by
//! `tailor datagen --per-type 1 --seed 7 --types tee skirt_2_panels` (scan.bin left out to
//! keep the fixture small).

use std::path::{Path, PathBuf};

use burn::tensor::Device;
use model::SLOT_COUNT;
use model::network::PersonalTailorConfig;
use model::unit_frame::{FRAME_SCALE_CM, Normalization};
use training::batch::Batch;
use training::example_loader::{
    LoadError, flat_positions, load_example, load_point_origins, load_split, read_points,
    resample_points, split_items,
};
use training::transplant::{PART_GROUPS, take_off};

fn item(garment: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/dataset")
        .join(garment)
        .join("00000")
}

fn present(presence: &[bool]) -> Vec<usize> {
    (0..SLOT_COUNT).filter(|&s| presence[s]).collect()
}

#[test]
fn a_tee_loads_with_the_configured_shapes() {
    let config = PersonalTailorConfig::tiny();
    let example = load_example(&item("tee"), &config).expect("the fixture loads");
    assert_eq!(example.points.len(), config.points * 3);
    let radius = example
        .points
        .chunks_exact(3)
        .map(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
        .fold(0.0f32, f32::max);
    let points = read_points(&item("tee")).unwrap();
    let cloud = resample_points(&flat_positions(&points), config.points);
    let centre = Normalization::fit(&cloud).centre;
    let radius_cm = cloud
        .chunks_exact(3)
        .map(|p| {
            (0..3)
                .map(|a| (p[a] - centre[a]).powi(2))
                .sum::<f32>()
                .sqrt()
        })
        .fold(0.0f32, f32::max);
    assert!(radius_cm > 30.0, "a tee spans more than {radius_cm} cm");
    assert!(
        (radius - radius_cm / FRAME_SCALE_CM).abs() < 1e-5,
        "{radius}"
    );
    // meta.json: panels back, front, lbsleeve, lfsleeve, rbsleeve, rfsleeve; slots 2 0 4 3 6 5.
    assert_eq!(present(&example.presence), vec![0, 2, 3, 4, 5, 6]);
    assert_eq!(example.active, example.presence);
    assert!(example.sketches.is_none());
    let side = config.mask_size;
    assert_eq!(example.masks.len(), 6 * config.mask_channels * side * side);
    assert!(example.masks.iter().all(|v| (0.0..=1.0).contains(v)));
    for panel in example
        .masks
        .chunks_exact(config.mask_channels * side * side)
    {
        let fill: f32 = panel[..side * side].iter().sum();
        assert!(fill > 1.0, "every present panel has some fill");
        let peak = panel[side * side..].iter().fold(0.0f32, |a, &b| a.max(b));
        assert!(peak > 0.9, "corner peaks survive max-pooling: {peak}");
    }
    for slot in 0..SLOT_COUNT {
        let q = &example.rotations[slot * 4..slot * 4 + 4];
        let norm: f32 = q.iter().map(|v| v * v).sum();
        assert!((norm - 1.0).abs() < 1e-5);
        let t = &example.translations[slot * 3..slot * 3 + 3];
        assert!(t.iter().all(|v| v.abs() < 1.5), "slot {slot}: {t:?}");
    }
    // The back (slot 2) has rotation (180, 0, 180): a half turn about y; it sits behind the
    // front (slot 0) along z.
    let back = &example.rotations[8..12];
    assert!((back[1].abs() - 1.0).abs() < 1e-5, "{back:?}");
    assert!(example.translations[2 * 3 + 2] < example.translations[2]);
    // Left sleeves (x > 0 in the templates) sit on the other side from the right ones.
    assert!(example.translations[4 * 3] > 0.0 && example.translations[6 * 3] < 0.0);
    assert_eq!(
        example,
        load_example(&item("tee"), &config).unwrap(),
        "loading is deterministic"
    );
}

#[test]
fn full_size_masks_and_a_batch_of_two_items() {
    let config = PersonalTailorConfig::tiny();
    let full = PersonalTailorConfig::new().with_points(300);
    let skirt = load_example(&item("skirt_2_panels"), &full).expect("the fixture loads");
    assert_eq!(present(&skirt.presence), vec![9, 10]);
    assert_eq!(skirt.masks.len(), 2 * 2 * 128 * 128);
    let examples = [
        load_example(&item("tee"), &config).unwrap(),
        load_example(&item("skirt_2_panels"), &config).unwrap(),
    ];
    let batch = Batch::from_examples(&examples, &config, &Device::flex());
    assert_eq!(batch.points.dims(), [2, config.points, 3]);
    let masks = batch.masks.expect("both items have panels");
    assert_eq!(masks.masks.dims(), [8, 2, 16, 16]);
    let outlines = batch.outlines.expect("loaded items have outlines");
    assert_eq!(outlines.edges.dims(), [2, SLOT_COUNT, config.max_edges, 4]);
}

#[test]
fn outlines_and_stitches_come_from_the_pattern() {
    let config = PersonalTailorConfig::tiny().with_max_edges(14);
    let example = load_example(&item("tee"), &config).unwrap();
    let outline = example.outline.as_ref().expect("the tee has outlines");
    let e = config.max_edges;
    let count = |slot: usize| {
        outline.edge_mask[slot * e..(slot + 1) * e]
            .iter()
            .filter(|m| **m)
            .count()
    };
    // back 8, front 9, sleeves 4 edges each; no other slot has any.
    assert_eq!(
        [count(2), count(0), count(3), count(4), count(5), count(6)],
        [8, 9, 4, 4, 4, 4]
    );
    assert_eq!(outline.edge_mask.iter().filter(|m| **m).count(), 33);
    // Every loop closes: its edge vectors sum to zero.
    for slot in [0, 2, 3, 4, 5, 6] {
        let mut sum = [0.0f32; 2];
        for edge in 0..count(slot) {
            let at = (slot * e + edge) * 4;
            sum[0] += outline.edges[at];
            sum[1] += outline.edges[at + 1];
        }
        assert!(
            sum[0].abs() < 1e-4 && sum[1].abs() < 1e-4,
            "slot {slot}: {sum:?}"
        );
    }
    // All 12 stitches of the tee join edges of present slots, each edge at most once.
    assert_eq!(outline.stitches.len(), 12);
    let mut ends: Vec<usize> = outline.stitches.iter().flat_map(|&(a, b)| [a, b]).collect();
    assert!(ends.iter().all(|&i| outline.edge_mask[i]));
    ends.sort_unstable();
    ends.dedup();
    assert_eq!(ends.len(), 24);
    // With fewer edges per loop, the cut edges and their stitches are left out.
    let short = load_example(&item("tee"), &PersonalTailorConfig::tiny()).unwrap();
    let short = short.outline.unwrap();
    assert!(short.stitches.len() < 12);
    assert!(
        short
            .stitches
            .iter()
            .all(|&(a, b)| short.edge_mask[a] && short.edge_mask[b])
    );
}

#[test]
fn a_missing_item_is_an_io_error() {
    let config = PersonalTailorConfig::tiny();
    let error = load_example(&item("nope"), &config).unwrap_err();
    assert!(matches!(error, LoadError::Io(..)), "{error}");
}

#[test]
fn translations_are_the_bounding_box_centres_in_3d() {
    // The pattern crate's `panel.point_3d(panel.bounding_box().center())` for these items.
    let expected = [
        ("tee", 2, [0.176_666_7, -17.869_425, -15.51]),
        ("tee", 0, [0.176_666_7, -17.855_075, 18.76]),
        ("tee", 4, [34.471_89, 5.307_611, -11.721_142]),
        ("tee", 5, [-35.405_22, 5.307_611, 12.133_333]),
        ("skirt_2_panels", 10, [-0.176_666_7, -35.459_26, -15.51]),
    ];
    let config = PersonalTailorConfig::tiny();
    for (garment, slot, centre) in expected {
        let example = load_example(&item(garment), &config).unwrap();
        let points = read_points(&item(garment)).unwrap();
        let cloud = resample_points(&flat_positions(&points), config.points);
        let normalization = Normalization::fit(&cloud);
        let t = &example.translations[slot * 3..slot * 3 + 3];
        let back = normalization.point_to_scan([t[0], t[1], t[2]]);
        for axis in 0..3 {
            assert!(
                (back[axis] - centre[axis]).abs() < 0.05,
                "{garment} slot {slot}: {back:?} vs {centre:?}"
            );
        }
    }
}

#[test]
fn splits_list_their_items() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/dataset");
    assert_eq!(split_items(&root, "valid").unwrap(), vec![item("tee")]);
    assert!(split_items(&root, "train").unwrap().is_empty());
    let seen = load_split(&root, "test_seen", &PersonalTailorConfig::tiny()).unwrap();
    assert_eq!(seen.len(), 1);
    assert_eq!(present(&seen[0].presence), vec![9, 10]);
    assert!(matches!(split_items(&root, "nope"), Err(LoadError::Io(..))));
}

#[test]
fn a_real_tee_without_its_sleeves_keeps_its_bodice_where_it_was() {
    let config = PersonalTailorConfig::tiny().with_max_edges(14);
    let tee = load_example(&item("tee"), &config).unwrap();
    let origins = load_point_origins(&item("tee"), &config).unwrap();
    assert_eq!(origins.slots.len(), config.points);
    let sleeves = &PART_GROUPS[0];
    let sleeve_points = origins
        .slots
        .iter()
        .filter(|&&s| sleeves.slots.contains(&(s as usize)))
        .count();
    assert!(
        sleeve_points > config.points / 10,
        "{sleeve_points} sleeve points"
    );
    let (bare, bare_origins) = take_off(&tee, &origins, sleeves);
    assert_eq!(present(&bare.presence), vec![0, 2]);
    assert_eq!(bare.points.len(), (config.points - sleeve_points) * 3);
    assert!(
        bare_origins.centre[1] < origins.centre[1],
        "the sleeves sit above the centroid"
    );
    for slot in [0, 2] {
        for axis in 0..3 {
            let before = tee.translations[slot * 3 + axis] * FRAME_SCALE_CM + origins.centre[axis];
            let after =
                bare.translations[slot * 3 + axis] * FRAME_SCALE_CM + bare_origins.centre[axis];
            assert!(
                (before - after).abs() < 1e-3,
                "slot {slot}: {before} vs {after}"
            );
        }
    }
    let outline = bare.outline.as_ref().unwrap();
    let per_slot = outline.edge_mask.len() / SLOT_COUNT;
    let tee_stitches = tee.outline.as_ref().unwrap().stitches.len();
    assert!(outline.stitches.len() < tee_stitches);
    assert!(!outline.stitches.is_empty(), "the side seams stay");
    assert!(
        outline
            .stitches
            .iter()
            .all(|&(a, b)| [a, b].iter().all(|e| [0, 2].contains(&(e / per_slot))))
    );
}
