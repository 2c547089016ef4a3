//! The network's inference, which `predict` wraps for `tailor` and the page: encode a scan once,
//! then decode it under any prompt, so a personalization edit re-runs only the decoder. Every read-back is
//! asynchronous (WebGPU forbids synchronous ones) and nothing here touches the file system.

use std::fmt;

use burn::tensor::activation::sigmoid;
use burn::tensor::{Device, Tensor, TensorData};

use crate::SLOT_COUNT;
use crate::network::{PersonalTailor, PersonalTailorConfig, SceneEncoding};
use crate::patch_tensors::PatchTensors;
use crate::patches::PatchIndices;
use crate::prompt_encoder::PromptBatch;
use crate::sketch_encoder::STROKE_STEP;
use crate::stitch_assignment::{Stitch, assign_stitches};
use crate::stitch_graph::PanelEdges;
use crate::text_prompts::{TEXT_EMBEDDING_DIM, TextPromptTable};
use crate::unit_frame::Normalization;
use crate::weights::{WeightsError, load_weights};

/// Probability above which a panel or an edge counts as predicted.
pub const DECISION_THRESHOLD: f32 = 0.5;

/// Probability from which a pair of edges may be stitched. Pairs are taken 1-to-1 by decreasing
/// probability, so a low bar costs little precision: on the validation split (seen types) the
/// shipped weights keep 100% stitch precision down to 0.005, while recall rises from 94.3% at
/// 0.5 to 98.7% at this value.
pub const STITCH_THRESHOLD: f32 = 0.02;

/// What the user asks of one slot.
#[derive(Clone, Debug, PartialEq)]
pub enum SlotPrompt {
    /// The slot is not asked for: its prompt is a zero vector.
    Inactive,
    /// The slot is asked for by its bundled text prompt.
    Text,
    /// The slot is asked for by a sketch: `(dx, dy, pen)` stroke steps.
    Sketch(Vec<[f32; STROKE_STEP]>),
}

/// The prompts of all slots.
#[derive(Clone, Debug, PartialEq)]
pub struct Prompt {
    /// One prompt per slot, in slot order.
    pub slots: Vec<SlotPrompt>,
}

impl Prompt {
    /// Whether every slot is asked for, leaving the network to decide which panels the scan
    /// has; otherwise the prompt is an instruction and its asked-for slots are the pattern's.
    pub fn asks_every_slot(&self) -> bool {
        self.slots
            .iter()
            .all(|s| !matches!(s, SlotPrompt::Inactive))
    }

    /// Whether slot `slot` is in the predicted pattern: under an instruction when it is asked
    /// for, otherwise when its confidence is above [`DECISION_THRESHOLD`].
    pub fn keeps(&self, slot: usize, confidence: f32) -> bool {
        match self.slots.get(slot) {
            None | Some(SlotPrompt::Inactive) => false,
            Some(_) if self.asks_every_slot() => confidence > DECISION_THRESHOLD,
            Some(_) => true,
        }
    }

    /// Text prompts for the slots where `active` is true, nothing elsewhere.
    pub fn text(active: &[bool; SLOT_COUNT]) -> Self {
        let slots = active
            .iter()
            .map(|&a| {
                if a {
                    SlotPrompt::Text
                } else {
                    SlotPrompt::Inactive
                }
            })
            .collect();
        Self { slots }
    }

    /// Text prompts for every slot: the network decides which panels the scan has.
    pub fn all_text() -> Self {
        Self::text(&[true; SLOT_COUNT])
    }
}

/// A scan after the encoders, kept so that prompt edits re-run only the decoder.
#[derive(Clone, Debug)]
pub struct EncodedScan {
    /// The transform from the scan's frame (cm) to the network's unit frame.
    pub normalization: Normalization,
    /// Each slot's presence confidence over the scan's views, once the scan is recognized
    /// (the predict crate's `recognize` sets it); `None` for a scan only encoded.
    pub presence: Option<Vec<f32>>,
    scene: SceneEncoding,
}

