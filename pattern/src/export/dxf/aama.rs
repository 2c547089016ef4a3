//! DXF-AAMA: an R12 ASCII subset with one BLOCK per piece (layer 1 cut line and piece name, 8
//! sewing line when there is a seam allowance, 7 grainline, 4 notches at the middle of stitched
//! edges), inserted side by side. Units are mm, and the header says so.

use kurbo::{ParamCurve, Vec2};

use super::block_names;
use super::codes::DxfText;
use crate::export::layout::lay_out;
use crate::export::seam::{seam_allowance_outline, usable_seam_allowance};
use crate::pattern::Pattern;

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
/// Block names are the panel names made safe for R12 (see [`block_names`]).
pub fn to_dxf(pattern: &Pattern, seam_allowance_cm: f64) -> String {
    let seam_allowance_cm = usable_seam_allowance(seam_allowance_cm);
    let (placed, _) = lay_out(pattern, seam_allowance_cm);
    let names = block_names(placed.iter().map(|p| p.name.as_str()));
    let mut out = DxfText::default();
    out.header();
    out.begin_section("BLOCKS");
    for (place, name) in placed.iter().zip(&names) {
        let panel = &pattern.panels[&place.name];
        out.begin_block(name, "0");
        out.closed_polyline(LAYER_CUT, &seam_allowance_outline(panel, seam_allowance_cm));
        if seam_allowance_cm > 0.0 {
            out.closed_polyline(LAYER_SEW, &panel.flatten(FLATTEN_CM));
        }
        let bbox = panel.bounding_box();
        let half = Vec2::new(0.0, bbox.height() * 0.3);
        out.line(LAYER_GRAIN, bbox.center() + half, bbox.center() - half);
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
                out.line(LAYER_NOTCH, at, at + outward * seam_allowance_cm.max(0.5));
            }
        }
        out.text(LAYER_CUT, bbox.center(), &format!("Piece Name: {name}"));
        out.end_block("0");
    }
    out.end_section();
    out.begin_section("ENTITIES");
    for (place, name) in placed.iter().zip(&names) {
        out.insert(name, "0", place.offset.to_point());
    }
    out.end_section();
    out.end_of_file();
    out.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::dxf::codes::MM_PER_CM;
    use crate::export::dxf::read_back::{polylines, read_back};
    use crate::geometry::polygon_signed_area;
    use crate::templates::{TEMPLATES, template};
    use ::dxf::Block;
    use ::dxf::entities::{EntityType, Polyline};
    use ::dxf::enums::{DrawingUnits, Units};
    use kurbo::Point;

    fn area_mm2(polyline: &Polyline) -> f64 {
        let points: Vec<Point> = polyline
            .vertices()
            .map(|v| Point::new(v.location.x, v.location.y))
            .collect();
        polygon_signed_area(&points).abs()
    }

    #[test]
    fn every_template_reads_back_with_one_block_per_panel_and_closed_outlines() {
        for (name, _) in TEMPLATES {
            let t = template(name).unwrap();
            for allowance in [0.0, 1.0] {
                let drawing = read_back(&to_dxf(&t, allowance));
                assert_eq!(drawing.header.default_drawing_units, Units::Millimeters);
                assert_eq!(drawing.header.drawing_units, DrawingUnits::Metric);
                let blocks: Vec<&Block> = drawing.blocks().collect();
                assert_eq!(blocks.len(), t.panels.len(), "{name}");
                let mut seen: Vec<&str> = blocks.iter().map(|b| b.name.as_str()).collect();
                seen.sort_unstable();
                let expected: Vec<&str> = t.panels.keys().map(String::as_str).collect();
                assert_eq!(seen, expected, "{name}: one block named by each panel");
                for block in blocks {
                    let panel = &t.panels[&block.name];
                    let cut = polylines(block, LAYER_CUT);
                    let sew = polylines(block, LAYER_SEW);
                    assert_eq!(cut.len(), 1, "{name}/{}", block.name);
                    assert!(cut[0].is_closed() && cut[0].vertices().count() >= 3);
                    let sewn_area = panel.area() * MM_PER_CM * MM_PER_CM;
                    if allowance > 0.0 {
                        assert_eq!(sew.len(), 1);
                        assert!(sew[0].is_closed());
                        assert!((area_mm2(sew[0]) - sewn_area).abs() < 0.01 * sewn_area);
                        assert!(
                            area_mm2(cut[0]) > area_mm2(sew[0]),
                            "the cut line is outside"
                        );
                    } else {
                        assert!(sew.is_empty());
                        assert!((area_mm2(cut[0]) - sewn_area).abs() < 0.01 * sewn_area);
                    }
                }
            }
        }
    }

    #[test]
    fn every_piece_is_a_block_with_the_aama_layers() {
        let t = template("tee").unwrap();
        let drawing = read_back(&to_dxf(&t, 1.0));
        for block in drawing.blocks() {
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
        let xs: Vec<f64> = polylines(block, LAYER_SEW)
            .iter()
            .flat_map(|p| p.vertices().map(|v| v.location.x))
            .collect();
        let width = xs.iter().cloned().fold(f64::MIN, f64::max)
            - xs.iter().cloned().fold(f64::MAX, f64::min);
        let expected = t.panels["front"].bounding_box().width() * MM_PER_CM;
        assert!((width - expected).abs() < 1.0, "{width} vs {expected}");
    }

    #[test]
    fn odd_panel_names_become_distinct_safe_block_names() {
        let mut t = template("skirt_2_panels").unwrap();
        let front = t.panels.remove("front").unwrap();
        let back = t.panels.remove("back").unwrap();
        t.panels.insert("a\n  0\nEOF".into(), front);
        t.panels.insert("a___0_EOF".into(), back);
        t.panel_order = None;
        let text = to_dxf(&t, 1.0);
        let drawing = read_back(&text);
        let names: Vec<String> = drawing.blocks().map(|b| b.name.clone()).collect();
        assert_eq!(names, ["a___0_EOF", "a___0_EOF_2"]);
        assert_eq!(
            text.matches("\nEOF\n").count(),
            1,
            "only the real end of file"
        );
    }
}
