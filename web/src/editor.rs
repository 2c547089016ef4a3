//! The editor: open a scan, see it in 3D with its predicted pattern, and personalize the design.

use std::rc::Rc;
use std::sync::Arc;

use design::{Edit, Instruction};
use leptos::ev;
use leptos::prelude::*;
use pattern::export::png::DEFAULT_DPI;
use pattern::export::seam::DEFAULT_SEAM_ALLOWANCE_CM;
use predict::{Device, EncodedScan, PredictedPattern};

use crate::browser::{after_paint, yield_to_browser};
use crate::editor_state::EditorState;
use crate::export_buttons::{ExportButtons, ExportSettings};
use crate::history_buttons::HistoryButtons;
use crate::message::{Message, MessageLine};
use crate::pattern_view::PatternView;
use crate::placed_outlines::placed_outlines;
use crate::prediction::{Network, forget_network, network, network_loaded};
use crate::progress::{Progress, ScanStatus, Step};
use crate::prompt_box::PromptBox;
use crate::scan_source::{OpenedScan, ScanOpener, ScanSource, open_scan};
use crate::scan_view::ScanView;
use crate::share_link::{ShareLink, design_fragment, open_fragment, share};
use crate::sketch_pad::SketchPad;
use crate::slot_toggles::SlotToggles;
use crate::startup::Startup;
use crate::stopwatch::Stopwatch;
use crate::units::Units;

/// The device chosen at start-up, once it is ready (waiting for it while it is tested).
async fn start_up_device(startup: Option<RwSignal<Startup>>) -> Result<Device, String> {
    let Some(startup) = startup else {
        return Ok(Device::flex());
    };
    loop {
        match startup.get_untracked() {
            Startup::Ready { device, .. } => return Ok(device.device),
            Startup::Failed { .. } => return Ok(Device::flex()),
            Startup::Pending => yield_to_browser().await,
        }
    }
}

/// Opens `source`, loads the network and predicts the scan's pattern, timing each step on `watch`.
async fn load(
    source: &ScanSource,
    progress: RwSignal<Progress>,
    startup: Option<RwSignal<Startup>>,
    watch: &Stopwatch,
) -> Result<
    (
        OpenedScan,
        Result<(Rc<Network>, Rc<EncodedScan>, PredictedPattern), String>,
    ),
    String,
> {
    let scan = open_scan(source, progress, watch).await?;
    progress.set(Progress::Working(Step::Predicting));
    yield_to_browser().await;
    let predicted = async {
        let device = start_up_device(startup).await?;
        if !network_loaded() {
            progress.set(Progress::Working(Step::LoadingWeights));
            yield_to_browser().await;
        }
        let network = network(&device).await?;
        watch.lap("wait for device and weights");
        progress.set(Progress::Working(Step::Predicting));
        let (encoded, prediction) = network.predict(&scan, watch).await?;
        Ok((network, encoded, prediction))
    }
    .await;
    Ok((scan, predicted))
}

/// What the message line says about a design opened from a link.
const RESTORED_NOTICE: &str = "This design was opened from a link, without its scan: the network \
cannot predict again, so switching panels only shows or hides the saved ones. Open the scan to \
predict anew.";

