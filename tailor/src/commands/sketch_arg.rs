//! `--sketch SLOT=STROKES.json`: a drawn panel for `tailor predict`.
//!
//! STROKES.json is a list of strokes, each a list of `[x, y]` points in cm in the panel's own
//! frame (y up), as the page's pad shows the panel: `[[[0, 0], [40, 0], [35, 60]], [[5, 60], [0, 0]]]`.
//! The strokes are joined into one closed silhouette (each next stroke from its end nearest to
//! where the last one stopped, in any order and direction; see `model::sketch_strokes`), and the panel is drawn along it as
//! it lies: its size and place count (the panel predicted without the sketch is centred on its
//! bounding box, so a drawing centred on the origin sits where that panel sat).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use design::Sketch;
use pattern::classes::panel_classes;
use predict::{drawn_sketch, joined_strokes};

/// One `--sketch` argument: the slot drawn and the file of its strokes.
#[derive(Clone, Debug)]
pub struct SketchArg {
    /// The slot (class index) the sketch is of.
    pub slot: usize,
    /// The strokes' file.
    pub path: PathBuf,
}

impl SketchArg {
    /// Reads `SLOT=FILE`, SLOT a class key such as `top_front` or `sleeve_lf`.
    pub fn parse(text: &str) -> Result<SketchArg, String> {
        let keys = || {
            panel_classes()
                .iter()
                .map(|c| c.key)
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (key, path) = text
            .split_once('=')
            .ok_or_else(|| format!("{text:?}: write SLOT=STROKES.json, SLOT one of {}", keys()))?;
        let slot = panel_classes()
            .iter()
            .find(|c| c.key == key.trim())
            .map(|c| c.slot)
            .ok_or_else(|| format!("{key:?} is no panel slot; the slots: {}", keys()))?;
        Ok(SketchArg {
            slot,
            path: PathBuf::from(path),
        })
    }

    /// The sketch: the network's stroke steps and the size and place it was drawn at.
    pub fn read_sketch(&self) -> Result<Sketch> {
        let text = std::fs::read_to_string(&self.path)
            .with_context(|| format!("reading the sketch {}", self.path.display()))?;
        let strokes: Vec<Vec<[f32; 2]>> = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: a sketch is a list of strokes, each a list of [x, y] points in cm",
                self.path.display()
            )
        })?;
        let points = joined_strokes(&strokes);
        if points.len() < 3 {
            bail!(
                "{}: the sketch has {} points; draw the panel's outline",
                self.path.display(),
                points.len()
            );
        }
        drawn_sketch(&points)
            .with_context(|| format!("{}: the sketch has no extent", self.path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slot_key_and_a_file_are_read_and_unknown_slots_listed() {
        let arg = SketchArg::parse("sleeve_lf=a.json").unwrap();
        assert_eq!((arg.slot, arg.path), (3, PathBuf::from("a.json")));
        let bad = SketchArg::parse("sleeve=a.json").unwrap_err();
        assert!(bad.contains("top_front"), "{bad}");
        assert!(SketchArg::parse("top_front").is_err());
    }
}
