//! The units a printed label speaks: centimetres or inches.

/// Centimetres per inch.
pub const CM_PER_INCH: f64 = 2.54;

/// The unit of lengths written on an export (geometry itself is always cm inside).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Units {
    /// Centimetres.
    #[default]
    Cm,
    /// Inches.
    Inch,
}

impl Units {
    /// How many cm one unit is.
    pub fn cm_per_unit(self) -> f64 {
        match self {
            Units::Cm => 1.0,
            Units::Inch => CM_PER_INCH,
        }
    }

    /// The unit's symbol, as in SVG lengths: `cm` or `in`.
    pub fn symbol(self) -> &'static str {
        match self {
            Units::Cm => "cm",
            Units::Inch => "in",
        }
    }

    /// A length given in cm, written in this unit with its symbol, e.g. `12.3 cm` or `4.84 in`.
    pub fn format_length(self, cm: f64) -> String {
        match self {
            Units::Cm => format!("{:.1} cm", cm),
            Units::Inch => format!("{:.2} in", cm / CM_PER_INCH),
        }
    }

    /// The side of the printed test square in cm: 10 cm, or 4 in.
    pub fn test_square_cm(self) -> f64 {
        match self {
            Units::Cm => 10.0,
            Units::Inch => 4.0 * CM_PER_INCH,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_are_written_in_the_chosen_unit() {
        assert_eq!(Units::Cm.format_length(12.34), "12.3 cm");
        assert_eq!(Units::Inch.format_length(2.54 * 4.0), "4.00 in");
        assert_eq!(Units::Inch.test_square_cm(), 10.16);
        assert_eq!(Units::Inch.symbol(), "in");
    }
}
