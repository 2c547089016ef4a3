//! The length unit of a scan file, and the one that gives a garment a human size.

use std::fmt;

use serde::{Deserialize, Serialize};

/// A length unit a scan file may be in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Unit {
    /// glTF's own unit.
    Metres,
    /// MakeHuman's and some CAD tools' unit.
    Decimetres,
    /// Maya's and many scanners' unit.
    Centimetres,
    /// CAD and some scanners' unit.
    Millimetres,
    /// Inches (2.54 cm).
    Inches,
    /// A scene's own unit, this many cm long: chosen when no standard unit gives a human size.
    Scene(f32),
}

/// The standard units, in the order they are preferred when several give a human size.
pub const STANDARD_UNITS: [Unit; 5] = [
    Unit::Metres,
    Unit::Centimetres,
    Unit::Millimetres,
    Unit::Inches,
    Unit::Decimetres,
];

impl Unit {
    /// How many cm one unit is.
    pub fn cm(self) -> f32 {
        match self {
            Unit::Metres => 100.0,
            Unit::Decimetres => 10.0,
            Unit::Centimetres => 1.0,
            Unit::Millimetres => 0.1,
            Unit::Inches => 2.54,
            Unit::Scene(cm) => cm,
        }
    }

    /// The unit as `tailor predict --unit` and the page's selector name it: `m`, `dm`, `cm`,
    /// `mm`, `in`, or a scene unit's length in cm.
    pub fn code(self) -> String {
        match self {
            Unit::Metres => "m".into(),
            Unit::Decimetres => "dm".into(),
            Unit::Centimetres => "cm".into(),
            Unit::Millimetres => "mm".into(),
            Unit::Inches => "in".into(),
            Unit::Scene(cm) => format!("{cm}"),
        }
    }

    /// Reads a unit's [`code`](Self::code) (also `inch`, `inches`, `"`), or a positive number
    /// of cm per unit.
    pub fn parse(text: &str) -> Result<Unit, String> {
        let text = text.trim();
        let unit = match text.to_ascii_lowercase().as_str() {
            "m" | "metre" | "metres" | "meter" | "meters" => Unit::Metres,
            "dm" | "decimetre" | "decimetres" | "decimeter" | "decimeters" => Unit::Decimetres,
            "cm" | "centimetre" | "centimetres" | "centimeter" | "centimeters" => Unit::Centimetres,
            "mm" | "millimetre" | "millimetres" | "millimeter" | "millimeters" => Unit::Millimetres,
            "in" | "inch" | "inches" | "\"" => Unit::Inches,
            other => match other.parse::<f32>() {
                Ok(cm) if cm.is_finite() && cm > 0.0 => Unit::Scene(cm),
                _ => {
                    return Err(format!(
                        "{text:?} is not a unit: use m, dm, cm, mm, in, or the length of one of the file's units in cm"
                    ));
                }
            },
        };
        Ok(unit)
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unit::Metres => write!(f, "metres"),
            Unit::Decimetres => write!(f, "decimetres"),
            Unit::Centimetres => write!(f, "centimetres"),
            Unit::Millimetres => write!(f, "millimetres"),
            Unit::Inches => write!(f, "inches"),
            Unit::Scene(cm) => write!(f, "scene units of {cm} cm"),
        }
    }
}

/// A garment's extent in the model's frame: across (the wider horizontal side), tall (Y) and
/// deep (the narrower horizontal side), in some unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    /// The wider horizontal side.
    pub across: f32,
    /// The vertical side.
    pub tall: f32,
    /// The narrower horizontal side.
    pub deep: f32,
}

/// The ranges (cm) of a garment worn by an adult: across from a narrow vest to a T-posed
/// robe, tall from a crop top to a jumpsuit, deep from a thin body in leggings to a full skirt.
const ACROSS_CM: (f32, f32) = (30.0, 250.0);
const TALL_CM: (f32, f32) = (20.0, 180.0);
const DEEP_CM: (f32, f32) = (17.0, 110.0);

