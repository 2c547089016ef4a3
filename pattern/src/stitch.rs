//! A 1-to-1 stitch between two panel edges.

/// One side of a stitch: an edge of a named panel.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StitchSide {
    /// The panel's name.
    pub panel: String,
    /// The edge id within the panel.
    pub edge: usize,
}

/// Two panel edges sewn together.
#[derive(Clone, Debug, PartialEq)]
pub struct Stitch {
    /// The two edges sewn together.
    pub sides: [StitchSide; 2],
    /// GarmentCode's optional third element, e.g. `"right_wrong"`.
    pub kind: Option<String>,
}

impl StitchSide {
    /// The side `edge` of `panel`.
    pub fn new(panel: impl Into<String>, edge: usize) -> StitchSide {
        StitchSide {
            panel: panel.into(),
            edge,
        }
    }
}

impl Stitch {
    /// A plain stitch between two sides.
    pub fn new(a: StitchSide, b: StitchSide) -> Stitch {
        Stitch {
            sides: [a, b],
            kind: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_stitch_keeps_side_order_and_has_no_kind() {
        let s = Stitch::new(StitchSide::new("front", 1), StitchSide::new("back", 3));
        assert_eq!(s.sides[0].panel, "front");
        assert_eq!(s.sides[1].edge, 3);
        assert!(s.kind.is_none());
    }
}
