//! DXF for pattern-making software and cutters, in its two dialects, each one R12 ASCII file with
//! one block per piece, in mm:
//! - [`aama`]: DXF-AAMA, the older layer set (1 cut, 4 notches, 7 grain, 8 sewing line);
//! - [`astm`]: DXF-ASTM (D6673-10), what CLO3D and Gerber AccuMark import: turn and curve points,
//!   sew lines on their own layer, quality validation curves, notches as points, annotation text.

pub mod aama;
pub mod astm;
mod codes;
#[cfg(test)]
mod read_back;

pub use aama::to_dxf;
pub use astm::{AstmOptions, to_astm_dxf};

/// The longest block name written, in characters.
const MAX_NAME_CHARS: usize = 64;

/// Names safe as R12 block names and text, one per panel name and all different: characters
/// other than ASCII letters, digits, `-`, `_` and `$` become `_`, and a name already taken gets
/// `_2`, `_3`, … appended.
pub fn block_names<'a>(panel_names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for panel in panel_names {
        let safe: String = panel
            .chars()
            .take(MAX_NAME_CHARS)
            .map(|c| {
                if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '$') {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let safe = if safe.is_empty() {
            "piece".to_string()
        } else {
            safe
        };
        let mut name = safe.clone();
        let mut n = 1;
        while names.contains(&name) {
            n += 1;
            name = format!("{safe}_{n}");
        }
        names.push(name);
    }
    names
}

/// `text` as one line of 7-bit printable ASCII (what DXF-ASTM allows): other characters,
/// line breaks among them, become `_`.
pub fn ascii_line(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c == ' ' || c.is_ascii_graphic() {
                c
            } else {
                '_'
            }
        })
        .collect()
}
