//! SVG export in mm: one `<g>` per panel with its cut line, sewing line, grainline, name and
//! numbered, colour-matched stitch marks.

use std::fmt::Write;

use kurbo::{Affine, BezPath, ParamCurve, Point, Vec2};

use super::layout::lay_out;
use super::seam::seam_allowance_outline;
use crate::pattern::Pattern;

/// Millimetres per cm.
const MM_PER_CM: f64 = 10.0;

/// Colours that tell neighbouring stitch numbers apart.
const STITCH_COLOURS: [&str; 10] = [
    "#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4", "#42d4f4", "#f032e6", "#9a6324",
    "#469990", "#808000",
];

/// The colour of stitch `index` (shared by both of its edges).
pub fn stitch_colour(index: usize) -> &'static str {
    STITCH_COLOURS[index % STITCH_COLOURS.len()]
}

/// The pattern as an SVG document; the seam allowance is `seam_allowance_cm` wide.
pub fn to_svg(pattern: &Pattern, seam_allowance_cm: f64) -> String {
    let (placed, sheet) = lay_out(pattern, seam_allowance_cm);
    let (w, h) = (sheet.width() * MM_PER_CM, sheet.height() * MM_PER_CM);
    let to_sheet = Affine::new([MM_PER_CM, 0.0, 0.0, -MM_PER_CM, 0.0, h]);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.1}mm" height="{h:.1}mm" viewBox="0 0 {w:.1} {h:.1}">"#
    );
    for place in &placed {
        let panel = &pattern.panels[&place.name];
        let transform = to_sheet * Affine::translate(place.offset);
        let name = escape(&place.name);
        let _ = writeln!(out, r#"  <g id="panel-{name}" data-panel="{name}">"#);
        let cut: Vec<Point> = seam_allowance_outline(panel, seam_allowance_cm);
        let _ = writeln!(
            out,
            r#"    <path class="cut-line" d="{}" fill="none" stroke="black" stroke-width="0.5"/>"#,
            (transform * polygon_path(&cut)).to_svg()
        );
        let _ = writeln!(
            out,
            r#"    <path class="sewing-line" d="{}" fill="none" stroke="grey" stroke-width="0.4" stroke-dasharray="3 2"/>"#,
            (transform * panel.outline()).to_svg()
        );
        let bbox = panel.bounding_box();
        let centre = bbox.center();
        let half = Vec2::new(0.0, bbox.height() * 0.3);
        let (top, bottom) = (transform * (centre + half), transform * (centre - half));
        let _ = writeln!(
            out,
            r#"    <path class="grainline" d="M{:.2},{:.2} L{:.2},{:.2} M{:.2},{:.2} l-4,8 M{:.2},{:.2} l4,8" stroke="black" stroke-width="0.4"/>"#,
            top.x, top.y, bottom.x, bottom.y, top.x, top.y, top.x, top.y
        );
        let label = transform * (centre + Vec2::new(0.0, bbox.height() * 0.05));
        let _ = writeln!(
            out,
            r#"    <text class="label" x="{:.2}" y="{:.2}" font-size="12" text-anchor="middle">{name}</text>"#,
            label.x, label.y
        );
        for (s, stitch) in pattern.stitches.iter().enumerate() {
            for side in stitch.sides.iter().filter(|side| side.panel == place.name) {
                if side.edge >= panel.edges.len() {
                    continue;
                }
                let colour = stitch_colour(s);
                let edge = panel.edge_path(side.edge);
                let _ = writeln!(
                    out,
                    r#"    <path class="stitch" data-stitch="{}" d="{}" fill="none" stroke="{colour}" stroke-width="1.2"/>"#,
                    s + 1,
                    (transform * edge.clone()).to_svg()
                );
                let mid = transform * edge_midpoint(&edge, panel.signed_area() >= 0.0);
                let _ = writeln!(
                    out,
                    r#"    <text class="stitch-number" x="{:.2}" y="{:.2}" font-size="9" fill="{colour}" text-anchor="middle">{}</text>"#,
                    mid.x,
                    mid.y,
                    s + 1
                );
            }
        }
        let _ = writeln!(out, "  </g>");
    }
    out.push_str("</svg>\n");
    out
}

/// A point a little inside the panel from the middle of an edge path.
fn edge_midpoint(edge: &BezPath, counter_clockwise: bool) -> Point {
    let segments: Vec<_> = edge.segments().collect();
    let Some(seg) = segments.get(segments.len() / 2) else {
        return Point::ZERO;
    };
    let t = if segments.len() % 2 == 1 { 0.5 } else { 0.0 };
    let (p, q) = (seg.eval(t), seg.eval((t + 0.01).min(1.0)));
    let along = (q - p).normalize();
    let inward = if counter_clockwise {
        Vec2::new(-along.y, along.x)
    } else {
        Vec2::new(along.y, -along.x)
    };
    p + inward * 2.0
}

fn polygon_path(points: &[Point]) -> BezPath {
    let mut path = BezPath::new();
    for (i, p) in points.iter().enumerate() {
        if i == 0 {
            path.move_to(*p);
        } else {
            path.line_to(*p);
        }
    }
    path.close_path();
    path
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{TEMPLATES, template};

    #[test]
    fn every_template_gives_valid_xml_with_one_group_per_panel() {
        for (name, _) in TEMPLATES {
            let t = template(name).unwrap();
            let svg = to_svg(&t, 1.0);
            let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
            let root = doc.root_element();
            assert!(root.attribute("width").unwrap().ends_with("mm"));
            assert!(root.attribute("viewBox").is_some());
            let groups: Vec<_> = root.children().filter(|n| n.has_tag_name("g")).collect();
            assert_eq!(groups.len(), t.panels.len(), "{name}");
            for g in groups {
                let panel = g.attribute("data-panel").unwrap();
                assert!(t.panels.contains_key(panel));
                let class_count = |class: &str| {
                    g.children()
                        .filter(|c| c.attribute("class") == Some(class))
                        .count()
                };
                assert_eq!(class_count("cut-line"), 1);
                assert_eq!(class_count("sewing-line"), 1);
                assert_eq!(class_count("grainline"), 1);
                assert_eq!(class_count("label"), 1);
            }
        }
    }

    #[test]
    fn both_edges_of_a_stitch_share_number_and_colour() {
        let t = template("skirt_2_panels").unwrap();
        let svg = to_svg(&t, 1.0);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let marks: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("data-stitch") == Some("1"))
            .collect();
        assert_eq!(marks.len(), 2);
        assert_eq!(marks[0].attribute("stroke"), marks[1].attribute("stroke"));
        assert_eq!(marks[0].attribute("stroke"), Some(stitch_colour(0)));
    }
}
