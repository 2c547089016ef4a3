//! The sketch pad: draw a panel's silhouette for a chosen slot; it becomes that slot's prompt.

use design::Edit;
use leptos::html::Canvas;
use leptos::prelude::*;
use pattern::classes::{PANEL_CLASS_COUNT, slot_display_name};
use predict::strokes_from_polyline;
use wasm_bindgen::JsCast;

/// The canvas's drawing size in pixels (it is square).
const PAD_PIXELS: f64 = 220.0;

/// The slot picker, the canvas (`#sketch-canvas`) and the buttons that use or clear a sketch.
#[component]
pub fn SketchPad(
    enabled: Signal<bool>,
    chosen: RwSignal<usize>,
    on_edit: Callback<Edit>,
) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    // The drawing: strokes of points in the pad's unit box, y up.
    let strokes = RwSignal::new(Vec::<Vec<[f32; 2]>>::new());
    let drawing = RwSignal::new(false);
    Effect::new(move |_| {
        let strokes = strokes.get();
        if let Some(canvas) = canvas.get() {
            draw(&canvas, &strokes);
        }
    });
    let point_of = move |ev: &web_sys::PointerEvent| {
        let el = canvas.get_untracked()?;
        let rect = el.get_bounding_client_rect();
        if rect.width() <= 0.0 || rect.height() <= 0.0 {
            return None;
        }
        let x = (ev.client_x() as f64 - rect.left()) / rect.width();
        let y = 1.0 - (ev.client_y() as f64 - rect.top()) / rect.height();
        Some([x.clamp(0.0, 1.0) as f32, y.clamp(0.0, 1.0) as f32])
    };
    let on_down = move |ev: web_sys::PointerEvent| {
        if let Some(target) = ev
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        {
            let _ = target.set_pointer_capture(ev.pointer_id());
        }
        if let Some(p) = point_of(&ev) {
            drawing.set(true);
            strokes.update(|s| s.push(vec![p]));
        }
    };
    let on_move = move |ev: web_sys::PointerEvent| {
        if drawing.get_untracked()
            && let Some(p) = point_of(&ev)
        {
            strokes.update(|s| {
                if let Some(last) = s.last_mut() {
                    last.push(p);
                }
            });
        }
    };
    let steps = move || {
        let points: Vec<[f32; 2]> = strokes.get().concat();
        strokes_from_polyline(&points)
    };
    let use_sketch = move |_| {
        if let Some(steps) = steps() {
            on_edit.run(Edit::Sketch {
                slot: chosen.get_untracked(),
                strokes: steps,
            });
            strokes.set(Vec::new());
        }
    };
    let options = (0..PANEL_CLASS_COUNT)
        .map(|s| {
            view! {
                <option value=s selected=move || chosen.get() == s>
                    {slot_display_name(s).unwrap_or("slot")}
                </option>
            }
        })
        .collect_view();
    view! {
        <fieldset class="sketch-pad">
            <legend>"Sketch a panel"</legend>
            <label>
                "Slot "
                <select
                    id="sketch-slot"
                    prop:value=move || chosen.get().to_string()
                    on:change=move |ev| {
                        if let Ok(s) = event_target_value(&ev).parse() {
                            chosen.set(s);
                        }
                    }
                >
                    {options}
                </select>
            </label>
            <canvas
                id="sketch-canvas"
                node_ref=canvas
                width=PAD_PIXELS
                height=PAD_PIXELS
                data-points=move || point_count(&strokes.get())
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=move |_| drawing.set(false)
                on:pointercancel=move |_| drawing.set(false)
            ></canvas>
            <div class="sketch-buttons">
                <button id="sketch-apply" prop:disabled=move || !enabled.get() || steps().is_none() on:click=use_sketch>
                    "Use sketch"
                </button>
                <button id="sketch-erase" on:click=move |_| strokes.set(Vec::new())>"Erase"</button>
                <button
                    id="sketch-clear"
                    prop:disabled=move || !enabled.get()
                    on:click=move |_| on_edit.run(Edit::ClearSketch { slot: chosen.get_untracked() })
                >
                    "Back to text prompt"
                </button>
            </div>
        </fieldset>
    }
}

/// The number of points drawn.
fn point_count(strokes: &[Vec<[f32; 2]>]) -> usize {
    strokes.iter().map(Vec::len).sum()
}

fn draw(canvas: &web_sys::HtmlCanvasElement, strokes: &[Vec<[f32; 2]>]) {
    let Some(context) = crate::browser::context_2d(canvas) else {
        return;
    };
    let (w, h) = (canvas.width() as f64, canvas.height() as f64);
    context.clear_rect(0.0, 0.0, w, h);
    context.set_line_width(2.5);
    context.set_stroke_style_str("#2f4858");
    for stroke in strokes {
        context.begin_path();
        for (i, p) in stroke.iter().enumerate() {
            let (x, y) = (p[0] as f64 * w, (1.0 - p[1] as f64) * h);
            if i == 0 {
                context.move_to(x, y);
            } else {
                context.line_to(x, y);
            }
        }
        context.stroke();
    }
}
