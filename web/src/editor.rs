//! The editor: open a scan, see it in 3D with its predicted pattern, and personalize the design.

use std::sync::Arc;

use design::{Edit, Instruction, SlottedPattern};
use leptos::ev;
use leptos::prelude::*;
use pattern::export::png::DEFAULT_DPI;
use pattern::export::seam::DEFAULT_SEAM_ALLOWANCE_CM;
use scan_import::FrameChoice;

use crate::browser::{after_paint, next_frame, yield_to_browser};
use crate::editor_state::EditorState;
use crate::export_buttons::{ExportButtons, ExportSettings};
use crate::frame_controls::FrameControls;
use crate::history_buttons::HistoryButtons;
use crate::message::{Message, MessageLine};
use crate::network_client::{network_client, next_reply};
use crate::pattern_view::PatternView;
use crate::placed_outlines::placed_outlines;
use crate::progress::{Progress, ScanStatus, Step};
use crate::prompt_box::PromptBox;
use crate::scan_source::{OpenedScan, ScanOpener, ScanSource, scan_bytes};
use crate::scan_view::ScanView;
use crate::share_link::{ShareLink, design_fragment, open_fragment, share};
use crate::sketch_pad::SketchPad;
use crate::slot_toggles::SlotToggles;
use crate::stopwatch::{Stopwatch, timed};
use crate::task_later::one_task_later;
use crate::units::Units;
use crate::worker_protocol::{ComputeStatus, FromWorker, ToWorker, points_from_bytes};

/// The step the page records for the time between its own steps and the worker's: posting the
/// request and its reply, and waiting for the worker's turn.
const HANDOVER: &str = "worker hand-over";

/// Opens `source` and has the network worker read it in the frame `choice` leaves to assume,
/// sample and predict it, timing each step on `watch`: the scan (or why it could not be
/// opened) and its pattern (or why there is none).
async fn load(
    source: &ScanSource,
    choice: &FrameChoice,
    progress: RwSignal<Progress>,
    watch: &Stopwatch,
) -> Result<(OpenedScan, Result<SlottedPattern, String>), String> {
    let bytes = scan_bytes(source, progress, watch).await?;
    let client = network_client()?;
    let id = client.next_id();
    let request = ToWorker::Open {
        id,
        frame: choice.clone(),
    };
    let mut replies = client.request(id, &request, Some(&bytes));
    let mut opened = None;
    while let Some((reply, bytes)) = next_reply(&mut replies).await {
        match reply {
            FromWorker::Step { step, .. } => progress.set(Progress::Working(step)),
            FromWorker::Sampled { notes, frame, .. } => {
                let points = points_from_bytes(&bytes.unwrap_or_default());
                opened = Some(OpenedScan::new(
                    source,
                    choice.clone(),
                    points,
                    notes,
                    frame,
                ));
            }
            FromWorker::Predicted { pattern, laps, .. } => {
                watch.absorb(&laps, HANDOVER);
                let scan = opened.ok_or("the worker predicted a scan it never sampled")?;
                return Ok((scan, pattern.slotted()));
            }
            FromWorker::Failed { message, .. } => {
                return match opened {
                    Some(scan) => Ok((scan, Err(message))),
                    None => Err(format!("Could not open {}: {message}.", source.name())),
                };
            }
            FromWorker::Loaded | FromWorker::Status(_) => {}
        }
    }
    Err("the network worker stopped answering".into())
}

