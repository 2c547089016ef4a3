//! The app shell in a real browser: the compute backend it picks, and that it works offline.

use e2e::page::{heading, wait_for_compute_status, wait_for_service_worker};
use e2e::{Browser, ComputeMode, StaticServer, dist_dir};
use predict::compute::reference_checksum;
use std::net::TcpStream;

fn assert_correct_result(checksum: Option<f64>) {
    let checksum = checksum.expect("the page shows its self-test checksum");
    let expected = reference_checksum();
    assert!(
        (checksum - expected).abs() < 1e-3,
        "self-test checksum {checksum} differs from the reference {expected}"
    );
}

/// The WebGPU module's wasm, which only a page that tries its WebGPU path downloads.
const WEBGPU_MODULE: &str = "/web_gpu_bg.wasm";

/// Serves the built app and opens it in a browser launched in `mode`, at its address with
/// `query`.
async fn open_app(mode: ComputeMode, query: &str) -> (StaticServer, Browser) {
    let server = StaticServer::start(&dist_dir());
    let browser = Browser::launch(mode).await;
    browser
        .client
        .goto(&format!("{}{query}", server.url()))
        .await
        .unwrap();
    (server, browser)
}

/// Opens the app in `mode` (at its address with `query`) and checks the backend it reports,
/// that its status line says `label`, its self-test result, and that the WebGPU module was
/// downloaded if and only if the page computes on WebGPU.
async fn assert_page_computes_on(mode: ComputeMode, query: &str, backend: &str, label: &str) {
    let (server, browser) = open_app(mode, query).await;
    let status = wait_for_compute_status(&browser.client).await;
    println!("page says: {}", status.text);
    assert_eq!(status.state, "ready", "{}", status.text);
    assert_eq!(status.backend, backend, "{}", status.text);
    assert!(status.text.contains(label), "{}", status.text);
    assert_correct_result(status.checksum);
    let requested = server.requested();
    assert_eq!(
        requested.iter().any(|path| path == WEBGPU_MODULE),
        backend == "webgpu",
        "requests: {requested:?}"
    );
    browser.close().await;
}

#[tokio::test]
async fn asked_for_webgpu_the_page_computes_on_webgpu() {
    // Debian's headless Chromium offers WebGPU through SwiftShader.
    let mode = ComputeMode::WebGpu;
    assert_page_computes_on(mode, mode.query(), "webgpu", "swiftshader").await;
}

#[tokio::test]
async fn left_to_choose_the_page_prefers_the_cpu_to_a_software_adapter_and_says_why() {
    let label = "is a software renderer, slower than the CPU path";
    assert_page_computes_on(ComputeMode::WebGpu, "", "cpu", label).await;
}

#[tokio::test]
async fn without_webgpu_the_page_falls_back_to_the_cpu() {
    let label = "Why: this browser offers no usable WebGPU adapter";
    assert_page_computes_on(ComputeMode::Cpu, "", "cpu", label).await;
}

#[tokio::test]
async fn after_one_visit_the_app_loads_with_the_server_stopped() {
    let (mut server, browser) = open_app(ComputeMode::Cpu, "").await;
    wait_for_compute_status(&browser.client).await;
    wait_for_service_worker(&browser.client).await;

    server.stop();
    assert!(
        TcpStream::connect(("127.0.0.1", server.port())).is_err(),
        "the server is really gone"
    );
    browser.client.refresh().await.unwrap();
    assert_eq!(heading(&browser.client).await, "PersonalTailor");
    let status = wait_for_compute_status(&browser.client).await;
    assert_eq!(status.state, "ready", "{}", status.text);
    assert_correct_result(status.checksum);
    browser.close().await;
}

#[tokio::test]
async fn offline_before_the_webgpu_module_was_ever_fetched_the_page_computes_on_the_cpu_and_says_why()
 {
    let (mut server, browser) = open_app(ComputeMode::WebGpu, "?compute=cpu").await;
    wait_for_compute_status(&browser.client).await;
    wait_for_service_worker(&browser.client).await;
    assert!(!server.requested().iter().any(|p| p == WEBGPU_MODULE));

    server.stop();
    let webgpu = ComputeMode::WebGpu.query();
    browser
        .client
        .goto(&format!("{}{webgpu}", server.url()))
        .await
        .unwrap();
    let status = wait_for_compute_status(&browser.client).await;
    assert_eq!(status.state, "ready", "{}", status.text);
    assert_eq!(status.backend, "cpu", "{}", status.text);
    assert!(
        status
            .text
            .contains("the WebGPU module could not be loaded"),
        "{}",
        status.text
    );
    assert_correct_result(status.checksum);
    browser.close().await;
}
