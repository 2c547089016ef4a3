//! Undo and redo: two buttons and Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y).

use leptos::ev;
use leptos::prelude::*;
use wasm_bindgen::JsCast;

/// `#undo` and `#redo`, and the keyboard shortcuts while the focus is not in a text field.
#[component]
pub fn HistoryButtons(
    can_undo: Signal<bool>,
    can_redo: Signal<bool>,
    on_undo: Callback<()>,
    on_redo: Callback<()>,
) -> impl IntoView {
    let keys = window_event_listener(ev::keydown, move |ev| {
        if !(ev.ctrl_key() || ev.meta_key()) || in_text_field(&ev) {
            return;
        }
        let key = ev.key().to_lowercase();
        let redo = (key == "z" && ev.shift_key()) || key == "y";
        if redo && can_redo.get_untracked() {
            ev.prevent_default();
            on_redo.run(());
        } else if key == "z" && !ev.shift_key() && can_undo.get_untracked() {
            ev.prevent_default();
            on_undo.run(());
        }
    });
    on_cleanup(move || keys.remove());
    view! {
        <div class="history">
            <button id="undo" title="Undo (Ctrl+Z)" prop:disabled=move || !can_undo.get() on:click=move |_| on_undo.run(())>
                "Undo"
            </button>
            <button id="redo" title="Redo (Ctrl+Shift+Z)" prop:disabled=move || !can_redo.get() on:click=move |_| on_redo.run(())>
                "Redo"
            </button>
        </div>
    }
}

/// Whether the key went to a text field, whose own undo it belongs to.
fn in_text_field(ev: &web_sys::KeyboardEvent) -> bool {
    ev.target()
        .and_then(|t| t.dyn_into::<web_sys::HtmlElement>().ok())
        .is_some_and(|el| {
            let tag = el.tag_name();
            tag == "TEXTAREA"
                || (tag == "INPUT"
                    && el.get_attribute("type").as_deref().unwrap_or("text") == "text")
        })
}
