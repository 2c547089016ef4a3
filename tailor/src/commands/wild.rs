//! `tailor wild DIR|MANIFEST --out OUTDIR [--weights W.bpk]`: the drape-back check on garment
//! meshes made elsewhere, for which no true pattern exists.
//!
//! The meshes are found as a batch `tailor predict` finds its scans (every .glb/.gltf under DIR,
//! or the paths a manifest lists, in path order). Each is read in the frame the reader assumes, its pattern
//! predicted as the page predicts it (no instruction, the views' vote), and that pattern moved
//! onto our body, sewn and draped on the T-pose body that fits it (see [`crate::drape_back`]).
//! Its figure is the symmetric Chamfer distance (cm) between the scan's cloud and the draped
//! prediction's, the sleeves turned down to the arm angle that fits the scan and the two
//! clouds' centroids put together (the draped garment sits on our body, the scan wherever its
//! file put it). Written to OUTDIR: `wild.csv` (file, frame, panel kinds, Chamfer distance,
//! the arm angles it was measured at (left and right), the Chamfer distance with the arms in the T-pose, the shift
//! onto the body in cm as `x y z`, whether the drape passed its checks, the checks it failed,
//! error) and, per file,
//! `NAME.png` (named as the batch names its patterns): the scan (grey, front and side) beside
//! the draped prediction on the body (front and side, as simulated: arms in the T-pose). A file that cannot be read, predicted or draped gets
//! its row with the reason, and the others go on.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use drape::cloth::Cloth;
use drape::render::render_views;
use drape::{TriMesh, Vec3};
use predict::{SAMPLING_SEED, scan_cloud};
use scan_import::{FrameChoice, ScanMesh, read_scan_as};

use super::predict::predict_mesh;
use super::predict_batch::{batch_scans, csv_field};
use crate::drape_back::{drape_back, median};
use crate::predictor_weights::load_predictor;

/// Pixels a side of each view in the pictures.
const VIEW_PIXELS: u32 = 300;

/// The views drawn of the scan and of the drape: front and side (degrees of yaw).
const VIEWS: [f32; 2] = [0.0, 90.0];

/// Arguments of `tailor wild`.
#[derive(clap::Args)]
pub struct Args {
    /// The folder of garment meshes (.glb, or .gltf with embedded buffers), or a manifest
    /// listing them one a line.
    dir: PathBuf,
    /// Where `wild.csv` and the pictures go.
    #[arg(short = 'o', long = "out")]
    out: PathBuf,
    /// Other trained weights; the committed weights, built into `tailor`, by default.
    #[arg(long)]
    weights: Option<PathBuf>,
}

/// What the check found for one file.
struct WildRow {
    file: String,
    frame: String,
    kinds: String,
    chamfer_cm: Option<f64>,
    arm_angles_deg: Option<[f32; 2]>,
    t_pose_chamfer_cm: Option<f64>,
    shift_cm: Option<[f64; 3]>,
    drape_passed: Option<bool>,
    failed_checks: String,
    error: String,
}