/// The learned outlines of a prediction.
#[derive(Clone, Debug, PartialEq)]
pub struct PredictedOutlines {
    /// Edges per slot (padded).
    pub max_edges: usize,
    /// Edge vectors in cm and curvatures, `S × E × 4` values (`dx, dy, u, v`; `u, v` relative
    /// to the edge, unscaled).
    pub edges: Vec<f32>,
    /// Probability of each edge existing, `S × E` values.
    pub edge_probabilities: Vec<f32>,
}

/// The network's raw output for one scan and prompt, on the CPU (predict turns it into a pattern).
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkOutput {
    /// Presence confidence of each slot.
    pub confidences: Vec<f32>,
    /// Rotation of each slot's panel (unit quaternion `[x, y, z, w]`).
    pub rotations: Vec<[f32; 4]>,
    /// Translation of each slot's panel in the scan's frame (cm).
    pub translations: Vec<[f32; 3]>,
    /// Side of the square masks.
    pub mask_size: usize,
    /// Channels per mask (fill, then corners).
    pub mask_channels: usize,
    /// Mask probabilities, `S × C × H × W` values.
    pub masks: Vec<f32>,
    /// The learned outlines, when the network has the outline head.
    pub outlines: Option<PredictedOutlines>,
    /// 1-to-1 stitches between the existing edges of the present panels (flat edge indices
    /// `slot × E + edge`); empty without the outline head.
    pub stitches: Vec<Stitch>,
}

/// Why a prediction failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PredictionError(pub String);

impl fmt::Display for PredictionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "prediction: {}", self.0)
    }
}

impl std::error::Error for PredictionError {}

/// The network ready for inference on one device.
#[derive(Debug)]
pub struct Predictor {
    model: PersonalTailor,
    config: PersonalTailorConfig,
    device: Device,
}

async fn read(tensor: Tensor<1>) -> Result<Vec<f32>, PredictionError> {
    let data = tensor
        .into_data_async()
        .await
        .map_err(|e| PredictionError(format!("read-back failed: {e:?}")))?;
    data.try_into_vec_as::<f32>()
        .map_err(|e| PredictionError(format!("unexpected read-back type: {e:?}")))
}

impl Predictor {
    /// A predictor for `model` (built from `config` on `device`).
    pub fn new(config: PersonalTailorConfig, model: PersonalTailor, device: Device) -> Self {
        Self {
            model,
            config,
            device,
        }
    }

    /// A predictor whose network of `config` has the burnpack `weights`.
    pub fn from_weights(
        config: PersonalTailorConfig,
        weights: &[u8],
        device: Device,
    ) -> Result<Self, WeightsError> {
        let model = load_weights(config.init(&device), weights)?;
        Ok(Self::new(config, model, device))
    }

    /// The network's configuration.
    pub fn config(&self) -> &PersonalTailorConfig {
        &self.config
    }

    /// Encodes a flat `[x, y, z, ...]` cloud in cm (any number of points, at least one).
    pub fn encode(&self, points: &[f32]) -> EncodedScan {
        let normalization = Normalization::fit(points);
        let unit = normalization.to_unit(points);
        let count = unit.len() / 3;
        let patches = PatchIndices::compute(&unit, self.config.patch_count, self.config.patch_size);
        let patches = PatchTensors::new(&[patches], count, &self.device);
        let points = Tensor::from_data(TensorData::new(unit, [1, count, 3]), &self.device);
        EncodedScan {
            normalization,
            presence: None,
            scene: self.model.encode(points, &patches),
        }
    }

