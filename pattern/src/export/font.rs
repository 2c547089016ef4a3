//! The typeface of raster exports: DejaVu Sans cut down to ASCII (`pattern/fonts/`), turned into
//! outlines for a rasterizer to fill, since a PNG has no fonts of its own.

use kurbo::{BezPath, Point};
use ttf_parser::{Face, GlyphId, OutlineBuilder};

/// The bundled font file.
static FONT: &[u8] = include_bytes!("../../fonts/DejaVuSans-ascii.ttf");

/// The character drawn for one the font lacks.
const MISSING: char = '?';

/// One line of text as glyph outlines (y up, the baseline on y = 0, starting at x = 0, in the unit
/// of `size`, the em height), and its advance width.
pub fn text_outline(text: &str, size: f64) -> (BezPath, f64) {
    let Ok(face) = Face::parse(FONT, 0) else {
        return (BezPath::new(), 0.0);
    };
    let scale = size / f64::from(face.units_per_em());
    let mut pen = Outline {
        path: BezPath::new(),
        scale,
        x: 0.0,
    };
    for c in text.chars() {
        let Some(glyph) = face.glyph_index(c).or_else(|| face.glyph_index(MISSING)) else {
            continue;
        };
        face.outline_glyph(glyph, &mut pen);
        pen.x += advance(&face, glyph) * scale;
    }
    let width = pen.x;
    (pen.path, width)
}

fn advance(face: &Face, glyph: GlyphId) -> f64 {
    f64::from(face.glyph_hor_advance(glyph).unwrap_or(0))
}

/// Collects glyph outlines (font units) into one path, scaled and moved along the line.
struct Outline {
    path: BezPath,
    scale: f64,
    x: f64,
}

impl Outline {
    fn at(&self, x: f32, y: f32) -> Point {
        Point::new(
            self.x + f64::from(x) * self.scale,
            f64::from(y) * self.scale,
        )
    }
}

impl OutlineBuilder for Outline {
    fn move_to(&mut self, x: f32, y: f32) {
        let p = self.at(x, y);
        self.path.move_to(p);
    }

    fn line_to(&mut self, x: f32, y: f32) {
        let p = self.at(x, y);
        self.path.line_to(p);
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (c, p) = (self.at(x1, y1), self.at(x, y));
        self.path.quad_to(c, p);
    }

    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let (c1, c2, p) = (self.at(x1, y1), self.at(x2, y2), self.at(x, y));
        self.path.curve_to(c1, c2, p);
    }

    fn close(&mut self) {
        self.path.close_path();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Shape;

    #[test]
    fn text_is_as_wide_as_its_advances_and_sits_on_the_baseline() {
        let (path, width) = text_outline("front", 1.0);
        assert!(width > 2.0 && width < 3.5, "{width}");
        let bbox = path.bounding_box();
        assert!(bbox.x0 >= 0.0 && bbox.x1 <= width + 0.05, "{bbox:?}");
        assert!(bbox.y0.abs() < 0.05, "no descender in 'front': {bbox:?}");
        assert!(bbox.y1 > 0.6 && bbox.y1 < 0.8, "cap height: {bbox:?}");
        assert!((text_outline("front", 2.0).1 - 2.0 * width).abs() < 1e-9);
    }

    #[test]
    fn characters_the_font_lacks_are_drawn_as_question_marks() {
        let width = |text| text_outline(text, 1.0).1;
        assert_eq!(width("é"), width("?"));
        assert!(width("?") > 0.0);
    }
}
