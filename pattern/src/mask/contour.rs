//! Mask → outline: marching squares through pixel centres (inside pixels joined diagonally).

use std::collections::HashMap;

use kurbo::Point;

use super::Mask;
use crate::geometry::polygon_signed_area as signed_area;

/// A crossing between two neighbouring pixels of different value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Crossing {
    /// Between (r, c) and (r, c + 1).
    Across(isize, isize),
    /// Between (r, c) and (r + 1, c).
    Down(isize, isize),
}

/// The outer boundary of the largest region, counter-clockwise in frame coordinates (cm).
///
/// Points sit halfway between an inside and an outside pixel centre. Empty for an empty mask.
pub fn trace_outer_contour(mask: &Mask) -> Vec<Point> {
    let mut links: HashMap<Crossing, Vec<Crossing>> = HashMap::new();
    let mut join = |a: Crossing, b: Crossing| {
        links.entry(a).or_default().push(b);
        links.entry(b).or_default().push(a);
    };
    let (h, w) = (mask.frame.height as isize, mask.frame.width as isize);
    for i in -1..h {
        for j in -1..w {
            let case = mask.get(i, j) as u8
                | (mask.get(i, j + 1) as u8) << 1
                | (mask.get(i + 1, j + 1) as u8) << 2
                | (mask.get(i + 1, j) as u8) << 3;
            let top = Crossing::Across(i, j);
            let bottom = Crossing::Across(i + 1, j);
            let left = Crossing::Down(i, j);
            let right = Crossing::Down(i, j + 1);
            match case {
                1 | 14 => join(top, left),
                2 | 13 => join(top, right),
                4 | 11 => join(right, bottom),
                8 | 7 => join(bottom, left),
                3 | 12 => join(left, right),
                6 | 9 => join(top, bottom),
                5 => {
                    join(top, right);
                    join(left, bottom);
                }
                10 => {
                    join(top, left);
                    join(right, bottom);
                }
                _ => {}
            }
        }
    }
    let position = |c: Crossing| match c {
        Crossing::Across(r, col) => mask.frame.pixel_centre(r as f64, col as f64 + 0.5),
        Crossing::Down(r, col) => mask.frame.pixel_centre(r as f64 + 0.5, col as f64),
    };
    let mut best: Vec<Point> = Vec::new();
    let mut best_area = 0.0;
    let mut visited: HashMap<Crossing, ()> = HashMap::new();
    let mut starts: Vec<Crossing> = links.keys().copied().collect();
    starts.sort_by_key(|c| match *c {
        Crossing::Across(r, col) => (0, r, col),
        Crossing::Down(r, col) => (1, r, col),
    });
    for start in starts {
        if visited.contains_key(&start) {
            continue;
        }
        let mut ring = vec![start];
        visited.insert(start, ());
        let mut previous = start;
        let mut current = links[&start][0];
        while current != start {
            visited.insert(current, ());
            ring.push(current);
            let next = links[&current]
                .iter()
                .copied()
                .find(|&n| n != previous)
                .unwrap_or(previous);
            previous = current;
            current = next;
        }
        let points: Vec<Point> = ring.into_iter().map(position).collect();
        let area = signed_area(&points);
        if area.abs() > best_area {
            best_area = area.abs();
            best = points;
            if area < 0.0 {
                best.reverse();
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mask::{CANONICAL_FRAME, rasterize};
    use crate::panel::Panel;

    #[test]
    fn contour_of_a_square_is_counter_clockwise_with_its_area() {
        let side = 40.0;
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(side, 0.0),
            Point::new(side, side),
            Point::new(0.0, side),
        ]);
        let contour = trace_outer_contour(&rasterize(&p));
        let area = signed_area(&contour);
        let s = CANONICAL_FRAME.cm_per_pixel;
        assert!(area > 0.0);
        assert!((area - side * side).abs() < 4.0 * side * s);
    }

    #[test]
    fn the_largest_of_two_regions_wins() {
        let mut m = crate::mask::Mask::empty(CANONICAL_FRAME);
        let w = CANONICAL_FRAME.width;
        for r in 10..20 {
            for c in 10..20 {
                m.cells[r * w + c] = true;
            }
        }
        for r in 40..80 {
            for c in 40..80 {
                m.cells[r * w + c] = true;
            }
        }
        let contour = trace_outer_contour(&m);
        let s = CANONICAL_FRAME.cm_per_pixel;
        assert!(signed_area(&contour) > 30.0 * 30.0 * s * s);
    }

    #[test]
    fn empty_mask_has_no_contour() {
        assert!(trace_outer_contour(&crate::mask::Mask::empty(CANONICAL_FRAME)).is_empty());
    }
}
