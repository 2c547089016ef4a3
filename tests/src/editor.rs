//! What an editor test does on the page: open samples and files, read the drawn pattern, edit.

use crate::page::{wait_for_compute_status, wait_for_value};
use crate::{Browser, ComputeMode, StaticServer, dist_dir};
use fantoccini::{Client, Locator};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Duration;

/// The class slots of the tee sample's six panels (pattern/data/panel_classes).
pub const TEE_SLOTS: [usize; 6] = [0, 2, 3, 4, 5, 6];

/// How long opening a scan and predicting its pattern may take.
const OPEN_TIMEOUT: Duration = Duration::from_secs(90);

/// A served app open in a browser whose compute start-up has finished.
pub struct EditorPage {
    /// The browser showing the app.
    pub browser: Browser,
    server: StaticServer,
}

impl EditorPage {
    /// Serves the built app and opens it in `mode`, waiting for start-up to finish.
    pub async fn open(mode: ComputeMode) -> Self {
        Self::open_with(mode, "", None).await
    }

    /// Like [`EditorPage::open`], with `fragment` (e.g. `#design=v1.…`) after the app's address
    /// and downloads saved into `downloads`.
    pub async fn open_with(mode: ComputeMode, fragment: &str, downloads: Option<&Path>) -> Self {
        let server = StaticServer::start(&dist_dir());
        let browser = Browser::launch_with(mode, downloads).await;
        browser
            .client
            .goto(&format!("{}{}{fragment}", server.url(), mode.query()))
            .await
            .unwrap();
        let status = wait_for_compute_status(&browser.client).await;
        assert_eq!(status.state, "ready", "{}", status.text);
        Self { browser, server }
    }

    /// The WebDriver session.
    pub fn client(&self) -> &Client {
        &self.browser.client
    }

    /// Stops the app's server and checks that its port is closed: the network is gone.
    pub fn stop_server(&mut self) {
        self.server.stop();
        assert!(
            std::net::TcpStream::connect(("127.0.0.1", self.server.port())).is_err(),
            "the server is really gone"
        );
    }

    /// The app's address (without a fragment).
    pub fn url(&self) -> String {
        self.server.url()
    }

