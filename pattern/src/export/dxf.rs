//! DXF-AAMA export: an R12 ASCII subset with one BLOCK per piece (layer 1 cut line and piece
//! name, 8 sewing line, 7 grainline, 4 notches at the middle of stitched edges), inserted side
//! by side. Units are mm.

use std::fmt::Write;

use kurbo::{ParamCurve, Point, Vec2};

use super::layout::lay_out;
use super::seam::seam_allowance_outline;
use crate::pattern::Pattern;

/// Millimetres per cm.
const MM_PER_CM: f64 = 10.0;

/// Flattening tolerance (cm) of the sewing line.
const FLATTEN_CM: f64 = 0.02;

/// The AAMA layer of the cut line and piece text.
pub const LAYER_CUT: &str = "1";
/// The AAMA layer of notches.
pub const LAYER_NOTCH: &str = "4";
/// The AAMA layer of the grainline.
pub const LAYER_GRAIN: &str = "7";
/// The AAMA layer of the sewing line.
pub const LAYER_SEW: &str = "8";

/// The pattern as DXF-AAMA text; the seam allowance is `seam_allowance_cm` wide.
pub fn to_dxf(pattern: &Pattern, seam_allowance_cm: f64) -> String {
    let (placed, _) = lay_out(pattern, seam_allowance_cm);
    let mut out = String::new();
    pair(&mut out, 0, "SECTION");
    pair(&mut out, 2, "HEADER");
    pair(&mut out, 9, "$ACADVER");
    pair(&mut out, 1, "AC1009");
    pair(&mut out, 0, "ENDSEC");
    pair(&mut out, 0, "SECTION");
    pair(&mut out, 2, "BLOCKS");
    for place in &placed {
        let panel = &pattern.panels[&place.name];
        pair(&mut out, 0, "BLOCK");
        pair(&mut out, 8, "0");
        pair(&mut out, 2, &place.name);
        pair(&mut out, 70, "0");
        point(&mut out, 10, Point::ZERO);
        pair(&mut out, 3, &place.name);
        polyline(
            &mut out,
            LAYER_CUT,
            &seam_allowance_outline(panel, seam_allowance_cm),
        );
        polyline(&mut out, LAYER_SEW, &panel.flatten(FLATTEN_CM));
        let bbox = panel.bounding_box();
        let half = Vec2::new(0.0, bbox.height() * 0.3);
        line(
            &mut out,
            LAYER_GRAIN,
            bbox.center() + half,
            bbox.center() - half,
        );
        for stitch in &pattern.stitches {
            for side in stitch.sides.iter().filter(|s| s.panel == place.name) {
                if side.edge >= panel.edges.len() {
                    continue;
                }
                let path = panel.edge_path(side.edge);
                let segments: Vec<_> = path.segments().collect();
                let seg = segments[segments.len() / 2];
                let t = if segments.len() % 2 == 1 { 0.5 } else { 0.0 };
                let at = seg.eval(t);
                let along = (seg.eval((t + 0.01).min(1.0)) - at).normalize();
                let outward = Vec2::new(along.y, -along.x)
                    * if panel.signed_area() >= 0.0 {
                        1.0
                    } else {
                        -1.0
                    };
                line(
                    &mut out,
                    LAYER_NOTCH,
                    at,
                    at + outward * seam_allowance_cm.max(0.5),
                );
            }
        }
        text(
            &mut out,
            LAYER_CUT,
            bbox.center(),
            &format!("Piece Name: {}", place.name),
        );
        pair(&mut out, 0, "ENDBLK");
        pair(&mut out, 8, "0");
    }
    pair(&mut out, 0, "ENDSEC");
    pair(&mut out, 0, "SECTION");
    pair(&mut out, 2, "ENTITIES");
    for place in &placed {
        pair(&mut out, 0, "INSERT");
        pair(&mut out, 8, "0");
        pair(&mut out, 2, &place.name);
        point(&mut out, 10, place.offset.to_point());
    }
    pair(&mut out, 0, "ENDSEC");
    pair(&mut out, 0, "EOF");
    out
}

