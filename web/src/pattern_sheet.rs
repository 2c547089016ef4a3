//! What the pattern editor draws: the panels laid out on one sheet (cm, y down), their edges with
//! lengths, the numbered marks of stitched edges and the stitches whose two edges differ.

use kurbo::{Affine, BezPath, PathEl, Point, Rect, Shape, Vec2};
use pattern::export::layout::lay_out;
use pattern::export::seam::seam_allowance_outline;
use pattern::export::svg::stitch_colour;
use pattern::{Pattern, StitchMismatch, stitch_mismatches};

/// Stitched edges whose lengths differ by more than this many cm get a warning.
pub const MISMATCH_LIMIT_CM: f64 = 1.0;

/// How far (cm) inside the panel a stitch number sits from its edge.
const MARK_INSET_CM: f64 = 2.5;

/// One edge of a drawn panel.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetEdge {
    /// The edge's index in its panel.
    pub index: usize,
    /// Its path on the sheet, as SVG path data.
    pub path: String,
    /// Its length along the curve, in cm.
    pub length_cm: f64,
    /// The mark of the stitch that sews it, if any.
    pub stitch: Option<StitchMark>,
}

/// The number and colour a stitch shows on both of its edges.
#[derive(Clone, Debug, PartialEq)]
pub struct StitchMark {
    /// The stitch's number, from 1.
    pub number: usize,
    /// Its colour, the same on both edges.
    pub colour: &'static str,
    /// Where the number is written, just inside the panel from the edge's middle.
    pub at: Point,
}

/// One panel as the editor draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetPanel {
    /// The panel's name.
    pub name: String,
    /// Its class slot, if known.
    pub slot: Option<usize>,
    /// The sewing line, as SVG path data.
    pub sewing_line: String,
    /// The cut line with the seam allowance, when there is one.
    pub cut_line: Option<String>,
    /// Where the name is written.
    pub label_at: Point,
    /// The panel's box on the sheet, seam allowance included.
    pub bounds: Rect,
    /// The edges in loop order.
    pub edges: Vec<SheetEdge>,
}

/// The whole drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Sheet {
    /// The panels, left to right.
    pub panels: Vec<SheetPanel>,
    /// The sheet's extent in cm.
    pub size: Rect,
    /// The stitches whose edges differ by more than [`MISMATCH_LIMIT_CM`].
    pub mismatches: Vec<StitchMismatch>,
}

/// Lays out `pattern` with a seam allowance of `seam_allowance_cm` (0 for none); `slot_of` names
/// each panel's slot. Every edge must name existing vertices ([`design::SlottedPattern::shown`]).
pub fn build_sheet(
    pattern: &Pattern,
    slot_of: impl Fn(&str) -> Option<usize>,
    seam_allowance_cm: f64,
) -> Sheet {
    let (placed, size) = lay_out(pattern, seam_allowance_cm);
    let to_sheet = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, size.height()]);
    let panels = placed
        .iter()
        .map(|place| {
            let panel = &pattern.panels[&place.name];
            let transform = to_sheet * Affine::translate(place.offset);
            let counter_clockwise = panel.signed_area() >= 0.0;
            let edges = (0..panel.edges.len())
                .map(|index| {
                    let path = panel.edge_path(index);
                    let side = pattern::StitchSide::new(place.name.clone(), index);
                    let stitch = pattern.stitch_of(&side).map(|(s, _)| StitchMark {
                        number: s + 1,
                        colour: stitch_colour(s),
                        at: transform * inside_middle(&path, counter_clockwise),
                    });
                    SheetEdge {
                        index,
                        path: (transform * path).to_svg(),
                        length_cm: panel.edge_length(index),
                        stitch,
                    }
                })
                .collect();
            let sewing_line = transform * panel.outline();
            let cut_line = (seam_allowance_cm > 0.0).then(|| {
                transform * closed_polygon(&seam_allowance_outline(panel, seam_allowance_cm))
            });
            let bounds = cut_line.as_ref().unwrap_or(&sewing_line).bounding_box();
            SheetPanel {
                name: place.name.clone(),
                slot: slot_of(&place.name),
                sewing_line: sewing_line.to_svg(),
                cut_line: cut_line.map(|path| path.to_svg()),
                label_at: transform * panel.bounding_box().center(),
                bounds,
                edges,
            }
        })
        .collect();
    Sheet {
        panels,
        size,
        mismatches: stitch_mismatches(pattern, MISMATCH_LIMIT_CM),
    }
}

