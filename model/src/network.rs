//! The whole PersonalTailor network: encoders, prompts, association, fusion, decoder, heads and
//! the stitch graph. The encoder and the decoder run separately so that a personalization edit
//! (a new prompt) re-runs only the decoder on the cached scan encoding.

use burn::config::Config;
use burn::module::Module;
use burn::tensor::{Device, Tensor};

use crate::SLOT_COUNT;
use crate::confidence_head::{ConfidenceHead, ConfidenceHeadConfig};
use crate::fusion::{CrossModalFusion, CrossModalFusionConfig};
use crate::global_encoder::{GlobalEncoder, GlobalEncoderConfig};
use crate::local_encoder::{LocalEncoder, LocalEncoderConfig};
use crate::mask_head::{MaskHead, MaskHeadConfig};
use crate::outline_head::{Outline, OutlineHead, OutlineHeadConfig};
use crate::panel_decoder::{PanelDecoder, PanelDecoderConfig};
use crate::patch_tensors::PatchTensors;
use crate::placement_head::{Placement, PlacementHead, PlacementHeadConfig};
use crate::prompt_encoder::{PromptBatch, PromptEncoder, PromptEncoderConfig};
use crate::sinkhorn::{Association, SinkhornConfig, associate};
use crate::stitch_graph::{PanelEdges, StitchGraph, StitchGraphConfig};
use crate::text_prompts::TEXT_EMBEDDING_DIM;

/// Configuration of the [`PersonalTailor`] network.
#[derive(Config, Debug)]
pub struct PersonalTailorConfig {
    /// Width of every token and slot feature (D).
    #[config(default = 128)]
    pub d_model: usize,
    /// Attention heads in every attention block.
    #[config(default = 4)]
    pub n_heads: usize,
    /// Layers of the global (self-attention) encoder.
    #[config(default = 2)]
    pub encoder_layers: usize,
    /// Layers of the panel decoder.
    #[config(default = 2)]
    pub decoder_layers: usize,
    /// Width of the transformers' feed-forward layers.
    #[config(default = 256)]
    pub d_ff: usize,
    /// Points per input cloud (N).
    #[config(default = 2048)]
    pub points: usize,
    /// Patches per cloud, chosen by farthest point sampling (g).
    #[config(default = 64)]
    pub patch_count: usize,
    /// Points per patch, its nearest neighbours (k).
    #[config(default = 32)]
    pub patch_size: usize,
    /// Width of the mini-PointNet's per-point hidden layer.
    #[config(default = 64)]
    pub pointnet_hidden: usize,
    /// Hidden width of each sketch LSTM direction.
    #[config(default = 64)]
    pub sketch_hidden: usize,
    /// Width of the sketch latent code.
    #[config(default = 64)]
    pub sketch_latent: usize,
    /// Side of the square panel masks (the pattern crate's canonical frame is 128).
    #[config(default = 128)]
    pub mask_size: usize,
    /// Channels of each mask (the pattern crate's: fill, then corners).
    #[config(default = 2)]
    pub mask_channels: usize,
    /// Channels of the mask head's seed feature map.
    #[config(default = 32)]
    pub mask_seed_channels: usize,
    /// Edges per panel loop of the outline head and the stitch graph (padded).
    #[config(default = 14)]
    pub max_edges: usize,
    /// Whether the network has the learned outline (vertex and curvature) head.
    #[config(default = true)]
    pub outline_head: bool,
    /// Width of the stitch graph's node features.
    #[config(default = 64)]
    pub stitch_hidden: usize,
    /// Message-passing rounds of the stitch graph.
    #[config(default = 2)]
    pub stitch_rounds: usize,
    /// The Sinkhorn solver of the association.
    #[config(default = "SinkhornConfig::new()")]
    pub sinkhorn: SinkhornConfig,
}

/// The PersonalTailor network.
#[derive(Module, Debug)]
pub struct PersonalTailor {
    local: LocalEncoder,
    global: GlobalEncoder,
    prompts: PromptEncoder,
    fusion: CrossModalFusion,
    decoder: PanelDecoder,
    confidence: ConfidenceHead,
    placement: PlacementHead,
    mask: MaskHead,
    outline: Option<OutlineHead>,
    stitch: StitchGraph,
}

/// The cached output of the encoders for a batch of scans.
#[derive(Clone, Debug)]
pub struct SceneEncoding {
    /// F_loc, one token per patch, `[B, g, D]`.
    pub local: Tensor<3>,
    /// F_global followed by the self-attended tokens, `[B, g + 1, D]`.
    pub memory: Tensor<3>,
}

