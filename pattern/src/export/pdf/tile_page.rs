//! One printed page: its share of the pattern at 1:1, its frame, the dashed lines and circles
//! to lay its neighbours on, and its name.

use kurbo::{Affine, Point, Rect, Vec2};

use super::MARGIN_CM;
use super::content::{Align, Content};
use super::paper::{PT_PER_CM, Paper};
use super::tiles::{Tile, TileGrid, piece_has_ink};
use crate::export::drawing::Drawing;

/// Radius (cm) of an alignment circle.
const MARK_RADIUS_CM: f64 = 0.35;

/// Font size (cm) of the page's big name.
const NAME_SIZE_CM: f64 = 1.0;

/// Font size (cm) of small print.
const SMALL_CM: f64 = 0.25;

/// Where a page sits among all printed pages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PageNumber {
    /// This page's number in the file, from 1.
    pub number: usize,
    /// The number of pages in the file.
    pub count: usize,
}

/// The content of the page that prints `tile` of `grid`.
pub fn tile_page(
    drawing: &Drawing,
    grid: &TileGrid,
    tile: Tile,
    paper: Paper,
    page: PageNumber,
) -> Content {
    let (w, h) = paper.size_cm();
    let frame = Rect::new(MARGIN_CM, MARGIN_CM, w - MARGIN_CM, h - MARGIN_CM);
    let region = grid.region(tile);
    let overlap = grid.overlap;
    let mut c = Content::default();
    c.transform(Affine::scale(PT_PER_CM));

    c.save();
    c.clip(frame);
    c.transform(Affine::translate(Vec2::new(
        MARGIN_CM - region.x0,
        MARGIN_CM - region.y0,
    )));
    for piece in &drawing.pieces {
        if piece_has_ink(piece, region) {
            for item in &piece.items {
                c.item(item);
            }
        }
    }
    c.restore();

    c.grey(0.55);
    c.line_width(0.02);
    c.dash(None);
    c.rect(frame);
    c.stroke();

    let right = tile.col + 1 < grid.cols;
    let left = tile.col > 0;
    let below = tile.row + 1 < grid.rows;
    let above = tile.row > 0;
    c.grey(0.0);
    c.dash(Some([0.3, 0.15]));
    if right {
        c.line(
            Point::new(frame.x1 - overlap, frame.y0),
            Point::new(frame.x1 - overlap, frame.y1),
        );
    }
    if below {
        c.line(
            Point::new(frame.x0, frame.y0 + overlap),
            Point::new(frame.x1, frame.y0 + overlap),
        );
    }
    c.stroke();
    c.dash(None);
    let along_y = [0.25, 0.75].map(|f| frame.y0 + f * frame.height());
    let along_x = [0.25, 0.75].map(|f| frame.x0 + f * frame.width());
    for y in along_y {
        if left {
            mark(&mut c, Point::new(frame.x0 + overlap / 2.0, y));
            c.line(Point::new(0.0, y), Point::new(frame.x0, y));
        }
        if right {
            mark(&mut c, Point::new(frame.x1 - overlap / 2.0, y));
            c.line(Point::new(frame.x1, y), Point::new(w, y));
        }
    }
    for x in along_x {
        if above {
            mark(&mut c, Point::new(x, frame.y1 - overlap / 2.0));
            c.line(Point::new(x, frame.y1), Point::new(x, h));
        }
        if below {
            mark(&mut c, Point::new(x, frame.y0 + overlap / 2.0));
            c.line(Point::new(x, 0.0), Point::new(x, frame.y0));
        }
    }
    c.stroke();

    let name = tile.label();
    let place = format!(
        "row {} of {}, column {} of {}",
        tile.row + 1,
        grid.rows,
        tile.col + 1,
        grid.cols
    );
    let neighbour = |row: usize, col: usize| Tile { row, col }.label();
    let small_y = MARGIN_CM / 2.0 - SMALL_CM / 3.0;
    c.text(
        Point::new(frame.x0, h - MARGIN_CM / 2.0 - SMALL_CM / 3.0),
        SMALL_CM,
        &format!(
            "Page {} of {}: tile {name}, {place}. Print on {} paper at 100 % (actual size).",
            page.number,
            page.count,
            paper.name()
        ),
        Align::Left,
    );
    if above {
        c.text(
            Point::new(frame.x1, h - MARGIN_CM / 2.0 - SMALL_CM / 3.0),
            SMALL_CM,
            &format!("above: {}", neighbour(tile.row - 1, tile.col)),
            Align::Right,
        );
    }
    if below {
        c.text(
            Point::new(w / 2.0, small_y),
            SMALL_CM,
            &format!("below: {}", neighbour(tile.row + 1, tile.col)),
            Align::Centre,
        );
    }
    if left {
        c.text(
            Point::new(MARGIN_CM / 2.0, h / 2.0),
            SMALL_CM,
            &neighbour(tile.row, tile.col - 1),
            Align::Centre,
        );
    }
    if right {
        c.text(
            Point::new(w - MARGIN_CM / 2.0, h / 2.0),
            SMALL_CM,
            &neighbour(tile.row, tile.col + 1),
            Align::Centre,
        );
    }
    c.grey(0.45);
    let corner = Point::new(
        frame.x0 + overlap + 0.3,
        frame.y1 - overlap - NAME_SIZE_CM - 0.1,
    );
    c.text(corner, NAME_SIZE_CM, &name, Align::Left);
    c.text(
        corner - Vec2::new(0.0, 0.5),
        SMALL_CM * 1.2,
        &place,
        Align::Left,
    );
    c
}

/// An alignment circle with a cross through it.
fn mark(c: &mut Content, at: Point) {
    c.circle(at, MARK_RADIUS_CM);
    let arm = MARK_RADIUS_CM * 1.6;
    c.line(at - Vec2::new(arm, 0.0), at + Vec2::new(arm, 0.0));
    c.line(at - Vec2::new(0.0, arm), at + Vec2::new(0.0, arm));
}