/// The point halfway along `edge` (by length), moved a little into the panel.
fn inside_middle(edge: &BezPath, counter_clockwise: bool) -> Point {
    let mut points = Vec::new();
    kurbo::flatten(edge.iter(), 0.05, |el| {
        if let PathEl::MoveTo(p) | PathEl::LineTo(p) = el {
            points.push(p);
        }
    });
    let total: f64 = points.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
    let mut walked = 0.0;
    for w in points.windows(2) {
        let step = (w[1] - w[0]).hypot();
        if step > 0.0 && walked + step >= total / 2.0 {
            let along = (w[1] - w[0]) / step;
            let at = w[0] + along * (total / 2.0 - walked);
            let left = Vec2::new(-along.y, along.x);
            let inward = if counter_clockwise { left } else { -left };
            return at + inward * MARK_INSET_CM;
        }
        walked += step;
    }
    points.first().copied().unwrap_or(Point::ZERO)
}

fn closed_polygon(points: &[Point]) -> BezPath {
    let mut path = BezPath::new();
    for (i, &p) in points.iter().enumerate() {
        if i == 0 {
            path.move_to(p);
        } else {
            path.line_to(p);
        }
    }
    path.close_path();
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::class_slot;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

    fn tee_sheet(allowance: f64) -> (Pattern, Sheet) {
        let tee = template("tee").unwrap();
        let sheet = build_sheet(&tee, |name| class_slot("tee", name), allowance);
        (tee, sheet)
    }

    #[wasm_bindgen_test]
    fn every_panel_is_drawn_in_its_slot_without_overlap() {
        let (tee, sheet) = tee_sheet(1.0);
        assert_eq!(sheet.panels.len(), tee.panels.len());
        for (i, a) in sheet.panels.iter().enumerate() {
            assert!(a.slot.is_some(), "{}", a.name);
            assert!(a.cut_line.is_some());
            assert!(sheet.size.contains(a.label_at));
            for b in &sheet.panels[i + 1..] {
                assert!(a.bounds.intersect(b.bounds).area() <= 0.0);
            }
        }
    }

    #[wasm_bindgen_test]
    fn both_edges_of_a_stitch_carry_its_number_and_colour() {
        let (tee, sheet) = tee_sheet(0.0);
        let marks: Vec<&StitchMark> = sheet
            .panels
            .iter()
            .flat_map(|p| p.edges.iter().filter_map(|e| e.stitch.as_ref()))
            .collect();
        assert_eq!(marks.len(), 2 * tee.stitches.len());
        for n in 1..=tee.stitches.len() {
            let same: Vec<_> = marks.iter().filter(|m| m.number == n).collect();
            assert_eq!(same.len(), 2);
            assert_eq!(same[0].colour, same[1].colour);
        }
        assert!(sheet.panels.iter().all(|p| p.cut_line.is_none()));
    }

    #[wasm_bindgen_test]
    fn a_stretched_edge_is_listed_on_the_sheet() {
        let mut tee = template("tee").unwrap();
        assert!(build_sheet(&tee, |_| None, 0.0).mismatches.is_empty());
        let side = tee.stitches[0].sides[0].clone();
        let panel = tee.panels.get_mut(&side.panel).unwrap();
        let end = panel.edges[side.edge].end();
        let start = panel.edges[side.edge].start();
        let stretched = panel.vertices[end] + (panel.vertices[end] - panel.vertices[start]) * 0.5;
        panel.vertices[end] = stretched;
        let found = build_sheet(&tee, |_| None, 0.0).mismatches;
        assert!(found.iter().any(|m| m.stitch == 0), "{found:?}");
    }
}
