//! The text prompt: what the user typed, how it was understood, and the button that applies it.

use design::{Edit, interpret};
use leptos::prelude::*;

/// The prompt box (`#prompt-input`), its reading (`#prompt-preview`) and `#prompt-apply`.
#[component]
pub fn PromptBox(enabled: Signal<bool>, on_edit: Callback<Edit>) -> impl IntoView {
    let text = RwSignal::new(String::new());
    let reading = Memo::new(move |_| interpret(&text.get()));
    let can_apply = move || enabled.get() && reading.get().asks_anything();
    let apply = move || {
        if !can_apply() {
            return;
        }
        let reading = reading.get_untracked();
        on_edit.run(Edit::Prompt {
            text: text.get_untracked(),
            operations: reading.operations,
            reshapes: reading.reshapes,
        });
        text.set(String::new());
    };
    view! {
        <div class="prompt-box">
            <label for="prompt-input">"Describe a change"</label>
            <div class="prompt-row">
                <input
                    id="prompt-input"
                    type="text"
                    placeholder="make it a jumpsuit, no sleeves, add a hood…"
                    prop:value=move || text.get()
                    on:input=move |ev| text.set(event_target_value(&ev))
                    on:keydown=move |ev: web_sys::KeyboardEvent| {
                        if ev.key() == "Enter" {
                            apply();
                        }
                    }
                />
                <button id="prompt-apply" prop:disabled=move || !can_apply() on:click=move |_| apply()>
                    "Apply"
                </button>
            </div>
            <PromptPreview text=text reading=reading />
        </div>
    }
}

/// How the prompt was understood, and the words that were not.
#[component]
fn PromptPreview(text: RwSignal<String>, reading: Memo<design::Interpretation>) -> impl IntoView {
    move || {
        if text.get().trim().is_empty() {
            return None;
        }
        let reading = reading.get();
        let unknown = reading.unknown.clone();
        let understood = reading
            .understood
            .iter()
            .map(|(phrase, meaning)| view! { <li>"“"{phrase.clone()}"” → "{meaning.clone()}</li> })
            .collect_view();
        Some(view! {
            <div id="prompt-preview" class="prompt-preview" data-operations=reading.operations.len()>
                <p class="reading">"Will apply: " <strong>{reading.describe()}</strong></p>
                <ul class="understood">{understood}</ul>
                {(!unknown.is_empty()).then(|| {
                    let words = unknown.join(" ");
                    let listed = unknown.iter().map(|w| format!("“{w}”")).collect::<Vec<_>>().join(", ");
                    view! {
                        <p id="prompt-unknown" class="unknown" data-words=words>
                            "Not understood: "{listed}
                        </p>
                    }
                })}
            </div>
        })
    }
}
