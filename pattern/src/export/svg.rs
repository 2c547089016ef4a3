//! SVG export, true to scale: the viewBox is in cm and the document's width and height are in
//! cm or inches; one `<g>` per piece with its cut line, sewing line, grainline, name, and every
//! edge with its length as a `<title>` tooltip (sewn edges coloured and numbered by stitch).

use std::fmt::Write;

use kurbo::{Affine, BezPath, PathEl, Point};

pub use super::drawing::stitch_colour;
use super::drawing::{Drawing, Item, Role, Shape, draw};
use super::seam::DEFAULT_SEAM_ALLOWANCE_CM;
use super::units::Units;
use crate::pattern::Pattern;

/// What the SVG shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SvgOptions {
    /// Seam allowance in cm; 0 draws the sewing line only.
    pub seam_allowance_cm: f64,
    /// The unit of the document's width and height and of the edge lengths.
    pub units: Units,
}

impl Default for SvgOptions {
    fn default() -> SvgOptions {
        SvgOptions {
            seam_allowance_cm: DEFAULT_SEAM_ALLOWANCE_CM,
            units: Units::Cm,
        }
    }
}

/// The pattern as an SVG document.
pub fn to_svg(pattern: &Pattern, options: &SvgOptions) -> String {
    drawing_to_svg(
        &draw(pattern, options.seam_allowance_cm, options.units),
        options.units,
    )
}

/// An already made drawing as an SVG document whose width and height are in `units`.
pub fn drawing_to_svg(drawing: &Drawing, units: Units) -> String {
    let (w, h) = (drawing.extent.width(), drawing.extent.height());
    let flip = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, h]);
    let per_unit = units.cm_per_unit();
    let symbol = units.symbol();
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.3}{symbol}" height="{:.3}{symbol}" viewBox="0 0 {w:.3} {h:.3}">"#,
        w / per_unit,
        h / per_unit,
    );
    for piece in &drawing.pieces {
        let name = escape(&piece.name);
        let _ = writeln!(
            out,
            r#"  <g id="panel-{}" class="panel" data-panel="{name}">"#,
            id_safe(&piece.name)
        );
        let _ = writeln!(out, "    <title>{name}</title>");
        for item in &piece.items {
            write_item(&mut out, item, flip);
        }
        let _ = writeln!(out, "  </g>");
    }
    out.push_str("</svg>\n");
    out
}

