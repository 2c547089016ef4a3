//! Template sampling (FACTS §4): draw every parameter uniformly in its range, apply them in
//! `parameter_order`, hold the `length_equality` constraints, and redraw while a panel crosses
//! itself. Deterministic for a given seed (ChaCha8, no OS entropy).

use std::collections::BTreeMap;

use kurbo::{Point, Vec2};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use crate::curve::Curve;
use crate::normalize::normalize_edge_loops;
use crate::parameters::{
    Direction, EdgeTarget, Extension, ParameterKind, ParameterValue, Parametrization,
};
use crate::pattern::Pattern;

/// How many draws a sample may take before giving up on a template that keeps crossing itself.
pub const MAX_DRAWS: usize = 100;

/// Values closer to zero than this are pushed out to it, so every change stays invertible.
const SMALLEST_VALUE: f64 = 1e-2;

/// Why a template could not be sampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// The pattern has no `parameters` section.
    #[error("the pattern is not a template: it has no parameters")]
    NotATemplate,
    /// A parameter or constraint names a panel the pattern lacks.
    #[error("{owner}: panel {panel:?} does not exist")]
    UnknownPanel {
        /// The parameter or constraint.
        owner: String,
        /// The missing panel.
        panel: String,
    },
    /// A parameter or constraint names an edge the panel lacks.
    #[error("{owner}: panel {panel:?} has no edge {edge}")]
    UnknownEdge {
        /// The parameter or constraint.
        owner: String,
        /// The panel.
        panel: String,
        /// The missing edge id.
        edge: usize,
    },
    /// A curve parameter acts on an edge without a Bezier control point.
    #[error("{owner}: edge {edge} of panel {panel:?} has no control point to scale")]
    NotCurved {
        /// The parameter.
        owner: String,
        /// The panel.
        panel: String,
        /// The edge id.
        edge: usize,
    },
    /// A (meta-)edge to lengthen has zero length and no `along` direction.
    #[error("{owner}: a meta-edge of panel {panel:?} has no direction")]
    NoDirection {
        /// The parameter or constraint.
        owner: String,
        /// The panel.
        panel: String,
    },
    /// A parameter in `parameter_order` is not defined.
    #[error("parameter {0:?} is listed in parameter_order but not defined")]
    UnknownParameter(String),
    /// Every draw produced a self-intersecting panel.
    #[error("every one of {0} draws made a panel cross itself")]
    SelfIntersecting(usize),
}

/// A random sample of `template` for `seed`, with loops normalized (see [`normalize_edge_loops`]).
///
/// The sample keeps the parametrization with the drawn values, so it records how it was made.
pub fn sample(template: &Pattern, seed: u64) -> Result<Pattern, SampleError> {
    let mut base = template.clone();
    normalize_edge_loops(&mut base);
    let params = base
        .parametrization
        .as_ref()
        .ok_or(SampleError::NotATemplate)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..MAX_DRAWS {
        let values = draw_values(params, &mut rng);
        let mut candidate = base.clone();
        apply_parameters(&mut candidate, &values)?;
        if !candidate.panels.values().any(|p| p.self_intersects()) {
            return Ok(candidate);
        }
    }
    Err(SampleError::SelfIntersecting(MAX_DRAWS))
}

/// One uniform draw of every parameter of a parametrization.
pub fn draw_values(
    params: &Parametrization,
    rng: &mut impl RngCore,
) -> BTreeMap<String, ParameterValue> {
    params
        .parameters
        .iter()
        .map(|(name, p)| {
            let mut draw = |i: usize| {
                let [lo, hi] = p.ranges.get(i).copied().unwrap_or([p.kind.neutral(); 2]);
                let v = lo + (hi - lo) * unit_interval(rng);
                if v.abs() < SMALLEST_VALUE {
                    SMALLEST_VALUE.copysign(v)
                } else {
                    v
                }
            };
            let value = match p.value {
                ParameterValue::Scalar(_) => ParameterValue::Scalar(draw(0)),
                ParameterValue::Pair(_) => ParameterValue::Pair([draw(0), draw(1)]),
            };
            (name.clone(), value)
        })
        .collect()
}

