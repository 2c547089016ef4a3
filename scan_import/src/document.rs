//! The glTF JSON turned into a `gltf::Document`, with the checks the `gltf` crate skips or panics on
//! done first.

use gltf::json::validation::{Checked, Error as Invalid, Validate};
use gltf::json::{self, Path};
use serde_json::Value;
use serde_json::error::Category;

use crate::error::ImportError;
use crate::extensions::{refuse_compression, relax_requirements};

/// Parses and validates the glTF JSON `text`.
pub fn parse(text: &[u8]) -> Result<gltf::Document, ImportError> {
    let mut value: Value = serde_json::from_slice(text).map_err(|e| match e.classify() {
        Category::Eof => ImportError::Truncated(format!(
            "the JSON ends early (line {}, column {})",
            e.line(),
            e.column()
        )),
        _ => ImportError::Malformed(format!("invalid JSON: {e}")),
    })?;
    check_asset(&value)?;
    refuse_compression(&value)?;
    relax_requirements(&mut value)?;
    let root: json::Root =
        serde_json::from_value(value).map_err(|e| ImportError::Malformed(e.to_string()))?;
    check_position_references(&root)?;
    validate(&root)?;
    Ok(gltf::Document::from_json_without_validation(root))
}

fn check_asset(value: &Value) -> Result<(), ImportError> {
    let Some(asset) = value.get("asset").and_then(Value::as_object) else {
        return Err(ImportError::NotGltf);
    };
    match asset.get("version").and_then(Value::as_str) {
        Some(v) if !v.starts_with("2.") => Err(ImportError::Unsupported(format!(
            "glTF version {v}; only glTF 2.0 can be read"
        ))),
        _ => Ok(()),
    }
}

/// The `gltf` crate's validation indexes the POSITION accessor without a bounds check.
fn check_position_references(root: &json::Root) -> Result<(), ImportError> {
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let position = primitive
                .attributes
                .get(&Checked::Valid(json::mesh::Semantic::Positions));
            if let Some(index) = position
                && index.value() >= root.accessors.len()
            {
                return Err(ImportError::Malformed(format!(
                    "mesh {m} primitive {p}: POSITION names accessor {}, but the file has {} accessors",
                    index.value(),
                    root.accessors.len()
                )));
            }
        }
    }
    Ok(())
}

/// Whether a validation error is harmless here: POSITION `min` and `max` are informative only.
fn tolerated(path: &Path, error: Invalid) -> bool {
    let p = path.as_str();
    error == Invalid::Missing
        && (p.ends_with(".attributes[\"POSITION\"].min")
            || p.ends_with(".attributes[\"POSITION\"].max"))
}

fn validate(root: &json::Root) -> Result<(), ImportError> {
    let mut errors = Vec::new();
    root.validate(root, Path::new, &mut |path, error| {
        let path = path();
        if !tolerated(&path, error) {
            errors.push(format!("{}: {error}", path.as_str()));
        }
    });
    if errors.is_empty() {
        return Ok(());
    }
    let more = errors.len().saturating_sub(3);
    errors.truncate(3);
    let tail = if more > 0 {
        format!(" (and {more} more)")
    } else {
        String::new()
    };
    Err(ImportError::Malformed(format!(
        "{}{tail}",
        errors.join("; ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_that_is_not_gltf_is_named_so() {
        assert_eq!(
            parse(br#"{"type": "FeatureCollection"}"#).unwrap_err(),
            ImportError::NotGltf
        );
        assert!(matches!(
            parse(br#"{"asset": {"version": "1.0"}}"#),
            Err(ImportError::Unsupported(_))
        ));
        assert!(matches!(
            parse(br#"{"asset": {"version": "2.0"}, "meshes": "#),
            Err(ImportError::Truncated(_))
        ));
    }

    #[test]
    fn a_missing_position_accessor_is_an_error() {
        let text = br#"{"asset": {"version": "2.0"}, "accessors": [],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 3}}]}]}"#;
        assert_eq!(
            parse(text).unwrap_err().to_string(),
            "malformed glTF: mesh 0 primitive 0: POSITION names accessor 3, but the file has 0 accessors"
        );
    }

    #[test]
    fn missing_position_bounds_are_tolerated_other_errors_reported() {
        let base = r#"{"asset": {"version": "2.0"},
            "buffers": [{"byteLength": 36}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "nodes": [{"mesh": MESH}]}"#;
        assert!(parse(base.replace("MESH", "0").as_bytes()).is_ok());
        let e = parse(base.replace("MESH", "7").as_bytes()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "malformed glTF: nodes[0].mesh: Index out of bounds"
        );
    }
}
