//! The PersonalTailor network: point-cloud encoders, prompt association, the panel decoder and
//! the stitch graph, written once over burn's run-time `Device` so the same code runs on the CPU
//! (flex, native and wasm) and on the GPU (wgpu natively, WebGPU in the browser).

pub mod compute;

pub mod confidence_head;
pub mod fusion;
pub mod global_encoder;
pub mod inference;
pub mod local_encoder;
pub mod mask_head;
pub mod network;
pub mod outline_head;
pub mod panel_decoder;
pub mod patch_tensors;
pub mod patches;
pub mod placement_head;
pub mod point_views;
pub mod prompt_encoder;
pub mod sinkhorn;
pub mod sketch_encoder;
pub mod sketch_strokes;
pub mod stitch_assignment;
pub mod stitch_graph;
pub mod text_projector;
pub mod text_prompts;
pub mod unit_frame;
pub mod weights;

/// The device type every tensor and module of this crate lives on.
pub use burn::tensor::Device;

/// Number of panel class slots: one per panel class of the pattern crate, in its order.
pub const SLOT_COUNT: usize = pattern::classes::PANEL_CLASS_COUNT;
