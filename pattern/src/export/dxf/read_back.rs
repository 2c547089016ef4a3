//! For the dialects' tests: an export read back by the `dxf` crate.

use ::dxf::entities::{EntityType, Polyline};
use ::dxf::{Block, Drawing};

/// The drawing the `dxf` crate reads from `text`.
pub fn read_back(text: &str) -> Drawing {
    Drawing::load(&mut text.as_bytes()).expect("the dxf crate reads the export")
}

/// The polylines of `block` on `layer`.
pub fn polylines<'a>(block: &'a Block, layer: &str) -> Vec<&'a Polyline> {
    block
        .entities
        .iter()
        .filter(|e| e.common.layer == layer)
        .filter_map(|e| match &e.specific {
            EntityType::Polyline(p) => Some(p),
            _ => None,
        })
        .collect()
}
