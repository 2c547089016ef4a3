//! Share links: a design carried in a URL fragment.
//!
//! The fragment is `#design=v1.<payload>`: the payload is the design's JSON, compressed as a
//! zlib stream (deflate with an Adler-32 checksum, so an altered link is caught) and written
//! in unpadded base64url, which needs no escaping in a URL. [`decode`] accepts the fragment
//! with or without the `#` and the `design=` key, or a whole URL, and enforces the limits
//! below and in [`crate::limits`] before it trusts anything.

use base64::Engine;
use base64::alphabet::URL_SAFE;
use base64::engine::{DecodePaddingMode, GeneralPurpose, GeneralPurposeConfig};
use miniz_oxide::deflate::compress_to_vec_zlib;
use miniz_oxide::inflate::TINFLStatus;
use miniz_oxide::inflate::core::{DecompressorOxide, decompress, inflate_flags};
use serde_json::Value;

use crate::document::{DESIGN_VERSION, Design};
use crate::limits::check_design;

/// The key of the design in the URL fragment.
pub const FRAGMENT_KEY: &str = "design";
/// The version tag of the link format this crate writes.
pub const LINK_VERSION: &str = "v1";
/// The longest link text [`decode`] looks at, in bytes.
pub const MAX_LINK_CHARS: usize = 256 * 1024;
/// The largest design JSON a link may inflate to, in bytes.
pub const MAX_JSON_BYTES: usize = 1024 * 1024;
/// The longest reason a [`LinkError`] quotes, in characters.
const MAX_REASON_CHARS: usize = 300;

/// Base64url without padding; trailing bits are allowed so that any cut-off link reads as
/// truncated rather than as a bad last character.
const BASE64: GeneralPurpose = GeneralPurpose::new(
    &URL_SAFE,
    GeneralPurposeConfig::new()
        .with_encode_padding(false)
        .with_decode_padding_mode(DecodePaddingMode::RequireNone)
        .with_decode_allow_trailing_bits(true),
);

/// Why a link could not be opened; its text is meant for the user.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LinkError {
    /// The text is not a design link at all.
    #[error("this is not a PersonalTailor design link")]
    NotALink,
    /// The link or the design in it comes from a version this one cannot read.
    #[error("this link comes from an unknown version of PersonalTailor ({0})")]
    UnknownVersion(String),
    /// The link was cut off.
    #[error("this link is truncated: part of it is missing, copy the whole link again")]
    Truncated,
    /// The link was altered or damaged.
    #[error("this link is corrupted: {0}")]
    Corrupted(String),
    /// The link or the design in it exceeds a size limit.
    #[error("this link is too large: {0}")]
    TooLarge(String),
    /// The link is intact but the design in it breaks a rule.
    #[error("this link holds an invalid design: {0}")]
    InvalidDesign(String),
}

/// The URL fragment (without the `#`) that carries `design`: `design=v1.<payload>`.
pub fn encode(design: &Design) -> String {
    let json = serde_json::to_vec(design).expect("a design always serializes to JSON");
    pack(&json)
}

/// The fragment for raw JSON bytes.
fn pack(json: &[u8]) -> String {
    let compressed = compress_to_vec_zlib(json, 9);
    format!(
        "{FRAGMENT_KEY}={LINK_VERSION}.{}",
        BASE64.encode(compressed)
    )
}

/// The design in a link: a whole URL, or its fragment with or without `#` and `design=`.
pub fn decode(link: &str) -> Result<Design, LinkError> {
    if link.len() > MAX_LINK_CHARS {
        return Err(LinkError::TooLarge(format!(
            "{} KiB of text, at most {} KiB",
            link.len() / 1024,
            MAX_LINK_CHARS / 1024
        )));
    }
    let payload = payload(link)?;
    let compressed = BASE64.decode(payload).map_err(|e| match e {
        base64::DecodeError::InvalidLength(_) => LinkError::Truncated,
        base64::DecodeError::InvalidByte(at, byte) => LinkError::Corrupted(format!(
            "character {:?} at position {} does not belong in a link",
            char::from(byte),
            at + 1
        )),
        other => LinkError::Corrupted(other.to_string()),
    })?;
    let json = inflate(&compressed)?;
    let value: Value = serde_json::from_slice(&json)
        .map_err(|e| LinkError::Corrupted(short(format!("its content is not JSON ({e})"))))?;
    match value.get("version").and_then(Value::as_u64) {
        Some(v) if v == u64::from(DESIGN_VERSION) => {}
        Some(v) => return Err(LinkError::UnknownVersion(format!("design version {v}"))),
        None => {
            return Err(LinkError::InvalidDesign(
                "it has no document version".into(),
            ));
        }
    }
    let design: Design = serde_json::from_value(value)
        .map_err(|e| LinkError::InvalidDesign(short(e.to_string())))?;
    check_design(&design).map_err(|e| LinkError::InvalidDesign(short(e)))?;
    Ok(design)
}

