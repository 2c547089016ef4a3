//! The compact binary point-cloud file of the dataset (`points.bin`, `scan.bin`).
//!
//! Little-endian: the magic `PTPC`, a `u32` version (1), a `u32` point count `n`; then `n`
//! positions as three `f32` (cm, the templates' frame: y up, origin near the pelvis); then `n`
//! `u16` panel indices (into the pattern's ordered panel names); then `n` `u8` panel-class slots
//! (`255` where the panel has no slot).

use crate::cloud::PointCloud;
use crate::vec3::Vec3;

/// The file's magic bytes.
pub const MAGIC: &[u8; 4] = b"PTPC";
/// The file format's version.
pub const VERSION: u32 = 1;
/// The slot written for a panel without a class slot.
pub const NO_SLOT: u8 = 255;

/// A point cloud with the panel-class slot of every point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LabelledCloud {
    /// Points and their panel indices.
    pub cloud: PointCloud,
    /// The class slot of every point ([`NO_SLOT`] where none).
    pub slots: Vec<u8>,
}

/// Why a point file could not be read.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PointsFileError {
    /// The magic bytes or version are wrong.
    #[error("not a version-1 PTPC point file")]
    Header,
    /// The file is shorter or longer than its count says.
    #[error("file size does not match its point count")]
    Size,
}

/// Encode a labelled cloud.
pub fn encode(c: &LabelledCloud) -> Vec<u8> {
    let n = c.cloud.points.len();
    let mut out = Vec::with_capacity(12 + n * 15);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(n as u32).to_le_bytes());
    for p in &c.cloud.points {
        for v in p.to_array() {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    for l in &c.cloud.labels {
        out.extend_from_slice(&l.to_le_bytes());
    }
    out.extend_from_slice(&c.slots);
    out
}

/// Decode a labelled cloud.
pub fn decode(bytes: &[u8]) -> Result<LabelledCloud, PointsFileError> {
    if bytes.len() < 12 || &bytes[..4] != MAGIC || bytes[4..8] != VERSION.to_le_bytes() {
        return Err(PointsFileError::Header);
    }
    let n = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes")) as usize;
    if bytes.len() != 12 + n * 15 {
        return Err(PointsFileError::Size);
    }
    let f = |i: usize| f32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
    let points = (0..n)
        .map(|k| {
            let o = 12 + 12 * k;
            Vec3::new(f(o), f(o + 4), f(o + 8))
        })
        .collect();
    let lo = 12 + 12 * n;
    let labels = (0..n)
        .map(|k| u16::from_le_bytes([bytes[lo + 2 * k], bytes[lo + 2 * k + 1]]))
        .collect();
    Ok(LabelledCloud {
        cloud: PointCloud {
            points,
            labels,
            normals: Vec::new(),
        },
        slots: bytes[lo + 2 * n..].to_vec(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_rejects_truncation() {
        let c = LabelledCloud {
            cloud: PointCloud {
                points: vec![Vec3::new(1.0, -2.5, 3.25), Vec3::new(0.0, 10.0, -7.0)],
                labels: vec![0, 3],
                normals: Vec::new(),
            },
            slots: vec![4, NO_SLOT],
        };
        let bytes = encode(&c);
        assert_eq!(bytes.len(), 12 + 2 * 15);
        assert_eq!(decode(&bytes), Ok(c));
        assert_eq!(
            decode(&bytes[..bytes.len() - 1]),
            Err(PointsFileError::Size)
        );
        assert_eq!(
            decode(b"PTPX\x01\0\0\0\0\0\0\0"),
            Err(PointsFileError::Header)
        );
    }
}
