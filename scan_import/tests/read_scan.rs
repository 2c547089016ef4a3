//! `read_scan` on the bundled sample scans and on broken or unusual files built from them.

mod common;

use base64::Engine;
use base64::engine::general_purpose::STANDARD;
use common::{edited, glb, mesh_glb, sample, samples, split, tube};
use glam::{Quat, Vec3};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use scan_import::{
    Axis, Compression, Direction, FrameChoice, ImportError, Measure, STANDARD_UNITS, ScanMesh,
    Unit, read_scan, read_scan_as, sample_points,
};
use serde_json::{Value, json};

const METRES: &str = "unit: metres (glTF's standard), converted to centimetres";
const Y_UP: &str = "up axis: +Y";

/// The triangles and the position bounds (in metres) the JSON of a sample declares.
fn declared(json: &Value) -> (usize, [f32; 3], [f32; 3]) {
    let accessors = json["accessors"].as_array().unwrap();
    let (mut triangles, mut lo, mut hi) = (0, [f32::MAX; 3], [f32::MIN; 3]);
    for p in json["meshes"][0]["primitives"].as_array().unwrap() {
        triangles += accessors[p["indices"].as_u64().unwrap() as usize]["count"]
            .as_u64()
            .unwrap() as usize
            / 3;
        let pos = &accessors[p["attributes"]["POSITION"].as_u64().unwrap() as usize];
        for a in 0..3 {
            lo[a] = lo[a].min(pos["min"][a].as_f64().unwrap() as f32);
            hi[a] = hi[a].max(pos["max"][a].as_f64().unwrap() as f32);
        }
    }
    (triangles, lo, hi)
}

fn close(a: [f32; 3], b: [f32; 3], tolerance: f32) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= tolerance)
}

