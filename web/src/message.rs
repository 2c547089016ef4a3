//! The one message line the editor shows: what went wrong, or a notice.

use leptos::prelude::*;

/// What kind of message it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageKind {
    /// Something the user asked for could not be done.
    Error,
    /// Information the user should know.
    Notice,
}

/// A message for the user.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// Its kind.
    pub kind: MessageKind,
    /// What it says.
    pub text: String,
}

impl Message {
    /// An error message.
    pub fn error(text: impl Into<String>) -> Message {
        Message {
            kind: MessageKind::Error,
            text: text.into(),
        }
    }

    /// A notice.
    pub fn notice(text: impl Into<String>) -> Message {
        Message {
            kind: MessageKind::Notice,
            text: text.into(),
        }
    }
}

impl MessageKind {
    /// `error` or `notice`, for the page's `data-kind`.
    pub fn name(self) -> &'static str {
        match self {
            MessageKind::Error => "error",
            MessageKind::Notice => "notice",
        }
    }
}

/// The message line (`#message`), with a button that dismisses it; empty when there is none.
#[component]
pub fn MessageLine(message: RwSignal<Option<Message>>) -> impl IntoView {
    move || {
        message.get().map(|m| {
            view! {
                <div id="message" class="message" data-kind=m.kind.name() role="alert">
                    <span class="message-text">{m.text}</span>
                    <button class="dismiss" title="Dismiss" on:click=move |_| message.set(None)>
                        "×"
                    </button>
                </div>
            }
        })
    }
}
