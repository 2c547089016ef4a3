//! How training examples are prompted: some ask for every slot and leave the network to decide
//! which panels the scan has ("auto"), the others ask for the garment's own panels minus a few
//! dropped at random, so that the network learns to obey the instruction mask (a dropped panel
//! leaves the target, with its mask, outline and stitches). Prompts are text, sketches of the
//! target outlines, or a mix.

use burn::config::Config;

use crate::batch::{ExampleOutline, TrainingExample};
use model::SLOT_COUNT;
use model::sketch_encoder::STROKE_STEP;
use model::sketch_strokes::{
    SKETCH_STEPS, jitter_polyline, outline_polyline, strokes_from_polyline,
};

/// The shares of each way of prompting.
#[derive(Config, Debug)]
pub struct PromptMixing {
    /// Share of examples that ask for every slot.
    #[config(default = 0.3)]
    pub auto_share: f32,
    /// Chance that each present slot is dropped from an instructed example's prompt.
    #[config(default = 0.15)]
    pub drop_rate: f32,
    /// Share of instructed examples whose prompts are all sketches.
    #[config(default = 0.3)]
    pub sketch_share: f32,
    /// Share of instructed examples whose prompts mix text and sketches slot by slot.
    #[config(default = 0.2)]
    pub mixed_share: f32,
}

/// The way one example is prompted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PromptStyle {
    /// Every slot asked for by text.
    Auto,
    /// The present slots by text.
    Text,
    /// The present slots by sketches of their outlines.
    Sketch,
    /// The present slots by text or sketch at random.
    Mixed,
}

impl PromptMixing {
    /// A prompt style drawn from the shares.
    pub fn style(&self, random: &mut impl FnMut() -> f32) -> PromptStyle {
        let draw = random();
        if draw < self.auto_share {
            return PromptStyle::Auto;
        }
        let rest = (draw - self.auto_share) / (1.0 - self.auto_share).max(1e-6);
        if rest < self.sketch_share {
            PromptStyle::Sketch
        } else if rest < self.sketch_share + self.mixed_share {
            PromptStyle::Mixed
        } else {
            PromptStyle::Text
        }
    }

    /// `example` prompted in a random way, with dropped slots removed from its targets.
    pub fn apply(
        &self,
        example: &TrainingExample,
        random: &mut impl FnMut() -> f32,
    ) -> TrainingExample {
        let style = self.style(random);
        if style == PromptStyle::Auto {
            return prompted(example, &example.presence, &[true; SLOT_COUNT], None);
        }
        let present: Vec<usize> = (0..SLOT_COUNT).filter(|&s| example.presence[s]).collect();
        let mut keep = example.presence.clone();
        for &slot in &present {
            if random() < self.drop_rate {
                keep[slot] = false;
            }
        }
        if !keep.iter().any(|&k| k)
            && let Some(&slot) = present.get((random() * present.len() as f32) as usize)
        {
            keep[slot] = true;
        }
        let flip = random() < 0.5;
        let use_sketch: Vec<bool> = (0..SLOT_COUNT)
            .map(|slot| {
                keep[slot]
                    && match style {
                        PromptStyle::Sketch => true,
                        PromptStyle::Mixed => (slot % 2 == 0) != flip,
                        _ => false,
                    }
            })
            .collect();
        let sketches = sketches_of(example, &use_sketch, random);
        let mut out = prompted(example, &keep, &keep, sketches);
        out.use_sketch = use_sketch;
        out
    }
}

/// Stroke sequences `S × T × 3` for the slots in `use_sketch`, drawn from the target outlines
/// (zero elsewhere); `None` when no slot uses one or the example has no outlines.
fn sketches_of(
    example: &TrainingExample,
    use_sketch: &[bool],
    random: &mut impl FnMut() -> f32,
) -> Option<Vec<f32>> {
    let outline = example.outline.as_ref()?;
    if !use_sketch.iter().any(|&u| u) {
        return None;
    }
    let edges_per_slot = outline.edge_mask.len() / SLOT_COUNT;
    let mut values = vec![0.0; SLOT_COUNT * SKETCH_STEPS * STROKE_STEP];
    for slot in (0..SLOT_COUNT).filter(|&s| use_sketch[s]) {
        let edges = &outline.edges[slot * edges_per_slot * 4..(slot + 1) * edges_per_slot * 4];
        let mask = &outline.edge_mask[slot * edges_per_slot..(slot + 1) * edges_per_slot];
        let drawn = jitter_polyline(&outline_polyline(edges, mask), random);
        if let Some(strokes) = strokes_from_polyline(&drawn) {
            let at = slot * SKETCH_STEPS * STROKE_STEP;
            values[at..at + SKETCH_STEPS * STROKE_STEP].copy_from_slice(strokes.as_flattened());
        }
    }
    Some(values)
}

