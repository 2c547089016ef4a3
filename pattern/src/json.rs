//! Reading and writing the Korosteleva JSON pattern format and GarmentCode's extension of it.
//!
//! Reading rescales everything to cm (`units_in_meter`), turns `absolute` curvature into the
//! relative convention, and keeps template parameters and constraints. Writing produces cm
//! (`units_in_meter: 100`) and relative curvature; reading what was written gives the same
//! [`Pattern`] back.

use std::collections::BTreeMap;

use kurbo::Point;
use serde_json::{Map, Value, json};

use crate::curve::{Curve, absolute_to_relative};
use crate::edge::Edge;
use crate::panel::Panel;
use crate::parameters::{
    Constraint, Direction, EdgeIds, EdgeTarget, Extension, Influence, Parameter, ParameterKind,
    ParameterValue, Parametrization,
};
use crate::pattern::{Dialect, Pattern};
use crate::stitch::{Stitch, StitchSide};

/// A pattern file that does not follow the format, with the JSON path of the problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {message}")]
pub struct FormatError {
    /// Where in the file, e.g. `pattern.panels.front.edges[2]`.
    pub path: String,
    /// What is wrong there.
    pub message: String,
}

/// The sections of a pattern file that the reader interprets (the rest is kept verbatim).
const KNOWN_SECTIONS: [&str; 6] = [
    "pattern",
    "properties",
    "parameters",
    "parameter_order",
    "constraints",
    "constraint_order",
];

impl Pattern {
    /// Reads a pattern from JSON text.
    pub fn from_json(text: &str) -> Result<Pattern, FormatError> {
        let value: Value = serde_json::from_str(text).map_err(|e| FormatError {
            path: String::new(),
            message: e.to_string(),
        })?;
        Pattern::from_json_value(&value)
    }

    /// Reads a pattern from a parsed JSON value.
    pub fn from_json_value(value: &Value) -> Result<Pattern, FormatError> {
        Reader::default().pattern(value)
    }

    /// Writes the pattern as pretty-printed JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_json_value()).expect("JSON values always serialize")
    }

    /// Writes the pattern as a JSON value.
    pub fn to_json_value(&self) -> Value {
        write_pattern(self)
    }
}

fn error(path: &str, message: impl Into<String>) -> FormatError {
    FormatError {
        path: path.to_string(),
        message: message.into(),
    }
}

#[derive(Default)]
struct Reader {
    scale: f64,
    absolute_curvature: bool,
    tagged_quadratic: bool,
}

fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>, FormatError> {
    v.as_object()
        .ok_or_else(|| error(path, "expected an object"))
}

fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, FormatError> {
    v.as_array().ok_or_else(|| error(path, "expected a list"))
}

fn number(v: &Value, path: &str) -> Result<f64, FormatError> {
    v.as_f64().ok_or_else(|| error(path, "expected a number"))
}

fn index(v: &Value, path: &str) -> Result<usize, FormatError> {
    v.as_u64()
        .map(|i| i as usize)
        .ok_or_else(|| error(path, "expected a non-negative integer"))
}

fn string(v: &Value, path: &str) -> Result<String, FormatError> {
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| error(path, "expected a string"))
}

fn flag(v: &Value, path: &str) -> Result<bool, FormatError> {
    match v {
        Value::Bool(b) => Ok(*b),
        Value::Number(n) => Ok(n.as_f64() != Some(0.0)),
        _ => Err(error(path, "expected a boolean or 0/1")),
    }
}

fn numbers<const N: usize>(v: &Value, path: &str) -> Result<[f64; N], FormatError> {
    let list = array(v, path)?;
    if list.len() != N {
        return Err(error(path, format!("expected {N} numbers")));
    }
    let mut out = [0.0; N];
    for (i, item) in list.iter().enumerate() {
        out[i] = number(item, &format!("{path}[{i}]"))?;
    }
    Ok(out)
}

fn point(v: &Value, path: &str) -> Result<Point, FormatError> {
    let [x, y] = numbers::<2>(v, path)?;
    Ok(Point::new(x, y))
}

