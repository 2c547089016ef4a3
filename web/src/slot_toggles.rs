//! The 23 panel-slot switches.

use design::{Edit, Instruction, SlotState};
use leptos::prelude::*;
use pattern::classes::{PANEL_CLASS_COUNT, slot_display_name};

use crate::palette::slot_colour;

/// One on/off switch per class slot (`#slot-toggle-N`); a change is an edit.
#[component]
pub fn SlotToggles(
    instruction: Signal<Option<Instruction>>,
    on_edit: Callback<Edit>,
) -> impl IntoView {
    let state = move |slot: usize| {
        instruction.with(|i| {
            i.as_ref()
                .and_then(|i| i.slots.get(slot).cloned())
                .unwrap_or(SlotState::Off)
        })
    };
    let toggles = (0..PANEL_CLASS_COUNT)
        .map(|slot| {
            let id = format!("slot-toggle-{slot}");
            let name = slot_display_name(slot).unwrap_or("slot");
            view! {
                <label class="slot-toggle" data-slot=slot data-sketch=move || matches!(state(slot), SlotState::Sketch(_)).to_string()>
                    <input
                        type="checkbox"
                        id=id
                        prop:checked=move || state(slot).is_on()
                        prop:disabled=move || instruction.with(Option::is_none)
                        on:change=move |ev| on_edit.run(Edit::Toggle { slot, on: event_target_checked(&ev) })
                    />
                    <span class="swatch" style=format!("background:{}", slot_colour(Some(slot)))></span>
                    {name}
                    {move || matches!(state(slot), SlotState::Sketch(_)).then(|| view! { <em class="badge">"sketch"</em> })}
                </label>
            }
        })
        .collect_view();
    view! {
        <fieldset class="slot-toggles">
            <legend>"Panels"</legend>
            {toggles}
        </fieldset>
    }
}
