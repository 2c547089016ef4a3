//! The tiled PDF read back with `lopdf`: page count and size, skipped blank tiles (counted here
//! by clipping every piece against every tile), page labels, the test square's size in points,
//! and an xref table whose offsets are exact.

use kurbo::{Point, Rect};
use lopdf::content::{Content, Operation};
use lopdf::{Document, Object, ObjectId};
use pattern::Panel;
use pattern::Pattern;
use pattern::export::Units;
use pattern::export::drawing::Shape;
use pattern::export::pdf::{
    MARGIN_CM, OVERLAP_CM, Paper, PdfError, PdfOptions, printed_drawing, to_tiled_pdf,
};
use pattern::templates::template;

const PT_PER_CM: f64 = 72.0 / 2.54;

fn options(paper: Paper, units: Units) -> PdfOptions {
    PdfOptions {
        paper,
        seam_allowance_cm: 1.0,
        units,
    }
}

/// Every in-use xref entry points at `N 0 obj` and `startxref` at the table.
fn check_xref(bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    let tail = text.rsplit("startxref").next().unwrap();
    let start: usize = tail.split_whitespace().next().unwrap().parse().unwrap();
    assert!(bytes[start..].starts_with(b"xref\n0 "));
    let table = String::from_utf8_lossy(&bytes[start..]);
    let mut lines = table.lines().skip(1);
    let count: usize = lines
        .next()
        .unwrap()
        .split(' ')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    for (number, entry) in lines.take(count).enumerate() {
        assert_eq!(entry.len(), 19);
        if entry.ends_with('n') || entry.ends_with("n ") {
            let offset: usize = entry[..10].parse().unwrap();
            let head = format!("{number} 0 obj");
            assert!(
                bytes[offset..].starts_with(head.as_bytes()),
                "object {number}"
            );
        }
    }
}

fn pages(doc: &Document) -> Vec<ObjectId> {
    doc.get_pages().values().copied().collect()
}

fn ops(doc: &Document, page: ObjectId) -> Vec<Operation> {
    Content::decode(&doc.get_page_content(page).unwrap())
        .unwrap()
        .operations
}

fn texts(ops: &[Operation]) -> Vec<String> {
    ops.iter()
        .filter(|o| o.operator == "Tj")
        .filter_map(|o| match &o.operands[0] {
            Object::String(bytes, _) => Some(bytes.iter().map(|&b| b as char).collect()),
            _ => None,
        })
        .collect()
}

fn number(o: &Object) -> f64 {
    match o {
        Object::Integer(i) => *i as f64,
        Object::Real(r) => f64::from(*r),
        other => panic!("not a number: {other:?}"),
    }
}

/// Rectangles (`re`) of a page in points, following `q`, `Q` and scale-and-move `cm`.
fn rects_in_points(ops: &[Operation]) -> Vec<Rect> {
    let mut ctm = [1.0, 0.0, 0.0];
    let mut stack = Vec::new();
    let mut out = Vec::new();
    for op in ops {
        let n: Vec<f64> = op.operands.iter().map(number_or_zero).collect();
        match op.operator.as_str() {
            "q" => stack.push(ctm),
            "Q" => ctm = stack.pop().unwrap(),
            "cm" => {
                ctm = [
                    ctm[0] * n[0],
                    ctm[1] + ctm[0] * n[4],
                    ctm[2] + ctm[0] * n[5],
                ]
            }
            "re" => out.push(Rect::new(
                ctm[1] + ctm[0] * n[0],
                ctm[2] + ctm[0] * n[1],
                ctm[1] + ctm[0] * (n[0] + n[2]),
                ctm[2] + ctm[0] * (n[1] + n[3]),
            )),
            _ => {}
        }
    }
    out
}

fn number_or_zero(o: &Object) -> f64 {
    match o {
        Object::Integer(_) | Object::Real(_) => number(o),
        _ => 0.0,
    }
}

/// The area of `polygon` inside `rect` (Sutherland–Hodgman clipping, then the shoelace formula).
fn clipped_area(polygon: &[Point], rect: Rect) -> f64 {
    let mut poly = polygon.to_vec();
    for (axis, bound, keep_above) in [
        (0, rect.x0, true),
        (0, rect.x1, false),
        (1, rect.y0, true),
        (1, rect.y1, false),
    ] {
        poly = clip(&poly, axis, bound, keep_above);
    }
    let n = poly.len();
    (0..n)
        .map(|i| poly[i].to_vec2().cross(poly[(i + 1) % n].to_vec2()))
        .sum::<f64>()
        .abs()
        / 2.0
}

