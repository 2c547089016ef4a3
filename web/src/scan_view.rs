//! The 3D view: the scan's points and the panels' placement, drawn on a canvas; drag to orbit,
//! the wheel to zoom.

use std::sync::Arc;

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::{Clamped, JsCast};
use web_sys::ImageData;

use crate::orbit::{Framing, Orbit};
use crate::palette::slot_colour;
use crate::placed_outlines::PlacedOutline;
use crate::point_raster::raster_points;
use crate::stopwatch::timed;

/// Shades of the points, far to near (`#b9c1c6` to `#485963`).
const DEPTH_SHADES: [[u8; 3]; 6] = [
    [0xb9, 0xc1, 0xc6],
    [0xa3, 0xad, 0xb3],
    [0x8c, 0x98, 0x9f],
    [0x75, 0x83, 0x8b],
    [0x5f, 0x6e, 0x77],
    [0x48, 0x59, 0x63],
];

/// The canvas with its orbit camera.
#[component]
pub fn ScanView(
    /// The scan's sampled points (cm).
    points: Signal<Arc<Vec<[f32; 3]>>>,
    /// The panels placed in 3D.
    outlines: Signal<Vec<PlacedOutline>>,
) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let orbit = RwSignal::new(Orbit::default());
    let drag = RwSignal::new(None::<(f64, f64)>);
    // The canvas is drawn in the next frame, once however many changes came before it: a new
    // pattern's elements are built in one task and the scan drawn in the frame's, so neither
    // blocks the page for long, and a drag draws once a frame.
    let frame_asked = StoredValue::new(false);
    Effect::new(move |_| {
        points.track();
        outlines.track();
        orbit.track();
        if frame_asked.get_value() {
            return;
        }
        frame_asked.set_value(true);
        request_animation_frame(move || {
            frame_asked.set_value(false);
            let inputs = (
                canvas.get_untracked(),
                points.try_get_untracked(),
                outlines.try_get_untracked(),
                orbit.try_get_untracked(),
            );
            if let (Some(canvas), Some(points), Some(outlines), Some(orbit)) = inputs {
                timed("draw:scan view", || {
                    draw(&canvas, &points, &outlines, orbit)
                });
            }
        });
    });
    let on_down = move |ev: web_sys::PointerEvent| {
        if let Some(target) = ev
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        {
            let _ = target.set_pointer_capture(ev.pointer_id());
        }
        drag.set(Some((ev.client_x() as f64, ev.client_y() as f64)));
    };
    let on_move = move |ev: web_sys::PointerEvent| {
        if let Some((x, y)) = drag.get_untracked() {
            let (nx, ny) = (ev.client_x() as f64, ev.client_y() as f64);
            orbit.update(|o| *o = o.dragged(nx - x, ny - y));
            drag.set(Some((nx, ny)));
        }
    };
    view! {
        <figure class="scan-view">
            <canvas
                id="scan-canvas"
                node_ref=canvas
                data-points=move || points.get().len()
                data-outlines=move || outlines.get().len()
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=move |_| drag.set(None)
                on:pointercancel=move |_| drag.set(None)
                on:wheel=move |ev: web_sys::WheelEvent| {
                    ev.prevent_default();
                    orbit.update(|o| *o = o.wheeled(ev.delta_y()));
                }
            ></canvas>
            <figcaption>"Drag to turn, scroll to zoom. Outlines show where each panel sits."</figcaption>
        </figure>
    }
}

fn draw(
    canvas: &web_sys::HtmlCanvasElement,
    points: &[[f32; 3]],
    outlines: &[PlacedOutline],
    orbit: Orbit,
) {
    let ratio = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
    let (width, height) = (
        (canvas.client_width() as f64 * ratio).max(1.0).floor(),
        (canvas.client_height() as f64 * ratio).max(1.0).floor(),
    );
    // Setting a canvas's size, even to the same, reallocates and clears it: only on a resize.
    if canvas.width() != width as u32 || canvas.height() != height as u32 {
        canvas.set_width(width as u32);
        canvas.set_height(height as u32);
    }
    let Some(context) = crate::browser::context_2d(canvas) else {
        return;
    };
    let to_f64 = |p: &[f32; 3]| p.map(f64::from);
    let framing = Framing::around(
        points
            .iter()
            .map(to_f64)
            .chain(outlines.iter().flat_map(|o| o.points.iter().copied())),
    );
    let mut projected: Vec<_> = points
        .iter()
        .map(|p| orbit.project(&framing, to_f64(p), width, height))
        .collect();
    projected.sort_by(|a, b| a.depth.total_cmp(&b.depth));
    // The points replace every pixel, clearing the last drawing with them.
    let raster = raster_points(
        &projected,
        width as usize,
        height as usize,
        2.0 * ratio,
        &DEPTH_SHADES,
    );
    match ImageData::new_with_u8_clamped_array_and_sh(
        Clamped(&raster.rgba),
        width as u32,
        height as u32,
    ) {
        Ok(image) => {
            let _ = context.put_image_data(&image, 0.0, 0.0);
        }
        Err(_) => context.clear_rect(0.0, 0.0, width, height),
    }
    context.set_line_width(2.0 * ratio);
    for outline in outlines {
        let colour = slot_colour(outline.slot);
        context.begin_path();
        for (i, p) in outline.points.iter().enumerate() {
            let q = orbit.project(&framing, *p, width, height);
            if i == 0 {
                context.move_to(q.x, q.y);
            } else {
                context.line_to(q.x, q.y);
            }
        }
        context.close_path();
        context.set_global_alpha(0.18);
        context.set_fill_style_str(colour);
        context.fill();
        context.set_global_alpha(1.0);
        context.set_stroke_style_str(colour);
        context.stroke();
    }
}
