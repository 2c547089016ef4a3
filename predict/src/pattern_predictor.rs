//! The inference API: weights in, patterns out, with the scan's encoding cached so that a
//! personalization edit re-runs only the decoder.

use std::fmt;

use design::Instruction;
use kurbo::Point;
use model::Device;
use model::inference::{
    DECISION_THRESHOLD, EncodedScan, NetworkOutput, PredictionError, Predictor, Prompt,
};
use model::network::PersonalTailorConfig;
use model::point_views::strided_view;
use pattern::classes::{CLASS_SLOTS, mirror_slot_pairs};
use pattern::{Panel, Pattern, Quaternion, Stitch, StitchSide, TruingReport, true_seams};
use serde_json::json;

use crate::decode_memo::DecodeMemo;
use crate::front_closing::close_front;
use crate::garment_vote::garment_vote;
use crate::instruction_prompt::instruction_prompt;
use crate::outline::{OutlineSource, learned_panel, mask_panel};
use crate::reshaping::apply_reshapes;
use crate::scan_cloud::PRESENCE_VIEWS;
use crate::sketching::apply_sketches;
use crate::stage::{Stage, no_pause};
use crate::typical_outline::apply_typical_outlines;

/// Why a prediction could not be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PredictError(pub String);

impl fmt::Display for PredictError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PredictError {}

impl From<PredictionError> for PredictError {
    fn from(e: PredictionError) -> Self {
        PredictError(e.to_string())
    }
}

/// A predicted pattern and what it came from.
#[derive(Clone, Debug)]
pub struct PredictedPattern {
    /// The pattern in cm, its panels placed in the scan's frame.
    pub pattern: Pattern,
    /// Each panel's name and class slot, in slot order.
    pub panel_slots: Vec<(String, usize)>,
    /// Where each panel's outline came from (in the order of `panel_slots`): the requested
    /// source, or the other one when the requested one gave no outline.
    pub outline_sources: Vec<OutlineSource>,
    /// The presence confidence of every slot.
    pub confidences: Vec<f32>,
    /// The network's raw output.
    pub output: NetworkOutput,
    /// How the seams were trued: the stitched length differences before and after.
    pub truing: TruingReport,
    /// What each of the instruction's reshapes did (see [`apply_reshapes`]).
    pub reshaped: Vec<String>,
    /// What each of the design's sketches did to its panel (one line each), or why not.
    pub sketched: Vec<String>,
    /// The panels given their slot's typical outline, the scan not showing them (see
    /// [`apply_typical_outlines`]), and a front an instruction closes ([`close_front`]), one
    /// line each.
    pub typical: Vec<String>,
}

impl PredictedPattern {
    /// Whether each class slot has a panel in the pattern: the slots an instruction built on this
    /// prediction keeps on.
    pub fn active_slots(&self) -> Vec<bool> {
        let mut active = vec![false; model::SLOT_COUNT];
        for (_, slot) in &self.panel_slots {
            active[*slot] = true;
        }
        active
    }

    /// The name of the panel of class `slot`, if the pattern has one.
    pub fn panel_in_slot(&self, slot: usize) -> Option<String> {
        self.panel_slots
            .iter()
            .find(|(_, s)| *s == slot)
            .map(|(name, _)| name.clone())
    }
}

/// A scan encoded for editing, with the network's vote on which panels it has.
#[derive(Clone, Debug)]
pub struct RecognizedScan {
    /// The encoding of the scan's first view, which every prediction decodes.
    pub scan: EncodedScan,
    /// Each slot's presence confidence, averaged over the views.
    pub confidences: Vec<f32>,
}

impl RecognizedScan {
    /// Whether each slot is voted present: the garment set the views' confidences make most
    /// likely ([`garment_vote`]); none when the network sees no garment panel at all.
    pub fn found(&self) -> [bool; model::SLOT_COUNT] {
        garment_vote(&self.confidences).unwrap_or([false; model::SLOT_COUNT])
    }

    /// Why the scan gives no pattern, when the network sees no garment panel in it.
    pub fn nothing_found(&self) -> Option<PredictError> {
        if self.found().contains(&true) {
            return None;
        }
        let highest = self.confidences.iter().copied().fold(0.0, f32::max);
        Some(PredictError(format!(
            "the network sees no garment panel in this scan (no panel kind is more likely there than not; the likeliest is at {:.0}%): is it a garment, and in the units assumed?",
            100.0 * highest
        )))
    }

    /// The found slots asked for by text: the instruction that predicts the recognized garment.
    pub fn prompt(&self) -> Prompt {
        Prompt::text(&self.found())
    }
}

/// The trained network ready to predict patterns on one device.
#[derive(Debug)]
pub struct PatternPredictor {
    inner: Predictor,
    source: OutlineSource,
}

