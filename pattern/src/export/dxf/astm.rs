//! DXF-ASTM (ASTM D6673-10): one BLOCK per piece on layer 1, inserted side by side as the
//! editor lays them out, in mm. ASTM numbers its layers, and these are written:
//! - 1: the piece boundary (the cut line; the sewing line when there is no seam allowance) as a
//!   closed polyline, and the piece system text (`Piece Name:`, `Size:`, `Quantity:`);
//! - 2 and 3: a point on every vertex of the layer-1 and layer-14 polylines, turn points (panel
//!   corners) on 2 and curve points (inside a flattened curve) on 3;
//! - 4: a slit notch at both ends of every stitched edge, a point on the boundary whose angle
//!   (group 50, degrees) points into the piece;
//! - 7: the grainline;
//! - 14: the sew line, when there is a seam allowance;
//! - 15: annotation text, the stitch numbers where the editor and the PDF write them;
//! - 84 and 87: the quality validation curves of layers 1 and 14 (the same polylines).
//!
//! Outside the blocks, the style system text (`Style Name:`, `Sample Size:`, `Units:`) sits on
//! layer 1 below the sheet. Layer 0 is not used. Like the AAMA export this is R12 with no TABLES
//! section, which Gerber's reader needs; text is 7-bit ASCII.

use kurbo::{BezPath, ParamCurve, PathEl, PathSeg, Point, Vec2};

use super::codes::DxfText;
use super::{ascii_line, block_names};
use crate::export::drawing::{PieceDrawing, Role, Shape, draw_placed};
use crate::export::layout::lay_out;
use crate::export::seam::{OutlinePoint, seam_allowance_points, usable_seam_allowance};
use crate::export::units::Units;
use crate::panel::Panel;
use crate::pattern::Pattern;

/// The piece boundary and the piece and style system text.
pub const LAYER_BOUNDARY: &str = "1";
/// Turn points of the boundary and the sew line.
pub const LAYER_TURN_POINTS: &str = "2";
/// Curve points of the boundary and the sew line.
pub const LAYER_CURVE_POINTS: &str = "3";
/// Slit notches.
pub const LAYER_NOTCHES: &str = "4";
/// The grainline.
pub const LAYER_GRAIN: &str = "7";
/// The sew line.
pub const LAYER_SEW: &str = "14";
/// Annotation text.
pub const LAYER_ANNOTATION: &str = "15";
/// The boundary's quality validation curve.
pub const LAYER_BOUNDARY_QUALITY: &str = "84";
/// The sew line's quality validation curve.
pub const LAYER_SEW_QUALITY: &str = "87";

/// The size every piece is written in: a pattern made from one garment is not graded.
pub const SAMPLE_SIZE: &str = "ONE";

/// Line spacing (cm) of stacked text.
const LINE_SPACING_CM: f64 = 1.5;

/// How far (cm) below the sheet the style system text starts.
const STYLE_TEXT_BELOW_CM: f64 = 3.0;

/// Two notches closer than this (cm) with the same direction are one.
const SAME_NOTCH_CM: f64 = 1e-6;

/// The curve parameter step over which an edge's direction at its ends is measured.
const TANGENT_STEP: f64 = 1e-4;

/// What a DXF-ASTM export is made with.
#[derive(Clone, Debug, PartialEq)]
pub struct AstmOptions {
    /// The seam allowance in cm (0 for none).
    pub seam_allowance_cm: f64,
    /// The style's name, written as `Style Name:` (made 7-bit ASCII).
    pub style_name: String,
}

impl Default for AstmOptions {
    fn default() -> AstmOptions {
        AstmOptions {
            seam_allowance_cm: crate::export::DEFAULT_SEAM_ALLOWANCE_CM,
            style_name: "pattern".to_string(),
        }
    }
}

/// A slit notch: where it is on the boundary and which way it cuts into the piece.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Notch {
    /// On the boundary, in panel coordinates (cm).
    pub at: Point,
    /// The direction into the piece, in degrees counter-clockwise from +x.
    pub angle_deg: f64,
}