/// The open scan's pattern under `instruction`, decoded again by the network worker.
async fn predict_again(
    instruction: &Instruction,
    watch: &Stopwatch,
) -> Result<SlottedPattern, String> {
    let client = network_client()?;
    let id = client.next_id();
    let request = ToWorker::Repredict {
        id,
        instruction: instruction.clone(),
    };
    let mut replies = client.request(id, &request, None);
    while let Some((reply, _)) = next_reply(&mut replies).await {
        match reply {
            FromWorker::Predicted { pattern, laps, .. } => {
                watch.absorb(&laps, HANDOVER);
                return pattern.slotted();
            }
            FromWorker::Failed { message, .. } => return Err(message),
            _ => {}
        }
    }
    Err("the network worker stopped answering".into())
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
    let compute = use_context::<RwSignal<ComputeStatus>>();
    let link = RwSignal::new(String::new());
    let written = StoredValue::new(None::<String>);
    let units = RwSignal::new(Units::Cm);
    let seam = RwSignal::new(true);

    let open_in = Callback::new(move |(source, choice): (ScanSource, FrameChoice)| {
        let ticket = state
            .try_update_untracked(EditorState::begin_open)
            .unwrap_or_default();
        message.set(None);
        leptos::task::spawn_local(async move {
            let watch = Stopwatch::start("prediction");
            let result = load(&source, &choice, progress, &watch).await;
            if !state.with_untracked(|s| s.is_latest_open(ticket)) {
                return;
            }
            match result {
                Ok((opened, Ok(prediction))) => {
                    let summary = format!(
                        "{}: {} panels predicted from {} points.",
                        opened.name,
                        prediction.pattern.panels.len(),
                        opened.points.len()
                    );
                    state.update(|s| s.open(opened, prediction));
                    selected.set(None);
                    progress.set(Progress::Ready(summary));
                    draw_laps(&watch).await;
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
    // A new scan is read in the frame the reader assumes; a frame change reads the open one again.
    let on_open =
        Callback::new(move |source: ScanSource| open_in.run((source, FrameChoice::default())));
    let on_frame = Callback::new(move |choice: FrameChoice| {
        if let Some(source) = state.with_untracked(|s| s.scan().map(|s| s.source.clone())) {
            open_in.run((source, choice));
        }
    });
    let frame = Signal::derive(move || {
        state.with(|s| s.scan().map(|s| (s.frame.clone(), s.choice.clone())))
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
    // The device changed under an open design (the GPU was lost): the worker encodes the scan
    // again on the new device, and the pattern is decoded under the instruction as it stands.
    Effect::new(move |previous: Option<String>| {
        let backend = compute
            .map(|c| c.with(|c| c.backend.clone()))
            .unwrap_or_default();
        if previous.as_deref() == Some("webgpu")
            && backend == "cpu"
            && let Some(now) = state.with_untracked(EditorState::instruction)
        {
            repredict(state, progress, message, now);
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

    // The controls beside the pattern follow it one task later (see `task_later`).
    let instruction_beside = one_task_later(instruction);
    let shown_beside = one_task_later(shown);
    // The chosen slot's panel as shown, the sketch pad's guide.
    let sketch_guide = Signal::derive(move || {
        let slot = sketch_slot.get();
        shown_beside.with(|s| {
            let s = s.as_ref()?;
            let (name, _) = s.panel_slots.iter().find(|(_, at)| *at == slot)?;
            s.pattern.panels.get(name).map(|panel| panel.flatten(0.1))
        })
    });
    let points = Signal::derive(move || {
        state.with(|s| s.scan().map(|s| Arc::clone(&s.points)).unwrap_or_default())
    });
    let outlines = Signal::derive(move || {
        shown.with(|s| {
            s.as_ref()
                .map(|s| {
                    timed("draw:placed outlines", || {
                        placed_outlines(&s.pattern, |name| s.slot_of(name))
                    })
                })
                .unwrap_or_default()
        })
    });
    // A memo, so that an edit (the same scan) does not build the list again.
    let scan_notes = Memo::new(move |_| {
        state
            .with(|s| s.scan().map(|s| s.notes.clone()))
            .unwrap_or_default()
    });
    let notes = move || {
        scan_notes
            .get()
            .into_iter()
            .map(|note| view! { <li>{note}</li> })
            .collect_view()
    };

    view! {
        <section class="editor">
            <ScanOpener on_open=on_open />
            <ScanStatus progress=progress />
            <MessageLine message=message />
            <FrameControls frame=frame on_change=on_frame />
            <ul id="scan-notes" class="notes">{notes}</ul>
            <div class="workspace">
                <div class="side">
                    <ScanView points=points outlines=outlines />
                    <HistoryButtons can_undo=can_undo can_redo=can_redo on_undo=on_undo on_redo=on_redo />
                    <PromptBox enabled=enabled on_edit=on_edit />
                    <SlotToggles instruction=instruction_beside on_edit=on_edit />
                    <SketchPad enabled=enabled chosen=sketch_slot guide=sketch_guide on_edit=on_edit />
                    <ShareLink enabled=enabled link=link on_copy=on_copy />
                    <ExportButtons shown=shown_beside settings=settings png_dpi=png_dpi stem=stem message=message />
                </div>
                <div class="main">
                    <PatternView shown=Signal::from(shown) selected=selected units=units seam=seam />
                </div>
            </div>
        </section>
    }
}

/// Times the drawing of a new pattern: the page's own work (its reactive updates and DOM
/// changes, which run before the next task) and then the browser's (style, layout, paint).
async fn draw_laps(watch: &Stopwatch) {
    // The frame is asked for before the page yields: when the browser draws a frame between
    // this task and the next (the new pattern in it), a frame asked for only then is the one
    // after, and the clock ran on for a frame with the pattern already on screen.
    let frame = next_frame();
    yield_to_browser().await;
    watch.lap("render");
    after_paint(frame).await;
    watch.lap("paint");
}

/// Decodes the open scan again under `instruction`, only the latest re-prediction landing; or,
/// when it is the design's first instruction, shows the first prediction again.
fn repredict(
    state: RwSignal<EditorState, LocalStorage>,
    progress: RwSignal<Progress>,
    message: RwSignal<Option<Message>>,
    instruction: Instruction,
) {
    if state.with_untracked(|s| s.shows_first_prediction(&instruction)) {
        // Shown after the browser has drawn the working state, as a decoding would be; unless
        // another edit came meanwhile.
        // Timed as an edit (`pt:edit`, its step `recall`), as the benchmark reads every edit.
        progress.set(Progress::Working(Step::Predicting));
        leptos::task::spawn_local(async move {
            let watch = Stopwatch::start("edit");
            yield_to_browser().await;
            if state.with_untracked(|s| s.instruction().as_ref() == Some(&instruction)) {
                state.update(|s| {
                    s.restore_first(&instruction);
                });
                watch.lap("recall");
                progress.set(Progress::Ready(
                    "The first prediction, shown again: the design is back to its first \
                     instruction."
                        .into(),
                ));
                draw_laps(&watch).await;
                watch.finish();
            }
        });
        return;
    }
    let run = state
        .try_update_untracked(|s| s.begin_reprediction(instruction))
        .flatten();
    leptos::task::spawn_local(async move {
        let Some(run) = run else {
            return;
        };
        let watch = Stopwatch::start("edit");
        progress.set(Progress::Working(Step::Predicting));
        let result = predict_again(&run.instruction, &watch).await;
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
                draw_laps(&watch).await;
                watch.finish();
            }
            Err(why) => {
                progress.set(Progress::Failed);
                message.set(Some(Message::error(why)));
            }
        }
    });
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