fn label(map: &Map<String, Value>, path: &str) -> Result<Option<String>, FormatError> {
    map.get("label")
        .map(|l| string(l, &format!("{path}.label")))
        .transpose()
}

impl Reader {
    fn pattern(&mut self, value: &Value) -> Result<Pattern, FormatError> {
        let top = object(value, "")?;
        let mut properties = match top.get("properties") {
            Some(p) => object(p, "properties")?.clone(),
            None => Map::new(),
        };
        let units = match properties.get("units_in_meter") {
            Some(u) => number(u, "properties.units_in_meter")?,
            None => 100.0,
        };
        if units <= 0.0 {
            return Err(error("properties.units_in_meter", "must be positive"));
        }
        self.scale = 100.0 / units;
        if properties.contains_key("units_in_meter") {
            properties.insert("units_in_meter".into(), json!(100));
        }
        self.absolute_curvature =
            properties.get("curvature_coords").and_then(Value::as_str) == Some("absolute");
        if self.absolute_curvature {
            properties.insert("curvature_coords".into(), json!("relative"));
        }

        let body = object(
            top.get("pattern")
                .ok_or_else(|| error("pattern", "missing"))?,
            "pattern",
        )?;
        let mut panels = BTreeMap::new();
        if let Some(p) = body.get("panels") {
            for (name, panel) in object(p, "pattern.panels")? {
                let path = format!("pattern.panels.{name}");
                panels.insert(name.clone(), self.panel(panel, &path)?);
            }
        }
        let stitches = match body.get("stitches") {
            Some(s) => array(s, "pattern.stitches")?
                .iter()
                .enumerate()
                .map(|(i, s)| stitch(s, &format!("pattern.stitches[{i}]")))
                .collect::<Result<_, _>>()?,
            None => Vec::new(),
        };
        let panel_order = body
            .get("panel_order")
            .map(|o| names(o, "pattern.panel_order"))
            .transpose()?;
        let parametrization = self.parametrization(top)?;
        let extra = top
            .iter()
            .filter(|(k, _)| !KNOWN_SECTIONS.contains(&k.as_str()))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        Ok(Pattern {
            panels,
            panel_order,
            stitches,
            properties,
            parametrization,
            extra,
            dialect: if self.tagged_quadratic {
                Dialect::GarmentCode
            } else {
                Dialect::Korosteleva
            },
        })
    }

