//! The browser app's own module: the `web` crate without features, so it computes on the CPU
//! only (burn's flex). Every visit loads it; the network worker runs it too unless the WebGPU
//! module (`web_gpu`) is worth trying.

// Links the web crate, whose wasm-bindgen exports (`start`, `network_worker_main`) this module's
// JavaScript calls.
pub use web::start;
