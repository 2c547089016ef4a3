//! A predicted slot's 2D outline, either from its mask or from the learned outline head, in the
//! mask's canonical frame: centred on its bounding box, in cm.

use kurbo::{Point, Vec2};
use pattern::mask::{CM_PER_PIXEL, MASK_SIZE, Mask, MaskFrame, vectorize};
use pattern::{Curve, Edge, Panel};

/// Where a predicted panel's outline comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutlineSource {
    /// The predicted mask, vectorized by the pattern crate.
    Mask,
    /// The learned vertex and curvature head.
    Learned,
}

/// Curvature offsets below this (relative to the edge length) are drawn as straight edges.
const STRAIGHT_BELOW: f64 = 0.02;

/// The panel outlined by a predicted `channels × side × side` mask (`side` divides the
/// canonical frame, so each pixel spans `CM_PER_PIXEL · MASK_SIZE / side` cm), or `None` when
/// it outlines nothing, or its fitted outline leaves the frame or crosses itself.
pub fn mask_panel(values: &[f32], side: usize) -> Option<Panel> {
    let frame = MaskFrame {
        height: side,
        width: side,
        cm_per_pixel: CM_PER_PIXEL * MASK_SIZE as f64 / side as f64,
    };
    let mask = Mask::from_channels(frame, values)?;
    let panel = vectorize(&mask).ok()?;
    let extent = frame.cm_per_pixel * side as f64;
    let bbox = panel.bounding_box();
    (bbox.width() <= extent && bbox.height() <= extent && !panel.self_intersects()).then_some(panel)
}

/// The panel of a learned edge loop: `edges` holds `E × 4` values (`dx, dy` in cm, then the
/// relative quadratic control `u, v`), `exists` says which edges are kept. The loop is closed
/// by spreading its closing gap over its vertices and centred on its bounding box; `None` for
/// fewer than three edges or no area.
pub fn learned_panel(edges: &[f32], exists: &[bool]) -> Option<Panel> {
    let kept: Vec<[f64; 4]> = edges
        .chunks_exact(4)
        .zip(exists)
        .filter(|(_, e)| **e)
        .map(|(v, _)| [v[0], v[1], v[2], v[3]].map(f64::from))
        .collect();
    if kept.len() < 3 || kept.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let gap = kept
        .iter()
        .fold(Vec2::ZERO, |sum, e| sum + Vec2::new(e[0], e[1]));
    let correction = gap / kept.len() as f64;
    let mut at = Point::ORIGIN;
    let mut vertices = Vec::with_capacity(kept.len());
    for e in &kept {
        vertices.push(at);
        at += Vec2::new(e[0], e[1]) - correction;
    }
    let (min, max) = vertices.iter().fold(
        (
            Point::new(f64::MAX, f64::MAX),
            Point::new(f64::MIN, f64::MIN),
        ),
        |(lo, hi), p| {
            (
                Point::new(lo.x.min(p.x), lo.y.min(p.y)),
                Point::new(hi.x.max(p.x), hi.y.max(p.y)),
            )
        },
    );
    let centre = min.midpoint(max).to_vec2();
    let count = kept.len();
    let panel = Panel {
        vertices: vertices.iter().map(|p| *p - centre).collect(),
        edges: kept
            .iter()
            .enumerate()
            .map(|(k, e)| {
                let curve = if e[3].abs() < STRAIGHT_BELOW {
                    Curve::Straight
                } else {
                    Curve::Quadratic {
                        control: Point::new(e[2], e[3]),
                    }
                };
                Edge::new(k, (k + 1) % count, curve)
            })
            .collect(),
        rotation: [0.0; 3],
        translation: [0.0; 3],
        label: None,
    };
    (panel.area() > 1.0).then_some(panel)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::mask::rasterize_in;

    #[test]
    fn a_learned_square_closes_and_is_centred() {
        // A 40 cm square whose last edge misses the start by 1 cm.
        let edges = [
            40.0, 0.0, 0.5, 0.0, //
            0.0, 40.0, 0.5, 0.0, //
            -40.0, 0.0, 0.5, 0.1, //
            0.0, -39.0, 0.5, 0.0, //
            5.0, 5.0, 0.5, 0.0,
        ];
        let panel = learned_panel(&edges, &[true, true, true, true, false]).unwrap();
        assert_eq!(panel.edges.len(), 4);
        let bbox = panel.bounding_box();
        assert!((bbox.center().x).abs() < 1e-9 && (bbox.center().y).abs() < 1e-9);
        assert!((panel.area() - 1600.0).abs() < 80.0, "{}", panel.area());
        assert!(matches!(panel.edges[2].curve, Curve::Quadratic { .. }));
        assert_eq!(panel.edges[0].curve, Curve::Straight);
        assert!(learned_panel(&edges[..8], &[true, true]).is_none());
    }

    #[test]
    fn a_mask_at_half_resolution_gives_the_panel_back() {
        let square = Panel::polygon(vec![
            Point::new(-30.0, -20.0),
            Point::new(30.0, -20.0),
            Point::new(30.0, 20.0),
            Point::new(-30.0, 20.0),
        ]);
        let side = MASK_SIZE / 2;
        let frame = MaskFrame {
            height: side,
            width: side,
            cm_per_pixel: CM_PER_PIXEL * 2.0,
        };
        let mask = rasterize_in(&square, frame);
        let panel = mask_panel(&mask.to_channels(), side).expect("a panel");
        assert_eq!(panel.edges.len(), 4);
        assert!((panel.area() - 2400.0).abs() < 120.0, "{}", panel.area());
        assert!(mask_panel(&vec![0.0; 2 * side * side], side).is_none());
    }
}
