//! The editor in a real browser with the trained network, with WebGPU and on the CPU: samples
//! give their panels, edits predict the pattern again and undo restores it, and broken files give
//! their message.

use e2e::editor::{EditorPage, TEE_SLOTS};
use e2e::page::wait_for_value;
use e2e::{ComputeMode, checkout_dir};
use std::path::PathBuf;
use std::time::Duration;

/// The four sleeve slots.
const SLEEVE_SLOTS: [usize; 4] = [3, 4, 5, 6];

/// Every stitch number is written once on each of its two edges, in one colour; there is one.
async fn assert_stitches_pair_up(page: &EditorPage) {
    let marks = page.stitch_marks().await;
    assert!(
        !marks.is_empty(),
        "the network predicts at least one stitch"
    );
    for colours in &marks {
        assert_eq!(colours.len(), 2, "{marks:?}");
        assert_eq!(colours[0], colours[1], "{marks:?}");
    }
}

/// Every stitch drawn that is not a gathered seam has two edges whose lengths, as the page
/// measures them, differ by at most the 1 mm truing promises (and the page's 0.01 cm rounding);
/// the page lists no mismatch; `at_least` stitches are drawn.
async fn assert_seams_trued(page: &EditorPage, at_least: usize, what: &str) {
    let (lengths, gathered) = page.seam_lengths().await;
    assert!(lengths.len() >= at_least, "{what}: {lengths:?}");
    for (stitch, sides) in &lengths {
        assert_eq!(sides.len(), 2, "{what}: stitch {stitch}: {sides:?}");
        if !gathered.contains(stitch) {
            let difference = (sides[0] - sides[1]).abs();
            assert!(
                difference <= 0.1 + 0.01,
                "{what}: stitch {stitch}: {sides:?}"
            );
        }
    }
    let warnings = page.seam_warnings().await;
    assert!(warnings.is_empty(), "{what}: {warnings:?}");
}

