//! Opening a scan: its bytes, the mesh read from them and the point cloud sampled from it, with
//! a pause for the browser between the heavy steps.

use std::sync::Arc;

use leptos::prelude::*;

use crate::browser::{fetch_bytes, file_bytes, yield_to_browser};
use crate::progress::{Progress, Step};
use crate::scan_opener::ScanSource;

/// A scan that was read: its name, its sample garment if it is one, and its points (cm).
#[derive(Clone, Debug, PartialEq)]
pub struct OpenedScan {
    /// The file's or sample's name.
    pub name: String,
    /// The garment type, for a bundled sample.
    pub sample: Option<&'static str>,
    /// The sampled points in the model's frame (cm).
    pub points: Arc<Vec<[f32; 3]>>,
    /// What the reader assumed (units, orientation, skipped parts).
    pub notes: Vec<String>,
}

/// Reads `source` into points, reporting each step on `progress`; the error says why not.
pub async fn open_scan(
    source: &ScanSource,
    progress: RwSignal<Progress>,
) -> Result<OpenedScan, String> {
    let name = source.name();
    progress.set(Progress::Working(Step::Reading));
    yield_to_browser().await;
    let bytes = match source {
        ScanSource::File(file) => file_bytes(file).await,
        ScanSource::Sample(garment) => fetch_bytes(&format!("./samples/{garment}.glb")).await,
    }
    .map_err(|e| format!("Could not open {name}: {e}."))?;
    let mesh =
        scan_import::read_scan(&bytes).map_err(|e| format!("Could not open {name}: {e}."))?;
    progress.set(Progress::Working(Step::Sampling));
    yield_to_browser().await;
    let points = predict::scan_cloud(&mesh, predict::SAMPLING_SEED);
    Ok(OpenedScan {
        name,
        sample: match source {
            ScanSource::Sample(garment) => Some(garment),
            ScanSource::File(_) => None,
        },
        points: Arc::new(points),
        notes: mesh.notes,
    })
}
