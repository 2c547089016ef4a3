//! Reads the scans named on the command line and prints their size, notes and median read time.
//!
//! `cargo run --release -p scan_import --example read_scan -- public/samples/*.glb`

use std::time::Instant;

fn main() {
    for path in std::env::args().skip(1) {
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) => {
                println!("{path}: {e}");
                continue;
            }
        };
        let mut times = Vec::new();
        let mut result = scan_import::read_scan(&bytes);
        for _ in 0..21 {
            let start = Instant::now();
            result = scan_import::read_scan(&bytes);
            times.push(start.elapsed().as_secs_f64() * 1000.0);
        }
        times.sort_by(f64::total_cmp);
        let ms = times[times.len() / 2];
        match result {
            Ok(mesh) => {
                let size = mesh.bounds().map_or([0.0; 3], |b| b.size());
                println!(
                    "{path}: {} bytes, {} vertices, {} triangles, {:.1} × {:.1} × {:.1} cm, {ms:.2} ms; {}",
                    bytes.len(),
                    mesh.positions.len(),
                    mesh.triangles.len(),
                    size[0],
                    size[1],
                    size[2],
                    mesh.notes.join("; ")
                );
            }
            Err(e) => println!("{path}: {e} ({ms:.2} ms)"),
        }
    }
}
