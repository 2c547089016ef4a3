//! `tailor predict DIR|MANIFEST --out OUTDIR [--svg] [--shard I/N]`: many scans' patterns.
//!
//! The scans are every .glb/.gltf under DIR (recursively), or the paths listed one a line in a
//! MANIFEST file (relative to its folder; blank lines and lines starting with `#` skipped),
//! taken in the order of their paths. Each gets `OUTDIR/<name>.json` (and `<name>.svg`), its name
//! its path below DIR with `/` as `__` (a manifest's: the file's stem, `-2`, `-3`, … after
//! repeats).
//!
//! `OUTDIR/summary.csv` has one row per scan, appended as each finishes and put in path order at
//! the end:
//! `file,frame,panels,confidences,seconds,error` (panels as `slot;slot;…`, confidences as
//! `slot:0.99;…`, an empty error for a pattern). A bad file gets its row with the error and the
//! batch goes on. Run again, the batch skips every scan whose pattern and row are there (errors
//! are tried again). `--shard I/N` takes the scans whose position in the path order is I modulo
//! N, so that N processes share a batch.

use std::collections::{BTreeMap, HashMap};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use pattern::export::svg::{SvgOptions, to_svg};
use predict::PatternPredictor;
use scan_import::{FrameChoice, read_scan_as};

use super::predict::predict_mesh;
use super::shard::Shard;
use crate::peak_memory::peak_memory_clause;

/// The header of `summary.csv`.
const HEADER: &str = "file,frame,panels,confidences,seconds,error";

/// What a batch is asked to do.
pub struct Batch<'a> {
    /// The folder or manifest of scans.
    pub input: &'a Path,
    /// The output folder.
    pub out: &'a Path,
    /// Whether to draw SVGs too.
    pub svg: bool,
    /// This process's part of the batch.
    pub shard: Shard,
    /// The frame overrides, for every scan alike.
    pub choice: &'a FrameChoice,
    /// The point sampling's seed.
    pub seed: u64,
    /// A prompt applied to every scan.
    pub prompt: Option<&'a str>,
}

/// Whether `path` names a batch (a folder, or a manifest that is not a scan).
pub fn is_batch(path: &Path) -> bool {
    path.is_dir() || !matches!(extension(path).as_deref(), Some("glb" | "gltf"))
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_lowercase)
}

/// The scans of a batch with their output names, in path order.
pub fn batch_scans(input: &Path) -> Result<Vec<(PathBuf, String)>> {
    let mut found: Vec<(PathBuf, String)> = Vec::new();
    if input.is_dir() {
        let mut paths = Vec::new();
        collect_scans(input, &mut paths)?;
        paths.sort();
        for path in paths {
            let relative = path.strip_prefix(input).unwrap_or(&path).with_extension("");
            let name = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("__");
            found.push((path, name));
        }
    } else {
        let text = fs::read_to_string(input)
            .with_context(|| format!("reading the manifest {}", input.display()))?;
        let base = input.parent().unwrap_or(Path::new("."));
        let mut paths: Vec<PathBuf> = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .map(|l| base.join(l))
            .collect();
        paths.sort();
        let mut seen: HashMap<String, usize> = HashMap::new();
        for path in paths {
            let stem = path
                .file_stem()
                .map_or("scan".into(), |s| s.to_string_lossy().into_owned());
            let count = seen.entry(stem.clone()).or_insert(0);
            *count += 1;
            let name = if *count == 1 {
                stem
            } else {
                format!("{stem}-{count}")
            };
            found.push((path, name));
        }
    }
    if found.is_empty() {
        bail!(
            "{} holds no .glb or .gltf scan (a manifest lists one path a line)",
            input.display()
        );
    }
    Ok(found)
}

/// Every .glb/.gltf file under `dir`, sorted by path.
fn collect_scans(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    let mut entries: Vec<PathBuf> = fs::read_dir(dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .map(|e| e.map(|e| e.path()))
        .collect::<std::io::Result<_>>()?;
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect_scans(&path, out)?;
        } else if matches!(extension(&path).as_deref(), Some("glb" | "gltf")) {
            out.push(path);
        }
    }
    Ok(())
}

/// One row of the summary.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Row {
    pub(crate) file: String,
    frame: String,
    panels: String,
    confidences: String,
    seconds: String,
    error: String,
}

impl Row {
    fn to_csv(&self) -> String {
        [
            &self.file,
            &self.frame,
            &self.panels,
            &self.confidences,
            &self.seconds,
            &self.error,
        ]
        .map(|f| csv_field(f))
        .join(",")
    }
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
pub(crate) fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The fields of one CSV line (quoted fields with doubled quotes).
fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().expect("one field").push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(String::new()),
            (c, _) => fields.last_mut().expect("one field").push(c),
        }
    }
    fields
}

/// The rows of an existing summary, by file.
pub(crate) fn read_summary(path: &Path) -> BTreeMap<String, Row> {
    let Ok(text) = fs::read_to_string(path) else {
        return BTreeMap::new();
    };
    text.lines()
        .skip(1)
        .filter_map(|line| {
            let f = csv_fields(line);
            (f.len() == 6).then(|| {
                let row = Row {
                    file: f[0].clone(),
                    frame: f[1].clone(),
                    panels: f[2].clone(),
                    confidences: f[3].clone(),
                    seconds: f[4].clone(),
                    error: f[5].clone(),
                };
                (row.file.clone(), row)
            })
        })
        .collect()
}

