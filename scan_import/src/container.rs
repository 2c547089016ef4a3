//! Telling binary glTF from glTF JSON, and splitting a GLB into its chunks with every length checked.

use crate::error::ImportError;

/// The parts of a glTF file: its JSON text and, for a GLB, its binary chunk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Container<'a> {
    /// The glTF JSON.
    pub json: &'a [u8],
    /// The GLB's BIN chunk, which backs a buffer without a URI.
    pub bin: Option<&'a [u8]>,
}

const MAGIC: &[u8; 4] = b"glTF";
const HEADER: usize = 12;
const CHUNK_HEADER: usize = 8;
const JSON_CHUNK: &[u8; 4] = b"JSON";
const BIN_CHUNK: &[u8; 4] = b"BIN\0";
const UTF8_BOM: &[u8] = b"\xEF\xBB\xBF";

/// Splits `bytes` into JSON and binary chunk.
pub fn split(bytes: &[u8]) -> Result<Container<'_>, ImportError> {
    if bytes.is_empty() {
        return Err(ImportError::Empty);
    }
    if bytes.starts_with(MAGIC) {
        return split_glb(bytes);
    }
    if bytes.len() < MAGIC.len() && MAGIC.starts_with(bytes) {
        return Err(truncated_header(bytes.len()));
    }
    let text = bytes.strip_prefix(UTF8_BOM).unwrap_or(bytes);
    match text.iter().find(|b| !b.is_ascii_whitespace()) {
        Some(b'{') => Ok(Container {
            json: text,
            bin: None,
        }),
        _ => Err(ImportError::NotGltf),
    }
}

fn truncated_header(len: usize) -> ImportError {
    ImportError::Truncated(format!(
        "the 12-byte GLB header is cut off after {len} bytes"
    ))
}

fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    let b = bytes.get(at..at.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// One chunk: its type and its data.
struct Chunk<'a> {
    kind: &'a [u8],
    data: &'a [u8],
}

/// The chunk starting at `at` in `glb` (the file cut to its declared length).
fn chunk_at(glb: &[u8], at: usize) -> Result<Chunk<'_>, ImportError> {
    let (Some(length), Some(kind)) = (u32_at(glb, at), glb.get(at + 4..at + CHUNK_HEADER)) else {
        return Err(ImportError::Truncated(format!(
            "a chunk header at byte {at} is cut off"
        )));
    };
    let length = length as usize;
    if !length.is_multiple_of(4) {
        return Err(ImportError::Malformed(format!(
            "the GLB chunk at byte {at} is {length} bytes long, not a multiple of 4"
        )));
    }
    let start = at + CHUNK_HEADER;
    let data = start
        .checked_add(length)
        .and_then(|end| glb.get(start..end))
        .ok_or_else(|| {
            ImportError::Truncated(format!(
                "the GLB chunk at byte {at} needs {length} bytes but only {} follow",
                glb.len() - start
            ))
        })?;
    Ok(Chunk { kind, data })
}

fn split_glb(bytes: &[u8]) -> Result<Container<'_>, ImportError> {
    let (Some(version), Some(length)) = (u32_at(bytes, 4), u32_at(bytes, 8)) else {
        return Err(truncated_header(bytes.len()));
    };
    if version != 2 {
        return Err(ImportError::Unsupported(format!(
            "GLB version {version}; only glTF 2.0 can be read"
        )));
    }
    let length = length as usize;
    if length > bytes.len() {
        return Err(ImportError::Truncated(format!(
            "the GLB header says {length} bytes but the file has {}",
            bytes.len()
        )));
    }
    if length < HEADER + CHUNK_HEADER {
        return Err(ImportError::Malformed(format!(
            "the GLB header gives a total length of {length} bytes, too short for a JSON chunk"
        )));
    }
    let glb = &bytes[..length];
    let json = chunk_at(glb, HEADER)?;
    if json.kind != JSON_CHUNK {
        return Err(ImportError::Malformed(
            "the first GLB chunk is not JSON".into(),
        ));
    }
    let mut at = HEADER + CHUNK_HEADER + json.data.len();
    let mut bin = None;
    while at < glb.len() {
        let chunk = chunk_at(glb, at)?;
        at += CHUNK_HEADER + chunk.data.len();
        if chunk.kind == BIN_CHUNK {
            bin = Some(chunk.data);
            break;
        }
    }
    Ok(Container {
        json: json.data,
        bin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn glb(json: &[u8], bin: &[u8], declared_extra: i64) -> Vec<u8> {
        let total = 12 + 8 + json.len() + if bin.is_empty() { 0 } else { 8 + bin.len() };
        let mut out = b"glTF".to_vec();
        out.extend(2u32.to_le_bytes());
        out.extend(((total as i64 + declared_extra) as u32).to_le_bytes());
        out.extend((json.len() as u32).to_le_bytes());
        out.extend(b"JSON");
        out.extend(json);
        if !bin.is_empty() {
            out.extend((bin.len() as u32).to_le_bytes());
            out.extend(b"BIN\0");
            out.extend(bin);
        }
        out
    }

    #[test]
    fn glb_splits_into_json_and_bin() {
        let bytes = glb(b"{}  ", &[1, 2, 3, 4], 0);
        let c = split(&bytes).unwrap();
        assert_eq!(c.json, b"{}  ");
        assert_eq!(c.bin, Some(&[1u8, 2, 3, 4][..]));
    }

    #[test]
    fn json_text_is_recognised_after_a_bom_and_whitespace() {
        let c = split(b"\xEF\xBB\xBF \n{\"asset\":{}}").unwrap();
        assert_eq!(c.json, b" \n{\"asset\":{}}");
        assert_eq!(c.bin, None);
        assert_eq!(split(b"solid stl"), Err(ImportError::NotGltf));
        assert_eq!(split(b""), Err(ImportError::Empty));
    }

    #[test]
    fn bad_lengths_are_errors_not_panics() {
        let bytes = glb(b"{}  ", &[1, 2, 3, 4], 0);
        for n in 1..bytes.len() {
            assert!(
                matches!(split(&bytes[..n]), Err(ImportError::Truncated(_))),
                "cut at {n}"
            );
        }
        assert!(matches!(
            split(&glb(b"{}  ", &[], -20)),
            Err(ImportError::Malformed(_))
        ));
        assert!(matches!(
            split(&glb(b"{} ", &[], 0)),
            Err(ImportError::Malformed(_))
        ));
        let mut v1 = glb(b"{}  ", &[], 0);
        v1[4] = 1;
        assert!(matches!(split(&v1), Err(ImportError::Unsupported(_))));
    }
}
