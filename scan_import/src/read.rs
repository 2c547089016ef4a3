//! Reading a scan file's bytes into a mesh in the model's frame.

use crate::bounds::Bounds;
use crate::collect::collect;
use crate::container::split;
use crate::document::parse;
use crate::error::{ImportError, Measure};
use crate::frame::{FrameChoice, to_model_frame};
use crate::garment_check::{check_counts, check_proportions, check_shape};
use crate::limits::MAX_FILE_BYTES;
use crate::mesh::ScanMesh;

/// Reads a .glb, or a .gltf with embedded buffers, into the triangles of every mesh its scene
/// draws, in cm, +Y up and widest left to right, with notes on what was assumed.
pub fn read_scan(bytes: &[u8]) -> Result<ScanMesh, ImportError> {
    read_scan_as(bytes, &FrameChoice::default())
}

/// [`read_scan`] with the unit, up axis, flip or turns of `choice` in place of the reader's
/// assumptions.
pub fn read_scan_as(bytes: &[u8], choice: &FrameChoice) -> Result<ScanMesh, ImportError> {
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(ImportError::TooLarge {
            measure: Measure::Bytes,
            found: bytes.len() as u64,
            limit: MAX_FILE_BYTES,
        });
    }
    let container = split(bytes)?;
    let doc = parse(container.json)?;
    let mut notes = Vec::new();
    let soup = collect(&doc, container.bin, &mut notes)?;
    let mut mesh = ScanMesh {
        positions: soup.positions,
        triangles: soup.triangles,
        ..ScanMesh::default()
    };
    check_counts(&mesh)?;
    if let Some(bounds) = mesh.bounds() {
        check_proportions(&bounds)?;
    }
    let mut frame_notes = Vec::new();
    mesh.frame = to_model_frame(&mut mesh, choice, &mut frame_notes)?;
    if let Some(bounds) = Bounds::of(&mesh.positions) {
        check_shape(&bounds)?;
    }
    frame_notes.append(&mut notes);
    mesh.notes = frame_notes;
    Ok(mesh)
}