    fn prompt_batch(&self, prompt: &Prompt) -> Result<PromptBatch, PredictionError> {
        if prompt.slots.len() != SLOT_COUNT {
            return Err(PredictionError(format!(
                "{} slot prompts, expected {SLOT_COUNT}",
                prompt.slots.len()
            )));
        }
        let table = TextPromptTable::bundled();
        let flag = |f: fn(&SlotPrompt) -> bool| -> Vec<f32> {
            prompt
                .slots
                .iter()
                .map(|s| if f(s) { 1.0 } else { 0.0 })
                .collect()
        };
        let active = flag(|s| !matches!(s, SlotPrompt::Inactive));
        let use_sketch = flag(|s| matches!(s, SlotPrompt::Sketch(_)));
        let text: Vec<f32> = (0..SLOT_COUNT)
            .flat_map(|slot| table.embedding(slot).iter().copied())
            .collect();
        let steps = prompt
            .slots
            .iter()
            .map(|s| match s {
                SlotPrompt::Sketch(strokes) => strokes.len(),
                _ => 0,
            })
            .max()
            .unwrap_or(0);
        let sketches = (steps > 0).then(|| {
            let mut values = vec![0.0; SLOT_COUNT * steps * STROKE_STEP];
            for (slot, slot_prompt) in prompt.slots.iter().enumerate() {
                if let SlotPrompt::Sketch(strokes) = slot_prompt {
                    let at = slot * steps * STROKE_STEP;
                    values[at..at + strokes.len() * STROKE_STEP]
                        .copy_from_slice(strokes.as_flattened());
                }
            }
            let shape = [1, SLOT_COUNT, steps, STROKE_STEP];
            Tensor::from_data(TensorData::new(values, shape), &self.device)
        });
        let upload = |values: Vec<f32>| {
            Tensor::from_data(TensorData::new(values, [1, SLOT_COUNT]), &self.device)
        };
        Ok(PromptBatch {
            active: upload(active),
            use_sketch: upload(use_sketch),
            text: Tensor::from_data(
                TensorData::new(text, [1, SLOT_COUNT, TEXT_EMBEDDING_DIM]),
                &self.device,
            ),
            sketches,
        })
    }

    /// The presence confidence of every slot of `scan` with every slot asked for: the network's
    /// vote on which panels the scan has, without masks, outlines or stitches.
    pub async fn presence(&self, scan: &EncodedScan) -> Result<Vec<f32>, PredictionError> {
        let prompts = self.prompt_batch(&Prompt::all_text())?;
        let features = self.model.prompt_features(&prompts);
        let slots = self.model.decode(&scan.scene, features, prompts.active);
        read(sigmoid(slots.confidence_logits).flatten(0, 1)).await
    }

