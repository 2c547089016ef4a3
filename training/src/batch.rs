//! A training batch: CPU examples (what a data loader from the drape dataset produces) and
//! their upload into device tensors.

use burn::tensor::{Device, Int, Tensor, TensorData};

use model::SLOT_COUNT;
use model::network::PersonalTailorConfig;
use model::patch_tensors::PatchTensors;
use model::patches::PatchIndices;
use model::prompt_encoder::PromptBatch;
use model::sketch_encoder::STROKE_STEP;
use model::stitch_graph::PanelEdges;
use model::text_prompts::{TEXT_EMBEDDING_DIM, TextPromptTable};

/// One garment's training example on the CPU. Per-slot arrays are slot-major, `S` = 23.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainingExample {
    /// The cloud in the unit frame, `N × 3` values.
    pub points: Vec<f32>,
    /// Whether each slot's panel is in the target pattern, `S` values.
    pub presence: Vec<bool>,
    /// The instruction mask: whether each slot is prompted, `S` values.
    pub active: Vec<bool>,
    /// Whether each slot's prompt is its sketch (else its text), `S` values.
    pub use_sketch: Vec<bool>,
    /// Each slot's stroke sequence, `S × T × 3` values, when any slot uses a sketch.
    pub sketches: Option<Vec<f32>>,
    /// The target masks of the present slots, in slot order, `C × H × W` values in `[0, 1]`
    /// each (the pattern crate's channels).
    pub masks: Vec<f32>,
    /// The target rotations (unit quaternions `[x, y, z, w]`), `S × 4` values.
    pub rotations: Vec<f32>,
    /// The target translations in the unit frame, `S × 3` values.
    pub translations: Vec<f32>,
    /// The target outlines and stitches, when the dataset has them.
    pub outline: Option<ExampleOutline>,
}

impl TrainingExample {
    /// The target mask values of `slot`, when its panel is present.
    pub fn slot_mask(&self, slot: usize) -> Option<&[f32]> {
        if !self.presence.get(slot).copied().unwrap_or(false) {
            return None;
        }
        let present = self.presence.iter().filter(|&&p| p).count();
        let per_mask = self.masks.len() / present;
        let index = self.presence[..slot].iter().filter(|&&p| p).count();
        self.masks.get(index * per_mask..(index + 1) * per_mask)
    }
}

/// The target edge loops and stitches of one example.
#[derive(Clone, Debug, PartialEq)]
pub struct ExampleOutline {
    /// Edge vectors and curvatures, `S × E × 4` values (zero for padding).
    pub edges: Vec<f32>,
    /// Whether each edge exists, `S × E` values.
    pub edge_mask: Vec<bool>,
    /// The stitched edge pairs, as flat edge indices `slot × E + edge`.
    pub stitches: Vec<(usize, usize)>,
}

/// The target outlines of a batch.
#[derive(Clone, Debug)]
pub struct OutlineTargets {
    /// Edge vectors and curvatures `[B, S, E, 4]`.
    pub edges: Tensor<4>,
    /// 1 for an existing edge, `[B, S, E]`.
    pub edge_mask: Tensor<3>,
    /// 1 for a stitched edge pair (both orders), `[B, S·E, S·E]`.
    pub stitches: Tensor<3>,
}

/// The target masks of a batch's present panels.
#[derive(Clone, Debug)]
pub struct MaskTargets {
    /// The flat index `b × S + slot` of each present panel, `[P]`.
    pub rows: Tensor<1, Int>,
    /// Their masks `[P, C, H, W]`.
    pub masks: Tensor<4>,
}

/// A batch of examples as device tensors.
#[derive(Clone, Debug)]
pub struct Batch {
    /// The clouds in the unit frame, `[B, N, 3]`.
    pub points: Tensor<3>,
    /// Their patches.
    pub patches: PatchTensors,
    /// The prompts.
    pub prompts: PromptBatch,
    /// 1 where the slot's panel is in the target pattern, `[B, S]`.
    pub presence: Tensor<2>,
    /// The target masks of the present panels; `None` when no slot of the batch is present.
    pub masks: Option<MaskTargets>,
    /// The target rotations `[B, S, 4]`.
    pub rotations: Tensor<3>,
    /// The target translations `[B, S, 3]`.
    pub translations: Tensor<3>,
    /// The target outlines, when every example has them.
    pub outlines: Option<OutlineTargets>,
}

fn flags(values: &[bool]) -> impl Iterator<Item = f32> + '_ {
    values.iter().map(|&v| if v { 1.0 } else { 0.0 })
}

fn upload<const D: usize>(values: Vec<f32>, shape: [usize; D], device: &Device) -> Tensor<D> {
    Tensor::from_data(TensorData::new(values, shape), device)
}

