//! The export buttons: the shown pattern as SVG, JSON, DXF-AAMA, DXF-ASTM, a tiled PDF on A4 or
//! Letter, or a PNG picture at the resolution chosen beside its button.

use design::SlottedPattern;
use leptos::prelude::*;
use pattern::Pattern;
use pattern::export::dxf::{AstmOptions, to_astm_dxf, to_dxf};
use pattern::export::pdf::{Paper, PdfOptions, to_tiled_pdf};
use pattern::export::png::{PngOptions, to_png};
use pattern::export::svg::{SvgOptions, to_svg};

use crate::download::download;
use crate::message::Message;
use crate::units::Units;

/// One kind of file the editor exports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// An SVG drawing, one `<g data-panel>` per panel.
    Svg,
    /// The pattern in its JSON format.
    Json,
    /// A DXF-AAMA drawing, one block per panel.
    Dxf,
    /// A DXF-ASTM (D6673-10) drawing, one block per panel.
    DxfAstm,
    /// A tiled PDF on printer paper.
    Pdf(Paper),
    /// A PNG picture of the sheet.
    Png,
}

/// Every format, in the order of the buttons.
const FORMATS: [ExportFormat; 7] = [
    ExportFormat::Svg,
    ExportFormat::Json,
    ExportFormat::Dxf,
    ExportFormat::DxfAstm,
    ExportFormat::Pdf(Paper::A4),
    ExportFormat::Pdf(Paper::Letter),
    ExportFormat::Png,
];

/// The resolutions (dpi) the PNG export offers: a whole sheet stays within the PNG's pixel budget
/// up to 61 dpi (a hooded jacket) to 133 dpi (a sleeveless one); the PDF is for printing at 1:1.
const PNG_DPIS: [f64; 4] = [25.0, 40.0, 50.0, 60.0];

/// What the editor exports: the shown pattern, in the editor's units and seam allowance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExportSettings {
    /// The unit lengths are written in.
    pub units: Units,
    /// The seam allowance in cm (0 for none).
    pub seam_allowance_cm: f64,
    /// The PNG's resolution in dots per inch.
    pub png_dpi: f64,
}

impl ExportFormat {
    /// The button's id suffix and the file's name tail, e.g. `svg` or `pdf-a4`.
    pub fn key(self) -> &'static str {
        match self {
            ExportFormat::Svg => "svg",
            ExportFormat::Json => "json",
            ExportFormat::Dxf => "dxf",
            ExportFormat::DxfAstm => "dxf-astm",
            ExportFormat::Pdf(Paper::A4) => "pdf-a4",
            ExportFormat::Pdf(Paper::Letter) => "pdf-letter",
            ExportFormat::Png => "png",
        }
    }

    /// The button's label.
    pub fn label(self) -> &'static str {
        match self {
            ExportFormat::Svg => "SVG",
            ExportFormat::Json => "JSON",
            ExportFormat::Dxf => "DXF (AAMA)",
            ExportFormat::DxfAstm => "DXF (ASTM)",
            ExportFormat::Pdf(Paper::A4) => "PDF (A4)",
            ExportFormat::Pdf(Paper::Letter) => "PDF (Letter)",
            ExportFormat::Png => "PNG",
        }
    }

    /// The downloaded file's name for a design named `stem`.
    pub fn file_name(self, stem: &str) -> String {
        match self {
            ExportFormat::Svg => format!("{stem}.svg"),
            ExportFormat::Json => format!("{stem}.json"),
            ExportFormat::Dxf => format!("{stem}-aama.dxf"),
            ExportFormat::DxfAstm => format!("{stem}-astm.dxf"),
            ExportFormat::Pdf(Paper::A4) => format!("{stem}-a4.pdf"),
            ExportFormat::Pdf(Paper::Letter) => format!("{stem}-letter.pdf"),
            ExportFormat::Png => format!("{stem}.png"),
        }
    }

    /// The file's MIME type.
    pub fn mime(self) -> &'static str {
        match self {
            ExportFormat::Svg => "image/svg+xml",
            ExportFormat::Json => "application/json",
            ExportFormat::Dxf | ExportFormat::DxfAstm => "application/dxf",
            ExportFormat::Pdf(_) => "application/pdf",
            ExportFormat::Png => "image/png",
        }
    }

    /// The file's bytes for `pattern` of the design named `stem`.
    pub fn bytes(
        self,
        pattern: &Pattern,
        settings: ExportSettings,
        stem: &str,
    ) -> Result<Vec<u8>, String> {
        let units = settings.units.export_units();
        match self {
            ExportFormat::Svg => Ok(to_svg(
                pattern,
                &SvgOptions {
                    seam_allowance_cm: settings.seam_allowance_cm,
                    units,
                },
            )
            .into_bytes()),
            ExportFormat::Json => Ok(pattern.to_json().into_bytes()),
            ExportFormat::Dxf => Ok(to_dxf(pattern, settings.seam_allowance_cm).into_bytes()),
            ExportFormat::DxfAstm => {
                let options = AstmOptions {
                    seam_allowance_cm: settings.seam_allowance_cm,
                    style_name: stem.to_string(),
                };
                Ok(to_astm_dxf(pattern, &options).into_bytes())
            }
            ExportFormat::Png => to_png(
                pattern,
                &PngOptions {
                    dpi: settings.png_dpi,
                    seam_allowance_cm: settings.seam_allowance_cm,
                    units,
                },
            )
            .map_err(|e| format!("the PNG could not be made: {e}")),
            ExportFormat::Pdf(paper) => to_tiled_pdf(
                pattern,
                &PdfOptions {
                    paper,
                    seam_allowance_cm: settings.seam_allowance_cm,
                    units,
                },
            )
            .map_err(|e| format!("the PDF could not be made: {e}")),
        }
    }
}

