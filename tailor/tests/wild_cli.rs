//! `tailor wild DIR --out OUTDIR`: the drape-back check on a folder holding the tee sample (made
//! by our simulator), the same tee raised 112 cm, a tee made elsewhere (tests/fixtures/wild) and a
//! broken file.

mod common;

use std::fs;
use std::path::Path;

use common::{csv_fields, scratch, tailor};
use drape::cloth::Cloth;
use drape::glb::write_glb;
use drape::{TriMesh, Vec3};

#[test]
fn each_mesh_gets_its_frame_kinds_chamfer_distance_and_picture_and_a_broken_one_its_error() {
    let input = scratch("wild", "meshes");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    fs::copy(root.join("public/samples/tee.glb"), input.join("tee.glb")).unwrap();
    let elsewhere = "gpg_tee_maya_units.glb";
    fs::copy(
        root.join("tests/fixtures/wild").join(elsewhere),
        input.join(elsewhere),
    )
    .unwrap();
    fs::write(input.join("broken.glb"), b"not a glTF file at all").unwrap();
    // The tee sample 1.12 m higher, as a file that puts the feet at the origin gives it.
    let raised = raised_glb(
        &fs::read(root.join("public/samples/tee.glb")).unwrap(),
        112.0,
    );
    fs::write(input.join("tee_raised.glb"), raised).unwrap();
    let out = scratch("wild", "out");

    let run = tailor(&[
        "wild",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(1), "one file failed: {stdout}");
    assert!(stdout.contains("3 of 4 files draped back"), "{stdout}");

    let csv = fs::read_to_string(out.join("wild.csv")).unwrap();
    let rows: Vec<Vec<String>> = csv.lines().skip(1).map(csv_fields).collect();
    let files: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(
        files,
        ["broken.glb", elsewhere, "tee.glb", "tee_raised.glb"]
    );
    let chamfer = |row: &[String]| row[3].parse::<f64>().unwrap();

    let broken = &rows[0];
    assert!(broken[3].is_empty() && !broken[9].is_empty(), "{broken:?}");

    let (wild, own, raised) = (&rows[1], &rows[2], &rows[3]);
    assert!(wild[1].starts_with("read as centimetres, Y up"), "{wild:?}");
    for row in [wild, own, raised] {
        assert_eq!(row[2], "top sleeve", "{row:?}");
        assert!(row[9].is_empty(), "{row:?}");
        // The arm angles fitted are among those tried.
        let angles: Vec<f64> = row[4].split(' ').map(|a| a.parse().unwrap()).collect();
        assert!(
            angles.len() == 2 && angles.iter().all(|a| (20.0..=90.0).contains(a)),
            "{row:?}"
        );
        let stem = row[0].trim_end_matches(".glb");
        let picture = image::open(out.join(format!("{stem}.png"))).unwrap();
        assert_eq!((picture.width(), picture.height()), (4 * 300, 300));
    }
    // Our own tee drapes back onto its scan within a few centimetres, and its drape passes its
    // checks; made on our body, it needs almost no shift onto it. The tee made elsewhere gets a
    // distance too (how far is the figure it reports).
    assert!(chamfer(own) > 0.0 && chamfer(own) < 3.0, "{own:?}");
    assert_eq!(own[7], "true", "{own:?}");
    assert!(own[8].is_empty(), "{own:?}");
    let shift_of =
        |row: &[String]| -> Vec<f64> { row[6].split(' ').map(|v| v.parse().unwrap()).collect() };
    let shift = shift_of(own);
    assert!(
        shift.len() == 3 && shift.iter().all(|d| d.abs() < 3.0),
        "{own:?}"
    );
    // Our own tee was draped with its arms out, and the fit finds them so.
    let angles: Vec<f64> = own[4].split(' ').map(|a| a.parse().unwrap()).collect();
    assert!(angles.iter().all(|&a| a >= 80.0), "{own:?}");
    // Raised 112 cm, the same tee is moved 112 cm further down onto the body and lands as
    // close as the tee itself.
    let raised_shift = shift_of(raised);
    assert!(
        (raised_shift[1] - (shift[1] - 112.0)).abs() < 1.0,
        "{own:?} {raised:?}"
    );
    assert!(
        (chamfer(raised) - chamfer(own)).abs() < 0.3,
        "{own:?} {raised:?}"
    );
    assert!(chamfer(wild).is_finite() && chamfer(wild) > 0.0, "{wild:?}");
    assert!(["true", "false"].contains(&wild[7].as_str()), "{wild:?}");
    assert_eq!(
        wild[7] == "true",
        wild[8].is_empty(),
        "a failed drape says why: {wild:?}"
    );
}

/// `glb` read by the project's reader and written again by its writer (in metres) with every
/// vertex `cm` higher.
fn raised_glb(glb: &[u8], cm: f32) -> Vec<u8> {
    let scan = scan_import::read_scan(glb).unwrap();
    let positions = scan
        .positions
        .iter()
        .map(|p| Vec3::new(p[0], p[1] + cm, p[2]))
        .collect::<Vec<_>>();
    write_glb(&Cloth {
        labels: vec![0; positions.len()],
        mesh: TriMesh {
            positions,
            triangles: scan.triangles,
        },
        panel_names: vec!["scan".into()],
        stitches: Vec::new(),
    })
}