/// The lengths (cm) a scene unit may have: from a tenth of a millimetre to a metre, the range
/// the standard units span; a file that needs a stranger scale is refused.
const SCENE_CM: (f32, f32) = (0.01, 100.0);

/// A typical garment's extent in cm, the size a scene unit is chosen to give.
const TYPICAL_CM: Extent = Extent {
    across: 80.0,
    tall: 75.0,
    deep: 32.0,
};

impl Extent {
    /// The extent of a box with sides `size` (x, y, z), Y up.
    pub fn of_box(size: [f32; 3]) -> Extent {
        Extent {
            across: size[0].max(size[2]),
            tall: size[1],
            deep: size[0].min(size[2]),
        }
    }

    /// This extent, given in `unit`, in cm.
    pub fn in_cm(self, unit: Unit) -> Extent {
        let cm = unit.cm();
        Extent {
            across: self.across * cm,
            tall: self.tall * cm,
            deep: self.deep * cm,
        }
    }

    /// Whether this extent (cm) is one an adult's garment can have.
    pub fn is_human(self) -> bool {
        self.is_human_within(1.0)
    }

    /// Whether this extent (cm) is within `slack` (a factor either way) of the sizes an adult's
    /// garment can have.
    fn is_human_within(self, slack: f32) -> bool {
        let within = |v: f32, (lo, hi): (f32, f32)| (lo / slack..=hi * slack).contains(&v);
        within(self.across, ACROSS_CM) && within(self.tall, TALL_CM) && within(self.deep, DEEP_CM)
    }
}

/// How far (a factor either way) a garment read in a unit the user chose may lie outside the
/// sizes an adult's garment can have before it is refused: the choice is trusted unless it is
/// plainly wrong. A unit a tenth too small or too large is refused; the neighbours of the right
/// unit at 2.54 (cm and inches) are left to the network, as is a cloud whose box is a little
/// smaller than its mesh's.
pub const CHOSEN_UNIT_SLACK: f32 = 2.5;

/// Why a garment of `extent` (cm, as read) cannot be predicted, when it is plainly no
/// garment's size (beyond [`CHOSEN_UNIT_SLACK`]); `None` when it may be one.
pub fn size_refusal(extent: Extent) -> Option<String> {
    (!extent.is_human_within(CHOSEN_UNIT_SLACK)).then(|| {
        format!(
            "read as it is, the scan is {extent} cm (across × tall × deep): no garment is that size (a garment is {}-{} cm across, {}-{} cm tall and {}-{} cm deep); is it in the units assumed?",
            ACROSS_CM.0, ACROSS_CM.1, TALL_CM.0, TALL_CM.1, DEEP_CM.0, DEEP_CM.1
        )
    })
}

impl fmt::Display for Extent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Three decimals, or three significant digits for lengths too small for them.
        let short = |v: f32| {
            if v == 0.0 || v.abs() >= 0.01 {
                format!("{v:.3}")
            } else {
                format!("{v:.2e}")
            }
        };
        write!(
            f,
            "{} × {} × {}",
            short(self.across),
            short(self.tall),
            short(self.deep)
        )
    }
}

/// How much nearer a typical garment's size (in summed log misfit) a later standard unit must
/// make a garment than an earlier one that also gives it a human size, to be taken instead.
/// Centimetres and inches differ by 2.54, and a large garment in inches (a full skirt, a
/// jacket) often reads as a small one in cm. Over the inch files of the validation garments
/// (`tailor frames`, val9001, val9002 and ds3's validation splits, 319), 0.6 took those read as
/// their own unit from 304 to 310 and moved no file in cm; 0.3 and 0 took one cm file in ds3
/// for inches.
const LATER_UNIT_MARGIN: f32 = 0.6;

/// ln(typical / side) for each side of `extent` (across, tall, deep): how many times (in log)
/// a typical garment's side is longer.
fn log_ratios_to_typical(extent: Extent) -> [f32; 3] {
    let ratio = |typical: f32, side: f32| (typical / side.max(f32::MIN_POSITIVE)).ln();
    [
        ratio(TYPICAL_CM.across, extent.across),
        ratio(TYPICAL_CM.tall, extent.tall),
        ratio(TYPICAL_CM.deep, extent.deep),
    ]
}