fn pair(out: &mut String, code: i32, value: &str) {
    let _ = writeln!(out, "{code:>3}\n{value}");
}

fn number(out: &mut String, code: i32, value: f64) {
    let _ = writeln!(out, "{code:>3}\n{value:.4}");
}

/// A point in mm with group codes `code`, `code + 10`, `code + 20`.
fn point(out: &mut String, code: i32, p: Point) {
    number(out, code, p.x * MM_PER_CM);
    number(out, code + 10, p.y * MM_PER_CM);
    number(out, code + 20, 0.0);
}

fn polyline(out: &mut String, layer: &str, points: &[Point]) {
    pair(out, 0, "POLYLINE");
    pair(out, 8, layer);
    pair(out, 66, "1");
    pair(out, 70, "1");
    point(out, 10, Point::ZERO);
    for p in points {
        pair(out, 0, "VERTEX");
        pair(out, 8, layer);
        point(out, 10, *p);
    }
    pair(out, 0, "SEQEND");
    pair(out, 8, layer);
}

fn line(out: &mut String, layer: &str, a: Point, b: Point) {
    pair(out, 0, "LINE");
    pair(out, 8, layer);
    point(out, 10, a);
    point(out, 11, b);
}

fn text(out: &mut String, layer: &str, at: Point, value: &str) {
    pair(out, 0, "TEXT");
    pair(out, 8, layer);
    point(out, 10, at);
    number(out, 40, 10.0);
    pair(out, 1, value);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::template;
    use ::dxf::Drawing;
    use ::dxf::entities::EntityType;

    fn read_back(text: &str) -> Drawing {
        Drawing::load(&mut text.as_bytes()).expect("the dxf crate reads the export")
    }

    #[test]
    fn every_piece_is_a_block_with_the_aama_layers() {
        let t = template("tee").unwrap();
        let drawing = read_back(&to_dxf(&t, 1.0));
        let blocks: Vec<_> = drawing.blocks().collect();
        assert_eq!(blocks.len(), t.panels.len());
        for block in blocks {
            assert!(t.panels.contains_key(&block.name));
            let layers: Vec<&str> = block
                .entities
                .iter()
                .map(|e| e.common.layer.as_str())
                .collect();
            for layer in [LAYER_CUT, LAYER_SEW, LAYER_GRAIN, LAYER_NOTCH] {
                assert!(layers.contains(&layer), "{}: layer {layer}", block.name);
            }
            let name_text = block.entities.iter().find_map(|e| match &e.specific {
                EntityType::Text(text) => Some(text.value.clone()),
                _ => None,
            });
            assert_eq!(name_text, Some(format!("Piece Name: {}", block.name)));
        }
        let inserts = drawing
            .entities()
            .filter(|e| matches!(e.specific, EntityType::Insert(_)))
            .count();
        assert_eq!(inserts, t.panels.len());
    }

    #[test]
    fn sewing_line_is_in_mm() {
        let t = template("skirt_2_panels").unwrap();
        let drawing = read_back(&to_dxf(&t, 1.0));
        let block = drawing.blocks().find(|b| b.name == "front").unwrap();
        let xs: Vec<f64> = block
            .entities
            .iter()
            .filter(|e| e.common.layer == LAYER_SEW)
            .flat_map(|e| match &e.specific {
                EntityType::Polyline(p) => p.vertices().map(|v| v.location.x).collect(),
                _ => vec![],
            })
            .collect();
        let width = xs.iter().cloned().fold(f64::MIN, f64::max)
            - xs.iter().cloned().fold(f64::MAX, f64::min);
        let expected = t.panels["front"].bounding_box().width() * MM_PER_CM;
        assert!((width - expected).abs() < 1.0, "{width} vs {expected}");
    }
}