/// The base64 payload after the version tag, with the URL, `#` and key stripped.
fn payload(link: &str) -> Result<&str, LinkError> {
    let mut text = link.trim();
    if let Some(at) = text.find('#') {
        text = &text[at + 1..];
    }
    let text = text
        .strip_prefix(FRAGMENT_KEY)
        .and_then(|t| t.strip_prefix('='))
        .unwrap_or(text);
    let (version, payload) = text.split_once('.').unwrap_or((text, ""));
    let digits = version.strip_prefix('v').unwrap_or_default();
    if digits.is_empty() || digits.len() > 9 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(LinkError::NotALink);
    }
    if version != LINK_VERSION {
        return Err(LinkError::UnknownVersion(format!("link version {version}")));
    }
    if payload.is_empty() {
        return Err(LinkError::Truncated);
    }
    Ok(payload)
}

/// The inflated zlib stream, at most [`MAX_JSON_BYTES`], with nothing after its end.
fn inflate(compressed: &[u8]) -> Result<Vec<u8>, LinkError> {
    let mut out = vec![0; MAX_JSON_BYTES];
    let mut state = Box::<DecompressorOxide>::default();
    let flags = inflate_flags::TINFL_FLAG_PARSE_ZLIB_HEADER
        | inflate_flags::TINFL_FLAG_USING_NON_WRAPPING_OUTPUT_BUF;
    let (status, read, written) = decompress(&mut state, compressed, &mut out, 0, flags);
    match status {
        TINFLStatus::Done if read == compressed.len() => {
            out.truncate(written);
            Ok(out)
        }
        TINFLStatus::Done => Err(LinkError::Corrupted(
            "there is extra data after the design".into(),
        )),
        TINFLStatus::HasMoreOutput => Err(LinkError::TooLarge(format!(
            "the design inflates past {} KiB",
            MAX_JSON_BYTES / 1024
        ))),
        TINFLStatus::FailedCannotMakeProgress | TINFLStatus::NeedsMoreInput => {
            Err(LinkError::Truncated)
        }
        TINFLStatus::Adler32Mismatch => Err(LinkError::Corrupted(
            "its checksum does not match its content".into(),
        )),
        _ => Err(LinkError::Corrupted("its data does not decompress".into())),
    }
}

