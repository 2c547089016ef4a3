//! Bringing a scan to the model's frame: its unit guessed from its size, Z-up files turned Y-up.

use crate::bounds::Bounds;
use crate::error::ImportError;
use crate::limits::{MAX_EXTENT_CM, MIN_EXTENT_CM};

/// Units a scan may be in, with their size in cm.
const UNITS: [(&str, f32); 3] = [
    ("metres", 100.0),
    ("centimetres", 1.0),
    ("millimetres", 0.1),
];

/// A garment's typical longest side in cm, for choosing between plausible units.
const TYPICAL_CM: f32 = 100.0;

/// How much longer along Z than along Y a Z-up scan is.
const Z_UP_RATIO: f32 = 1.5;

/// The unit (name, cm per unit) that gives a longest side of `longest` units a garment's size.
fn guess_unit(longest: f32) -> Option<(&'static str, f32)> {
    let misfit = |cm: f32| (cm / TYPICAL_CM).ln().abs();
    UNITS
        .into_iter()
        .filter(|&(_, cm)| (MIN_EXTENT_CM..=MAX_EXTENT_CM).contains(&(longest * cm)))
        .min_by(|a, b| misfit(longest * a.1).total_cmp(&misfit(longest * b.1)))
}

/// Rescales `positions` (in the file's units) to cm and turns them +Y up, noting what was assumed.
pub fn to_model_frame(
    positions: &mut [[f32; 3]],
    notes: &mut Vec<String>,
) -> Result<(), ImportError> {
    let Some(bounds) = Bounds::of(positions) else {
        return Err(ImportError::NoTriangles(String::new()));
    };
    let longest = bounds.longest_side();
    let Some((unit, cm)) = guess_unit(longest) else {
        return Err(ImportError::NotGarmentLike(format!(
            "its longest side is {longest:.3e} in the file's units, which is {:.3e} cm read as metres, {:.3e} cm read as centimetres or {:.3e} cm read as millimetres; a garment is {MIN_EXTENT_CM}-{MAX_EXTENT_CM} cm",
            longest * 100.0,
            longest,
            longest * 0.1
        )));
    };
    if cm == 100.0 {
        notes.push("unit: metres (glTF's standard), converted to centimetres".into());
    } else {
        notes.push(format!(
            "unit: {unit} assumed, since read as metres the scan would be {longest:.0} m long; rescaled to centimetres"
        ));
    }
    for p in positions.iter_mut() {
        *p = p.map(|c| c * cm);
    }
    let [x, y, z] = bounds.size().map(|s| s * cm);
    let (y_smallest, z_longest) = (y <= x.min(z), z >= x.max(y));
    if z >= Z_UP_RATIO * y && (y_smallest || z_longest) {
        notes.push(format!(
            "up axis: +Z assumed (the scan is {z:.0} cm along Z but {y:.0} cm along Y); rotated to +Y up"
        ));
        for p in positions.iter_mut() {
            *p = [p[0], p[2], -p[1]];
        }
    } else {
        notes.push("up axis: +Y (glTF's standard)".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_are_guessed_from_the_size() {
        assert_eq!(guess_unit(1.2), Some(("metres", 100.0)));
        assert_eq!(guess_unit(120.0), Some(("centimetres", 1.0)));
        assert_eq!(guess_unit(250.0), Some(("centimetres", 1.0)));
        assert_eq!(guess_unit(1200.0), Some(("millimetres", 0.1)));
        assert_eq!(guess_unit(0.01), None);
        assert_eq!(guess_unit(1e6), None);
    }

    #[test]
    fn a_tall_thin_z_extent_is_turned_y_up() {
        let mut p = vec![[0.0, 0.0, 0.0], [0.5, 0.2, 1.0]];
        let mut notes = vec![];
        to_model_frame(&mut p, &mut notes).unwrap();
        assert_eq!(p[1], [50.0, 100.0, -20.0]);
        assert!(notes[1].starts_with("up axis: +Z assumed"), "{notes:?}");
    }

    #[test]
    fn a_y_up_garment_keeps_its_axes() {
        let mut p = vec![[0.0, 0.0, 0.0], [1.0, 0.5, 0.25]];
        let mut notes = vec![];
        to_model_frame(&mut p, &mut notes).unwrap();
        assert_eq!(p[1], [100.0, 50.0, 25.0]);
        assert_eq!(
            notes,
            [
                "unit: metres (glTF's standard), converted to centimetres",
                "up axis: +Y (glTF's standard)"
            ]
        );
    }
}
