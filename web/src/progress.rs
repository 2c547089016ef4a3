//! Where opening a scan stands (`#scan-status`), with a progress bar while work is under way.

use leptos::prelude::*;

/// The step of opening a scan that is running.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Step {
    /// Reading the file.
    Reading,
    /// Sampling the point cloud from the mesh.
    Sampling,
    /// Fetching and loading the network's weights (the first time only).
    LoadingWeights,
    /// Running the network.
    Predicting,
}

/// The state of the scan status line.
#[derive(Clone, Debug, PartialEq)]
pub enum Progress {
    /// Nothing opened yet.
    Idle,
    /// A step is running.
    Working(Step),
    /// The pattern is shown; the text sums it up.
    Ready(String),
    /// Opening failed (the message line says why).
    Failed,
}

impl Step {
    /// A short name for the page's `data-step`.
    pub fn name(self) -> &'static str {
        match self {
            Step::Reading => "reading",
            Step::Sampling => "sampling",
            Step::LoadingWeights => "loading-weights",
            Step::Predicting => "predicting",
        }
    }

    /// What the user reads while it runs.
    pub fn text(self) -> &'static str {
        match self {
            Step::Reading => "Reading the scan…",
            Step::Sampling => "Sampling points from the scan…",
            Step::LoadingWeights => "Loading the network…",
            Step::Predicting => "Predicting the sewing pattern…",
        }
    }
}

impl Progress {
    /// `idle`, `working`, `ready` or `failed`, for the page's `data-state`.
    pub fn state_name(&self) -> &'static str {
        match self {
            Progress::Idle => "idle",
            Progress::Working(_) => "working",
            Progress::Ready(_) => "ready",
            Progress::Failed => "failed",
        }
    }

    /// What the status line says.
    pub fn text(&self) -> String {
        match self {
            Progress::Idle => "Open a scan (.glb or .gltf) or try a sample.".to_string(),
            Progress::Working(step) => step.text().to_string(),
            Progress::Ready(summary) => summary.clone(),
            Progress::Failed => "That scan could not be opened.".to_string(),
        }
    }
}

/// The status line with an indeterminate progress bar while a step runs.
#[component]
pub fn ScanStatus(progress: RwSignal<Progress>) -> impl IntoView {
    move || {
        let state = progress.get();
        let step = match &state {
            Progress::Working(step) => step.name(),
            _ => "",
        };
        let working = matches!(state, Progress::Working(_));
        view! {
            <p id="scan-status" class="status" data-state=state.state_name() data-step=step aria-live="polite">
                {working.then(|| view! { <progress class="busy"></progress> })}
                <span>{state.text()}</span>
            </p>
        }
    }
}