/// The part of `poly` on one side of the line `x = bound` (axis 0) or `y = bound` (axis 1).
fn clip(poly: &[Point], axis: usize, bound: f64, keep_above: bool) -> Vec<Point> {
    let coord = |p: Point| if axis == 0 { p.x } else { p.y };
    let inside = |p: Point| (coord(p) >= bound) == keep_above || coord(p) == bound;
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let cross = || a.lerp(b, (bound - coord(a)) / (coord(b) - coord(a)));
        match (inside(a), inside(b)) {
            (true, true) => out.push(b),
            (true, false) => out.push(cross()),
            (false, true) => {
                out.push(cross());
                out.push(b);
            }
            (false, false) => {}
        }
    }
    out
}

/// The labels of the tiles that carry ink, worked out here from the paper size, margin and
/// overlap: a tile has ink when a piece covers some of it or a text is anchored in it.
fn inked_tiles(pattern: &Pattern, options: &PdfOptions) -> (usize, usize, Vec<String>) {
    let drawing = printed_drawing(pattern, options);
    let (w, h) = options.paper.size_cm();
    let (tw, th) = (w - 2.0 * MARGIN_CM, h - 2.0 * MARGIN_CM);
    let (sw, sh) = (tw - OVERLAP_CM, th - OVERLAP_CM);
    let sheet = drawing.extent;
    let cols = ((sheet.width() - OVERLAP_CM) / sw).ceil().max(1.0) as usize;
    let rows = ((sheet.height() - OVERLAP_CM) / sh).ceil().max(1.0) as usize;
    let mut labels = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let x0 = sheet.x0 + col as f64 * sw;
            let y1 = sheet.y1 - row as f64 * sh;
            let region = Rect::new(x0, y1 - th, x0 + tw, y1);
            let ink = drawing.pieces.iter().any(|p| {
                clipped_area(&p.cut, region) > 0.0
                    || p.items.iter().any(|i| match &i.shape {
                        Shape::Text { at, .. } => region.contains(*at),
                        Shape::Path(_) => false,
                    })
            });
            if ink {
                let letter = char::from(b'A' + row as u8);
                labels.push(format!("{letter}{}", col + 1));
            }
        }
    }
    (rows, cols, labels)
}

/// Checks a PDF made from `pattern`; returns (bytes, pages).
fn check(pattern: &Pattern, options: &PdfOptions) -> (usize, usize) {
    let bytes = to_tiled_pdf(pattern, options).unwrap();
    assert!(bytes.starts_with(b"%PDF-1.4\n"));
    check_xref(&bytes);
    let doc = Document::load_mem(&bytes).unwrap();
    let ids = pages(&doc);
    let (rows, cols, inked) = inked_tiles(pattern, options);
    assert_eq!(ids.len(), inked.len() + 1, "{options:?}");
    assert!(
        inked.len() < rows * cols || rows * cols == 1,
        "something is skipped"
    );
    let (w, h) = match options.paper {
        Paper::A4 => (595.28, 841.89),
        Paper::Letter => (612.0, 792.0),
    };
    for id in &ids {
        let page = doc.get_dictionary(*id).unwrap();
        let media: Vec<f64> = page
            .get(b"MediaBox")
            .unwrap()
            .as_array()
            .unwrap()
            .iter()
            .map(number)
            .collect();
        assert_eq!(media.len(), 4);
        assert!(media[0] == 0.0 && media[1] == 0.0);
        assert!(
            (media[2] - w).abs() < 0.006 && (media[3] - h).abs() < 0.006,
            "{media:?}"
        );
    }
    let first = ops(&doc, ids[0]);
    let side_pt = options.units.test_square_cm() * PT_PER_CM;
    let squares = rects_in_points(&first)
        .into_iter()
        .filter(|r| (r.width() - side_pt).abs() < 0.01 && (r.height() - side_pt).abs() < 0.01)
        .count();
    assert_eq!(squares, 1, "one test square of {side_pt} pt");
    let square_label = match options.units {
        Units::Cm => "10 cm test square",
        Units::Inch => "4 in test square",
    };
    assert!(texts(&first).iter().any(|t| t == square_label));
    for (id, label) in ids[1..].iter().zip(&inked) {
        let page_texts = texts(&ops(&doc, *id));
        assert!(
            page_texts.iter().any(|t| t == label),
            "{label}: {page_texts:?}"
        );
        let row = (label.as_bytes()[0] - b'A') as usize + 1;
        let col: usize = label[1..].parse().unwrap();
        let place = format!("row {row} of {rows}, column {col} of {cols}");
        assert!(page_texts.contains(&place), "{label}: {page_texts:?}");
    }
    (bytes.len(), ids.len())
}

