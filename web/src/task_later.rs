//! Parts of the page that can wait a moment: they follow a value one task after it changes, so
//! that a new pattern's sheet is built in one task and the controls beside it in the next, and
//! neither blocks the page for long (the first prediction built every element in one task).

use std::time::Duration;

use leptos::prelude::*;

/// `source`'s value, taken one task after it changes (at once when first read): several changes
/// within one task are taken once, the latest.
pub fn one_task_later<T>(source: Memo<T>) -> Signal<T>
where
    T: Clone + PartialEq + Send + Sync + 'static,
{
    let later = RwSignal::new(source.get_untracked());
    let asked = StoredValue::new(false);
    Effect::new(move |_| {
        source.track();
        if asked.get_value() {
            return;
        }
        asked.set_value(true);
        set_timeout(
            move || {
                asked.set_value(false);
                if let Some(value) = source.try_get_untracked()
                    && later.try_with_untracked(|now| *now != value) == Some(true)
                {
                    later.set(value);
                }
            },
            Duration::ZERO,
        );
    });
    later.into()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::browser::sleep_ms;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use wasm_bindgen::JsCast;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    #[wasm_bindgen_test]
    async fn a_follower_keeps_the_old_value_for_the_task_then_takes_only_the_latest() {
        let document = web_sys::window().unwrap().document().unwrap();
        let root = document.create_element("div").unwrap();
        document.body().unwrap().append_child(&root).unwrap();
        let source = RwSignal::new(1);
        let memo = Memo::new(move |_| source.get());
        let drawn = Arc::new(AtomicUsize::new(0));
        let counted = Arc::clone(&drawn);
        let _mounted = leptos::mount::mount_to(root.clone().unchecked_into(), move || {
            let later = one_task_later(memo);
            view! { <p>{move || { counted.fetch_add(1, Ordering::SeqCst); later.get() }}</p> }
        });
        leptos::task::tick().await;
        let text = || root.text_content().unwrap_or_default();
        assert_eq!(text(), "1", "at once when first drawn");
        let first_draws = drawn.load(Ordering::SeqCst);

        source.set(2);
        source.set(3);
        // This task's effects have run: the source's side, not yet the follower's.
        leptos::task::tick().await;
        assert_eq!(memo.get_untracked(), 3);
        assert_eq!(text(), "1", "still the old value in this task");

        sleep_ms(0).await;
        leptos::task::tick().await;
        assert_eq!(text(), "3", "the latest, a task later");
        assert_eq!(
            drawn.load(Ordering::SeqCst),
            first_draws + 1,
            "two changes in one task are drawn once"
        );
        root.remove();
    }
}
