// The network worker's bootstrap (web/src/network_client.rs starts it): its first message names
// the wasm-bindgen module and wasm to run (`{ js, wasm, fallback }`; not in the script's query,
// which a script served from the service worker's cache does not keep): the page's own, or the
// WebGPU module with the page's own as `fallback` should it fail to load (offline before it was
// ever fetched). It runs the module's worker entry point (web/src/network_worker.rs), which says
// "Loaded" when it listens.
self.onmessage = async (event) => {
  self.onmessage = null;
  const { js, wasm, fallback } = event.data;
  let bindings;
  let fellBack = null;
  try {
    bindings = await import(js);
    await bindings.default({ module_or_path: wasm });
  } catch (error) {
    if (!fallback) {
      throw error;
    }
    fellBack = `the WebGPU module could not be loaded (${error}), so the page computes on the CPU`;
    bindings = await import(fallback.js);
    await bindings.default({ module_or_path: fallback.wasm });
  }
  bindings.network_worker_main(fellBack);
};
