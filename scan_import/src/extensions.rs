//! glTF extensions a file declares: compressions we cannot decode, and requirements that do not
//! matter for geometry.

use serde_json::Value;

use crate::error::{Compression, ImportError};

/// The compression an extension name stands for, if it is one.
fn compression(name: &str) -> Option<Compression> {
    match name {
        "KHR_draco_mesh_compression" => Some(Compression::Draco),
        "EXT_meshopt_compression" | "KHR_meshopt_compression" => Some(Compression::Meshopt),
        "KHR_mesh_quantization" => Some(Compression::Quantization),
        _ => None,
    }
}

/// Whether a required extension only concerns materials, textures, lights or metadata.
fn irrelevant_to_geometry(name: &str) -> bool {
    [
        "KHR_materials_",
        "KHR_texture_",
        "EXT_texture_",
        "MSFT_texture_",
    ]
    .iter()
    .any(|p| name.starts_with(p))
        || matches!(
            name,
            "KHR_lights_punctual" | "EXT_lights_image_based" | "KHR_xmp_json_ld" | "KHR_xmp"
        )
}

fn names<'a>(root: &'a Value, key: &str) -> impl Iterator<Item = &'a str> {
    root.get(key)
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
}

fn extension_keys(items: Option<&Value>) -> impl Iterator<Item = &str> {
    items
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
        .filter_map(|item| item.get("extensions")?.as_object())
        .flat_map(|extensions| extensions.keys().map(String::as_str))
}

/// Fails when the file declares or uses a mesh compression.
pub fn refuse_compression(root: &Value) -> Result<(), ImportError> {
    let primitives = root
        .get("meshes")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
        .filter_map(|mesh| mesh.get("primitives"));
    let declared = names(root, "extensionsUsed").chain(names(root, "extensionsRequired"));
    let on_primitives = primitives.flat_map(|p| extension_keys(Some(p)));
    let on_views = extension_keys(root.get("bufferViews"));
    match declared
        .chain(on_primitives)
        .chain(on_views)
        .find_map(compression)
    {
        Some(c) => Err(ImportError::Compressed(c)),
        None => Ok(()),
    }
}

/// Drops the required extensions that do not change geometry and that the `gltf` crate would
/// refuse; fails on any other required extension it does not support.
pub fn relax_requirements(root: &mut Value) -> Result<(), ImportError> {
    let Some(required) = root
        .get_mut("extensionsRequired")
        .and_then(Value::as_array_mut)
    else {
        return Ok(());
    };
    let supported = |name: &str| gltf::json::extensions::ENABLED_EXTENSIONS.contains(&name);
    required.retain(|v| {
        v.as_str()
            .is_none_or(|n| supported(n) || !irrelevant_to_geometry(n))
    });
    match names_in(required).find(|n| !supported(n)) {
        Some(name) => Err(ImportError::Unsupported(format!(
            "the file requires the extension {name}, which this app does not support"
        ))),
        None => Ok(()),
    }
}

fn names_in(values: &[Value]) -> impl Iterator<Item = &str> {
    values.iter().filter_map(Value::as_str)
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::*;

    #[test]
    fn draco_and_meshopt_are_found_wherever_they_are_named() {
        let draco = json!({"meshes": [{"primitives": [{"extensions": {"KHR_draco_mesh_compression": {}}}]}]});
        assert_eq!(
            refuse_compression(&draco),
            Err(ImportError::Compressed(Compression::Draco))
        );
        let meshopt = json!({"bufferViews": [{"extensions": {"EXT_meshopt_compression": {}}}]});
        assert_eq!(
            refuse_compression(&meshopt),
            Err(ImportError::Compressed(Compression::Meshopt))
        );
        let quantized = json!({"extensionsRequired": ["KHR_mesh_quantization"]});
        assert_eq!(
            refuse_compression(&quantized),
            Err(ImportError::Compressed(Compression::Quantization))
        );
        assert_eq!(
            refuse_compression(&json!({"extensionsUsed": ["KHR_texture_transform"]})),
            Ok(())
        );
    }

    #[test]
    fn material_requirements_are_relaxed_others_refused() {
        let mut root = json!({"extensionsRequired": [
            "KHR_texture_transform", "KHR_materials_sheen", "KHR_materials_unlit"
        ]});
        relax_requirements(&mut root).unwrap();
        assert_eq!(
            root["extensionsRequired"],
            json!(["KHR_texture_transform", "KHR_materials_unlit"])
        );
        let mut instancing = json!({"extensionsRequired": ["EXT_mesh_gpu_instancing"]});
        let e = relax_requirements(&mut instancing).unwrap_err();
        assert_eq!(
            e.to_string(),
            "unsupported glTF: the file requires the extension EXT_mesh_gpu_instancing, which this app does not support"
        );
    }
}
