//! Synthetic garments: a body, cloth draping of sewing patterns, scans and the training dataset.

pub mod body;
pub mod body_shape;
pub mod checks;
pub mod closest;
pub mod cloth;
pub mod cloud;
pub mod constraints;
pub mod dataset;
pub mod drape;
pub mod glb;
pub mod masks_file;
pub mod mesh;
pub mod obj;
pub mod points_file;
pub mod render;
pub mod resample;
pub mod scan;
pub mod sdf;
pub mod solver;
pub mod triangulate;
pub mod unsewn_cloth;
pub mod vec3;

pub use body::{Body, BodyPose};
pub use mesh::TriMesh;
pub use sdf::SdfGrid;
pub use vec3::Vec3;
