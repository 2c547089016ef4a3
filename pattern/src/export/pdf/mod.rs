//! Tiled PDF for home printing: the laid-out pattern at 1:1 across A4 or US Letter pages that
//! overlap a little, with an overview page first. Written by a small PDF 1.4 writer (vector
//! paths, the standard Helvetica font, deflated streams), all in memory.

mod content;
mod fit;
mod overview;
mod paper;
mod tile_page;
mod tiles;
mod writer;

use kurbo::Size;

use crate::export::drawing::{Drawing, draw_placed};
use crate::export::seam::{DEFAULT_SEAM_ALLOWANCE_CM, usable_seam_allowance};
use crate::export::units::Units;
use crate::pattern::Pattern;
use fit::fewest_pages_layout;
use overview::overview_page;
use tile_page::{PageNumber, tile_page};
use writer::{PdfWriter, pdf_string};

pub use paper::{PT_PER_CM, Paper};
pub use tiles::{Tile, TileGrid, has_ink};

/// The unprinted margin (cm) around every page's frame.
pub const MARGIN_CM: f64 = 1.0;

/// How far (cm) neighbouring pages overlap.
pub const OVERLAP_CM: f64 = 1.5;

/// The most tile pages one file may have (about 12 m² of A4).
pub const MAX_TILES: usize = 400;

/// What the PDF holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdfOptions {
    /// The printer paper.
    pub paper: Paper,
    /// Seam allowance in cm; 0 prints the sewing line only.
    pub seam_allowance_cm: f64,
    /// The unit of the test square and of lengths written on the pages.
    pub units: Units,
}

impl Default for PdfOptions {
    fn default() -> PdfOptions {
        PdfOptions {
            paper: Paper::A4,
            seam_allowance_cm: DEFAULT_SEAM_ALLOWANCE_CM,
            units: Units::Cm,
        }
    }
}

/// Why no PDF was made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PdfError {
    /// The layout needs more pages than [`MAX_TILES`].
    #[error(
        "the pattern's layout is {width_cm:.0} × {height_cm:.0} cm: more than {MAX_TILES} pages to print; check its units"
    )]
    TooLarge {
        /// The layout's width in cm.
        width_cm: f64,
        /// The layout's height in cm.
        height_cm: f64,
    },
}

/// The drawing the PDF prints: the pattern laid out in rows as wide as the number of page
/// columns that prints the fewest pages.
pub fn printed_drawing(pattern: &Pattern, options: &PdfOptions) -> Drawing {
    let allowance = usable_seam_allowance(options.seam_allowance_cm);
    let (placed, extent) = fewest_pages_layout(
        pattern,
        allowance,
        tile_size(options.paper),
        OVERLAP_CM,
        MAX_TILES,
    );
    draw_placed(pattern, &placed, extent, allowance, options.units)
}

/// How `drawing` is cut into pages of `paper`: the grid, and the tiles that get a page (those
/// with ink), row by row.
pub fn page_plan(drawing: &Drawing, paper: Paper) -> Result<(TileGrid, Vec<Tile>), PdfError> {
    let grid = TileGrid::covering(drawing.extent, tile_size(paper), OVERLAP_CM, MAX_TILES).ok_or(
        PdfError::TooLarge {
            width_cm: drawing.extent.width(),
            height_cm: drawing.extent.height(),
        },
    )?;
    let printed = grid
        .tiles()
        .filter(|t| has_ink(drawing, grid.region(*t)))
        .collect();
    Ok((grid, printed))
}

/// The pattern as a tiled PDF: an overview page, then one page per tile with ink.
pub fn to_tiled_pdf(pattern: &Pattern, options: &PdfOptions) -> Result<Vec<u8>, PdfError> {
    let drawing = printed_drawing(pattern, options);
    let (grid, printed) = page_plan(&drawing, options.paper)?;
    let count = printed.len() + 1;
    let mut pages = vec![overview_page(
        &drawing,
        &grid,
        &printed,
        options.paper,
        options.units,
    )];
    for (i, tile) in printed.iter().enumerate() {
        let page = PageNumber {
            number: i + 2,
            count,
        };
        pages.push(tile_page(&drawing, &grid, *tile, options.paper, page));
    }
    let contents: Vec<Vec<u8>> = pages.into_iter().map(|p| p.into_bytes()).collect();
    Ok(write_document(&contents, options.paper))
}

/// The sheet area (cm) one page of `paper` prints: the paper less its margins.
fn tile_size(paper: Paper) -> Size {
    let (w, h) = paper.size_cm();
    Size::new(w - 2.0 * MARGIN_CM, h - 2.0 * MARGIN_CM)
}

/// The file: catalog, page tree, the Helvetica font, document information and the pages.
fn write_document(contents: &[Vec<u8>], paper: Paper) -> Vec<u8> {
    let (w, h) = paper.size_pt();
    let mut pdf = PdfWriter::new();
    let catalog = pdf.reserve();
    let tree = pdf.reserve();
    let font = pdf.reserve();
    let info = pdf.reserve();
    let ids: Vec<_> = contents
        .iter()
        .map(|_| (pdf.reserve(), pdf.reserve()))
        .collect();
    pdf.object(
        catalog,
        &format!("<< /Type /Catalog /Pages {} >>", tree.r()),
    );
    let kids: Vec<String> = ids.iter().map(|(page, _)| page.r()).collect();
    pdf.object(
        tree,
        &format!(
            "<< /Type /Pages /Kids [{}] /Count {} >>",
            kids.join(" "),
            ids.len()
        ),
    );
    pdf.object(
        font,
        "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>",
    );
    pdf.object(
        info,
        &format!(
            "<< /Title {} /Producer {} >>",
            pdf_string("Sewing pattern"),
            pdf_string("PersonalTailor")
        ),
    );
    for ((page, stream), data) in ids.iter().zip(contents) {
        pdf.object(
            *page,
            &format!(
                "<< /Type /Page /Parent {} /MediaBox [0 0 {w:.2} {h:.2}] /Resources << /Font << /F1 {} >> >> /Contents {} >>",
                tree.r(),
                font.r(),
                stream.r()
            ),
        );
        pdf.stream(*stream, data);
    }
    pdf.finish(catalog, info)
}