/// How far `extent` (cm) is from a typical garment's: Σ |ln(typical / side)| over its sides.
fn typical_misfit(extent: Extent) -> f32 {
    log_ratios_to_typical(extent).iter().map(|r| r.abs()).sum()
}

/// The unit that gives a garment of `extent` (in the file's units) a human size: of the
/// standard units that do, the first, unless a later one brings it nearer a typical garment's
/// size by more than [`LATER_UNIT_MARGIN`]; or else a scene unit (two significant digits) that
/// gives it a typical garment's size; why none does otherwise.
pub fn human_unit(extent: Extent) -> Result<Unit, String> {
    let mut best: Option<(Unit, f32)> = None;
    for unit in STANDARD_UNITS {
        let in_cm = extent.in_cm(unit);
        if !in_cm.is_human() {
            continue;
        }
        let misfit = typical_misfit(in_cm);
        if best.is_none_or(|(_, best_misfit)| misfit < best_misfit - LATER_UNIT_MARGIN) {
            best = Some((unit, misfit));
        }
    }
    if let Some((unit, _)) = best {
        return Ok(unit);
    }
    // The scale whose log misfit to the typical extent, summed over the three sides, is least.
    let mean_log = log_ratios_to_typical(extent).iter().sum::<f32>() / 3.0;
    let scene = Unit::Scene(two_significant_digits(mean_log.exp()));
    if (SCENE_CM.0..=SCENE_CM.1).contains(&scene.cm()) && extent.in_cm(scene).is_human() {
        return Ok(scene);
    }
    Err(format!(
        "no unit gives it a human size: across × tall × deep, it is {extent} in the file's units, so {} cm read as metres, {} cm read as centimetres, {} cm read as millimetres and {} cm read as inches; a garment is {}-{} cm across, {}-{} cm tall and {}-{} cm deep, and no scale between {} and {} cm per unit makes it so",
        extent.in_cm(Unit::Metres),
        extent.in_cm(Unit::Centimetres),
        extent.in_cm(Unit::Millimetres),
        extent.in_cm(Unit::Inches),
        ACROSS_CM.0,
        ACROSS_CM.1,
        TALL_CM.0,
        TALL_CM.1,
        DEEP_CM.0,
        DEEP_CM.1,
        SCENE_CM.0,
        SCENE_CM.1,
    ))
}

