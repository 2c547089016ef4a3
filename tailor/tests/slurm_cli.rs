//! `scripts/slurm/` on a real single-node Slurm (munged, slurmctld and slurmd on 127.0.0.1,
//! started by `scripts/slurm/local-cluster` and stopped afterwards): a 4-task array of `tailor
//! datagen` and one of a batch `tailor predict`, each merged by its dependent job, give the files
//! of the single-process runs.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{assert_same_files, scratch, summary_rows, tailor, tailor_ok};

/// The folder of the Slurm scripts.
fn slurm_scripts() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/slurm")
}

/// A local Slurm cluster of the test's own, stopped when dropped.
struct LocalSlurm {
    dir: PathBuf,
}

impl LocalSlurm {
    /// Starts the cluster with its files in `dir` (installing Slurm and munge when missing).
    fn start(dir: PathBuf) -> LocalSlurm {
        let out = Command::new(slurm_scripts().join("local-cluster"))
            .arg("start")
            .arg(&dir)
            .output()
            .expect("the script runs");
        assert!(
            out.status.success(),
            "local Slurm did not start: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        LocalSlurm { dir }
    }

    /// `scripts/slurm/submit --wait ARGS` against this cluster, with the tests' `tailor`.
    fn submit_and_wait(&self, args: &[&str]) -> Output {
        Command::new(slurm_scripts().join("submit"))
            .arg("--wait")
            .args(args)
            .env("SLURM_CONF", self.dir.join("slurm.conf"))
            .env("TAILOR", env!("CARGO_BIN_EXE_tailor"))
            .output()
            .expect("the script runs")
    }
}

impl Drop for LocalSlurm {
    fn drop(&mut self) {
        let _ = Command::new(slurm_scripts().join("local-cluster"))
            .arg("stop")
            .arg(&self.dir)
            .status();
    }
}

/// Fails the test, with the job's messages and its tasks' logs, unless the submission succeeded.
fn assert_submitted_and_done(run: &Output, out: &Path) {
    let logs: String = fs::read_dir(out.with_extension("shards"))
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "out"))
                .map(|p| fs::read_to_string(&p).unwrap_or_default())
                .collect()
        })
        .unwrap_or_default();
    assert!(
        run.status.success(),
        "the Slurm jobs failed: {}{}\n{logs}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
}

/// Each array task's log (`slurm-<job>_<task>.out`), by task.
fn task_logs(out: &Path) -> Vec<String> {
    let mut logs: Vec<(usize, String)> = fs::read_dir(out.with_extension("shards"))
        .unwrap()
        .filter_map(|e| {
            let path = e.unwrap().path();
            let name = path.file_name()?.to_str()?.to_string();
            let task = name.strip_prefix("slurm-")?.strip_suffix(".out")?;
            let (_, index) = task.split_once('_')?;
            Some((index.parse().ok()?, fs::read_to_string(&path).ok()?))
        })
        .collect();
    logs.sort();
    logs.into_iter().map(|(_, log)| log).collect()
}

#[test]
fn four_task_slurm_arrays_of_datagen_and_predict_merge_into_the_single_process_runs() {
    let cluster = LocalSlurm::start(scratch("slurm", "cluster"));
    let work = scratch("slurm", "work");

    // Datagen: 4 garments, one a task, against the same run in one process.
    let settings = [
        "--per-type",
        "4",
        "--seed",
        "11",
        "--types",
        "skirt_2_panels",
        "--points",
        "1024",
    ];
    let one = work.join("one");
    let mut args = vec!["datagen", "--out", one.to_str().unwrap(), "--quiet"];
    args.extend(settings);
    tailor_ok(&args);
    let data = work.join("data");
    let mut args = vec!["datagen", "4", data.to_str().unwrap()];
    args.extend(settings);
    let run = cluster.submit_and_wait(&args);
    assert_submitted_and_done(&run, &data);
    assert_same_files(&one, &data, &[]);
    let logs = task_logs(&data);
    assert_eq!(logs.len(), 4, "one log per task: {logs:?}");
    for (task, log) in logs.iter().enumerate() {
        assert!(
            log.contains(&format!("datagen shard {task}/4"))
                && log.contains("1 of 1 items accepted")
                && log.contains("peak memory"),
            "{log}"
        );
    }

    // Batch predict: 5 files (one broken) in 4 tasks, against the same batch in one process.
    let scans = work.join("scans");
    fs::create_dir_all(scans.join("tops")).unwrap();
    let samples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../public/samples");
    for (from, to) in [
        ("tee.glb", "tops/tee.glb"),
        ("jacket.glb", "tops/jacket.glb"),
        ("skirt_2_panels.glb", "skirt.glb"),
        ("pants_straight_sides.glb", "pants.glb"),
    ] {
        fs::copy(samples.join(from), scans.join(to)).unwrap();
    }
    fs::write(scans.join("broken.glb"), b"not a glTF file").unwrap();
    let single = work.join("single");
    let batch = [scans.to_str().unwrap(), "--out", single.to_str().unwrap()];
    let alone = tailor(&[&["predict"], &batch[..], &["--svg"]].concat());
    assert_eq!(alone.status.code(), Some(1), "one scan is broken");
    let patterns = work.join("patterns");
    let run = cluster.submit_and_wait(&[
        "predict",
        "4",
        patterns.to_str().unwrap(),
        scans.to_str().unwrap(),
        "--svg",
    ]);
    assert_submitted_and_done(&run, &patterns);
    let rows = summary_rows(&patterns);
    assert_eq!(rows, summary_rows(&single));
    assert_eq!(rows.len(), 6, "a header and a row per file: {rows:?}");
    assert!(
        rows[1][0].ends_with("broken.glb") && !rows[1][5].is_empty(),
        "{rows:?}"
    );
    // The patterns and drawings byte for byte; the summary's rows above, times aside.
    assert_same_files(&single, &patterns, &["summary.csv"]);
    let logs = task_logs(&patterns);
    assert_eq!(logs.len(), 4, "{logs:?}");
    assert!(
        logs[0].contains("some scans of shard 0 failed"),
        "broken.glb, the first file, is shard 0's: {}",
        logs[0]
    );
    for log in &logs {
        assert!(log.contains("peak memory"), "{log}");
    }
    drop(cluster);
}
