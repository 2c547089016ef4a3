//! The frame the open scan was read in ("read as metres, Y up, front towards +Z"), and the
//! controls that correct it: a unit, an up axis, a quarter turn about each axis, a front/back
//! flip. Each change reads the scan again in the new frame and predicts it at once.

use leptos::prelude::*;
use scan_import::{Axis, DIRECTIONS, Direction, FrameChoice, STANDARD_UNITS, Unit};

/// The select value that leaves a choice to the reader.
const ASSUMED: &str = "";

/// `choice` with one more quarter turn about `axis`.
fn turned(mut choice: FrameChoice, axis: Axis) -> FrameChoice {
    choice.turns.push(axis);
    choice
}

/// The frame line and its controls (`#scan-frame`, `#frame-unit`, `#frame-up`, `#turn-x`,
/// `#turn-y`, `#turn-z`, `#flip-front`, `#frame-as-read`), for the open scan's `frame`
/// description and `choice`; `on_change` gets the new choice.
#[component]
pub fn FrameControls(
    frame: Signal<Option<(String, FrameChoice)>>,
    on_change: Callback<FrameChoice>,
) -> impl IntoView {
    let choice = move || frame.with(|f| f.as_ref().map(|(_, c)| c.clone()).unwrap_or_default());
    let change = move |edit: &dyn Fn(&mut FrameChoice)| {
        let mut next = choice();
        edit(&mut next);
        on_change.run(next);
    };
    let on_unit = move |ev: leptos::ev::Event| {
        let value = event_target_value(&ev);
        let unit = Unit::parse(&value).ok();
        change(&|c| c.unit = unit);
    };
    let on_up = move |ev: leptos::ev::Event| {
        let value = event_target_value(&ev);
        let up = Direction::parse(&value).ok();
        change(&|c| c.up = up);
    };
    let turn = move |axis: Axis| on_change.run(turned(choice(), axis));
    let unit_options = STANDARD_UNITS
        .into_iter()
        .map(|unit| view! { <option value=unit.code()>{unit.to_string()}</option> })
        .collect_view();
    let up_options = DIRECTIONS
        .into_iter()
        .map(|d| view! { <option value=d.name()>{d.name()}</option> })
        .collect_view();
    let unit_value = move || choice().unit.map(Unit::code).unwrap_or_default();
    let up_value = move || {
        choice()
            .up
            .map(|d| d.name().to_string())
            .unwrap_or_default()
    };
    let line = move || {
        frame.with(|f| {
            f.as_ref()
                .map(|(description, _)| capitalized(description))
                .unwrap_or_default()
        })
    };
    view! {
        <Show when=move || frame.with(Option::is_some)>
            <fieldset class="frame-controls" id="frame-controls">
                <legend>"Frame"</legend>
                <p id="scan-frame" class="frame-line">{line}</p>
                <label>
                    "Unit "
                    <select id="frame-unit" prop:value=unit_value on:change=on_unit>
                        <option value=ASSUMED>"as assumed"</option>
                        {unit_options.clone()}
                    </select>
                </label>
                <label>
                    " Up "
                    <select id="frame-up" prop:value=up_value on:change=on_up>
                        <option value=ASSUMED>"as assumed"</option>
                        {up_options.clone()}
                    </select>
                </label>
                <div class="frame-turns">
                    <button id="turn-x" title="A quarter turn about the left-to-right axis" on:click=move |_| turn(Axis::X)>"Turn about X"</button>
                    <button id="turn-y" title="A quarter turn about the vertical" on:click=move |_| turn(Axis::Y)>"Turn about Y"</button>
                    <button id="turn-z" title="A quarter turn about the back-to-front axis" on:click=move |_| turn(Axis::Z)>"Turn about Z"</button>
                    <button id="flip-front" on:click=move |_| change(&|c| c.flip = !c.flip)>"Swap front and back"</button>
                    <button
                        id="frame-as-read"
                        prop:disabled=move || choice().is_automatic()
                        on:click=move |_| on_change.run(FrameChoice::default())
                    >
                        "As read"
                    </button>
                </div>
            </fieldset>
        </Show>
    }
}

/// `text` with its first letter in capitals.
fn capitalized(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn a_turn_is_added_after_the_earlier_ones_and_the_line_starts_with_a_capital() {
        let first = turned(FrameChoice::default(), Axis::X);
        let second = turned(first.clone(), Axis::Y);
        assert_eq!(second.turns, [Axis::X, Axis::Y]);
        assert!(!second.is_automatic() && FrameChoice::default().is_automatic());
        assert_eq!(
            capitalized("read as metres, Y up, front towards +Z"),
            "Read as metres, Y up, front towards +Z"
        );
    }
}
