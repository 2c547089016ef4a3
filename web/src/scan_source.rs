//! Where a scan comes from: the drop zone, file picker and "Try a sample" buttons, and the file's
//! bytes (the network worker reads the mesh from them and samples its point cloud).

use std::sync::Arc;

use leptos::prelude::*;
use pattern::templates::GARMENT_TYPES;
use scan_import::FrameChoice;
use wasm_bindgen::JsCast;

use crate::browser::{fetch_bytes, file_bytes};
use crate::progress::{Progress, Step};
use crate::stopwatch::Stopwatch;

/// Where a scan comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ScanSource {
    /// A file the user chose or dropped.
    File(web_sys::File),
    /// One of the bundled sample garments, by garment type.
    Sample(&'static str),
}

impl ScanSource {
    /// The name the page shows for it.
    pub fn name(&self) -> String {
        match self {
            ScanSource::File(file) => file.name(),
            ScanSource::Sample(garment) => sample_label(garment),
        }
    }
}

/// A garment type as a button says it, e.g. `jacket hood sleeveless`.
pub fn sample_label(garment: &str) -> String {
    garment.replace('_', " ")
}

/// The drop zone, the file picker and one button per bundled sample.
#[component]
pub fn ScanOpener(on_open: Callback<ScanSource>) -> impl IntoView {
    let dragging = RwSignal::new(false);
    let on_drop = move |ev: web_sys::DragEvent| {
        ev.prevent_default();
        dragging.set(false);
        let file = ev
            .data_transfer()
            .and_then(|t| t.files())
            .and_then(|files| files.item(0));
        if let Some(file) = file {
            on_open.run(ScanSource::File(file));
        }
    };
    let on_pick = move |ev: web_sys::Event| {
        let Some(input) = ev
            .target()
            .and_then(|t| t.dyn_into::<web_sys::HtmlInputElement>().ok())
        else {
            return;
        };
        if let Some(file) = input.files().and_then(|files| files.item(0)) {
            on_open.run(ScanSource::File(file));
        }
        // Choosing the same file again should open it again.
        input.set_value("");
    };
    view! {
        <section class="scan-opener" aria-label="Open a scan">
            <div
                id="drop-zone"
                class="drop-zone"
                class:dragging=move || dragging.get()
                on:dragover=move |ev: web_sys::DragEvent| {
                    ev.prevent_default();
                    dragging.set(true);
                }
                on:dragleave=move |_| dragging.set(false)
                on:drop=on_drop
            >
                <label for="scan-file">"Drop a garment scan here, or "</label>
                <input id="scan-file" type="file" accept=".glb,.gltf,model/gltf-binary,model/gltf+json" on:change=on_pick />
                <p class="hint">
                    ".glb, or .gltf with its buffers embedded. The scan stays on this device."
                </p>
            </div>
            <div class="samples">
                <span class="samples-title">"Try a sample:"</span>
                {GARMENT_TYPES
                    .iter()
                    .map(|&garment| {
                        view! {
                            <button
                                class="sample"
                                data-sample=garment
                                on:click=move |_| on_open.run(ScanSource::Sample(garment))
                            >
                                {sample_label(garment)}
                            </button>
                        }
                    })
                    .collect_view()}
            </div>
        </section>
    }
}

/// A scan that was read: its name and source, its sample garment if it is one, its points
/// (cm), and the frame it was read in.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenedScan {
    /// The file's or sample's name.
    pub name: String,
    /// Where it came from, to read it again in another frame.
    pub source: ScanSource,
    /// The garment type, for a bundled sample.
    pub sample: Option<&'static str>,
    /// The sampled points in the model's frame (cm).
    pub points: Arc<Vec<[f32; 3]>>,
    /// What the reader assumed (units, orientation, skipped parts).
    pub notes: Vec<String>,
    /// The frame it was read in, in one line ("read as metres, Y up, front towards +Z").
    pub frame: String,
    /// What the user chose of that frame.
    pub choice: FrameChoice,
}

/// The bytes of `source`'s file, reporting the step on `progress` and timing it on `watch`; the
/// error says why not. The network worker reads and samples them.
pub async fn scan_bytes(
    source: &ScanSource,
    progress: RwSignal<Progress>,
    watch: &Stopwatch,
) -> Result<Vec<u8>, String> {
    progress.set(Progress::Working(Step::Reading));
    let bytes = match source {
        ScanSource::File(file) => file_bytes(file).await,
        ScanSource::Sample(garment) => fetch_bytes(&format!("./samples/{garment}.glb")).await,
    }
    .map_err(|e| format!("Could not open {}: {e}.", source.name()))?;
    watch.lap("read file");
    Ok(bytes)
}

impl OpenedScan {
    /// The scan of `source` read under `choice` in `frame`, whose sampled points are `points`,
    /// with the reader's `notes`.
    pub fn new(
        source: &ScanSource,
        choice: FrameChoice,
        points: Vec<[f32; 3]>,
        notes: Vec<String>,
        frame: String,
    ) -> Self {
        Self {
            name: source.name(),
            source: source.clone(),
            sample: match source {
                ScanSource::Sample(garment) => Some(garment),
                ScanSource::File(_) => None,
            },
            points: Arc::new(points),
            notes,
            frame,
            choice,
        }
    }
}