#[test]
fn every_sample_reads_in_centimetres_y_up() {
    let all = samples();
    assert_eq!(all.len(), 19);
    for (name, bytes) in &all {
        let mesh = read_scan(bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (triangles, lo, hi) = declared(&split(bytes).0);
        assert_eq!(mesh.triangles.len(), triangles, "{name}");
        assert_eq!(mesh.notes[0], METRES, "{name}");
        assert!(mesh.notes[1].starts_with(Y_UP), "{name}: {:?}", mesh.notes);
        // Every sample already runs left to right: none is turned (the bounds below agree).
        assert_eq!(mesh.notes.len(), 3, "{name}: {:?}", mesh.notes);
        assert!(
            mesh.notes[2].starts_with("facing: as in the file"),
            "{name}: {:?}",
            mesh.notes
        );
        let b = mesh.bounds().unwrap();
        assert!(
            close(b.min, lo.map(|c| c * 100.0), 1e-3),
            "{name}: {:?} vs {lo:?} m",
            b.min
        );
        assert!(
            close(b.max, hi.map(|c| c * 100.0), 1e-3),
            "{name}: {:?} vs {hi:?} m",
            b.max
        );
        let longest = b.longest_side();
        assert!((40.0..=200.0).contains(&longest), "{name}: {longest} cm");
        assert!(
            mesh.triangles.len() > 1000,
            "{name}: {} triangles",
            mesh.triangles.len()
        );
        assert!(
            mesh.triangles
                .iter()
                .flatten()
                .all(|&i| (i as usize) < mesh.positions.len())
        );
    }
}

#[test]
fn a_gltf_with_an_embedded_buffer_reads_like_its_glb() {
    let bytes = sample("tee");
    let (mut json, bin) = split(&bytes);
    json["buffers"][0]["uri"] = json!(format!(
        "data:application/octet-stream;base64,{}",
        STANDARD.encode(&bin)
    ));
    let text = serde_json::to_vec_pretty(&json).unwrap();
    assert_eq!(read_scan(&text).unwrap(), read_scan(&bytes).unwrap());
}

#[test]
fn node_transforms_are_applied() {
    let bytes = sample("skirt_2_panels");
    let moved = edited(&bytes, |j| {
        j["nodes"][0]["translation"] = json!([0.1, 0.0, 0.0]);
        j["nodes"] =
            json!([{"children": [1], "translation": [0.0, 0.2, 0.0]}, j["nodes"][0].clone()]);
    });
    let (a, b) = (read_scan(&bytes).unwrap(), read_scan(&moved).unwrap());
    assert_eq!(a.positions.len(), b.positions.len());
    for (p, q) in a.positions.iter().zip(&b.positions) {
        assert!(close([p[0] + 10.0, p[1] + 20.0, p[2]], *q, 1e-3));
    }
}

#[test]
fn a_scan_in_millimetres_is_rescaled_with_a_note() {
    let bytes = sample("jacket");
    let mm = edited(&bytes, |j| {
        j["nodes"][0]["scale"] = json!([1000.0, 1000.0, 1000.0])
    });
    let (a, b) = (read_scan(&bytes).unwrap(), read_scan(&mm).unwrap());
    assert!(
        b.notes[0].starts_with("unit: millimetres assumed"),
        "{:?}",
        b.notes
    );
    assert!(b.notes[1].starts_with(Y_UP), "{:?}", b.notes);
    for (p, q) in a.positions.iter().zip(&b.positions) {
        assert!(close(*p, *q, 1e-3));
    }
}

#[test]
fn a_z_up_scan_is_turned_y_up_with_a_note() {
    let bytes = sample("pants_straight_sides");
    let half = std::f32::consts::FRAC_1_SQRT_2;
    let z_up = edited(&bytes, |j| {
        j["nodes"][0]["rotation"] = json!([half, 0.0, 0.0, half])
    });
    let (a, b) = (read_scan(&bytes).unwrap(), read_scan(&z_up).unwrap());
    assert!(
        b.notes[1].starts_with("up axis: +Z assumed"),
        "{:?}",
        b.notes
    );
    for (p, q) in a.positions.iter().zip(&b.positions) {
        assert!(close(*p, *q, 1e-3), "{p:?} {q:?}");
    }
}

/// The glTF rotation (x, y, z, w) of a turn by `degrees` about `axis`.
fn quaternion(axis: Vec3, degrees: f32) -> Quat {
    Quat::from_axis_angle(axis, degrees.to_radians())
}

#[test]
fn one_garment_in_five_units_and_seven_orientations_reads_back_the_same() {
    let bytes = sample("tee");
    let canonical = read_scan(&bytes).unwrap();
    // The orientations as the file's node rotation: what turns the garment from the model's
    // frame into the file's (Z up is a quarter turn about X, taking +Y to +Z).
    let z_up = quaternion(Vec3::X, 90.0);
    let orientations = [
        ("Y up", Quat::IDENTITY, "Y up, front towards +Z"),
        ("Z up", z_up, "Z up, front towards −Y"),
        ("yawed 90°", quaternion(Vec3::Y, 90.0), "Y up"),
        ("yawed 35°", quaternion(Vec3::Y, 35.0), "Y up"),
        ("yawed -60°", quaternion(Vec3::Y, -60.0), "Y up"),
        ("Z up, yawed 35°", z_up * quaternion(Vec3::Y, 35.0), "Z up"),
        (
            "Z up, yawed -60°",
            z_up * quaternion(Vec3::Y, -60.0),
            "Z up",
        ),
    ];
    for unit in STANDARD_UNITS {
        for (name, rotation, described) in orientations {
            let scale = 100.0 / unit.cm();
            let file = edited(&bytes, |j| {
                j["nodes"][0]["scale"] = json!([scale, scale, scale]);
                j["nodes"][0]["rotation"] = json!(rotation.to_array());
            });
            let mesh = read_scan(&file).unwrap_or_else(|e| panic!("{unit}, {name}: {e}"));
            let description = mesh.frame.describe();
            assert_eq!(mesh.frame.unit, unit, "{name}: {description}");
            assert!(
                description.starts_with(&format!("read as {unit}, {described}")),
                "{unit}, {name}: {description}"
            );
            // Back as it was, or half way round (the spread cannot tell front from back),
            // within 2 cm: the sample's own widest direction is a degree off X.
            let same = |flip: f32| {
                canonical
                    .positions
                    .iter()
                    .zip(&mesh.positions)
                    .all(|(p, q)| close([p[0] * flip, p[1], p[2] * flip], *q, 2.0))
            };
            assert!(same(1.0) || same(-1.0), "{unit}, {name}: {:?}", mesh.notes);
        }
    }
}

#[test]
fn every_sample_is_read_with_its_up_axis_given_y_up_or_z_up() {
    let z_up = quaternion(Vec3::X, 90.0);
    let mut decided = 0;
    for (name, bytes) in samples() {
        for (rotation, up) in [(Quat::IDENTITY, "Y up"), (z_up, "Z up")] {
            let file = edited(&bytes, |j| {
                j["nodes"][0]["rotation"] = json!(rotation.to_array());
            });
            let mesh = read_scan(&file).unwrap_or_else(|e| panic!("{name}, {up}: {e}"));
            // A file whose surface faces both ways alike is read as glTF's standard has it (Y up).
            if up == "Z up" {
                if mesh.notes[1].contains("glTF's standard") {
                    continue;
                }
                decided += 1;
            }
            let description = mesh.frame.describe();
            assert!(
                description.starts_with(&format!("read as metres, {up}")),
                "{name}, {up}: {description}; {:?}",
                mesh.notes
            );
        }
    }
    // Every Z-up sample is decided: by its shape, by its rims (the wide eight-panel skirt), or
    // by how its surface hangs (the sleeveless tee, whose armholes run up as far as its hem
    // runs across).
    assert_eq!(decided, 19);
}

#[test]
fn the_users_choice_replaces_every_assumption() {
    let bytes = sample("tee");
    let canonical = read_scan(&bytes).unwrap();
    // The tee in decimetres with +X up and its front towards -Z: no reader would guess that.
    let odd = quaternion(Vec3::Z, -90.0) * quaternion(Vec3::Y, 180.0);
    let file = edited(&bytes, |j| {
        j["nodes"][0]["scale"] = json!([10.0, 10.0, 10.0]);
        j["nodes"][0]["rotation"] = json!(odd.to_array());
    });
    let flipped = FrameChoice {
        unit: Some(Unit::Decimetres),
        up: Some(Direction::PlusX),
        flip: true,
        turns: vec![],
    };
    // Two quarter turns about the vertical are the same as the flip.
    let turned = FrameChoice {
        flip: false,
        turns: vec![Axis::Y, Axis::Y],
        ..flipped.clone()
    };
    for choice in [flipped, turned] {
        let mesh = read_scan_as(&file, &choice).unwrap();
        for (p, q) in canonical.positions.iter().zip(&mesh.positions) {
            assert!(close(*p, *q, 1e-2), "{p:?} {q:?}: {:?}", mesh.notes);
        }
        assert_eq!(
            mesh.frame.describe(),
            "read as decimetres, X up, front towards −Z"
        );
    }
}

#[test]
fn a_mesh_no_unit_makes_garment_sized_is_refused_with_every_reading() {
    let (positions, indices) = tube(10, 12);
    // 0.5 across and 9 tall: a pipe, at any scale.
    let pipe: Vec<[f32; 3]> = positions
        .iter()
        .map(|p| [p[0], p[1] * 15.0, p[2]])
        .collect();
    let e = read_scan(&mesh_glb(&pipe, &indices, 4))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("this does not look like a garment: no unit gives it a human size: across × tall × deep, it is 0.500 × 9.000 × 0.500 in the file's units, so 50.000 × 900.000 × 50.000 cm read as metres"),
        "{e}"
    );
    assert!(e.contains("read as inches"), "{e}");
}

