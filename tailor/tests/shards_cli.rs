//! `tailor datagen --shard I/N` and `tailor merge`: a dataset made in two shards and merged is
//! the one made in one process, file for file and byte for byte (but the `*.log` times).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tailor(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_tailor"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(
        out.status.success(),
        "tailor {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("tailor-shards-{}", std::process::id()))
        .join(name);
    let _ = fs::remove_dir_all(&dir);
    dir
}

/// Every file under `dir` but the `*.log` ones, by path below it.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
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

#[test]
fn a_dataset_made_in_two_shards_and_merged_is_the_one_made_at_once() {
    let settings = [
        "--per-type",
        "3",
        "--seed",
        "11",
        "--types",
        "skirt_2_panels",
        "--points",
        "1024",
        "--quiet",
    ];
    let one = scratch("one");
    let mut args = vec!["datagen", "--out", one.to_str().unwrap()];
    args.extend(settings);
    tailor(&args);
    let mut shards = Vec::new();
    for shard in ["0/2", "1/2"] {
        let dir = scratch(&format!("shard{}", &shard[..1]));
        let mut args = vec!["datagen", "--out", dir.to_str().unwrap(), "--shard", shard];
        args.extend(settings);
        tailor(&args);
        shards.push(dir);
    }
    let first = files(&shards[0]);
    assert!(
        first.contains_key(Path::new("skirt_2_panels/00000/points.bin"))
            && first.contains_key(Path::new("skirt_2_panels/00002/points.bin"))
            && !first.contains_key(Path::new("skirt_2_panels/00001/points.bin")),
        "shard 0 of 2 makes items 0 and 2: {:?}",
        first.keys().collect::<Vec<_>>()
    );
    let merged = scratch("merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|s| s.to_str().unwrap()));
    tailor(&args);
    let (single, joined) = (files(&one), files(&merged));
    assert_eq!(
        single.keys().collect::<Vec<_>>(),
        joined.keys().collect::<Vec<_>>()
    );
    for (path, bytes) in &single {
        assert!(joined[path] == *bytes, "{} differs", path.display());
    }
    assert!(
        merged.join("stats.log").is_file()
            && merged.join("skirt_2_panels/00001/drape.log").is_file()
    );
}