/// The editor below the app's header.
#[component]
pub fn Editor() -> impl IntoView {
    let progress = RwSignal::new(Progress::Idle);
    let message = RwSignal::new(None::<Message>);
    let state = RwSignal::new_local(EditorState::default());
    let selected = RwSignal::new(None::<String>);
    let sketch_slot = RwSignal::new(0usize);
    let startup = use_context::<RwSignal<Startup>>();
    let link = RwSignal::new(String::new());
    let written = StoredValue::new(None::<String>);
    let units = RwSignal::new(Units::Cm);
    let seam = RwSignal::new(true);

    let on_open = Callback::new(move |source: ScanSource| {
        let ticket = state
            .try_update_untracked(EditorState::begin_open)
            .unwrap_or_default();
        message.set(None);
        leptos::task::spawn_local(async move {
            let watch = Stopwatch::start("prediction");
            let result = load(&source, progress, startup, &watch).await;
            if !state.with_untracked(|s| s.is_latest_open(ticket)) {
                return;
            }
            match result {
                Ok((opened, Ok((network, scan_code, prediction)))) => {
                    let summary = format!(
                        "{}: {} panels predicted from {} points.",
                        opened.name,
                        prediction.pattern.panels.len(),
                        opened.points.len()
                    );
                    state.update(|s| s.open(opened, network, scan_code, prediction));
                    selected.set(None);
                    progress.set(Progress::Ready(summary));
                    after_paint().await;
                    watch.lap("draw");
                    watch.finish();
                }
                Ok((opened, Err(why))) => {
                    progress.set(Progress::Ready(format!(
                        "{}: {} points.",
                        opened.name,
                        opened.points.len()
                    )));
                    state.update(|s| s.open_without_design(opened));
                    message.set(Some(Message::notice(why)));
                }
                Err(why) => {
                    progress.set(Progress::Failed);
                    message.set(Some(Message::error(why)));
                }
            }
        });
    });

    let restore = move |fragment: String| {
        if written.get_value().as_deref() == Some(fragment.as_str()) {
            return;
        }
        match open_fragment(&fragment) {
            Ok(design) => {
                let summary = format!(
                    "{}: {} panels, opened from a link.",
                    design.source,
                    design.pattern.panels.len()
                );
                written.set_value(Some(fragment));
                selected.set(None);
                state.update(|s| s.restore(design));
                progress.set(Progress::Ready(summary));
                message.set(Some(Message::notice(RESTORED_NOTICE)));
            }
            Err(why) => message.set(Some(Message::error(why))),
        }
    };
    if let Some(fragment) = design_fragment() {
        restore(fragment);
    }
    let hash_changes = window_event_listener(ev::hashchange, move |_| {
        if let Some(fragment) = design_fragment() {
            restore(fragment);
        }
    });
    on_cleanup(move || hash_changes.remove());
    let on_copy = Callback::new(move |()| {
        let Some(design) = state.with_untracked(|s| s.design().cloned()) else {
            return;
        };
        // The browser reports the new fragment later, as a hashchange to be ignored.
        match share(&design) {
            Ok((fragment, url)) => {
                written.set_value(Some(fragment));
                link.set(url);
            }
            Err(why) => message.set(Some(Message::error(why))),
        }
    });

    let instruction = Memo::new(move |_| state.with(EditorState::instruction));
    let shown = Memo::new(move |_| state.with(EditorState::shown));
    Effect::new(move |previous: Option<Option<Instruction>>| {
        let current = instruction.get();
        if let (Some(Some(before)), Some(now)) = (&previous, &current)
            && before != now
        {
            repredict(state, progress, message, now.clone());
        }
        current
    });
    // The device changed under an open design (the GPU was lost): the scan is encoded again on
    // the new device and decoded under the instruction as it stands.
    Effect::new(move |previous: Option<&'static str>| {
        let backend = startup.map_or("", |s| s.with(Startup::backend_name));
        if previous == Some("webgpu") && backend == "cpu" {
            leptos::task::spawn_local(async move {
                forget_network();
                match reencode(state, progress, startup).await {
                    Ok(true) => {
                        if let Some(now) = state.with_untracked(EditorState::instruction) {
                            repredict(state, progress, message, now);
                        }
                    }
                    Ok(false) => {}
                    Err(why) => {
                        progress.set(Progress::Failed);
                        message.set(Some(Message::error(why)));
                    }
                }
            });
        }
        backend
    });
    let on_edit = Callback::new(move |edit: Edit| {
        state.update(|s| s.edit(edit));
    });
    let can_undo = Signal::derive(move || state.with(EditorState::can_undo));
    let can_redo = Signal::derive(move || state.with(EditorState::can_redo));
    let on_undo = Callback::new(move |()| state.update(EditorState::undo));
    let on_redo = Callback::new(move |()| state.update(EditorState::redo));
    let enabled = Signal::derive(move || state.with(|s| s.design().is_some()));
    let png_dpi = RwSignal::new(DEFAULT_DPI);
    let settings = Signal::derive(move || ExportSettings {
        units: units.get(),
        seam_allowance_cm: if seam.get() {
            DEFAULT_SEAM_ALLOWANCE_CM
        } else {
            0.0
        },
        png_dpi: png_dpi.get(),
    });
    let stem = Signal::derive(move || {
        state.with(|s| s.design().map(|d| file_stem(&d.source)).unwrap_or_default())
    });
    Effect::new(move |_| {
        let slot = selected
            .get()
            .and_then(|name| shown.with_untracked(|s| s.as_ref().and_then(|s| s.slot_of(&name))));
        if let Some(slot) = slot {
            sketch_slot.set(slot);
        }
    });

    let points = Signal::derive(move || {
        state.with(|s| s.scan().map(|s| Arc::clone(&s.points)).unwrap_or_default())
    });
    let outlines = Signal::derive(move || {
        shown.with(|s| {
            s.as_ref()
                .map(|s| placed_outlines(&s.pattern, |name| s.slot_of(name)))
                .unwrap_or_default()
        })
    });
    let notes = move || {
        state
            .with(|s| s.scan().map(|s| s.notes.clone()))
            .unwrap_or_default()
            .into_iter()
            .map(|note| view! { <li>{note}</li> })
            .collect_view()
    };

    view! {
        <section class="editor">
            <ScanOpener on_open=on_open />
            <ScanStatus progress=progress />
            <MessageLine message=message />
            <ul id="scan-notes" class="notes">{notes}</ul>
            <div class="workspace">
                <div class="side">
                    <ScanView points=points outlines=outlines />
                    <HistoryButtons can_undo=can_undo can_redo=can_redo on_undo=on_undo on_redo=on_redo />
                    <PromptBox enabled=enabled on_edit=on_edit />
                    <SlotToggles instruction=instruction on_edit=on_edit />
                    <SketchPad enabled=enabled chosen=sketch_slot on_edit=on_edit />
                    <ShareLink enabled=enabled link=link on_copy=on_copy />
                    <ExportButtons shown=Signal::from(shown) settings=settings png_dpi=png_dpi stem=stem message=message />
                </div>
                <div class="main">
                    <PatternView shown=Signal::from(shown) selected=selected units=units seam=seam />
                </div>
            </div>
        </section>
    }
}

