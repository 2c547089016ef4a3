//! The training dataset: sample patterns from templates, drape them, and write point clouds,
//! scans and ground truth, in parallel, resumably and deterministically by seed.
//!
//! Layout under the output folder:
//! - `manifest.json`: the settings (seed, types, points per cloud, mesh edge, formats).
//! - `<type>/<index:05>/pattern.json`: the ground-truth pattern (Korosteleva JSON, cm).
//! - `<type>/<index:05>/points.bin`: the full surface sample, see [`crate::points_file`].
//! - `<type>/<index:05>/scan.bin`: the scan-imitation subset of it, with noise.
//! - `<type>/<index:05>/masks.bin`: every panel's mask (fill and corner heatmap) in the
//!   canonical frame, see [`crate::masks_file`].
//! - `<type>/<index:05>/drape.log`: the item's drape times (`{"drape_ms": [...]}`), apart from
//!   the data because they differ from run to run.
//! - `<type>/<index:05>/meta.json`: written last, so its presence marks the item done: whether
//!   it was accepted, the seed and attempt used, the panels and their class slots, the quality
//!   figures and every rejected attempt with its reasons; with `body_shapes`, the body it was
//!   graded to and draped on (`body`: build, height and girth factors, see
//!   [`crate::body_shape`]).
//! - `splits/{train,valid,test_seen,valid_unseen,test_unseen}.txt`: accepted item folders, one
//!   per line. Seen types split 80/10/10 into train, valid and test_seen; unseen types, never
//!   trained on, 30/70 into valid_unseen (for choosing recipes and checkpoints) and test_unseen.
//! - `stats.json`: per type, items, attempts, rejections by reason and the share of points the
//!   scans keep; `stats.log`: the run's time and throughput.
//!
//! Everything but the `*.log` files is the same, byte for byte, for the same settings, however
//! the run is split: a run with `shard` makes the items whose position in the type-then-index
//! order is `index` modulo `count`, and [`merge`] joins the shards' folders.

use std::collections::BTreeMap;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use pattern::grading::graded;
use pattern::{classes, sampling, templates};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::body::{Body, BodyPose};
use crate::body_shape::BodyShape;
use crate::cloud::sample_surface;
use crate::drape::{DrapeParams, drape};
use crate::points_file::{LabelledCloud, NO_SLOT, encode};
use crate::scan::{ScanParams, scan};

/// Settings of a dataset run.
#[derive(Clone, Debug)]
pub struct DatagenConfig {
    /// The output folder.
    pub out: PathBuf,
    /// Items per garment type.
    pub per_type: usize,
    /// Items per unseen garment type (test only), when it differs from `per_type`.
    pub per_unseen: Option<usize>,
    /// The run's seed; every item's seed derives from it.
    pub seed: u64,
    /// The garment types (template names).
    pub types: Vec<String>,
    /// Points per surface sample.
    pub points: usize,
    /// Samples drawn per item before it is given up as failed.
    pub attempts: u32,
    /// The body's pose.
    pub pose: BodyPose,
    /// Whether each garment is graded to and draped on a body of its own shape
    /// ([`BodyShape::sample`] of its seed); all on the shipped body when false.
    pub body_shapes: bool,
    /// Drape settings.
    pub drape: DrapeParams,
    /// Scan-imitation settings.
    pub scan: ScanParams,
    /// This run's part of the items, as (index, count); all of them when `None`.
    pub shard: Option<(usize, usize)>,
}

impl DatagenConfig {
    /// Defaults for `out`, `per_type`, `seed` and all 19 garment types.
    pub fn new(out: impl Into<PathBuf>, per_type: usize, seed: u64) -> Self {
        DatagenConfig {
            out: out.into(),
            per_type,
            per_unseen: None,
            seed,
            types: templates::GARMENT_TYPES
                .iter()
                .map(|s| s.to_string())
                .collect(),
            points: 4096,
            attempts: 4,
            pose: BodyPose::TPose,
            body_shapes: false,
            drape: DrapeParams::default(),
            scan: ScanParams::default(),
            shard: None,
        }
    }

    /// How many items of `garment_type` the run makes.
    pub fn items_of_type(&self, garment_type: &str) -> usize {
        match self.per_unseen {
            Some(n) if templates::UNSEEN_TYPES.contains(&garment_type) => n,
            _ => self.per_type,
        }
    }
}

