//! The end-to-end harness: serves the built app from `dist/` on 127.0.0.1 and drives Debian's
//! Chromium through chromedriver, as a user would use the page.

pub mod browser;
pub mod downloads;
pub mod editor;
pub mod page;
pub mod server;

pub use browser::{Browser, ComputeMode};
pub use server::StaticServer;

use std::path::PathBuf;

/// Declares the flow `$flow` (an `async fn(ComputeMode)`) as two tests, one per compute mode.
#[macro_export]
macro_rules! in_both_modes {
    ($flow:ident: $webgpu:ident, $cpu:ident) => {
        #[tokio::test]
        async fn $webgpu() {
            $flow($crate::ComputeMode::WebGpu).await;
        }

        #[tokio::test]
        async fn $cpu() {
            $flow($crate::ComputeMode::Cpu).await;
        }
    };
}

/// The repository's root, as cargo names it when it runs the tests: a build cached from another
/// clone of the repository keeps that clone's path in `env!`.
pub fn checkout_dir() -> PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")), PathBuf::from)
        .join("..")
}

/// The folder holding the app that `web/build/build_app.py` built (`PT_DIST` overrides it).
pub fn dist_dir() -> PathBuf {
    let dist = std::env::var_os("PT_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| checkout_dir().join("dist"));
    assert!(
        dist.join("index.html").is_file(),
        "no built app in {}: run `python3 web/build/build_app.py` first (the README's test command does)",
        dist.display()
    );
    dist
}
