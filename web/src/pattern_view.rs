//! The SVG pattern editor: the panels laid out and named, stitched edges numbered and coloured
//! alike on both sides, edge lengths on hover, zoom and pan, selection, units and seam allowance.

use design::SlottedPattern;
use kurbo::Rect;
use leptos::prelude::*;
use pattern::classes::slot_display_name;
use pattern::export::seam::DEFAULT_SEAM_ALLOWANCE_CM;
use wasm_bindgen::JsCast;

use crate::palette::slot_colour;
use crate::pattern_sheet::{Sheet, SheetEdge, SheetPanel, build_sheet};
use crate::stopwatch::timed;
use crate::units::Units;

/// Zoom step of the buttons and of one wheel notch (100 units).
const ZOOM_STEP: f64 = 1.25;

/// A pointer that moves less than this many pixels between press and release clicks.
const CLICK_SLOP_PX: f64 = 4.0;

/// A press that may become a pan: where it started and the view box then.
#[derive(Clone, Copy, Debug)]
struct Press {
    x: f64,
    y: f64,
    view: Rect,
    panned: bool,
}

/// The pattern editor for the shown pattern; `selected` is the selected panel's name, `units`
/// and `seam` the unit and seam-allowance switches.
#[component]
pub fn PatternView(
    shown: Signal<Option<SlottedPattern>>,
    selected: RwSignal<Option<String>>,
    units: RwSignal<Units>,
    seam: RwSignal<bool>,
) -> impl IntoView {
    let sheet = Memo::new(move |_| {
        shown.get().map(|p| {
            let allowance = if seam.get() {
                DEFAULT_SEAM_ALLOWANCE_CM
            } else {
                0.0
            };
            timed("draw:pattern sheet", || {
                build_sheet(&p.pattern, |name| p.slot_of(name), allowance)
            })
        })
    });
    let view_box = RwSignal::new(None::<Rect>);
    Effect::new(move |_| {
        sheet.track();
        view_box.set(None);
    });
    let current_view = move || {
        view_box
            .get()
            .or_else(|| sheet.get().map(|s| s.size))
            .unwrap_or(Rect::new(0.0, 0.0, 100.0, 60.0))
    };
    let press = RwSignal::new(None::<Press>);
    let hovered = RwSignal::new(None::<String>);
    let svg = NodeRef::<leptos::svg::Svg>::new();

    let zoom_by = move |factor: f64, at: Option<(f64, f64)>| {
        let view = current_view();
        let (cx, cy) = at.unwrap_or((view.center().x, view.center().y));
        let (w, h) = (view.width() / factor, view.height() / factor);
        let x0 = cx - (cx - view.x0) / factor;
        let y0 = cy - (cy - view.y0) / factor;
        view_box.set(Some(Rect::new(x0, y0, x0 + w, y0 + h)));
    };
    let units_per_pixel = move |view: Rect| {
        svg.get_untracked().map_or(1.0, |el| {
            let (cw, ch) = (el.client_width() as f64, el.client_height() as f64);
            let scale = (cw / view.width()).min(ch / view.height());
            if scale > 0.0 { 1.0 / scale } else { 1.0 }
        })
    };
    let to_sheet = move |client_x: f64, client_y: f64| {
        let el = svg.get_untracked()?;
        let view = current_view();
        let bounds = el.get_bounding_client_rect();
        let k = units_per_pixel(view);
        let x = view.center().x + (client_x - bounds.left() - bounds.width() / 2.0) * k;
        let y = view.center().y + (client_y - bounds.top() - bounds.height() / 2.0) * k;
        Some((x, y))
    };
    let on_wheel = move |ev: web_sys::WheelEvent| {
        ev.prevent_default();
        let factor = ZOOM_STEP.powf(-ev.delta_y() / 100.0);
        zoom_by(factor, to_sheet(ev.client_x() as f64, ev.client_y() as f64));
    };
    let on_down = move |ev: web_sys::PointerEvent| {
        press.set(Some(Press {
            x: ev.client_x() as f64,
            y: ev.client_y() as f64,
            view: current_view(),
            panned: false,
        }));
    };
    let on_move = move |ev: web_sys::PointerEvent| {
        let Some(mut p) = press.get_untracked() else {
            return;
        };
        let (dx, dy) = (ev.client_x() as f64 - p.x, ev.client_y() as f64 - p.y);
        if p.panned || dx.hypot(dy) > CLICK_SLOP_PX {
            let k = units_per_pixel(p.view);
            view_box.set(Some(p.view - kurbo::Vec2::new(dx * k, dy * k)));
            p.panned = true;
            press.set(Some(p));
        }
    };
    let on_click = move |ev: web_sys::MouseEvent| {
        let panned = press.get_untracked().is_some_and(|p| p.panned);
        press.set(None);
        if panned {
            return;
        }
        let name = ev
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
            .and_then(|el| el.closest("[data-panel]").ok().flatten())
            .and_then(|el| el.get_attribute("data-panel"));
        selected.set(name);
    };

    view! {
        <section class="pattern-editor" aria-label="Pattern editor">
            <div class="toolbar">
                <button id="zoom-in" title="Zoom in" on:click=move |_| zoom_by(ZOOM_STEP, None)>"+"</button>
                <button id="zoom-out" title="Zoom out" on:click=move |_| zoom_by(1.0 / ZOOM_STEP, None)>"−"</button>
                <button id="zoom-fit" title="Fit the sheet" on:click=move |_| view_box.set(None)>"Fit"</button>
                <label class="switch">
                    "Units "
                    <select
                        id="units"
                        on:change=move |ev| {
                            units.set(if event_target_value(&ev) == "in" { Units::Inch } else { Units::Cm })
                        }
                    >
                        <option value="cm" selected=move || units.get() == Units::Cm>"cm"</option>
                        <option value="in" selected=move || units.get() == Units::Inch>"inch"</option>
                    </select>
                </label>
                <label class="switch">
                    <input
                        id="seam-allowance"
                        type="checkbox"
                        prop:checked=move || seam.get()
                        on:change=move |ev| seam.set(event_target_checked(&ev))
                    />
                    {move || format!(" Seam allowance ({})", units.get().format(DEFAULT_SEAM_ALLOWANCE_CM))}
                </label>
            </div>
            <svg
                id="pattern-svg"
                node_ref=svg
                xmlns="http://www.w3.org/2000/svg"
                viewBox=move || {
                    let v = current_view();
                    format!("{:.2} {:.2} {:.2} {:.2}", v.x0, v.y0, v.width(), v.height())
                }
                data-panel-count=move || sheet.get().map_or(0, |s| s.panels.len())
                data-units=move || units.get().name()
                data-seam=move || seam.get().to_string()
                on:wheel=on_wheel
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerleave=move |_| press.set(None)
                on:click=on_click
            >
                {move || sheet.get().map(|s| draw_sheet(&s, units, selected, hovered))}
            </svg>
            <p id="edge-info" class="hint">
                {move || hovered.get().unwrap_or_else(|| "Point at an edge to see its length.".to_string())}
            </p>
            <PanelInfo shown=shown selected=selected />
            <StitchWarnings sheet=sheet units=units />
        </section>
    }
}

