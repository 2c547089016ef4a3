//! The PersonalTailor browser app: mounts the app shell and registers the service worker.

mod adapter_info;
mod app;
mod offline;
mod startup;

fn main() {
    console_error_panic_hook::set_once();
    offline::register_service_worker();
    leptos::mount::mount_to_body(app::App);
}