/// Which part of the protocol (FACTS §5) an item belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Split {
    /// Training items of seen types (80%).
    Train,
    /// Validation items of seen types (10%).
    Valid,
    /// Test items of seen types (10%).
    TestSeen,
    /// Validation items of unseen types (30%): other designs of the types training never sees.
    ValidUnseen,
    /// Test items of unseen types (70%).
    TestUnseen,
}

impl Split {
    /// The split's file name stem.
    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Valid => "valid",
            Split::TestSeen => "test_seen",
            Split::ValidUnseen => "valid_unseen",
            Split::TestUnseen => "test_unseen",
        }
    }
}

/// A 64-bit mix of the run seed, a type, an item index and an attempt (SplitMix64 steps).
pub fn item_seed(seed: u64, garment_type: &str, index: usize, attempt: u32) -> u64 {
    let mut h = seed ^ 0x9E37_79B9_7F4A_7C15;
    for b in garment_type
        .bytes()
        .map(u64::from)
        .chain([index as u64, attempt as u64])
    {
        h = (h ^ b).wrapping_add(0x9E37_79B9_7F4A_7C15);
        h = (h ^ (h >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        h = (h ^ (h >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        h ^= h >> 31;
    }
    h
}

/// The split of item `index` of `garment_type`.
pub fn split_of(seed: u64, garment_type: &str, index: usize) -> Split {
    let draw = item_seed(seed, garment_type, index, u32::MAX) % 10;
    if !templates::SEEN_TYPES.contains(&garment_type) {
        return if draw < 3 {
            Split::ValidUnseen
        } else {
            Split::TestUnseen
        };
    }
    match draw {
        0 => Split::Valid,
        1 => Split::TestSeen,
        _ => Split::Train,
    }
}

/// The folder of one item, relative to the output folder.
pub fn item_dir(garment_type: &str, index: usize) -> PathBuf {
    Path::new(garment_type).join(format!("{index:05}"))
}

/// Generate (or, when its `meta.json` exists, read back) one item; returns its meta record.
pub fn generate_item(
    cfg: &DatagenConfig,
    body: &Body,
    garment_type: &str,
    index: usize,
) -> io::Result<Value> {
    let dir = cfg.out.join(item_dir(garment_type, index));
    let meta_path = dir.join("meta.json");
    if let Ok(text) = fs::read_to_string(&meta_path)
        && let Ok(mut meta) = serde_json::from_str::<Value>(&text)
    {
        // An item made before the unseen types had a validation split gets its split now.
        let split = split_of(cfg.seed, garment_type, index).name();
        if meta["split"] != split {
            meta["split"] = json!(split);
            fs::write(&meta_path, serde_json::to_string_pretty(&meta)?)?;
        }
        return Ok(with_drape_times(meta, &dir));
    }
    let template = templates::template(garment_type).ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::NotFound,
            format!("no template {garment_type}"),
        )
    })?;
    let mut rejected = Vec::new();
    let mut drape_ms = Vec::new();
    for attempt in 0..cfg.attempts {
        let seed = item_seed(cfg.seed, garment_type, index, attempt);
        let pattern = match sampling::sample(&template, seed) {
            Ok(p) => p,
            Err(e) => {
                rejected.push(json!({"attempt": attempt, "reasons": [format!("sample: {e}")], "kinds": ["sample"]}));
                continue;
            }
        };
        let (pattern, shape) = if cfg.body_shapes {
            let shape = BodyShape::sample(seed);
            (graded(&pattern, shape.scale()), shape)
        } else {
            (pattern, BodyShape::AVERAGE)
        };
        let shaped;
        let body = match (crate::body::waistband_of(&pattern), cfg.body_shapes) {
            (None, false) => body,
            (Some(_), false) => crate::body::body_for(&pattern, cfg.pose),
            (_, true) => {
                shaped = crate::body::body_of_shape_for(&pattern, cfg.pose, shape);
                &shaped
            }
        };
        let start = Instant::now();
        let draped = match drape(&pattern, body, &cfg.drape) {
            Ok(d) => d,
            Err(e) => {
                rejected.push(json!({"attempt": attempt, "reasons": [format!("garment: {e}")], "kinds": ["garment"]}));
                continue;
            }
        };
        drape_ms.push(start.elapsed().as_secs_f64() * 1e3);
        if !draped.accepted() {
            rejected.push(json!({
                "attempt": attempt,
                "reasons": draped.rejections.iter().map(|r| r.to_string()).collect::<Vec<_>>(),
                "kinds": draped.rejections.iter().map(|r| r.kind()).collect::<Vec<_>>(),
            }));
            continue;
        }
        let cloth = &draped.cloth;
        let slots: Vec<u8> = cloth
            .panel_names
            .iter()
            .map(|n| classes::class_slot(garment_type, n).map_or(NO_SLOT, |s| s as u8))
            .collect();
        let full = sample_surface(cloth, cfg.points, seed);
        let seen = scan(&full, &[&cloth.mesh, &body.mesh], &cfg.scan, seed ^ 1);
        let kept_share = seen.points.len() as f64 / full.points.len().max(1) as f64;
        let label = |c: crate::cloud::PointCloud| LabelledCloud {
            slots: c.labels.iter().map(|&l| slots[l as usize]).collect(),
            cloud: c,
        };
        fs::create_dir_all(&dir)?;
        fs::write(dir.join("pattern.json"), pattern.to_json())?;
        fs::write(dir.join("points.bin"), encode(&label(full)))?;
        fs::write(dir.join("scan.bin"), encode(&label(seen)))?;
        let masks = crate::masks_file::pattern_masks(&pattern, &slots);
        fs::write(dir.join("masks.bin"), crate::masks_file::encode(&masks))?;
        let q = draped.quality;
        let mut meta = json!({
            "type": garment_type, "index": index, "accepted": true, "seed": seed, "attempt": attempt,
            "split": split_of(cfg.seed, garment_type, index).name(),
            "panels": cloth.panel_names, "slots": slots,
            "quality": {"mean_stitch_gap": q.mean_stitch_gap, "max_stitch_gap": q.max_stitch_gap,
                        "inside_share": q.inside_share, "max_strain": q.max_strain},
            "sim": {"sew_frames": draped.stats.sew_frames, "drape_frames": draped.stats.drape_frames,
                    "vertices": cloth.mesh.positions.len()},
            "body_waist_cm": crate::body::waistband_of(&pattern)
                .map(|(y, _)| crate::body::girth_at(&body.mesh, y.round())),
            "scan_kept_share": kept_share, "rejected": rejected,
        });
        if cfg.body_shapes {
            // Rounded: the factors are steps of 0.02 and 0.04 and their product, in f32.
            let round = |f: f32| (f64::from(f) * 1e4).round() / 1e4;
            meta["body"] = json!({"build": shape.build.name(), "height": round(shape.height),
                                  "girth": round(shape.girth)});
        }
        fs::write(
            dir.join(DRAPE_LOG),
            json!({ "drape_ms": drape_ms }).to_string(),
        )?;
        fs::write(&meta_path, serde_json::to_string_pretty(&meta)?)?;
        return Ok(with_drape_times(meta, &dir));
    }
    let meta = json!({
        "type": garment_type, "index": index, "accepted": false,
        "split": split_of(cfg.seed, garment_type, index).name(),
        "rejected": rejected,
    });
    fs::create_dir_all(&dir)?;
    fs::write(
        dir.join(DRAPE_LOG),
        json!({ "drape_ms": drape_ms }).to_string(),
    )?;
    fs::write(&meta_path, serde_json::to_string_pretty(&meta)?)?;
    Ok(with_drape_times(meta, &dir))
}

/// Each item's drape times, kept apart from its `meta.json`.
const DRAPE_LOG: &str = "drape.log";

/// The keys of the summary that are times, written to `stats.log` rather than `stats.json`.
const TIMING_KEYS: [&str; 4] = [
    "elapsed_s",
    "mean_drape_ms",
    "accepted_per_minute",
    "drapes_per_minute",
];

/// An item's meta record with its drape times from `drape.log` (none when it is missing).
fn with_drape_times(mut meta: Value, dir: &Path) -> Value {
    let times = fs::read_to_string(dir.join(DRAPE_LOG))
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
        .map_or(json!([]), |log| log["drape_ms"].clone());
    meta["drape_ms"] = times;
    meta
}

/// Writes the dataset's index from its items' meta records: the splits, `stats.json` and
/// `stats.log` (the times, from `elapsed_s` of wall time).
pub fn write_index(out: &Path, metas: &[Value], elapsed_s: f64) -> io::Result<Value> {
    write_splits(out, metas)?;
    let stats = summarize(metas, elapsed_s);
    let mut data = stats.clone();
    let mut times = serde_json::Map::new();
    if let Some(o) = data.as_object_mut() {
        for key in TIMING_KEYS {
            if let Some(v) = o.remove(key) {
                times.insert(key.to_string(), v);
            }
        }
    }
    fs::write(out.join("stats.json"), serde_json::to_string_pretty(&data)?)?;
    fs::write(
        out.join("stats.log"),
        serde_json::to_string_pretty(&Value::Object(times))?,
    )?;
    Ok(stats)
}

/// Joins the folders of a dataset made in shards into `out`: every item folder copied, the
/// index written from all of them. The shards must share one `manifest.json` and be finished
/// (their `stats.json` written).
pub fn merge(out: &Path, shards: &[PathBuf]) -> io::Result<Value> {
    if let Some(unfinished) = shards.iter().find(|s| !s.join("stats.json").is_file()) {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!(
                "the shard {} is unfinished (it has no stats.json yet): run it again, it resumes",
                unfinished.display()
            ),
        ));
    }
    let manifests: Vec<Vec<u8>> = shards
        .iter()
        .map(|s| fs::read(s.join("manifest.json")))
        .collect::<io::Result<_>>()?;
    if manifests.windows(2).any(|w| w[0] != w[1]) {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "the shards were made with different settings (their manifest.json differ)",
        ));
    }
    fs::create_dir_all(out)?;
    fs::write(out.join("manifest.json"), &manifests[0])?;
    let mut metas = Vec::new();
    let mut elapsed = 0.0f64;
    for shard in shards {
        for type_dir in sorted_dirs(shard)? {
            let name = type_dir.file_name().unwrap_or_default().to_owned();
            if name == "splits" {
                continue;
            }
            for item in sorted_dirs(&type_dir)? {
                let Ok(text) = fs::read_to_string(item.join("meta.json")) else {
                    continue;
                };
                let target = out.join(&name).join(item.file_name().unwrap_or_default());
                fs::create_dir_all(&target)?;
                for file in fs::read_dir(&item)? {
                    let file = file?.path();
                    fs::copy(&file, target.join(file.file_name().unwrap_or_default()))?;
                }
                let meta: Value = serde_json::from_str(&text)
                    .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
                metas.push(with_drape_times(meta, &item));
            }
        }
        let log = fs::read_to_string(shard.join("stats.log")).unwrap_or_default();
        let shard_elapsed = serde_json::from_str::<Value>(&log)
            .ok()
            .and_then(|v| v["elapsed_s"].as_f64())
            .unwrap_or(0.0);
        elapsed = elapsed.max(shard_elapsed);
    }
    // The run's order: the manifest's types in turn, each by index.
    let manifest: Value = serde_json::from_slice(&manifests[0])
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    let types: Vec<&str> = manifest["types"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .collect();
    metas.sort_by_key(|m| {
        let t = m["type"].as_str().unwrap_or("");
        (
            types.iter().position(|x| *x == t).unwrap_or(usize::MAX),
            m["index"].as_u64().unwrap_or(0),
        )
    });
    write_index(out, &metas, elapsed)
}

