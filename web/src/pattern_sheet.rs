//! What the pattern editor draws: [`pattern::export::drawing::draw`]'s sheet, the one the SVG,
//! PDF, PNG and DXF exports encode, turned to the page's y-down frame (cm), with each edge's
//! length for hovering and the stitches whose two edges differ. Lines, names and stitch
//! numbers sit where they sit on paper.

use kurbo::{Affine, BezPath, Point, Rect, Shape as _};
use pattern::export::Units;
use pattern::export::drawing::{Role, Shape, draw, stitch_colour};
use pattern::{Pattern, StitchMismatch, stitch_mismatches};

/// Stitched edges whose lengths differ by more than this many cm are listed: what truing
/// promises (1 mm), so the list shows what truing left.
pub const MISMATCH_LIMIT_CM: f64 = pattern::seam_truing::TRUE_WITHIN_CM;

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
    /// Where the number's baseline is centred, just inside the panel from the edge's middle.
    pub at: Point,
    /// Its font size in cm.
    pub size_cm: f64,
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
    /// The grainline arrow, as SVG path data.
    pub grainline: String,
    /// Where the name's baseline is centred.
    pub label_at: Point,
    /// The name's font size in cm.
    pub label_size_cm: f64,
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

/// Lays out and draws `pattern` with a seam allowance of `seam_allowance_cm` (0 for none);
/// `slot_of` names each panel's slot. Panels that cannot be drawn are left out, as on paper.
pub fn build_sheet(
    pattern: &Pattern,
    slot_of: impl Fn(&str) -> Option<usize>,
    seam_allowance_cm: f64,
) -> Sheet {
    let drawing = draw(pattern, seam_allowance_cm, Units::Cm);
    let size = drawing.extent;
    // The drawing is y up from the sheet's bottom; the page is y down from its top.
    let to_page = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, size.height()]);
    let panels = drawing
        .pieces
        .iter()
        .map(|piece| {
            let panel = &pattern.panels[&piece.name];
            let mut sheet_panel = SheetPanel {
                name: piece.name.clone(),
                slot: slot_of(&piece.name),
                sewing_line: String::new(),
                cut_line: None,
                grainline: String::new(),
                label_at: Point::ZERO,
                label_size_cm: 0.0,
                bounds: Rect::ZERO,
                edges: Vec::new(),
            };
            let mut outline: Option<BezPath> = None;
            for item in &piece.items {
                match (&item.role, &item.shape) {
                    (Role::CutLine, Shape::Path(path)) => {
                        let path = to_page * path.clone();
                        outline = Some(path.clone());
                        sheet_panel.cut_line = Some(path.to_svg());
                    }
                    (Role::SewingLine, Shape::Path(path)) => {
                        let path = to_page * path.clone();
                        outline.get_or_insert_with(|| path.clone());
                        sheet_panel.sewing_line = path.to_svg();
                    }
                    (Role::Grainline, Shape::Path(path)) => {
                        sheet_panel.grainline = (to_page * path.clone()).to_svg();
                    }
                    (Role::Label, Shape::Text { at, size, .. }) => {
                        sheet_panel.label_at = to_page * *at;
                        sheet_panel.label_size_cm = *size;
                    }
                    (Role::Edge { index, stitch }, Shape::Path(path)) => {
                        sheet_panel.edges.push(SheetEdge {
                            index: *index,
                            path: (to_page * path.clone()).to_svg(),
                            length_cm: panel.edge_length(*index),
                            stitch: stitch.map(|s| StitchMark {
                                number: s + 1,
                                colour: stitch_colour(s),
                                at: Point::ZERO,
                                size_cm: 0.0,
                            }),
                        });
                    }
                    // The drawing writes each stitch number right after its edge.
                    (Role::StitchNumber { .. }, Shape::Text { at, size, .. }) => {
                        if let Some(mark) = sheet_panel
                            .edges
                            .last_mut()
                            .and_then(|edge| edge.stitch.as_mut())
                        {
                            mark.at = to_page * *at;
                            mark.size_cm = *size;
                        }
                    }
                    _ => {}
                }
            }
            sheet_panel.bounds = outline.map_or(Rect::ZERO, |path| path.bounding_box());
            sheet_panel
        })
        .collect();
    Sheet {
        panels,
        size,
        mismatches: stitch_mismatches(pattern, MISMATCH_LIMIT_CM),
    }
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
    fn names_and_stitch_numbers_sit_where_the_exports_put_them() {
        let tee = template("tee").unwrap();
        let sheet = build_sheet(&tee, |_| None, 1.0);
        let drawing = draw(&tee, 1.0, Units::Cm);
        let on_page = |p: Point| Point::new(p.x, drawing.extent.height() - p.y);
        assert_eq!(sheet.panels.len(), drawing.pieces.len());
        for (panel, piece) in sheet.panels.iter().zip(&drawing.pieces) {
            assert_eq!(panel.name, piece.name);
            let numbers: Vec<(usize, Point)> = piece
                .items
                .iter()
                .filter_map(|item| match (&item.role, &item.shape) {
                    (Role::StitchNumber { stitch }, Shape::Text { at, .. }) => Some((*stitch, *at)),
                    _ => None,
                })
                .collect();
            let marks: Vec<&StitchMark> = panel
                .edges
                .iter()
                .filter_map(|e| e.stitch.as_ref())
                .collect();
            assert_eq!(marks.len(), numbers.len());
            for (mark, (stitch, at)) in marks.iter().zip(numbers) {
                assert_eq!(mark.number, stitch + 1);
                assert!((mark.at - on_page(at)).hypot() < 1e-9, "{}", panel.name);
            }
            let label = piece
                .items
                .iter()
                .find_map(|item| match (&item.role, &item.shape) {
                    (Role::Label, Shape::Text { at, .. }) => Some(*at),
                    _ => None,
                });
            assert!((panel.label_at - on_page(label.unwrap())).hypot() < 1e-9);
        }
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
