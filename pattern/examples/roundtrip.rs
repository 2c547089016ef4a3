use pattern::mask::{rasterize, vectorize, vectorize_with_edge_count};
use pattern::metrics::panel_l2;
use pattern::templates::{GARMENT_TYPES, template};
fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(10);
    let (mut total, mut n, mut same) = (0.0, 0usize, 0usize);
    let mut per: Vec<(String, f64, usize)> = vec![];
    for name in GARMENT_TYPES {
        let t = template(name).unwrap();
        let (mut tl, mut tn, mut ts) = (0.0, 0, 0);
        for seed in 0..seeds {
            let s = pattern::sampling::sample(&t, seed).unwrap();
            for (pn, p) in &s.panels {
                let back = if std::env::var("HINT").is_ok() {
                    vectorize_with_edge_count(&rasterize(p), p.edges.len()).unwrap()
                } else {
                    vectorize(&rasterize(p)).unwrap()
                };
                let c = p.bounding_box().center().to_vec2();
                let mut truth = p.clone();
                truth.vertices.iter_mut().for_each(|v| *v -= c);
                let l2 = panel_l2(&back, &truth);
                let ok = back.edges.len() == p.edges.len();
                if !ok && seed == 0 {
                    println!(
                        "  {name}/{pn}: {} vs {} edges, l2 {l2:.2}",
                        back.edges.len(),
                        p.edges.len()
                    );
                }
                tl += l2;
                tn += 1;
                ts += ok as usize;
            }
        }
        per.push((name.to_string(), tl / tn as f64, ts * 100 / tn));
        total += tl;
        n += tn;
        same += ts;
    }
    for (name, l2, pct) in &per {
        println!("{name:24} L2 {l2:.3} cm  same edges {pct}%");
    }
    println!(
        "ALL panels {n}: mean L2 {:.3} cm, same edge count {:.1}%",
        total / n as f64,
        same as f64 * 100.0 / n as f64
    );
}
