//! A new build reaches a user who has the old one installed, and then works offline too.

use e2e::page::{cache_names, wait_for_compute_status, wait_for_service_worker, wait_for_value};
use e2e::{Browser, ComputeMode, StaticServer, dist_dir};
use std::path::Path;
use std::time::Duration;

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

fn service_worker_version(dist: &Path) -> String {
    let script = std::fs::read_to_string(dist.join("sw.js")).unwrap();
    let line = script
        .lines()
        .find(|l| l.starts_with("const VERSION = "))
        .expect("sw.js names its version");
    line.split('"').nth(1).unwrap().to_string()
}

/// Turns the served copy into "the next release": a new page title and a new worker version.
fn publish_next_release(dist: &Path, old_version: &str) -> String {
    let next = format!("{old_version}-next");
    let sw = std::fs::read_to_string(dist.join("sw.js")).unwrap();
    std::fs::write(dist.join("sw.js"), sw.replace(old_version, &next)).unwrap();
    let index = std::fs::read_to_string(dist.join("index.html")).unwrap();
    let retitled = index.replace(
        "<title>PersonalTailor</title>",
        "<title>PersonalTailor next</title>",
    );
    assert_ne!(index, retitled, "index.html has the expected title");
    std::fs::write(dist.join("index.html"), retitled).unwrap();
    next
}

#[tokio::test]
async fn an_update_replaces_the_installed_version() {
    let served = tempfile::tempdir().unwrap();
    copy_dir(&dist_dir(), served.path());
    let old_version = service_worker_version(served.path());
    let mut server = StaticServer::start(served.path());
    let browser = Browser::launch(ComputeMode::Cpu).await;
    let client = &browser.client;
    client.goto(&server.url()).await.unwrap();
    wait_for_compute_status(client).await;
    wait_for_service_worker(client).await;
    assert!(
        cache_names(client)
            .await
            .contains(&format!("personaltailor-{old_version}"))
    );

    let next_version = publish_next_release(served.path(), &old_version);
    client.refresh().await.unwrap();
    assert_eq!(client.title().await.unwrap(), "PersonalTailor next");
    let next_cache = format!("personaltailor-{next_version}");
    let only_next = format!(
        "return caches.keys().then(k => k.length === 1 && k[0] === {next_cache:?} ? k : null);"
    );
    wait_for_value(client, &only_next, Duration::from_secs(60)).await;

    server.stop();
    client.refresh().await.unwrap();
    assert_eq!(client.title().await.unwrap(), "PersonalTailor next");
    let status = wait_for_compute_status(client).await;
    assert_eq!(status.state, "ready", "{}", status.text);
    browser.close().await;
}
