use pattern::mask::*;
use pattern::sampling::sample;
use pattern::templates::template;
fn main() {
    let t = template("jacket").unwrap();
    let s = sample(&t, 0).unwrap();
    let p = &s.panels["back"];
    println!("bbox {:?}", p.bounding_box());
    let m = rasterize(p);
    let w = 128;
    for r in 0..128 {
        for c in 0..128 {
            let v = m.fill[r * w + c];
            if (r == 0 || c == 0 || r == 127 || c == 127) && v > 0.0 {
                println!("border {r} {c} {v}");
            }
        }
    }
    let t = template("wb_dress_sleeveless").unwrap();
    let s = sample(&t, 3).unwrap();
    let p = &s.panels["top_back"];
    let m = rasterize(p);
    let back = vectorize(&m).unwrap();
    let c = p.bounding_box().center().to_vec2();
    for (a, b) in p.loop_points().iter().zip(back.loop_points()) {
        println!("{:?} {:?}", *a - c, b);
    }
    for (a, b) in p.edges.iter().zip(&back.edges) {
        println!("{:?} | {:?}", a.curve, b.curve);
    }
}
