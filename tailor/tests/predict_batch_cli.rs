//! `tailor predict DIR --out OUTDIR`: a folder of scans, one of them broken, in one process, run
//! again (resumed), and in two shards joined by `tailor merge`.

mod common;

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use common::{scratch, summary_rows as summary, tailor};

/// A folder with two sample scans (one in a subfolder) and a file that is no scan.
fn scans() -> PathBuf {
    let dir = scratch("batch", "scans");
    let samples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../public/samples");
    fs::create_dir_all(dir.join("tops")).unwrap();
    fs::copy(samples.join("tee.glb"), dir.join("tops/tee.glb")).unwrap();
    fs::copy(samples.join("skirt_2_panels.glb"), dir.join("skirt.glb")).unwrap();
    fs::write(dir.join("broken.glb"), b"not a glTF file at all").unwrap();
    fs::write(dir.join("notes.txt"), b"not a scan, not read").unwrap();
    dir
}

/// The files of an output folder (the summary's timings left out), by name.
fn outputs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json" || e == "svg"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, fs::read(&p).unwrap())
        })
        .collect()
}

#[test]
fn a_folder_gives_a_pattern_per_scan_a_row_per_file_and_resumes_and_shards_alike() {
    let input = scans();
    let out = scratch("batch", "all");
    let run = tailor(&[
        "predict",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--svg",
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(1), "one scan is broken: {stdout}");
    assert!(stdout.contains("3 scans, 1 failed"), "{stdout}");
    let rows = summary(&out);
    assert_eq!(rows[0].join(","), "file,frame,panels,confidences,,error");
    let files: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
    assert!(files[0].ends_with("broken.glb") && files[1].ends_with("skirt.glb"));
    assert!(files[2].ends_with("tops/tee.glb"), "{files:?}");
    assert!(
        !rows[1][5].is_empty(),
        "the broken file's row says why: {rows:?}"
    );
    assert!(rows[2][5].is_empty() && rows[3][5].is_empty(), "{rows:?}");
    assert_eq!(
        rows[3][2],
        "top_front;top_back;sleeve_lf;sleeve_lb;sleeve_rf;sleeve_rb"
    );
    assert!(rows[3][1].starts_with("read as metres"), "{rows:?}");
    let made = outputs(&out);
    let names: Vec<&str> = made.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        ["skirt.json", "skirt.svg", "tops__tee.json", "tops__tee.svg"]
    );
    let tee = pattern::Pattern::from_json(std::str::from_utf8(&made["tops__tee.json"]).unwrap());
    assert_eq!(tee.unwrap().panels.len(), 6);

    // Run again: the finished scans are skipped (their files untouched), the broken one retried.
    let modified = fs::metadata(out.join("skirt.json"))
        .unwrap()
        .modified()
        .unwrap();
    let again = tailor(&[
        "predict",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--svg",
    ]);
    assert_eq!(again.status.code(), Some(1));
    assert_eq!(
        fs::metadata(out.join("skirt.json"))
            .unwrap()
            .modified()
            .unwrap(),
        modified
    );
    assert_eq!(summary(&out), rows);

    // Two shards, merged, make the same files and the same rows.
    let mut shards = Vec::new();
    for shard in ["0/2", "1/2"] {
        let dir = scratch("batch", &format!("shard{}", &shard[..1]));
        tailor(&[
            "predict",
            input.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
            "--svg",
            "--shard",
            shard,
        ]);
        shards.push(dir);
    }
    let merged = scratch("batch", "merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|s| s.to_str().unwrap()));
    let run = tailor(&args);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(
        outputs(&merged),
        made,
        "the shards' files are the single run's, byte for byte"
    );
    assert_eq!(summary(&merged), rows);
}