/// The sub-folders of `dir`, sorted.
fn sorted_dirs(dir: &Path) -> io::Result<Vec<PathBuf>> {
    let mut dirs: Vec<PathBuf> = fs::read_dir(dir)?
        .map(|e| e.map(|e| e.path()))
        .collect::<io::Result<Vec<_>>>()?
        .into_iter()
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    Ok(dirs)
}

/// Run the dataset (or its shard) in parallel; writes the manifest, splits and stats, returns
/// the stats (times included).
pub fn run(cfg: &DatagenConfig, progress: bool) -> io::Result<Value> {
    fs::create_dir_all(&cfg.out)?;
    let mut manifest = json!({
            "format_version": 3, "seed": cfg.seed, "per_type": cfg.per_type, "per_unseen": cfg.items_of_type("dress"), "types": cfg.types,
            "points": cfg.points, "attempts": cfg.attempts, "body": cfg.pose.name(),
            "edge_cm": cfg.drape.edge, "scan_cameras": cfg.scan.cameras, "scan_elevation_deg": cfg.scan.elevation,
            "scan_max_incidence_deg": cfg.scan.max_incidence, "scan_noise_cm": cfg.scan.noise,
            "point_files": "PTPC v1: magic, u32 version, u32 n, n*3 f32 cm, n u16 panel, n u8 slot",
            "mask_files": "PTMK v1: magic, u32 version, u32 panels, u32 channels (fill, corners), u32 height, u32 width; per panel u8 slot, u8 0, u16 panel, u16 row0, col0, rows, cols, channels*rows*cols u8 (value*255), 0 outside the crop",
            "mask_frame": {"size": pattern::mask::MASK_SIZE, "cm_per_pixel": pattern::mask::CM_PER_PIXEL},
    });
    if cfg.body_shapes {
        use crate::body_shape::{HEIGHT_RANGE, HEIGHT_STEP, PROPORTION_RANGE, PROPORTION_STEP};
        manifest["body_shapes"] = json!({"builds": ["average", "female", "male"],
            "height": HEIGHT_RANGE, "height_step": HEIGHT_STEP,
            "proportion": PROPORTION_RANGE, "proportion_step": PROPORTION_STEP});
    }
    fs::write(
        cfg.out.join("manifest.json"),
        serde_json::to_string_pretty(&manifest)?,
    )?;
    let body = Body::shared(cfg.pose);
    let (shard, shards) = cfg.shard.unwrap_or((0, 1));
    let items: Vec<(String, usize)> = cfg
        .types
        .iter()
        .flat_map(|t| (0..cfg.items_of_type(t)).map(move |i| (t.clone(), i)))
        .enumerate()
        .filter(|(position, _)| position % shards == shard)
        .map(|(_, item)| item)
        .collect();
    let bar = if progress {
        ProgressBar::new(items.len() as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} items, {per_sec}, eta {eta}")
            .expect("valid template"),
    );
    let start = Instant::now();
    let metas: Vec<Value> = items
        .par_iter()
        .map(|(t, i)| {
            let m = generate_item(cfg, body, t, *i);
            bar.inc(1);
            m
        })
        .collect::<io::Result<_>>()?;
    bar.finish_and_clear();
    write_index(&cfg.out, &metas, start.elapsed().as_secs_f64())
}

