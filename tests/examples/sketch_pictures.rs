//! Pictures of five sketch edits in the page, each the pad (the panel's faint guide and the
//! drawing over it) beside the pattern drawn after it: `cargo run -p e2e --example
//! sketch_pictures -- [DIR]` after `python3 web/build/build_app.py`; DIR is `model/docs/sketch_edits` by
//! default. It prints what each edit did to the panel's size on the sheet.

use e2e::ComputeMode;
use e2e::editor::EditorPage;
use fantoccini::Locator;
use image::{GenericImage, Rgba, RgbaImage};
use std::path::Path;
use std::time::Duration;

/// One edit: the sample, its panel count, the panel sketched and how the drawing departs from
/// its guide (points as fractions of the pad, y down, given the guide's box).
struct SketchEdit {
    name: &'static str,
    sample: &'static str,
    panels: usize,
    panel: &'static str,
    redraw: fn([f64; 2], GuideBox) -> [f64; 2],
}

/// The guide's box on the pad (fractions, y down).
#[derive(Clone, Copy)]
struct GuideBox {
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
}

impl GuideBox {
    fn of(points: &[[f64; 2]]) -> GuideBox {
        let fold = |f: fn(f64, f64) -> f64, start: f64, axis: usize| {
            points.iter().map(|p| p[axis]).fold(start, f)
        };
        GuideBox {
            left: fold(f64::min, f64::MAX, 0),
            right: fold(f64::max, f64::MIN, 0),
            top: fold(f64::min, f64::MAX, 1),
            bottom: fold(f64::max, f64::MIN, 1),
        }
    }

    /// How far down the box `y` is, 0 at its top and 1 at its bottom.
    fn down(self, y: f64) -> f64 {
        (y - self.top) / (self.bottom - self.top)
    }

    /// The hem widened by `factor` about the middle, the change spread from the top down.
    fn flare([x, y]: [f64; 2], b: GuideBox, factor: f64) -> [f64; 2] {
        let middle = (b.left + b.right) / 2.0;
        [
            middle + (x - middle) * (1.0 + (factor - 1.0) * b.down(y)),
            y,
        ]
    }

    /// Cut off below `share` of the way down.
    fn crop([x, y]: [f64; 2], b: GuideBox, share: f64) -> [f64; 2] {
        [x, y.min(b.top + share * (b.bottom - b.top))]
    }
}

const EDITS: [SketchEdit; 5] = [
    SketchEdit {
        name: "tee_sleeve_longer",
        sample: "tee",
        panels: 6,
        panel: "sleeve_lf",
        // The cuff (the guide's left) drawn out to 1.6 times the sleeve's length.
        redraw: |[x, y], b| [b.right - (b.right - x) * 1.6, y],
    },
    SketchEdit {
        name: "tee_back_flared",
        sample: "tee",
        panels: 6,
        panel: "top_back",
        redraw: |p, b| GuideBox::flare(p, b, 1.4),
    },
    SketchEdit {
        name: "tee_front_cropped",
        sample: "tee",
        panels: 6,
        panel: "top_front",
        redraw: |p, b| GuideBox::crop(p, b, 0.75),
    },
    SketchEdit {
        name: "dress_skirt_front_a_line",
        sample: "dress",
        panels: 8,
        panel: "skirt_front",
        redraw: |p, b| GuideBox::flare(p, b, 1.5),
    },
    SketchEdit {
        name: "dress_skirt_back_shorter",
        sample: "dress",
        panels: 8,
        panel: "skirt_back",
        redraw: |p, b| GuideBox::crop(p, b, 0.7),
    },
];

/// A PNG screenshot of the element `css`.
async fn shot(page: &EditorPage, css: &str) -> RgbaImage {
    let element = page
        .client()
        .find(Locator::Css(css))
        .await
        .unwrap_or_else(|e| panic!("{css}: {e}"));
    let png = element.screenshot().await.expect("an element screenshot");
    image::load_from_memory(&png).expect("a PNG").to_rgba8()
}

/// `left` and `right` side by side on white, tops aligned.
fn beside(left: &RgbaImage, right: &RgbaImage) -> RgbaImage {
    let gap = 24;
    let (w, h) = (
        left.width() + gap + right.width(),
        left.height().max(right.height()),
    );
    let mut out = RgbaImage::from_pixel(w, h, Rgba([255, 255, 255, 255]));
    out.copy_from(left, 0, 0).expect("the pad fits");
    out.copy_from(right, left.width() + gap, 0)
        .expect("the pattern fits");
    out
}

#[tokio::main]
async fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "model/docs/sketch_edits".to_string());
    std::fs::create_dir_all(&dir).expect("the pictures' folder");
    let page = EditorPage::open(ComputeMode::Cpu).await;
    page.client()
        .set_window_size(1280, 1400)
        .await
        .expect("a taller window");
    let mut open = "";
    for edit in &EDITS {
        if open != edit.sample {
            page.open_sample(edit.sample, edit.panels).await;
            open = edit.sample;
        }
        page.click(&format!(
            "#pattern-svg g[data-panel='{}'] .sewing-line",
            edit.panel
        ))
        .await;
        let guide = page.sketch_guide().await;
        assert!(guide.len() >= 3, "{}: the pad shows a guide", edit.name);
        let b = GuideBox::of(&guide);
        let mut drawn: Vec<[f64; 2]> = guide.iter().map(|p| (edit.redraw)(*p, b)).collect();
        drawn.push(drawn[0]);
        let before = page
            .outline_size(edit.panel)
            .await
            .expect("the panel is drawn");
        page.draw_on_sketch_pad(&drawn).await;
        let pad = shot(&page, "#sketch-canvas").await;
        page.click_and_repredict("#sketch-apply").await;
        tokio::time::sleep(Duration::from_millis(300)).await;
        let pattern = shot(&page, "#pattern-svg").await;
        let out = Path::new(&dir).join(format!("{}.png", edit.name));
        beside(&pad, &pattern)
            .save(&out)
            .expect("the picture is written");
        let after = page
            .outline_size(edit.panel)
            .await
            .expect("the panel is drawn");
        println!(
            "{}: {} {:.1} x {:.1} cm -> {:.1} x {:.1} cm ({})",
            edit.name,
            edit.panel,
            before.0,
            before.1,
            after.0,
            after.1,
            out.display()
        );
        // Back to the first prediction for the next edit.
        page.click_and_repredict("#undo").await;
    }
    page.close().await;
}