/// What the decoder predicts for every slot.
#[derive(Clone, Debug)]
pub struct SlotPredictions {
    /// Presence logits `[B, S]`.
    pub confidence_logits: Tensor<2>,
    /// Rotations and translations.
    pub placement: Placement,
    /// The decoded slot features `[B, S, D]`, from which [`PersonalTailor::masks`] decodes the
    /// masks (separately, so that training decodes only the present panels' masks).
    pub features: Tensor<3>,
    /// Edge loops, when the network has the outline head.
    pub outline: Option<Outline>,
}

impl PersonalTailorConfig {
    /// A small network for tests: D = 32, 256 points in 16 patches of 8, 2 × 16 × 16 masks.
    pub fn tiny() -> Self {
        Self::new()
            .with_d_model(32)
            .with_n_heads(2)
            .with_encoder_layers(1)
            .with_decoder_layers(1)
            .with_d_ff(64)
            .with_points(256)
            .with_patch_count(16)
            .with_patch_size(8)
            .with_pointnet_hidden(32)
            .with_sketch_hidden(16)
            .with_sketch_latent(16)
            .with_mask_size(16)
            .with_mask_seed_channels(16)
            .with_max_edges(4)
            .with_stitch_hidden(16)
            .with_stitch_rounds(1)
    }

    /// Builds the network on `device` (an autodiff device for training).
    pub fn init(&self, device: &Device) -> PersonalTailor {
        let d = self.d_model;
        PersonalTailor {
            local: LocalEncoderConfig::new(d)
                .with_hidden(self.pointnet_hidden)
                .init(device),
            global: GlobalEncoderConfig::new(d)
                .with_n_heads(self.n_heads)
                .with_n_layers(self.encoder_layers)
                .with_d_ff(self.d_ff)
                .init(device),
            prompts: PromptEncoderConfig::new(TEXT_EMBEDDING_DIM, d)
                .with_sketch_hidden(self.sketch_hidden)
                .with_sketch_latent(self.sketch_latent)
                .init(device),
            fusion: CrossModalFusionConfig::new(d)
                .with_n_heads(self.n_heads)
                .init(device),
            decoder: PanelDecoderConfig::new(d, SLOT_COUNT)
                .with_n_heads(self.n_heads)
                .with_n_layers(self.decoder_layers)
                .with_d_ff(self.d_ff)
                .init(device),
            confidence: ConfidenceHeadConfig::new(d).init(device),
            placement: PlacementHeadConfig::new(d).init(device),
            mask: MaskHeadConfig::new(d)
                .with_mask_size(self.mask_size)
                .with_outputs(self.mask_channels)
                .with_channels(self.mask_seed_channels)
                .init(device),
            outline: self.outline_head.then(|| {
                OutlineHeadConfig::new(d)
                    .with_max_edges(self.max_edges)
                    .init(device)
            }),
            stitch: StitchGraphConfig::new(SLOT_COUNT, self.max_edges)
                .with_hidden(self.stitch_hidden)
                .with_rounds(self.stitch_rounds)
                .init(device),
        }
    }
}

impl PersonalTailor {
    /// Encodes clouds `[B, N, 3]` (unit frame) with their patches.
    pub fn encode(&self, points: Tensor<3>, patches: &PatchTensors) -> SceneEncoding {
        let local = self.local.forward(points, patches);
        let global = self.global.forward(local.tokens.clone());
        SceneEncoding {
            local: local.tokens,
            memory: global.memory(),
        }
    }

    /// The prompt features `[B, S, D]` (zero for inactive slots).
    pub fn prompt_features(&self, prompts: &PromptBatch) -> Tensor<3> {
        self.prompts.forward(prompts)
    }

    /// The optimal-transport association of prompt features with the scan's patches.
    pub fn associate(
        &self,
        scene: &SceneEncoding,
        prompt_features: Tensor<3>,
        active: Tensor<2>,
        config: &SinkhornConfig,
    ) -> Association {
        associate(prompt_features, scene.local.clone(), active, config)
    }

    /// Decodes every slot from the cached encoding, prompt features and instruction mask.
    pub fn decode(
        &self,
        scene: &SceneEncoding,
        prompt_features: Tensor<3>,
        active: Tensor<2>,
    ) -> SlotPredictions {
        let fused = self.fusion.forward(prompt_features, scene.local.clone());
        let slots = self.decoder.forward(fused, active, scene.memory.clone());
        SlotPredictions {
            confidence_logits: self.confidence.forward(slots.clone()),
            placement: self.placement.forward(slots.clone()),
            outline: self
                .outline
                .as_ref()
                .map(|head| head.forward(slots.clone())),
            features: slots,
        }
    }