impl PatternPredictor {
    /// A predictor from the network's configuration (JSON, as `tailor train` writes it beside
    /// the weights) and its burnpack weights.
    pub fn from_bytes(
        config_json: &str,
        weights: &[u8],
        device: Device,
    ) -> Result<Self, PredictError> {
        let config: PersonalTailorConfig = serde_json::from_str(config_json)
            .map_err(|e| PredictError(format!("the network configuration is unreadable: {e}")))?;
        let inner = Predictor::from_weights(config, weights, device)
            .map_err(|e| PredictError(format!("the weights do not fit the network: {e}")))?;
        Ok(Self {
            inner,
            source: OutlineSource::Learned,
        })
    }

    /// The same predictor drawing outlines from `source`.
    pub fn with_outline_source(mut self, source: OutlineSource) -> Self {
        self.source = source;
        self
    }

    /// The network's configuration.
    pub fn config(&self) -> &PersonalTailorConfig {
        self.inner.config()
    }

    /// Encodes a flat `[x, y, z, ...]` cloud in cm; the result serves any number of prompts.
    pub fn encode(&self, points_cm: &[f32]) -> Result<EncodedScan, PredictError> {
        if points_cm.len() < 3 * 16 || !points_cm.len().is_multiple_of(3) {
            return Err(PredictError(format!(
                "a scan needs at least 16 points, this one has {}",
                points_cm.len() / 3
            )));
        }
        if points_cm.iter().any(|v| !v.is_finite()) {
            return Err(PredictError(
                "the scan has points that are not finite".into(),
            ));
        }
        Ok(self.inner.encode(points_cm))
    }

    /// Encodes a scan's cloud (see [`crate::scan_cloud`]) and votes on its panels: the presence
    /// confidences of its disjoint views (up to [`PRESENCE_VIEWS`], as many as the cloud holds)
    /// averaged, because one view's vote wavers where two garment types look alike (a tee and a
    /// jacket differ by the front opening). The first view's encoding is kept for every
    /// prediction. `pause` is awaited after each view with the [`Stage`] that ended: a page times
    /// it and hands the browser its turn there ([`no_pause`] elsewhere).
    pub async fn recognize(
        &self,
        cloud: &[[f32; 3]],
        pause: impl AsyncFn(Stage),
    ) -> Result<RecognizedScan, PredictError> {
        let count = self.config().points;
        let views = (cloud.len() / count).clamp(1, PRESENCE_VIEWS);
        let mut kept = None;
        let mut confidences = vec![0.0; model::SLOT_COUNT];
        for view in 0..views {
            let scan = self.encode(&strided_view(cloud, count, view))?;
            for (sum, c) in confidences
                .iter_mut()
                .zip(self.inner.presence(&scan).await?)
            {
                *sum += c / views as f32;
            }
            kept.get_or_insert(scan);
            pause(Stage::Encoded { view }).await;
        }
        let mut scan = kept.expect("at least one view");
        scan.presence = Some(confidences.clone());
        Ok(RecognizedScan { scan, confidences })
    }

    /// Recognizes a scan's cloud (pausing as [`Self::recognize`] does) and predicts the panels
    /// found, pausing after each step as [`Self::predict_paused`] does; the returned encoding
    /// serves every later edit. A scan in which the network sees no garment panel is an error
    /// that says so, never an empty pattern; so is a cloud (cm) plainly of no garment's size
    /// ([`scan_import::size_refusal`]: a unit the user chose that is wrong), whatever the
    /// network would make of it.
    pub async fn predict_cloud(
        &self,
        cloud: &[[f32; 3]],
        pause: impl AsyncFn(Stage),
    ) -> Result<(EncodedScan, PredictedPattern), PredictError> {
        let extent = scan_import::Bounds::of(cloud).map(|b| scan_import::Extent::of_box(b.size()));
        if let Some(why) = extent.and_then(scan_import::size_refusal) {
            return Err(PredictError(why));
        }
        let recognized = self.recognize(cloud, &pause).await?;
        if let Some(error) = recognized.nothing_found() {
            return Err(error);
        }
        let predicted = self
            .predict_paused(&recognized.scan, &recognized.prompt(), &pause)
            .await?;
        Ok((recognized.scan, predicted))
    }

    /// The pattern of `scan` under `prompt`.
    pub async fn predict(
        &self,
        scan: &EncodedScan,
        prompt: &Prompt,
    ) -> Result<PredictedPattern, PredictError> {
        self.predict_paused(scan, prompt, no_pause).await
    }

