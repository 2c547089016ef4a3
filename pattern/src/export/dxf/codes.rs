//! The DXF R12 ASCII text both dialects write: group-code pairs, and the few entities they use.
//! Coordinates come in cm and are written in mm.

use std::fmt::Write;

use kurbo::Point;

/// Millimetres per cm.
pub const MM_PER_CM: f64 = 10.0;

/// `$INSUNITS` for millimetres.
const INSUNITS_MM: &str = "4";

/// `$MEASUREMENT` for metric.
const MEASUREMENT_METRIC: &str = "1";

/// The height (mm) of written text.
const TEXT_HEIGHT_MM: f64 = 10.0;

/// A DXF file being written, as text.
#[derive(Default)]
pub struct DxfText {
    out: String,
}

impl DxfText {
    /// The file so far.
    pub fn finish(self) -> String {
        self.out
    }

    /// One group code and its value.
    pub fn pair(&mut self, code: i32, value: &str) {
        let _ = writeln!(self.out, "{code:>3}\n{value}");
    }

    /// One group code and a number, to 0.1 µm.
    pub fn number(&mut self, code: i32, value: f64) {
        let _ = writeln!(self.out, "{code:>3}\n{value:.4}");
    }

    /// A point (cm) in mm with group codes `code`, `code + 10`, `code + 20`.
    pub fn point(&mut self, code: i32, p: Point) {
        self.number(code, p.x * MM_PER_CM);
        self.number(code + 10, p.y * MM_PER_CM);
        self.number(code + 20, 0.0);
    }

    /// The HEADER section: R12, millimetres, metric.
    pub fn header(&mut self) {
        self.pair(0, "SECTION");
        self.pair(2, "HEADER");
        self.pair(9, "$ACADVER");
        self.pair(1, "AC1009");
        self.pair(9, "$INSUNITS");
        self.pair(70, INSUNITS_MM);
        self.pair(9, "$MEASUREMENT");
        self.pair(70, MEASUREMENT_METRIC);
        self.pair(0, "ENDSEC");
    }

    /// Opens a section such as `BLOCKS` or `ENTITIES`.
    pub fn begin_section(&mut self, name: &str) {
        self.pair(0, "SECTION");
        self.pair(2, name);
    }

    /// Closes the open section.
    pub fn end_section(&mut self) {
        self.pair(0, "ENDSEC");
    }

    /// Opens block `name` on `layer`, based at the origin.
    pub fn begin_block(&mut self, name: &str, layer: &str) {
        self.pair(0, "BLOCK");
        self.pair(8, layer);
        self.pair(2, name);
        self.pair(70, "0");
        self.point(10, Point::ZERO);
        self.pair(3, name);
    }

    /// Closes the open block.
    pub fn end_block(&mut self, layer: &str) {
        self.pair(0, "ENDBLK");
        self.pair(8, layer);
    }

    /// Block `name` inserted with its origin at `at` (cm).
    pub fn insert(&mut self, name: &str, layer: &str, at: Point) {
        self.pair(0, "INSERT");
        self.pair(8, layer);
        self.pair(2, name);
        self.point(10, at);
    }

    /// A closed polyline through `points` (cm).
    pub fn closed_polyline(&mut self, layer: &str, points: &[Point]) {
        self.pair(0, "POLYLINE");
        self.pair(8, layer);
        self.pair(66, "1");
        self.pair(70, "1");
        self.point(10, Point::ZERO);
        for p in points {
            self.pair(0, "VERTEX");
            self.pair(8, layer);
            self.point(10, *p);
        }
        self.pair(0, "SEQEND");
        self.pair(8, layer);
    }

    /// A line from `a` to `b` (cm).
    pub fn line(&mut self, layer: &str, a: Point, b: Point) {
        self.pair(0, "LINE");
        self.pair(8, layer);
        self.point(10, a);
        self.point(11, b);
    }

    /// A point entity at `at` (cm); `angle_deg`, when given, is written as its direction (code 50).
    pub fn point_entity(&mut self, layer: &str, at: Point, angle_deg: Option<f64>) {
        self.pair(0, "POINT");
        self.pair(8, layer);
        self.point(10, at);
        if let Some(angle) = angle_deg {
            self.number(50, angle);
        }
    }

    /// One line of text with its insertion point at `at` (cm).
    pub fn text(&mut self, layer: &str, at: Point, value: &str) {
        self.pair(0, "TEXT");
        self.pair(8, layer);
        self.point(10, at);
        self.number(40, TEXT_HEIGHT_MM);
        self.pair(1, value);
    }

    /// Ends the file.
    pub fn end_of_file(&mut self) {
        self.pair(0, "EOF");
    }
}
