//! A flat piece of fabric: vertices, a closed loop of edges and its 3D placement.

use kurbo::Point;

use crate::edge::Edge;

/// One panel of a pattern, in cm, in its own 2D frame (y up).
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The 2D corner points; an edge refers to them by index.
    pub vertices: Vec<Point>,
    /// The outline as a closed loop: each edge ends where the next one starts.
    pub edges: Vec<Edge>,
    /// XYZ Euler angles in degrees, R = Rz·Ry·Rx.
    pub rotation: [f64; 3],
    /// Translation in cm; a panel point p sits at R·[p.x, p.y, 0] + translation.
    pub translation: [f64; 3],
    /// An optional semantic label (GarmentCode).
    pub label: Option<String>,
}

impl Panel {
    /// A straight-edged panel whose loop visits `vertices` in order, unplaced in 3D.
    pub fn polygon(vertices: Vec<Point>) -> Panel {
        let n = vertices.len();
        Panel {
            edges: (0..n).map(|i| Edge::straight(i, (i + 1) % n)).collect(),
            vertices,
            rotation: [0.0; 3],
            translation: [0.0; 3],
            label: None,
        }
    }

    /// The start and end point of edge `index`.
    pub fn edge_points(&self, index: usize) -> (Point, Point) {
        let [a, b] = self.edges[index].endpoints;
        (self.vertices[a], self.vertices[b])
    }

    /// The loop's corner points in traversal order (the start of every edge).
    pub fn loop_points(&self) -> Vec<Point> {
        self.edges
            .iter()
            .map(|e| self.vertices[e.start()])
            .collect()
    }

    /// A `width` × `height` rectangle, counter-clockwise from the origin (for the tests).
    #[cfg(test)]
    pub(crate) fn rectangle(width: f64, height: f64) -> Panel {
        Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(width, 0.0),
            Point::new(width, height),
            Point::new(0.0, height),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_closes_its_loop() {
        let p = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ]);
        assert_eq!(p.edges.len(), 3);
        assert_eq!(p.edges[2].endpoints, [2, 0]);
        assert_eq!(
            p.edge_points(1),
            (Point::new(1.0, 0.0), Point::new(0.0, 1.0))
        );
        assert_eq!(p.loop_points(), p.vertices);
    }
}
