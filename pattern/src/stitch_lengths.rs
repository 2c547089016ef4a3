//! How much the two edges of each stitch differ in length. A stitch sews two edges of equal
//! length; a difference is fabric that gathers on one side or runs short on the other. A stitch
//! whose longer edge is more than half as long again as the shorter one is a gathered seam by
//! design (the templates gather skirts and trousers into their waistbands so, 61% longer and
//! more, while every seam meant to be flat matches to 3%); the others are meant to match.

use crate::pattern::Pattern;
use crate::stitch::StitchSide;

/// A stitch is gathered by design when its edges differ by more than this share of the shorter.
pub const GATHER_SHARE: f64 = 0.5;

/// A stitch whose two edges differ in length by more than a limit.
#[derive(Clone, Debug, PartialEq)]
pub struct StitchMismatch {
    /// The stitch's index in the pattern.
    pub stitch: usize,
    /// Its two sides.
    pub sides: [StitchSide; 2],
    /// The two edges' lengths along their curves, in cm.
    pub lengths_cm: [f64; 2],
}

impl StitchMismatch {
    /// How much longer one edge is than the other, in cm.
    pub fn difference_cm(&self) -> f64 {
        (self.lengths_cm[0] - self.lengths_cm[1]).abs()
    }

    /// Whether the seam gathers one edge into the other by design (see [`GATHER_SHARE`]).
    pub fn is_gathered(&self) -> bool {
        let shorter = self.lengths_cm[0].min(self.lengths_cm[1]);
        self.difference_cm() > GATHER_SHARE * shorter
    }
}

/// The stitches of `pattern` whose edges differ by more than `limit_cm`, in stitch order;
/// a stitch naming a missing panel or edge is left out (validation reports it).
pub fn stitch_mismatches(pattern: &Pattern, limit_cm: f64) -> Vec<StitchMismatch> {
    let length = |side: &StitchSide| {
        let panel = pattern.panels.get(&side.panel)?;
        (side.edge < panel.edges.len()).then(|| panel.edge_length(side.edge))
    };
    pattern
        .stitches
        .iter()
        .enumerate()
        .filter_map(|(stitch, s)| {
            let lengths_cm = [length(&s.sides[0])?, length(&s.sides[1])?];
            let found = StitchMismatch {
                stitch,
                sides: s.sides.clone(),
                lengths_cm,
            };
            (found.difference_cm() > limit_cm).then_some(found)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::panel::Panel;
    use crate::stitch::Stitch;
    use crate::templates::template;
    use kurbo::Point;

    /// A `width` × 10 cm rectangle whose edge 0 (along the bottom) is `width` long.
    fn rectangle(width: f64) -> Panel {
        Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(width, 0.0),
            Point::new(width, 10.0),
            Point::new(0.0, 10.0),
        ])
    }

    #[test]
    fn a_ten_and_a_twelve_centimetre_edge_differ_by_two() {
        let mut p = Pattern::default();
        p.panels.insert("a".into(), rectangle(10.0));
        p.panels.insert("b".into(), rectangle(12.0));
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 0),
            StitchSide::new("b", 0),
        ));
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 1),
            StitchSide::new("b", 1),
        ));
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 2),
            StitchSide::new("gone", 0),
        ));
        let found = stitch_mismatches(&p, 1.0);
        assert_eq!(
            found.len(),
            1,
            "the 10 cm sides match; a missing panel is left out"
        );
        assert_eq!(found[0].stitch, 0);
        assert_eq!(found[0].lengths_cm, [10.0, 12.0]);
        assert!((found[0].difference_cm() - 2.0).abs() < 1e-12);
        assert!(stitch_mismatches(&p, 2.5).is_empty());
        assert!(
            !found[0].is_gathered(),
            "12 cm is not half as long again as 10 cm"
        );
    }

    #[test]
    fn a_skirt_gathered_into_its_waistband_is_gathered_by_design() {
        let mut p = Pattern::default();
        p.panels.insert("skirt".into(), rectangle(53.4));
        p.panels.insert("waistband".into(), rectangle(30.0));
        p.stitches.push(Stitch::new(
            StitchSide::new("skirt", 0),
            StitchSide::new("waistband", 0),
        ));
        let found = stitch_mismatches(&p, 0.0);
        assert!(found[0].is_gathered(), "{found:?}");
    }

    #[test]
    fn a_stretched_template_edge_is_reported() {
        let mut tee = template("tee").unwrap();
        assert!(
            stitch_mismatches(&tee, 0.01).is_empty(),
            "the template's seams match"
        );
        let side = tee.stitches[0].sides[0].clone();
        let panel = tee.panels.get_mut(&side.panel).unwrap();
        let (start, end) = (panel.edges[side.edge].start(), panel.edges[side.edge].end());
        panel.vertices[end] =
            panel.vertices[end] + (panel.vertices[end] - panel.vertices[start]) * 0.5;
        let found = stitch_mismatches(&tee, 1.0);
        assert!(found.iter().any(|m| m.stitch == 0), "{found:?}");
    }
}
