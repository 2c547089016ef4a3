//! The page's speed and size, from a built `dist/`, beside the native time of the same work.
//!
//! In headless Chromium on each compute path (WebGPU is SwiftShader here), the tee sample is
//! chosen in the file picker `ROUNDS` times (the first also loads the weights), and after each
//! prediction one sleeve is switched off, then the other (two decoder-only edits), then both edits
//! are undone (the first undo recalls the worker's decoder output, the second shows the first
//! prediction again: timed apart, since native has no such step to compare). The page times
//! its own steps on the performance timeline (`web/src/stopwatch.rs`: `pt:prediction`,
//! `pt:edit` and their steps), from the file chosen to the pattern drawn; a `longtask`
//! observer records every main-thread block of 50 ms or more. Natively, on one thread, the same
//! file goes through the same steps with the same weights, one native round after each of the
//! CPU path's rounds, so that both are timed on the machine as it is then (its speed drifts by
//! half from one minute to the next here). First-load bytes are the gzipped
//! sizes of what a first visit on the CPU path fetches: the page's own requests, the service
//! worker's precache and one sample (the WebGPU module, which only a visit with a hardware
//! adapter fetches, is given apart).
//!
//! `cargo run -p e2e --example page_bench [ROUNDS]` after `python3 web/build/build_app.py` (the README's test
//! command builds both); `PT_DIST` points it at another build.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::time::Instant;

use design::Instruction;
use e2e::ComputeMode;
use e2e::editor::EditorPage;
use e2e::page::{devtools, wait_for_value};
use predict::{Device, PatternPredictor, SAMPLING_SEED, Stage, instruction_prompt, scan_cloud};
use serde_json::{Value, json};

/// The tee sample's panels.
const TEE_PANELS: usize = 6;
/// The slots the edits switch off, one after the other (the tee's sleeves).
const EDITED_SLOT: usize = 3;
const OTHER_EDITED_SLOT: usize = 4;

/// Targets of the issue on speed and size (CPU path).
const PREDICTION_TARGET_MS: f64 = 500.0;
const EDIT_TARGET_MS: f64 = 150.0;
const BLOCK_TARGET_MS: f64 = 50.0;
const NATIVE_RATIO_TARGET: f64 = 3.0;
const FIRST_LOAD_TARGET_BYTES: usize = 4_000_000;

/// One timed task of the page (`prediction` or `edit`): its total and its steps, in ms.
#[derive(Debug, Default)]
struct Task {
    total: f64,
    steps: Vec<(String, f64)>,
    longest_block: f64,
}

/// Per-step times of many runs of one kind of task.
#[derive(Default)]
struct Table {
    order: Vec<String>,
    times: BTreeMap<String, Vec<f64>>,
    totals: Vec<f64>,
    longest_block: f64,
}

impl Table {
    fn add(&mut self, task: &Task) {
        for (step, ms) in &task.steps {
            if !self.order.contains(step) {
                self.order.push(step.clone());
            }
            self.times.entry(step.clone()).or_default().push(*ms);
        }
        self.totals.push(task.total);
        self.longest_block = self.longest_block.max(task.longest_block);
    }

    fn print(&self, title: &str) {
        println!(
            "  {title}: median {:.0} ms over {} runs",
            median(&self.totals),
            self.totals.len()
        );
        for step in &self.order {
            println!("    {step:32} {:7.1} ms", median(&self.times[step]));
        }
    }
}

fn median(times: &[f64]) -> f64 {
    let mut sorted = times.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN)
}

/// Starts recording long tasks (`window.ptLongTasks`: `[start, duration]` pairs).
async fn watch_long_tasks(page: &EditorPage) {
    page.script(
        r#"window.ptLongTasks = [];
           new PerformanceObserver((list) => {
             for (const e of list.getEntries()) window.ptLongTasks.push([e.startTime, e.duration]);
           }).observe({ type: "longtask", buffered: true });
           return true;"#,
    )
    .await;
}

/// Waits for the page's `pt:<task>` measure, then takes it, its steps and the longest block
/// within it off the timeline.
async fn take_task(page: &EditorPage, task: &str) -> Task {
    let script = format!(
        r#"const all = performance.getEntriesByType("measure");
           const whole = all.find(m => m.name === "pt:{task}");
           if (!whole) return null;
           const steps = all.filter(m => m.name.startsWith("pt:{task}:"))
             .map(m => [m.name.slice("pt:{task}:".length), m.duration]);
           const end = whole.startTime + whole.duration;
           const blocks = (window.ptLongTasks || [])
             .filter(([s, d]) => s < end && s + d > whole.startTime).map(([s, d]) => d);
           const drawing = all.filter(m => m.name.startsWith("pt:draw:")
               && m.startTime >= whole.startTime && m.startTime <= end)
             .map(m => [m.name.slice(3), m.duration]);
           performance.clearMeasures();
           window.ptLongTasks = [];
           return [whole.duration, steps.concat(drawing), Math.max(0, ...blocks)];"#
    );
    let value = wait_for_value(page.client(), &script, std::time::Duration::from_secs(90)).await;
    Task {
        total: value[0].as_f64().unwrap(),
        steps: value[1]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| (s[0].as_str().unwrap().to_string(), s[1].as_f64().unwrap()))
            .collect(),
        longest_block: value[2].as_f64().unwrap(),
    }
}