    /// The pattern of `scan` under a design's `instruction`: its slots as the prompt, then its
    /// sketched panels drawn along their sketches ([`apply_sketches`]) and its reshapes applied
    /// ([`apply_reshapes`]); `pause` as for [`Self::predict_paused`].
    pub async fn predict_instruction(
        &self,
        scan: &EncodedScan,
        instruction: &Instruction,
        pause: impl AsyncFn(Stage),
    ) -> Result<PredictedPattern, PredictError> {
        let predicted = self
            .predict_paused(scan, &instruction_prompt(instruction), pause)
            .await?;
        Ok(drawn_and_reshaped(predicted, scan, instruction))
    }

    /// [`Self::predict_instruction`], reading the decoder's output from `memo` when the
    /// instruction's prompt was decoded before for this scan ([`Stage::Recalled`] in place of
    /// [`Stage::Decoded`]), and remembering it there otherwise. `memo` must be this scan's.
    pub async fn predict_instruction_remembered(
        &self,
        scan: &EncodedScan,
        instruction: &Instruction,
        memo: &DecodeMemo,
        pause: impl AsyncFn(Stage),
    ) -> Result<PredictedPattern, PredictError> {
        let prompt = instruction_prompt(instruction);
        let prediction = match memo.recall(&prompt) {
            Some(remembered) => {
                pause(Stage::Recalled).await;
                remembered
            }
            None => {
                let decoded = self.inner.decode(scan, &prompt).await?;
                memo.remember(&prompt, &decoded);
                pause(Stage::Decoded).await;
                decoded
            }
        };
        let predicted = prediction_to_pattern(prediction, &prompt, self.source);
        pause(Stage::Assembled).await;
        Ok(drawn_and_reshaped(predicted, scan, instruction))
    }

    /// The pattern of `scan` under `prompt`, awaiting `pause` after the decoder
    /// ([`Stage::Decoded`]) and after the pattern is assembled ([`Stage::Assembled`]).
    pub async fn predict_paused(
        &self,
        scan: &EncodedScan,
        prompt: &Prompt,
        pause: impl AsyncFn(Stage),
    ) -> Result<PredictedPattern, PredictError> {
        let prediction = self.inner.decode(scan, prompt).await?;
        pause(Stage::Decoded).await;
        let predicted = prediction_to_pattern(prediction, prompt, self.source);
        pause(Stage::Assembled).await;
        Ok(predicted)
    }
}

/// `predicted` with the panels that `scan` does not show given their slots' typical outlines
/// ([`apply_typical_outlines`]), an open front it closes made whole ([`close_front`]), `instruction`'s sketched panels drawn along their sketches and
/// its reshapes applied, each reported.
fn drawn_and_reshaped(
    mut predicted: PredictedPattern,
    scan: &EncodedScan,
    instruction: &Instruction,
) -> PredictedPattern {
    if let Some(shown) = scan.presence.as_deref().and_then(garment_vote) {
        predicted.typical = apply_typical_outlines(&mut predicted, &shown, instruction);
        let closed = close_front(&mut predicted, &shown, instruction);
        predicted.typical.extend(closed);
    }
    predicted.sketched = apply_sketches(&mut predicted, instruction);
    predicted.reshaped = apply_reshapes(&mut predicted, &instruction.reshapes);
    predicted
}

/// The pattern of `prediction`: a panel for every slot the prompt keeps (see [`Prompt::keeps`])
/// whose outline (from `source`, falling back to the other source) exists, placed by its rotation and translation, with the predicted stitches between edges
/// that both exist; then its seams trued ([`true_seams`]): stitched edges equally long and the
/// left/right slots mirror images.
pub fn prediction_to_pattern(
    prediction: NetworkOutput,
    prompt: &Prompt,
    source: OutlineSource,
) -> PredictedPattern {
    let mut predicted = prediction_to_untrued_pattern(prediction, prompt, source);
    predicted.truing = true_seams(&mut predicted.pattern, &mirror_slot_pairs());
    predicted
}

