//! The app shell: the header, the compute status line (from the network worker) and the editor.

use crate::editor::Editor;
use crate::network_client::start_network_worker;
use crate::startup::{Startup, requested_by_address};
use crate::worker_protocol::ComputeStatus;
use leptos::prelude::*;

/// The whole page.
#[component]
pub fn App() -> impl IntoView {
    let status = RwSignal::new(Startup::Pending.status());
    provide_context(status);
    if let Err(why) = start_network_worker(requested_by_address(), move |s| status.set(s)) {
        status.set(ComputeStatus {
            state: "failed".into(),
            text: format!("Compute unavailable: {why}."),
            ..ComputeStatus::default()
        });
    }
    view! {
        <header class="app-header">
            <h1>"PersonalTailor"</h1>
            <p class="tagline">"Sewing patterns from 3D garment scans, computed on your device."</p>
        </header>
        <main>
            <ComputeStatusLine status=status />
            <Editor />
        </main>
    }
}

/// One line telling which compute backend the network worker chose and whether its self-test
/// passed.
#[component]
fn ComputeStatusLine(status: RwSignal<ComputeStatus>) -> impl IntoView {
    move || {
        let status = status.get();
        view! {
            <p
                id="compute-status"
                class="status"
                data-state=status.state
                data-backend=status.backend
                data-checksum=status.checksum
                title=status.why
            >
                {status.text}
            </p>
        }
    }
}
