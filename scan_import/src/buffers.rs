//! The bytes of a file's buffers: the GLB binary chunk or base64 `data:` URIs; external files refused.

use std::borrow::Cow;

use base64::Engine;
use base64::alphabet::STANDARD;
use base64::engine::{DecodePaddingMode, GeneralPurpose, GeneralPurposeConfig};
use gltf::buffer::Source;

use crate::error::ImportError;

/// Base64 that accepts data with or without padding.
const BASE64: GeneralPurpose = GeneralPurpose::new(
    &STANDARD,
    GeneralPurposeConfig::new().with_decode_padding_mode(DecodePaddingMode::Indifferent),
);

/// The data of every buffer that `needed` names (empty for the others), at least as long as
/// declared.
pub fn load<'a>(
    doc: &gltf::Document,
    bin: Option<&'a [u8]>,
    needed: impl Fn(usize) -> bool,
) -> Result<Vec<Cow<'a, [u8]>>, ImportError> {
    doc.buffers()
        .map(|buffer| {
            let i = buffer.index();
            if !needed(i) {
                return Ok(Cow::Borrowed(&[][..]));
            }
            let data = match buffer.source() {
                Source::Bin => Cow::Borrowed(bin.ok_or_else(|| {
                    ImportError::Malformed(format!(
                        "buffer {i} has no URI and the file has no GLB binary chunk"
                    ))
                })?),
                Source::Uri(uri) => Cow::Owned(decode_uri(i, uri)?),
            };
            let declared = doc.as_json().buffers[i].byte_length.0;
            if (data.len() as u64) < declared {
                let what = match buffer.source() {
                    Source::Bin => "the GLB binary chunk",
                    Source::Uri(_) => "its data: URI",
                };
                return Err(ImportError::Truncated(format!(
                    "buffer {i} declares {declared} bytes but {what} holds {}",
                    data.len()
                )));
            }
            Ok(data)
        })
        .collect()
}

fn decode_uri(index: usize, uri: &str) -> Result<Vec<u8>, ImportError> {
    let Some(rest) = uri.strip_prefix("data:") else {
        return Err(ImportError::ExternalBuffer {
            index,
            uri: uri.chars().take(120).collect(),
        });
    };
    let Some((header, payload)) = rest.split_once(',') else {
        return Err(ImportError::Malformed(format!(
            "buffer {index}: its data: URI has no ','"
        )));
    };
    if !header.ends_with(";base64") {
        return Err(ImportError::Unsupported(format!(
            "buffer {index}: only base64 data: URIs can be read"
        )));
    }
    BASE64
        .decode(payload.trim_end())
        .map_err(|e| ImportError::Malformed(format!("buffer {index}: invalid base64 data: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_uris_decode_and_files_are_refused() {
        assert_eq!(
            decode_uri(0, "data:application/octet-stream;base64,AQID").unwrap(),
            [1, 2, 3]
        );
        assert_eq!(
            decode_uri(0, "data:application/gltf-buffer;base64,AQI").unwrap(),
            [1, 2]
        );
        assert_eq!(
            decode_uri(2, "scan.bin").unwrap_err().to_string(),
            "buffer 2 is stored in a separate file (\"scan.bin\"); open a .glb, or a .gltf with its buffers embedded (data: URIs)"
        );
        assert!(matches!(
            decode_uri(0, "data:text/plain,abc"),
            Err(ImportError::Unsupported(_))
        ));
        assert!(matches!(
            decode_uri(0, "data:;base64,@@@@"),
            Err(ImportError::Malformed(_))
        ));
    }
}