/// Writes the whole summary (to a temporary file renamed over it, so a stop never leaves half).
pub(crate) fn write_summary(path: &Path, rows: &[Row]) -> Result<()> {
    let mut text = String::from(HEADER);
    text.push('\n');
    for row in rows {
        text += &row.to_csv();
        text.push('\n');
    }
    let partial = path.with_extension("csv.partial");
    fs::write(&partial, text).with_context(|| format!("writing {}", partial.display()))?;
    fs::rename(&partial, path).with_context(|| format!("writing {}", path.display()))
}

/// Runs a batch; the exit code is 1 when some scan failed (its row says why).
pub fn run_batch(predictor: &PatternPredictor, batch: &Batch) -> Result<ExitCode> {
    let scans: Vec<(PathBuf, String)> = batch_scans(batch.input)?
        .into_iter()
        .enumerate()
        .filter(|(k, _)| batch.shard.takes(*k))
        .map(|(_, s)| s)
        .collect();
    fs::create_dir_all(batch.out).with_context(|| format!("creating {}", batch.out.display()))?;
    let summary_path = batch.out.join("summary.csv");
    let mut done = read_summary(&summary_path);
    let bar = ProgressBar::new(scans.len() as u64).with_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} scans, {eta} left  {msg}")
            .expect("a valid template"),
    );
    // Rows are appended as scans finish (a stopped batch keeps them) and the whole summary is
    // rewritten in path order at the end.
    if !summary_path.exists() {
        fs::write(&summary_path, format!("{HEADER}\n"))
            .with_context(|| format!("writing {}", summary_path.display()))?;
    }
    let mut appended = fs::OpenOptions::new()
        .append(true)
        .open(&summary_path)
        .with_context(|| format!("opening {}", summary_path.display()))?;
    let mut rows = Vec::with_capacity(scans.len());
    let mut failed = 0;
    for (path, name) in &scans {
        let file = path.display().to_string();
        let json = batch.out.join(format!("{name}.json"));
        let finished = done
            .get(&file)
            .filter(|row| row.error.is_empty() && json.exists());
        let row = match finished {
            Some(row) => row.clone(),
            None => {
                bar.set_message(name.clone());
                let row = predict_one(predictor, batch, path, name, &file);
                if !row.error.is_empty() {
                    failed += 1;
                }
                writeln!(appended, "{}", row.to_csv())
                    .with_context(|| format!("writing {}", summary_path.display()))?;
                row
            }
        };
        done.insert(file, row.clone());
        rows.push(row);
        bar.inc(1);
    }
    write_summary(&summary_path, &rows)?;
    bar.finish_and_clear();
    println!(
        "{} scans, {} failed -> {}{}",
        scans.len(),
        failed,
        summary_path.display(),
        peak_memory_clause()
    );
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// One scan of the batch: its files written, its row made (with the error when it failed).
fn predict_one(
    predictor: &PatternPredictor,
    batch: &Batch,
    path: &Path,
    name: &str,
    file: &str,
) -> Row {
    let started = Instant::now();
    let mut row = Row {
        file: file.to_string(),
        ..Row::default()
    };
    let result = (|| -> Result<()> {
        let bytes = fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        let mesh = read_scan_as(&bytes, batch.choice)?;
        row.frame = mesh.frame.describe();
        let result = predict_mesh(predictor, &mesh, batch.seed, batch.prompt, &[])?;
        let predicted = &result.predicted;
        let slot_names: Vec<&str> = predicted
            .panel_slots
            .iter()
            .map(|(n, _)| n.as_str())
            .collect();
        row.panels = slot_names.join(";");
        row.confidences = predicted
            .panel_slots
            .iter()
            .map(|(n, s)| format!("{n}:{:.3}", predicted.confidences[*s]))
            .collect::<Vec<_>>()
            .join(";");
        let json = batch.out.join(format!("{name}.json"));
        fs::write(&json, predicted.pattern.to_json())
            .with_context(|| format!("writing {}", json.display()))?;
        if batch.svg {
            let svg = batch.out.join(format!("{name}.svg"));
            fs::write(&svg, to_svg(&predicted.pattern, &SvgOptions::default()))
                .with_context(|| format!("writing {}", svg.display()))?;
        }
        Ok(())
    })();
    if let Err(e) = result {
        // One line per row: the summary is read back line by line.
        row.error = format!("{e:#}").replace(['\n', '\r'], "; ");
    }
    row.seconds = format!("{:.3}", started.elapsed().as_secs_f64());
    row
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_with_commas_and_quotes_round_trip() {
        let row = Row {
            file: "a, b.glb".into(),
            frame: "read as \"metres\"".into(),
            error: "no garment, here".into(),
            ..Row::default()
        };
        let line = row.to_csv();
        assert!(
            line.starts_with("\"a, b.glb\",\"read as \"\"metres\"\"\""),
            "{line}"
        );
        let back = csv_fields(&line);
        assert_eq!(back.len(), 6, "{back:?}");
        assert_eq!(back[0], "a, b.glb");
        assert_eq!(back[1], "read as \"metres\"");
        assert_eq!(back[5], "no garment, here");
    }
}
