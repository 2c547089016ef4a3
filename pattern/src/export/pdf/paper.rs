//! Paper sizes for home printing.

use crate::export::units::CM_PER_INCH;

/// Points per cm (a point is 1/72 in).
pub const PT_PER_CM: f64 = 72.0 / CM_PER_INCH;

/// A sheet of printer paper, portrait.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Paper {
    /// ISO A4, 210 × 297 mm.
    #[default]
    A4,
    /// US Letter, 8.5 × 11 in.
    Letter,
}

impl Paper {
    /// Width and height in cm.
    pub fn size_cm(self) -> (f64, f64) {
        match self {
            Paper::A4 => (21.0, 29.7),
            Paper::Letter => (8.5 * CM_PER_INCH, 11.0 * CM_PER_INCH),
        }
    }

    /// Width and height in PDF points.
    pub fn size_pt(self) -> (f64, f64) {
        let (w, h) = self.size_cm();
        (w * PT_PER_CM, h * PT_PER_CM)
    }

    /// The paper's everyday name.
    pub fn name(self) -> &'static str {
        match self {
            Paper::A4 => "A4",
            Paper::Letter => "US Letter",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_in_points_are_the_standard_ones() {
        let (w, h) = Paper::A4.size_pt();
        assert!((w - 595.28).abs() < 0.01 && (h - 841.89).abs() < 0.01);
        let (w, h) = Paper::Letter.size_pt();
        assert!((w - 612.0).abs() < 1e-9 && (h - 792.0).abs() < 1e-9);
    }
}
