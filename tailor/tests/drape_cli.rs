//! End-to-end tests of `tailor drape` on bundled templates (coarse cloth, so that they run in
//! seconds in debug builds).

use std::process::Command;

fn template(name: &str) -> String {
    format!(
        "{}/../pattern/data/templates/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn drape_writes_a_glb_and_png_and_reports_failed_checks() {
    let dir = std::env::temp_dir().join(format!("tailor-drape-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (glb, png) = (dir.join("skirt.glb"), dir.join("skirt.png"));
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(["drape", &template("skirt_2_panels"), "--edge", "4", "--glb"])
        .arg(&glb)
        .arg("--png")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("max stretch"));
    let bytes = std::fs::read(&glb).unwrap();
    assert_eq!(&bytes[..4], b"glTF");
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);

    let fitted = dir.join("wb_pants.glb");
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args([
            "drape",
            &template("wb_pants_straight"),
            "--edge",
            "4",
            "--glb",
        ])
        .arg(&fitted)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the body is fitted to the 52 cm waistband: {}",
        String::from_utf8_lossy(&out.stderr)
    );

    let hood = dir.join("tee_hood.glb");
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(["drape", &template("tee_hood"), "--edge", "4", "--glb"])
        .arg(&hood)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the hood is sewn untwisted, so it closes round the neck: {}",
        String::from_utf8_lossy(&out.stderr)
    );

    let apose = dir.join("skirt_apose.glb");
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(["drape", &template("skirt_4_panels"), "--edge", "4"])
        .args(["--body", "apose", "--glb"])
        .arg(&apose)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "a skirt drapes on the A-pose body: {}",
        String::from_utf8_lossy(&out.stderr)
    );

    let mut torn: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(template("skirt_2_panels")).unwrap())
            .unwrap();
    let panels = torn["pattern"]["panels"].as_object_mut().unwrap();
    let (_, panel) = panels.iter_mut().next().unwrap();
    for vertex in panel["vertices"].as_array_mut().unwrap() {
        for coordinate in vertex.as_array_mut().unwrap() {
            *coordinate = serde_json::json!(coordinate.as_f64().unwrap() * 0.3);
        }
    }
    let torn_path = dir.join("torn.json");
    std::fs::write(&torn_path, torn.to_string()).unwrap();
    let failed = dir.join("torn.glb");
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .arg("drape")
        .arg(&torn_path)
        .args(["--edge", "4", "--glb"])
        .arg(&failed)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(1),
        "a panel shrunk to 30% cannot be sewn to its full-size neighbour without over-stretching"
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("fails the checks"));
    assert!(
        failed.is_file(),
        "outputs are written even when the checks fail"
    );
    std::fs::remove_dir_all(&dir).ok();
}
