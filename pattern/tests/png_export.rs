//! PNG export read back: decoded by the `image` and `png` crates, measured in pixels: its size
//! for the chosen resolution, ink in every stitch's colour, a scale bar of the right length, the
//! resolution recorded for printing, and refusals that say what would work.

use pattern::export::drawing::{colour_bytes, stitch_colour};
use pattern::export::png::{MAX_PIXELS, PngError, PngOptions, SCALE_BAND_CM, png_size, to_png};
use pattern::export::{CM_PER_INCH, Units};
use pattern::templates::template;

fn decode(bytes: &[u8]) -> image::RgbImage {
    image::load_from_memory_with_format(bytes, image::ImageFormat::Png)
        .expect("the image crate decodes the export")
        .to_rgb8()
}

fn close(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 8)
}

#[test]
fn the_tee_decodes_at_its_resolutions_size_with_ink_in_every_stitch_colour() {
    let tee = template("tee").unwrap();
    let options = PngOptions {
        dpi: 40.0,
        ..PngOptions::default()
    };
    let image = decode(&to_png(&tee, &options).unwrap());
    let (width, height) = png_size(&tee, &options);
    assert_eq!(
        (u64::from(image.width()), u64::from(image.height())),
        (width, height)
    );
    let pixels = image.pixels().count() as f64;
    let inked = image.pixels().filter(|p| p.0 != [255, 255, 255]).count() as f64;
    assert!(
        inked / pixels > 0.005 && inked / pixels < 0.3,
        "{:.2}% of the pixels are inked",
        100.0 * inked / pixels
    );
    for s in 0..tee.stitches.len() {
        let colour = colour_bytes(stitch_colour(s)).unwrap();
        let count = image.pixels().filter(|p| close(p.0, colour)).count();
        assert!(count > 20, "stitch {s}: {count} pixels of {colour:?}");
    }
}

/// The longest run of dark pixels along one row of the band below the sheet.
fn longest_dark_run_in_band(image: &image::RgbImage, px_per_cm: f64) -> u32 {
    let band = (SCALE_BAND_CM * px_per_cm) as u32;
    let dark = |x: u32, y: u32| image.get_pixel(x, y).0.iter().all(|c| *c < 100);
    (image.height() - band..image.height())
        .map(|y| {
            let (mut best, mut run) = (0, 0);
            for x in 0..image.width() {
                run = if dark(x, y) { run + 1 } else { 0 };
                best = best.max(run);
            }
            best
        })
        .max()
        .unwrap_or(0)
}

#[test]
fn the_scale_bar_is_ten_centimetres_or_four_inches_long_at_any_resolution() {
    let skirt = template("skirt_2_panels").unwrap();
    for (units, length_cm) in [(Units::Cm, 10.0), (Units::Inch, 4.0 * CM_PER_INCH)] {
        for dpi in [30.0, 90.0] {
            let options = PngOptions {
                dpi,
                units,
                ..PngOptions::default()
            };
            let image = decode(&to_png(&skirt, &options).unwrap());
            let px_per_cm = dpi / CM_PER_INCH;
            let run = f64::from(longest_dark_run_in_band(&image, px_per_cm));
            // Round caps add half the bar's 1 mm width at each end.
            let expected = (length_cm + 0.1) * px_per_cm;
            assert!(
                (run - expected).abs() <= 2.0,
                "{units:?} at {dpi} dpi: {run} px, not {expected:.1}"
            );
        }
    }
}

#[test]
fn the_resolution_is_recorded_so_that_the_picture_prints_true_to_scale() {
    let tee = template("tee").unwrap();
    let bytes = to_png(
        &tee,
        &PngOptions {
            dpi: 72.0,
            ..PngOptions::default()
        },
    )
    .unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().expect("the png crate reads the export");
    let dims = reader.info().pixel_dims.expect("a pHYs chunk");
    assert_eq!(dims.unit, png::Unit::Meter);
    assert_eq!(
        (dims.xppu, dims.yppu),
        (2835, 2835),
        "72 dpi is 2835 pixels a metre"
    );
}

#[test]
fn resolutions_that_cannot_be_used_are_refused_with_what_would_work() {
    let jumpsuit = template("jumpsuit").unwrap();
    let at = |dpi: f64| {
        to_png(
            &jumpsuit,
            &PngOptions {
                dpi,
                ..PngOptions::default()
            },
        )
    };
    let Err(PngError::TooLarge { fits, .. }) = at(1200.0) else {
        panic!("1200 dpi is too many pixels for a whole jumpsuit");
    };
    let message = at(1200.0).unwrap_err().to_string();
    assert!(
        message.contains(&format!("choose {fits} dpi or less")),
        "{message}"
    );
    let image = decode(&at(fits as f64).expect("the resolution it offers works"));
    assert!(u64::from(image.width()) * u64::from(image.height()) <= MAX_PIXELS);
    for odd in [0.0, -5.0, f64::NAN, 5000.0] {
        assert!(matches!(at(odd), Err(PngError::Resolution(_))), "{odd}");
    }
    let mut empty = jumpsuit.clone();
    empty.panels.clear();
    empty.stitches.clear();
    assert_eq!(to_png(&empty, &PngOptions::default()), Err(PngError::Empty));
}
