//! The PersonalTailor browser app: mounts the app shell and the editor, and registers the service worker.

mod adapter_info;
mod app;
mod browser;
mod download;
mod editor;
mod editor_state;
mod export_buttons;
mod gpu_loss;
mod history_buttons;
mod message;
mod offline;
mod orbit;
mod palette;
mod pattern_sheet;
mod pattern_view;
mod placed_outlines;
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
mod units;

fn main() {
    console_error_panic_hook::set_once();
    offline::register_service_worker();
    leptos::mount::mount_to_body(app::App);
}
