//! Files the browser downloads into a test's folder.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Waits until one finished download whose name ends with `tail` is in `dir`.
pub async fn downloaded(dir: &Path, tail: &str) -> PathBuf {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let names: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        let partial = names
            .iter()
            .any(|p| p.to_string_lossy().ends_with(".crdownload"));
        if let Some(found) = names.iter().find(|p| p.to_string_lossy().ends_with(tail))
            && !partial
        {
            return found.clone();
        }
        assert!(
            Instant::now() < deadline,
            "no *{tail} download in {names:?}"
        );
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
}