/// The pattern as DXF-ASTM text; block names are the panel names made safe for R12
/// (see [`block_names`]).
pub fn to_astm_dxf(pattern: &Pattern, options: &AstmOptions) -> String {
    let allowance = usable_seam_allowance(options.seam_allowance_cm);
    let (placed, extent) = lay_out(pattern, allowance);
    let drawing = draw_placed(pattern, &placed, extent, allowance, Units::Cm);
    let names = block_names(placed.iter().map(|p| p.name.as_str()));
    let mut out = DxfText::default();
    out.header();
    out.begin_section("BLOCKS");
    for (place, name) in placed.iter().zip(&names) {
        let (Some(panel), Some(piece)) = (
            pattern.panels.get(&place.name),
            drawing.pieces.iter().find(|p| p.name == place.name),
        ) else {
            continue;
        };
        out.begin_block(name, LAYER_BOUNDARY);
        let names = [place.name.as_str(), name.as_str()];
        write_piece(
            &mut out,
            pattern,
            names,
            panel,
            piece,
            place.offset,
            allowance,
        );
        out.end_block(LAYER_BOUNDARY);
    }
    out.end_section();
    out.begin_section("ENTITIES");
    let style_text = [
        format!("Style Name: {}", ascii_line(&options.style_name)),
        format!("Sample Size: {SAMPLE_SIZE}"),
        "Units: METRIC".to_string(),
    ];
    let below = Point::new(extent.x0, extent.y0 - STYLE_TEXT_BELOW_CM);
    write_lines(&mut out, LAYER_BOUNDARY, below, &style_text);
    for (place, name) in placed.iter().zip(&names) {
        out.insert(name, LAYER_BOUNDARY, place.offset.to_point());
    }
    out.end_section();
    out.end_of_file();
    out.finish()
}

/// One piece's entities in panel coordinates: `names` are the panel's name in the pattern and its
/// block name, and `offset` takes the drawing's sheet positions back to the panel.
fn write_piece(
    out: &mut DxfText,
    pattern: &Pattern,
    [panel_name, block_name]: [&str; 2],
    panel: &Panel,
    piece: &PieceDrawing,
    offset: Vec2,
    allowance: f64,
) {
    let boundary = seam_allowance_points(panel, allowance);
    outline(out, LAYER_BOUNDARY, LAYER_BOUNDARY_QUALITY, &boundary);
    if allowance > 0.0 {
        let sew = seam_allowance_points(panel, 0.0);
        outline(out, LAYER_SEW, LAYER_SEW_QUALITY, &sew);
    }
    let cut: Vec<Point> = boundary.iter().map(|p| p.at).collect();
    for notch in notches(pattern, panel_name, panel, &cut, allowance) {
        out.point_entity(LAYER_NOTCHES, notch.at, Some(notch.angle_deg));
    }
    let mut label_at = panel.bounding_box().center();
    for item in &piece.items {
        match (&item.role, &item.shape) {
            (Role::Grainline, Shape::Path(path)) => {
                if let Some((bottom, top)) = first_line(path) {
                    out.line(LAYER_GRAIN, bottom - offset, top - offset);
                }
            }
            (Role::Label, Shape::Text { at, .. }) => label_at = *at - offset,
            (Role::StitchNumber { .. }, Shape::Text { at, text, .. }) => {
                out.text(LAYER_ANNOTATION, *at - offset, &ascii_line(text));
            }
            _ => {}
        }
    }
    let piece_text = [
        format!("Piece Name: {block_name}"),
        format!("Size: {SAMPLE_SIZE}"),
        "Quantity: 1".to_string(),
    ];
    write_lines(out, LAYER_BOUNDARY, label_at, &piece_text);
}

