//! The sketch pad: draw a panel's silhouette for a chosen slot; it becomes that slot's prompt.
//! The slot's current panel shows faintly as a guide, at a scale that leaves room round it, and
//! the drawing is read in the guide's cm: drawn larger than the guide, the panel grows.

use design::Edit;
use kurbo::{Point, Rect};
use leptos::html::Canvas;
use leptos::prelude::*;
use pattern::classes::{PANEL_CLASS_COUNT, slot_display_name};
use pattern::geometry::points_bounds;
use predict::{closed_drawing, drawn_sketch, joined_strokes, strokes_from_polyline};
use wasm_bindgen::JsCast;

/// The canvas's drawing size in pixels (it is square).
const PAD_PIXELS: f64 = 220.0;

/// The share of the pad's side that the guide's larger side takes.
const GUIDE_SHARE: f64 = 0.6;

/// Where the pad's unit box (x right, y up, 0 to 1) lies in the guide panel's frame: the pad's
/// centre on the guide's box centre, the pad [`Self::cm_across`] cm wide.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PadFrame {
    /// The guide's bounding-box centre, cm.
    centre: Point,
    /// The pad's side, cm.
    cm_across: f64,
}

impl PadFrame {
    /// The frame that shows `guide` (an outline in cm) at [`GUIDE_SHARE`] of the pad.
    fn showing(guide: &[Point]) -> Option<PadFrame> {
        let r: Rect = points_bounds(guide);
        let extent = r.width().max(r.height());
        (guide.len() >= 3 && extent.is_finite() && extent > 1e-6).then(|| PadFrame {
            centre: r.center(),
            cm_across: extent / GUIDE_SHARE,
        })
    }

    /// A pad point (unit box, y up) in cm.
    fn to_cm(self, p: [f32; 2]) -> [f32; 2] {
        let at = |v: f32, c: f64| (c + (f64::from(v) - 0.5) * self.cm_across) as f32;
        [at(p[0], self.centre.x), at(p[1], self.centre.y)]
    }

    /// A point in cm on the pad (unit box, y up).
    fn to_pad(self, p: Point) -> [f64; 2] {
        [
            0.5 + (p.x - self.centre.x) / self.cm_across,
            0.5 + (p.y - self.centre.y) / self.cm_across,
        ]
    }
}

/// The slot picker, the canvas (`#sketch-canvas`, over the faint `guide`: the chosen slot's
/// panel in cm in its own frame, when the pattern has one) and the buttons that use or clear a
/// sketch.
#[component]
pub fn SketchPad(
    enabled: Signal<bool>,
    chosen: RwSignal<usize>,
    guide: Signal<Option<Vec<Point>>>,
    on_edit: Callback<Edit>,
) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    // The drawing: strokes of points in the pad's unit box, y up; read through the guide's frame
    // when it is used, so what counts is where the strokes lie over the guide shown.
    let strokes = RwSignal::new(Vec::<Vec<[f32; 2]>>::new());
    let drawing = RwSignal::new(false);
    let frame = Memo::new(move |_| guide.with(|g| g.as_deref().and_then(PadFrame::showing)));
    // The guide on the pad (unit box, y up).
    let guide_on_pad = Memo::new(move |_| {
        let frame = frame.get()?;
        guide.with(|g| {
            g.as_ref()
                .map(|g| g.iter().map(|p| frame.to_pad(*p)).collect::<Vec<_>>())
        })
    });
    Effect::new(move |_| {
        let strokes = strokes.get();
        if let Some(canvas) = canvas.get() {
            guide_on_pad.with(|g| draw(&canvas, g.as_deref(), &strokes));
        }
    });
    // The guide for scripts and tests: its points as fractions of the canvas, y down.
    let guide_data = move || {
        guide_on_pad.with(|g| {
            g.as_ref()
                .map(|g| {
                    let points: Vec<String> = g
                        .iter()
                        .map(|p| format!("[{:.4},{:.4}]", p[0], 1.0 - p[1]))
                        .collect();
                    format!("[{}]", points.join(","))
                })
                .unwrap_or_default()
        })
    };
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
    // The sketch: in the guide's cm when there is a guide, else its shape only.
    let sketch = move || {
        let points = joined_strokes(&strokes.get());
        match frame.get() {
            Some(frame) => {
                let cm: Vec<[f32; 2]> = points.iter().map(|p| frame.to_cm(*p)).collect();
                drawn_sketch(&cm).map(|s| (s.steps, s.frame))
            }
            None => strokes_from_polyline(&closed_drawing(&points)).map(|steps| (steps, None)),
        }
    };
    let use_sketch = move |_| {
        if let Some((steps, drawn_at)) = sketch() {
            on_edit.run(Edit::Sketch {
                slot: chosen.get_untracked(),
                strokes: steps,
                frame: drawn_at,
            });
            strokes.set(Vec::new());
        }
    };
    let hint = move || match frame.get() {
        Some(frame) => format!(
            "Draw over the faint outline: the pad is {:.0} cm across, so a larger drawing makes a larger panel.",
            frame.cm_across
        ),
        None => "No panel in this slot yet: the sketch gives the shape, the network the size."
            .to_string(),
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
                data-guide=guide_data
                data-cm-across=move || frame.get().map(|f| format!("{:.2}", f.cm_across)).unwrap_or_default()
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=move |_| drawing.set(false)
                on:pointercancel=move |_| drawing.set(false)
            ></canvas>
            <p id="sketch-hint" class="hint">{hint}</p>
            <div class="sketch-buttons">
                <button id="sketch-apply" prop:disabled=move || !enabled.get() || sketch().is_none() on:click=use_sketch>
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

/// Draws the faint guide (pad unit box, y up), then the strokes over it.
fn draw(
    canvas: &web_sys::HtmlCanvasElement,
    guide: Option<&[[f64; 2]]>,
    strokes: &[Vec<[f32; 2]>],
) {
    let Some(context) = crate::browser::context_2d(canvas) else {
        return;
    };
    let (w, h) = (canvas.width() as f64, canvas.height() as f64);
    context.clear_rect(0.0, 0.0, w, h);
    if let Some(guide) = guide {
        context.set_line_width(1.5);
        context.set_stroke_style_str("#c3ccd3");
        context.begin_path();
        for (i, p) in guide.iter().enumerate() {
            let (x, y) = (p[0] * w, (1.0 - p[1]) * h);
            if i == 0 {
                context.move_to(x, y);
            } else {
                context.line_to(x, y);
            }
        }
        context.close_path();
        context.stroke();
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn the_pad_shows_the_guide_at_its_share_and_reads_points_in_its_cm() {
        // A 30 x 60 cm panel centred at (10, -5): the pad is 60 / 0.6 = 100 cm across.
        let guide = [(-5.0, -35.0), (25.0, -35.0), (25.0, 25.0), (-5.0, 25.0)]
            .map(|(x, y)| Point::new(x, y));
        let frame = PadFrame::showing(&guide).unwrap();
        assert_eq!(frame.cm_across, 100.0);
        let [x, y] = frame.to_pad(guide[0]);
        assert!(
            (x - 0.35).abs() < 1e-12 && (y - 0.2).abs() < 1e-12,
            "{x} {y}"
        );
        assert_eq!(frame.to_cm([0.5, 0.5]), [10.0, -5.0]);
        assert_eq!(frame.to_cm([1.0, 0.0]), [60.0, -55.0]);
        assert!(PadFrame::showing(&guide[..2]).is_none());
    }
}
