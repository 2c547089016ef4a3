//! Panel L2 (FACTS §5, as NeuralTailor computes it).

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
}
