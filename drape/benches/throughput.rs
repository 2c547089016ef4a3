//! Prints drape time per garment and dataset throughput on this machine:
//! `cargo bench -p drape --bench throughput` (set `PER_TYPE`, default 2; `BODY_SHAPES=1` drapes
//! each garment on a body of its own shape, as `tailor datagen --body-shapes`).

use drape::dataset::{DatagenConfig, run};

fn main() -> std::io::Result<()> {
    let per_type = std::env::var("PER_TYPE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2);
    let out = std::env::temp_dir().join(format!("drape-bench-{}", std::process::id()));
    let mut cfg = DatagenConfig::new(&out, per_type, 1);
    cfg.body_shapes = std::env::var("BODY_SHAPES").is_ok_and(|v| v == "1");
    println!("bodies of their own shapes: {}", cfg.body_shapes);
    let start = std::time::Instant::now();
    drape::Body::shared(cfg.pose);
    println!(
        "body load and SDF build: {:.2} s",
        start.elapsed().as_secs_f64()
    );
    let stats = run(&cfg, false)?;
    println!("threads: {}", rayon::current_num_threads());
    println!(
        "mean drape time per garment: {:.0} ms",
        stats["mean_drape_ms"].as_f64().unwrap_or(0.0)
    );
    println!(
        "drapes per minute: {:.1}",
        stats["drapes_per_minute"].as_f64().unwrap_or(0.0)
    );
    println!(
        "accepted garments per minute: {:.1}",
        stats["accepted_per_minute"].as_f64().unwrap_or(0.0)
    );
    println!(
        "share of points the scans keep: {:.3}",
        stats["scan_kept_share"].as_f64().unwrap_or(0.0)
    );
    for (t, s) in stats["per_type"].as_object().into_iter().flatten() {
        println!(
            "{t:24} accepted {}/{} rejection rate {:.2} scan keeps {:.2} reasons {}",
            s["accepted"],
            s["items"],
            s["rejection_rate"].as_f64().unwrap_or(0.0),
            s["scan_kept_share"].as_f64().unwrap_or(0.0),
            s["reasons"]
        );
    }
    std::fs::remove_dir_all(&out)
}