/// A closed outline on `layer`, its turn and curve points, and its quality curve on `quality`.
fn outline(out: &mut DxfText, layer: &str, quality: &str, points: &[OutlinePoint]) {
    let at: Vec<Point> = points.iter().map(|p| p.at).collect();
    out.closed_polyline(layer, &at);
    for p in points {
        let points_layer = if p.turn {
            LAYER_TURN_POINTS
        } else {
            LAYER_CURVE_POINTS
        };
        out.point_entity(points_layer, p.at, None);
    }
    out.closed_polyline(quality, &at);
}

/// Lines of text stacked downwards from `top`.
fn write_lines(out: &mut DxfText, layer: &str, top: Point, lines: &[String]) {
    for (i, line) in lines.iter().enumerate() {
        let at = top - Vec2::new(0.0, LINE_SPACING_CM * i as f64);
        out.text(layer, at, line);
    }
}

/// The first straight piece of a path (the grainline's shaft).
fn first_line(path: &BezPath) -> Option<(Point, Point)> {
    match path.elements() {
        [PathEl::MoveTo(a), PathEl::LineTo(b), ..] => Some((*a, *b)),
        _ => None,
    }
}

/// The slit notches of panel `name`: one at each end of each stitched edge, where the line
/// square to the edge through its end leaves the piece's `boundary` (its cut line for a seam
/// allowance of `allowance` cm: that far outside the sewing line at a convex corner, further at
/// a reflex one), cutting inwards square to the edge.
pub fn notches(
    pattern: &Pattern,
    name: &str,
    panel: &Panel,
    boundary: &[Point],
    allowance: f64,
) -> Vec<Notch> {
    let inward_sign = if panel.signed_area() >= 0.0 {
        1.0
    } else {
        -1.0
    };
    let mut found: Vec<Notch> = Vec::new();
    let sides = pattern
        .stitches
        .iter()
        .flat_map(|s| s.sides.iter())
        .filter(|side| side.panel == name && side.edge < panel.edges.len());
    for side in sides {
        let path = panel.edge_path(side.edge);
        let segments: Vec<PathSeg> = path.segments().collect();
        let (Some(first), Some(last)) = (segments.first(), segments.last()) else {
            continue;
        };
        let ends = [
            (first.eval(0.0), first.eval(TANGENT_STEP) - first.eval(0.0)),
            (
                last.eval(1.0),
                last.eval(1.0) - last.eval(1.0 - TANGENT_STEP),
            ),
        ];
        for (end, tangent) in ends {
            if tangent.hypot() < 1e-12 {
                continue;
            }
            let along = tangent.normalize();
            let inward = Vec2::new(-along.y, along.x) * inward_sign;
            let notch = Notch {
                at: exit_point(boundary, end, -inward).unwrap_or(end - inward * allowance),
                angle_deg: inward.y.atan2(inward.x).to_degrees(),
            };
            let repeated = found.iter().any(|n| {
                (n.at - notch.at).hypot() < SAME_NOTCH_CM
                    && (n.angle_deg - notch.angle_deg).abs() < 1e-6
            });
            if !repeated {
                found.push(notch);
            }
        }
    }
    found
}