fn write_splits(out: &Path, metas: &[Value]) -> io::Result<()> {
    let mut lists: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    for s in [
        Split::Train,
        Split::Valid,
        Split::TestSeen,
        Split::ValidUnseen,
        Split::TestUnseen,
    ] {
        lists.insert(s.name(), Vec::new());
    }
    for m in metas.iter().filter(|m| m["accepted"] == true) {
        let (t, i) = (
            m["type"].as_str().unwrap_or(""),
            m["index"].as_u64().unwrap_or(0) as usize,
        );
        let split = m["split"].as_str().unwrap_or("train");
        if let Some(list) = lists.get_mut(split) {
            list.push(item_dir(t, i).to_string_lossy().into_owned());
        }
    }
    fs::create_dir_all(out.join("splits"))?;
    for (name, list) in lists {
        let text: String = list.iter().map(|l| format!("{l}\n")).collect();
        fs::write(out.join("splits").join(format!("{name}.txt")), text)?;
    }
    Ok(())
}

/// Per-type counts of items, attempts and rejection reasons, and the run's throughput.
pub fn summarize(metas: &[Value], elapsed_s: f64) -> Value {
    let mut per_type: BTreeMap<String, Value> = BTreeMap::new();
    let (mut drapes, mut drape_ms) = (0usize, 0.0f64);
    let mut accepted_total = 0;
    let mut kept_sum = 0.0;
    for m in metas {
        let t = m["type"].as_str().unwrap_or("?").to_string();
        let e = per_type.entry(t).or_insert_with(|| {
            json!({"items": 0, "accepted": 0, "attempts": 0, "rejected_attempts": 0, "reasons": {},
                   "scan_kept_sum": 0.0})
        });
        let rejected = m["rejected"].as_array().cloned().unwrap_or_default();
        let accepted = m["accepted"] == true;
        accepted_total += usize::from(accepted);
        let add =
            |v: &mut Value, k: &str, n: usize| v[k] = json!(v[k].as_u64().unwrap_or(0) + n as u64);
        add(e, "items", 1);
        add(e, "accepted", usize::from(accepted));
        add(e, "attempts", rejected.len() + usize::from(accepted));
        add(e, "rejected_attempts", rejected.len());
        for r in &rejected {
            for k in r["kinds"].as_array().into_iter().flatten() {
                let k = k.as_str().unwrap_or("?");
                let reasons = &mut e["reasons"];
                reasons[k] = json!(reasons[k].as_u64().unwrap_or(0) + 1);
            }
        }
        if let Some(k) = m["scan_kept_share"].as_f64() {
            e["scan_kept_sum"] = json!(e["scan_kept_sum"].as_f64().unwrap_or(0.0) + k);
            kept_sum += k;
        }
        for ms in m["drape_ms"].as_array().into_iter().flatten() {
            drapes += 1;
            drape_ms += ms.as_f64().unwrap_or(0.0);
        }
    }
    for v in per_type.values_mut() {
        let attempts = v["attempts"].as_f64().unwrap_or(0.0).max(1.0);
        v["rejection_rate"] = json!(v["rejected_attempts"].as_f64().unwrap_or(0.0) / attempts);
        let kept = v["scan_kept_sum"].as_f64().unwrap_or(0.0);
        let accepted = v["accepted"].as_f64().unwrap_or(0.0).max(1.0);
        v["scan_kept_share"] = json!(kept / accepted);
        if let Some(o) = v.as_object_mut() {
            o.remove("scan_kept_sum");
        }
    }
    json!({
        "items": metas.len(), "accepted": accepted_total, "drapes": drapes,
        "mean_drape_ms": drape_ms / drapes.max(1) as f64,
        "scan_kept_share": kept_sum / accepted_total.max(1) as f64,
        "elapsed_s": elapsed_s,
        "accepted_per_minute": accepted_total as f64 / elapsed_s.max(1e-9) * 60.0,
        "drapes_per_minute": drapes as f64 / elapsed_s.max(1e-9) * 60.0,
        "per_type": per_type,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The x and y extents (cm) of an item's surface sample.
    fn cloud_extent(dir: &Path) -> (f32, f32) {
        let bytes = fs::read(dir.join("points.bin")).expect("the item's points");
        let cloud = crate::points_file::decode(&bytes)
            .expect("a points file")
            .cloud;
        let span = |f: fn(&crate::vec3::Vec3) -> f32| {
            let v: Vec<f32> = cloud.points.iter().map(f).collect();
            v.iter().copied().fold(f32::MIN, f32::max) - v.iter().copied().fold(f32::MAX, f32::min)
        };
        (span(|p| p.x), span(|p| p.y))
    }

    #[test]
    fn a_garment_on_a_body_of_its_own_shape_is_graded_to_it_and_says_which() {
        let root = std::env::temp_dir().join(format!("drape-body-shapes-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        let mut metas = Vec::new();
        for shapes in [false, true] {
            let mut cfg = DatagenConfig::new(root.join(shapes.to_string()), 1, 8);
            cfg.points = 2048;
            cfg.body_shapes = shapes;
            let meta = generate_item(&cfg, Body::shared(cfg.pose), "tee_sleeveless", 0).unwrap();
            assert_eq!(meta["accepted"], true, "{meta}");
            metas.push(meta);
        }
        assert!(metas[0].get("body").is_none(), "{}", metas[0]);
        let body = &metas[1]["body"];
        let factor = |k: &str| body[k].as_f64().expect("a factor") as f32;
        let (height, girth) = (factor("height"), factor("girth"));
        assert!(["average", "female", "male"].contains(&body["build"].as_str().unwrap()));
        // This seed's body is clearly fuller and taller than the shipped one (1.1648, 1.04).
        assert!(girth > 1.1 && height > 1.03, "{body}");
        // The same sampled design (same attempt), every panel graded by the shape's factors.
        assert_eq!(metas[0]["attempt"], metas[1]["attempt"]);
        let read = |shapes: bool| {
            let dir = root
                .join(shapes.to_string())
                .join(item_dir("tee_sleeveless", 0));
            let text = fs::read_to_string(dir.join("pattern.json")).unwrap();
            (
                pattern::Pattern::from_json(&text).unwrap(),
                cloud_extent(&dir),
            )
        };
        let ((plain, plain_cloud), (graded, graded_cloud)) = (read(false), read(true));
        let span = |p: &pattern::Panel, f: fn(&kurbo::Point) -> f64| {
            let v: Vec<f64> = p.vertices.iter().map(f).collect();
            v.iter().copied().fold(f64::MIN, f64::max) - v.iter().copied().fold(f64::MAX, f64::min)
        };
        let ratio = |f: fn(&kurbo::Point) -> f64| {
            span(&graded.panels["front"], f) / span(&plain.panels["front"], f)
        };
        let (width, length) = (ratio(|v| v.x), ratio(|v| v.y));
        assert!(
            (width - f64::from(girth)).abs() < 1e-3,
            "front width x{width}, girth x{girth}"
        );
        assert!(
            (length - f64::from(height)).abs() < 1e-3,
            "front length x{length}"
        );
        // The draped garment is as much wider and longer, give or take how it falls.
        let (wide, long) = (
            graded_cloud.0 / plain_cloud.0,
            graded_cloud.1 / plain_cloud.1,
        );
        assert!(
            (wide / girth - 1.0).abs() < 0.06,
            "cloud x{wide} for girth x{girth}"
        );
        assert!(
            (long / height - 1.0).abs() < 0.06,
            "cloud x{long} for height x{height}"
        );
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn seeds_are_stable_and_distinct() {
        assert_eq!(item_seed(1, "tee", 3, 0), item_seed(1, "tee", 3, 0));
        assert_ne!(item_seed(1, "tee", 3, 0), item_seed(1, "tee", 3, 1));
        assert_ne!(item_seed(1, "tee", 3, 0), item_seed(1, "dress", 3, 0));
        assert_ne!(item_seed(1, "tee", 3, 0), item_seed(2, "tee", 3, 0));
    }

    #[test]
    fn splits_follow_the_protocol() {
        let unseen: Vec<Split> = (0..1000).map(|i| split_of(7, "dress", i)).collect();
        assert!(
            unseen
                .iter()
                .all(|&s| s == Split::ValidUnseen || s == Split::TestUnseen)
        );
        let valid_unseen = unseen.iter().filter(|&&s| s == Split::ValidUnseen).count();
        assert!((valid_unseen as f32 / 1000.0 - 0.3).abs() < 0.04);
        let splits: Vec<Split> = (0..1000).map(|i| split_of(7, "tee", i)).collect();
        let share = |s: Split| splits.iter().filter(|&&x| x == s).count() as f32 / 1000.0;
        assert!((share(Split::Train) - 0.8).abs() < 0.04);
        assert!((share(Split::Valid) - 0.1).abs() < 0.03);
        assert!((share(Split::TestSeen) - 0.1).abs() < 0.03);
    }

    #[test]
    fn summary_counts_rejections_by_type_and_reason() {
        let metas = vec![
            json!({"type": "tee", "accepted": true, "drape_ms": [10.0, 20.0], "scan_kept_share": 0.75,
                   "rejected": [{"kinds": ["stretched", "inside_body"]}]}),
            json!({"type": "tee", "accepted": false, "drape_ms": [30.0], "rejected": [{"kinds": ["stretched"]}]}),
        ];
        let s = summarize(&metas, 60.0);
        assert_eq!(s["accepted"], 1);
        assert_eq!(s["mean_drape_ms"], 20.0);
        assert_eq!(s["scan_kept_share"], 0.75);
        assert_eq!(s["per_type"]["tee"]["scan_kept_share"], 0.75);
        let tee = &s["per_type"]["tee"];
        assert_eq!(tee["attempts"], 3);
        assert_eq!(tee["reasons"]["stretched"], 2);
        assert!((tee["rejection_rate"].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-9);
    }
}