/// A uniform number in [0, 1) from 53 random bits.
fn unit_interval(rng: &mut impl RngCore) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// Applies parameter values to a pattern in its template state, then holds the constraints.
///
/// Parameters missing from `values` keep their current value. The pattern records the values.
pub fn apply_parameters(
    pattern: &mut Pattern,
    values: &BTreeMap<String, ParameterValue>,
) -> Result<(), SampleError> {
    let mut params = pattern
        .parametrization
        .take()
        .ok_or(SampleError::NotATemplate)?;
    let result = apply_with(pattern, &mut params, values);
    pattern.parametrization = Some(params);
    result
}

fn apply_with(
    pattern: &mut Pattern,
    params: &mut Parametrization,
    values: &BTreeMap<String, ParameterValue>,
) -> Result<(), SampleError> {
    for name in params.parameter_order.clone() {
        let param = params
            .parameters
            .get_mut(&name)
            .ok_or_else(|| SampleError::UnknownParameter(name.clone()))?;
        if let Some(v) = values.get(&name) {
            param.value = *v;
        }
        for influence in &param.influence {
            for target in &influence.edges {
                let mut editor = Editor::new(pattern, &name, &influence.panel)?;
                match (param.kind, target, param.value) {
                    (ParameterKind::Curve, EdgeTarget::Curve(id), value) => {
                        editor.curve(*id, value)?
                    }
                    (ParameterKind::Curve, EdgeTarget::Extend(ext), value) => {
                        for &id in ext.ids.as_slice() {
                            editor.curve(id, value)?;
                        }
                    }
                    (kind, EdgeTarget::Extend(ext), ParameterValue::Scalar(v)) => {
                        editor.extend(ext, v, kind == ParameterKind::Length)?
                    }
                    (kind, EdgeTarget::Extend(ext), ParameterValue::Pair([v, _])) => {
                        editor.extend(ext, v, kind == ParameterKind::Length)?
                    }
                    (_, EdgeTarget::Curve(_), _) => {}
                }
            }
        }
    }
    for name in params
        .ordered_constraints()
        .into_iter()
        .map(str::to_string)
        .collect::<Vec<_>>()
    {
        let constraint = params
            .constraints
            .as_mut()
            .and_then(|c| c.get_mut(&name))
            .expect("ordered_constraints lists existing constraints");
        let mut lengths = Vec::new();
        for influence in &constraint.influence {
            let editor = Editor::new(pattern, &name, &influence.panel)?;
            for target in &influence.edges {
                if let EdgeTarget::Extend(ext) = target {
                    lengths.push(editor.meta_edge(ext)?.length);
                }
            }
        }
        if lengths.is_empty() {
            continue;
        }
        let mean = lengths.iter().sum::<f64>() / lengths.len() as f64;
        let mut lengths = lengths.into_iter();
        for influence in &mut constraint.influence {
            let mut editor = Editor::new(pattern, &name, &influence.panel)?;
            for target in &mut influence.edges {
                if let EdgeTarget::Extend(ext) = target {
                    let length = lengths.next().expect("one length per extension");
                    let scale = mean / length;
                    ext.value = Some(scale);
                    editor.extend(ext, scale, true)?;
                }
            }
        }
    }
    Ok(())
}

/// The vertices of a (meta-)edge and the line it is lengthened along.
struct MetaEdge {
    vertex_ids: Vec<usize>,
    line: Vec2,
    length: f64,
}

/// Edits one panel on behalf of a named parameter or constraint.
struct Editor<'a> {
    panel: &'a mut crate::panel::Panel,
    owner: &'a str,
    panel_name: &'a str,
}

