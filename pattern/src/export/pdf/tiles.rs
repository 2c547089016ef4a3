//! Cutting the laid-out sheet into printer pages: the grid of overlapping tiles, their labels,
//! and which of them carry any of the pattern.

use kurbo::{Point, Rect, Size};

use super::content::text_bounds;
use crate::export::drawing::{Drawing, PieceDrawing, Shape};
use crate::geometry::polygon_contains;

/// One printer page's share of the sheet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tile {
    /// Row from the top, from 0.
    pub row: usize,
    /// Column from the left, from 0.
    pub col: usize,
}

/// The grid of tiles covering the sheet, anchored at its top left corner; neighbouring tiles
/// share a strip `overlap` cm wide.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TileGrid {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// The sheet area one page prints (cm).
    pub tile: Size,
    /// The width of the strip shared with a neighbour (cm).
    pub overlap: f64,
    /// The sheet's top left corner (cm, y up).
    pub origin: Point,
}

impl TileGrid {
    /// The grid of `tile`-sized pages overlapping by `overlap` cm that covers `sheet`; `None` when
    /// it would take more than `max_tiles` pages (or the sizes make no sense).
    pub fn covering(sheet: Rect, tile: Size, overlap: f64, max_tiles: usize) -> Option<TileGrid> {
        let step = Size::new(tile.width - overlap, tile.height - overlap);
        if !(step.width > 0.0 && step.height > 0.0 && overlap >= 0.0) {
            return None;
        }
        let count = |extent: f64, step: f64| ((extent - overlap) / step).ceil().max(1.0);
        let (cols, rows) = (
            count(sheet.width(), step.width),
            count(sheet.height(), step.height),
        );
        if (cols * rows).is_nan() || cols * rows > max_tiles as f64 {
            return None;
        }
        Some(TileGrid {
            rows: rows as usize,
            cols: cols as usize,
            tile,
            overlap,
            origin: Point::new(sheet.x0, sheet.y1),
        })
    }

    /// Every tile, row by row from the top left.
    pub fn tiles(&self) -> impl Iterator<Item = Tile> + '_ {
        (0..self.rows).flat_map(move |row| (0..self.cols).map(move |col| Tile { row, col }))
    }

    /// The sheet area (cm, y up) that `tile` prints, overlaps included.
    pub fn region(&self, tile: Tile) -> Rect {
        let x0 = self.origin.x + tile.col as f64 * (self.tile.width - self.overlap);
        let y1 = self.origin.y - tile.row as f64 * (self.tile.height - self.overlap);
        Rect::new(x0, y1 - self.tile.height, x0 + self.tile.width, y1)
    }

    /// The part of the region that belongs to `tile` alone up to the next row and column: the
    /// cells of all tiles cover the grid without overlapping.
    pub fn cell(&self, tile: Tile) -> Rect {
        let region = self.region(tile);
        let x1 = if tile.col + 1 < self.cols {
            region.x1 - self.overlap
        } else {
            region.x1
        };
        let y0 = if tile.row + 1 < self.rows {
            region.y0 + self.overlap
        } else {
            region.y0
        };
        Rect::new(region.x0, y0, x1, region.y1)
    }

    /// The whole area the grid covers.
    pub fn extent(&self) -> Rect {
        let last = self.region(Tile {
            row: self.rows - 1,
            col: self.cols - 1,
        });
        Rect::new(self.origin.x, last.y0, last.x1, self.origin.y)
    }
}

impl Tile {
    /// The tile's name: a row letter (A, B, …, Z, AA, …) then the column number, e.g. `B3`.
    pub fn label(&self) -> String {
        let mut letters = Vec::new();
        let mut n = self.row + 1;
        while n > 0 {
            n -= 1;
            letters.push(char::from(b'A' + (n % 26) as u8));
            n /= 26;
        }
        letters.iter().rev().collect::<String>() + &(self.col + 1).to_string()
    }
}

/// Whether any piece of `drawing` has ink in `region` (see [`piece_has_ink`]).
pub fn has_ink(drawing: &Drawing, region: Rect) -> bool {
    drawing
        .pieces
        .iter()
        .any(|piece| piece_has_ink(piece, region))
}

/// Whether the piece's cut line or inside (where every path of it lies) or any of its texts
/// falls in `region`.
pub fn piece_has_ink(piece: &PieceDrawing, region: Rect) -> bool {
    polygon_meets_rect(&piece.cut, region)
        || piece.items.iter().any(|i| match &i.shape {
            Shape::Text { at, size, text } if i.style.visible => {
                overlaps(text_bounds(*at, *size, text), region)
            }
            _ => false,
        })
}

/// Whether the closed polygon and the rectangle share any area or boundary point.
pub fn polygon_meets_rect(polygon: &[Point], rect: Rect) -> bool {
    let n = polygon.len();
    if n == 0 {
        return false;
    }
    (0..n).any(|i| segment_meets_rect(polygon[i], polygon[(i + 1) % n], rect))
        || polygon_contains(polygon, rect.center())
}

fn overlaps(a: Rect, b: Rect) -> bool {
    a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1
}

/// Liang–Barsky: whether any point of segment `a`–`b` lies in `rect`.
fn segment_meets_rect(a: Point, b: Point, rect: Rect) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x - rect.x0),
        (d.x, rect.x1 - a.x),
        (-d.y, a.y - rect.y0),
        (d.y, rect.y1 - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    t0 <= t1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_covers_the_sheet_and_cells_do_not_overlap() {
        let sheet = Rect::new(0.0, 0.0, 100.0, 40.0);
        let grid = TileGrid::covering(sheet, Size::new(19.0, 27.7), 1.5, 100).unwrap();
        assert_eq!((grid.rows, grid.cols), (2, 6));
        let extent = grid.extent();
        assert!(extent.x1 >= sheet.x1 && extent.y0 <= sheet.y0);
        let cells: Vec<Rect> = grid.tiles().map(|t| grid.cell(t)).collect();
        let area: f64 = cells.iter().map(|c| c.area()).sum();
        assert!((area - extent.area()).abs() < 1e-6);
        let a = grid.region(Tile { row: 0, col: 0 });
        let b = grid.region(Tile { row: 0, col: 1 });
        assert!((a.x1 - b.x0 - 1.5).abs() < 1e-9);
        assert!(
            TileGrid::covering(
                Rect::new(0.0, 0.0, 1e9, 1e9),
                Size::new(19.0, 27.7),
                1.5,
                100
            )
            .is_none()
        );
    }

    #[test]
    fn labels_count_rows_in_letters() {
        assert_eq!(Tile { row: 1, col: 2 }.label(), "B3");
        assert_eq!(Tile { row: 25, col: 0 }.label(), "Z1");
        assert_eq!(Tile { row: 26, col: 9 }.label(), "AA10");
    }

    #[test]
    fn a_rect_inside_or_crossed_by_a_polygon_meets_it() {
        let square = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ];
        assert!(polygon_meets_rect(&square, Rect::new(2.0, 2.0, 3.0, 3.0)));
        assert!(polygon_meets_rect(
            &square,
            Rect::new(9.0, -5.0, 20.0, 20.0)
        ));
        assert!(!polygon_meets_rect(
            &square,
            Rect::new(11.0, 0.0, 20.0, 20.0)
        ));
    }
}