/// Runs the command.
pub fn run(args: Args) -> Result<ExitCode> {
    let files = batch_scans(&args.dir)?;
    let predictor = load_predictor(args.weights.as_deref())?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut csv = String::from(
        "file,frame,panel_kinds,chamfer_cm,arm_angles_deg,t_pose_chamfer_cm,shift_cm,drape_passed,failed_checks,error\n",
    );
    let mut chamfers = Vec::new();
    for (file, name) in &files {
        let row = check_file(&predictor, file, &args.out.join(format!("{name}.png")));
        println!(
            "{}: {}; {}; {}{}",
            row.file,
            row.frame,
            row.kinds,
            row.chamfer_cm
                .map_or("no Chamfer distance".into(), |c| format!(
                    "Chamfer {c:.2} cm (arms at {} degrees from the body; {:.2} cm in the T-pose)",
                    row.arm_angles_deg
                        .map_or("90 and 90".into(), |[l, r]| format!("{l:.0} and {r:.0}")),
                    row.t_pose_chamfer_cm.unwrap_or(f64::NAN)
                )),
            if row.error.is_empty() {
                String::new()
            } else {
                format!("; {}", row.error)
            }
        );
        chamfers.extend(row.chamfer_cm);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{}",
            csv_field(&row.file),
            csv_field(&row.frame),
            csv_field(&row.kinds),
            row.chamfer_cm.map_or(String::new(), |c| format!("{c:.3}")),
            row.arm_angles_deg
                .map_or(String::new(), |[l, r]| format!("{l:.0} {r:.0}")),
            row.t_pose_chamfer_cm
                .map_or(String::new(), |c| format!("{c:.3}")),
            row.shift_cm
                .map_or(String::new(), |[x, y, z]| format!("{x:.1} {y:.1} {z:.1}")),
            row.drape_passed.map_or(String::new(), |p| p.to_string()),
            csv_field(&row.failed_checks),
            csv_field(&row.error)
        );
    }
    let csv_path = args.out.join("wild.csv");
    std::fs::write(&csv_path, csv).with_context(|| format!("writing {}", csv_path.display()))?;
    match median(&chamfers) {
        Some(median) => println!(
            "{} of {} files draped back; median Chamfer distance {median:.2} cm",
            chamfers.len(),
            files.len()
        ),
        None => println!("none of the {} files could be draped back", files.len()),
    }
    Ok(if chamfers.len() == files.len() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Reads, predicts and drapes back one file, its picture going to `png`; a failure fills the
/// row's error.
fn check_file(predictor: &predict::PatternPredictor, file: &Path, png: &Path) -> WildRow {
    let name = file
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let mut row = WildRow {
        file: name,
        frame: String::new(),
        kinds: String::new(),
        chamfer_cm: None,
        arm_angles_deg: None,
        t_pose_chamfer_cm: None,
        shift_cm: None,
        drape_passed: None,
        failed_checks: String::new(),
        error: String::new(),
    };
    if let Err(error) = read_predict_drape(predictor, file, png, &mut row) {
        row.error = format!("{error:#}");
    }
    row
}

/// The steps for one file, filling `row` as they go.
fn read_predict_drape(
    predictor: &predict::PatternPredictor,
    file: &Path,
    png: &Path,
    row: &mut WildRow,
) -> Result<()> {
    let bytes = std::fs::read(file).with_context(|| format!("reading {}", file.display()))?;
    let mesh = read_scan_as(&bytes, &FrameChoice::default())?;
    row.frame = mesh.frame.describe();
    let predicted = predict_mesh(predictor, &mesh, SAMPLING_SEED, None, &[])?.predicted;
    row.kinds = panel_kinds(predicted.panel_slots.iter().map(|(name, _)| name.as_str()));
    let cloud = scan_cloud(&mesh, SAMPLING_SEED);
    let back = drape_back(&predicted.pattern, &predicted.panel_slots, &cloud)?;
    row.drape_passed = Some(back.passed);
    row.failed_checks = back.failed_checks.join("; ");
    row.chamfer_cm = back.chamfer_cm;
    row.arm_angles_deg = back.arm_angles_deg;
    row.t_pose_chamfer_cm = back.t_pose_chamfer_cm;
    row.shift_cm = Some(back.shift_cm);
    side_by_side(&mesh, &back.body.mesh, &back.cloth)
        .save(png)
        .with_context(|| format!("writing {}", png.display()))?;
    Ok(())
}

/// The kinds of the panels named `names` (`top`, `sleeve`, `skirt`, …: a class key's first
/// word), each once, in order of appearance, joined by spaces; "no panels" for none.
fn panel_kinds<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let mut kinds: Vec<&str> = Vec::new();
    for name in names {
        let kind = name.split('_').next().unwrap_or(name);
        if !kinds.contains(&kind) {
            kinds.push(kind);
        }
    }
    if kinds.is_empty() {
        "no panels".into()
    } else {
        kinds.join(" ")
    }
}

/// The scan (front and side, in one grey) beside the draped prediction on the body.
fn side_by_side(scan: &ScanMesh, body: &TriMesh, draped: &Cloth) -> image::RgbImage {
    let positions: Vec<Vec3> = scan
        .positions
        .iter()
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    let scan_cloth = Cloth {
        labels: vec![9; positions.len()],
        mesh: TriMesh {
            positions,
            triangles: scan.triangles.clone(),
        },
        panel_names: vec!["scan".into()],
        stitches: Vec::new(),
    };
    let nothing = TriMesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    let left = render_views(&nothing, &scan_cloth, &VIEWS, VIEW_PIXELS);
    let right = render_views(body, draped, &VIEWS, VIEW_PIXELS);
    let mut picture = image::RgbImage::new(left.width() + right.width(), VIEW_PIXELS);
    image::imageops::replace(&mut picture, &left, 0, 0);
    image::imageops::replace(&mut picture, &right, i64::from(left.width()), 0);
    picture
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panel_kinds_are_named_once_in_order() {
        let names = [
            "top_front",
            "top_back",
            "sleeve_lf",
            "sleeve_rf",
            "skirt_front",
        ];
        assert_eq!(panel_kinds(names.into_iter()), "top sleeve skirt");
        assert_eq!(panel_kinds(std::iter::empty()), "no panels");
    }
}
