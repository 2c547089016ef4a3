//! A directed edge of a panel's outline.

use crate::curve::Curve;

/// One directed edge of a panel's closed loop, between two vertex ids.
#[derive(Clone, Debug, PartialEq)]
pub struct Edge {
    /// Ids of the start and end vertex in the panel's `vertices`.
    pub endpoints: [usize; 2],
    /// How the edge bends between its endpoints.
    pub curve: Curve,
    /// An optional semantic label (GarmentCode).
    pub label: Option<String>,
}

impl Edge {
    /// A straight edge between two vertex ids.
    pub fn straight(start: usize, end: usize) -> Edge {
        Edge::new(start, end, Curve::Straight)
    }

    /// An unlabelled edge between two vertex ids with the given curve.
    pub fn new(start: usize, end: usize, curve: Curve) -> Edge {
        Edge {
            endpoints: [start, end],
            curve,
            label: None,
        }
    }

    /// The id of the start vertex.
    pub fn start(&self) -> usize {
        self.endpoints[0]
    }

    /// The id of the end vertex.
    pub fn end(&self) -> usize {
        self.endpoints[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_edge_has_its_endpoints_and_no_label() {
        let edge = Edge::straight(3, 4);
        assert_eq!((edge.start(), edge.end()), (3, 4));
        assert_eq!(edge.curve, Curve::Straight);
        assert!(edge.label.is_none());
    }
}