fn draw_sheet(
    sheet: &Sheet,
    units: RwSignal<Units>,
    selected: RwSignal<Option<String>>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView + use<> {
    let size = sheet.size;
    let panels = sheet
        .panels
        .iter()
        .map(|panel| draw_panel(panel, units, selected, hovered))
        .collect_view();
    let bar_y = size.y1 - 1.5;
    view! {
        <rect class="sheet" x=size.x0 y=size.y0 width=size.width() height=size.height()></rect>
        {panels}
        <g class="scale-bar">
            <line x1=2.0 y1=bar_y x2=move || 2.0 + units.get().scale_bar_cm() y2=bar_y></line>
            <text x=2.0 y=bar_y - 0.8 font-size="2.2">{move || units.get().format(units.get().scale_bar_cm())}</text>
        </g>
    }
}

fn draw_panel(
    panel: &SheetPanel,
    units: RwSignal<Units>,
    selected: RwSignal<Option<String>>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView + use<> {
    let name = panel.name.clone();
    let is_selected = {
        let name = name.clone();
        move || selected.get().as_deref() == Some(name.as_str())
    };
    let colour = slot_colour(panel.slot);
    let edges = panel
        .edges
        .iter()
        .map(|edge| draw_edge(&panel.name, edge, units, hovered))
        .collect_view();
    let marks = panel
        .edges
        .iter()
        .filter_map(|e| e.stitch.clone())
        .map(|m| {
            view! {
                <text class="stitch-number" x=m.at.x y=m.at.y font-size=m.size_cm fill=m.colour data-stitch=m.number>
                    {m.number}
                </text>
            }
        })
        .collect_view();
    view! {
        <g
            class="panel"
            class:selected=is_selected
            data-panel=name
            data-slot=panel.slot.map(|s| s.to_string()).unwrap_or_default()
        >
            {panel.cut_line.clone().map(|d| view! { <path class="cut-line" d=d></path> })}
            <path class="sewing-line" d=panel.sewing_line.clone() fill=colour></path>
            <path class="grainline" d=panel.grainline.clone()></path>
            {edges}
            {marks}
            <text class="panel-name" x=panel.label_at.x y=panel.label_at.y font-size=panel.label_size_cm>{panel.name.clone()}</text>
        </g>
    }
}

fn draw_edge(
    panel: &str,
    edge: &SheetEdge,
    units: RwSignal<Units>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView + use<> {
    let length = edge.length_cm;
    let label = format!("{panel} edge {}", edge.index + 1);
    let stitch = edge.stitch.as_ref().map(|m| m.number);
    let describe = move || {
        let mut text = format!("{label}: {}", units.get().format(length));
        if let Some(n) = stitch {
            text.push_str(&format!(", stitch {n}"));
        }
        text
    };
    let hover = describe.clone();
    let (stroke, class) = match &edge.stitch {
        Some(mark) => (mark.colour, "edge stitched"),
        None => ("none", "edge"),
    };
    view! {
        <path
            class=class
            d=edge.path.clone()
            stroke=stroke
            data-edge=edge.index
            data-length-cm=format!("{length:.2}")
            data-stitch=stitch.map(|n| n.to_string()).unwrap_or_default()
            on:pointerenter=move |_| hovered.set(Some(hover()))
            on:pointerleave=move |_| hovered.set(None)
        >
            <title>{describe}</title>
        </path>
    }
}

/// The selected panel: its name, slot and size.
#[component]
fn PanelInfo(
    shown: Signal<Option<SlottedPattern>>,
    selected: RwSignal<Option<String>>,
) -> impl IntoView {
    move || {
        let name = selected.get()?;
        let shown = shown.get()?;
        let panel = shown.pattern.panel(&name)?;
        let slot = shown
            .slot_of(&name)
            .and_then(slot_display_name)
            .unwrap_or("no slot");
        let text = format!(
            "{name} ({slot}): {} edges, {:.0} cm²",
            panel.edges.len(),
            panel.area()
        );
        Some(view! { <p id="panel-info" class="hint" data-panel=name>{text}</p> })
    }
}

/// Warnings for stitches whose two edges differ in length after truing, and the gathered
/// seams, which differ by design.
#[component]
fn StitchWarnings(sheet: Memo<Option<Sheet>>, units: RwSignal<Units>) -> impl IntoView {
    move || {
        let sheet = sheet.get()?;
        if sheet.mismatches.is_empty() {
            return None;
        }
        let u = units.get();
        let items = sheet
            .mismatches
            .iter()
            .map(|m| {
                let [a, b] = m
                    .sides
                    .clone()
                    .map(|s| format!("{} edge {}", s.panel, s.edge + 1));
                let number = m.stitch + 1;
                let gathered = m.is_gathered();
                let text = if gathered {
                    let (long, short) = if m.lengths_cm[0] >= m.lengths_cm[1] {
                        ((a, m.lengths_cm[0]), (b, m.lengths_cm[1]))
                    } else {
                        ((b, m.lengths_cm[1]), (a, m.lengths_cm[0]))
                    };
                    format!(
                        "Stitch {number}: {} ({}) is gathered into {} ({}).",
                        long.0,
                        u.format(long.1),
                        short.0,
                        u.format(short.1),
                    )
                } else {
                    format!(
                        "Stitch {number}: {a} ({}) and {b} ({}) differ by {}.",
                        u.format(m.lengths_cm[0]),
                        u.format(m.lengths_cm[1]),
                        u.format(m.difference_cm()),
                    )
                };
                view! { <li data-stitch=number data-gathered=gathered.to_string()>{text}</li> }
            })
            .collect_view();
        Some(view! { <ul id="stitch-warnings" class="warnings">{items}</ul> })
    }
}