#[test]
fn real_templates_tile_on_a4_and_letter() {
    for name in ["tee", "jumpsuit"] {
        let t = template(name).unwrap();
        for paper in [Paper::A4, Paper::Letter] {
            let units = if paper == Paper::Letter {
                Units::Inch
            } else {
                Units::Cm
            };
            let started = std::time::Instant::now();
            let made = to_tiled_pdf(&t, &options(paper, units)).unwrap();
            let took = started.elapsed();
            let (size, pages) = check(&t, &options(paper, units));
            assert_eq!(size, made.len(), "the same pattern gives the same file");
            println!(
                "{name} {}: {pages} pages, {size} bytes, made in {took:.2?} (this build)",
                paper.name()
            );
        }
    }
}

#[test]
fn a_tiny_pattern_prints_on_one_page_after_the_overview() {
    let mut pattern = Pattern::default();
    pattern.panels.insert(
        "patch".into(),
        Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(6.0, 0.0),
            Point::new(6.0, 6.0),
            Point::new(0.0, 6.0),
        ]),
    );
    for paper in [Paper::A4, Paper::Letter] {
        let (_, pages) = check(&pattern, &options(paper, Units::Cm));
        assert_eq!(pages, 2);
    }
    let (_, pages) = check(&pattern, &options(Paper::Letter, Units::Inch));
    assert_eq!(pages, 2);
}

#[test]
fn an_empty_pattern_gives_the_overview_alone() {
    let bytes = to_tiled_pdf(&Pattern::default(), &PdfOptions::default()).unwrap();
    check_xref(&bytes);
    assert_eq!(pages(&Document::load_mem(&bytes).unwrap()).len(), 1);
}

#[test]
fn a_pattern_in_the_wrong_units_is_refused_not_printed() {
    let mut t = template("tee").unwrap();
    for panel in t.panels.values_mut() {
        for v in &mut panel.vertices {
            *v = Point::new(v.x * 100.0, v.y * 100.0);
        }
    }
    let err = to_tiled_pdf(&t, &PdfOptions::default()).unwrap_err();
    assert!(matches!(err, PdfError::TooLarge { .. }));
    assert!(err.to_string().contains("more than"), "{err}");
}

#[test]
fn names_from_a_file_stay_text() {
    let mut t = template("skirt_2_panels").unwrap();
    let front = t.panels.remove("front").unwrap();
    t.panels.insert("a) Tj (b\\ é Ω".into(), front);
    t.panel_order = None;
    let bytes = to_tiled_pdf(&t, &PdfOptions::default()).unwrap();
    check_xref(&bytes);
    let doc = Document::load_mem(&bytes).unwrap();
    let all: Vec<String> = pages(&doc)
        .into_iter()
        .flat_map(|id| texts(&ops(&doc, id)))
        .collect();
    assert!(all.iter().any(|t| t == "a) Tj (b\\ \u{e9} ?"), "{all:?}");
}

#[test]
fn broken_stitches_and_panels_are_left_out_of_every_export() {
    use pattern::export::dxf::to_dxf;
    use pattern::export::svg::{SvgOptions, to_svg};
    use pattern::{Stitch, StitchSide};
    let mut t = template("tee").unwrap();
    t.stitches.push(Stitch::new(
        StitchSide::new("front", 99),
        StitchSide::new("nowhere", 0),
    ));
    t.panels.get_mut("back").unwrap().edges[0].endpoints[0] = 1000;
    let bytes = to_tiled_pdf(&t, &PdfOptions::default()).unwrap();
    check_xref(&bytes);
    let doc = Document::load_mem(&bytes).unwrap();
    let all: Vec<String> = pages(&doc)
        .into_iter()
        .flat_map(|id| texts(&ops(&doc, id)))
        .collect();
    assert!(all.iter().any(|t| t == "front") && !all.iter().any(|t| t == "back"));
    let svg = to_svg(&t, &SvgOptions::default());
    assert!(svg.contains(r#"data-panel="front""#) && !svg.contains(r#"data-panel="back""#));
    let dxf = to_dxf(&t, 1.0);
    assert!(dxf.contains("Piece Name: front") && !dxf.contains("Piece Name: back"));
}
