//! What a printed or drawn export shows, made once for every format: each laid-out piece as
//! styled paths and texts on the sheet (cm, y up), which the SVG and PDF writers only encode.

use kurbo::{Affine, BezPath, ParamCurve, Point, Rect, Vec2};

use super::layout::{LaidOutPanel, is_drawable, lay_out};
use super::seam::{seam_allowance_outline, usable_seam_allowance};
use super::units::Units;
use crate::panel::Panel;
use crate::pattern::Pattern;
use crate::stitch::StitchSide;

/// Colours that tell neighbouring stitch numbers apart, as `#rrggbb`.
const STITCH_COLOURS: [&str; 10] = [
    "#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4", "#42d4f4", "#f032e6", "#9a6324",
    "#469990", "#808000",
];

/// Black.
pub const BLACK: &str = "#000000";

/// Grey, for the sewing line under a cut line.
pub const GREY: &str = "#808080";

/// Font size (cm) of a piece's name.
const LABEL_SIZE_CM: f64 = 1.2;

/// Font size (cm) of a stitch number.
const NUMBER_SIZE_CM: f64 = 0.9;

/// How far (cm) inside the sewing line a stitch number sits.
const NUMBER_INSET_CM: f64 = 2.0;

/// The colour of stitch `index` as `#rrggbb` (shared by both of its edges).
pub fn stitch_colour(index: usize) -> &'static str {
    STITCH_COLOURS[index % STITCH_COLOURS.len()]
}

/// The red, green and blue bytes of a `#rrggbb` colour (`None` when it is not one).
pub fn colour_bytes(hex: &str) -> Option<[u8; 3]> {
    let digits = hex.strip_prefix('#').filter(|h| h.len() == 6)?;
    let byte = |i: usize| u8::from_str_radix(digits.get(i..i + 2)?, 16).ok();
    Some([byte(0)?, byte(2)?, byte(4)?])
}

/// What an item is, so a writer can name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The cut line (sewing line plus seam allowance).
    CutLine,
    /// The sewing line.
    SewingLine,
    /// The grainline arrow.
    Grainline,
    /// The piece's name.
    Label,
    /// Edge `index` of the piece, with the index of its stitch if it is sewn.
    Edge {
        /// The edge id within the panel.
        index: usize,
        /// The stitch's index in the pattern, if the edge is sewn.
        stitch: Option<usize>,
    },
    /// The number of stitch `stitch` (its index plus one is written).
    StitchNumber {
        /// The stitch's index in the pattern.
        stitch: usize,
    },
}

/// A path or a line of text.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A path in sheet cm.
    Path(BezPath),
    /// Text centred horizontally on `at` (its baseline).
    Text {
        /// Where the text's baseline is centred.
        at: Point,
        /// Font size in cm.
        size: f64,
        /// The text (unescaped).
        text: String,
    },
}

/// How an item is painted: paths are stroked, text is filled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// The colour as `#rrggbb`.
    pub colour: &'static str,
    /// Stroke width in cm.
    pub width: f64,
    /// Dash and gap lengths in cm, if dashed.
    pub dash: Option<[f64; 2]>,
    /// Whether the item is seen; an unseen item only carries its title (a hover target).
    pub visible: bool,
}

impl Style {
    /// A solid stroke.
    pub fn solid(colour: &'static str, width: f64) -> Style {
        Style {
            colour,
            width,
            dash: None,
            visible: true,
        }
    }
}

/// One thing drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// What it is.
    pub role: Role,
    /// Its geometry.
    pub shape: Shape,
    /// How it is painted.
    pub style: Style,
    /// A tooltip, e.g. an edge's length.
    pub title: Option<String>,
}

/// One piece as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceDrawing {
    /// The panel's name.
    pub name: String,
    /// The cut line (or the sewing line without allowance) as a closed polygon on the sheet.
    pub cut: Vec<Point>,
    /// What is drawn, in painting order.
    pub items: Vec<Item>,
}

