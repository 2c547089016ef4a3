//! The PersonalTailor browser app (linked by its two wasm modules, `web_cpu` and `web_gpu`, which
//! web/build/build_app.py builds): mounts the app shell and the editor and registers the service
//! worker; in the network worker, the same module runs the network.

mod adapter_info;
mod app;
mod browser;
mod download;
mod editor;
mod editor_state;
mod export_buttons;
mod frame_controls;
mod gpu_loss;
mod history_buttons;
mod message;
mod network_client;
mod network_worker;
mod offline;
mod orbit;
mod palette;
mod pattern_sheet;
mod pattern_view;
mod placed_outlines;
mod point_raster;
mod prediction;
mod progress;
mod prompt_box;
mod scan_source;
mod scan_view;
mod share_link;
mod sketch_pad;
mod slot_toggles;
mod startup;
mod stopwatch;
mod task_later;
mod units;
mod worker_protocol;

#[cfg(all(target_arch = "wasm32", not(test)))]
unsafe extern "C" {
    /// The module's static constructors (burn's and cubecl's `inventory` registries), which
    /// wasm-ld gathers into one function.
    fn __wasm_call_ctors();
}

/// Starts the app when the module loads (in the page, and in the network worker).
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    // Run the static constructors once, here. A module that never calls them itself gets them
    // run by wasm-ld at the top of every export instead: each event, timer and promise callback
    // into the module then paid for all of them again (tens of milliseconds an edit). The
    // wasm-bindgen tests never call `start`, so their build leaves the constructors to wasm-ld.
    #[cfg(all(target_arch = "wasm32", not(test)))]
    // SAFETY: called once per instance, before any code that reads what they register.
    unsafe {
        __wasm_call_ctors()
    };
    // The network worker runs this same module (`network_worker::network_worker_main`), where
    // there is no page to mount.
    if web_sys::window().is_none() {
        return;
    }
    console_error_panic_hook::set_once();
    offline::register_service_worker();
    leptos::mount::mount_to_body(app::App);
}
