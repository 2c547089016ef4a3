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

/// The folder holding the app that `trunk build` produced (`PT_DIST` overrides it).
pub fn dist_dir() -> PathBuf {
    let dist = std::env::var_os("PT_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist"));
    assert!(
        dist.join("index.html").is_file(),
        "no built app in {}: run `trunk build` first (the README's test command does)",
        dist.display()
    );
    dist
}