/// Where the ray from `from` (inside the closed polygon `points`) along `direction` first
/// leaves it (`None` when it crosses no edge).
fn exit_point(points: &[Point], from: Point, direction: Vec2) -> Option<Point> {
    let n = points.len();
    (0..n)
        .filter_map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            let edge = b - a;
            let denominator = direction.cross(edge);
            if denominator.abs() < 1e-12 {
                return None;
            }
            let t = (a - from).cross(edge) / denominator;
            let s = (a - from).cross(direction) / denominator;
            (t > 1e-9 && (0.0..=1.0).contains(&s)).then_some(t)
        })
        .min_by(f64::total_cmp)
        .map(|t| from + direction * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::dxf::codes::MM_PER_CM;
    use crate::export::dxf::read_back::{polylines, read_back};
    use crate::geometry::polygon_signed_area;
    use crate::templates::{TEMPLATES, template};
    use ::dxf::Block;
    use ::dxf::entities::{Entity, EntityType, Polyline};

    fn on<'a>(block: &'a Block, layer: &str) -> Vec<&'a Entity> {
        block
            .entities
            .iter()
            .filter(|e| e.common.layer == layer)
            .collect()
    }

    /// The polylines of `block` on `layer`, their vertices in cm.
    fn outlines(block: &Block, layer: &str) -> Vec<Vec<Point>> {
        polylines(block, layer)
            .into_iter()
            .map(vertices_cm)
            .collect()
    }

    fn vertices_cm(p: &Polyline) -> Vec<Point> {
        p.vertices()
            .map(|v| Point::new(v.location.x / MM_PER_CM, v.location.y / MM_PER_CM))
            .collect()
    }

    fn texts(entities: &[&Entity]) -> Vec<String> {
        entities
            .iter()
            .filter_map(|e| match &e.specific {
                EntityType::Text(t) => Some(t.value.clone()),
                _ => None,
            })
            .collect()
    }

    fn point_count(block: &Block, layer: &str) -> usize {
        on(block, layer)
            .iter()
            .filter(|e| matches!(e.specific, EntityType::ModelPoint(_)))
            .count()
    }

    fn stitched_edges(pattern: &Pattern, name: &str) -> usize {
        pattern
            .stitches
            .iter()
            .flat_map(|s| s.sides.iter())
            .filter(|s| s.panel == name)
            .count()
    }

    #[test]
    fn every_template_is_one_block_per_piece_on_the_astm_layers() {
        for (template_name, _) in TEMPLATES {
            let t = template(template_name).unwrap();
            let text = to_astm_dxf(&t, &AstmOptions::default());
            let drawing = read_back(&text);
            let blocks: Vec<&Block> = drawing.blocks().collect();
            assert_eq!(blocks.len(), t.panels.len(), "{template_name}");
            for block in blocks {
                let panel = &t.panels[&block.name];
                let what = format!("{template_name}/{}", block.name);
                assert_eq!(block.layer, LAYER_BOUNDARY, "{what}");
                assert!(
                    block.entities.iter().all(|e| e.common.layer != "0"),
                    "{what}: layer 0 is not used"
                );
                let boundary = outlines(block, LAYER_BOUNDARY);
                let sew = outlines(block, LAYER_SEW);
                assert_eq!((boundary.len(), sew.len()), (1, 1), "{what}");
                let sewn = panel.area();
                assert!((polygon_signed_area(&sew[0]).abs() - sewn).abs() < 0.01 * sewn);
                assert!(polygon_signed_area(&boundary[0]).abs() > sewn, "{what}");
                for (layer, copy_of) in [
                    (LAYER_BOUNDARY_QUALITY, &boundary[0]),
                    (LAYER_SEW_QUALITY, &sew[0]),
                ] {
                    let quality = outlines(block, layer);
                    assert_eq!(quality, vec![copy_of.clone()], "{what}: layer {layer}");
                }
                let vertices = boundary[0].len() + sew[0].len();
                let turns = point_count(block, LAYER_TURN_POINTS);
                let curves = point_count(block, LAYER_CURVE_POINTS);
                assert_eq!(turns + curves, vertices, "{what}: a point on every vertex");
                assert!(
                    turns >= 2 * panel.edges.len(),
                    "{what}: {turns} turn points"
                );
                assert_eq!(on(block, LAYER_GRAIN).len(), 1, "{what}");
                let piece_text = texts(&on(block, LAYER_BOUNDARY));
                assert_eq!(
                    piece_text,
                    [
                        format!("Piece Name: {}", block.name),
                        format!("Size: {SAMPLE_SIZE}"),
                        "Quantity: 1".to_string()
                    ],
                    "{what}"
                );
                let numbers = texts(&on(block, LAYER_ANNOTATION));
                assert_eq!(numbers.len(), stitched_edges(&t, &block.name), "{what}");
                let notches: Vec<Notch> = on(block, LAYER_NOTCHES)
                    .iter()
                    .filter_map(|e| match &e.specific {
                        EntityType::ModelPoint(p) => Some(Notch {
                            at: Point::new(p.location.x / MM_PER_CM, p.location.y / MM_PER_CM),
                            angle_deg: p.angle,
                        }),
                        _ => None,
                    })
                    .collect();
                assert!(
                    notches.len() <= 2 * stitched_edges(&t, &block.name),
                    "{what}"
                );
                let allowance = AstmOptions::default().seam_allowance_cm;
                for side in t.stitches.iter().flat_map(|s| &s.sides) {
                    if side.panel == block.name {
                        let (start, end) = panel.edge_points(side.edge);
                        for stitch_end in [start, end] {
                            assert!(
                                notched(&notches, stitch_end, allowance),
                                "{what}: edge {} is notched at both ends",
                                side.edge
                            );
                        }
                    }
                }
            }
            let style: Vec<&Entity> = drawing.entities().collect();
            assert_eq!(
                texts(&style),
                [
                    "Style Name: pattern",
                    &format!("Sample Size: {SAMPLE_SIZE}"),
                    "Units: METRIC"
                ]
            );
            let inserts = style
                .iter()
                .filter(|e| matches!(e.specific, EntityType::Insert(_)))
                .count();
            assert_eq!(inserts, t.panels.len());
        }
    }

    #[test]
    fn notches_sit_on_the_cut_line_square_to_a_stitch_end_and_point_into_the_piece() {
        let t = template("tee").unwrap();
        let allowance = 1.0;
        for (name, panel) in &t.panels {
            let cut: Vec<Point> = seam_allowance_points(panel, allowance)
                .into_iter()
                .map(|p| p.at)
                .collect();
            let cut_path = crate::export::drawing::polygon_path(&cut);
            let found = notches(&t, name, panel, &cut, allowance);
            assert!(!found.is_empty() && found.len() <= 2 * stitched_edges(&t, name));
            for notch in &found {
                let step = Vec2::from_angle(notch.angle_deg.to_radians()) * (allowance / 2.0);
                assert!(
                    kurbo::Shape::contains(&cut_path, notch.at + step),
                    "{name}: {notch:?} cuts into the piece"
                );
                assert!(
                    !kurbo::Shape::contains(&cut_path, notch.at - step),
                    "{name}: {notch:?} is on the cut line"
                );
            }
            for side in t.stitches.iter().flat_map(|s| &s.sides) {
                if side.panel == *name {
                    let (start, end) = panel.edge_points(side.edge);
                    assert!(notched(&found, start, allowance), "{name} {}", side.edge);
                    assert!(notched(&found, end, allowance), "{name} {}", side.edge);
                }
            }
        }
    }

    /// Whether a notch's slit, at least `allowance` long, points at `stitch_end`.
    fn notched(notches: &[Notch], stitch_end: Point, allowance: f64) -> bool {
        notches.iter().any(|n| {
            let along = Vec2::from_angle(n.angle_deg.to_radians());
            let to_end = stitch_end - n.at;
            along.cross(to_end).abs() < 1e-3 && along.dot(to_end) > allowance - 1e-3
        })
    }

    #[test]
    fn no_allowance_puts_the_boundary_on_the_sewing_line_and_writes_no_sew_line() {
        let t = template("skirt_2_panels").unwrap();
        let options = AstmOptions {
            seam_allowance_cm: 0.0,
            style_name: "Röck\nEOF".to_string(),
        };
        let text = to_astm_dxf(&t, &options);
        assert_eq!(
            text.matches("\nEOF\n").count(),
            1,
            "only the real end of file"
        );
        let drawing = read_back(&text);
        for block in drawing.blocks() {
            let panel = &t.panels[&block.name];
            let boundary = &outlines(block, LAYER_BOUNDARY)[0];
            let area = polygon_signed_area(boundary).abs();
            assert!((area - panel.area()).abs() < 0.01 * panel.area());
            assert!(on(block, LAYER_SEW).is_empty() && on(block, LAYER_SEW_QUALITY).is_empty());
        }
        let style: Vec<&Entity> = drawing.entities().collect();
        assert_eq!(texts(&style)[0], "Style Name: R_ck_EOF");
    }
}
