//! What an editor test does on the page: open samples and files, read the drawn pattern, edit.

use crate::page::{wait_for_compute_status, wait_for_value};
use crate::{Browser, ComputeMode, StaticServer, dist_dir};
use fantoccini::{Client, Locator};
use std::path::Path;
use std::time::Duration;

/// How long opening a scan and predicting its pattern may take.
const OPEN_TIMEOUT: Duration = Duration::from_secs(90);

/// A served app open in a browser whose compute start-up has finished.
pub struct EditorPage {
    /// The browser showing the app.
    pub browser: Browser,
    _server: StaticServer,
}

impl EditorPage {
    /// Serves the built app and opens it in `mode`, waiting for start-up to finish.
    pub async fn open(mode: ComputeMode) -> Self {
        let server = StaticServer::start(&dist_dir());
        let browser = Browser::launch(mode).await;
        browser.client.goto(&server.url()).await.unwrap();
        let status = wait_for_compute_status(&browser.client).await;
        assert_eq!(status.state, "ready", "{}", status.text);
        Self {
            browser,
            _server: server,
        }
    }

    /// The WebDriver session.
    pub fn client(&self) -> &Client {
        &self.browser.client
    }

    /// Ends the browser session.
    pub async fn close(self) {
        self.browser.close().await;
    }

    /// Clicks `#id` (or any CSS selector).
    pub async fn click(&self, selector: &str) {
        self.client()
            .find(Locator::Css(selector))
            .await
            .unwrap_or_else(|e| panic!("no {selector}: {e}"))
            .click()
            .await
            .unwrap_or_else(|e| panic!("{selector} is not clickable: {e}"));
    }

    /// Opens a bundled sample and waits until its pattern has `panels` panels.
    pub async fn open_sample(&self, garment: &str, panels: usize) {
        self.click(&format!("button[data-sample='{garment}']"))
            .await;
        self.wait_for_scan_state("ready").await;
        self.wait_for_panel_count(panels).await;
    }

    /// Chooses `file` in the file picker, as a user would.
    pub async fn upload(&self, file: &Path) {
        self.client()
            .find(Locator::Css("#scan-file"))
            .await
            .unwrap()
            .send_keys(&file.display().to_string())
            .await
            .unwrap();
    }

    /// Waits until `#scan-status` reports `state` (`ready`, `failed`, ...).
    pub async fn wait_for_scan_state(&self, state: &str) {
        let script = format!(
            r##"const el = document.getElementById("scan-status");
               return el && el.dataset.state === {state:?} ? el.textContent : null;"##
        );
        wait_for_value(self.client(), &script, OPEN_TIMEOUT).await;
    }

    /// Waits until the pattern editor shows `count` panels.
    pub async fn wait_for_panel_count(&self, count: usize) {
        let script = format!(
            r##"const svg = document.getElementById("pattern-svg");
               return svg && svg.dataset.panelCount === "{count}" ? true : null;"##
        );
        wait_for_value(self.client(), &script, OPEN_TIMEOUT).await;
    }

    /// The message line's kind and text, once it shows one.
    pub async fn wait_for_message(&self) -> (String, String) {
        let value = wait_for_value(
            self.client(),
            r##"const el = document.getElementById("message");
               return el ? [el.dataset.kind, el.querySelector(".message-text").textContent] : null;"##,
            OPEN_TIMEOUT,
        )
        .await;
        let field = |i: usize| value[i].as_str().unwrap_or_default().to_string();
        (field(0), field(1))
    }

    /// The drawn panels as (name, slot), in drawing order.
    pub async fn panels(&self) -> Vec<(String, Option<usize>)> {
        let value = self
            .script(
                r##"return [...document.querySelectorAll("#pattern-svg g[data-panel]")]
                       .map(g => [g.dataset.panel, g.dataset.slot]);"##,
            )
            .await;
        value
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                (
                    p[0].as_str().unwrap().to_string(),
                    p[1].as_str().and_then(|s| s.parse().ok()),
                )
            })
            .collect()
    }

    /// Runs a script that returns a value.
    pub async fn script(&self, script: &str) -> serde_json::Value {
        self.client().execute(script, vec![]).await.unwrap()
    }

    /// Types `text` into the prompt box.
    pub async fn type_prompt(&self, text: &str) {
        self.client()
            .find(Locator::Css("#prompt-input"))
            .await
            .unwrap()
            .send_keys(text)
            .await
            .unwrap();
    }

    /// Presses Ctrl+Z, or Ctrl+Shift+Z with `shift`, on the page.
    pub async fn press_undo_keys(&self, shift: bool) {
        self.script(&format!(
            r##"window.dispatchEvent(new KeyboardEvent("keydown",
                   {{ key: "{}", ctrlKey: true, shiftKey: {shift}, bubbles: true }}));
               return true;"##,
            if shift { "Z" } else { "z" }
        ))
        .await;
    }
}