    /// Decodes the pattern of `scan` under `prompt`, reusing the cached encoding.
    pub async fn decode(
        &self,
        scan: &EncodedScan,
        prompt: &Prompt,
    ) -> Result<NetworkOutput, PredictionError> {
        let prompts = self.prompt_batch(prompt)?;
        let features = self.model.prompt_features(&prompts);
        let slots = self
            .model
            .decode(&scan.scene, features, prompts.active.clone());
        let confidence = sigmoid(slots.confidence_logits);
        let confidences = read(confidence.clone().flatten(0, 1)).await?;
        let rotations = read(slots.placement.rotation.clone().flatten(0, 2)).await?;
        let translations = read(slots.placement.translation.clone().flatten(0, 2)).await?;
        let masks = read(sigmoid(self.model.masks(slots.features)).flatten(0, 4)).await?;
        let n = &scan.normalization;
        let mut prediction = NetworkOutput {
            confidences,
            rotations: rotations
                .chunks_exact(4)
                .map(|q| [q[0], q[1], q[2], q[3]])
                .collect(),
            translations: translations
                .chunks_exact(3)
                .map(|t| n.point_to_scan([t[0], t[1], t[2]]))
                .collect(),
            mask_size: self.config.mask_size,
            mask_channels: self.config.mask_channels,
            masks,
            outlines: None,
            stitches: Vec::new(),
        };
        if let Some(outline) = slots.outline {
            let edge_probability = sigmoid(outline.edge_logits);
            let present = if prompt.asks_every_slot() {
                confidence.greater_elem(DECISION_THRESHOLD).float()
            } else {
                prompts.active.clone()
            };
            let edge_mask = edge_probability
                .clone()
                .greater_elem(DECISION_THRESHOLD)
                .float()
                * present.unsqueeze_dim::<3>(2);
            let graph = PanelEdges {
                edges: outline.edges.clone(),
                edge_mask: edge_mask.clone(),
                rotation: slots.placement.rotation,
                translation: slots.placement.translation,
            };
            let stitch_probability = sigmoid(self.model.stitch_logits(&graph));
            let valid: Vec<bool> = read(edge_mask.flatten(0, 2))
                .await?
                .iter()
                .map(|&v| v > 0.5)
                .collect();
            let probabilities = read(stitch_probability.flatten(0, 2)).await?;
            prediction.stitches = assign_stitches(&probabilities, &valid, STITCH_THRESHOLD);
            let edges = read(outline.edges.flatten(0, 3)).await?;
            prediction.outlines = Some(PredictedOutlines {
                max_edges: self.config.max_edges,
                edges: edges
                    .chunks_exact(4)
                    .flat_map(|e| [n.length_to_scan(e[0]), n.length_to_scan(e[1]), e[2], e[3]])
                    .collect(),
                edge_probabilities: read(edge_probability.flatten(0, 2)).await?,
            });
        }
        Ok(prediction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::weights::{WeightPrecision, weights_to_bytes};
    use futures_executor::block_on;

    fn predictor() -> Predictor {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let model = config.init(&device);
        Predictor::new(config, model, device)
    }

    fn scan_points(count: usize) -> Vec<f32> {
        (0..count * 3)
            .map(|i| 40.0 * (i as f32 * 0.613).sin() + 100.0)
            .collect()
    }

    #[test]
    fn a_prediction_covers_every_slot() {
        let predictor = predictor();
        let scan = predictor.encode(&scan_points(300));
        let prediction = block_on(predictor.decode(&scan, &Prompt::all_text())).unwrap();
        assert_eq!(prediction.confidences.len(), SLOT_COUNT);
        assert_eq!(prediction.rotations.len(), SLOT_COUNT);
        assert_eq!(prediction.masks.len(), SLOT_COUNT * 2 * 16 * 16);
        let outlines = prediction
            .outlines
            .expect("tiny network has an outline head");
        assert_eq!(outlines.edges.len(), SLOT_COUNT * 4 * 4);
        assert!(prediction.stitches.iter().all(|s| s.first < s.second));
    }

    #[test]
    fn decoding_the_cached_scan_again_is_deterministic() {
        let predictor = predictor();
        let scan = predictor.encode(&scan_points(200));
        let mut active = [false; SLOT_COUNT];
        active[..3].copy_from_slice(&[true; 3]);
        let sketch = SlotPrompt::Sketch(vec![[0.1, 0.0, 0.0], [0.0, 0.1, 1.0]]);
        let mut prompt = Prompt::text(&active);
        prompt.slots[5] = sketch;
        let first = block_on(predictor.decode(&scan, &prompt)).unwrap();
        let second = block_on(predictor.decode(&scan, &prompt)).unwrap();
        assert_eq!(first, second);
        let edited = block_on(predictor.decode(&scan, &Prompt::all_text())).unwrap();
        assert_ne!(first.confidences, edited.confidences);
    }

    #[test]
    fn translations_come_back_in_centimetres() {
        let predictor = predictor();
        let points = scan_points(100);
        let scan = predictor.encode(&points);
        assert!(scan.normalization.scale > 10.0);
        let prediction = block_on(predictor.decode(&scan, &Prompt::all_text())).unwrap();
        for translation in prediction.translations {
            let unit = scan.normalization.point_to_unit(translation);
            assert!(unit.iter().all(|v| v.abs() < 10.0), "{unit:?}");
        }
    }

    #[test]
    fn a_predictor_loads_saved_weights() {
        let reference = predictor();
        let bytes = weights_to_bytes(&reference.model, WeightPrecision::Full).unwrap();
        let loaded =
            Predictor::from_weights(PersonalTailorConfig::tiny(), &bytes, Device::flex()).unwrap();
        let points = scan_points(120);
        let expected = block_on(reference.decode(&reference.encode(&points), &Prompt::all_text()));
        let got = block_on(loaded.decode(&loaded.encode(&points), &Prompt::all_text()));
        assert_eq!(expected.unwrap(), got.unwrap());
    }

    #[test]
    fn a_prompt_must_cover_every_slot() {
        let predictor = predictor();
        let scan = predictor.encode(&scan_points(50));
        let prompt = Prompt {
            slots: vec![SlotPrompt::Text],
        };
        assert!(block_on(predictor.decode(&scan, &prompt)).is_err());
    }
}
