//! Panel L2 (FACTS §5, as NeuralTailor computes it), and its uncentred form: the loops where
//! the panels sit in 3D.

use kurbo::{Point, Vec2};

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