/// Runs one more edit under the DevTools sampling profiler and prints where the page's thread
/// spent that time, by function (self time), the top entries first. The built wasm has no
/// function names unless `PT_KEEP_NAMES=1 python3 web/build/build_app.py` kept them.
async fn profile_one_edit(page: &EditorPage) {
    let client = page.client();
    devtools(client, "Profiler.enable", json!({})).await;
    devtools(
        client,
        "Profiler.setSamplingInterval",
        json!({ "interval": 200 }),
    )
    .await;
    devtools(client, "Profiler.start", json!({})).await;
    page.click(&format!("#slot-toggle-{EDITED_SLOT}")).await;
    page.wait_for_panel_count(TEE_PANELS - 1).await;
    let task = take_task(page, "edit").await;
    let profile = devtools(client, "Profiler.stop", json!({})).await["profile"].clone();
    let mut names = BTreeMap::new();
    for node in profile["nodes"].as_array().into_iter().flatten() {
        let frame = &node["callFrame"];
        let name = frame["functionName"].as_str().unwrap_or_default();
        let name = if name.is_empty() { "(anonymous)" } else { name };
        let file = frame["url"]
            .as_str()
            .unwrap_or_default()
            .rsplit('/')
            .next()
            .unwrap_or_default();
        names.insert(
            node["id"].as_i64().unwrap_or_default(),
            format!("{name} [{file}]"),
        );
    }
    let mut self_ms: BTreeMap<String, f64> = BTreeMap::new();
    let samples = profile["samples"].as_array().cloned().unwrap_or_default();
    let deltas = profile["timeDeltas"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    for (sample, delta) in samples.iter().zip(deltas.iter().skip(1).chain([&json!(0)])) {
        let name = names
            .get(&sample.as_i64().unwrap_or_default())
            .cloned()
            .unwrap_or_default();
        *self_ms.entry(name).or_default() += delta.as_f64().unwrap_or_default() / 1e3;
    }
    let mut ranked: Vec<(String, f64)> = self_ms.into_iter().collect();
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1));
    println!(
        "  profile of one more edit ({:.0} ms), self time on the page's thread:",
        task.total
    );
    for (name, ms) in ranked.iter().take(18) {
        let name: String = name.chars().take(110).collect();
        println!("    {ms:7.1} ms  {name}");
    }
    page.click(&format!("#slot-toggle-{EDITED_SLOT}")).await;
    page.wait_for_panel_count(TEE_PANELS).await;
    take_task(page, "edit").await;
}

/// What the page did on one compute path.
struct PageRun {
    first: Task,
    later: Table,
    edits: Table,
    /// Both edits undone: back to prompts already decoded, so the worker recalls the decoder's
    /// output (or the page shows the first prediction again) instead of running the network.
    recalled: Table,
    fetched: Vec<String>,
    status: String,
}

