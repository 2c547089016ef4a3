//! Checks that an accessor's data is of the expected kind and lies inside its buffer, so that the
//! `gltf` crate's readers neither assert nor read out of bounds.

use gltf::accessor::{DataType, Dimensions};

use crate::error::{Compression, ImportError};

/// What an accessor is read as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Vertex positions: VEC3 of f32.
    Positions,
    /// Triangle indices: SCALAR of u8, u16 or u32.
    Indices,
}

/// An accessor that passed [`check`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Checked {
    /// The number of elements.
    pub count: u64,
    /// The buffer its data lies in.
    pub buffer: usize,
}

fn check_kind(i: usize, a: &gltf::Accessor, role: Role) -> Result<(), ImportError> {
    let (dims, data) = (a.dimensions(), a.data_type());
    let integer = !matches!(data, DataType::F32);
    match role {
        Role::Positions if dims == Dimensions::Vec3 && !integer => Ok(()),
        Role::Positions if dims == Dimensions::Vec3 => {
            Err(ImportError::Compressed(Compression::Quantization))
        }
        Role::Positions => Err(ImportError::Malformed(format!(
            "accessor {i} (POSITION) holds {dims:?} of {data:?}; positions must be Vec3 of F32"
        ))),
        Role::Indices
            if dims == Dimensions::Scalar
                && matches!(data, DataType::U8 | DataType::U16 | DataType::U32) =>
        {
            Ok(())
        }
        Role::Indices => Err(ImportError::Malformed(format!(
            "accessor {i} (indices) holds {dims:?} of {data:?}; indices must be Scalar of U8, U16 or U32"
        ))),
    }
}

/// Checks accessor `a` of `doc` for `role`.
pub fn check(doc: &gltf::Document, a: &gltf::Accessor, role: Role) -> Result<Checked, ImportError> {
    let i = a.index();
    if a.sparse().is_some() {
        return Err(ImportError::Unsupported(format!(
            "accessor {i} is sparse, which this app does not read"
        )));
    }
    check_kind(i, a, role)?;
    let Some(view) = a.view() else {
        return Err(ImportError::Malformed(format!(
            "accessor {i} has no bufferView"
        )));
    };
    let json = doc.as_json();
    let (aj, vj) = (&json.accessors[i], &json.buffer_views[view.index()]);
    let count = aj.count.0;
    if count == 0 {
        return Err(ImportError::Malformed(format!("accessor {i} is empty")));
    }
    let size = a.size() as u64;
    let stride = view.stride().map_or(size, |s| s as u64);
    if stride < size {
        return Err(ImportError::Malformed(format!(
            "accessor {i}: its buffer view's stride {stride} is less than its element size {size}"
        )));
    }
    let offset = aj.byte_offset.map_or(0, |o| o.0);
    let end = (count - 1)
        .checked_mul(stride)
        .and_then(|b| b.checked_add(offset)?.checked_add(size));
    let view_length = vj.byte_length.0;
    if end.is_none_or(|end| end > view_length) {
        return Err(ImportError::Malformed(format!(
            "accessor {i} ({count} elements from byte {offset}) runs past the end of buffer view {} ({view_length} bytes)",
            view.index()
        )));
    }
    let view_offset = vj.byte_offset.map_or(0, |o| o.0);
    let buffer_length = json.buffers[view.buffer().index()].byte_length.0;
    if view_offset
        .checked_add(view_length)
        .is_none_or(|end| end > buffer_length)
    {
        return Err(ImportError::Malformed(format!(
            "buffer view {} ({view_length} bytes from byte {view_offset}) runs past the end of buffer {} ({buffer_length} bytes)",
            view.index(),
            view.buffer().index()
        )));
    }
    Ok(Checked {
        count,
        buffer: view.buffer().index(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(accessor: &str, view: &str) -> gltf::Document {
        let json = format!(
            r#"{{"asset": {{"version": "2.0"}}, "buffers": [{{"byteLength": 64}}],
            "bufferViews": [{view}], "accessors": [{accessor}]}}"#
        );
        gltf::Document::from_json(serde_json::from_str(&json).unwrap()).unwrap()
    }

    fn run(accessor: &str, view: &str, role: Role) -> Result<Checked, ImportError> {
        let d = doc(accessor, view);
        let a = d.accessors().next().unwrap();
        check(&d, &a, role)
    }

    const VIEW: &str = r#"{"buffer": 0, "byteLength": 36}"#;

    #[test]
    fn float_positions_inside_their_view_pass() {
        let a = r#"{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}"#;
        assert_eq!(
            run(a, VIEW, Role::Positions),
            Ok(Checked {
                count: 3,
                buffer: 0
            })
        );
    }

    #[test]
    fn integer_positions_are_quantized() {
        let a = r#"{"bufferView": 0, "componentType": 5123, "count": 3, "type": "VEC3"}"#;
        assert_eq!(
            run(a, VIEW, Role::Positions),
            Err(ImportError::Compressed(Compression::Quantization))
        );
        let vec2 = r#"{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"}"#;
        assert!(matches!(
            run(vec2, VIEW, Role::Positions),
            Err(ImportError::Malformed(_))
        ));
        let float_indices =
            r#"{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR"}"#;
        assert!(matches!(
            run(float_indices, VIEW, Role::Indices),
            Err(ImportError::Malformed(_))
        ));
    }

    #[test]
    fn data_outside_the_view_or_buffer_is_refused() {
        let past_view = r#"{"bufferView": 0, "byteOffset": 4, "componentType": 5126, "count": 3, "type": "VEC3"}"#;
        assert!(
            run(past_view, VIEW, Role::Positions)
                .unwrap_err()
                .to_string()
                .contains("runs past the end of buffer view 0")
        );
        let a = r#"{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}"#;
        let view = r#"{"buffer": 0, "byteOffset": 40, "byteLength": 36}"#;
        assert!(
            run(a, view, Role::Positions)
                .unwrap_err()
                .to_string()
                .contains("runs past the end of buffer 0")
        );
        let strided = r#"{"buffer": 0, "byteLength": 36, "byteStride": 8}"#;
        assert!(
            run(a, strided, Role::Positions)
                .unwrap_err()
                .to_string()
                .contains("stride 8")
        );
        let huge = r#"{"bufferView": 0, "componentType": 5126, "count": 18446744073709551615, "type": "VEC3"}"#;
        assert!(matches!(
            run(huge, VIEW, Role::Positions),
            Err(ImportError::Malformed(_))
        ));
        let empty = r#"{"bufferView": 0, "componentType": 5126, "count": 0, "type": "VEC3"}"#;
        assert!(matches!(
            run(empty, VIEW, Role::Positions),
            Err(ImportError::Malformed(_))
        ));
    }
}
