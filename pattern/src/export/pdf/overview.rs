//! The first page: the whole layout scaled down with the grid of pages (printed ones shaded),
//! how to put the pages together, and the test square at 1:1.

use kurbo::{Affine, Point, Rect, Vec2};

use super::MARGIN_CM;
use super::content::{Align, Content};
use super::paper::{PT_PER_CM, Paper};
use super::tiles::{Tile, TileGrid};
use crate::export::drawing::{Drawing, Role, Shape};
use crate::export::units::Units;

/// Space (cm) between the test square and the margin.
const SQUARE_INSET_CM: f64 = 0.5;

/// Font size (cm) of the title.
const TITLE_CM: f64 = 0.6;

/// Font size (cm) of body text.
const BODY_CM: f64 = 0.3;

/// The test square as drawn on the overview page, in page cm.
fn test_square(units: Units) -> Rect {
    let side = units.test_square_cm();
    let at = MARGIN_CM + SQUARE_INSET_CM;
    Rect::new(at, at, at + side, at + side)
}

/// The content of the overview page; `printed` lists the tiles that get a page.
pub fn overview_page(
    drawing: &Drawing,
    grid: &TileGrid,
    printed: &[Tile],
    paper: Paper,
    units: Units,
) -> Content {
    let (w, h) = paper.size_cm();
    let mut c = Content::default();
    c.transform(Affine::scale(PT_PER_CM));
    c.grey(0.0);
    let extent = drawing.extent;
    let top = h - MARGIN_CM;
    c.text(
        Point::new(MARGIN_CM, top - TITLE_CM),
        TITLE_CM,
        &format!(
            "Sewing pattern at 1:1 on {} pages of {} after this one",
            printed.len(),
            paper.name()
        ),
        Align::Left,
    );
    let allowance = if drawing.seam_allowance_cm > 0.0 {
        format!(
            "seam allowance {} included (solid line: cut; dashed grey: sew)",
            units.format_length(drawing.seam_allowance_cm)
        )
    } else {
        "no seam allowance: add your own".to_string()
    };
    let lines = [
        format!(
            "Layout {} wide, {} high; {allowance}.",
            units.format_length(extent.width()),
            units.format_length(extent.height())
        ),
        format!(
            "Pages: this one, then the {} shaded tiles below, row by row; the {} blank tiles are left out.",
            printed.len(),
            grid.rows * grid.cols - printed.len()
        ),
    ];
    for (i, line) in lines.iter().enumerate() {
        c.text(
            Point::new(MARGIN_CM, top - TITLE_CM - 0.6 - i as f64 * 0.45),
            BODY_CM,
            line,
            Align::Left,
        );
    }

    let square = test_square(units);
    let plan = Rect::new(MARGIN_CM, square.y1 + 1.0, w - MARGIN_CM, top - 2.3);
    let covered = grid.extent();
    let scale = (plan.width() / covered.width()).min(plan.height() / covered.height());
    let placed = Vec2::new(
        plan.x0 + (plan.width() - covered.width() * scale) / 2.0,
        plan.y1 - covered.height() * scale,
    );
    c.save();
    c.transform(
        Affine::translate(placed)
            * Affine::scale(scale)
            * Affine::translate(-covered.origin().to_vec2()),
    );
    let on_paper = |cm: f64| cm / scale;
    c.line_width(on_paper(0.02));
    for tile in grid.tiles() {
        let cell = grid.cell(tile);
        let is_printed = printed.contains(&tile);
        if is_printed {
            c.grey(0.85);
            c.rect(cell);
            c.fill();
        }
        c.grey(0.5);
        c.rect(cell);
        c.stroke();
        c.grey(if is_printed { 0.2 } else { 0.7 });
        let size = on_paper(BODY_CM).min(cell.height() * 0.3);
        c.text(
            Point::new(cell.center().x, cell.y1 - size * 1.3),
            size,
            &tile.label(),
            Align::Centre,
        );
    }
    c.grey(0.0);
    c.line_width(on_paper(0.015));
    for piece in &drawing.pieces {
        c.path(&crate::export::drawing::polygon_path(&piece.cut));
        c.stroke();
    }
    for piece in &drawing.pieces {
        let label = piece.items.iter().find_map(|i| match (&i.role, &i.shape) {
            (Role::Label, Shape::Text { at, .. }) => Some(*at),
            _ => None,
        });
        if let Some(at) = label {
            c.text(at, on_paper(BODY_CM * 0.8), &piece.name, Align::Centre);
        }
    }
    c.restore();

    c.grey(0.0);
    c.line_width(0.03);
    c.rect(square);
    c.stroke();
    let side = units.test_square_cm();
    let side_text = match units {
        Units::Cm => "10 cm".to_string(),
        Units::Inch => "4 in".to_string(),
    };
    c.text(
        square.center() + Vec2::new(0.0, 0.3),
        0.45,
        &format!("{side_text} test square"),
        Align::Centre,
    );
    c.text(
        square.center() - Vec2::new(0.0, 0.4),
        BODY_CM,
        &format!("Each side must measure {side_text}."),
        Align::Centre,
    );
    let steps = [
        "How to put the pages together".to_string(),
        "1. Print every page at 100 % (actual size).".to_string(),
        format!("2. Check the square: {side_text} each side."),
        "3. Pages are named by row (A, B, ...) and".to_string(),
        "    column (1, 2, ...), as in the plan above.".to_string(),
        "4. Where a page has a neighbour on its left".to_string(),
        "    or top, trim that margin off.".to_string(),
        "5. Lay it on the neighbour: its frame edge on".to_string(),
        "    the dashed line, circles on circles. Tape.".to_string(),
        "6. Cut the pieces out along the solid line.".to_string(),
    ];
    let x = square.x1 + 0.7;
    let size = BODY_CM.min((w - MARGIN_CM - x) / 45.0 * 1.8);
    for (i, step) in steps.iter().enumerate() {
        c.text(
            Point::new(x, square.y0 + side - 0.3 - i as f64 * size * 1.6),
            size,
            step,
            Align::Left,
        );
    }
    c
}
