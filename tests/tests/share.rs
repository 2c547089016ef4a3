//! Share links in a real browser: a copied link opens the same design in a fresh browser, with
//! its history, and broken links give their message while the page stays usable.

use design::link::{LinkError, decode, encode};
use design::{Design, Instruction};
use e2e::ComputeMode;
use e2e::editor::{EditorPage, TEE_SLOTS};
use pattern::templates::template;

fn sorted(mut panels: Vec<(String, Option<usize>)>) -> Vec<(String, Option<usize>)> {
    panels.sort();
    panels
}

async fn a_copied_link_opens_in_a_fresh_browser(mode: ComputeMode) {
    let first = EditorPage::open(mode).await;
    first.open_sample("tee", TEE_SLOTS.len()).await;
    first.click_and_repredict("#slot-toggle-3").await;
    first.click_and_repredict("#undo").await;
    assert_eq!(first.slots().await, TEE_SLOTS);
    let panels = sorted(first.panels().await);
    first.click("#copy-link").await;
    let link = first.share_link().await;
    let hash = first.script("return location.hash;").await;
    let fragment = &link[link.find('#').expect("the link has a fragment")..];
    assert!(fragment.starts_with("#design=v1."), "{link}");
    assert_eq!(hash.as_str(), Some(fragment));
    first.close().await;

    let second = EditorPage::open_with(mode, fragment, None).await;
    second.wait_for_scan_state("ready").await;
    assert_eq!(sorted(second.panels().await), panels);
    let (kind, text) = second.wait_for_message().await;
    assert_eq!(kind, "notice", "{text}");
    assert!(text.contains("without its scan"), "{text}");
    // The history came along: redo switches the sleeve off again, undo brings it back.
    second.click("#redo").await;
    second.wait_for_slots(&[0, 2, 4, 5, 6]).await;
    let off = second
        .script(r##"return document.getElementById("slot-toggle-3").checked;"##)
        .await;
    assert_eq!(off.as_bool(), Some(false));
    second.click("#undo").await;
    second.wait_for_slots(&TEE_SLOTS).await;
    assert_eq!(sorted(second.panels().await), panels);
    second.close().await;
}

e2e::in_both_modes!(
    a_copied_link_opens_in_a_fresh_browser:
    webgpu_a_copied_link_opens_in_a_fresh_browser,
    cpu_a_copied_link_opens_in_a_fresh_browser
);

/// A truncated link, one with an altered character and one of 300 KB, each with the error it
/// must give.
fn broken_links() -> Vec<(String, LinkError)> {
    let tee = Design::new(
        "tee sample",
        Instruction::all_text(),
        template("tee").unwrap(),
    );
    let good = encode(&tee);
    let truncated = good[..good.len() * 2 / 3].to_string();
    let mut altered = good.clone().into_bytes();
    let at = good.len() / 2;
    altered[at] = if altered[at] == b'Q' { b'R' } else { b'Q' };
    let altered = String::from_utf8(altered).unwrap();
    let huge = format!("design=v1.{}", "A".repeat(300 * 1024));
    [truncated, altered, huge]
        .into_iter()
        .map(|link| {
            let error = decode(&link).unwrap_err();
            (link, error)
        })
        .collect()
}

#[tokio::test]
async fn cpu_broken_links_give_their_message_and_the_page_stays_usable() {
    let links = broken_links();
    assert!(
        matches!(links[0].1, LinkError::Truncated),
        "{:?}",
        links[0].1
    );
    assert!(
        matches!(links[1].1, LinkError::Corrupted(_)),
        "{:?}",
        links[1].1
    );
    assert!(
        matches!(links[2].1, LinkError::TooLarge(_)),
        "{:?}",
        links[2].1
    );
    let page = EditorPage::open(ComputeMode::Cpu).await;
    for (link, error) in &links {
        page.client()
            .execute(
                "location.hash = arguments[0]; return true;",
                vec![serde_json::Value::String(link.clone())],
            )
            .await
            .unwrap();
        let (kind, text) = page.wait_for_message().await;
        assert_eq!(kind, "error", "{text}");
        assert_eq!(text, error.to_string());
        page.click("#message .dismiss").await;
    }
    page.open_sample("tee", TEE_SLOTS.len()).await;
    assert_eq!(page.slots().await, TEE_SLOTS);
    page.close().await;
}
