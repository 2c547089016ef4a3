//! Panel L2 (FACTS §5, as NeuralTailor computes it), and its uncentred form: the loops where
//! the panels sit in 3D.

use kurbo::{Point, Vec2};

use crate::geometry::{points_bounds, polygon_iou_in};
use crate::panel::Panel;

/// The mean distance (cm) between the loop vertices of two panels after centring each loop on
/// its mean, with the ground-truth loop's start shifted cyclically to the best fit.
///
/// Loops of different lengths are padded with their centre (the origin after centring), as the
/// network's padded outputs are.
pub fn panel_l2(predicted: &Panel, truth: &Panel) -> f64 {
    loop_l2(&predicted.loop_points(), &truth.loop_points())
}

/// [`panel_l2`] on two loops of points.
pub fn loop_l2(predicted: &[Point], truth: &[Point]) -> f64 {
    let n = predicted.len().max(truth.len());
    if n == 0 {
        return 0.0;
    }
    let centred = |points: &[Point]| -> Vec<Vec2> {
        let mean =
            points.iter().fold(Vec2::ZERO, |a, p| a + p.to_vec2()) / points.len().max(1) as f64;
        let mut out: Vec<Vec2> = points.iter().map(|p| p.to_vec2() - mean).collect();
        out.resize(n, Vec2::ZERO);
        out
    };
    let (p, t) = (centred(predicted), centred(truth));
    (0..truth.len().max(1))
        .map(|shift| {
            (0..n)
                .map(|i| (p[i] - t[(i + shift) % n]).hypot())
                .sum::<f64>()
                / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// The grid (cells a side) on which [`centred_shape_iou`] compares two panels.
const SHAPE_IOU_GRID: usize = 128;

/// The shape IoU of two panels: the intersection over union of their outlines, each centred on
/// its bounding box's centre, in cm (so size and proportions count, where a panel sits does
/// not), sampled on a grid over the box around both.
pub fn centred_shape_iou(a: &Panel, b: &Panel) -> f64 {
    let centred = |panel: &Panel| -> Vec<Point> {
        let outline = panel.flatten(0.05);
        let centre = points_bounds(&outline).center();
        outline.iter().map(|p| *p - centre.to_vec2()).collect()
    };
    let (a, b) = (centred(a), centred(b));
    let frame = points_bounds(&a).union(points_bounds(&b));
    if frame.width() <= 0.0 || frame.height() <= 0.0 {
        return 0.0;
    }
    polygon_iou_in(&a, &b, frame, SHAPE_IOU_GRID)
}

/// Panel L2 without the centring: the mean distance (cm) between the two panels' loop vertices
/// where each panel sits in the garment's 3D frame, with the ground-truth loop's start shifted
/// cyclically to the best fit. A shorter loop is padded with its own centroid.
pub fn placed_panel_l2(predicted: &Panel, truth: &Panel) -> f64 {
    let placed = |panel: &Panel| -> Vec<[f64; 3]> {
        panel
            .loop_points()
            .into_iter()
            .map(|p| panel.point_3d(p))
            .collect()
    };
    placed_loop_l2(&placed(predicted), &placed(truth))
}

/// [`placed_panel_l2`] on two loops of 3D points.
pub fn placed_loop_l2(predicted: &[[f64; 3]], truth: &[[f64; 3]]) -> f64 {
    let n = predicted.len().max(truth.len());
    if n == 0 {
        return 0.0;
    }
    let padded = |points: &[[f64; 3]]| -> Vec<[f64; 3]> {
        let count = points.len().max(1) as f64;
        let mean = [0, 1, 2].map(|i| points.iter().map(|p| p[i]).sum::<f64>() / count);
        let mut out = points.to_vec();
        out.resize(n, mean);
        out
    };
    let (p, t) = (padded(predicted), padded(truth));
    let distance =
        |a: [f64; 3], b: [f64; 3]| (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
    (0..truth.len().max(1))
        .map(|shift| {
            (0..n)
                .map(|i| distance(p[i], t[(i + shift) % n]))
                .sum::<f64>()
                / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(offset: f64) -> Vec<Point> {
        vec![
            Point::new(offset, offset),
            Point::new(offset + 2.0, offset),
            Point::new(offset + 2.0, offset + 2.0),
            Point::new(offset, offset + 2.0),
        ]
    }

    /// A `width` × `height` rectangle with its corner at `at`.
    fn rectangle(at: f64, width: f64, height: f64) -> Panel {
        Panel::polygon(vec![
            Point::new(at, at),
            Point::new(at + width, at),
            Point::new(at + width, at + height),
            Point::new(at, at + height),
        ])
    }

    #[test]
    fn shape_iou_ignores_where_a_panel_sits_but_not_its_size() {
        // The same 40 × 60 cm rectangle anywhere: 1.
        let iou = centred_shape_iou(&rectangle(0.0, 40.0, 60.0), &rectangle(25.0, 40.0, 60.0));
        assert!((iou - 1.0).abs() < 1e-9, "{iou}");
        // A 40 × 60 inside a 40 × 120, both centred: 2400 / 4800 cm² = 0.5 by hand.
        let iou = centred_shape_iou(&rectangle(0.0, 40.0, 60.0), &rectangle(7.0, 40.0, 120.0));
        assert!((iou - 0.5).abs() < 0.01, "{iou}");
        // A 20 × 20 square and a 40 × 10 bar, both centred: 200 / (400 + 400 - 200) = 1/3.
        let iou = centred_shape_iou(&rectangle(0.0, 20.0, 20.0), &rectangle(0.0, 40.0, 10.0));
        assert!((iou - 1.0 / 3.0).abs() < 0.01, "{iou}");
    }

    #[test]
    fn translation_and_start_vertex_do_not_count() {
        let mut shifted = square(5.0);
        shifted.rotate_left(2);
        assert!(loop_l2(&shifted, &square(0.0)) < 1e-12);
    }

    #[test]
    fn moving_one_vertex_costs_its_share() {
        let mut moved = square(0.0);
        moved[0].x -= 4.0;
        // The centroid moves by 1 in x: three vertices are 1 off, the moved one 3 off.
        assert!((loop_l2(&moved, &square(0.0)) - 1.5).abs() < 1e-12);
    }

    #[test]
    fn a_missing_vertex_is_padded_with_the_centre() {
        let truth = square(0.0);
        let l2 = loop_l2(&truth[..3], &truth);
        assert!(l2 > 0.1);
        assert!(panel_l2(&Panel::polygon(truth.clone()), &Panel::polygon(truth)) < 1e-12);
    }

    #[test]
    fn a_panel_moved_in_3d_costs_its_distance_only_when_placed() {
        let truth = Panel::polygon(square(0.0));
        let mut moved = truth.clone();
        moved.translation = [0.0, 0.0, 3.0];
        // Every vertex is 3 cm off in z; the centred Panel L2 sees none of it.
        assert!((placed_panel_l2(&moved, &truth) - 3.0).abs() < 1e-12);
        assert!(panel_l2(&moved, &truth) < 1e-12);
        // Turned a half turn about y, the square (0..2 in x) lands on -2..0: at the best start
        // the two vertices on the axis stay and the other two are 4 cm off, a mean of 2.
        let mut turned = truth.clone();
        turned.rotation = [0.0, 180.0, 0.0];
        let l2 = placed_panel_l2(&turned, &truth);
        assert!((l2 - 2.0).abs() < 1e-9, "{l2}");
    }

    #[test]
    fn a_placed_loop_missing_a_vertex_is_padded_with_its_centroid() {
        let truth = [[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 3.0, 0.0]];
        // Two of three vertices right and the third padded with their mean (1.5, 0, 0), which
        // at the best start stands against (0, 3, 0): sqrt(1.5² + 3²) over the three vertices.
        let l2 = placed_loop_l2(&truth[..2], &truth);
        let expected = (1.5f64.powi(2) + 9.0).sqrt() / 3.0;
        assert!((l2 - expected).abs() < 1e-12, "{l2} against {expected}");
    }
}