/// `value` rounded to two significant digits.
fn two_significant_digits(value: f32) -> f32 {
    if !value.is_finite() || value <= 0.0 {
        return value;
    }
    // Scaling by an exact power of ten and back, so that 0.395 becomes exactly 0.4.
    let digits = 1 - value.log10().floor() as i32;
    let power = 10f32.powi(digits.abs());
    if digits >= 0 {
        (value * power).round() / power
    } else {
        (value / power).round() * power
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bundled tee sample's extent in cm.
    const TEE_CM: Extent = Extent {
        across: 74.7,
        tall: 54.7,
        deep: 34.3,
    };

    fn scaled(extent: Extent, per_cm: f32) -> Extent {
        Extent {
            across: extent.across * per_cm,
            tall: extent.tall * per_cm,
            deep: extent.deep * per_cm,
        }
    }

    #[test]
    fn a_tee_read_in_a_wrong_unit_is_refused_with_its_size_and_a_slightly_small_one_is_not() {
        // The tee's file in metres read as decimetres: a tenth of its size in cm.
        let decimetres =
            size_refusal(TEE_CM.in_cm(Unit::Millimetres)).expect("a tee 7.5 cm across is refused");
        assert!(
            decimetres.contains("7.470 × 5.470 × 3.430 cm"),
            "{decimetres}"
        );
        assert!(
            decimetres.ends_with("is it in the units assumed?"),
            "{decimetres}"
        );
        assert!(size_refusal(TEE_CM).is_none());
        // A vest narrower than the human range (a cloud's box is smaller than its mesh's) is
        // left to the network, down to 30 / 2.5 = 12 cm across.
        let narrow = |across: f32| Extent { across, ..TEE_CM };
        assert!(size_refusal(narrow(13.0)).is_none());
        assert!(size_refusal(narrow(11.0)).is_some());
        // The tee in centimetres read as inches (190 cm across) is left to the network too.
        assert!(size_refusal(TEE_CM.in_cm(Unit::Inches)).is_none());
    }

    #[test]
    fn a_tee_in_each_standard_unit_is_read_in_that_unit() {
        for unit in STANDARD_UNITS {
            let in_unit = scaled(TEE_CM, 1.0 / unit.cm());
            assert_eq!(human_unit(in_unit), Ok(unit), "{unit}: {in_unit}");
        }
    }

    #[test]
    fn a_hooded_top_in_inches_is_not_taken_for_centimetres() {
        // The tee_hood sample: 84.6 x 88.7 x 38.7 cm, 15.2 in deep (too thin for a body in cm).
        let hood_in = scaled(
            Extent {
                across: 84.6,
                tall: 88.7,
                deep: 38.7,
            },
            1.0 / 2.54,
        );
        assert_eq!(human_unit(hood_in), Ok(Unit::Inches));
    }

    #[test]
    fn a_full_skirt_in_inches_is_read_in_inches_and_a_small_one_in_cm_stays_in_cm() {
        // A short full skirt, 90 × 60 × 45 cm: in inches 35.4 × 23.6 × 17.7, which is human
        // read as cm too (just), but much further from a typical garment's size (summed log
        // misfit 2.56 read as cm, 0.68 read as inches).
        let full_in = scaled(
            Extent {
                across: 90.0,
                tall: 60.0,
                deep: 45.0,
            },
            1.0 / 2.54,
        );
        assert!(full_in.in_cm(Unit::Centimetres).is_human());
        assert_eq!(human_unit(full_in), Ok(Unit::Inches));
        // A 45 × 40 × 30 cm skirt is human in inches as well, but nearer a typical garment in cm.
        let small_cm = Extent {
            across: 45.0,
            tall: 40.0,
            deep: 30.0,
        };
        assert!(small_cm.in_cm(Unit::Inches).is_human());
        assert_eq!(human_unit(small_cm), Ok(Unit::Centimetres));
    }

    #[test]
    fn a_scene_unit_gives_an_odd_scale_a_typical_size() {
        // A skirt 214 units tall and 155 across: too tall in cm, too small in any larger unit.
        let skirt = Extent {
            across: 155.0,
            tall: 214.0,
            deep: 94.0,
        };
        let unit = human_unit(skirt).unwrap();
        assert!(matches!(unit, Unit::Scene(_)), "{unit}");
        // The geometric mean of 80/155, 75/214 and 32/94 is 0.395 cm per unit.
        assert_eq!(unit.cm(), 0.39);
        assert!(skirt.in_cm(unit).is_human());
    }

    #[test]
    fn proportions_no_garment_has_are_refused_at_every_scale() {
        let needle = Extent {
            across: 40.0,
            tall: 900.0,
            deep: 30.0,
        };
        let why = human_unit(needle).unwrap_err();
        assert!(why.starts_with("no unit gives it a human size"), "{why}");
        assert!(why.contains("a garment is 30-250 cm across"), "{why}");
    }

    #[test]
    fn units_read_from_their_codes_and_numbers() {
        for unit in STANDARD_UNITS {
            assert_eq!(Unit::parse(&unit.code()), Ok(unit));
        }
        assert_eq!(Unit::parse("Inches"), Ok(Unit::Inches));
        assert_eq!(Unit::parse("0.45"), Ok(Unit::Scene(0.45)));
        assert!(Unit::parse("-2").unwrap_err().contains("is not a unit"));
        assert!(Unit::parse("furlong").is_err());
        assert_eq!(two_significant_digits(0.4523), 0.45);
        assert_eq!(two_significant_digits(123.4), 120.0);
    }
}
