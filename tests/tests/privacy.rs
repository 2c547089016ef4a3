//! Privacy in a real browser: while a sample is opened, predicted, edited and exported, every
//! request the page makes goes to the app's own origin and files, and none carries scan data.

use e2e::ComputeMode;
use e2e::editor::EditorPage;

/// Records every fetch, XMLHttpRequest and beacon from now on, with its method and body size.
const RECORD_REQUESTS: &str = r##"
    window.ptRequests = [];
    window.ptSince = performance.now();
    const size = (body) => body == null ? 0
        : typeof body === "string" ? body.length : (body.byteLength ?? body.size ?? -1);
    const fetch0 = window.fetch;
    window.fetch = function (input, init) {
        const url = typeof input === "string" ? input : input.url;
        window.ptRequests.push({ url: new URL(url, location.href).href,
            method: (init && init.method) || (input.method) || "GET",
            body: size(init && init.body) });
        return fetch0.apply(this, arguments);
    };
    const open0 = XMLHttpRequest.prototype.open;
    XMLHttpRequest.prototype.open = function (method, url) {
        this.ptRequest = { url: new URL(url, location.href).href, method, body: 0 };
        window.ptRequests.push(this.ptRequest);
        return open0.apply(this, arguments);
    };
    const send0 = XMLHttpRequest.prototype.send;
    XMLHttpRequest.prototype.send = function (body) {
        if (this.ptRequest) this.ptRequest.body = size(body);
        return send0.apply(this, arguments);
    };
    navigator.sendBeacon = function (url, body) {
        window.ptRequests.push({ url: new URL(url, location.href).href, method: "BEACON",
            body: size(body) });
        return false;
    };
    return true;
"##;

/// Every request recorded, and every resource the browser loaded since recording began.
const RECORDED: &str = r##"
    const loaded = performance.getEntriesByType("resource")
        .filter(e => e.startTime >= window.ptSince)
        .map(e => ({ url: e.name, method: "GET", body: 0 }));
    return { origin: location.origin, requests: window.ptRequests.concat(loaded) };
"##;

/// Whether `path` is one of the app's own files.
fn is_app_file(path: &str) -> bool {
    let name = path.rsplit('/').next().unwrap_or_default();
    (path.starts_with("/samples/") && name.ends_with(".glb"))
        || path.starts_with("/weights/personaltailor.")
        || path.starts_with("/icons/")
        || ["", "index.html", "manifest.webmanifest", "sw.js"].contains(&name)
            && !path[1..].contains('/')
        || [".wasm", ".js", ".css"]
            .iter()
            .any(|ext| name.ends_with(ext))
            && !path[1..].contains('/')
}

async fn every_request_stays_on_the_app(mode: ComputeMode) {
    let dir = tempfile::tempdir().unwrap();
    let page = EditorPage::open_with(mode, "", Some(dir.path())).await;
    page.script(RECORD_REQUESTS).await;
    page.open_sample("tee", 6).await;
    page.click_and_repredict("#slot-toggle-3").await;
    page.type_prompt("make it a dress").await;
    page.click_and_repredict("#prompt-apply").await;
    for id in ["svg", "json", "dxf", "dxf-astm", "pdf-a4", "png"] {
        page.click(&format!("#export-{id}")).await;
    }
    page.click("#copy-link").await;
    let recorded = page.script(RECORDED).await;
    let origin = recorded["origin"].as_str().unwrap();
    let requests = recorded["requests"].as_array().unwrap();
    let urls: Vec<&str> = requests
        .iter()
        .map(|r| r["url"].as_str().unwrap())
        .collect();
    assert!(
        urls.iter().any(|u| u.contains("/samples/tee.glb")),
        "the sample was fetched: {urls:?}"
    );
    for request in requests {
        let url = request["url"].as_str().unwrap();
        let own = url
            .strip_prefix("blob:")
            .unwrap_or(url)
            .strip_prefix(origin)
            .unwrap_or_else(|| panic!("{url} leaves {origin}"));
        let blob = url.starts_with("blob:");
        assert!(
            blob || is_app_file(own),
            "{url} is not one of the app's files"
        );
        assert!(
            !own.contains('?') && !own.contains('#'),
            "{url} carries data"
        );
        assert!(
            ["GET", "get"].contains(&request["method"].as_str().unwrap()),
            "{request}"
        );
        assert_eq!(request["body"].as_i64(), Some(0), "{request}");
    }
    page.close().await;
}

e2e::in_both_modes!(
    every_request_stays_on_the_app:
    webgpu_every_request_stays_on_the_app,
    cpu_every_request_stays_on_the_app
);