async fn a_sample_gives_its_panels(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    assert_eq!(page.slots().await, TEE_SLOTS);
    let names: Vec<String> = page.panels().await.into_iter().map(|p| p.0).collect();
    assert!(names.contains(&"top_front".to_string()), "{names:?}");
    assert_stitches_pair_up(page).await;
    // The network alone leaves the tee's stitched edges up to 2.4 cm apart.
    assert_seams_trued(page, 12, "the tee sample").await;
    let points = page
        .script(r##"return document.getElementById("scan-canvas").dataset.points;"##)
        .await;
    assert_eq!(
        points.as_str(),
        Some(predict::SCAN_POINTS.to_string().as_str())
    );
    let lengths = page
        .script(
            r##"return [...document.querySelectorAll("#pattern-svg path.edge title")]
                   .map(t => t.textContent);"##,
        )
        .await;
    let first = lengths[0].as_str().unwrap();
    assert!(
        first.contains(" edge 1: ") && first.contains(" cm"),
        "{first}"
    );
    page.script(
        r##"const s = document.getElementById("units"); s.value = "in";
           s.dispatchEvent(new Event("change")); return true;"##,
    )
    .await;
    let first = page
        .script(r##"return document.querySelector("#pattern-svg path.edge title").textContent;"##)
        .await;
    let first = first.as_str().unwrap();
    assert!(first.contains(" in") && !first.contains(" cm"), "{first}");

    let cut_lines = r##"return document.querySelectorAll("#pattern-svg .cut-line").length;"##;
    assert_eq!(page.script(cut_lines).await.as_u64(), Some(6));
    page.click("#seam-allowance").await;
    assert_eq!(page.script(cut_lines).await.as_u64(), Some(0));

    page.click("#pattern-svg g[data-panel='top_front'] .sewing-line")
        .await;
    let info = page
        .script(r##"const p = document.getElementById("panel-info"); return p ? [p.dataset.panel, p.textContent] : null;"##)
        .await;
    assert_eq!(info[0].as_str(), Some("top_front"), "{info:?}");
    assert!(
        info[1].as_str().unwrap().contains("Front bodice"),
        "{info:?}"
    );

    // The settings as they were, for the flows after this one on the same page.
    page.script(
        r##"const s = document.getElementById("units"); s.value = "cm";
           s.dispatchEvent(new Event("change")); return true;"##,
    )
    .await;
    page.click("#seam-allowance").await;
    assert_eq!(page.script(cut_lines).await.as_u64(), Some(6));
}

async fn toggling_the_sleeves_off_removes_them_and_undo_restores(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    for slot in SLEEVE_SLOTS {
        page.click_and_repredict(&format!("#slot-toggle-{slot}"))
            .await;
    }
    assert_eq!(page.slots().await, [0, 2]);
    assert_stitches_pair_up(page).await;

    page.click_and_repredict("#undo").await;
    assert_eq!(page.slots().await, [0, 2, 6]);
    page.watch_scan_status().await;
    page.press_undo_keys(false).await;
    page.wait_for_work_done().await;
    assert_eq!(page.slots().await, [0, 2, 5, 6]);
    page.watch_scan_status().await;
    page.press_undo_keys(false).await;
    page.wait_for_work_done().await;
    page.click_and_repredict("#undo").await;
    assert_eq!(page.slots().await, TEE_SLOTS);
    assert_stitches_pair_up(page).await;
    page.watch_scan_status().await;
    page.press_undo_keys(true).await;
    page.wait_for_work_done().await;
    assert_eq!(page.slots().await, [0, 2, 4, 5, 6]);
    page.click_and_repredict("#redo").await;
    assert_eq!(page.slots().await, [0, 2, 5, 6]);
}

/// The slots a garment type uses, sorted.
fn garment_slots(garment: &str) -> Vec<usize> {
    let active = design::garment_types::garment_slots(garment).unwrap();
    (0..active.len()).filter(|&s| active[s]).collect()
}

async fn a_prompt_changes_the_garment_and_undo_restores(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    page.type_prompt("make it a dress").await;
    page.wait_for_text("#prompt-preview", "dress").await;
    page.click_and_repredict("#prompt-apply").await;
    let dress = garment_slots("dress");
    assert_ne!(dress, TEE_SLOTS);
    page.wait_for_slots(&dress).await;
    assert_seams_trued(page, 12, "the tee made a dress").await;
    page.click_and_repredict("#undo").await;
    page.wait_for_slots(&TEE_SLOTS).await;
}

/// The drawn height (cm on the sheet) of panel `name`'s sewing line.
async fn drawn_height(page: &EditorPage, name: &str) -> f64 {
    page.script(&format!(
        r##"return document.querySelector("#pattern-svg g[data-panel='{name}'] .sewing-line").getBBox().height;"##
    ))
    .await
    .as_f64()
    .unwrap()
}

async fn a_knee_length_skirt_shortens_the_dress_and_undo_restores_it(page: &EditorPage) {
    page.open_sample("dress", 8).await;
    let slots = page.slots().await;
    let before = page.outline("skirt_front").await.unwrap();
    let (front, back) = (
        drawn_height(page, "skirt_front").await,
        drawn_height(page, "skirt_back").await,
    );
    page.type_prompt("make the skirt knee-length").await;
    page.wait_for_text("#prompt-preview", "skirt: hem at the knee")
        .await;
    page.click_and_repredict("#prompt-apply").await;
    assert_eq!(page.slots().await, slots, "a length changes no panel kind");
    // The dress sample's skirt ends about 5 cm below the templates' body's knee (natively the
    // two panels come out 8 and 10 cm shorter).
    let (front_after, back_after) = (
        drawn_height(page, "skirt_front").await,
        drawn_height(page, "skirt_back").await,
    );
    assert!(front_after < front - 3.0, "{front} -> {front_after}");
    assert!(back_after < back - 3.0, "{back} -> {back_after}");
    assert_seams_trued(page, 12, "the knee-length dress").await;
    page.click_and_repredict("#undo").await;
    assert_eq!(page.outline("skirt_front").await.unwrap(), before);
}

async fn a_prompt_preview_names_unknown_words_before_it_applies(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    page.type_prompt("no sleeves with zorblax").await;
    let preview = page
        .script(
            r##"const p = document.getElementById("prompt-preview");
               const u = document.getElementById("prompt-unknown");
               return p && u ? [p.textContent, u.dataset.words] : null;"##,
        )
        .await;
    let text = preview[0].as_str().unwrap();
    assert!(text.contains("remove"), "{text}");
    assert!(text.contains("sleeve"), "{text}");
    assert_eq!(preview[1].as_str(), Some("zorblax"), "{preview:?}");
    assert_eq!(page.panels().await.len(), 6, "nothing changes before Apply");
    page.click_and_repredict("#prompt-apply").await;
    assert_eq!(page.slots().await, [0, 2]);
    page.click_and_repredict("#undo").await;
    assert_eq!(page.slots().await, TEE_SLOTS);
}

/// A folder of broken scans: each file's name, bytes and a phrase its message must contain.
fn broken_scans(dir: &std::path::Path) -> Vec<(PathBuf, &'static str)> {
    let tee = std::fs::read(checkout_dir().join("public/samples/tee.glb")).unwrap();
    let draco = r##"{"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],
        "extensionsRequired":["KHR_draco_mesh_compression"],"meshes":[{"primitives":[{"attributes":{},
        "extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}}}]}],
        "buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAAAAA=="}],
        "bufferViews":[{"buffer":0,"byteLength":4}]}"##;
    // Three float32 vertices, (0,0,0), (30,0,0), (0,40,0): one triangle.
    let triangle = r##"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
          "min":[0,0,0],"max":[30,40,0]}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAADwQQAAAAAAAAAAAAAAAAAAIEIAAAAA"}]}"##;
    let meshopt = draco.replace("KHR_draco_mesh_compression", "EXT_meshopt_compression");
    let points = triangle.replace(
        r#"{"attributes":{"POSITION":0}}"#,
        r#"{"attributes":{"POSITION":0},"mode":0}"#,
    );
    assert_ne!(points, triangle);
    let huge = vec![b' '; (scan_import::MAX_FILE_BYTES + 1024 * 1024) as usize];
    let files: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "notes.glb",
            b"these are not the droids".to_vec(),
            "not a glTF file",
        ),
        ("truncated.glb", tee[..tee.len() / 3].to_vec(), "truncated"),
        ("draco.gltf", draco.as_bytes().to_vec(), "Draco"),
        ("meshopt.gltf", meshopt.into_bytes(), "meshopt-compressed"),
        ("points.gltf", points.into_bytes(), "no triangle meshes"),
        (
            "huge.glb",
            huge,
            "too large: 65.0 MiB, the limit is 64.0 MiB",
        ),
        ("triangle.gltf", triangle.as_bytes().to_vec(), "1 triangle"),
    ];
    files
        .into_iter()
        .map(|(name, bytes, phrase)| {
            let path = dir.join(name);
            std::fs::write(&path, bytes).unwrap();
            (path, phrase)
        })
        .collect()
}

async fn each_broken_scan_gives_its_message_and_the_page_stays_usable(page: &EditorPage) {
    let dir = tempfile::tempdir().unwrap();
    let scans = broken_scans(dir.path());
    let mut previous: Option<String> = None;
    for (i, (path, phrase)) in scans.iter().enumerate() {
        page.upload(path).await;
        page.wait_for_scan_state("failed").await;
        let (kind, text) = page.wait_for_message().await;
        println!("{}: {text}", path.display());
        assert_eq!(kind, "error", "{text}");
        assert!(text.contains(phrase), "{}: {text}", path.display());
        let name = path.file_name().unwrap().to_str().unwrap();
        assert!(text.contains(name), "{text}");
        // A broken file after a broken file replaces its message.
        if let Some(previous) = &previous {
            assert!(!text.contains(previous.as_str()), "{text}");
        }
        previous = Some(name.to_string());
        // After the first and the last, a sample still predicts and clears the message (a
        // sample after each one cost a prediction each, 12 s on SwiftShader).
        if i == 0 || i + 1 == scans.len() {
            page.open_sample("tee", TEE_SLOTS.len()).await;
            let gone = page
                .script(r##"return document.getElementById("message") === null;"##)
                .await;
            assert_eq!(gone.as_bool(), Some(true), "a new scan clears the message");
            previous = None;
        }
    }
}

/// The lengths of every drawn edge summed, in cm, read from their titles ("…, edge 1: 23.4 cm").
async fn drawn_edge_length(page: &EditorPage) -> f64 {
    let lengths = page
        .script(
            r##"return [...document.querySelectorAll("#pattern-svg path.edge title")]
                   .map(t => parseFloat(/edge \d+: ([\d.]+) cm/.exec(t.textContent)[1]));"##,
        )
        .await;
    lengths
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|l| l.as_f64())
        .sum()
}

/// The frame line beside the scan.
async fn frame_line(page: &EditorPage) -> String {
    let line = page
        .script(r##"const p = document.getElementById("scan-frame"); return p ? p.textContent : null;"##)
        .await;
    line.as_str().unwrap_or_default().to_string()
}

async fn a_file_from_elsewhere_shows_its_frame_and_a_unit_override_predicts_again(
    page: &EditorPage,
) {
    // ChromeDriver takes only canonical paths.
    let tee = checkout_dir()
        .join("tests/fixtures/wild/gpg_tee_maya_units.glb")
        .canonicalize()
        .unwrap();
    page.watch_scan_status().await;
    page.upload(&tee).await;
    page.wait_for_work_done().await;
    let assumed = frame_line(page).await;
    assert!(
        assumed.starts_with("Read as centimetres, Y up, front towards "),
        "{assumed}"
    );
    let panels = page.panels().await.len();
    assert_eq!(panels, 6, "a tee has six panels");
    let before = drawn_edge_length(page).await;

    // Inches instead: the same file 2.54 times the size, predicted again at once (the network
    // sees a larger garment, so the pattern grows by about as much, not exactly).
    page.watch_scan_status().await;
    page.script(
        r##"const s = document.getElementById("frame-unit"); s.value = "in";
           s.dispatchEvent(new Event("change")); return true;"##,
    )
    .await;
    page.wait_for_work_done().await;
    let chosen = frame_line(page).await;
    assert!(chosen.starts_with("Read as inches, "), "{chosen}");
    page.wait_for_text("#scan-notes", "unit: inches, as chosen")
        .await;
    let ratio = drawn_edge_length(page).await / before;
    assert!(
        (1.8..3.5).contains(&ratio),
        "edge lengths scaled by {ratio}"
    );

    // A quarter turn about the vertical turns the front a quarter; "As read" undoes every choice.
    page.watch_scan_status().await;
    page.click("#turn-y").await;
    page.wait_for_work_done().await;
    let turned = frame_line(page).await;
    assert!(turned.starts_with("Read as inches, Y up, "), "{turned}");
    assert_ne!(turned, chosen);
    page.watch_scan_status().await;
    page.click("#frame-as-read").await;
    page.wait_for_work_done().await;
    assert_eq!(frame_line(page).await, assumed);
    assert_eq!(page.panels().await.len(), panels);
    let again = drawn_edge_length(page).await;
    assert!(
        (again - before).abs() < 1e-6 * before,
        "{again} vs {before}"
    );
}

/// The length in cm, on `panel`'s side, of its stitched edges sewn to `other`.
async fn shared_seam_length(page: &EditorPage, panel: &str, other: &str) -> f64 {
    let value = page
        .script(&format!(
            r##"const edges = name => [...document.querySelectorAll(
                     `#pattern-svg g[data-panel='${{name}}'] path.edge.stitched`)];
               const theirs = new Set(edges("{other}").map(e => e.dataset.stitch));
               return edges("{panel}").filter(e => theirs.has(e.dataset.stitch))
                 .reduce((sum, e) => sum + parseFloat(e.dataset.lengthCm), 0);"##
        ))
        .await;
    value.as_f64().expect("a length")
}

