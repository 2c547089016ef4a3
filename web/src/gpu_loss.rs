//! Noticing that the GPU device is gone (a driver reset, a tab in the background too long, the
//! device destroyed): burn's wgpu runtime keeps its device to itself, so the page wraps
//! `GPUAdapter.requestDevice` before start-up and watches each device's `lost` promise. The
//! devices are kept in `globalThis.ptGpuDevices`, where DevTools and the tests can reach them.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(inline_js = r#"
export function watch_gpu_devices(onLost) {
  const adapter = globalThis.GPUAdapter;
  if (!adapter || adapter.prototype.ptWatched) return;
  const request = adapter.prototype.requestDevice;
  adapter.prototype.requestDevice = async function (...args) {
    const device = await request.apply(this, args);
    (globalThis.ptGpuDevices ||= []).push(device);
    device.lost.then((info) => onLost(info.message || info.reason || "no reason given"));
    return device;
  };
  adapter.prototype.ptWatched = true;
}

export function destroy_gpu_devices() {
  for (const device of globalThis.ptGpuDevices || []) device.destroy();
}
"#)]
extern "C" {
    fn watch_gpu_devices(on_lost: &Closure<dyn FnMut(String)>);

    /// Destroys every GPU device the page (or worker) asked for, as a driver reset would.
    pub fn destroy_gpu_devices();
}

/// Calls `on_lost` with the browser's reason whenever a GPU device the page asked for is lost.
/// Call it before the device is requested, once per page.
pub fn on_gpu_device_lost(on_lost: impl FnMut(String) + 'static) {
    let closure = Closure::<dyn FnMut(String)>::new(on_lost);
    watch_gpu_devices(&closure);
    // The page keeps watching for as long as it lives.
    closure.forget();
}