#[test]
fn points_and_lines_are_skipped_strips_converted() {
    let bytes = sample("tee_sleeveless");
    let with_points = edited(&bytes, |j| {
        let mut points = j["meshes"][0]["primitives"][0].clone();
        points["mode"] = json!(0);
        j["meshes"][0]["primitives"]
            .as_array_mut()
            .unwrap()
            .push(points);
    });
    let mesh = read_scan(&with_points).unwrap();
    assert_eq!(
        mesh.triangles.len(),
        read_scan(&bytes).unwrap().triangles.len()
    );
    assert_eq!(mesh.notes[3], "skipped 1 points or lines primitive(s)");

    let (positions, _) = tube(20, 16);
    let strip: Vec<u32> = (0..16u32 * 19).flat_map(|i| [i, i + 16]).collect();
    let mesh = read_scan(&mesh_glb(&positions, &strip, 5)).unwrap();
    assert_eq!(mesh.triangles.len(), strip.len() - 2);
    assert_eq!(
        mesh.notes[3],
        "converted 1 triangle strip or fan primitive(s) to triangles"
    );

    let lines_only = mesh_glb(&positions, &strip, 1);
    assert_eq!(
        read_scan(&lines_only).unwrap_err().to_string(),
        "the file contains no triangle meshes (only 1 points or lines primitive(s))"
    );
}

