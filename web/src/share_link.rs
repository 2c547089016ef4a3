//! Share links: the design written into the URL fragment, and read back from it.

use design::Design;
use design::link::{FRAGMENT_KEY, decode, encode};
use leptos::prelude::*;
use wasm_bindgen_futures::JsFuture;

/// Writes `design` into the page's URL fragment and, where the browser allows, the clipboard;
/// returns the fragment and the whole link.
pub fn share(design: &Design) -> Result<(String, String), String> {
    let fragment = encode(design);
    let location = web_sys::window().ok_or("no browser window")?.location();
    location
        .set_hash(&fragment)
        .map_err(|_| "the link could not be written into the address".to_string())?;
    let link = location
        .href()
        .map_err(|_| "the page's address could not be read".to_string())?;
    copy_to_clipboard(link.clone());
    Ok((fragment, link))
}

/// The page's URL fragment, if it carries a design (`#design=…`).
pub fn design_fragment() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    let fragment = hash.strip_prefix('#').unwrap_or(&hash);
    fragment
        .starts_with(&format!("{FRAGMENT_KEY}="))
        .then(|| fragment.to_string())
}

/// The design in a fragment, or the message that says why it cannot be opened.
pub fn open_fragment(fragment: &str) -> Result<Design, String> {
    decode(fragment).map_err(|e| e.to_string())
}

fn copy_to_clipboard(text: String) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let clipboard = window.navigator().clipboard();
    leptos::task::spawn_local(async move {
        // A refused clipboard leaves the link in the text field, which is enough.
        let _ = JsFuture::from(clipboard.write_text(&text)).await;
    });
}

/// `#copy-link` and the read-only `#share-link` field with the last copied link.
#[component]
pub fn ShareLink(
    enabled: Signal<bool>,
    link: RwSignal<String>,
    on_copy: Callback<()>,
) -> impl IntoView {
    view! {
        <div class="share">
            <button id="copy-link" prop:disabled=move || !enabled.get() on:click=move |_| on_copy.run(())>
                "Copy link"
            </button>
            <input
                id="share-link"
                type="text"
                readonly
                aria-label="Link to this design"
                placeholder="A link to this design appears here."
                prop:value=move || link.get()
            />
        </div>
    }
}
