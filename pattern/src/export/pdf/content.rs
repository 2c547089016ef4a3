//! A page's content stream: paths, colours and Helvetica text, written as PDF operators.

use std::fmt::Write;

use kurbo::{Affine, BezPath, Circle, PathEl, Point, QuadBez, Rect, Shape};

use super::writer::pdf_string;
use crate::export::drawing::{Item, Shape as ItemShape, colour_bytes};

/// Helvetica advance widths (1/1000 em) of the ASCII characters from space to `~`.
const HELVETICA_WIDTHS: [u16; 95] = [
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667, 611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584,
];

/// The width of `text` in Helvetica at font size `size` (same unit as `size`).
pub fn text_width(text: &str, size: f64) -> f64 {
    let em: u32 = text
        .chars()
        .map(|c| match c {
            ' '..='~' => u32::from(HELVETICA_WIDTHS[c as usize - 32]),
            _ => 556,
        })
        .sum();
    f64::from(em) / 1000.0 * size
}

/// Where a line of text sits relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    /// The anchor is the start of the baseline.
    Left,
    /// The anchor is the middle of the baseline.
    Centre,
    /// The anchor is the end of the baseline.
    Right,
}

/// Content stream operators, in whatever user space the stream has set up.
#[derive(Clone, Debug, Default)]
pub struct Content {
    ops: String,
}

impl Content {
    /// The operators as bytes.
    pub fn into_bytes(self) -> Vec<u8> {
        self.ops.into_bytes()
    }

    /// Saves the graphics state (`q`).
    pub fn save(&mut self) {
        self.ops.push_str("q\n");
    }

    /// Restores the graphics state (`Q`).
    pub fn restore(&mut self) {
        self.ops.push_str("Q\n");
    }

    /// Appends `affine` to the current transformation (`cm`).
    pub fn transform(&mut self, affine: Affine) {
        let c = affine.as_coeffs();
        let _ = writeln!(
            self.ops,
            "{} {} {} {} {} {} cm",
            num(c[0]),
            num(c[1]),
            num(c[2]),
            num(c[3]),
            num(c[4]),
            num(c[5])
        );
    }

    /// Clips what follows to `rect`.
    pub fn clip(&mut self, rect: Rect) {
        self.rect(rect);
        self.ops.push_str("W n\n");
    }

    /// Sets the stroke width.
    pub fn line_width(&mut self, width: f64) {
        let _ = writeln!(self.ops, "{} w", num(width));
    }

    /// Sets the dash pattern, or a solid line for `None`.
    pub fn dash(&mut self, dash: Option<[f64; 2]>) {
        let _ = match dash {
            Some([on, off]) => writeln!(self.ops, "[{} {}] 0 d", num(on), num(off)),
            None => writeln!(self.ops, "[] 0 d"),
        };
    }

    /// Sets the stroke and fill colour from `#rrggbb` (black if it is not one).
    pub fn colour(&mut self, hex: &str) {
        let [r, g, b] = rgb(hex);
        let _ = writeln!(
            self.ops,
            "{} {} {} RG {} {} {} rg",
            num(r),
            num(g),
            num(b),
            num(r),
            num(g),
            num(b)
        );
    }

    /// Sets the stroke and fill colour to a grey level (0 black, 1 white).
    pub fn grey(&mut self, level: f64) {
        let _ = writeln!(self.ops, "{} G {} g", num(level), num(level));
    }

    /// Adds `path` to the current path (quadratics raised to cubics).
    pub fn path(&mut self, path: &BezPath) {
        let mut last = Point::ZERO;
        for el in path.elements() {
            let _ = match *el {
                PathEl::MoveTo(p) => writeln!(self.ops, "{} {} m", num(p.x), num(p.y)),
                PathEl::LineTo(p) => writeln!(self.ops, "{} {} l", num(p.x), num(p.y)),
                PathEl::QuadTo(a, b) => {
                    let c = QuadBez::new(last, a, b).raise();
                    self.curve(c.p1, c.p2, c.p3)
                }
                PathEl::CurveTo(a, b, c) => self.curve(a, b, c),
                PathEl::ClosePath => writeln!(self.ops, "h"),
            };
            last = match *el {
                PathEl::MoveTo(p) | PathEl::LineTo(p) | PathEl::QuadTo(_, p) => p,
                PathEl::CurveTo(_, _, p) => p,
                PathEl::ClosePath => last,
            };
        }
    }

