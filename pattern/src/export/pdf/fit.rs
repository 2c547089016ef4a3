//! Choosing how wide the rows of the printed layout are: the width, in whole columns of pages,
//! that prints the fewest pages.

use kurbo::{Point, Rect, Size};

use super::tiles::{TileGrid, polygon_meets_rect};
use crate::export::layout::{LaidOutPanel, cut_boxes, lay_out_boxes};
use crate::export::seam::seam_allowance_outline;
use crate::pattern::Pattern;

/// Places of panels and the sheet's extent.
type Layout = (Vec<LaidOutPanel>, Rect);

/// The layout (places and sheet) for `tile`-sized pages overlapping by `overlap` cm that needs
/// the fewest pages with ink (then the fewest tiles), among rows 1, 2, … page columns wide.
pub fn fewest_pages_layout(
    pattern: &Pattern,
    allowance: f64,
    tile: Size,
    overlap: f64,
    max_tiles: usize,
) -> Layout {
    let boxes = cut_boxes(pattern, allowance);
    let cuts: Vec<(Vec<Point>, Rect)> = boxes
        .iter()
        .map(|(name, bbox)| {
            (
                seam_allowance_outline(&pattern.panels[name], allowance),
                *bbox,
            )
        })
        .collect();
    let single = lay_out_boxes(&boxes, f64::INFINITY);
    let step = tile.width - overlap;
    let widest = ((single.1.width() - overlap) / step).ceil();
    let columns = if widest.is_finite() && widest >= 1.0 {
        (widest as usize).min(max_tiles)
    } else {
        1
    };
    let mut best: Option<((usize, usize), Layout)> = None;
    for k in 1..=columns {
        let layout = lay_out_boxes(&boxes, k as f64 * step + overlap);
        let Some(grid) = TileGrid::covering(layout.1, tile, overlap, max_tiles) else {
            continue;
        };
        let pages = grid
            .tiles()
            .filter(|t| {
                let region = grid.region(*t);
                layout.0.iter().zip(&cuts).any(|(place, (cut, bbox))| {
                    let local = region - place.offset;
                    bbox.x0 <= local.x1
                        && local.x0 <= bbox.x1
                        && bbox.y0 <= local.y1
                        && local.y0 <= bbox.y1
                        && polygon_meets_rect(cut, local)
                })
            })
            .count();
        let score = (pages, grid.rows * grid.cols);
        if best.as_ref().is_none_or(|(s, _)| score < *s) {
            best = Some((score, layout));
        }
    }
    best.map_or(single, |(_, layout)| layout)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::template;

    #[test]
    fn rows_print_no_more_pages_than_one_long_row() {
        let t = template("jumpsuit").unwrap();
        let tile = Size::new(19.0, 27.7);
        let count = |layout: &(Vec<LaidOutPanel>, Rect)| {
            let grid = TileGrid::covering(layout.1, tile, 1.5, 400).unwrap();
            grid.rows * grid.cols
        };
        let single = crate::export::layout::lay_out(&t, 1.0);
        let fitted = fewest_pages_layout(&t, 1.0, tile, 1.5, 400);
        assert_eq!(fitted.0.len(), single.0.len());
        assert!(fitted.1.height() > single.1.height(), "it wraps into rows");
        assert!(count(&fitted) < count(&single));
    }
}