impl Batch {
    /// Uploads `examples` for a network of `config`; patches are computed here on the CPU. Every
    /// example must have `config.points` points and `config.mask_size` masks.
    pub fn from_examples(
        examples: &[TrainingExample],
        config: &PersonalTailorConfig,
        device: &Device,
    ) -> Self {
        let b = examples.len();
        let s = SLOT_COUNT;
        let collect = |part: fn(&TrainingExample) -> Vec<f32>| -> Vec<f32> {
            examples.iter().flat_map(part).collect()
        };
        let patches: Vec<PatchIndices> = examples
            .iter()
            .map(|e| PatchIndices::compute(&e.points, config.patch_count, config.patch_size))
            .collect();
        let table = TextPromptTable::bundled();
        let text: Vec<f32> = (0..b)
            .flat_map(|_| (0..s).flat_map(|slot| table.embedding(slot).iter().copied()))
            .collect();
        let sketches = examples.iter().any(|e| e.sketches.is_some()).then(|| {
            let steps = examples
                .iter()
                .find_map(|e| e.sketches.as_ref())
                .map_or(0, |v| v.len() / (s * STROKE_STEP));
            let zeros = vec![0.0; s * steps * STROKE_STEP];
            let values = examples
                .iter()
                .flat_map(|e| e.sketches.clone().unwrap_or_else(|| zeros.clone()))
                .collect();
            upload(values, [b, s, steps, STROKE_STEP], device)
        });
        let prompts = PromptBatch {
            active: upload(collect(|e| flags(&e.active).collect()), [b, s], device),
            use_sketch: upload(collect(|e| flags(&e.use_sketch).collect()), [b, s], device),
            text: upload(text, [b, s, TEXT_EMBEDDING_DIM], device),
            sketches,
        };
        let side = config.mask_size;
        Self {
            points: upload(collect(|e| e.points.clone()), [b, config.points, 3], device),
            patches: PatchTensors::new(&patches, config.points, device),
            prompts,
            presence: upload(collect(|e| flags(&e.presence).collect()), [b, s], device),
            masks: mask_targets(examples, config.mask_channels, side, device),
            rotations: upload(collect(|e| e.rotations.clone()), [b, s, 4], device),
            translations: upload(collect(|e| e.translations.clone()), [b, s, 3], device),
            outlines: outline_targets(examples, config.max_edges, device),
        }
    }

    /// The target panels' edges and placements, the stitch graph's input during training.
    pub fn target_edges(&self) -> Option<PanelEdges> {
        self.outlines.as_ref().map(|outlines| PanelEdges {
            edges: outlines.edges.clone(),
            edge_mask: outlines.edge_mask.clone(),
            rotation: self.rotations.clone(),
            translation: self.translations.clone(),
        })
    }
}

fn mask_targets(
    examples: &[TrainingExample],
    channels: usize,
    side: usize,
    device: &Device,
) -> Option<MaskTargets> {
    let rows: Vec<i64> = examples
        .iter()
        .enumerate()
        .flat_map(|(item, e)| {
            (0..SLOT_COUNT)
                .filter(|&slot| e.presence[slot])
                .map(move |slot| (item * SLOT_COUNT + slot) as i64)
        })
        .collect();
    let count = rows.len();
    (count > 0).then(|| MaskTargets {
        rows: Tensor::from_data(TensorData::new(rows, [count]), device),
        masks: upload(
            examples
                .iter()
                .flat_map(|e| e.masks.iter().copied())
                .collect(),
            [count, channels, side, side],
            device,
        ),
    })
}

fn outline_targets(
    examples: &[TrainingExample],
    max_edges: usize,
    device: &Device,
) -> Option<OutlineTargets> {
    let outlines: Option<Vec<&ExampleOutline>> =
        examples.iter().map(|e| e.outline.as_ref()).collect();
    let outlines = outlines?;
    let (b, s, e) = (examples.len(), SLOT_COUNT, max_edges);
    let nodes = s * e;
    let mut stitches = vec![0.0; b * nodes * nodes];
    for (item, outline) in outlines.iter().enumerate() {
        for &(i, j) in &outline.stitches {
            stitches[item * nodes * nodes + i * nodes + j] = 1.0;
            stitches[item * nodes * nodes + j * nodes + i] = 1.0;
        }
    }
    Some(OutlineTargets {
        edges: upload(
            outlines
                .iter()
                .flat_map(|o| o.edges.iter().copied())
                .collect(),
            [b, s, e, 4],
            device,
        ),
        edge_mask: upload(
            outlines.iter().flat_map(|o| flags(&o.edge_mask)).collect(),
            [b, s, e],
            device,
        ),
        stitches: upload(stitches, [b, nodes, nodes], device),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::synthetic_examples;

    #[test]
    fn batch_tensors_have_the_documented_shapes() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let examples = synthetic_examples(&config, 3, 7);
        let batch = Batch::from_examples(&examples, &config, &device);
        assert_eq!(batch.points.dims(), [3, 256, 3]);
        assert_eq!(
            batch.prompts.text.dims(),
            [3, SLOT_COUNT, TEXT_EMBEDDING_DIM]
        );
        let present: usize = examples
            .iter()
            .map(|e| e.presence.iter().filter(|p| **p).count())
            .sum();
        let masks = batch
            .masks
            .as_ref()
            .expect("synthetic garments have panels");
        assert_eq!(masks.masks.dims(), [present, 2, 16, 16]);
        assert_eq!(masks.rows.dims(), [present]);
        assert_eq!(batch.rotations.dims(), [3, SLOT_COUNT, 4]);
        assert_eq!(batch.patches.patch_count, 16);
        let outlines = batch.outlines.expect("synthetic examples have outlines");
        assert_eq!(
            outlines.stitches.dims(),
            [3, SLOT_COUNT * 4, SLOT_COUNT * 4]
        );
        let stitched = outlines.stitches.sum().into_scalar::<f32>();
        let expected: usize = examples
            .iter()
            .map(|e| 2 * e.outline.as_ref().unwrap().stitches.len())
            .sum();
        assert_eq!(stitched, expected as f32);
    }
}
