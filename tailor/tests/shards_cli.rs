//! `tailor datagen --shard I/N` and `tailor merge`: a dataset made in two shards and merged is
//! the one made in one process, file for file and byte for byte (but the `*.log` times).

mod common;

use std::fs;
use std::path::Path;

use common::{assert_same_files, files_without_logs, scratch, tailor, tailor_ok};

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
    let one = scratch("shards", "one");
    let mut args = vec!["datagen", "--out", one.to_str().unwrap()];
    args.extend(settings);
    tailor_ok(&args);
    let mut shards = Vec::new();
    for shard in ["0/2", "1/2"] {
        let dir = scratch("shards", &format!("shard{}", &shard[..1]));
        let mut args = vec!["datagen", "--out", dir.to_str().unwrap(), "--shard", shard];
        args.extend(settings);
        tailor_ok(&args);
        shards.push(dir);
    }
    let first = files_without_logs(&shards[0]);
    assert!(
        first.contains_key(Path::new("skirt_2_panels/00000/points.bin"))
            && first.contains_key(Path::new("skirt_2_panels/00002/points.bin"))
            && !first.contains_key(Path::new("skirt_2_panels/00001/points.bin")),
        "shard 0 of 2 makes items 0 and 2: {:?}",
        first.keys().collect::<Vec<_>>()
    );
    let merged = scratch("shards", "merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|s| s.to_str().unwrap()));
    tailor_ok(&args);
    assert_same_files(&one, &merged, &[]);
    assert!(
        merged.join("stats.log").is_file()
            && merged.join("skirt_2_panels/00001/drape.log").is_file()
    );

    // A shard that has not finished (no stats.json yet) is named, and nothing is merged.
    fs::remove_file(shards[1].join("stats.json")).unwrap();
    let early = scratch("shards", "early");
    let mut args = vec!["merge", "--out", early.to_str().unwrap()];
    args.extend(shards.iter().map(|s| s.to_str().unwrap()));
    let refused = tailor(&args);
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && message.contains("shard1 is unfinished"),
        "{message}"
    );
    assert!(!early.join("manifest.json").exists());
}
