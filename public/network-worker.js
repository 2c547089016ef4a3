// The network worker's bootstrap (web/src/network_client.rs starts it): its first message names
// the page's own wasm-bindgen module and wasm (`{ js, wasm }`; not in the script's query, which a
// script served from the service worker's cache does not keep); it loads them and runs the
// module's worker entry point (web/src/network_worker.rs), which says "Loaded" when it listens.
self.onmessage = async (event) => {
  self.onmessage = null;
  const bindings = await import(event.data.js);
  await bindings.default({ module_or_path: event.data.wasm });
  bindings.network_worker_main();
};