/// The pattern of `prediction` as [`prediction_to_pattern`] makes it, before its seams are
/// trued (for the evaluation's before-and-after rows); its `truing` report is empty.
pub fn prediction_to_untrued_pattern(
    prediction: NetworkOutput,
    prompt: &Prompt,
    source: OutlineSource,
) -> PredictedPattern {
    let slots = prediction.confidences.len();
    let side = prediction.mask_size;
    let per_mask = prediction.mask_channels * side * side;
    let mut pattern = Pattern::default();
    pattern
        .properties
        .insert("units_in_meter".into(), json!(100));
    pattern
        .properties
        .insert("curvature_coords".into(), json!("relative"));
    pattern
        .properties
        .insert("normalize_panel_translation".into(), json!(false));
    pattern
        .properties
        .insert("normalized_edge_loops".into(), json!(true));
    let mut panel_slots = Vec::new();
    let mut outline_sources = Vec::new();
    let mut edge_maps: Vec<Option<Vec<Option<usize>>>> = vec![None; slots];
    for (slot, edge_map_of_slot) in edge_maps.iter_mut().enumerate() {
        if !prompt.keeps(slot, prediction.confidences[slot]) {
            continue;
        }
        let learned = prediction.outlines.as_ref().and_then(|o| {
            let e = o.max_edges;
            let exists: Vec<bool> = o.edge_probabilities[slot * e..(slot + 1) * e]
                .iter()
                .map(|p| *p > DECISION_THRESHOLD)
                .collect();
            learned_panel(&o.edges[slot * e * 4..(slot + 1) * e * 4], &exists)
                .map(|panel| (panel, exists))
        });
        let from_mask = || {
            mask_panel(
                &prediction.masks[slot * per_mask..(slot + 1) * per_mask],
                side,
            )
        };
        let chosen = match (source, &learned) {
            (OutlineSource::Learned, Some((panel, _))) => Some((panel.clone(), source)),
            _ => from_mask()
                .map(|panel| (panel, OutlineSource::Mask))
                .or_else(|| {
                    learned
                        .as_ref()
                        .map(|(p, _)| (p.clone(), OutlineSource::Learned))
                }),
        };
        let Some((mut panel, used)) = chosen else {
            continue;
        };
        outline_sources.push(used);
        *edge_map_of_slot = learned
            .as_ref()
            .map(|(learned_panel, exists)| edge_map(learned_panel, exists, &panel));
        place(
            &mut panel,
            prediction.rotations[slot],
            prediction.translations[slot],
        );
        let name = CLASS_SLOTS
            .get(slot)
            .map_or_else(|| format!("panel_{slot}"), |c| c.0.to_string());
        panel.label = None;
        pattern.panels.insert(name.clone(), panel);
        panel_slots.push((name, slot));
    }
    let edges_per_slot = prediction.outlines.as_ref().map_or(1, |o| o.max_edges);
    let side_of = |flat: usize| -> Option<StitchSide> {
        let (slot, edge) = (flat / edges_per_slot, flat % edges_per_slot);
        let edge = (*edge_maps.get(slot)?.as_ref()?.get(edge)?)?;
        let name = &panel_slots.iter().find(|(_, s)| *s == slot)?.0;
        Some(StitchSide::new(name.clone(), edge))
    };
    let mut used = std::collections::HashSet::new();
    for stitch in &prediction.stitches {
        if let (Some(a), Some(b)) = (side_of(stitch.first), side_of(stitch.second)) {
            let (ka, kb) = ((a.panel.clone(), a.edge), (b.panel.clone(), b.edge));
            if ka != kb && !used.contains(&ka) && !used.contains(&kb) {
                used.insert(ka);
                used.insert(kb);
                pattern.stitches.push(Stitch::new(a, b));
            }
        }
    }
    pattern.panel_order = Some(panel_slots.iter().map(|(n, _)| n.clone()).collect());
    PredictedPattern {
        pattern,
        panel_slots,
        outline_sources,
        confidences: prediction.confidences.clone(),
        output: prediction,
        truing: TruingReport::default(),
        reshaped: Vec::new(),
        sketched: Vec::new(),
        typical: Vec::new(),
    }
}

/// For each of the learned loop's `E` edge slots, the index of the matching edge of `target`:
/// the same index when `target` is the learned panel's own loop, otherwise the target edge whose
/// midpoint is nearest (both panels are centred on their bounding boxes).
fn edge_map(learned: &Panel, exists: &[bool], target: &Panel) -> Vec<Option<usize>> {
    let midpoints = |panel: &Panel| -> Vec<Point> {
        (0..panel.edges.len())
            .map(|k| {
                let (a, b) = panel.edge_points(k);
                a.midpoint(b)
            })
            .collect()
    };
    let (ours, theirs) = (midpoints(learned), midpoints(target));
    let same = learned == target;
    let mut compact = 0;
    exists
        .iter()
        .map(|&e| {
            if !e {
                return None;
            }
            let k = compact;
            compact += 1;
            if same {
                return Some(k);
            }
            let m = ours.get(k)?;
            theirs
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.distance(*m).total_cmp(&b.1.distance(*m)))
                .map(|(index, _)| index)
        })
        .collect()
}

/// Places a panel centred on its bounding box so that the box centre lands at `translation`
/// (cm), rotated by the quaternion `rotation` (the format's `R·p + t`, t being that centre).
fn place(panel: &mut Panel, rotation: [f32; 4], translation: [f32; 3]) {
    panel.rotation = Quaternion::from_xyzw(rotation).to_euler_xyz();
    panel.translation = translation.map(f64::from);
}