    /// The share link the page shows after "Copy link".
    pub async fn share_link(&self) -> String {
        let value = self
            .script(r##"return document.getElementById("share-link").value;"##)
            .await;
        value.as_str().unwrap().to_string()
    }

    /// Ends the browser session.
    pub async fn close(self) {
        self.browser.close().await;
    }

    /// Clicks `#id` (or any CSS selector), scrolled to the middle of the window first as a user
    /// would: WebDriver clicks the middle of an element's visible part, which for a panel cut off
    /// by the window's edge can be a hole in it.
    pub async fn click(&self, selector: &str) {
        let element = self
            .client()
            .find(Locator::Css(selector))
            .await
            .unwrap_or_else(|e| panic!("no {selector}: {e}"));
        let argument = serde_json::to_value(&element).expect("an element is JSON");
        self.client()
            .execute(
                "arguments[0].scrollIntoView({block: 'center', inline: 'center'});",
                vec![argument],
            )
            .await
            .unwrap_or_else(|e| panic!("{selector} cannot be scrolled to: {e}"));
        element
            .click()
            .await
            .unwrap_or_else(|e| panic!("{selector} is not clickable: {e}"));
    }

    /// Opens a bundled sample and waits until its pattern has `panels` panels.
    pub async fn open_sample(&self, garment: &str, panels: usize) {
        self.watch_scan_status().await;
        self.click(&format!("button[data-sample='{garment}']"))
            .await;
        self.wait_for_work_done().await;
        self.wait_for_panel_count(panels).await;
    }

    /// Starts recording the `#scan-status` states from now on, for [`Self::wait_for_work_done`].
    pub async fn watch_scan_status(&self) {
        self.script(
            r##"window.ptStates = [];
               if (!window.ptStatusObserver) {
                 window.ptStatusObserver = new MutationObserver(() => {
                   const el = document.getElementById("scan-status");
                   if (el && window.ptStates[window.ptStates.length - 1] !== el.dataset.state) {
                     window.ptStates.push(el.dataset.state);
                   }
                 });
                 window.ptStatusObserver.observe(document.body,
                   { subtree: true, childList: true, attributes: true });
               }
               return true;"##,
        )
        .await;
    }

    /// Waits until `#scan-status` went `working` and then `ready` since the last
    /// [`Self::watch_scan_status`]: a scan was opened or the pattern predicted again.
    pub async fn wait_for_work_done(&self) {
        wait_for_value(
            self.client(),
            r##"const s = window.ptStates || [];
               const w = s.indexOf("working");
               const el = document.getElementById("scan-status");
               return w >= 0 && s.slice(w).includes("ready") && el.dataset.state === "ready"
                 ? s : null;"##,
            OPEN_TIMEOUT,
        )
        .await;
    }

    /// Clicks `selector` and waits until the pattern has been predicted again.
    pub async fn click_and_repredict(&self, selector: &str) {
        self.watch_scan_status().await;
        self.click(selector).await;
        self.wait_for_work_done().await;
    }

    /// The drawn panels' class slots, sorted.
    pub async fn slots(&self) -> Vec<usize> {
        let mut slots: Vec<usize> = self
            .panels()
            .await
            .into_iter()
            .filter_map(|p| p.1)
            .collect();
        slots.sort_unstable();
        slots
    }

    /// Waits until the element `selector` shows text containing `needle`.
    pub async fn wait_for_text(&self, selector: &str, needle: &str) {
        let script = format!(
            r##"const el = document.querySelector({selector:?});
               return el && el.textContent.includes({needle:?}) ? el.textContent : null;"##
        );
        wait_for_value(self.client(), &script, OPEN_TIMEOUT).await;
    }

    /// Waits until the drawn panels' class slots are `slots` (sorted).
    pub async fn wait_for_slots(&self, slots: &[usize]) {
        let want = serde_json::to_string(slots).unwrap();
        let script = format!(
            r##"const s = [...document.querySelectorAll("#pattern-svg g[data-panel]")]
                   .map(g => Number(g.dataset.slot)).sort((a, b) => a - b);
               return JSON.stringify(s) === {want:?} ? s : null;"##
        );
        wait_for_value(self.client(), &script, OPEN_TIMEOUT).await;
    }

    /// Each stitch number's mark colours (one list per number), as drawn.
    pub async fn stitch_marks(&self) -> Vec<Vec<String>> {
        let value = self
            .script(
                r##"const m = {};
                   for (const t of document.querySelectorAll("#pattern-svg text.stitch-number")) {
                     (m[t.dataset.stitch] ||= []).push(t.getAttribute("fill"));
                   }
                   return Object.values(m);"##,
            )
            .await;
        serde_json::from_value(value).unwrap()
    }

    /// Every drawn stitch's edge lengths in cm (as the page writes them, to 0.01 cm) by stitch
    /// number, and the stitch numbers the page lists as gathered.
    pub async fn seam_lengths(&self) -> (BTreeMap<String, Vec<f64>>, Vec<String>) {
        let value = self
            .script(
                r##"const lengths = {};
                   for (const e of document.querySelectorAll("#pattern-svg path.edge.stitched")) {
                     (lengths[e.dataset.stitch] ||= []).push(parseFloat(e.dataset.lengthCm));
                   }
                   const gathered = [...document.querySelectorAll("#stitch-warnings li[data-gathered='true']")]
                     .map(li => li.dataset.stitch);
                   return [lengths, gathered];"##,
            )
            .await;
        serde_json::from_value(value).unwrap()
    }

    /// The texts of the stitch warnings that are not gathered seams.
    pub async fn seam_warnings(&self) -> Vec<String> {
        let value = self
            .script(
                r##"return [...document.querySelectorAll("#stitch-warnings li[data-gathered='false']")]
                     .map(li => li.textContent);"##,
            )
            .await;
        serde_json::from_value(value).unwrap()
    }

    /// The sewing-line path (`d`) of panel `name`, if it is drawn.
    pub async fn outline(&self, name: &str) -> Option<String> {
        let value = self
            .script(&format!(
                r##"const p = document.querySelector("#pattern-svg g[data-panel='{name}'] .sewing-line");
                   return p ? p.getAttribute("d") : null;"##
            ))
            .await;
        value.as_str().map(str::to_string)
    }

    /// The width and height (cm) of panel `name`'s sewing line on the sheet, if it is drawn.
    pub async fn outline_size(&self, name: &str) -> Option<(f64, f64)> {
        let d = self.outline(name).await?;
        let path = kurbo::BezPath::from_svg(&d).expect("the sewing line is an SVG path");
        let r = kurbo::Shape::bounding_box(&path);
        Some((r.width(), r.height()))
    }

    /// The sketch pad's guide (the chosen slot's panel as shown), as fractions of the pad, y
    /// down; empty when the slot has no panel.
    pub async fn sketch_guide(&self) -> Vec<[f64; 2]> {
        let value = self
            .script(
                r##"const g = document.getElementById("sketch-canvas").dataset.guide;
                   return g ? JSON.parse(g) : [];"##,
            )
            .await;
        serde_json::from_value(value).unwrap()
    }

    /// Draws one stroke through `points` (fractions of the pad, y down) on the sketch pad with
    /// the pointer, and waits until the pad holds it.
    pub async fn draw_on_sketch_pad(&self, points: &[[f64; 2]]) {
        let count = points.len();
        let points = serde_json::to_string(points).unwrap();
        self.script(&format!(
            r##"const c = document.getElementById("sketch-canvas");
               const r = c.getBoundingClientRect();
               const at = ([x, y]) => ({{ clientX: r.left + x * r.width, clientY: r.top + y * r.height,
                                          pointerId: 1, bubbles: true }});
               const points = {points};
               c.dispatchEvent(new PointerEvent("pointerdown", at(points[0])));
               for (const p of points.slice(1)) c.dispatchEvent(new PointerEvent("pointermove", at(p)));
               c.dispatchEvent(new PointerEvent("pointerup", at(points[points.length - 1])));
               return true;"##
        ))
        .await;
        let count = format!(
            r##"const n = document.getElementById("sketch-canvas").dataset.points;
               return n === "{count}" ? n : null;"##
        );
        wait_for_value(self.client(), &count, Duration::from_secs(10)).await;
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
