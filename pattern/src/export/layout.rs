//! Placing a pattern's panels side by side on one sheet.

use kurbo::{Rect, Vec2};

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

/// Panels in order left to right, bottoms aligned, each box grown by `margin` cm
/// (the seam allowance); returns the places and the sheet's extent (cm, y up, from the origin).
pub fn lay_out(pattern: &Pattern, margin: f64) -> (Vec<LaidOutPanel>, Rect) {
    let mut x = GAP_CM;
    let mut height: f64 = 0.0;
    let mut placed = Vec::new();
    for name in pattern.ordered_panel_names() {
        let bbox = pattern.panels[name].bounding_box().inflate(margin, margin);
        placed.push(LaidOutPanel {
            name: name.to_string(),
            offset: Vec2::new(x - bbox.x0, GAP_CM - bbox.y0),
        });
        x += bbox.width() + GAP_CM;
        height = height.max(bbox.height());
    }
    (
        placed,
        Rect::new(0.0, 0.0, x.max(GAP_CM * 2.0), height + 2.0 * GAP_CM),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::template;

    #[test]
    fn laid_out_panels_do_not_overlap_and_fit_the_sheet() {
        let t = template("tee").unwrap();
        let (placed, sheet) = lay_out(&t, 1.0);
        let boxes: Vec<Rect> = placed
            .iter()
            .map(|p| t.panels[&p.name].bounding_box().inflate(1.0, 1.0) + p.offset)
            .collect();
        for (i, a) in boxes.iter().enumerate() {
            assert!(sheet.contains(a.origin()) && a.x1 <= sheet.x1 && a.y1 <= sheet.y1);
            for b in &boxes[i + 1..] {
                assert!(a.intersect(*b).area() <= 0.0);
            }
        }
    }
}
