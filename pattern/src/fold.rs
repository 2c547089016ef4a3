//! A half panel cut on the fold: the half and its reflection across one of its edges (the fold,
//! a centre front or back), made one panel, the fold edge gone. Its loop starts at the vertex
//! nearest its lower-left corner, as normalized loops do.

use kurbo::Point;

use crate::edge::Edge;
use crate::normalize::lower_left_edge;
use crate::panel::Panel;

/// A panel unfolded, with where each edge of the half went.
#[derive(Clone, Debug, PartialEq)]
pub struct Unfolded {
    /// The whole panel, placed as the half was.
    pub panel: Panel,
    /// Per edge of the half, its index in the whole panel (`None` for the fold).
    pub kept: Vec<Option<usize>>,
    /// Per edge of the half, the index of its reflection in the whole panel (`None` for the
    /// fold).
    pub reflected: Vec<Option<usize>>,
}

/// `half` with its reflection across the chord of its edge `fold` (the whole panel of a piece
/// cut on the fold); `None` when there is no such edge, the half has fewer than three edges or
/// the fold has no length.
pub fn unfold(half: &Panel, fold: usize) -> Option<Unfolded> {
    let n = half.edges.len();
    if fold >= n || n < 3 {
        return None;
    }
    let (a, b) = half.edge_points(fold);
    let along = b - a;
    if along.hypot() < 1e-9 {
        return None;
    }
    let axis = along / along.hypot();
    let reflect = |p: Point| -> Point {
        let d = p - a;
        let foot = axis * d.dot(axis);
        a + foot * 2.0 - d
    };
    // The half's vertices, then the reflection of each but the fold's two ends.
    let [fold_start, fold_end] = half.edges[fold].endpoints;
    let mut vertices = half.vertices.clone();
    let mut image = vec![0; half.vertices.len()];
    for (v, p) in half.vertices.iter().enumerate() {
        image[v] = if v == fold_start || v == fold_end {
            v
        } else {
            vertices.push(reflect(*p));
            vertices.len() - 1
        };
    }
    // The loop: the half's edges from the fold's end round to its start, then their
    // reflections in reverse order, each run backwards, from the fold's start back to its end.
    let mut edges = Vec::with_capacity(2 * (n - 1));
    let (mut kept, mut reflected) = (vec![None; n], vec![None; n]);
    for j in 0..n - 1 {
        let e = (fold + 1 + j) % n;
        kept[e] = Some(edges.len());
        edges.push(half.edges[e].clone());
    }
    for k in 0..n - 1 {
        let e = (fold + n - 1 - k) % n;
        let edge = &half.edges[e];
        reflected[e] = Some(edges.len());
        edges.push(Edge {
            endpoints: [image[edge.end()], image[edge.start()]],
            curve: edge.curve.reversed().mirrored(),
            label: edge.label.clone(),
        });
    }
    let mut panel = Panel {
        vertices,
        edges,
        ..half.clone()
    };
    let shift = lower_left_edge(&panel);
    panel.edges.rotate_left(shift);
    let m = panel.edges.len();
    let renumber = |i: Option<usize>| i.map(|i| (i + m - shift) % m);
    Some(Unfolded {
        panel,
        kept: kept.into_iter().map(renumber).collect(),
        reflected: reflected.into_iter().map(renumber).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::Curve;

    #[test]
    fn a_half_front_unfolds_across_its_centre_edge_into_the_whole_front() {
        // A 20 × 50 cm half front, counter-clockwise from the lower left, its centre front the
        // right edge (x = 20) and its neckline (the top edge) bowing down.
        let mut half = Panel::polygon(
            [
                (0.0, 0.0),
                (20.0, 0.0),
                (20.0, 45.0),
                (8.0, 50.0),
                (0.0, 50.0),
            ]
            .map(|(x, y)| Point::new(x, y))
            .to_vec(),
        );
        half.edges[2].curve = Curve::Quadratic {
            control: Point::new(0.5, -0.2),
        };
        let whole = unfold(&half, 1).unwrap();
        let panel = &whole.panel;
        assert_eq!(panel.edges.len(), 8);
        assert!((panel.area() - 2.0 * half.area()).abs() < 1e-6);
        let r = panel.bounding_box();
        assert!((r.width() - 40.0).abs() < 1e-9 && (r.height() - 50.0).abs() < 1e-9);
        assert!(!panel.self_intersects());
        // Every edge but the fold is kept once and reflected once, as long as it was.
        assert_eq!(whole.kept[1], None);
        assert_eq!(whole.reflected[1], None);
        for e in [0, 2, 3, 4] {
            let (k, m) = (whole.kept[e].unwrap(), whole.reflected[e].unwrap());
            assert!((panel.edge_length(k) - half.edge_length(e)).abs() < 1e-9);
            assert!((panel.edge_length(m) - half.edge_length(e)).abs() < 1e-9);
        }
        // The loop starts at the lower left; the hem's reflection runs on from the fold's foot
        // to the reflection of the half's first corner.
        assert_eq!(panel.vertices[panel.edges[0].start()], Point::new(0.0, 0.0));
        let hem = &panel.edges[whole.reflected[0].unwrap()];
        assert_eq!(
            [panel.vertices[hem.start()], panel.vertices[hem.end()]],
            [Point::new(20.0, 0.0), Point::new(40.0, 0.0)]
        );
        assert!(unfold(&half, 9).is_none());
    }
}