/// The whole pattern as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    /// The pieces in layout order.
    pub pieces: Vec<PieceDrawing>,
    /// The sheet (cm, y up, from the origin).
    pub extent: Rect,
    /// The seam allowance actually drawn (cm).
    pub seam_allowance_cm: f64,
}

/// Lays out and draws `pattern` with a seam allowance of `seam_allowance_cm` (0: none), lengths
/// in tooltips written in `units`.
pub fn draw(pattern: &Pattern, seam_allowance_cm: f64, units: Units) -> Drawing {
    let allowance = usable_seam_allowance(seam_allowance_cm);
    let (placed, extent) = lay_out(pattern, allowance);
    draw_placed(pattern, &placed, extent, allowance, units)
}

/// Draws `pattern` as already laid out (`placed` on a sheet of `extent`, made for a seam
/// allowance of `seam_allowance_cm`); places naming no drawable panel are left out.
pub fn draw_placed(
    pattern: &Pattern,
    placed: &[LaidOutPanel],
    extent: Rect,
    seam_allowance_cm: f64,
    units: Units,
) -> Drawing {
    let allowance = usable_seam_allowance(seam_allowance_cm);
    let pieces = placed
        .iter()
        .filter_map(|place| {
            let panel = pattern.panels.get(&place.name).filter(|p| is_drawable(p))?;
            let to_sheet = Affine::translate(place.offset);
            Some(draw_piece(
                pattern,
                &place.name,
                panel,
                to_sheet,
                allowance,
                units,
            ))
        })
        .collect();
    Drawing {
        pieces,
        extent,
        seam_allowance_cm: allowance,
    }
}

fn draw_piece(
    pattern: &Pattern,
    name: &str,
    panel: &Panel,
    to_sheet: Affine,
    allowance: f64,
    units: Units,
) -> PieceDrawing {
    let cut: Vec<Point> = seam_allowance_outline(panel, allowance)
        .into_iter()
        .map(|p| to_sheet * p)
        .collect();
    let mut items = Vec::new();
    let item = |role, shape, style| Item {
        role,
        shape,
        style,
        title: None,
    };
    if allowance > 0.0 {
        items.push(item(
            Role::CutLine,
            Shape::Path(polygon_path(&cut)),
            Style::solid(BLACK, 0.05),
        ));
        items.push(item(
            Role::SewingLine,
            Shape::Path(to_sheet * panel.outline()),
            Style {
                dash: Some([0.3, 0.2]),
                ..Style::solid(GREY, 0.04)
            },
        ));
    } else {
        items.push(item(
            Role::SewingLine,
            Shape::Path(to_sheet * panel.outline()),
            Style::solid(BLACK, 0.05),
        ));
    }
    let bbox = panel.bounding_box();
    let centre = bbox.center();
    let half = Vec2::new(0.0, bbox.height() * 0.3);
    let (top, bottom) = (to_sheet * (centre + half), to_sheet * (centre - half));
    let mut grain = BezPath::new();
    grain.move_to(bottom);
    grain.line_to(top);
    grain.move_to(top + Vec2::new(-0.4, -0.8));
    grain.line_to(top);
    grain.line_to(top + Vec2::new(0.4, -0.8));
    items.push(item(
        Role::Grainline,
        Shape::Path(grain),
        Style::solid(BLACK, 0.04),
    ));
    items.push(item(
        Role::Label,
        Shape::Text {
            at: to_sheet * (centre + Vec2::new(0.0, bbox.height() * 0.05)),
            size: LABEL_SIZE_CM,
            text: name.to_string(),
        },
        Style::solid(BLACK, 0.0),
    ));
    let counter_clockwise = panel.signed_area() >= 0.0;
    for index in 0..panel.edges.len() {
        let side = StitchSide::new(name, index);
        let stitch = pattern.stitch_of(&side);
        let edge = panel.edge_path(index);
        let length = units.format_length(panel.edge_length(index));
        let title = match stitch {
            Some((s, found)) => {
                let other = found.sides.iter().find(|o| **o != side).unwrap_or(&side);
                format!(
                    "{name}, edge {index}: {length}; stitch {} to {}, edge {}",
                    s + 1,
                    other.panel,
                    other.edge
                )
            }
            None => format!("{name}, edge {index}: {length}"),
        };
        let style = match stitch {
            Some((s, _)) => Style::solid(stitch_colour(s), 0.12),
            None => Style {
                visible: false,
                ..Style::solid(BLACK, 0.4)
            },
        };
        items.push(Item {
            role: Role::Edge {
                index,
                stitch: stitch.map(|(s, _)| s),
            },
            shape: Shape::Path(to_sheet * edge.clone()),
            style,
            title: Some(title),
        });
        if let Some((s, _)) = stitch {
            let at = to_sheet * edge_midpoint(&edge, counter_clockwise);
            items.push(item(
                Role::StitchNumber { stitch: s },
                Shape::Text {
                    at: at - Vec2::new(0.0, NUMBER_SIZE_CM * 0.35),
                    size: NUMBER_SIZE_CM,
                    text: (s + 1).to_string(),
                },
                Style::solid(stitch_colour(s), 0.0),
            ));
        }
    }
    PieceDrawing {
        name: name.to_string(),
        cut,
        items,
    }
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
    p + inward * NUMBER_INSET_CM
}

