//! The SVG pattern editor: the panels laid out and named, stitched edges numbered and coloured
//! alike on both sides, edge lengths on hover, zoom and pan, selection, units and seam allowance.

use design::SlottedPattern;
use kurbo::Rect;
use leptos::prelude::*;
use pattern::classes::slot_display_name;
use pattern::export::seam::DEFAULT_SEAM_ALLOWANCE_CM;
use wasm_bindgen::JsCast;

use crate::palette::slot_colour;
use crate::pattern_sheet::{Sheet, SheetEdge, SheetPanel, StitchMark, build_sheet};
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
    // Read with `with`, not `get`: a sheet is many strings, and `get` copies them all.
    let sheet = Memo::new(move |_| {
        let allowance = if seam.get() {
            DEFAULT_SEAM_ALLOWANCE_CM
        } else {
            0.0
        };
        shown.with(|p| {
            p.as_ref().map(|p| {
                timed("draw:pattern sheet", || {
                    build_sheet(&p.pattern, |name| p.slot_of(name), allowance)
                })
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
            .or_else(|| sheet.with(|s| s.as_ref().map(|s| s.size)))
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
                data-panel-count=move || sheet.with(|s| s.as_ref().map_or(0, |s| s.panels.len()))
                data-units=move || units.get().name()
                data-seam=move || seam.get().to_string()
                on:wheel=on_wheel
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerleave=move |_| press.set(None)
                on:click=on_click
            >
                {draw_sheet(sheet, units, selected, hovered)}
            </svg>
            <p id="edge-info" class="hint">
                {move || hovered.get().unwrap_or_else(|| "Point at an edge to see its length.".to_string())}
            </p>
            <PanelInfo shown=shown selected=selected />
            <StitchWarnings sheet=sheet units=units />
        </section>
    }
}

/// The sheet's panels, keyed by name: a panel whose drawing did not change keeps its nodes
/// untouched, and one that changed keeps them too, with only the attributes that differ set
/// again. An edit thus re-renders only what it changed.
fn draw_sheet(
    sheet: Memo<Option<Sheet>>,
    units: RwSignal<Units>,
    selected: RwSignal<Option<String>>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView {
    let size = move || sheet.with(|s| s.as_ref().map_or(Rect::ZERO, |s| s.size));
    let names = move || {
        sheet.with(|s| {
            s.as_ref()
                .map(|s| s.panels.iter().map(|p| p.name.clone()).collect::<Vec<_>>())
                .unwrap_or_default()
        })
    };
    let bar_y = move || size().y1 - 1.5;
    view! {
        <Show when=move || sheet.with(Option::is_some)>
        <rect class="sheet" x=move || size().x0 y=move || size().y0 width=move || size().width() height=move || size().height()></rect>
        <For
            each=names
            key=|name| name.clone()
            children=move |name: String| {
                let key = name.clone();
                let panel = Memo::new(move |_| {
                    sheet.with(|s| {
                        s.as_ref().and_then(|s| s.panels.iter().find(|p| p.name == key).cloned())
                    })
                });
                draw_panel(name, panel, units, selected, hovered)
            }
        />
        <g class="scale-bar">
            <line x1=2.0 y1=bar_y x2=move || 2.0 + units.get().scale_bar_cm() y2=bar_y></line>
            <text x=2.0 y=move || bar_y() - 0.8 font-size="2.2">{move || units.get().format(units.get().scale_bar_cm())}</text>
        </g>
        </Show>
    }
}

/// Panel `name` of the sheet, following `panel` (`None` only for the moment before it is removed).
fn draw_panel(
    name: String,
    panel: Memo<Option<SheetPanel>>,
    units: RwSignal<Units>,
    selected: RwSignal<Option<String>>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView {
    let read = move |f: fn(&SheetPanel) -> String| {
        move || panel.with(|p| p.as_ref().map(f).unwrap_or_default())
    };
    let is_selected = {
        let name = name.clone();
        move || selected.with(|s| s.as_deref() == Some(name.as_str()))
    };
    let has_cut_line =
        Memo::new(move |_| panel.with(|p| p.as_ref().is_some_and(|p| p.cut_line.is_some())));
    let edge_indices = move || {
        panel.with(|p| {
            p.as_ref()
                .map(|p| p.edges.iter().map(|e| e.index).collect::<Vec<_>>())
                .unwrap_or_default()
        })
    };
    let stitched_indices = move || {
        panel.with(|p| {
            p.as_ref()
                .map(|p| {
                    p.edges
                        .iter()
                        .filter(|e| e.stitch.is_some())
                        .map(|e| e.index)
                        .collect::<Vec<_>>()
                })
                .unwrap_or_default()
        })
    };
    let label = move |f: fn(&SheetPanel) -> f64| move || panel.with(|p| p.as_ref().map_or(0.0, f));
    let (edge_panel, label_text) = (name.clone(), name.clone());
    view! {
        <g
            class="panel"
            class:selected=is_selected
            data-panel=name
            data-slot=read(|p| p.slot.map(|s| s.to_string()).unwrap_or_default())
        >
            {move || has_cut_line.get().then(|| view! {
                <path class="cut-line" d=read(|p| p.cut_line.clone().unwrap_or_default())></path>
            })}
            <path class="sewing-line" d=read(|p| p.sewing_line.clone()) fill=move || panel.with(|p| slot_colour(p.as_ref().and_then(|p| p.slot)))></path>
            <path class="grainline" d=read(|p| p.grainline.clone())></path>
            <For
                each=edge_indices
                key=|index| *index
                children=move |index| {
                    let edge = Memo::new(move |_| {
                        panel.with(|p| p.as_ref().and_then(|p| p.edges.iter().find(|e| e.index == index).cloned()))
                    });
                    draw_edge(edge_panel.clone(), edge, units, hovered)
                }
            />
            <For
                each=stitched_indices
                key=|index| *index
                children=move |index| {
                    let mark = Memo::new(move |_| {
                        panel.with(|p| {
                            p.as_ref()
                                .and_then(|p| p.edges.iter().find(|e| e.index == index))
                                .and_then(|e| e.stitch.clone())
                        })
                    });
                    draw_stitch_number(mark)
                }
            />
            <text class="panel-name" x=label(|p| p.label_at.x) y=label(|p| p.label_at.y) font-size=label(|p| p.label_size_cm)>{label_text}</text>
        </g>
    }
}

/// A stitch's number beside one of its edges.
fn draw_stitch_number(mark: Memo<Option<StitchMark>>) -> impl IntoView {
    let at = move |f: fn(&StitchMark) -> f64| move || mark.with(|m| m.as_ref().map_or(0.0, f));
    let number = move || mark.with(|m| m.as_ref().map_or(0, |m| m.number));
    view! {
        <text
            class="stitch-number"
            x=at(|m| m.at.x)
            y=at(|m| m.at.y)
            font-size=at(|m| m.size_cm)
            fill=move || mark.with(|m| m.as_ref().map_or("none", |m| m.colour))
            data-stitch=number
        >
            {number}
        </text>
    }
}

/// One edge of a panel, following `edge`: its path, its stitch colour and its length on hover.
fn draw_edge(
    panel: String,
    edge: Memo<Option<SheetEdge>>,
    units: RwSignal<Units>,
    hovered: RwSignal<Option<String>>,
) -> impl IntoView {
    let length = move || edge.with(|e| e.as_ref().map_or(0.0, |e| e.length_cm));
    let stitch =
        move || edge.with(|e| e.as_ref().and_then(|e| e.stitch.as_ref().map(|m| m.number)));
    let describe = move || {
        let index = edge.with(|e| e.as_ref().map_or(0, |e| e.index));
        let mut text = format!(
            "{panel} edge {}: {}",
            index + 1,
            units.get().format(length())
        );
        if let Some(n) = stitch() {
            text.push_str(&format!(", stitch {n}"));
        }
        text
    };
    let hover = describe.clone();
    let stroke = move || {
        edge.with(|e| {
            e.as_ref()
                .and_then(|e| e.stitch.as_ref())
                .map_or("none", |m| m.colour)
        })
    };
    let class = move || {
        if stitch().is_some() {
            "edge stitched"
        } else {
            "edge"
        }
    };
    view! {
        <path
            class=class
            d=move || edge.with(|e| e.as_ref().map(|e| e.path.clone()).unwrap_or_default())
            stroke=stroke
            data-edge=move || edge.with(|e| e.as_ref().map_or(0, |e| e.index))
            data-length-cm=move || format!("{:.2}", length())
            data-stitch=move || stitch().map(|n| n.to_string()).unwrap_or_default()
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
        let text = shown.with(|shown| {
            let shown = shown.as_ref()?;
            let panel = shown.pattern.panel(&name)?;
            let slot = shown
                .slot_of(&name)
                .and_then(slot_display_name)
                .unwrap_or("no slot");
            Some(format!(
                "{name} ({slot}): {} edges, {:.0} cm²",
                panel.edges.len(),
                panel.area()
            ))
        })?;
        Some(view! { <p id="panel-info" class="hint" data-panel=name>{text}</p> })
    }
}

/// Warnings for stitches whose two edges differ in length after truing, and the gathered
/// seams, which differ by design.
#[component]
fn StitchWarnings(sheet: Memo<Option<Sheet>>, units: RwSignal<Units>) -> impl IntoView {
    move || {
        let mismatches = sheet.with(|s| s.as_ref().map(|s| s.mismatches.clone()))?;
        if mismatches.is_empty() {
            return None;
        }
        let u = units.get();
        let items = mismatches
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

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::class_slot;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    /// The tee template with its panels' slots.
    fn tee() -> SlottedPattern {
        let pattern = template("tee").unwrap();
        let panel_slots = pattern
            .panels
            .keys()
            .filter_map(|name| class_slot("tee", name).map(|slot| (name.clone(), slot)))
            .collect();
        SlottedPattern {
            pattern,
            panel_slots,
        }
    }

    /// Panel `name`'s group element and its sewing-line path data.
    fn drawn(root: &web_sys::Element, name: &str) -> (web_sys::Element, String) {
        let group = root
            .query_selector(&format!("g[data-panel='{name}']"))
            .unwrap()
            .unwrap_or_else(|| panic!("{name} is not drawn"));
        let line = group.query_selector(".sewing-line").unwrap().unwrap();
        (group, line.get_attribute("d").unwrap())
    }

    #[wasm_bindgen_test]
    async fn an_edit_redraws_the_panels_it_changed_in_place_and_leaves_the_others_alone() {
        let document = web_sys::window().unwrap().document().unwrap();
        let root = document.create_element("div").unwrap();
        document.body().unwrap().append_child(&root).unwrap();
        let shown = RwSignal::new(Some(tee()));
        let (selected, units, seam) = (
            RwSignal::new(None),
            RwSignal::new(Units::Cm),
            RwSignal::new(true),
        );
        let _mounted = leptos::mount::mount_to(root.clone().unchecked_into(), move || {
            view! { <PatternView shown=Signal::from(shown) selected=selected units=units seam=seam /> }
        });
        leptos::task::tick().await;
        let old_sheet = build_sheet(
            &tee().pattern,
            |n| tee().slot_of(n),
            DEFAULT_SEAM_ALLOWANCE_CM,
        );
        let before: Vec<_> = old_sheet
            .panels
            .iter()
            .map(|p| drawn(&root, &p.name))
            .collect();

        // Move a corner of the panel drawn last, which moves no other panel on the sheet.
        let mut edited = tee();
        let last = old_sheet.panels.last().unwrap().name.clone();
        edited.pattern.panels.get_mut(&last).unwrap().vertices[0].x += 1.5;
        let new_sheet = build_sheet(
            &edited.pattern,
            |n| edited.slot_of(n),
            DEFAULT_SEAM_ALLOWANCE_CM,
        );
        let unchanged: Vec<&str> = old_sheet
            .panels
            .iter()
            .filter(|p| new_sheet.panels.contains(p))
            .map(|p| p.name.as_str())
            .collect();
        assert!(!unchanged.is_empty() && !unchanged.contains(&last.as_str()));
        shown.set(Some(edited));
        leptos::task::tick().await;

        for (panel, (group, line)) in old_sheet.panels.iter().zip(&before) {
            let name = panel.name.as_str();
            let (group_after, line_after) = drawn(&root, name);
            assert!(
                group.is_same_node(Some(&group_after)),
                "{name} was drawn anew"
            );
            let expected = &new_sheet
                .panels
                .iter()
                .find(|p| p.name == name)
                .unwrap()
                .sewing_line;
            assert_eq!(&line_after, expected, "{name}");
            if unchanged.contains(&name) {
                assert_eq!(line, &line_after, "{name}");
            } else {
                assert_ne!(line, &line_after, "{name}");
            }
        }
        root.remove();
    }
}
