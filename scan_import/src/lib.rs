//! Reads a garment scan (.glb or .gltf with embedded buffers) into a mesh and a point cloud in the model's frame.
//!
//! [`read_scan`] takes the file's bytes (no file system, so it runs in the browser as well) and
//! gives a [`ScanMesh`] in centimetres, +Y up, its widest direction along X (its [`Frame`] says
//! what was assumed; [`read_scan_as`] takes the user's [`FrameChoice`] instead), or an [`ImportError`] that says why the file cannot
//! be used. [`sample_points`] turns the mesh into the point cloud the network reads.

mod accessor;
mod bounds;
mod buffers;
mod collect;
mod container;
mod document;
mod error;
mod extensions;
mod facing;
mod frame;
mod garment_check;
mod hanging;
mod limits;
mod mesh;
mod read;
mod rims;
mod sample;
mod scene;
mod spread;
mod topology;
mod unit;

pub use bounds::Bounds;
pub use error::{Compression, ImportError, Measure};
pub use frame::{Axis, DIRECTIONS, Direction, Frame, FrameChoice};
pub use limits::{MAX_FILE_BYTES, MAX_TRIANGLES, MAX_VERTICES};
pub use mesh::ScanMesh;
pub use read::{read_scan, read_scan_as};
pub use sample::sample_points;
pub use unit::{CHOSEN_UNIT_SLACK, Extent, STANDARD_UNITS, Unit, size_refusal};
