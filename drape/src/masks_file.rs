//! Panel masks precomputed for training (`masks.bin`), quantized to bytes and cropped.
//!
//! Every panel of the ground-truth pattern is rasterized by the pattern crate
//! ([`pattern::mask::rasterize`]: the canonical frame, `height × width` pixels, one or more
//! channels in `[0, 1]`, today fill coverage and a corner heatmap), then each channel is
//! quantized to `u8` (`round(255 · v)`) and cropped to the rows and columns where any channel
//! is nonzero.
//!
//! Little-endian: the magic `PTMK`, a `u32` version (1), then `u32` panel count, channel count,
//! height and width; then per panel, in the pattern's panel order: a `u8` class slot (`255`
//! without one), a `u8` zero, a `u16` panel index, `u16` first row, first column, rows and
//! columns of the crop, then `channels × rows × columns` bytes, channel-major, row-major. Pixels
//! outside the crop are 0. A loader may instead rasterize `pattern.json` itself (about 20 µs per
//! panel) with the same function.

use pattern::Pattern;
use pattern::mask::rasterize;

use crate::points_file::NO_SLOT;

/// The file's magic bytes.
pub const MAGIC: &[u8; 4] = b"PTMK";
/// The file format's version.
pub const VERSION: u32 = 1;

/// One panel's mask, every channel on the same full grid.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelMask {
    /// The panel's class slot ([`NO_SLOT`] where none).
    pub slot: u8,
    /// The panel's index in the pattern's panel order.
    pub panel: u16,
    /// `channels` grids of `height × width` values in `[0, 1]`.
    pub channels: Vec<Vec<f32>>,
}

/// The masks of a pattern's panels.
#[derive(Clone, Debug, PartialEq)]
pub struct PatternMasks {
    /// Rows of every grid.
    pub height: usize,
    /// Columns of every grid.
    pub width: usize,
    /// One per panel, in panel order.
    pub panels: Vec<PanelMask>,
}

/// Why a mask file could not be read.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MasksFileError {
    /// The magic bytes or version are wrong.
    #[error("not a version-1 PTMK mask file")]
    Header,
    /// The file ends early, runs on, or a crop leaves the grid.
    #[error("mask file is truncated or inconsistent")]
    Size,
}

/// The channels of one panel's mask: the one place that knows the pattern crate's mask layout.
pub fn panel_channels(panel: &pattern::Panel) -> Vec<Vec<f32>> {
    let mask = rasterize(panel);
    vec![mask.fill, mask.corners]
}

/// Rasterize every panel of `pattern`; `slots` holds each panel's class slot in panel order.
pub fn pattern_masks(pattern: &Pattern, slots: &[u8]) -> PatternMasks {
    let frame = pattern::mask::CANONICAL_FRAME;
    let panels = pattern
        .ordered_panel_names()
        .iter()
        .enumerate()
        .map(|(i, name)| PanelMask {
            slot: slots.get(i).copied().unwrap_or(NO_SLOT),
            panel: i as u16,
            channels: panel_channels(&pattern.panels[*name]),
        })
        .collect();
    PatternMasks {
        height: frame.height,
        width: frame.width,
        panels,
    }
}

