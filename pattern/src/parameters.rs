//! A template's parameters and constraints (FACTS §4): how a template may be varied.

use std::collections::BTreeMap;

use kurbo::Vec2;

/// What a parameter changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParameterKind {
    /// Scales the length of edges (neutral value 1).
    Length,
    /// Adds cm to the length of edges (neutral value 0).
    AdditiveLength,
    /// Scales the relative control point of curved edges (neutral value 1).
    Curve,
}

/// A parameter's current value: one number, or two for a curve parameter acting on x and y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParameterValue {
    /// One value.
    Scalar(f64),
    /// Two values (x and y of a curve's control point).
    Pair([f64; 2]),
}

/// Which vertex of a (meta-)edge moves when its length changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// The start moves, the end stays.
    Start,
    /// The end moves, the start stays.
    End,
    /// Both move, the middle stays.
    Both,
}

/// The edges one entry of an influence list refers to.
#[derive(Clone, Debug, PartialEq)]
pub enum EdgeIds {
    /// A single edge id.
    Single(usize),
    /// A chain of consecutive edges treated as one meta-edge.
    Chain(Vec<usize>),
}

/// One entry of an influence's `edge_list`.
#[derive(Clone, Debug, PartialEq)]
pub enum EdgeTarget {
    /// A bare edge id, as curve parameters list them.
    Curve(usize),
    /// A (meta-)edge to lengthen, as length parameters and constraints list them.
    Extend(Extension),
}

/// A (meta-)edge to lengthen and how.
#[derive(Clone, Debug, PartialEq)]
pub struct Extension {
    /// The edge or chain of edges.
    pub ids: EdgeIds,
    /// Which end moves.
    pub direction: Direction,
    /// The line along which the change happens; the edge's own line when absent.
    pub along: Option<Vec2>,
    /// For constraints: the scale factor last applied to hold the constraint.
    pub value: Option<f64>,
}

/// The edges of one panel that a parameter or constraint acts on.
#[derive(Clone, Debug, PartialEq)]
pub struct Influence {
    /// The panel's name.
    pub panel: String,
    /// The edges, in the order they are processed.
    pub edges: Vec<EdgeTarget>,
}

/// A named way to vary a template.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// What the parameter changes.
    pub kind: ParameterKind,
    /// The current value.
    pub value: ParameterValue,
    /// The allowed range of each value (one per value).
    pub ranges: Vec<[f64; 2]>,
    /// Where the parameter acts.
    pub influence: Vec<Influence>,
}

/// A `length_equality` constraint: the listed (meta-)edges get their mean length.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    /// Where the constraint acts.
    pub influence: Vec<Influence>,
}

/// Everything that makes a pattern a template.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Parametrization {
    /// The parameters by name.
    pub parameters: BTreeMap<String, Parameter>,
    /// The order in which parameters are applied.
    pub parameter_order: Vec<String>,
    /// The constraints by name, if the file has a `constraints` section.
    pub constraints: Option<BTreeMap<String, Constraint>>,
    /// The order in which constraints are applied, if the file gives one.
    pub constraint_order: Option<Vec<String>>,
}

impl ParameterKind {
    /// The value that leaves the template unchanged.
    pub fn neutral(self) -> f64 {
        match self {
            ParameterKind::AdditiveLength => 0.0,
            ParameterKind::Length | ParameterKind::Curve => 1.0,
        }
    }
}

impl EdgeIds {
    /// The ids in order.
    pub fn as_slice(&self) -> &[usize] {
        match self {
            EdgeIds::Single(id) => std::slice::from_ref(id),
            EdgeIds::Chain(ids) => ids,
        }
    }
}

impl Parametrization {
    /// The constraint names in application order: `constraint_order`, then any unlisted ones.
    pub fn ordered_constraints(&self) -> Vec<&str> {
        let Some(constraints) = &self.constraints else {
            return Vec::new();
        };
        let mut names: Vec<&str> = self
            .constraint_order
            .iter()
            .flatten()
            .map(String::as_str)
            .filter(|n| constraints.contains_key(*n))
            .collect();
        for name in constraints.keys() {
            if !names.contains(&name.as_str()) {
                names.push(name);
            }
        }
        names
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neutral_values_match_the_spec() {
        assert_eq!(ParameterKind::Length.neutral(), 1.0);
        assert_eq!(ParameterKind::AdditiveLength.neutral(), 0.0);
        assert_eq!(ParameterKind::Curve.neutral(), 1.0);
    }

    #[test]
    fn unlisted_constraints_follow_the_listed_ones() {
        let c = Constraint { influence: vec![] };
        let p = Parametrization {
            constraints: Some(BTreeMap::from([
                ("a".to_string(), c.clone()),
                ("b".to_string(), c),
            ])),
            constraint_order: Some(vec!["b".to_string()]),
            ..Parametrization::default()
        };
        assert_eq!(p.ordered_constraints(), vec!["b", "a"]);
    }

    #[test]
    fn chain_ids_keep_their_order() {
        assert_eq!(EdgeIds::Chain(vec![2, 3]).as_slice(), &[2, 3]);
        assert_eq!(EdgeIds::Single(4).as_slice(), &[4]);
    }
}