    /// Adds a rectangle to the current path.
    pub fn rect(&mut self, rect: Rect) {
        let _ = writeln!(
            self.ops,
            "{} {} {} {} re",
            num(rect.x0),
            num(rect.y0),
            num(rect.width()),
            num(rect.height())
        );
    }

    /// Adds a circle to the current path.
    pub fn circle(&mut self, centre: Point, radius: f64) {
        self.path(&Circle::new(centre, radius).to_path(radius * 1e-3));
    }

    /// Adds a straight segment to the current path.
    pub fn line(&mut self, a: Point, b: Point) {
        let _ = writeln!(
            self.ops,
            "{} {} m {} {} l",
            num(a.x),
            num(a.y),
            num(b.x),
            num(b.y)
        );
    }

    /// Strokes the current path.
    pub fn stroke(&mut self) {
        self.ops.push_str("S\n");
    }

    /// Fills the current path.
    pub fn fill(&mut self) {
        self.ops.push_str("f\n");
    }

    /// Writes one line of Helvetica (font resource `/F1`) at `at`, `size` high.
    pub fn text(&mut self, at: Point, size: f64, text: &str, align: Align) {
        let width = text_width(text, size);
        let x = match align {
            Align::Left => at.x,
            Align::Centre => at.x - width / 2.0,
            Align::Right => at.x - width,
        };
        let _ = writeln!(
            self.ops,
            "BT /F1 {} Tf {} {} Td {} Tj ET",
            num(size),
            num(x),
            num(at.y),
            pdf_string(text)
        );
    }

    /// Paints a drawing item (unseen items are left out).
    pub fn item(&mut self, item: &Item) {
        if !item.style.visible {
            return;
        }
        self.colour(item.style.colour);
        match &item.shape {
            ItemShape::Path(path) => {
                self.line_width(item.style.width);
                self.dash(item.style.dash);
                self.path(path);
                self.stroke();
            }
            ItemShape::Text { at, size, text } => self.text(*at, *size, text, Align::Centre),
        }
    }

    fn curve(&mut self, a: Point, b: Point, c: Point) -> std::fmt::Result {
        writeln!(
            self.ops,
            "{} {} {} {} {} {} c",
            num(a.x),
            num(a.y),
            num(b.x),
            num(b.y),
            num(c.x),
            num(c.y)
        )
    }
}

/// The box a line of Helvetica centred on `at` covers (descenders included).
pub fn text_bounds(at: Point, size: f64, text: &str) -> Rect {
    let half = text_width(text, size) / 2.0;
    Rect::new(at.x - half, at.y - size * 0.25, at.x + half, at.y + size)
}

/// A number with at most 4 decimals and no trailing zeros.
fn num(x: f64) -> String {
    let x = if x.is_finite() { x } else { 0.0 };
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".to_string(),
        s => s.to_string(),
    }
}

/// `#rrggbb` as red, green and blue from 0 to 1 (black when it is not such a colour).
fn rgb(hex: &str) -> [f64; 3] {
    colour_bytes(hex).map_or([0.0; 3], |c| c.map(|v| f64::from(v) / 255.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_colours_parse() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-0.00001), "0");
        assert_eq!(num(28.346456), "28.3465");
        assert_eq!(num(f64::NAN), "0");
        assert_eq!(rgb("#ff8000"), [1.0, 128.0 / 255.0, 0.0]);
        assert_eq!(rgb("red"), [0.0; 3]);
    }

    #[test]
    fn quadratics_become_cubics_and_text_is_centred() {
        let mut path = BezPath::new();
        path.move_to((0.0, 0.0));
        path.quad_to((3.0, 3.0), (6.0, 0.0));
        let mut c = Content::default();
        c.path(&path);
        c.text(Point::new(10.0, 0.0), 10.0, "ab", Align::Centre);
        let ops = String::from_utf8(c.into_bytes()).unwrap();
        assert!(ops.contains("0 0 m\n2 2 4 2 6 0 c\n"), "{ops}");
        let width = text_width("ab", 10.0);
        assert!((width - 11.12).abs() < 1e-9);
        assert!(ops.contains("Td (ab) Tj"));
        assert!(ops.contains(&format!("{} 0 Td", num(10.0 - width / 2.0))));
    }
}
