//! What a test reads off the page, waited for the way a user would wait.

use fantoccini::Client;
use serde_json::Value;
use std::time::{Duration, Instant};

/// The compute status line as the page shows it.
#[derive(Clone, Debug)]
pub struct ComputeStatus {
    /// `pending`, `ready` or `failed`.
    pub state: String,
    /// `webgpu` or `cpu`.
    pub backend: String,
    /// The self-test checksum the page computed.
    pub checksum: Option<f64>,
    /// The sentence the user reads.
    pub text: String,
}

/// Runs `script` (which must `return` a value) until it returns something other than null.
pub async fn wait_for_value(client: &Client, script: &str, timeout: Duration) -> Value {
    let deadline = Instant::now() + timeout;
    loop {
        if let Ok(value) = client.execute(script, vec![]).await
            && !value.is_null()
        {
            return value;
        }
        assert!(
            Instant::now() < deadline,
            "timed out after {timeout:?} waiting for: {script}"
        );
        tokio::time::sleep(Duration::from_millis(250)).await;
    }
}

/// Waits until start-up has finished and returns the status line.
pub async fn wait_for_compute_status(client: &Client) -> ComputeStatus {
    let script = r#"
        const el = document.getElementById("compute-status");
        if (!el || el.dataset.state === "pending") return null;
        return [el.dataset.state, el.dataset.backend, el.dataset.checksum, el.textContent];
    "#;
    let value = wait_for_value(client, script, Duration::from_secs(120)).await;
    let field = |i: usize| value[i].as_str().unwrap_or_default().to_string();
    ComputeStatus {
        state: field(0),
        backend: field(1),
        checksum: field(2).parse().ok(),
        text: field(3),
    }
}

/// The text of the page's main heading.
pub async fn heading(client: &Client) -> String {
    let value = wait_for_value(
        client,
        r#"const h = document.querySelector("header h1"); return h ? h.textContent : null;"#,
        Duration::from_secs(30),
    )
    .await;
    value.as_str().unwrap_or_default().to_string()
}

/// Waits until a service worker controls the page, so that it would survive going offline.
pub async fn wait_for_service_worker(client: &Client) {
    wait_for_value(
        client,
        "return navigator.serviceWorker.controller ? navigator.serviceWorker.controller.state : null;",
        Duration::from_secs(60),
    )
    .await;
}

/// The names of the page's Cache Storage caches.
pub async fn cache_names(client: &Client) -> Vec<String> {
    let value = wait_for_value(client, "return caches.keys();", Duration::from_secs(10)).await;
    value
        .as_array()
        .map(|names| {
            names
                .iter()
                .filter_map(|n| n.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// A DevTools command through ChromeDriver's `goog/cdp/execute` endpoint.
#[derive(Debug)]
struct DevToolsCommand {
    method: String,
    params: Value,
}

impl fantoccini::wd::WebDriverCompatibleCommand for DevToolsCommand {
    fn endpoint(
        &self,
        base_url: &url::Url,
        session_id: Option<&str>,
    ) -> Result<url::Url, url::ParseError> {
        base_url.join(&format!(
            "session/{}/goog/cdp/execute",
            session_id.unwrap_or_default()
        ))
    }

    fn method_and_body(&self, _: &url::Url) -> (http::Method, Option<String>) {
        let body = serde_json::json!({ "cmd": self.method, "params": self.params });
        (http::Method::POST, Some(body.to_string()))
    }
}

/// Runs the Chrome DevTools Protocol `method` with `params` on the page and returns its result
/// (e.g. `Profiler.start`; see <https://chromedevtools.github.io/devtools-protocol/>).
pub async fn devtools(client: &Client, method: &str, params: Value) -> Value {
    let command = DevToolsCommand {
        method: method.to_string(),
        params,
    };
    client
        .issue_cmd(command)
        .await
        .unwrap_or_else(|e| panic!("DevTools {method} failed: {e}"))
}
