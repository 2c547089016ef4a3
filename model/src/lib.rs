//! The PersonalTailor network: point-cloud encoders, prompt association, the panel decoder and
//! the stitch graph, written once over burn's run-time `Device` so the same code runs on the CPU
//! (flex, native and wasm) and on the GPU (wgpu natively, WebGPU in the browser).

pub mod compute;