/// Runs `rounds` rounds on the page in `mode`, and one round of `native` after each.
async fn run_page(
    mode: ComputeMode,
    scan: &Path,
    rounds: usize,
    mut native: Option<&mut Native>,
) -> PageRun {
    let page = EditorPage::open(mode).await;
    let status = page
        .script(r#"return document.getElementById("compute-status").textContent;"#)
        .await
        .as_str()
        .unwrap_or_default()
        .to_string();
    watch_long_tasks(&page).await;
    let (mut first, mut later, mut edits) = (None, Table::default(), Table::default());
    let mut recalled = Table::default();
    for _ in 0..rounds {
        page.watch_scan_status().await;
        page.upload(scan).await;
        page.wait_for_work_done().await;
        page.wait_for_panel_count(TEE_PANELS).await;
        let task = take_task(&page, "prediction").await;
        match first {
            None => first = Some(task),
            Some(_) => later.add(&task),
        }
        for (slot, count) in [
            (EDITED_SLOT, TEE_PANELS - 1),
            (OTHER_EDITED_SLOT, TEE_PANELS - 2),
        ] {
            page.click(&format!("#slot-toggle-{slot}")).await;
            page.wait_for_panel_count(count).await;
            edits.add(&take_task(&page, "edit").await);
        }
        for (button, count) in [("#undo", TEE_PANELS - 1), ("#undo", TEE_PANELS)] {
            page.click(button).await;
            page.wait_for_panel_count(count).await;
            recalled.add(&take_task(&page, "edit").await);
        }
        if let Some(native) = native.as_mut() {
            native.round().await;
        }
    }
    if mode == ComputeMode::Cpu {
        profile_one_edit(&page).await;
    }
    let fetched = page
        .script(
            r#"return [location.href, ...performance.getEntriesByType("resource").map(r => r.name)];"#,
        )
        .await;
    let origin = page.url();
    let fetched = fetched
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .filter_map(|url| url.strip_prefix(origin.as_str()).map(str::to_string))
        .collect();
    page.close().await;
    PageRun {
        first: first.expect("at least one round"),
        later,
        edits,
        recalled,
        fetched,
        status,
    }
}

/// The files a first visit fetches (relative to `dist`): the page's requests, the service
/// worker and its precache, and `sample`.
fn first_load_files(dist: &Path, fetched: &[String], sample: &str) -> BTreeSet<String> {
    let sw = std::fs::read_to_string(dist.join("sw.js")).expect("the built service worker");
    let precache = sw
        .lines()
        .find_map(|l| l.strip_prefix("const PRECACHE = "))
        .and_then(|l| serde_json::from_str::<Vec<String>>(l.trim_end_matches(';')).ok())
        .expect("sw.js lists its precache");
    let mut files: BTreeSet<String> = precache.into_iter().collect();
    for url in fetched {
        let path = url
            .trim_start_matches('/')
            .split(['?', '#'])
            .next()
            .unwrap_or_default();
        files.insert(if path.is_empty() {
            "index.html".into()
        } else {
            path.to_string()
        });
    }
    files.insert("sw.js".to_string());
    files.insert(sample.to_string());
    files.retain(|f| dist.join(f).is_file());
    files
}

/// The size of `bytes` gzipped at the highest level (deflate plus gzip's 18-byte frame).
fn gzipped(bytes: &[u8]) -> usize {
    miniz_oxide::deflate::compress_to_vec(bytes, 9).len() + 18
}

/// The same work natively on one thread: read, sample, predict, and the same edits.
struct Native {
    predictor: PatternPredictor,
    scan: PathBuf,
    predictions: Table,
    edits: Table,
}

impl Native {
    /// The committed weights from `dist`, for the scan file `scan`.
    fn new(dist: &Path, scan: &Path) -> Self {
        let config =
            std::fs::read_to_string(dist.join("weights/personaltailor.config.json")).unwrap();
        let weights = std::fs::read(dist.join("weights/personaltailor.bpk")).unwrap();
        Self {
            predictor: PatternPredictor::from_bytes(&config, &weights, Device::flex()).unwrap(),
            scan: scan.to_path_buf(),
            predictions: Table::default(),
            edits: Table::default(),
        }
    }

    /// One prediction and the two edits, timed.
    async fn round(&mut self) {
        let (predictor, scan) = (&self.predictor, &self.scan);
        let steps = RefCell::new(Vec::new());
        let started = Instant::now();
        let last = RefCell::new(started);
        let lap = |name: String| {
            let now = Instant::now();
            let ms = (now - *last.borrow()).as_secs_f64() * 1e3;
            steps.borrow_mut().push((name, ms));
            *last.borrow_mut() = now;
        };
        let bytes = std::fs::read(scan).unwrap();
        lap("read file".into());
        let mesh = scan_import::read_scan(&bytes).unwrap();
        lap("parse mesh".into());
        let cloud = scan_cloud(&mesh, SAMPLING_SEED);
        lap("sample points".into());
        let pause = async |stage: Stage| lap(stage.to_string());
        let recognized = predictor.recognize(&cloud, &pause).await.unwrap();
        let predicted = predictor
            .predict_paused(&recognized.scan, &recognized.prompt(), &pause)
            .await
            .unwrap();
        assert_eq!(predicted.pattern.panels.len(), TEE_PANELS);
        self.predictions.add(&Task {
            total: started.elapsed().as_secs_f64() * 1e3,
            steps: steps.take(),
            longest_block: 0.0,
        });
        let on = Instruction::from_active(&recognized.found());
        let one_off = on.switched(EDITED_SLOT, false);
        let both_off = one_off.switched(OTHER_EDITED_SLOT, false);
        for instruction in [one_off, both_off] {
            let started = Instant::now();
            *last.borrow_mut() = started;
            let prompt = instruction_prompt(&instruction);
            predictor
                .predict_paused(&recognized.scan, &prompt, &pause)
                .await
                .unwrap();
            self.edits.add(&Task {
                total: started.elapsed().as_secs_f64() * 1e3,
                steps: steps.take(),
                longest_block: 0.0,
            });
        }
    }
}

fn verdict(met: bool) -> &'static str {
    if met { "met" } else { "NOT met" }
}