/// Every panel's outline on the sheet, by name.
async fn outlines(page: &EditorPage) -> Vec<(String, Option<String>)> {
    let mut all = Vec::new();
    for (name, _) in page.panels().await {
        let outline = page.outline(&name).await;
        all.push((name, outline));
    }
    all
}

async fn a_sketched_panel_follows_its_sketch_and_undo_takes_it_back(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    let first = outlines(page).await;
    page.click("#pattern-svg g[data-panel='top_back'] .sewing-line")
        .await;
    let chosen = page
        .script(r##"return document.getElementById("sketch-slot").value;"##)
        .await;
    assert_eq!(
        chosen.as_str(),
        Some("2"),
        "selecting a panel picks its slot"
    );
    assert!(
        page.sketch_guide().await.len() >= 3,
        "the pad shows the back as its guide"
    );
    let before = page.outline("top_back").await.unwrap();
    // A trapezoid over the pad, wider at the bottom (y down).
    let corners = [[0.2, 0.1], [0.8, 0.1], [0.9, 0.9], [0.1, 0.9], [0.2, 0.1]];
    page.draw_on_sketch_pad(&corners).await;
    page.click_and_repredict("#sketch-apply").await;
    let sketch_is = |state: &str| {
        format!(
            r##"const s = document.querySelector(".slot-toggle[data-slot='2']").dataset.sketch;
                return s === "{state}" ? s : null;"##
        )
    };
    let (is_sketched, not_sketched) = (sketch_is("true"), sketch_is("false"));
    wait_for_value(page.client(), &is_sketched, Duration::from_secs(10)).await;
    assert_eq!(page.slots().await, TEE_SLOTS, "a sketched slot stays on");
    let sketched = page.outline("top_back").await.unwrap();
    // The back drawn as sketched: its outline on the sheet against the pad's corners (both with
    // y down), each scaled to its bounding box.
    let drawn: Vec<kurbo::Point> = corners[..4]
        .iter()
        .map(|[x, y]| kurbo::Point::new(*x, *y))
        .collect();
    let iou = |d: &str| {
        let path = kurbo::BezPath::from_svg(d).expect("the sewing line is an SVG path");
        pattern::sketch_fit::shape_iou(&pattern::geometry::flatten_path(&path, 0.05), &drawn)
    };
    let (iou_before, iou_after) = (iou(&before), iou(&sketched));
    assert!(
        iou_after >= 0.9 && iou_after > iou_before + 0.05,
        "the back follows the sketch: IoU {iou_before:.3} before, {iou_after:.3} after"
    );
    assert_seams_trued(page, 12, "the tee with a sketched back").await;
    page.click_and_repredict("#undo").await;
    wait_for_value(page.client(), &not_sketched, Duration::from_secs(10)).await;
    assert_eq!(
        outlines(page).await,
        first,
        "undo shows the first prediction again, every outline as it was"
    );
    page.click_and_repredict("#redo").await;
    wait_for_value(page.client(), &is_sketched, Duration::from_secs(10)).await;
    assert_eq!(page.outline("top_back").await.unwrap(), sketched);
    page.click_and_repredict("#sketch-clear").await;
    wait_for_value(page.client(), &not_sketched, Duration::from_secs(10)).await;
}

async fn a_sleeve_drawn_longer_grows_and_its_stitched_partner_follows(page: &EditorPage) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    let first = outlines(page).await;
    let size = async |name: &str| page.outline_size(name).await.unwrap();
    let (sleeve, mirror) = (size("sleeve_lf").await, size("sleeve_rf").await);
    let sewn_along = shared_seam_length(page, "sleeve_lb", "sleeve_lf").await;
    page.click("#pattern-svg g[data-panel='sleeve_lf'] .sewing-line")
        .await;
    // The tee's front sleeve runs along its panel's x, from the armhole at the right of the
    // guide to the cuff at its left: the guide drawn again with its cuff 60% further out.
    let guide = page.sketch_guide().await;
    assert!(guide.len() >= 3, "the pad shows the sleeve as its guide");
    let right = guide.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
    let mut drawn: Vec<[f64; 2]> = guide
        .iter()
        .map(|&[x, y]| [right - (right - x) * 1.6, y])
        .collect();
    drawn.push(drawn[0]);
    page.draw_on_sketch_pad(&drawn).await;
    page.click_and_repredict("#sketch-apply").await;
    let (sleeve_after, mirror_after) = (size("sleeve_lf").await, size("sleeve_rf").await);
    // The sleeve is as long as it was drawn; its cuff as wide as before.
    let grown = sleeve_after.0 - sleeve.0;
    assert!(
        (sleeve_after.0 / sleeve.0 - 1.6).abs() < 0.1 && (sleeve_after.1 - sleeve.1).abs() < 1.0,
        "the sleeve drawn 1.6 times as long: {sleeve:.1?} cm -> {sleeve_after:.1?} cm"
    );
    // The back half's seams with it, along the sleeve's length, grow with it; the right sleeve,
    // its mirror image, grows as much.
    let (seams, seams_after) = (
        sewn_along,
        shared_seam_length(page, "sleeve_lb", "sleeve_lf").await,
    );
    assert!(
        seams_after - seams > 0.7 * grown,
        "the back half's seams with the sleeve follow its {grown:.1} cm: {seams:.1} -> {seams_after:.1} cm"
    );
    assert!(
        (mirror_after.0 - mirror.0 - grown).abs() < 1.0,
        "the right sleeve grows as the left: {mirror:.1?} -> {mirror_after:.1?} cm, the left by {grown:.1} cm"
    );
    assert_seams_trued(page, 12, "the tee with a longer sleeve").await;
    page.click_and_repredict("#undo").await;
    assert_eq!(
        outlines(page).await,
        first,
        "undo shows the first prediction again, every outline as it was"
    );
}

