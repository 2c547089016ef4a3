//! The browser app's WebGPU module: the `web` crate built with its WebGPU compute path (burn on
//! cubecl and wgpu, about two thirds of the code). The page's own module computes on the CPU only;
//! the network worker runs this one where the browser offers a hardware WebGPU adapter or the
//! address asks for WebGPU (the page's `startup::choose_module`), so that other visits never
//! download it.

// Links the web crate, whose wasm-bindgen exports (`start`, `network_worker_main`) this module's
// JavaScript calls.
pub use web::start;