/// `#export-svg`, `#export-json`, `#export-dxf`, `#export-dxf-astm`, `#export-pdf-a4`,
/// `#export-pdf-letter` and `#export-png`, and `#png-dpi`, which sets `png_dpi` (what
/// `settings` takes its resolution from).
#[component]
pub fn ExportButtons(
    shown: Signal<Option<SlottedPattern>>,
    settings: Signal<ExportSettings>,
    png_dpi: RwSignal<f64>,
    stem: Signal<String>,
    message: RwSignal<Option<Message>>,
) -> impl IntoView {
    let buttons = FORMATS
        .into_iter()
        .map(|format| {
            let save = move |_| {
                let Some(shown) = shown.get_untracked() else {
                    return;
                };
                let stem = stem.get_untracked();
                let name = format.file_name(&stem);
                let saved = format
                    .bytes(&shown.pattern, settings.get_untracked(), &stem)
                    .and_then(|bytes| download(&name, format.mime(), &bytes));
                if let Err(why) = saved {
                    message.set(Some(Message::error(why)));
                }
            };
            view! {
                <button
                    id=format!("export-{}", format.key())
                    prop:disabled=move || shown.with(Option::is_none)
                    on:click=save
                >
                    {format.label()}
                </button>
            }
        })
        .collect_view();
    let dpi_options = PNG_DPIS
        .into_iter()
        .map(|dpi| {
            view! {
                <option value=dpi.to_string() selected=move || png_dpi.get() == dpi>
                    {format!("{dpi} dpi")}
                </option>
            }
        })
        .collect_view();
    view! {
        <div class="exports">
            <span>"Export "</span>
            {buttons}
            <label>
                " PNG at "
                <select
                    id="png-dpi"
                    on:change=move |ev| {
                        if let Ok(dpi) = event_target_value(&ev).parse() {
                            png_dpi.set(dpi);
                        }
                    }
                >
                    {dpi_options}
                </select>
            </label>
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::templates::template;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn every_format_exports_the_tee() {
        let tee = template("tee").unwrap();
        let settings = ExportSettings {
            units: Units::Inch,
            seam_allowance_cm: 1.0,
            png_dpi: 20.0,
        };
        for format in FORMATS {
            let bytes = format.bytes(&tee, settings, "tee").unwrap();
            assert!(!bytes.is_empty(), "{format:?}");
            assert!(format.file_name("tee").starts_with("tee"));
        }
        let pdf = ExportFormat::Pdf(Paper::A4)
            .bytes(&tee, settings, "tee")
            .unwrap();
        assert!(pdf.starts_with(b"%PDF"));
        let png = ExportFormat::Png.bytes(&tee, settings, "tee").unwrap();
        assert!(png.starts_with(b"\x89PNG"));
        let astm = ExportFormat::DxfAstm.bytes(&tee, settings, "tee").unwrap();
        assert!(String::from_utf8(astm).unwrap().contains("Style Name: tee"));
    }
}
