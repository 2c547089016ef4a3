//! Mask → outline: marching squares on the fill channel at its 0.5 level, through pixel centres.

use std::collections::HashMap;

use kurbo::Point;

use super::Mask;
use crate::geometry::polygon_signed_area as signed_area;

/// The fill level that the outline follows.
const LEVEL: f32 = 0.5;

/// A crossing between two neighbouring pixels on either side of the level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Crossing {
    /// Between (r, c) and (r, c + 1).
    Across(isize, isize),
    /// Between (r, c) and (r + 1, c).
    Down(isize, isize),
}

/// The outer boundary of the largest region, counter-clockwise in frame coordinates (cm).
///
/// Points lie on the fill's 0.5 level, interpolated linearly between neighbouring pixel
/// centres; the ring is not closed (its first point is not repeated). Empty for an empty mask.
pub fn trace_outer_contour(mask: &Mask) -> Vec<Point> {
    let mut links: HashMap<Crossing, [Option<Crossing>; 2]> = HashMap::new();
    let mut join = |a: Crossing, b: Crossing| {
        for (from, to) in [(a, b), (b, a)] {
            let slot = links.entry(from).or_default();
            let free = if slot[0].is_none() { 0 } else { 1 };
            slot[free] = Some(to);
        }
    };
    let value = |r: isize, c: isize| mask.fill_at(r, c);
    let inside = |r: isize, c: isize| value(r, c) >= LEVEL;
    let (h, w) = (mask.frame.height as isize, mask.frame.width as isize);
    for i in -1..h {
        for j in -1..w {
            let case = inside(i, j) as u8
                | (inside(i, j + 1) as u8) << 1
                | (inside(i + 1, j + 1) as u8) << 2
                | (inside(i + 1, j) as u8) << 3;
            let top = Crossing::Across(i, j);
            let bottom = Crossing::Across(i + 1, j);
            let left = Crossing::Down(i, j);
            let right = Crossing::Down(i, j + 1);
            let centre_inside = || {
                (value(i, j) + value(i, j + 1) + value(i + 1, j) + value(i + 1, j + 1)) / 4.0
                    >= LEVEL
            };
            match case {
                1 | 14 => join(top, left),
                2 | 13 => join(top, right),
                4 | 11 => join(right, bottom),
                8 | 7 => join(bottom, left),
                3 | 12 => join(left, right),
                6 | 9 => join(top, bottom),
                // Saddles: the diagonal pair joins when the cell's mean is inside.
                5 | 10 if (case == 5) == centre_inside() => {
                    join(top, right);
                    join(left, bottom);
                }
                5 | 10 => {
                    join(top, left);
                    join(right, bottom);
                }
                _ => {}
            }
        }
    }
    let position = |c: Crossing| {
        let ((r0, c0), (r1, c1)) = match c {
            Crossing::Across(r, col) => ((r, col), (r, col + 1)),
            Crossing::Down(r, col) => ((r, col), (r + 1, col)),
        };
        let (a, b) = (value(r0, c0), value(r1, c1));
        let t = if a == b {
            0.5
        } else {
            ((LEVEL - a) / (b - a)).clamp(0.0, 1.0) as f64
        };
        mask.frame.pixel_centre(
            r0 as f64 + t * (r1 - r0) as f64,
            c0 as f64 + t * (c1 - c0) as f64,
        )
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
        let mut current = links[&start][0].expect("every crossing is joined");
        while current != start {
            visited.insert(current, ());
            ring.push(current);
            let [a, b] = links[&current];
            let next = match (a, b) {
                (Some(a), Some(b)) if a == previous => b,
                (Some(a), _) => a,
                _ => previous,
            };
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
        // Sub-pixel: the area is right to a fraction of a pixel along the perimeter.
        assert!((area - side * side).abs() < 0.5 * side * s, "{area}");
    }

    #[test]
    fn contour_points_lie_on_a_slanted_edge() {
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(60.0, 11.0),
            Point::new(20.0, 50.0),
        ]);
        let contour = trace_outer_contour(&rasterize(&p));
        let c = p.bounding_box().center().to_vec2();
        let (a, b) = ((p.vertices[0] - c).to_vec2(), (p.vertices[1] - c).to_vec2());
        let s = CANONICAL_FRAME.cm_per_pixel;
        let along = (b - a).normalize();
        let near: Vec<f64> = contour
            .iter()
            .filter(|q| {
                let t = (q.to_vec2() - a).dot(along);
                t > 4.0 * s && t < (b - a).hypot() - 4.0 * s
            })
            .map(|q| along.cross(q.to_vec2() - a).abs())
            .filter(|&d| d < 2.0 * s)
            .collect();
        assert!(near.len() > 20);
        assert!(near.iter().all(|&d| d < 0.15 * s), "{near:?}");
    }

    #[test]
    fn the_largest_of_two_regions_wins() {
        let mut m = crate::mask::Mask::empty(CANONICAL_FRAME);
        let w = CANONICAL_FRAME.width;
        for (lo, hi) in [(10, 20), (40, 80)] {
            for r in lo..hi {
                for c in lo..hi {
                    m.fill[r * w + c] = 1.0;
                }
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
