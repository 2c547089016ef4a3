//! DXF-ASTM read by a second reader: Python's ezdxf (installed by `scripts/test`) opens every
//! template's export through `tests/read_astm.py`, audits it, and finds one block per piece with
//! ASTM's layers, its piece text, notches, and a boundary and sew line of the panel's size.

use std::path::{Path, PathBuf};
use std::process::Command;

use pattern::export::dxf::astm::SAMPLE_SIZE;
use pattern::export::dxf::{AstmOptions, to_astm_dxf};
use pattern::templates::{TEMPLATES, template};
use serde_json::Value;

/// What `read_astm.py` makes of the files at `paths`, one entry each.
fn read_with_ezdxf(paths: &[PathBuf]) -> Vec<Value> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/read_astm.py");
    let output = Command::new("python3")
        .arg(&script)
        .args(paths)
        .output()
        .expect("python3 runs");
    assert!(
        output.status.success(),
        "ezdxf could not read the files (scripts/test installs ezdxf with pip): {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("the script prints a JSON list")
}

#[test]
fn ezdxf_reads_every_template_as_one_block_per_piece_on_the_astm_layers() {
    let dir = std::env::temp_dir().join(format!("astm-ezdxf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let paths: Vec<PathBuf> = TEMPLATES
        .iter()
        .map(|(name, _)| {
            let path = dir.join(format!("{name}.dxf"));
            let t = template(name).unwrap();
            std::fs::write(&path, to_astm_dxf(&t, &AstmOptions::default())).unwrap();
            path
        })
        .collect();
    let all = read_with_ezdxf(&paths);
    assert_eq!(all.len(), TEMPLATES.len());
    for ((name, _), read) in TEMPLATES.iter().zip(&all) {
        let t = template(name).unwrap();
        assert_eq!(read["version"], "AC1009", "{name}");
        assert_eq!(read["audit_errors"], 0, "{name}");
        let blocks = read["blocks"].as_object().unwrap();
        let mut pieces: Vec<&String> = blocks.keys().collect();
        pieces.sort();
        assert_eq!(pieces, t.panels.keys().collect::<Vec<_>>(), "{name}");
        assert_eq!(read["inserts"].as_array().unwrap().len(), t.panels.len());
        assert_eq!(read["style_text"][0], "Style Name: pattern");
        for (piece, block) in blocks {
            let what = format!("{name}/{piece}");
            let layers: Vec<&str> = block["layers"]
                .as_array()
                .unwrap()
                .iter()
                .map(|l| l.as_str().unwrap())
                .collect();
            for layer in ["1", "2", "7", "14", "84", "87"] {
                assert!(
                    layers.contains(&layer),
                    "{what}: layer {layer} in {layers:?}"
                );
            }
            assert!(!layers.contains(&"0"), "{what}: layer 0 is not used");
            assert_eq!(
                block["piece_text"],
                serde_json::json!([
                    format!("Piece Name: {piece}"),
                    format!("Size: {SAMPLE_SIZE}"),
                    "Quantity: 1"
                ]),
                "{what}"
            );
            let stitched = t
                .stitches
                .iter()
                .flat_map(|s| &s.sides)
                .filter(|s| s.panel == *piece);
            if stitched.count() > 0 {
                assert!(block["notches"].as_u64().unwrap() > 0, "{what}: notches");
            }
            let sewn_mm2 = t.panels[piece].area() * 100.0;
            let sew = &block["sew"][0];
            let boundary = &block["boundary"][0];
            assert_eq!(
                (sew["closed"].as_bool(), boundary["closed"].as_bool()),
                (Some(true), Some(true))
            );
            let sew_area = sew["area_mm2"].as_f64().unwrap();
            assert!(
                (sew_area - sewn_mm2).abs() < 0.01 * sewn_mm2,
                "{what}: {sew_area} mm²"
            );
            assert!(
                boundary["area_mm2"].as_f64().unwrap() > sew_area,
                "{what}: the cut line is outside"
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
