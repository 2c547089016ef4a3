//! A sewing pattern: named panels, the stitches between them and their order.

use std::collections::BTreeMap;

use serde_json::{Map, Value};

use crate::panel::Panel;
use crate::parameters::Parametrization;
use crate::stitch::{Stitch, StitchSide};

/// Which flavour of the JSON format a pattern was read from; it decides how quadratics are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Dialect {
    /// Korosteleva & Lee 2021: a quadratic's curvature is a bare `[cx, cy]` list.
    #[default]
    Korosteleva,
    /// GarmentCode 2023: curvature is a `{type, params}` object.
    GarmentCode,
}

/// A sewing pattern in cm.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pattern {
    /// The panels by name.
    pub panels: BTreeMap<String, Panel>,
    /// The agreed panel order, if the file gives one.
    pub panel_order: Option<Vec<String>>,
    /// The 1-to-1 stitches between panel edges.
    pub stitches: Vec<Stitch>,
    /// The file's `properties`; `units_in_meter` is 100 once loaded (everything is in cm).
    pub properties: Map<String, Value>,
    /// Parameters and constraints when the pattern is a template (or a sample of one).
    pub parametrization: Option<Parametrization>,
    /// Top-level sections of the file this crate does not interpret, kept for writing back.
    pub extra: Map<String, Value>,
    /// The flavour of the format, kept for writing back.
    pub dialect: Dialect,
}

impl Pattern {
    /// The panel names: `panel_order` first (those that exist), then the others by name.
    pub fn ordered_panel_names(&self) -> Vec<&str> {
        let mut names: Vec<&str> = self
            .panel_order
            .iter()
            .flatten()
            .map(String::as_str)
            .filter(|n| self.panels.contains_key(*n))
            .collect();
        for name in self.panels.keys() {
            if !names.contains(&name.as_str()) {
                names.push(name);
            }
        }
        names
    }

    /// The panel called `name`.
    pub fn panel(&self, name: &str) -> Option<&Panel> {
        self.panels.get(name)
    }

    /// The stitch that sews `side`, with the index of the stitch, if any.
    pub fn stitch_of(&self, side: &StitchSide) -> Option<(usize, &Stitch)> {
        self.stitches
            .iter()
            .enumerate()
            .find(|(_, s)| s.sides.contains(side))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Point;

    fn triangle() -> Panel {
        Panel::polygon(vec![
            Point::ZERO,
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ])
    }

    #[test]
    fn panel_order_comes_first_then_the_rest_by_name() {
        let mut p = Pattern::default();
        for n in ["a", "b", "c"] {
            p.panels.insert(n.into(), triangle());
        }
        p.panel_order = Some(vec!["c".into(), "missing".into()]);
        assert_eq!(p.ordered_panel_names(), vec!["c", "a", "b"]);
    }

    #[test]
    fn stitch_of_finds_either_side() {
        let mut p = Pattern::default();
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 0),
            StitchSide::new("b", 2),
        ));
        assert_eq!(p.stitch_of(&StitchSide::new("b", 2)).unwrap().0, 0);
        assert!(p.stitch_of(&StitchSide::new("b", 1)).is_none());
    }
}
