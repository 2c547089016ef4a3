//! Synthetic garments: a body, cloth draping of sewing patterns, scans and the training dataset.

pub mod body;
pub mod closest;
pub mod mesh;
pub mod obj;
pub mod sdf;
pub mod triangulate;
pub mod vec3;

pub use body::{Body, BodyPose};
pub use mesh::TriMesh;
pub use sdf::SdfGrid;
pub use vec3::Vec3;