    fn panel(&mut self, value: &Value, path: &str) -> Result<Panel, FormatError> {
        let map = object(value, path)?;
        let vertices = array(
            map.get("vertices")
                .ok_or_else(|| error(path, "missing vertices"))?,
            &format!("{path}.vertices"),
        )?
        .iter()
        .enumerate()
        .map(|(i, v)| {
            point(v, &format!("{path}.vertices[{i}]"))
                .map(|p| (p.to_vec2() * self.scale).to_point())
        })
        .collect::<Result<Vec<_>, _>>()?;
        let edges = array(
            map.get("edges")
                .ok_or_else(|| error(path, "missing edges"))?,
            &format!("{path}.edges"),
        )?
        .iter()
        .enumerate()
        .map(|(i, e)| self.edge(e, &vertices, &format!("{path}.edges[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
        let triple = |key: &str, scale: f64| -> Result<[f64; 3], FormatError> {
            match map.get(key) {
                Some(v) => Ok(numbers::<3>(v, &format!("{path}.{key}"))?.map(|c| c * scale)),
                None => Ok([0.0; 3]),
            }
        };
        Ok(Panel {
            rotation: triple("rotation", 1.0)?,
            translation: triple("translation", self.scale)?,
            label: label(map, path)?,
            vertices,
            edges,
        })
    }

    fn edge(&mut self, value: &Value, vertices: &[Point], path: &str) -> Result<Edge, FormatError> {
        let map = object(value, path)?;
        let ends = array(
            map.get("endpoints")
                .ok_or_else(|| error(path, "missing endpoints"))?,
            &format!("{path}.endpoints"),
        )?;
        if ends.len() != 2 {
            return Err(error(&format!("{path}.endpoints"), "expected 2 vertex ids"));
        }
        let endpoints = [
            index(&ends[0], &format!("{path}.endpoints[0]"))?,
            index(&ends[1], &format!("{path}.endpoints[1]"))?,
        ];
        if let Some(bad) = endpoints.iter().find(|&&v| v >= vertices.len()) {
            return Err(error(
                &format!("{path}.endpoints"),
                format!("vertex {bad} does not exist"),
            ));
        }
        let ends_at = (vertices[endpoints[0]], vertices[endpoints[1]]);
        let curve = match map.get("curvature") {
            None => Curve::Straight,
            Some(c) => self.curvature(c, ends_at, &format!("{path}.curvature"))?,
        };
        Ok(Edge {
            endpoints,
            curve,
            label: label(map, path)?,
        })
    }

    fn control(&self, v: &Value, ends: (Point, Point), path: &str) -> Result<Point, FormatError> {
        let p = point(v, path)?;
        Ok(if self.absolute_curvature {
            absolute_to_relative(ends.0, ends.1, (p.to_vec2() * self.scale).to_point())
        } else {
            p
        })
    }

    fn curvature(
        &mut self,
        value: &Value,
        ends: (Point, Point),
        path: &str,
    ) -> Result<Curve, FormatError> {
        if value.is_array() {
            return Ok(Curve::Quadratic {
                control: self.control(value, ends, path)?,
            });
        }
        let map = object(value, path)?;
        let kind = string(
            map.get("type").ok_or_else(|| error(path, "missing type"))?,
            &format!("{path}.type"),
        )?;
        let params_path = format!("{path}.params");
        let params = array(
            map.get("params")
                .ok_or_else(|| error(path, "missing params"))?,
            &params_path,
        )?;
        let param = |i: usize| {
            params
                .get(i)
                .ok_or_else(|| error(&params_path, format!("missing value {i}")))
        };
        match kind.as_str() {
            "quadratic" => {
                self.tagged_quadratic = true;
                Ok(Curve::Quadratic {
                    control: self.control(param(0)?, ends, &format!("{params_path}[0]"))?,
                })
            }
            "cubic" => Ok(Curve::Cubic {
                control1: self.control(param(0)?, ends, &format!("{params_path}[0]"))?,
                control2: self.control(param(1)?, ends, &format!("{params_path}[1]"))?,
            }),
            "circle" => Ok(Curve::Arc {
                radius: number(param(0)?, &format!("{params_path}[0]"))? * self.scale,
                large_arc: flag(param(1)?, &format!("{params_path}[1]"))?,
                right: flag(param(2)?, &format!("{params_path}[2]"))?,
            }),
            other => Err(error(
                &format!("{path}.type"),
                format!("unknown curve type {other:?}"),
            )),
        }
    }

    fn parametrization(
        &self,
        top: &Map<String, Value>,
    ) -> Result<Option<Parametrization>, FormatError> {
        let Some(params) = top.get("parameters") else {
            return Ok(None);
        };
        let mut out = Parametrization::default();
        for (name, p) in object(params, "parameters")? {
            out.parameters.insert(
                name.clone(),
                self.parameter(p, &format!("parameters.{name}"))?,
            );
        }
        if let Some(order) = top.get("parameter_order") {
            out.parameter_order = names(order, "parameter_order")?;
        }
        if let Some(constraints) = top.get("constraints") {
            let mut map = BTreeMap::new();
            for (name, c) in object(constraints, "constraints")? {
                let path = format!("constraints.{name}");
                let cmap = object(c, &path)?;
                let kind = cmap.get("type").and_then(Value::as_str);
                if kind != Some("length_equality") {
                    return Err(error(
                        &format!("{path}.type"),
                        "only length_equality is supported",
                    ));
                }
                let influence = influences(
                    cmap.get("influence")
                        .ok_or_else(|| error(&path, "missing influence"))?,
                    &format!("{path}.influence"),
                )?;
                map.insert(name.clone(), Constraint { influence });
            }
            out.constraints = Some(map);
        }
        if let Some(order) = top.get("constraint_order") {
            out.constraint_order = Some(names(order, "constraint_order")?);
        }
        Ok(Some(out))
    }

    fn parameter(&self, value: &Value, path: &str) -> Result<Parameter, FormatError> {
        let map = object(value, path)?;
        let kind = match map.get("type").and_then(Value::as_str) {
            Some("length") => ParameterKind::Length,
            Some("additive_length") => ParameterKind::AdditiveLength,
            Some("curve") => ParameterKind::Curve,
            _ => {
                return Err(error(
                    &format!("{path}.type"),
                    "expected length, additive_length or curve",
                ));
            }
        };
        let unit = if kind == ParameterKind::AdditiveLength {
            self.scale
        } else {
            1.0
        };
        let value_path = format!("{path}.value");
        let raw_value = map
            .get("value")
            .ok_or_else(|| error(path, "missing value"))?;
        let value = if raw_value.is_array() {
            ParameterValue::Pair(numbers::<2>(raw_value, &value_path)?.map(|v| v * unit))
        } else {
            ParameterValue::Scalar(number(raw_value, &value_path)? * unit)
        };
        let range_path = format!("{path}.range");
        let raw_range = map
            .get("range")
            .ok_or_else(|| error(path, "missing range"))?;
        let ranges = match value {
            ParameterValue::Scalar(_) => vec![numbers::<2>(raw_range, &range_path)?],
            ParameterValue::Pair(_) => array(raw_range, &range_path)?
                .iter()
                .enumerate()
                .map(|(i, r)| numbers::<2>(r, &format!("{range_path}[{i}]")))
                .collect::<Result<_, _>>()?,
        }
        .into_iter()
        .map(|r| r.map(|v| v * unit))
        .collect();
        let influence = influences(
            map.get("influence")
                .ok_or_else(|| error(path, "missing influence"))?,
            &format!("{path}.influence"),
        )?;
        Ok(Parameter {
            kind,
            value,
            ranges,
            influence,
        })
    }
}

fn names(value: &Value, path: &str) -> Result<Vec<String>, FormatError> {
    array(value, path)?
        .iter()
        .enumerate()
        .map(|(i, n)| string(n, &format!("{path}[{i}]")))
        .collect()
}

fn stitch(value: &Value, path: &str) -> Result<Stitch, FormatError> {
    let list = array(value, path)?;
    if !(2..=3).contains(&list.len()) {
        return Err(error(path, "expected two sides and an optional kind"));
    }
    let side = |i: usize| -> Result<StitchSide, FormatError> {
        let p = format!("{path}[{i}]");
        let map = object(&list[i], &p)?;
        Ok(StitchSide {
            panel: string(
                map.get("panel").ok_or_else(|| error(&p, "missing panel"))?,
                &format!("{p}.panel"),
            )?,
            edge: index(
                map.get("edge").ok_or_else(|| error(&p, "missing edge"))?,
                &format!("{p}.edge"),
            )?,
        })
    };
    Ok(Stitch {
        sides: [side(0)?, side(1)?],
        kind: list
            .get(2)
            .map(|k| string(k, &format!("{path}[2]")))
            .transpose()?,
    })
}

fn influences(value: &Value, path: &str) -> Result<Vec<Influence>, FormatError> {
    array(value, path)?
        .iter()
        .enumerate()
        .map(|(i, inf)| {
            let p = format!("{path}[{i}]");
            let map = object(inf, &p)?;
            let panel = string(
                map.get("panel").ok_or_else(|| error(&p, "missing panel"))?,
                &format!("{p}.panel"),
            )?;
            let list_path = format!("{p}.edge_list");
            let edges = array(
                map.get("edge_list")
                    .ok_or_else(|| error(&p, "missing edge_list"))?,
                &list_path,
            )?
            .iter()
            .enumerate()
            .map(|(j, e)| edge_target(e, &format!("{list_path}[{j}]")))
            .collect::<Result<_, _>>()?;
            Ok(Influence { panel, edges })
        })
        .collect()
}

fn edge_target(value: &Value, path: &str) -> Result<EdgeTarget, FormatError> {
    if value.is_number() {
        return Ok(EdgeTarget::Curve(index(value, path)?));
    }
    let map = object(value, path)?;
    let id = map.get("id").ok_or_else(|| error(path, "missing id"))?;
    let ids = if id.is_array() {
        EdgeIds::Chain(
            array(id, &format!("{path}.id"))?
                .iter()
                .enumerate()
                .map(|(i, v)| index(v, &format!("{path}.id[{i}]")))
                .collect::<Result<_, _>>()?,
        )
    } else {
        EdgeIds::Single(index(id, &format!("{path}.id"))?)
    };
    let direction = match map.get("direction").and_then(Value::as_str) {
        Some("start") => Direction::Start,
        Some("end") => Direction::End,
        Some("both") => Direction::Both,
        _ => {
            return Err(error(
                &format!("{path}.direction"),
                "expected start, end or both",
            ));
        }
    };
    let along = map
        .get("along")
        .map(|a| point(a, &format!("{path}.along")).map(Point::to_vec2))
        .transpose()?;
    let value = map
        .get("value")
        .map(|v| number(v, &format!("{path}.value")))
        .transpose()?;
    Ok(EdgeTarget::Extend(Extension {
        ids,
        direction,
        along,
        value,
    }))
}

fn write_pattern(p: &Pattern) -> Value {
    let mut top = p.extra.clone();
    let panels: Map<String, Value> = p
        .panels
        .iter()
        .map(|(name, panel)| (name.clone(), write_panel(panel, p.dialect)))
        .collect();
    let stitches: Vec<Value> = p.stitches.iter().map(write_stitch).collect();
    let mut body = Map::new();
    body.insert("panels".into(), Value::Object(panels));
    body.insert("stitches".into(), Value::Array(stitches));
    if let Some(order) = &p.panel_order {
        body.insert("panel_order".into(), json!(order));
    }
    top.insert("pattern".into(), Value::Object(body));
    top.insert("properties".into(), Value::Object(p.properties.clone()));
    if let Some(params) = &p.parametrization {
        write_parametrization(params, &mut top);
    }
    Value::Object(top)
}

fn xy(p: Point) -> Value {
    json!([p.x, p.y])
}

fn write_panel(panel: &Panel, dialect: Dialect) -> Value {
    let mut map = Map::new();
    map.insert(
        "vertices".into(),
        Value::Array(panel.vertices.iter().copied().map(xy).collect()),
    );
    map.insert(
        "edges".into(),
        Value::Array(panel.edges.iter().map(|e| write_edge(e, dialect)).collect()),
    );
    map.insert("rotation".into(), json!(panel.rotation));
    map.insert("translation".into(), json!(panel.translation));
    if let Some(l) = &panel.label {
        map.insert("label".into(), json!(l));
    }
    Value::Object(map)
}

fn write_edge(edge: &Edge, dialect: Dialect) -> Value {
    let mut map = Map::new();
    map.insert("endpoints".into(), json!(edge.endpoints));
    let curvature = match edge.curve {
        Curve::Straight => None,
        Curve::Quadratic { control } => Some(match dialect {
            Dialect::Korosteleva => xy(control),
            Dialect::GarmentCode => json!({"type": "quadratic", "params": [xy(control)]}),
        }),
        Curve::Cubic { control1, control2 } => {
            Some(json!({"type": "cubic", "params": [xy(control1), xy(control2)]}))
        }
        Curve::Arc {
            radius,
            large_arc,
            right,
        } => Some(json!({"type": "circle", "params": [radius, large_arc as u8, right as u8]})),
    };
    if let Some(c) = curvature {
        map.insert("curvature".into(), c);
    }
    if let Some(l) = &edge.label {
        map.insert("label".into(), json!(l));
    }
    Value::Object(map)
}

fn write_stitch(s: &Stitch) -> Value {
    let mut list: Vec<Value> = s
        .sides
        .iter()
        .map(|side| json!({"panel": side.panel, "edge": side.edge}))
        .collect();
    if let Some(kind) = &s.kind {
        list.push(json!(kind));
    }
    Value::Array(list)
}

fn write_parametrization(p: &Parametrization, top: &mut Map<String, Value>) {
    let params: Map<String, Value> = p
        .parameters
        .iter()
        .map(|(name, param)| (name.clone(), write_parameter(param)))
        .collect();
    top.insert("parameters".into(), Value::Object(params));
    top.insert("parameter_order".into(), json!(p.parameter_order));
    if let Some(constraints) = &p.constraints {
        let map: Map<String, Value> = constraints
            .iter()
            .map(|(name, c)| {
                (
                    name.clone(),
                    json!({"type": "length_equality", "influence": write_influences(&c.influence)}),
                )
            })
            .collect();
        top.insert("constraints".into(), Value::Object(map));
    }
    if let Some(order) = &p.constraint_order {
        top.insert("constraint_order".into(), json!(order));
    }
}

fn write_parameter(p: &Parameter) -> Value {
    let kind = match p.kind {
        ParameterKind::Length => "length",
        ParameterKind::AdditiveLength => "additive_length",
        ParameterKind::Curve => "curve",
    };
    let (value, range) = match p.value {
        ParameterValue::Scalar(v) => (json!(v), json!(p.ranges.first().copied().unwrap_or([v, v]))),
        ParameterValue::Pair(v) => (json!(v), json!(p.ranges)),
    };
    json!({"type": kind, "value": value, "range": range, "influence": write_influences(&p.influence)})
}

fn write_influences(list: &[Influence]) -> Value {
    Value::Array(
        list.iter()
            .map(|inf| {
                let edges: Vec<Value> = inf.edges.iter().map(write_edge_target).collect();
                json!({"panel": inf.panel, "edge_list": edges})
            })
            .collect(),
    )
}

fn write_edge_target(t: &EdgeTarget) -> Value {
    match t {
        EdgeTarget::Curve(id) => json!(id),
        EdgeTarget::Extend(ext) => {
            let mut map = Map::new();
            map.insert(
                "id".into(),
                match &ext.ids {
                    EdgeIds::Single(id) => json!(id),
                    EdgeIds::Chain(ids) => json!(ids),
                },
            );
            let direction = match ext.direction {
                Direction::Start => "start",
                Direction::End => "end",
                Direction::Both => "both",
            };
            map.insert("direction".into(), json!(direction));
            if let Some(a) = ext.along {
                map.insert("along".into(), json!([a.x, a.y]));
            }
            if let Some(v) = ext.value {
                map.insert("value".into(), json!(v));
            }
            Value::Object(map)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::TEMPLATES;
    use proptest::prelude::*;

    /// JSON equality with numbers compared as f64 (the writer prints `1` as `1.0`).
    fn same_json(a: &Value, b: &Value) -> bool {
        match (a, b) {
            (Value::Number(x), Value::Number(y)) => {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                (x - y).abs() <= 1e-12 * x.abs().max(1.0)
            }
            (Value::Array(x), Value::Array(y)) => {
                x.len() == y.len() && x.iter().zip(y).all(|(x, y)| same_json(x, y))
            }
            (Value::Object(x), Value::Object(y)) => {
                x.len() == y.len()
                    && x.iter()
                        .all(|(k, v)| y.get(k).is_some_and(|w| same_json(v, w)))
            }
            _ => a == b,
        }
    }

    #[test]
    fn every_template_survives_a_write_and_read() {
        for (name, text) in TEMPLATES {
            let first = Pattern::from_json(text).unwrap();
            let second = Pattern::from_json(&first.to_json()).unwrap();
            assert_eq!(first, second, "{name}");
        }
    }

    #[test]
    fn cm_templates_are_written_back_as_they_were() {
        let mut checked = 0;
        for (name, text) in TEMPLATES {
            let original: Value = serde_json::from_str(text).unwrap();
            if original["properties"]["units_in_meter"] != json!(100) {
                continue;
            }
            let written = Pattern::from_json(text).unwrap().to_json_value();
            assert!(same_json(&original, &written), "{name}");
            checked += 1;
        }
        assert!(checked >= 10);
    }

    #[test]
    fn units_in_meter_rescales_lengths_to_cm() {
        let text = crate::templates::template_json("jacket").unwrap();
        let raw: Value = serde_json::from_str(text).unwrap();
        assert_eq!(raw["properties"]["units_in_meter"], json!(300));
        let p = Pattern::from_json(text).unwrap();
        let back = &p.panels["back"];
        let raw_back = &raw["pattern"]["panels"]["back"];
        let x = raw_back["vertices"][1][0].as_f64().unwrap();
        assert!((back.vertices[1].x - x / 3.0).abs() < 1e-12);
        let tz = raw_back["translation"][2].as_f64().unwrap();
        assert!((back.translation[2] - tz / 3.0).abs() < 1e-12);
        let sleeve = &p.parametrization.as_ref().unwrap().parameters["sllength"];
        assert_eq!(sleeve.kind, ParameterKind::AdditiveLength);
        assert!((sleeve.ranges[0][1] - 110.0 / 3.0).abs() < 1e-12);
        assert_eq!(p.properties["units_in_meter"], json!(100));
    }

    const GARMENTCODE: &str = r#"{
      "pattern": {
        "panels": {
          "cuff": {
            "vertices": [[0, 0], [20, 0], [20, 8], [0, 8]],
            "edges": [
              {"endpoints": [0, 1], "curvature": {"type": "circle", "params": [15.0, 0, 1]}, "label": "hem"},
              {"endpoints": [1, 2], "curvature": {"type": "cubic", "params": [[0.3, 0.1], [0.7, -0.1]]}},
              {"endpoints": [2, 3], "curvature": {"type": "quadratic", "params": [[0.5, 0.2]]}},
              {"endpoints": [3, 0]}
            ],
            "rotation": [0, 90, 0],
            "translation": [10, 100, 5],
            "label": "sleeve"
          }
        },
        "stitches": [[{"panel": "cuff", "edge": 1}, {"panel": "cuff", "edge": 3}, "right_wrong"]]
      },
      "parameters": {},
      "parameter_order": [],
      "properties": {"curvature_coords": "relative", "units_in_meter": 100, "normalize_panel_translation": false}
    }"#;

    #[test]
    fn garmentcode_extension_reads_every_feature() {
        let p = Pattern::from_json(GARMENTCODE).unwrap();
        assert_eq!(p.dialect, Dialect::GarmentCode);
        let cuff = &p.panels["cuff"];
        assert_eq!(cuff.label.as_deref(), Some("sleeve"));
        assert_eq!(
            cuff.edges[0].curve,
            Curve::Arc {
                radius: 15.0,
                large_arc: false,
                right: true
            }
        );
        assert_eq!(cuff.edges[0].label.as_deref(), Some("hem"));
        assert!(matches!(cuff.edges[1].curve, Curve::Cubic { .. }));
        assert_eq!(
            cuff.edges[2].curve,
            Curve::Quadratic {
                control: Point::new(0.5, 0.2)
            }
        );
        assert_eq!(p.stitches[0].kind.as_deref(), Some("right_wrong"));
    }

    #[test]
    fn garmentcode_pattern_is_written_back_as_it_was() {
        let original: Value = serde_json::from_str(GARMENTCODE).unwrap();
        let written = Pattern::from_json(GARMENTCODE).unwrap().to_json_value();
        assert!(same_json(&original, &written), "{written:#}");
    }

    #[test]
    fn absolute_curvature_becomes_relative() {
        let text = r#"{"properties": {"curvature_coords": "absolute", "units_in_meter": 100},
          "pattern": {"panels": {"p": {"vertices": [[0, 0], [10, 0], [0, 10]],
            "edges": [{"endpoints": [0, 1], "curvature": [5, 2]}, {"endpoints": [1, 2]}, {"endpoints": [2, 0]}],
            "rotation": [0, 0, 0], "translation": [0, 0, 0]}}, "stitches": []}}"#;
        let p = Pattern::from_json(text).unwrap();
        assert_eq!(
            p.panels["p"].edges[0].curve,
            Curve::Quadratic {
                control: Point::new(0.5, 0.2)
            }
        );
        assert_eq!(p.properties["curvature_coords"], json!("relative"));
    }

    #[test]
    fn errors_name_the_place_in_the_file() {
        let text = r#"{"pattern": {"panels": {"front": {"vertices": [[0, 0], [1, 0]],
            "edges": [{"endpoints": [0, 5]}]}}}}"#;
        let err = Pattern::from_json(text).unwrap_err();
        assert_eq!(err.path, "pattern.panels.front.edges[0].endpoints");
        assert!(err.message.contains('5'));
    }

    fn arb_curve() -> impl Strategy<Value = Curve> {
        let coord = -2.0..2.0f64;
        prop_oneof![
            Just(Curve::Straight),
            (coord.clone(), coord.clone()).prop_map(|(x, y)| Curve::Quadratic {
                control: Point::new(x, y)
            }),
            (coord.clone(), coord.clone(), coord.clone(), coord).prop_map(|(a, b, c, d)| {
                Curve::Cubic {
                    control1: Point::new(a, b),
                    control2: Point::new(c, d),
                }
            }),
            (1.0..100.0f64, any::<bool>(), any::<bool>()).prop_map(|(radius, large_arc, right)| {
                Curve::Arc {
                    radius,
                    large_arc,
                    right,
                }
            }),
        ]
    }

    fn arb_panel() -> impl Strategy<Value = Panel> {
        (3usize..8)
            .prop_flat_map(|n| {
                (
                    proptest::collection::vec((-100.0..100.0f64, -100.0..100.0f64), n),
                    proptest::collection::vec(arb_curve(), n),
                    proptest::array::uniform3(-180.0..180.0f64),
                    proptest::array::uniform3(-100.0..100.0f64),
                    proptest::option::of("[a-z]{1,6}"),
                )
            })
            .prop_map(|(points, curves, rotation, translation, label)| {
                let mut panel = Panel::polygon(points.into_iter().map(Point::from).collect());
                for (edge, curve) in panel.edges.iter_mut().zip(curves) {
                    edge.curve = curve;
                }
                panel.rotation = rotation;
                panel.translation = translation;
                panel.label = label;
                panel
            })
    }

    proptest! {
        #[test]
        fn any_pattern_survives_a_write_and_read(
            panels in proptest::collection::vec(arb_panel(), 1..4),
            garmentcode in any::<bool>(),
            kind in proptest::option::of(Just("right_wrong".to_string())),
        ) {
            let mut p = Pattern {
                dialect: if garmentcode { Dialect::GarmentCode } else { Dialect::Korosteleva },
                ..Pattern::default()
            };
            for (i, panel) in panels.into_iter().enumerate() {
                p.panels.insert(format!("panel_{i}"), panel);
            }
            let names: Vec<String> = p.panels.keys().cloned().collect();
            p.stitches.push(Stitch {
                sides: [StitchSide::new(names[0].clone(), 0), StitchSide::new(names[names.len() - 1].clone(), 1)],
                kind,
            });
            p.panel_order = Some(names);
            let back = Pattern::from_json(&p.to_json()).unwrap();
            // A Korosteleva pattern without quadratics reads back as either dialect; compare the rest.
            let has_quadratic = p.panels.values().flat_map(|q| &q.edges).any(|e| matches!(e.curve, Curve::Quadratic { .. }));
            if !has_quadratic {
                p.dialect = back.dialect;
            }
            prop_assert_eq!(back, p);
        }
    }
}