/// `reason`, cut to [`MAX_REASON_CHARS`] characters.
fn short(reason: String) -> String {
    match reason.char_indices().nth(MAX_REASON_CHARS) {
        Some((at, _)) => format!("{}…", &reason[..at]),
        None => reason,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edit::Edit;
    use crate::instruction::Instruction;
    use crate::interpret::interpret;
    use crate::limits::MAX_EDITS;
    use pattern::templates::template;

    fn design() -> Design {
        let mut d = Design::new(
            "jumpsuit sample",
            Instruction::all_text(),
            template("jumpsuit").unwrap(),
        );
        let prompt = "make it a dress without sleeves";
        d.history.push(Edit::Prompt {
            text: prompt.into(),
            operations: interpret(prompt).operations,
            reshapes: interpret(prompt).reshapes,
        });
        d.history.push(Edit::Toggle { slot: 7, on: true });
        d.history.push(Edit::Sketch {
            slot: 9,
            strokes: vec![[0.125, -0.5, 0.0], [0.3, 0.1, 0.0], [-0.425, 0.4, 1.0]],
            frame: Some(crate::SketchFrame {
                centre_cm: [4.5, -30.25],
                extent_cm: 52.0,
            }),
        });
        d.history.push(Edit::ClearSketch { slot: 9 });
        d.history.undo();
        d
    }

    #[test]
    fn a_real_design_round_trips_in_every_accepted_form() {
        let d = design();
        let link = encode(&d);
        assert!(link.starts_with("design=v1."));
        assert!(
            link[10..]
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_')
        );
        assert!(link.len() < 16_000, "{} bytes", link.len());
        let payload = &link["design=".len()..];
        for form in [
            link.clone(),
            format!("#{link}"),
            payload.to_string(),
            format!("  https://tailor.example/app/?x=1#{link}\n"),
        ] {
            assert_eq!(decode(&form), Ok(d.clone()), "{}", &form[..20]);
        }
        assert_eq!(decode(&link).unwrap().instruction(), d.instruction());
    }

    #[test]
    fn a_link_cut_anywhere_is_truncated() {
        let link = encode(&design());
        for at in (97..link.len()).step_by(97) {
            assert_eq!(
                decode(&link[..at]),
                Err(LinkError::Truncated),
                "cut at {at}"
            );
        }
        assert_eq!(decode("design=v1."), Err(LinkError::Truncated));
        assert_eq!(decode("#v1"), Err(LinkError::Truncated));
    }

    #[test]
    fn a_flipped_character_is_caught() {
        let link = encode(&design());
        let mid = link.len() / 2;
        let mut bytes = link.clone().into_bytes();
        bytes[mid] = if bytes[mid] == b'A' { b'B' } else { b'A' };
        let flipped = String::from_utf8(bytes).unwrap();
        assert!(matches!(decode(&flipped), Err(LinkError::Corrupted(_))));
        for at in (10..link.len() - 1).step_by(13) {
            let mut bytes = link.clone().into_bytes();
            bytes[at] = if bytes[at] == b'z' { b'0' } else { b'z' };
            let altered = String::from_utf8(bytes).unwrap();
            assert!(decode(&altered).is_err(), "altered at {at}");
        }
        let mut bad = link.clone();
        bad.replace_range(mid..mid + 1, "<");
        assert_eq!(
            decode(&bad),
            Err(LinkError::Corrupted(format!(
                "character '<' at position {} does not belong in a link",
                mid - 9
            )))
        );
        assert!(matches!(
            decode(&format!("{link}AAAA")),
            Err(LinkError::Corrupted(m)) if m == "there is extra data after the design"
        ));
    }

    #[test]
    fn oversized_text_is_refused_before_it_is_read() {
        let huge = format!("design=v1.{}", "A".repeat(MAX_LINK_CHARS));
        assert!(matches!(decode(&huge), Err(LinkError::TooLarge(_))));
    }

    #[test]
    fn a_deflate_bomb_stops_at_the_limit() {
        let bomb = pack(&vec![b' '; 16 * MAX_JSON_BYTES]);
        assert!(bomb.len() < MAX_LINK_CHARS);
        assert_eq!(
            decode(&bomb),
            Err(LinkError::TooLarge(
                "the design inflates past 1024 KiB".into()
            ))
        );
    }

    #[test]
    fn other_text_is_not_a_link_and_other_versions_are_named() {
        for text in [
            "",
            "hello",
            "https://example.com/",
            "#foo=bar",
            "design=x1.abc",
        ] {
            assert_eq!(decode(text), Err(LinkError::NotALink), "{text:?}");
        }
        assert_eq!(
            decode("design=v2.eJwDAAAAAAE"),
            Err(LinkError::UnknownVersion("link version v2".into()))
        );
        assert_eq!(
            decode(&pack(br#"{"version":7}"#)),
            Err(LinkError::UnknownVersion("design version 7".into()))
        );
    }

    #[test]
    fn intact_links_with_bad_designs_say_why() {
        let mut value = serde_json::to_value(design()).unwrap();
        value["history"]["edits"][1]["slot"] = 99.into();
        let link = pack(value.to_string().as_bytes());
        assert_eq!(
            decode(&link),
            Err(LinkError::InvalidDesign(
                "edit 1: slot 99 does not exist (there are 23)".into()
            ))
        );
        let mut d = design();
        d.history.edits = vec![Edit::ClearSketch { slot: 0 }; MAX_EDITS + 1];
        d.history.cursor = 0;
        assert!(
            matches!(decode(&encode(&d)), Err(LinkError::InvalidDesign(m)) if m.contains("1001 edits"))
        );
        let mut value = serde_json::to_value(design()).unwrap();
        value["history"]["edits"][0]["kind"] = "x".repeat(5000).into();
        let Err(LinkError::InvalidDesign(reason)) = decode(&pack(value.to_string().as_bytes()))
        else {
            panic!("an unknown edit kind is invalid");
        };
        assert!(reason.starts_with("unknown variant `xxx"), "{reason}");
        assert!(reason.chars().count() <= MAX_REASON_CHARS + 1, "{reason}");
        assert!(matches!(
            decode(&pack(b"not json")),
            Err(LinkError::Corrupted(_))
        ));
    }

    #[test]
    fn messages_read_as_sentences() {
        assert_eq!(
            LinkError::Truncated.to_string(),
            "this link is truncated: part of it is missing, copy the whole link again"
        );
        assert_eq!(
            LinkError::InvalidDesign("edit 3: slot 40 does not exist".into()).to_string(),
            "this link holds an invalid design: edit 3: slot 40 does not exist"
        );
    }
}