fn main() {
    // SAFETY: no other thread exists yet. One thread natively, as the page has.
    unsafe { std::env::set_var("RAYON_NUM_THREADS", "1") };
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .expect("a runtime")
        .block_on(bench());
}

async fn bench() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|r| r.parse().ok())
        .unwrap_or(4)
        .max(2);
    // Chromium takes only canonical paths for the file picker.
    let dist = e2e::dist_dir().canonicalize().expect("the built app");
    let scan = dist.join("samples/tee.glb");
    println!("page_bench: {} rounds on {}", rounds, dist.display());

    let mut native = Native::new(&dist, &scan);
    let mut cpu = None;
    for (mode, name) in [(ComputeMode::Cpu, "cpu"), (ComputeMode::WebGpu, "webgpu")] {
        let run = run_page(
            mode,
            &scan,
            rounds,
            (mode == ComputeMode::Cpu).then_some(&mut native),
        )
        .await;
        println!("\npage, {name} mode: {}", run.status);
        println!(
            "  first prediction (weights loaded too): {:.0} ms",
            run.first.total
        );
        for (step, ms) in &run.first.steps {
            println!("    {step:32} {ms:7.1} ms");
        }
        run.later.print("later predictions");
        run.edits.print("edits (one sleeve off, then the other)");
        run.recalled
            .print("both edits undone (decoder output recalled, not a target)");
        println!(
            "  longest main-thread block: {:.0} ms",
            run.later
                .longest_block
                .max(run.edits.longest_block)
                .max(run.recalled.longest_block)
                .max(run.first.longest_block)
        );
        if mode == ComputeMode::Cpu {
            cpu = Some(run);
        }
    }
    let cpu = cpu.expect("the CPU run");

    let (native, native_edits) = (native.predictions, native.edits);
    println!("\nnative, one thread (flex), the same file and weights, after each CPU round:");
    native.print("predictions");
    native_edits.print("edits");

    let files = first_load_files(&dist, &cpu.fetched, "samples/tee.glb");
    let mut first_load = 0;
    println!("\nfirst load, gzipped:");
    for file in &files {
        let bytes = std::fs::read(dist.join(file)).unwrap();
        let size = gzipped(&bytes);
        first_load += size;
        if size > 50_000 {
            println!("  {file:48} {:9} B raw {:9} B gzipped", bytes.len(), size);
        }
    }
    println!("  {} files, {first_load} B gzipped in all", files.len());
    let webgpu_module: usize = ["web_gpu.js", "web_gpu_bg.wasm"]
        .iter()
        .map(|file| gzipped(&std::fs::read(dist.join(file)).unwrap()))
        .sum();
    println!(
        "  the WebGPU module, fetched too where a WebGPU path is worth trying: {webgpu_module} B gzipped"
    );

    let prediction = median(&cpu.later.totals);
    let edit = median(&cpu.edits.totals);
    let later_block = cpu.later.longest_block.max(cpu.edits.longest_block);
    let first_block = cpu.first.longest_block;
    let ratio = prediction / median(&native.totals);
    let edit_ratio = edit / median(&native_edits.totals);
    println!("\ntargets (CPU path):");
    println!(
        "  page prediction {prediction:.0} ms <= {PREDICTION_TARGET_MS} ms: {}",
        verdict(prediction <= PREDICTION_TARGET_MS)
    );
    println!(
        "  page edit {edit:.0} ms <= {EDIT_TARGET_MS} ms: {}",
        verdict(edit <= EDIT_TARGET_MS)
    );
    println!(
        "  longest block, later predictions and edits {later_block:.0} ms <= {BLOCK_TARGET_MS} ms: {}",
        verdict(later_block <= BLOCK_TARGET_MS)
    );
    println!(
        "  longest block, first prediction {first_block:.0} ms <= {BLOCK_TARGET_MS} ms: {}",
        verdict(first_block <= BLOCK_TARGET_MS)
    );
    println!(
        "  page / native, prediction {ratio:.1}x <= {NATIVE_RATIO_TARGET}x: {}",
        verdict(ratio <= NATIVE_RATIO_TARGET)
    );
    println!(
        "  page / native, edit {edit_ratio:.1}x <= {NATIVE_RATIO_TARGET}x: {}",
        verdict(edit_ratio <= NATIVE_RATIO_TARGET)
    );
    println!(
        "  first load {first_load} B <= {FIRST_LOAD_TARGET_BYTES} B: {}",
        verdict(first_load <= FIRST_LOAD_TARGET_BYTES)
    );
}
