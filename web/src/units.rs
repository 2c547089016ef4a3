//! The length unit the editor shows: centimetres or inches.

/// Centimetres per inch.
const CM_PER_INCH: f64 = 2.54;

/// The unit lengths are shown in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Units {
    /// Centimetres.
    #[default]
    Cm,
    /// Inches.
    Inch,
}

impl Units {
    /// A length given in cm, written in this unit, e.g. `12.3 cm` or `4.84 in`.
    pub fn format(self, cm: f64) -> String {
        match self {
            Units::Cm => format!("{cm:.1} cm"),
            Units::Inch => format!("{:.2} in", cm / CM_PER_INCH),
        }
    }

    /// The scale bar's length in cm: 10 cm, or 4 in.
    pub fn scale_bar_cm(self) -> f64 {
        match self {
            Units::Cm => 10.0,
            Units::Inch => 4.0 * CM_PER_INCH,
        }
    }

    /// The same unit as the pattern exports name it.
    pub fn export_units(self) -> pattern::export::Units {
        match self {
            Units::Cm => pattern::export::Units::Cm,
            Units::Inch => pattern::export::Units::Inch,
        }
    }

    /// The short name used in the page's data attributes: `cm` or `in`.
    pub fn name(self) -> &'static str {
        match self {
            Units::Cm => "cm",
            Units::Inch => "in",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn lengths_are_written_in_the_chosen_unit() {
        assert_eq!(Units::Cm.format(25.4), "25.4 cm");
        assert_eq!(Units::Inch.format(25.4), "10.00 in");
        assert_eq!(Units::Inch.format(Units::Inch.scale_bar_cm()), "4.00 in");
    }
}
