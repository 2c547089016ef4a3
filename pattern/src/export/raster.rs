//! A [`Drawing`] painted into pixels by tiny-skia, with the editor's scale bar in a band below
//! the sheet: what a PNG export shows.

use kurbo::{Affine, BezPath, PathEl, Point, Rect, Vec2};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform,
};

use super::drawing::{BLACK, Drawing, Shape, Style, colour_bytes};
use super::font::text_outline;
use super::units::Units;

/// The height (cm) of the band below the sheet that holds the scale bar.
pub const SCALE_BAND_CM: f64 = 4.0;

/// Where the scale bar starts, from the sheet's left edge (cm).
const SCALE_BAR_INSET_CM: f64 = 2.0;

/// The scale bar's line width and end-tick height (cm).
const SCALE_BAR_WIDTH_CM: f64 = 0.1;
const SCALE_BAR_TICK_CM: f64 = 0.6;

/// Font size (cm) of the scale bar's length.
const SCALE_TEXT_CM: f64 = 1.2;

/// The thinnest line painted, in pixels, so that hairlines stay visible at low resolutions.
const MIN_LINE_PX: f64 = 1.0;

/// The picture's extent in sheet cm (y up): the drawing's sheet and the scale band below it.
pub fn picture_extent(drawing: &Drawing) -> Rect {
    let sheet = drawing.extent;
    Rect::new(sheet.x0, sheet.y0 - SCALE_BAND_CM, sheet.x1, sheet.y1)
}

/// The size in pixels of `drawing` painted at `px_per_cm`.
pub fn picture_size(drawing: &Drawing, px_per_cm: f64) -> (u64, u64) {
    let extent = picture_extent(drawing);
    let px = |cm: f64| (cm * px_per_cm).ceil().max(1.0) as u64;
    (px(extent.width()), px(extent.height()))
}

/// Paints `drawing` on white at `px_per_cm`, lengths in `units`; `None` when a pixmap of that
/// size cannot be made (zero or too large for tiny-skia).
pub fn paint(drawing: &Drawing, units: Units, px_per_cm: f64) -> Option<Pixmap> {
    let (width, height) = picture_size(drawing, px_per_cm);
    let mut pixmap = Pixmap::new(u32::try_from(width).ok()?, u32::try_from(height).ok()?)?;
    pixmap.fill(Color::WHITE);
    let extent = picture_extent(drawing);
    // Sheet cm, y up, to pixels, y down, with the picture's top left corner at (0, 0).
    let to_px = Affine::new([px_per_cm, 0.0, 0.0, -px_per_cm, 0.0, 0.0])
        * Affine::translate(Vec2::new(-extent.x0, -extent.y1));
    let mut painter = Painter {
        pixmap: &mut pixmap,
        to_px,
        px_per_cm,
    };
    for item in drawing.pieces.iter().flat_map(|p| &p.items) {
        if !item.style.visible {
            continue;
        }
        match &item.shape {
            Shape::Path(path) => painter.stroke(path, &item.style),
            Shape::Text { at, size, text } => painter.text(*at, *size, text, item.style.colour),
        }
    }
    painter.scale_bar(drawing.extent, units);
    Some(pixmap)
}

/// Paints sheet-cm shapes into a pixmap.
struct Painter<'a> {
    pixmap: &'a mut Pixmap,
    to_px: Affine,
    px_per_cm: f64,
}

impl Painter<'_> {
    fn stroke(&mut self, path: &BezPath, style: &Style) {
        let Some(path) = skia_path(&(self.to_px * path.clone())) else {
            return;
        };
        let width = (style.width * self.px_per_cm).max(MIN_LINE_PX);
        let dash = style.dash.and_then(|[on, off]| {
            StrokeDash::new(
                vec![
                    (on * self.px_per_cm).max(MIN_LINE_PX) as f32,
                    (off * self.px_per_cm).max(MIN_LINE_PX) as f32,
                ],
                0.0,
            )
        });
        let stroke = Stroke {
            width: width as f32,
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            dash,
            ..Stroke::default()
        };
        let paint = paint_of(style.colour);
        self.pixmap
            .stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }

    /// `text` centred horizontally on `at` (its baseline), `size` cm high.
    fn text(&mut self, at: Point, size: f64, text: &str, colour: &str) {
        let (outline, width) = text_outline(text, size);
        let placed = Affine::translate(at.to_vec2() - Vec2::new(width / 2.0, 0.0)) * outline;
        let Some(path) = skia_path(&(self.to_px * placed)) else {
            return;
        };
        self.pixmap.fill_path(
            &path,
            &paint_of(colour),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }

    /// The scale bar in the band below `sheet`: one test-square side (10 cm or 4 in) with end
    /// ticks, its length written above it.
    fn scale_bar(&mut self, sheet: Rect, units: Units) {
        let length = units.test_square_cm();
        let y = sheet.y0 - SCALE_BAND_CM * 0.7;
        let start = Point::new(sheet.x0 + SCALE_BAR_INSET_CM, y);
        let end = start + Vec2::new(length, 0.0);
        let tick = Vec2::new(0.0, SCALE_BAR_TICK_CM / 2.0);
        let mut bar = BezPath::new();
        bar.move_to(start);
        bar.line_to(end);
        for p in [start, end] {
            bar.move_to(p - tick);
            bar.line_to(p + tick);
        }
        let style = Style::solid(BLACK, SCALE_BAR_WIDTH_CM);
        self.stroke(&bar, &style);
        let label_at = start + Vec2::new(length / 2.0, SCALE_BAR_TICK_CM);
        self.text(label_at, SCALE_TEXT_CM, &units.format_length(length), BLACK);
    }
}

/// A solid anti-aliased paint of `#rrggbb` (black when it cannot be read).
fn paint_of(colour: &str) -> Paint<'static> {
    let [r, g, b] = colour_bytes(colour).unwrap_or([0, 0, 0]);
    let mut paint = Paint::default();
    paint.set_color_rgba8(r, g, b, 255);
    paint.anti_alias = true;
    paint
}

/// A kurbo path as tiny-skia's (`None` when it is empty).
fn skia_path(path: &BezPath) -> Option<tiny_skia::Path> {
    let mut builder = PathBuilder::new();
    let f = |p: Point| (p.x as f32, p.y as f32);
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                let (x, y) = f(p);
                builder.move_to(x, y);
            }
            PathEl::LineTo(p) => {
                let (x, y) = f(p);
                builder.line_to(x, y);
            }
            PathEl::QuadTo(c, p) => {
                let ((cx, cy), (x, y)) = (f(c), f(p));
                builder.quad_to(cx, cy, x, y);
            }
            PathEl::CurveTo(c1, c2, p) => {
                let ((ax, ay), (bx, by), (x, y)) = (f(c1), f(c2), f(p));
                builder.cubic_to(ax, ay, bx, by, x, y);
            }
            PathEl::ClosePath => builder.close(),
        }
    }
    builder.finish()
}
