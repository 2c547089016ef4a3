//! The whole flow offline: after one visit in which a sample was opened, with the app's server
//! stopped, the sample opens again and is predicted, an edit predicts it again, exports download
//! and a share link opens the design; a sample never opened says it needs the network once.

use e2e::ComputeMode;
use e2e::downloads::downloaded;
use e2e::editor::{EditorPage, TEE_SLOTS};
use e2e::page::{wait_for_compute_status, wait_for_service_worker};

/// The tee's slots once its sleeves are switched off.
const SLEEVELESS: [usize; 2] = [0, 2];

#[tokio::test]
async fn after_one_visit_the_whole_flow_works_with_the_server_stopped() {
    let dir = tempfile::tempdir().unwrap();
    let mut page = EditorPage::open_with(ComputeMode::Cpu, "", Some(dir.path())).await;
    wait_for_service_worker(page.client()).await;
    page.open_sample("tee", TEE_SLOTS.len()).await;
    let cached = page
        .script(
            r#"return (async () => {
                 const names = [];
                 for (const key of await caches.keys()) {
                   for (const r of await (await caches.open(key)).keys()) names.push(r.url);
                 }
                 return names.filter(u => u.includes("/samples/")).map(u => u.split("/").pop());
               })();"#,
        )
        .await;
    assert_eq!(
        cached,
        serde_json::json!(["tee.glb"]),
        "only the opened sample is kept"
    );
    page.stop_server();

    page.client().refresh().await.unwrap();
    let status = wait_for_compute_status(page.client()).await;
    assert_eq!(status.state, "ready", "{}", status.text);
    page.open_sample("tee", TEE_SLOTS.len()).await;
    assert_eq!(page.slots().await, TEE_SLOTS);
    for sleeve in 3..7 {
        page.click_and_repredict(&format!("#slot-toggle-{sleeve}"))
            .await;
    }
    assert_eq!(page.slots().await, SLEEVELESS);

    page.click("#export-svg").await;
    page.click("#export-json").await;
    let svg = std::fs::read_to_string(downloaded(dir.path(), ".svg").await).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let mut drawn: Vec<&str> = doc
        .descendants()
        .filter_map(|n| n.attribute("data-panel"))
        .collect();
    drawn.sort_unstable();
    assert_eq!(drawn, ["top_back", "top_front"]);
    let json = std::fs::read_to_string(downloaded(dir.path(), ".json").await).unwrap();
    let pattern = pattern::Pattern::from_json(&json).unwrap();
    assert_eq!(pattern.panels.len(), SLEEVELESS.len());

    page.click("#copy-link").await;
    let link = page.share_link().await;
    assert!(link.starts_with(&page.url()), "{link}");
    page.client().goto("about:blank").await.unwrap();
    page.client().goto(&link).await.unwrap();
    let status = wait_for_compute_status(page.client()).await;
    assert_eq!(status.state, "ready", "{}", status.text);
    page.wait_for_scan_state("ready").await;
    page.wait_for_slots(&SLEEVELESS).await;

    page.click("button[data-sample='skirt_2_panels']").await;
    page.wait_for_text("#message", "could not be loaded").await;
    let (kind, text) = page.wait_for_message().await;
    assert_eq!(kind, "error", "{text}");
    page.close().await;
}