#[test]
fn empty_and_random_bytes_are_not_gltf() {
    assert_eq!(read_scan(&[]), Err(ImportError::Empty));
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for len in [1, 3, 11, 100, 5000] {
        let mut bytes = vec![0u8; len];
        rng.fill_bytes(&mut bytes);
        bytes[0] = 0x80;
        assert_eq!(read_scan(&bytes), Err(ImportError::NotGltf), "{len} bytes");
    }
    assert_eq!(
        read_scan(b"solid garment\nfacet normal 0 0 1\n")
            .unwrap_err()
            .to_string(),
        "this is not a glTF file: expected a .glb (binary glTF 2.0) or a .gltf (JSON) file"
    );
}

#[test]
fn truncated_files_say_so() {
    let bytes = sample("skirt_4_panels");
    for len in [
        2,
        8,
        12,
        19,
        20,
        100,
        1000,
        bytes.len() / 2,
        bytes.len() - 1,
    ] {
        let e = read_scan(&bytes[..len]).unwrap_err();
        assert!(matches!(e, ImportError::Truncated(_)), "{len} bytes: {e}");
    }
    let (json, _) = split(&bytes);
    let text = serde_json::to_vec(&json).unwrap();
    let e = read_scan(&text[..text.len() / 2]).unwrap_err();
    assert!(matches!(e, ImportError::Truncated(_)), "{e}");
    let short_bin = edited(&bytes, |j| {
        j["buffers"][0]["byteLength"] =
            json!(j["buffers"][0]["byteLength"].as_u64().unwrap() + 4096)
    });
    assert!(
        read_scan(&short_bin)
            .unwrap_err()
            .to_string()
            .starts_with("the file is truncated: buffer 0 declares")
    );
}

#[test]
fn a_missing_position_accessor_is_malformed() {
    let bytes = edited(&sample("tee"), |j| {
        j["meshes"][0]["primitives"][1]["attributes"]["POSITION"] = json!(999)
    });
    let e = read_scan(&bytes).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("malformed glTF: mesh 0 primitive 1: POSITION names accessor 999"),
        "{e}"
    );
}

#[test]
fn quantized_positions_are_named() {
    let bytes = edited(&sample("tee"), |j| {
        let a = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
            .as_u64()
            .unwrap() as usize;
        j["accessors"][a]["componentType"] = json!(5123);
    });
    assert_eq!(
        read_scan(&bytes),
        Err(ImportError::Compressed(Compression::Quantization))
    );
}

#[test]
fn an_index_out_of_range_is_malformed() {
    let (positions, mut indices) = tube(10, 12);
    indices[40] = positions.len() as u32;
    assert_eq!(
        read_scan(&mesh_glb(&positions, &indices, 4))
            .unwrap_err()
            .to_string(),
        "malformed glTF: mesh 0 primitive 0: index 120 is out of range for its 120 vertices"
    );
}

