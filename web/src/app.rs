//! The app shell: the header, the compute status line and the editor.

use crate::editor::Editor;
use crate::gpu_loss::on_gpu_device_lost;
use crate::startup::{Startup, after_gpu_loss, start_compute};
use leptos::prelude::*;

/// The whole page.
#[component]
pub fn App() -> impl IntoView {
    let startup = RwSignal::new(Startup::Pending);
    provide_context(startup);
    on_gpu_device_lost(move |reason| {
        leptos::task::spawn_local(async move { startup.set(after_gpu_loss(&reason).await) });
    });
    leptos::task::spawn_local(async move { startup.set(start_compute().await) });
    view! {
        <header class="app-header">
            <h1>"PersonalTailor"</h1>
            <p class="tagline">"Sewing patterns from 3D garment scans, computed on your device."</p>
        </header>
        <main>
            <ComputeStatus startup=startup />
            <Editor />
        </main>
    }
}

/// One line telling which compute backend was chosen and whether its self-test passed.
#[component]
fn ComputeStatus(startup: RwSignal<Startup>) -> impl IntoView {
    move || {
        let state = startup.get();
        view! {
            <p
                id="compute-status"
                class="status"
                data-state=state.state_name()
                data-backend=state.backend_name()
                data-checksum=state.checksum_text()
                title=state.why()
            >
                {state.to_string()}
            </p>
        }
    }
}