async fn when_the_gpu_device_is_lost_the_page_moves_to_the_cpu_and_keeps_the_design(
    page: &EditorPage,
) {
    page.open_sample("tee", TEE_SLOTS.len()).await;
    page.click_and_repredict("#slot-toggle-3").await;
    let before = page.slots().await;
    assert!(!before.contains(&3), "{before:?}");

    page.watch_scan_status().await;
    // What a driver reset does, asked of the network worker (web/src/worker_protocol.rs).
    page.script(r#"globalThis.ptNetworkWorker.postMessage({ json: '"LoseGpu"' }); return true;"#)
        .await;
    let script = r#"const el = document.getElementById("compute-status");
                    return el.dataset.backend === "cpu" ? el.textContent : null;"#;
    let status = wait_for_value(page.client(), script, Duration::from_secs(60)).await;
    assert!(
        status.as_str().unwrap().contains("GPU device was lost"),
        "{status}"
    );
    page.wait_for_work_done().await;
    assert_eq!(page.slots().await, before, "the design is kept");

    page.click_and_repredict("#slot-toggle-4").await;
    let after = page.slots().await;
    assert!(
        !after.contains(&4),
        "the CPU predicts the next edit: {after:?}"
    );
    page.click_and_repredict("#undo").await;
    assert_eq!(page.slots().await, before, "undo still works");
}

/// Declares each flow as a test on the CPU path, on a page of its own.
macro_rules! on_the_cpu {
    ($($flow:ident: $test:ident),* $(,)?) => {$(
        #[tokio::test]
        async fn $test() {
            let page = EditorPage::open(ComputeMode::Cpu).await;
            $flow(&page).await;
            page.close().await;
        }
    )*};
}

on_the_cpu!(
    a_sample_gives_its_panels: cpu_a_sample_gives_its_panels,
    toggling_the_sleeves_off_removes_them_and_undo_restores:
        cpu_toggling_the_sleeves_off_removes_them_and_undo_restores,
    a_prompt_changes_the_garment_and_undo_restores: cpu_a_prompt_makes_a_dress,
    a_knee_length_skirt_shortens_the_dress_and_undo_restores_it:
        cpu_a_knee_length_skirt_shortens_the_dress,
    a_prompt_preview_names_unknown_words_before_it_applies:
        cpu_a_prompt_preview_names_unknown_words,
    each_broken_scan_gives_its_message_and_the_page_stays_usable:
        cpu_each_broken_scan_gives_its_message,
    a_file_from_elsewhere_shows_its_frame_and_a_unit_override_predicts_again:
        cpu_a_file_from_elsewhere_shows_its_frame_and_a_unit_override_predicts_again,
    a_sketched_panel_follows_its_sketch_and_undo_takes_it_back:
        cpu_a_sketched_panel_follows_its_sketch,
    a_sleeve_drawn_longer_grows_and_its_stitched_partner_follows:
        cpu_a_sleeve_drawn_longer_grows_and_its_partner_follows,
);

/// Every flow above on WebGPU, one after the other on one page, and last the GPU device lost.
/// SwiftShader compiles the network's kernels anew for each page (about 20 s of its first
/// prediction, where a later one takes 11 s), so the flows share the page that compiled them:
/// each opens its own scan, and leaves the page's settings as it found them. The first flow
/// that fails ends the test; its name is printed before it runs.
#[tokio::test]
async fn webgpu_every_flow_passes_on_one_page_and_a_lost_device_moves_it_to_the_cpu() {
    let page = EditorPage::open(ComputeMode::WebGpu).await;
    macro_rules! run {
        ($($flow:ident),* $(,)?) => {$(
            println!("webgpu: {}", stringify!($flow));
            $flow(&page).await;
        )*};
    }
    run!(
        a_sample_gives_its_panels,
        toggling_the_sleeves_off_removes_them_and_undo_restores,
        a_prompt_changes_the_garment_and_undo_restores,
        a_knee_length_skirt_shortens_the_dress_and_undo_restores_it,
        a_prompt_preview_names_unknown_words_before_it_applies,
        each_broken_scan_gives_its_message_and_the_page_stays_usable,
        a_file_from_elsewhere_shows_its_frame_and_a_unit_override_predicts_again,
        a_sketched_panel_follows_its_sketch_and_undo_takes_it_back,
        a_sleeve_drawn_longer_grows_and_its_stitched_partner_follows,
        when_the_gpu_device_is_lost_the_page_moves_to_the_cpu_and_keeps_the_design,
    );
    page.close().await;
}
