//! What the tests of `tailor` share: running it, scratch folders, the fixture dataset, and
//! reading a dataset's files or a batch's summary with the times left out.

// Each test binary uses its own part of these.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `tailor` binary built with the tests.
pub fn tailor(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `tailor` and fails the test, with its messages, when it does not succeed.
pub fn tailor_ok(args: &[&str]) -> Output {
    let out = tailor(args);
    assert!(
        out.status.success(),
        "tailor {args:?}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The training crate's two-garment fixture dataset (a tee and a two-panel skirt) copied into
/// `dir/dataset`, with both garments in each of `splits`.
pub fn fixture_dataset(dir: &Path, splits: &[&str]) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../training/tests/fixtures/dataset");
    let data = dir.join("dataset");
    for item in ["tee/00000", "skirt_2_panels/00000"] {
        fs::create_dir_all(data.join(item)).unwrap();
        for file in ["points.bin", "masks.bin", "meta.json", "pattern.json"] {
            fs::copy(source.join(item).join(file), data.join(item).join(file)).unwrap();
        }
    }
    fs::create_dir_all(data.join("splits")).unwrap();
    for split in splits {
        fs::write(
            data.join(format!("splits/{split}.txt")),
            "tee/00000\nskirt_2_panels/00000\n",
        )
        .unwrap();
    }
    data
}

/// A new, empty folder `name` of this test process's own, below `group`.
pub fn scratch(group: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("tailor-{group}-{}", std::process::id()))
        .join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every file under `dir` but the `*.log` ones (the times), by path below it.
pub fn files_without_logs(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for entry in fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(root, &path, out);
            } else if path.extension().is_none_or(|e| e != "log") {
                let relative = path.strip_prefix(root).unwrap().to_path_buf();
                out.insert(relative, fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Fails the test unless the two trees hold the same files, byte for byte, but their logs and
/// the files named in `except` (paths below the trees' roots).
pub fn assert_same_files(expected: &Path, actual: &Path, except: &[&str]) {
    let kept = |dir: &Path| {
        let mut files = files_without_logs(dir);
        files.retain(|path, _| !except.iter().any(|e| path == Path::new(e)));
        files
    };
    let (expected_files, actual_files) = (kept(expected), kept(actual));
    assert_eq!(
        expected_files.keys().collect::<Vec<_>>(),
        actual_files.keys().collect::<Vec<_>>(),
        "{} and {} hold different files",
        expected.display(),
        actual.display()
    );
    for (path, bytes) in &expected_files {
        assert!(actual_files[path] == *bytes, "{} differs", path.display());
    }
}

/// A CSV line's fields (commas inside quotes kept, doubled quotes undone).
pub fn csv_fields(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    let mut last = ' ';
    for c in line.chars() {
        match c {
            '"' if quoted => quoted = false,
            '"' => {
                if last == '"' {
                    out.last_mut().unwrap().push('"');
                }
                quoted = true;
            }
            ',' if !quoted => out.push(String::new()),
            c => out.last_mut().unwrap().push(c),
        }
        last = c;
    }
    out
}

/// A batch's `summary.csv` rows as fields, the seconds column blanked.
pub fn summary_rows(dir: &Path) -> Vec<Vec<String>> {
    fs::read_to_string(dir.join("summary.csv"))
        .unwrap()
        .lines()
        .map(|l| {
            let mut f = csv_fields(l);
            assert_eq!(f.len(), 6, "{l}");
            f[4] = String::new();
            f
        })
        .collect()
}