fn quantize(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// Encode masks as described in the module docs.
pub fn encode(m: &PatternMasks) -> Vec<u8> {
    let channels = m.panels.first().map_or(0, |p| p.channels.len());
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    for v in [VERSION, m.panels.len() as u32, channels as u32] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&(m.height as u32).to_le_bytes());
    out.extend_from_slice(&(m.width as u32).to_le_bytes());
    for p in &m.panels {
        let on = |r: usize, c: usize| {
            p.channels
                .iter()
                .any(|ch| quantize(ch[r * m.width + c]) > 0)
        };
        let (mut r0, mut r1, mut c0, mut c1) = (m.height, 0, m.width, 0);
        for r in 0..m.height {
            for c in 0..m.width {
                if on(r, c) {
                    (r0, r1, c0, c1) = (r0.min(r), r1.max(r + 1), c0.min(c), c1.max(c + 1));
                }
            }
        }
        if r0 >= r1 {
            (r0, r1, c0, c1) = (0, 0, 0, 0);
        }
        out.extend_from_slice(&[p.slot, 0]);
        for v in [
            p.panel,
            r0 as u16,
            c0 as u16,
            (r1 - r0) as u16,
            (c1 - c0) as u16,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for ch in &p.channels {
            for r in r0..r1 {
                out.extend(
                    ch[r * m.width + c0..r * m.width + c1]
                        .iter()
                        .map(|&v| quantize(v)),
                );
            }
        }
    }
    out
}

/// Decode a mask file; values come back as `byte / 255`.
pub fn decode(bytes: &[u8]) -> Result<PatternMasks, MasksFileError> {
    let u32_at = |i: usize| -> Result<usize, MasksFileError> {
        let b = bytes.get(i..i + 4).ok_or(MasksFileError::Size)?;
        Ok(u32::from_le_bytes(b.try_into().expect("4 bytes")) as usize)
    };
    if bytes.len() < 24 || &bytes[..4] != MAGIC || u32_at(4)? != VERSION as usize {
        return Err(MasksFileError::Header);
    }
    let (count, channels, height, width) = (u32_at(8)?, u32_at(12)?, u32_at(16)?, u32_at(20)?);
    let mut at = 24;
    let mut panels = Vec::with_capacity(count.min(1024));
    for _ in 0..count {
        let head = bytes.get(at..at + 12).ok_or(MasksFileError::Size)?;
        let u16_at = |i: usize| u16::from_le_bytes([head[i], head[i + 1]]) as usize;
        let (r0, c0, rows, cols) = (u16_at(4), u16_at(6), u16_at(8), u16_at(10));
        if r0 + rows > height || c0 + cols > width {
            return Err(MasksFileError::Size);
        }
        at += 12;
        let mut grids = Vec::with_capacity(channels);
        for _ in 0..channels {
            let data = bytes
                .get(at..at + rows * cols)
                .ok_or(MasksFileError::Size)?;
            let mut grid = vec![0.0f32; height * width];
            for r in 0..rows {
                for c in 0..cols {
                    grid[(r0 + r) * width + c0 + c] = data[r * cols + c] as f32 / 255.0;
                }
            }
            grids.push(grid);
            at += rows * cols;
        }
        panels.push(PanelMask {
            slot: head[0],
            panel: u16_at(2) as u16,
            channels: grids,
        });
    }
    if at != bytes.len() {
        return Err(MasksFileError::Size);
    }
    Ok(PatternMasks {
        height,
        width,
        panels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_round_trip_within_quantization_and_are_cropped() {
        let tee = pattern::templates::template("tee").unwrap();
        let slots: Vec<u8> = (0..tee.panels.len() as u8).collect();
        let masks = pattern_masks(&tee, &slots);
        assert_eq!(masks.panels.len(), tee.panels.len());
        let bytes = encode(&masks);
        let full = masks.panels.len() * masks.panels[0].channels.len() * 128 * 128;
        assert!(bytes.len() < full / 2, "cropped: {} of {full}", bytes.len());
        let back = decode(&bytes).unwrap();
        assert_eq!(back.panels.len(), masks.panels.len());
        for (a, b) in masks.panels.iter().zip(&back.panels) {
            assert_eq!((a.slot, a.panel), (b.slot, b.panel));
            for (ca, cb) in a.channels.iter().zip(&b.channels) {
                let worst = ca
                    .iter()
                    .zip(cb)
                    .map(|(x, y)| (x.clamp(0.0, 1.0) - y).abs())
                    .fold(0.0, f32::max);
                assert!(worst <= 0.5 / 255.0 + 1e-6, "{worst}");
            }
        }
        assert_eq!(decode(&bytes[..bytes.len() - 1]), Err(MasksFileError::Size));
        assert_eq!(decode(b"nope"), Err(MasksFileError::Header));
    }
}
