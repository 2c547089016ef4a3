//! Headless Debian Chromium under chromedriver, with or without WebGPU.

use fantoccini::{Client, ClientBuilder};
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{Value, json};
use std::net::TcpListener;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use tempfile::TempDir;

/// Which compute path the browser offers the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ComputeMode {
    /// WebGPU on SwiftShader (`--enable-unsafe-webgpu`), asked for by the page's address
    /// (`?compute=webgpu`): left to choose, the page would prefer its CPU path to a software
    /// adapter.
    WebGpu,
    /// No WebGPU adapter: the page should fall back to the CPU.
    Cpu,
}

impl ComputeMode {
    /// The query the page's address carries in this mode.
    pub fn query(self) -> &'static str {
        match self {
            ComputeMode::WebGpu => "?compute=webgpu",
            ComputeMode::Cpu => "",
        }
    }
}

/// A running chromedriver with one browser session; both end when it is dropped.
pub struct Browser {
    /// The WebDriver session.
    pub client: Client,
    driver: Child,
    _profile: TempDir,
}

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

impl Browser {
    /// Starts chromedriver and a fresh headless Chromium profile in the given mode.
    pub async fn launch(mode: ComputeMode) -> Self {
        Self::launch_with(mode, None).await
    }

    /// Like [`Browser::launch`], saving downloads into `downloads` without asking.
    pub async fn launch_with(mode: ComputeMode, downloads: Option<&Path>) -> Self {
        let port = free_port();
        let mut driver = Command::new(std::env::var("CHROMEDRIVER").unwrap_or(CHROMEDRIVER.into()))
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver runs (the README's test command installs it)");
        let profile = tempfile::tempdir().expect("a temporary browser profile");
        let capabilities = capabilities(mode, &profile, downloads);
        let url = format!("http://127.0.0.1:{port}");
        let deadline = Instant::now() + Duration::from_secs(30);
        let client = loop {
            match ClientBuilder::new(HttpConnector::new())
                .capabilities(capabilities.clone())
                .connect(&url)
                .await
            {
                Ok(client) => break client,
                Err(error) if Instant::now() > deadline => {
                    let _ = driver.kill();
                    panic!("no browser session: {error}")
                }
                Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
            }
        };
        Self {
            client,
            driver,
            _profile: profile,
        }
    }

    /// Ends the session and chromedriver.
    pub async fn close(mut self) {
        let _ = self.client.clone().close().await;
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = self.driver.kill();
    }
}

fn capabilities(
    mode: ComputeMode,
    profile: &TempDir,
    downloads: Option<&Path>,
) -> serde_json::Map<String, Value> {
    let mut args = vec![
        "--headless".to_string(),
        "--no-sandbox".into(),
        "--disable-gpu".into(),
        "--disable-quic".into(),
        "--no-first-run".into(),
        "--disable-background-networking".into(),
        "--disable-component-update".into(),
        "--disable-sync".into(),
        "--window-size=1280,900".into(),
        format!("--user-data-dir={}", profile.path().display()),
    ];
    if mode == ComputeMode::WebGpu {
        args.push("--enable-unsafe-webgpu".into());
    }
    let binary = std::env::var("CHROMIUM").unwrap_or(CHROMIUM.into());
    let mut options = json!({ "binary": binary, "args": args });
    if let Some(dir) = downloads {
        options["prefs"] = json!({
            "download.default_directory": dir.display().to_string(),
            "download.prompt_for_download": false,
            "profile.default_content_setting_values.automatic_downloads": 1,
        });
    }
    let caps = json!({ "browserName": "chrome", "goog:chromeOptions": options });
    caps.as_object().cloned().expect("an object")
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free loopback port")
}
