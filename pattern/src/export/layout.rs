//! Placing a pattern's panels side by side on one sheet.

use kurbo::{Point, Rect, Vec2};

use super::seam::seam_allowance_outline;
use crate::panel::Panel;
use crate::pattern::Pattern;

/// Space (cm) between neighbouring panels and around the sheet.
const GAP_CM: f64 = 5.0;

/// One panel's place on the sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct LaidOutPanel {
    /// The panel's name.
    pub name: String,
    /// Added to panel coordinates (cm, y up) to place the panel on the sheet.
    pub offset: Vec2,
}

/// Panels in order left to right, bottoms aligned, each spaced by the box of its cut line
/// (the outline grown by a seam allowance of `margin` cm); returns the places and the sheet's
/// extent (cm, y up, from the origin). Panels that cannot be drawn (see [`is_drawable`]) are left out.
pub fn lay_out(pattern: &Pattern, margin: f64) -> (Vec<LaidOutPanel>, Rect) {
    lay_out_in_rows(pattern, margin, f64::INFINITY)
}

/// Like [`lay_out`], but a panel that would reach past `max_width` cm starts a new row below
/// (a row always takes at least one panel).
pub fn lay_out_in_rows(
    pattern: &Pattern,
    margin: f64,
    max_width: f64,
) -> (Vec<LaidOutPanel>, Rect) {
    lay_out_boxes(&cut_boxes(pattern, margin), max_width)
}

/// The drawable panels in order with the boxes of their cut lines (panel coordinates) for a
/// seam allowance of `margin` cm.
pub fn cut_boxes(pattern: &Pattern, margin: f64) -> Vec<(String, Rect)> {
    pattern
        .ordered_panel_names()
        .into_iter()
        .filter(|name| is_drawable(&pattern.panels[*name]))
        .map(|name| (name.to_string(), cut_box(&pattern.panels[name], margin)))
        .collect()
}

/// Rows of named boxes (see [`lay_out_in_rows`]): the places and the sheet's extent.
pub fn lay_out_boxes(boxes: &[(String, Rect)], max_width: f64) -> (Vec<LaidOutPanel>, Rect) {
    let mut rows: Vec<Vec<&(String, Rect)>> = vec![Vec::new()];
    let mut x = GAP_CM;
    let mut width = GAP_CM * 2.0;
    for named in boxes {
        let bbox = named.1;
        let row = rows
            .last_mut()
            .filter(|r| r.is_empty() || x + bbox.width() + GAP_CM <= max_width);
        match row {
            Some(row) => row.push(named),
            None => {
                rows.push(vec![named]);
                x = GAP_CM;
            }
        }
        x += bbox.width() + GAP_CM;
        width = width.max(x);
    }
    let heights: Vec<f64> = rows
        .iter()
        .map(|r| r.iter().map(|(_, b)| b.height()).fold(0.0, f64::max))
        .collect();
    let height = GAP_CM + heights.iter().map(|h| h + GAP_CM).sum::<f64>();
    let mut placed = Vec::new();
    let mut top = height - GAP_CM;
    for (row, row_height) in rows.iter().zip(&heights) {
        let bottom = top - row_height;
        let mut x = GAP_CM;
        for (name, bbox) in row {
            placed.push(LaidOutPanel {
                name: name.clone(),
                offset: Vec2::new(x - bbox.x0, bottom - bbox.y0),
            });
            x += bbox.width() + GAP_CM;
        }
        top = bottom - GAP_CM;
    }
    (placed, Rect::new(0.0, 0.0, width, height.max(GAP_CM * 2.0)))
}

/// Whether a panel has a loop of edges between existing vertices at finite coordinates.
pub fn is_drawable(panel: &Panel) -> bool {
    !panel.edges.is_empty()
        && panel
            .vertices
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite())
        && panel
            .edges
            .iter()
            .all(|e| e.endpoints.iter().all(|&i| i < panel.vertices.len()))
}

/// The bounding box of the panel's cut line for a seam allowance of `margin` cm.
fn cut_box(panel: &Panel, margin: f64) -> Rect {
    let cut = seam_allowance_outline(panel, margin);
    let mut points = cut.iter();
    let first = points.next().copied().unwrap_or(Point::ZERO);
    points.fold(Rect::from_points(first, first), |r, p| r.union_pt(*p))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{TEMPLATES, template};

    #[test]
    fn laid_out_cut_lines_do_not_overlap_and_fit_the_sheet() {
        for (name, _) in TEMPLATES {
            let t = template(name).unwrap();
            let (placed, sheet) = lay_out(&t, 1.5);
            assert_eq!(placed.len(), t.panels.len());
            let boxes: Vec<Rect> = placed
                .iter()
                .map(|p| cut_box(&t.panels[&p.name], 1.5) + p.offset)
                .collect();
            for (i, a) in boxes.iter().enumerate() {
                assert!(sheet.contains(a.origin()) && a.x1 <= sheet.x1 && a.y1 <= sheet.y1);
                assert!(a.contains(
                    t.panels[&placed[i].name].bounding_box().center() + placed[i].offset
                ));
                for b in &boxes[i + 1..] {
                    assert!(a.intersect(*b).area() <= 0.0, "{name}");
                }
            }
        }
    }

    #[test]
    fn rows_keep_to_the_width_and_do_not_overlap() {
        let t = template("jumpsuit").unwrap();
        let (single, wide) = lay_out(&t, 1.0);
        let (placed, sheet) = lay_out_in_rows(&t, 1.0, 150.0);
        assert_eq!(placed.len(), single.len());
        assert!(sheet.width() <= 150.0 && sheet.height() > wide.height());
        let boxes: Vec<Rect> = placed
            .iter()
            .map(|p| cut_box(&t.panels[&p.name], 1.0) + p.offset)
            .collect();
        for (i, a) in boxes.iter().enumerate() {
            assert!(a.x0 >= 0.0 && a.y0 >= 0.0 && a.x1 <= sheet.x1 && a.y1 <= sheet.y1);
            for b in &boxes[i + 1..] {
                assert!(a.intersect(*b).area() <= 0.0);
            }
        }
    }

    #[test]
    fn panels_with_missing_vertices_are_left_out() {
        let mut t = template("skirt_2_panels").unwrap();
        t.panels.get_mut("front").unwrap().edges[0].endpoints[1] = 99;
        let (placed, _) = lay_out(&t, 1.0);
        assert_eq!(placed.len(), 1);
        assert_eq!(placed[0].name, "back");
    }
}