impl<'a> Editor<'a> {
    fn new(
        pattern: &'a mut Pattern,
        owner: &'a str,
        panel_name: &'a str,
    ) -> Result<Editor<'a>, SampleError> {
        let panel =
            pattern
                .panels
                .get_mut(panel_name)
                .ok_or_else(|| SampleError::UnknownPanel {
                    owner: owner.to_string(),
                    panel: panel_name.to_string(),
                })?;
        Ok(Editor {
            panel,
            owner,
            panel_name,
        })
    }

    fn check_edge(&self, edge: usize) -> Result<(), SampleError> {
        if edge < self.panel.edges.len() {
            Ok(())
        } else {
            Err(SampleError::UnknownEdge {
                owner: self.owner.to_string(),
                panel: self.panel_name.to_string(),
                edge,
            })
        }
    }

    fn meta_edge(&self, ext: &Extension) -> Result<MetaEdge, SampleError> {
        let ids = ext.ids.as_slice();
        for &id in ids {
            self.check_edge(id)?;
        }
        let Some(&first) = ids.first() else {
            return Err(self.no_direction());
        };
        let mut vertex_ids = vec![self.panel.edges[first].start()];
        vertex_ids.extend(ids.iter().map(|&id| self.panel.edges[id].end()));
        let first_point = self.panel.vertices[vertex_ids[0]];
        let last_point = self.panel.vertices[*vertex_ids.last().expect("not empty")];
        let line = ext.along.unwrap_or(last_point - first_point);
        let norm = line.hypot();
        if norm < 1e-12 {
            return Err(self.no_direction());
        }
        let line = line / norm;
        Ok(MetaEdge {
            length: line.dot(last_point - first_point),
            vertex_ids,
            line,
        })
    }

    fn no_direction(&self) -> SampleError {
        SampleError::NoDirection {
            owner: self.owner.to_string(),
            panel: self.panel_name.to_string(),
        }
    }

    /// Scales (or, when not `multiplicative`, adds to) a (meta-)edge's extent along its line.
    fn extend(
        &mut self,
        ext: &Extension,
        value: f64,
        multiplicative: bool,
    ) -> Result<(), SampleError> {
        let meta = self.meta_edge(ext)?;
        let points: Vec<Point> = meta
            .vertex_ids
            .iter()
            .map(|&i| self.panel.vertices[i])
            .collect();
        let (first, last) = (points[0], points[points.len() - 1]);
        let fixed = match ext.direction {
            Direction::End => first,
            Direction::Start => last,
            Direction::Both => first.midpoint(last),
        };
        let moved: Vec<Point> = points
            .iter()
            .map(|&p| {
                let projection = meta.line * (p - fixed).dot(meta.line);
                if multiplicative {
                    p - projection * (1.0 - value)
                } else {
                    let norm = projection.hypot();
                    if norm < 1e-8 {
                        p
                    } else {
                        p + projection / norm * value
                    }
                }
            })
            .collect();
        for (&id, p) in meta.vertex_ids.iter().zip(moved) {
            self.panel.vertices[id] = p;
        }
        Ok(())
    }

    /// Scales the control point(s) of a Bezier edge: y only for one value, x and y for two.
    fn curve(&mut self, edge: usize, value: ParameterValue) -> Result<(), SampleError> {
        self.check_edge(edge)?;
        let scale = |p: Point| match value {
            ParameterValue::Scalar(v) => Point::new(p.x, p.y * v),
            ParameterValue::Pair([vx, vy]) => Point::new(p.x * vx, p.y * vy),
        };
        let curve = &mut self.panel.edges[edge].curve;
        *curve = match *curve {
            Curve::Quadratic { control } => Curve::Quadratic {
                control: scale(control),
            },
            Curve::Cubic { control1, control2 } => Curve::Cubic {
                control1: scale(control1),
                control2: scale(control2),
            },
            Curve::Straight | Curve::Arc { .. } => {
                return Err(SampleError::NotCurved {
                    owner: self.owner.to_string(),
                    panel: self.panel_name.to_string(),
                    edge,
                });
            }
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{GARMENT_TYPES, template};

    #[test]
    fn same_seed_gives_the_same_sample_and_another_seed_another() {
        let t = template("skirt_2_panels").unwrap();
        let a = sample(&t, 7).unwrap();
        assert_eq!(a, sample(&t, 7).unwrap());
        assert_ne!(a, sample(&t, 8).unwrap());
    }

    #[test]
    fn every_garment_type_samples_without_self_intersection() {
        for name in GARMENT_TYPES {
            let t = template(name).unwrap();
            for seed in 0..3 {
                let s = sample(&t, seed).unwrap_or_else(|e| panic!("{name}: {e}"));
                assert!(s.panels.values().all(|p| !p.self_intersects()), "{name}");
                assert_eq!(s.panels.len(), t.panels.len());
            }
        }
    }

    #[test]
    fn drawn_values_lie_in_their_ranges_and_are_recorded() {
        let t = template("jacket").unwrap();
        let s = sample(&t, 3).unwrap();
        let params = s.parametrization.unwrap();
        for (name, p) in &params.parameters {
            let values = match p.value {
                ParameterValue::Scalar(v) => vec![v],
                ParameterValue::Pair(v) => v.to_vec(),
            };
            for (v, [lo, hi]) in values.iter().zip(&p.ranges) {
                assert!(*lo - 1e-2 <= *v && *v <= *hi + 1e-2, "{name}: {v}");
            }
        }
    }

    #[test]
    fn length_parameter_scales_an_edge_keeping_its_start() {
        let mut t = template("skirt_2_panels").unwrap();
        crate::normalize::normalize_edge_loops(&mut t);
        let before = t.panels["front"].clone();
        let mut values = BTreeMap::new();
        values.insert("wideness".to_string(), ParameterValue::Scalar(1.5));
        // "wideness" scales edge 0 of front about its middle.
        let params = t.parametrization.as_mut().unwrap();
        params.parameter_order = vec!["wideness".to_string()];
        apply_parameters(&mut t, &values).unwrap();
        let after = &t.panels["front"];
        let wide = params_edge(&t, "wideness");
        let (a0, b0) = before.edge_points(wide);
        let (a1, b1) = after.edge_points(wide);
        assert!(((b1 - a1).hypot() - 1.5 * (b0 - a0).hypot()).abs() < 1e-9);
        assert!((a0.midpoint(b0) - a1.midpoint(b1)).hypot() < 1e-9);
    }

    fn params_edge(p: &Pattern, param: &str) -> usize {
        match &p.parametrization.as_ref().unwrap().parameters[param].influence[0].edges[0] {
            EdgeTarget::Extend(ext) => ext.ids.as_slice()[0],
            EdgeTarget::Curve(id) => *id,
        }
    }

    #[test]
    fn constraints_make_their_edges_equally_long() {
        let t = template("skirt_4_panels").unwrap();
        let s = sample(&t, 11).unwrap();
        let params = s.parametrization.as_ref().unwrap();
        for (name, c) in params.constraints.as_ref().unwrap() {
            let mut lengths = Vec::new();
            for inf in &c.influence {
                let panel = &s.panels[&inf.panel];
                for target in &inf.edges {
                    if let EdgeTarget::Extend(ext) = target {
                        let ids = ext.ids.as_slice();
                        let a = panel.vertices[panel.edges[ids[0]].start()];
                        let b = panel.vertices[panel.edges[*ids.last().unwrap()].end()];
                        let line = ext
                            .along
                            .map(|v| v.normalize())
                            .unwrap_or((b - a).normalize());
                        lengths.push(line.dot(b - a));
                    }
                }
            }
            let spread = lengths.iter().cloned().fold(f64::MIN, f64::max)
                - lengths.iter().cloned().fold(f64::MAX, f64::min);
            assert!(spread < 1e-6, "{name}: {lengths:?}");
        }
    }

    #[test]
    fn a_pattern_without_parameters_is_not_a_template() {
        let mut t = template("tee").unwrap();
        t.parametrization = None;
        assert_eq!(sample(&t, 0), Err(SampleError::NotATemplate));
    }
}