/// Decodes the open scan again under `instruction`; only the latest re-prediction lands.
fn repredict(
    state: RwSignal<EditorState, LocalStorage>,
    progress: RwSignal<Progress>,
    message: RwSignal<Option<Message>>,
    instruction: Instruction,
) {
    let run = state
        .try_update_untracked(|s| s.begin_reprediction(instruction))
        .flatten();
    leptos::task::spawn_local(async move {
        let Some(run) = run else {
            return;
        };
        let watch = Stopwatch::start("edit");
        progress.set(Progress::Working(Step::Predicting));
        yield_to_browser().await;
        let result = run
            .network
            .repredict(&run.scan, &run.instruction, &watch)
            .await;
        if !state.with_untracked(|s| s.is_latest_reprediction(run.ticket)) {
            return;
        }
        match result {
            Ok(prediction) => {
                let summary = format!(
                    "{} panels predicted under the edited instruction.",
                    prediction.pattern.panels.len()
                );
                state.update(|s| s.repredicted(prediction));
                progress.set(Progress::Ready(summary));
                after_paint().await;
                watch.lap("draw");
                watch.finish();
            }
            Err(why) => {
                progress.set(Progress::Failed);
                message.set(Some(Message::error(why)));
            }
        }
    });
}

/// Encodes the open scan again on the start-up device, keeping the design; false when no scan
/// with a design is open.
async fn reencode(
    state: RwSignal<EditorState, LocalStorage>,
    progress: RwSignal<Progress>,
    startup: Option<RwSignal<Startup>>,
) -> Result<bool, String> {
    let Some(scan) = state.with_untracked(|s| s.design().and(s.scan().cloned())) else {
        return Ok(false);
    };
    let watch = Stopwatch::start("re-encode");
    progress.set(Progress::Working(Step::LoadingWeights));
    let device = start_up_device(startup).await?;
    let network = network(&device).await?;
    let (encoded, _) = network.predict(&scan, &watch).await?;
    watch.finish();
    state.update_untracked(|s| {
        if s.scan() == Some(&scan) {
            s.reencoded(network, encoded);
        }
    });
    Ok(true)
}

/// A file name stem from a design's source: letters, digits, `-` and `_` kept, the rest `_`.
fn file_stem(source: &str) -> String {
    let base = source.rsplit(['/', '\\']).next().unwrap_or(source);
    let base = base.split('.').next().unwrap_or(base);
    let stem: String = base
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if stem.is_empty() {
        "pattern".to_string()
    } else {
        stem
    }
}
