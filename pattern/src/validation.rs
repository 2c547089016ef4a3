//! Pattern checks whose messages name the panel and edge at fault.

use std::collections::BTreeMap;

use crate::pattern::Pattern;
use crate::stitch::StitchSide;

/// Stitched edges whose lengths differ by more than this (cm) draw a warning.
pub const STITCH_LENGTH_TOLERANCE: f64 = 1.0;

/// How serious a problem is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// The pattern can still be sewn, but something looks wrong.
    Warning,
    /// The pattern is invalid.
    Error,
}

/// One problem found in a pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// How serious it is.
    pub severity: Severity,
    /// What is wrong and where.
    pub message: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let tag = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        write!(f, "{tag}: {}", self.message)
    }
}

/// Whether any problem is an error.
pub fn has_errors(problems: &[Problem]) -> bool {
    problems.iter().any(|p| p.severity == Severity::Error)
}

/// Every problem of the pattern: open loops, missing or reused stitched edges, and stitched
/// edges whose lengths differ by more than [`STITCH_LENGTH_TOLERANCE`].
pub fn validate(pattern: &Pattern) -> Vec<Problem> {
    let mut problems = Vec::new();
    let error = |message: String| Problem {
        severity: Severity::Error,
        message,
    };
    for (name, panel) in &pattern.panels {
        let n = panel.edges.len();
        if n < 3 {
            problems.push(error(format!(
                "panel {name:?} has {n} edges, a loop needs at least 3"
            )));
        }
        for (i, edge) in panel.edges.iter().enumerate() {
            if let Some(&v) = edge.endpoints.iter().find(|&&v| v >= panel.vertices.len()) {
                problems.push(error(format!(
                    "panel {name:?} edge {i}: vertex {v} does not exist"
                )));
            }
            let next = &panel.edges[(i + 1) % n];
            if edge.end() != next.start() {
                problems.push(error(format!(
                    "panel {name:?}: loop is open between edge {i} (ends at vertex {}) and edge {} (starts at vertex {})",
                    edge.end(),
                    (i + 1) % n,
                    next.start()
                )));
            }
        }
    }
    let mut uses: BTreeMap<&StitchSide, Vec<usize>> = BTreeMap::new();
    for (s, stitch) in pattern.stitches.iter().enumerate() {
        if stitch.sides[0] == stitch.sides[1] {
            let side = &stitch.sides[0];
            problems.push(error(format!(
                "stitch {s}: sews edge {} of panel {:?} to itself",
                side.edge, side.panel
            )));
        }
        let mut lengths = Vec::new();
        for side in &stitch.sides {
            match pattern.panels.get(&side.panel) {
                None => problems.push(error(format!(
                    "stitch {s}: panel {:?} does not exist",
                    side.panel
                ))),
                Some(panel) if side.edge >= panel.edges.len() => problems.push(error(format!(
                    "stitch {s}: panel {:?} has no edge {} (it has {})",
                    side.panel,
                    side.edge,
                    panel.edges.len()
                ))),
                Some(panel) => {
                    uses.entry(side).or_default().push(s);
                    if panel.edges[side.edge]
                        .endpoints
                        .iter()
                        .all(|&v| v < panel.vertices.len())
                    {
                        lengths.push(panel.edge_length(side.edge));
                    }
                }
            }
        }
        if let [a, b] = lengths[..]
            && (a - b).abs() > STITCH_LENGTH_TOLERANCE
        {
            let [x, y] = &stitch.sides;
            problems.push(Problem {
                severity: Severity::Warning,
                message: format!(
                    "stitch {s}: panel {:?} edge {} is {a:.2} cm but panel {:?} edge {} is {b:.2} cm",
                    x.panel, x.edge, y.panel, y.edge
                ),
            });
        }
    }
    for (side, stitches) in uses {
        if stitches.len() > 1 {
            problems.push(error(format!(
                "panel {:?} edge {} is in stitches {stitches:?}; stitches are 1-to-1",
                side.panel, side.edge
            )));
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stitch::Stitch;
    use crate::templates::{TEMPLATES, template};

    #[test]
    fn bundled_templates_have_no_errors() {
        for (name, _) in TEMPLATES {
            let problems = validate(&template(name).unwrap());
            assert!(!has_errors(&problems), "{name}: {problems:?}");
        }
    }

    #[test]
    fn an_open_loop_is_reported_with_its_panel_and_edges() {
        let mut t = template("skirt_2_panels").unwrap();
        t.panels.get_mut("front").unwrap().edges[1].endpoints[1] = 0;
        let problems = validate(&t);
        assert!(problems.iter().any(|p| p.severity == Severity::Error
            && p.message.contains("\"front\"")
            && p.message.contains("edge 1")));
    }

    #[test]
    fn missing_and_reused_edges_are_errors() {
        let mut t = template("skirt_2_panels").unwrap();
        let first = t.stitches[0].sides[0].clone();
        t.stitches
            .push(Stitch::new(first.clone(), StitchSide::new("nowhere", 0)));
        t.stitches.push(Stitch::new(
            StitchSide::new("front", 99),
            StitchSide::new("back", 0),
        ));
        let messages: Vec<String> = validate(&t).into_iter().map(|p| p.to_string()).collect();
        assert!(
            messages
                .iter()
                .any(|m| m.contains("\"nowhere\" does not exist"))
        );
        assert!(messages.iter().any(|m| m.contains("no edge 99")));
        assert!(
            messages
                .iter()
                .any(|m| m.contains(&format!("edge {} is in stitches", first.edge)))
        );
    }

    #[test]
    fn unequal_stitched_edges_are_a_warning() {
        let mut t = template("skirt_2_panels").unwrap();
        t.stitches[0] = Stitch::new(StitchSide::new("front", 0), StitchSide::new("back", 1));
        let problems = validate(&t);
        let warning = problems
            .iter()
            .find(|p| p.severity == Severity::Warning)
            .expect("a length warning");
        assert!(warning.message.contains("cm"));
    }
}
