//! Synthetic training examples for tests and benchmarks: each garment is a few boxes of points,
//! one per present slot at a slot-specific place, with rectangular panels whose size, placement
//! and stitches follow from the slot, so a network can learn them from a handful of examples.

use crate::batch::{ExampleOutline, TrainingExample};
use model::SLOT_COUNT;
use model::network::PersonalTailorConfig;
use model::sketch_encoder::STROKE_STEP;

/// Stroke steps of each synthetic sketch.
pub const SKETCH_STEPS: usize = 8;

/// The slots of the synthetic garment types (a top, a skirt, trousers and a dress).
const GARMENTS: [&[usize]; 4] = [
    &[0, 2, 3, 4, 5, 6],
    &[9, 10],
    &[19, 20, 21, 22],
    &[0, 2, 9, 10],
];

/// A small deterministic generator (SplitMix64).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }

    fn signed(&mut self) -> f32 {
        2.0 * self.next() - 1.0
    }
}

/// Where a slot's panel sits in the unit frame.
fn anchor(slot: usize) -> [f32; 3] {
    let angle = slot as f32 * std::f32::consts::TAU / SLOT_COUNT as f32;
    [
        0.6 * angle.cos(),
        0.8 * (slot as f32 / SLOT_COUNT as f32) - 0.4,
        0.6 * angle.sin(),
    ]
}

/// The width and height of a slot's rectangular panel, as fractions of the mask frame.
fn panel_size(slot: usize) -> (f32, f32) {
    (
        0.3 + 0.05 * (slot % 7) as f32,
        0.3 + 0.05 * (slot % 5) as f32,
    )
}

/// `count` examples for a network of `config`, reproducible from `seed`.
pub fn synthetic_examples(
    config: &PersonalTailorConfig,
    count: usize,
    seed: u64,
) -> Vec<TrainingExample> {
    let mut random = Random(seed);
    (0..count)
        .map(|index| synthetic_example(config, GARMENTS[index % GARMENTS.len()], &mut random))
        .collect()
}

fn synthetic_example(
    config: &PersonalTailorConfig,
    slots: &[usize],
    random: &mut Random,
) -> TrainingExample {
    let presence: Vec<bool> = (0..SLOT_COUNT).map(|s| slots.contains(&s)).collect();
    let use_sketch: Vec<bool> = (0..SLOT_COUNT).map(|_| random.next() < 0.3).collect();
    let shift = [0; 3].map(|_| 0.05 * random.signed());
    let points = (0..config.points)
        .flat_map(|i| {
            let centre = anchor(slots[i % slots.len()]);
            [0, 1, 2].map(|axis| centre[axis] + shift[axis] + 0.15 * random.signed())
        })
        .collect();
    let mut masks = Vec::new();
    let mut rotations = vec![0.0; SLOT_COUNT * 4];
    let mut translations = vec![0.0; SLOT_COUNT * 3];
    let mut sketches = vec![0.0; SLOT_COUNT * SKETCH_STEPS * STROKE_STEP];
    for &slot in slots {
        let (width, height) = panel_size(slot);
        let mask = rectangle_mask(width, height, config.mask_size, config.mask_channels);
        masks.extend(mask);
        let angle = slot as f32 * std::f32::consts::TAU / SLOT_COUNT as f32;
        rotations[slot * 4..slot * 4 + 4].copy_from_slice(&[
            0.0,
            (angle / 2.0).sin(),
            0.0,
            (angle / 2.0).cos(),
        ]);
        let centre = anchor(slot);
        for axis in 0..3 {
            translations[slot * 3 + axis] = centre[axis] + shift[axis];
        }
        let corners = [(width, 0.0), (0.0, height), (-width, 0.0), (0.0, -height)];
        for step in 0..SKETCH_STEPS {
            let (dx, dy) = corners[step % 4];
            let at = (slot * SKETCH_STEPS + step) * STROKE_STEP;
            sketches[at] = dx / 2.0 + 0.02 * random.signed();
            sketches[at + 1] = dy / 2.0 + 0.02 * random.signed();
            sketches[at + 2] = if step + 1 == SKETCH_STEPS { 1.0 } else { 0.0 };
        }
    }
    TrainingExample {
        points,
        presence: presence.clone(),
        active: presence,
        use_sketch,
        sketches: Some(sketches),
        masks,
        rotations,
        translations,
        outline: Some(rectangle_outlines(slots, config.max_edges)),
    }
}

/// A centred `width × height` rectangle (fractions of the frame) as the pattern crate's mask
/// channels: the fill, then (when there are two channels) unit Gaussian blobs of one pixel's
/// standard deviation at the corners.
fn rectangle_mask(width: f32, height: f32, side: usize, channels: usize) -> Vec<f32> {
    let mut mask = vec![0.0; channels * side * side];
    let corners = [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)].map(|(sx, sy)| {
        (
            (0.5 + sx * width / 2.0) * side as f32,
            (0.5 + sy * height / 2.0) * side as f32,
        )
    });
    for row in 0..side {
        for column in 0..side {
            let (x, y) = (column as f32 + 0.5, row as f32 + 0.5);
            let inside = (x / side as f32 - 0.5).abs() < width / 2.0
                && (y / side as f32 - 0.5).abs() < height / 2.0;
            mask[row * side + column] = if inside { 1.0 } else { 0.0 };
            if channels > 1 {
                let blob = corners
                    .iter()
                    .map(|(cx, cy)| (-((x - cx).powi(2) + (y - cy).powi(2)) / 2.0).exp())
                    .fold(0.0f32, f32::max);
                mask[(side + row) * side + column] = blob;
            }
        }
    }
    mask
}

/// Four-edge rectangles for the given slots, each stitched by its second edge to the fourth
/// edge of the next slot.
fn rectangle_outlines(slots: &[usize], max_edges: usize) -> ExampleOutline {
    let mut edges = vec![0.0; SLOT_COUNT * max_edges * 4];
    let mut edge_mask = vec![false; SLOT_COUNT * max_edges];
    let sides = 4.min(max_edges);
    for &slot in slots {
        let (width, height) = panel_size(slot);
        let vectors = [(width, 0.0), (0.0, height), (-width, 0.0), (0.0, -height)];
        for (edge, (dx, dy)) in vectors.iter().take(sides).enumerate() {
            let at = (slot * max_edges + edge) * 4;
            edges[at] = *dx;
            edges[at + 1] = *dy;
            edge_mask[slot * max_edges + edge] = true;
        }
    }
    let stitches = if sides == 4 {
        slots
            .windows(2)
            .map(|pair| (pair[0] * max_edges + 1, pair[1] * max_edges + 3))
            .collect()
    } else {
        Vec::new()
    };
    ExampleOutline {
        edges,
        edge_mask,
        stitches,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples_are_reproducible_and_consistent() {
        let config = PersonalTailorConfig::tiny();
        let first = synthetic_examples(&config, 2, 3);
        assert_eq!(first, synthetic_examples(&config, 2, 3));
        let example = &first[0];
        assert_eq!(example.points.len(), config.points * 3);
        assert_eq!(
            example.presence.iter().filter(|p| **p).count(),
            GARMENTS[0].len()
        );
        let masked: f32 = example.masks.iter().sum();
        assert!(masked > 0.0);
        let outline = example.outline.as_ref().unwrap();
        assert_eq!(outline.stitches.len(), GARMENTS[0].len() - 1);
    }
}