fn write_item(out: &mut String, item: &Item, flip: Affine) {
    let style = &item.style;
    let colour = style.colour;
    let (class, data) = match item.role {
        Role::CutLine => ("cut-line", String::new()),
        Role::SewingLine => ("sewing-line", String::new()),
        Role::Grainline => ("grainline", String::new()),
        Role::Label => ("label", String::new()),
        Role::Edge {
            index,
            stitch: Some(s),
        } => (
            "stitch",
            format!(r#" data-edge="{index}" data-stitch="{}""#, s + 1),
        ),
        Role::Edge {
            index,
            stitch: None,
        } => ("edge", format!(r#" data-edge="{index}""#)),
        Role::StitchNumber { stitch } => {
            ("stitch-number", format!(r#" data-stitch="{}""#, stitch + 1))
        }
    };
    let title = item
        .title
        .as_ref()
        .map(|t| format!("<title>{}</title>", escape(t)));
    match &item.shape {
        Shape::Path(path) => {
            let mut attributes = format!(
                r#"class="{class}"{data} d="{}" fill="none" stroke="{colour}" stroke-width="{:.3}""#,
                path_data(&(flip * path.clone())),
                style.width
            );
            if let Some([dash, gap]) = style.dash {
                let _ = write!(attributes, r#" stroke-dasharray="{dash:.3} {gap:.3}""#);
            }
            if !style.visible {
                attributes.push_str(r#" stroke-opacity="0" pointer-events="stroke""#);
            }
            let _ = match title {
                Some(title) => writeln!(out, "    <path {attributes}>{title}</path>"),
                None => writeln!(out, "    <path {attributes}/>"),
            };
        }
        Shape::Text { at, size, text } => {
            let at = flip * *at;
            let _ = writeln!(
                out,
                r#"    <text class="{class}"{data} x="{:.3}" y="{:.3}" font-size="{size:.3}" font-family="Helvetica, Arial, sans-serif" text-anchor="middle" fill="{colour}">{}{}</text>"#,
                at.x,
                at.y,
                title.unwrap_or_default(),
                escape(text)
            );
        }
    }
}

/// SVG path data with 3 decimals (10 µm in cm).
fn path_data(path: &BezPath) -> String {
    let mut d = String::new();
    let mut put = |cmd: char, points: &[Point]| {
        d.push(cmd);
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                d.push(' ');
            }
            let _ = write!(d, "{:.3},{:.3}", p.x, p.y);
        }
    };
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => put('M', &[p]),
            PathEl::LineTo(p) => put('L', &[p]),
            PathEl::QuadTo(a, b) => put('Q', &[a, b]),
            PathEl::CurveTo(a, b, c) => put('C', &[a, b, c]),
            PathEl::ClosePath => put('Z', &[]),
        }
    }
    d
}

/// Text safe inside XML content and attribute values.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// A name reduced to the characters an XML id may hold everywhere.
fn id_safe(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{TEMPLATES, template};

    fn parse(svg: &str) -> roxmltree::Document<'_> {
        roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("{e}\n{svg}"))
    }

    #[test]
    fn every_template_gives_valid_xml_with_one_group_per_panel() {
        for (name, _) in TEMPLATES {
            let t = template(name).unwrap();
            let svg = to_svg(&t, &SvgOptions::default());
            let doc = parse(&svg);
            let root = doc.root_element();
            assert!(root.attribute("width").unwrap().ends_with("cm"));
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
                assert_eq!(
                    class_count("edge") + class_count("stitch"),
                    t.panels[panel].edges.len()
                );
            }
        }
    }

    #[test]
    fn the_view_box_is_in_cm_and_the_size_in_the_chosen_unit() {
        let t = template("tee").unwrap();
        let cm = to_svg(&t, &SvgOptions::default());
        let inch = to_svg(
            &t,
            &SvgOptions {
                units: Units::Inch,
                ..SvgOptions::default()
            },
        );
        let (cm, inch) = (parse(&cm), parse(&inch));
        let number = |doc: &roxmltree::Document, attr: &str, suffix: &str| -> f64 {
            let v = doc.root_element().attribute(attr).unwrap();
            v.strip_suffix(suffix).unwrap().parse().unwrap()
        };
        let view_box: Vec<f64> = cm
            .root_element()
            .attribute("viewBox")
            .unwrap()
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        assert!((number(&cm, "width", "cm") - view_box[2]).abs() < 1e-3);
        assert!((number(&inch, "height", "in") * 2.54 - view_box[3]).abs() < 1e-2);
        let front = t.panels["front"].bounding_box();
        assert!(view_box[2] > front.width() && view_box[3] > front.height());
    }

    #[test]
    fn both_edges_of_a_stitch_share_number_colour_and_a_length_tooltip() {
        let t = template("skirt_2_panels").unwrap();
        let svg = to_svg(&t, &SvgOptions::default());
        let doc = parse(&svg);
        let marks: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("stitch"))
            .filter(|n| n.attribute("data-stitch") == Some("1"))
            .collect();
        assert_eq!(marks.len(), 2);
        let colour = stitch_colour(0);
        for mark in &marks {
            assert_eq!(mark.attribute("stroke"), Some(colour));
            let title = mark.children().find(|c| c.has_tag_name("title")).unwrap();
            assert!(title.text().unwrap().contains(" cm; stitch 1 to "));
        }
        let numbers: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("stitch-number"))
            .filter(|n| n.text() == Some("1"))
            .collect();
        assert_eq!(numbers.len(), 2);
        assert!(numbers.iter().all(|n| n.attribute("fill") == Some(colour)));
    }

    #[test]
    fn without_allowance_there_is_no_cut_line() {
        let t = template("tee").unwrap();
        let options = SvgOptions {
            seam_allowance_cm: 0.0,
            units: Units::Cm,
        };
        let svg = to_svg(&t, &options);
        let doc = parse(&svg);
        assert!(
            !doc.descendants()
                .any(|n| n.attribute("class") == Some("cut-line"))
        );
        assert!(
            doc.descendants()
                .any(|n| n.attribute("class") == Some("sewing-line"))
        );
    }

    #[test]
    fn panel_names_never_become_markup() {
        let mut t = template("skirt_2_panels").unwrap();
        let evil = "<script>alert('x')</script>&\"";
        let front = t.panels.remove("front").unwrap();
        t.panels.insert(evil.to_string(), front);
        for stitch in &mut t.stitches {
            for side in &mut stitch.sides {
                if side.panel == "front" {
                    side.panel = evil.to_string();
                }
            }
        }
        t.panel_order = None;
        let svg = to_svg(&t, &SvgOptions::default());
        let doc = parse(&svg);
        assert!(!doc.descendants().any(|n| n.has_tag_name("script")));
        let group = doc
            .descendants()
            .find(|n| n.attribute("data-panel") == Some(evil))
            .unwrap();
        assert!(
            group
                .attribute("id")
                .unwrap()
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        );
        let label = group
            .children()
            .find(|n| n.attribute("class") == Some("label"))
            .unwrap();
        assert_eq!(label.text(), Some(evil));
    }
}
