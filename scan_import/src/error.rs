//! Why a scan could not be read, worded for the person who dropped the file.

use std::fmt;

use thiserror::Error;

/// A compression scheme that this reader cannot decode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compression {
    /// Google's Draco mesh compression (`KHR_draco_mesh_compression`).
    Draco,
    /// meshoptimizer's buffer compression (`EXT_meshopt_compression` or `KHR_meshopt_compression`).
    Meshopt,
    /// Integer vertex data (`KHR_mesh_quantization`).
    Quantization,
}

impl fmt::Display for Compression {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Compression::Draco => "Draco-compressed (KHR_draco_mesh_compression)",
            Compression::Meshopt => {
                "meshopt-compressed (EXT_meshopt_compression or KHR_meshopt_compression)"
            }
            Compression::Quantization => "quantized (KHR_mesh_quantization: integer positions)",
        })
    }
}

/// The quantity a size limit is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// The file's size in bytes.
    Bytes,
    /// Triangles over all meshes and node instances.
    Triangles,
    /// Vertices over all meshes and node instances.
    Vertices,
}

impl Measure {
    /// `amount` of this measure in words, e.g. "70.0 MiB" or "3000000 triangles".
    fn describe(self, amount: u64) -> String {
        match self {
            Measure::Bytes => format!("{:.1} MiB", amount as f64 / (1024.0 * 1024.0)),
            Measure::Triangles => format!("{amount} triangles"),
            Measure::Vertices => format!("{amount} vertices"),
        }
    }
}

/// Why a scan could not be read.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ImportError {
    /// The file has no bytes.
    #[error("the file is empty")]
    Empty,
    /// Neither binary glTF (.glb) nor glTF JSON (.gltf).
    #[error("this is not a glTF file: expected a .glb (binary glTF 2.0) or a .gltf (JSON) file")]
    NotGltf,
    /// The file ends before its own structure says it should.
    #[error("the file is truncated: {0}")]
    Truncated(String),
    /// The meshes need a decoder this reader does not have.
    #[error(
        "the mesh is {0}, which this app cannot decode; export the scan again without mesh compression"
    )]
    Compressed(Compression),
    /// A buffer lives in a separate file, which a dropped file cannot bring along.
    #[error(
        "buffer {index} is stored in a separate file (\"{uri}\"); open a .glb, or a .gltf with its buffers embedded (data: URIs)"
    )]
    ExternalBuffer {
        /// The buffer's index in the file.
        index: usize,
        /// The URI it refers to.
        uri: String,
    },
    /// The scene has no triangle primitive.
    #[error("the file contains no triangle meshes{0}")]
    NoTriangles(String),
    /// Over one of the size limits.
    #[error("the scan is too large: {}, the limit is {}", .measure.describe(*.found), .measure.describe(*.limit))]
    TooLarge {
        /// What was counted.
        measure: Measure,
        /// How much the file has (at least).
        found: u64,
        /// The most this reader accepts.
        limit: u64,
    },
    /// Read fine, but its size or shape rules out a garment.
    #[error("this does not look like a garment: {0}")]
    NotGarmentLike(String),
    /// Valid glTF that uses something this reader does not support.
    #[error("unsupported glTF: {0}")]
    Unsupported(String),
    /// Invalid glTF, with the detail.
    #[error("malformed glTF: {0}")]
    Malformed(String),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_limits_are_stated_in_the_message() {
        let e = ImportError::TooLarge {
            measure: Measure::Bytes,
            found: 70 * 1024 * 1024,
            limit: 64 * 1024 * 1024,
        };
        assert_eq!(
            e.to_string(),
            "the scan is too large: 70.0 MiB, the limit is 64.0 MiB"
        );
    }

    #[test]
    fn compression_is_named_plainly() {
        let e = ImportError::Compressed(Compression::Draco);
        assert!(e.to_string().starts_with("the mesh is Draco-compressed"));
    }
}