    /// Mask logits `[B, S, C, H, W]` of decoded slot features `[B, S, D]`.
    pub fn masks(&self, features: Tensor<3>) -> Tensor<5> {
        self.mask.forward(features)
    }

    /// Mask logits `[P, C, H, W]` of individual decoded slot features `[P, D]`.
    pub fn masks_of_rows(&self, rows: Tensor<2>) -> Tensor<4> {
        self.mask.forward_rows(rows)
    }

    /// Stitch logits `[B, S·E, S·E]` between the given panels' edges.
    pub fn stitch_logits(&self, edges: &PanelEdges) -> Tensor<3> {
        self.stitch.forward(edges)
    }

    /// The sketch latent codes of stroke sequences `[B, T, 3]`, `[B, latent]`.
    pub fn sketch_latent(&self, strokes: Tensor<3>) -> Tensor<2> {
        self.prompts.sketch_encoder().latent(strokes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patches::PatchIndices;
    use burn::tensor::{Distribution, TensorData};

    #[test]
    fn an_inactive_slot_prompt_changes_nothing() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny().with_points(64);
        let network = config.init(&device);
        let cloud: Vec<f32> = (0..64 * 3).map(|i| (i as f32 * 0.91).cos()).collect();
        let patches = PatchIndices::compute(&cloud, config.patch_count, config.patch_size);
        let patches = PatchTensors::new(&[patches], 64, &device);
        let points = Tensor::from_data(TensorData::new(cloud, [1, 64, 3]), &device);
        let scene = network.encode(points, &patches);
        let mut active = vec![1.0; SLOT_COUNT];
        active[4] = 0.0;
        let prompts = PromptBatch {
            active: Tensor::from_data(TensorData::new(active, [1, SLOT_COUNT]), &device),
            use_sketch: Tensor::zeros([1, SLOT_COUNT], &device),
            text: Tensor::ones([1, SLOT_COUNT, TEXT_EMBEDDING_DIM], &device),
            sketches: None,
        };
        let mut edited = prompts.clone();
        let text = Tensor::random(
            [1, SLOT_COUNT, TEXT_EMBEDDING_DIM],
            Distribution::Default,
            &device,
        );
        let keep = Tensor::<2>::ones([1, SLOT_COUNT], &device) - edited.active.clone();
        edited.text = prompts.text.clone() * edited.active.clone().unsqueeze_dim::<3>(2)
            + text * keep.unsqueeze_dim::<3>(2);
        let decode = |prompts: &PromptBatch| {
            let features = network.prompt_features(prompts);
            network.decode(&scene, features, prompts.active.clone())
        };
        let (before, after) = (decode(&prompts), decode(&edited));
        before
            .features
            .into_data()
            .assert_eq(&after.features.into_data(), true);
        before
            .confidence_logits
            .into_data()
            .assert_eq(&after.confidence_logits.into_data(), true);
    }

    #[test]
    fn every_slot_gets_every_prediction() {
        let device = Device::flex();
        let config = PersonalTailorConfig::tiny();
        let network = config.init(&device);
        let cloud: Vec<f32> = (0..config.points * 3)
            .map(|i| (i as f32 * 0.37).sin())
            .collect();
        let patches = PatchIndices::compute(&cloud, config.patch_count, config.patch_size);
        let patches = PatchTensors::new(&[patches], config.points, &device);
        let points = Tensor::from_data(TensorData::new(cloud, [1, config.points, 3]), &device);
        let scene = network.encode(points, &patches);
        assert_eq!(scene.memory.dims(), [1, config.patch_count + 1, 32]);
        let prompts = PromptBatch {
            active: Tensor::ones([1, SLOT_COUNT], &device),
            use_sketch: Tensor::zeros([1, SLOT_COUNT], &device),
            text: Tensor::ones([1, SLOT_COUNT, TEXT_EMBEDDING_DIM], &device),
            sketches: None,
        };
        let features = network.prompt_features(&prompts);
        let out = network.decode(&scene, features, prompts.active.clone());
        assert_eq!(out.confidence_logits.dims(), [1, SLOT_COUNT]);
        assert_eq!(out.placement.rotation.dims(), [1, SLOT_COUNT, 4]);
        assert_eq!(
            network.masks(out.features.clone()).dims(),
            [1, SLOT_COUNT, 2, 16, 16]
        );
        let outline = out.outline.expect("tiny network has an outline head");
        assert_eq!(outline.edges.dims(), [1, SLOT_COUNT, 4, 4]);
    }
}