/// A closed path through `points`.
pub fn polygon_path(points: &[Point]) -> BezPath {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::template;

    #[test]
    fn every_edge_has_a_length_title_and_stitched_edges_share_a_colour() {
        let t = template("skirt_2_panels").unwrap();
        let drawing = draw(&t, 1.0, Units::Cm);
        let edges: Vec<&Item> = drawing
            .pieces
            .iter()
            .flat_map(|p| &p.items)
            .filter(|i| matches!(i.role, Role::Edge { .. }))
            .collect();
        let total: usize = t.panels.values().map(|p| p.edges.len()).sum();
        assert_eq!(edges.len(), total);
        let front = drawing.pieces.iter().find(|p| p.name == "front").unwrap();
        let first = front
            .items
            .iter()
            .find(|i| matches!(i.role, Role::Edge { index: 0, .. }))
            .unwrap();
        let length = format!("{:.1} cm", t.panels["front"].edge_length(0));
        assert!(first.title.as_ref().unwrap().contains(&length));
        for (s, _) in t.stitches.iter().enumerate() {
            let sides: Vec<&&Item> = edges
                .iter()
                .filter(|i| matches!(i.role, Role::Edge { stitch: Some(k), .. } if k == s))
                .collect();
            assert_eq!(sides.len(), 2, "stitch {s}");
            assert!(
                sides
                    .iter()
                    .all(|i| i.style.colour == stitch_colour(s) && i.style.visible)
            );
        }
    }

    #[test]
    fn colours_are_read_from_hex() {
        assert_eq!(colour_bytes("#e6194b"), Some([0xe6, 0x19, 0x4b]));
        assert_eq!(colour_bytes("e6194b"), None);
        assert_eq!(colour_bytes("#e6194"), None);
    }

    #[test]
    fn no_allowance_draws_the_sewing_line_as_the_cut_line() {
        let t = template("tee").unwrap();
        let drawing = draw(&t, 0.0, Units::Inch);
        for piece in &drawing.pieces {
            assert!(!piece.items.iter().any(|i| i.role == Role::CutLine));
            let sewing = piece
                .items
                .iter()
                .find(|i| i.role == Role::SewingLine)
                .unwrap();
            assert_eq!(sewing.style.colour, BLACK);
        }
        let title = drawing.pieces[0]
            .items
            .iter()
            .find_map(|i| i.title.clone())
            .unwrap();
        assert!(title.contains(" in"), "{title}");
    }
}
