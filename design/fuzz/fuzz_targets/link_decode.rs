//! Arbitrary bytes, read as lossy UTF-8, decoded as a share link; and the same bytes packed as
//! a link's payload (zlib, base64url), so that the JSON and design checks behind the checksum
//! are fuzzed too.

#![no_main]

use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = design::decode(&String::from_utf8_lossy(data));
    let packed = miniz_oxide::deflate::compress_to_vec_zlib(data, 1);
    let _ = design::decode(&format!("design=v1.{}", URL_SAFE_NO_PAD.encode(packed)));
});