#[test]
fn draco_and_meshopt_files_are_refused_plainly() {
    let draco = edited(&sample("dress"), |j| {
        j["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
        j["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
        j["meshes"][0]["primitives"][0]["extensions"] =
            json!({"KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}});
    });
    assert_eq!(
        read_scan(&draco).unwrap_err().to_string(),
        "the mesh is Draco-compressed (KHR_draco_mesh_compression), which this app cannot decode; export the scan again without mesh compression"
    );
    let meshopt = edited(&sample("dress"), |j| {
        j["extensionsRequired"] = json!(["EXT_meshopt_compression"])
    });
    assert_eq!(
        read_scan(&meshopt),
        Err(ImportError::Compressed(Compression::Meshopt))
    );
}

#[test]
fn common_material_requirements_do_not_stop_reading() {
    let bytes = sample("dress");
    let textured = edited(&bytes, |j| {
        j["extensionsUsed"] = json!([
            "KHR_texture_transform",
            "KHR_materials_unlit",
            "KHR_materials_sheen"
        ]);
        j["extensionsRequired"] = json!([
            "KHR_texture_transform",
            "KHR_materials_unlit",
            "KHR_materials_sheen"
        ]);
    });
    assert_eq!(read_scan(&textured).unwrap(), read_scan(&bytes).unwrap());
}

#[test]
fn external_buffers_are_refused() {
    let bytes = edited(&sample("dress"), |j| {
        j["buffers"][0]["uri"] = json!("dress.bin")
    });
    assert_eq!(
        read_scan(&bytes),
        Err(ImportError::ExternalBuffer {
            index: 0,
            uri: "dress.bin".into()
        })
    );
}

#[test]
fn a_single_triangle_is_not_a_garment() {
    let bytes = mesh_glb(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[0, 1, 2],
        4,
    );
    assert_eq!(
        read_scan(&bytes).unwrap_err().to_string(),
        "this does not look like a garment: it has only 1 triangle(s) with an area; a garment scan has at least 100"
    );
}

#[test]
fn sizes_far_from_a_garment_are_refused() {
    let (positions, indices) = tube(10, 12);
    let tiny: Vec<[f32; 3]> = positions.iter().map(|p| p.map(|c| c * 1e-4)).collect();
    let e = read_scan(&mesh_glb(&tiny, &indices, 4)).unwrap_err();
    assert!(matches!(e, ImportError::NotGarmentLike(_)), "{e}");
    assert!(
        e.to_string()
            .contains("no unit gives it a human size: across × tall × deep, it is 5.00e-5 × 6.00e-5 × 5.00e-5 in the file's units"),
        "{e}"
    );
    let flat: Vec<[f32; 3]> = positions.iter().map(|p| [p[0], p[1], 0.0]).collect();
    let e = read_scan(&mesh_glb(&flat, &indices, 4)).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("this does not look like a garment: it is flat"),
        "{e}"
    );
}

#[test]
fn size_limits_are_checked_before_reading() {
    let huge = vec![b' '; 65 * 1024 * 1024];
    assert_eq!(
        read_scan(&huge).unwrap_err().to_string(),
        "the scan is too large: 65.0 MiB, the limit is 64.0 MiB"
    );
    let claims = edited(&mesh_glb(&tube(4, 4).0, &tube(4, 4).1, 4), |j| {
        j["buffers"][0]["byteLength"] = json!(40_000_000u64);
        j["bufferViews"][1]["byteLength"] = json!(30_000_000u64);
        j["accessors"][1]["count"] = json!(7_000_000u64);
    });
    assert_eq!(
        read_scan(&claims),
        Err(ImportError::TooLarge {
            measure: Measure::Triangles,
            found: 2_333_333,
            limit: 2_000_000
        })
    );
}

/// Flips random bytes all over a sample; whatever comes out, nothing may panic.
#[test]
fn corrupted_samples_never_panic() {
    let bytes = sample("tee_sleeveless");
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut outcomes = [0usize; 2];
    for _ in 0..400 {
        let mut b = bytes.clone();
        for _ in 0..1 + rng.next_u32() % 4 {
            let at = rng.next_u32() as usize % b.len();
            b[at] = rng.next_u32() as u8;
        }
        outcomes[read_scan(&b).is_ok() as usize] += 1;
    }
    assert!(outcomes[0] > 0 && outcomes[1] > 0, "{outcomes:?}");
}

/// Rewrites numbers in a sample's JSON (indices, counts, offsets, lengths, component types):
/// every outcome must be a mesh or an error, never a panic.
#[test]
fn corrupted_numbers_in_the_json_never_panic() {
    let bytes = sample("skirt_2_panels");
    let json_end = 20 + u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let digits: Vec<usize> = (20..json_end)
        .filter(|&i| bytes[i].is_ascii_digit())
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut errors = 0;
    for _ in 0..400 {
        let mut b = bytes.clone();
        for _ in 0..1 + rng.next_u32() % 3 {
            let at = digits[rng.next_u32() as usize % digits.len()];
            b[at] = b"0123456789"[rng.next_u32() as usize % 10];
        }
        errors += read_scan(&b).is_err() as usize;
    }
    assert!(errors > 40, "{errors} of 400 corrupted files refused");
}

#[test]
fn sampled_points_lie_on_a_sample_in_cm() {
    let mesh: ScanMesh = read_scan(&sample("jumpsuit")).unwrap();
    let points = sample_points(&mesh, 4096, 5);
    assert_eq!(points.len(), 4096);
    let b = mesh.bounds().unwrap();
    assert!(
        points
            .iter()
            .all(|p| (0..3).all(|k| p[k] >= b.min[k] - 1e-3 && p[k] <= b.max[k] + 1e-3))
    );
    assert_eq!(points, sample_points(&mesh, 4096, 5));
    let json = glb(&split(&sample("jumpsuit")).0, &split(&sample("jumpsuit")).1);
    assert_eq!(read_scan(&json).unwrap(), mesh);
}