/// `example` asking for the `active` slots, with only the `keep` slots' panels left in its
/// targets, all prompts text unless `sketches` are given.
fn prompted(
    example: &TrainingExample,
    keep: &[bool],
    active: &[bool],
    sketches: Option<Vec<f32>>,
) -> TrainingExample {
    let masks = (0..SLOT_COUNT)
        .filter(|&s| keep[s])
        .filter_map(|s| example.slot_mask(s))
        .flatten()
        .copied()
        .collect();
    let presence: Vec<bool> = (0..SLOT_COUNT)
        .map(|s| example.presence[s] && keep[s])
        .collect();
    let outline = example.outline.as_ref().map(|outline| {
        let edges_per_slot = outline.edge_mask.len() / SLOT_COUNT;
        let kept = |flat: usize| presence[flat / edges_per_slot];
        ExampleOutline {
            edges: outline.edges.clone(),
            edge_mask: outline
                .edge_mask
                .iter()
                .enumerate()
                .map(|(flat, &exists)| exists && kept(flat))
                .collect(),
            stitches: outline
                .stitches
                .iter()
                .copied()
                .filter(|&(a, b)| kept(a) && kept(b))
                .collect(),
        }
    });
    TrainingExample {
        points: example.points.clone(),
        presence,
        active: active.to_vec(),
        use_sketch: vec![false; SLOT_COUNT],
        sketches,
        masks,
        rotations: example.rotations.clone(),
        translations: example.translations.clone(),
        outline,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::synthetic_examples;
    use model::network::PersonalTailorConfig;

    fn counter(values: Vec<f32>) -> impl FnMut() -> f32 {
        let mut i = 0;
        move || {
            i += 1;
            values[(i - 1) % values.len()]
        }
    }

    #[test]
    fn auto_examples_ask_for_every_slot_and_keep_their_targets() {
        let config = PersonalTailorConfig::tiny();
        let example = &synthetic_examples(&config, 1, 3)[0];
        let mixed = PromptMixing::new().apply(example, &mut counter(vec![0.1]));
        assert!(mixed.active.iter().all(|&a| a));
        assert_eq!(mixed.presence, example.presence);
        assert_eq!(mixed.masks, example.masks);
    }

    #[test]
    fn dropped_slots_leave_the_prompt_and_the_targets() {
        let config = PersonalTailorConfig::tiny();
        let example = &synthetic_examples(&config, 1, 3)[0];
        let mixing = PromptMixing::new().with_drop_rate(0.5);
        // Style draw 0.95 (text), then drop draws alternate below and above the rate.
        let mixed = mixing.apply(example, &mut counter(vec![0.95, 0.2, 0.9]));
        let present = example.presence.iter().filter(|&&p| p).count();
        let kept = mixed.presence.iter().filter(|&&p| p).count();
        assert!(kept < present && kept > 0, "{kept} of {present}");
        assert_eq!(mixed.active, mixed.presence);
        assert_eq!(mixed.masks.len(), example.masks.len() / present * kept);
        let outline = mixed.outline.unwrap();
        let per_slot = outline.edge_mask.len() / SLOT_COUNT;
        for &(a, b) in &outline.stitches {
            assert!(mixed.presence[a / per_slot] && mixed.presence[b / per_slot]);
        }
        for (flat, &exists) in outline.edge_mask.iter().enumerate() {
            assert!(!exists || mixed.presence[flat / per_slot]);
        }
    }

    #[test]
    fn sketch_examples_draw_every_prompted_slot() {
        let config = PersonalTailorConfig::tiny();
        let example = &synthetic_examples(&config, 1, 3)[0];
        let mixing = PromptMixing::new().with_drop_rate(0.0);
        // 0.4 lands in the sketch share after the auto share.
        let mixed = mixing.apply(example, &mut counter(vec![0.4, 0.6, 0.3]));
        assert_eq!(mixed.use_sketch, mixed.presence);
        let sketches = mixed.sketches.expect("sketches");
        let per_slot = SKETCH_STEPS * STROKE_STEP;
        for slot in 0..SLOT_COUNT {
            let strokes = &sketches[slot * per_slot..(slot + 1) * per_slot];
            assert_eq!(
                strokes.iter().any(|v| *v != 0.0),
                mixed.use_sketch[slot],
                "slot {slot}"
            );
        }
    }
}
