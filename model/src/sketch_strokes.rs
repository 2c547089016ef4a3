//! Sketch prompts as the sketch encoder reads them: a closed silhouette resampled by arc length
//! into [`SKETCH_STEPS`] `(dx, dy, lifted)` steps in a centred unit box (y up). The same conversion
//! serves a user's drawing in the page (first closed: [`closed_drawing`]) and the jittered outlines
//! drawn for training.

use crate::sketch_encoder::STROKE_STEP;

/// Stroke steps of every sketch prompt.
pub const SKETCH_STEPS: usize = 32;

/// Points sampled along each (quadratic) edge when an outline is drawn as a polyline.
pub const SAMPLES_PER_EDGE: usize = 8;

/// The closed polyline of one slot's edge loop: `edges` holds `E × 4` values (`dx, dy, u, v`,
/// Korosteleva's relative quadratic control: control = start + u·edge + v·left normal) and
/// `edge_mask` says which of the `E` edges exist.
pub fn outline_polyline(edges: &[f32], edge_mask: &[bool]) -> Vec<[f32; 2]> {
    let mut start = [0.0f32, 0.0];
    let mut points = Vec::new();
    for (values, _) in edges
        .chunks_exact(4)
        .zip(edge_mask)
        .filter(|(_, exists)| **exists)
    {
        let (dx, dy, u, v) = (values[0], values[1], values[2], values[3]);
        let control = [start[0] + u * dx - v * dy, start[1] + u * dy + v * dx];
        let end = [start[0] + dx, start[1] + dy];
        for i in 0..SAMPLES_PER_EDGE {
            let t = i as f32 / SAMPLES_PER_EDGE as f32;
            let (a, b, c) = ((1.0 - t) * (1.0 - t), 2.0 * t * (1.0 - t), t * t);
            points.push([
                a * start[0] + b * control[0] + c * end[0],
                a * start[1] + b * control[1] + c * end[1],
            ]);
        }
        start = end;
    }
    points
}

/// `points` (a drawn or sampled closed silhouette, y up) as [`SKETCH_STEPS`] stroke steps:
/// resampled evenly by arc length, centred on its bounding box and scaled so that its larger
/// side is 1; the first step moves from the centre to the first point, and only the last step
/// lifts the pen. `None` when the drawing has no extent.
pub fn strokes_from_polyline(points: &[[f32; 2]]) -> Option<Vec<[f32; STROKE_STEP]>> {
    strokes_in_steps(points, SKETCH_STEPS)
}

/// `steps` (stroke steps of any count, as [`strokes_from_polyline`] writes them) as the
/// [`SKETCH_STEPS`] steps the sketch encoder reads: the same closed silhouette resampled. `None`
/// when it has no extent.
pub fn encoder_steps(steps: &[[f32; STROKE_STEP]]) -> Option<Vec<[f32; STROKE_STEP]>> {
    if steps.len() == SKETCH_STEPS {
        return Some(steps.to_vec());
    }
    let mut at = [0.0f32, 0.0];
    let points: Vec<[f32; 2]> = steps
        .iter()
        .map(|s| {
            at = [at[0] + s[0], at[1] + s[1]];
            at
        })
        .collect();
    strokes_from_polyline(&points)
}

/// [`strokes_from_polyline`] with `count` steps: a finer record of a drawing (for drawing the
/// panel along it) than the encoder reads.
pub fn strokes_in_steps(points: &[[f32; 2]], count: usize) -> Option<Vec<[f32; STROKE_STEP]>> {
    let (centre, extent) = drawing_box(points)?;
    let finite = finite_points(points);
    let unit: Vec<[f32; 2]> = finite
        .iter()
        .map(|p| [(p[0] - centre[0]) / extent, (p[1] - centre[1]) / extent])
        .collect();
    let resampled = resample_closed(&unit, count.max(3));
    let mut previous = [0.0f32, 0.0];
    let mut steps: Vec<[f32; STROKE_STEP]> = resampled
        .iter()
        .map(|p| {
            let step = [p[0] - previous[0], p[1] - previous[1], 0.0];
            previous = *p;
            step
        })
        .collect();
    if let Some(last) = steps.last_mut() {
        last[2] = 1.0;
    }
    Some(steps)
}

/// The centre of the bounding box of a drawing's finite points and the box's larger side, in the
/// drawing's units: what [`strokes_from_polyline`] divides out. `None` when the drawing has no
/// extent.
pub fn drawing_box(points: &[[f32; 2]]) -> Option<([f32; 2], f32)> {
    let finite = finite_points(points);
    let (min, max) = finite.iter().fold(
        ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let extent = (max[0] - min[0]).max(max[1] - min[1]);
    if finite.len() < 2 || extent.is_nan() || extent <= 1e-6 {
        return None;
    }
    Some(([(min[0] + max[0]) / 2.0, (min[1] + max[1]) / 2.0], extent))
}

/// A hand drawing's strokes joined into one path, in whatever order and direction they were
/// drawn: from the first stroke's end, the next is the stroke with an end nearest, taken from that
/// end. The gaps between them close with straight lines.
pub fn joined_strokes(strokes: &[Vec<[f32; 2]>]) -> Vec<[f32; 2]> {
    let mut left: Vec<&Vec<[f32; 2]>> = strokes.iter().filter(|s| !s.is_empty()).collect();
    if left.is_empty() {
        return Vec::new();
    }
    let mut path = left.remove(0).clone();
    let gap = |a: [f32; 2], b: [f32; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    while !left.is_empty() {
        let end = *path.last().expect("a stroke has points");
        // The nearest end of any stroke left, and whether it is the stroke's last point.
        let (index, reversed) = (0..left.len())
            .flat_map(|i| [(i, false), (i, true)])
            .min_by(|&(i, ri), &(j, rj)| {
                let end_of = |k: usize, r: bool| {
                    if r {
                        left[k][left[k].len() - 1]
                    } else {
                        left[k][0]
                    }
                };
                gap(end, end_of(i, ri)).total_cmp(&gap(end, end_of(j, rj)))
            })
            .expect("a stroke is left");
        let next = left.remove(index);
        if reversed {
            path.extend(next.iter().rev());
        } else {
            path.extend(next.iter());
        }
    }
    path
}

/// How near (a share of the drawing's larger side) the pen must come back to where it started for
/// what it draws after to count as drawn over the start.
const CLOSING_SHARE: f32 = 0.03;

/// A hand drawing (finite points kept) as one closed outline: once the pen has left the start and
/// comes back within [`CLOSING_SHARE`] of it, the rest (a close drawn past the start, or the
/// outline gone round again) is dropped. A drawing that stops short is left as it is: the
/// outline closes with the straight line back.
pub fn closed_drawing(points: &[[f32; 2]]) -> Vec<[f32; 2]> {
    let finite = finite_points(points);
    let Some((_, extent)) = drawing_box(&finite) else {
        return finite;
    };
    let (start, near) = (finite[0], CLOSING_SHARE * extent);
    let from_start = |p: [f32; 2]| (p[0] - start[0]).hypot(p[1] - start[1]);
    let mut left = false;
    for (i, p) in finite.iter().enumerate() {
        let d = from_start(*p);
        if d > 3.0 * near {
            left = true;
        } else if left && d <= near {
            return finite[..i].to_vec();
        }
    }
    finite
}

/// The points of a drawing whose coordinates are both finite.
fn finite_points(points: &[[f32; 2]]) -> Vec<[f32; 2]> {
    points
        .iter()
        .copied()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect()
}

/// `count` points evenly spaced by arc length along the closed polyline `points`.
pub fn resample_closed(points: &[[f32; 2]], count: usize) -> Vec<[f32; 2]> {
    let n = points.len();
    let segment = |i: usize| {
        let (a, b) = (points[i], points[(i + 1) % n]);
        (b[0] - a[0]).hypot(b[1] - a[1])
    };
    let total: f32 = (0..n).map(segment).sum();
    let mut out = Vec::with_capacity(count);
    let (mut index, mut walked) = (0usize, 0.0f32);
    for k in 0..count {
        let target = total * k as f32 / count as f32;
        while index < n - 1 && walked + segment(index) < target {
            walked += segment(index);
            index += 1;
        }
        let length = segment(index);
        let t = if length > 0.0 {
            ((target - walked) / length).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (a, b) = (points[index], points[(index + 1) % n]);
        out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
    }
    out
}

/// A hand-drawn-looking copy of a silhouette for training: a random start point and direction,
/// a small rotation, uneven scaling and per-point wobble. `random` yields uniform values in
/// `[0, 1)`.
pub fn jitter_polyline(points: &[[f32; 2]], random: &mut impl FnMut() -> f32) -> Vec<[f32; 2]> {
    if points.is_empty() {
        return Vec::new();
    }
    let mut signed = || 2.0 * random() - 1.0;
    let angle = 0.08 * signed();
    let (sx, sy) = (1.0 + 0.1 * signed(), 1.0 + 0.1 * signed());
    let (sin, cos) = angle.sin_cos();
    let extent = points
        .iter()
        .fold(0.0f32, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let wobble = 0.015 * extent;
    let shift = ((signed() + 1.0) / 2.0 * points.len() as f32) as usize % points.len();
    let reverse = signed() < 0.0;
    let mut out: Vec<[f32; 2]> = (0..points.len())
        .map(|i| {
            let p = points[(i + shift) % points.len()];
            let (x, y) = (p[0] * sx, p[1] * sy);
            [
                cos * x - sin * y + wobble * signed(),
                sin * x + cos * y + wobble * signed(),
            ]
        })
        .collect();
    if reverse {
        out.reverse();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_edges() -> (Vec<f32>, Vec<bool>) {
        let edges = vec![
            2.0, 0.0, 0.5, 0.0, //
            0.0, 2.0, 0.5, 0.0, //
            -2.0, 0.0, 0.5, 0.0, //
            0.0, -2.0, 0.5, 0.0, //
            9.0, 9.0, 0.5, 0.0,
        ];
        (edges, vec![true, true, true, true, false])
    }

    #[test]
    fn a_loop_is_drawn_closed_and_skips_missing_edges() {
        let (edges, mask) = square_edges();
        let points = outline_polyline(&edges, &mask);
        assert_eq!(points.len(), 4 * SAMPLES_PER_EDGE);
        assert_eq!(points[0], [0.0, 0.0]);
        assert!(points.iter().all(|p| p[0] <= 2.0 && p[1] <= 2.0));
    }

    #[test]
    fn curvature_bulges_to_the_left_of_the_edge() {
        let edges = [2.0, 0.0, 0.5, 0.5];
        let points = outline_polyline(&edges, &[true]);
        let apex = points[SAMPLES_PER_EDGE / 2];
        assert!((apex[1] - 0.5).abs() < 1e-5, "{apex:?}");
    }

    /// A 40 x 60 rectangle drawn from its bottom left corner, anticlockwise, `laps` times round
    /// (a share past 1 draws on over the start), 10 points a side.
    fn rectangle_drawn(laps: f32) -> Vec<[f32; 2]> {
        let corners = [[0.0, 0.0], [40.0, 0.0], [40.0, 60.0], [0.0, 60.0]];
        let count = (40.0 * laps) as usize;
        (0..=count)
            .map(|k| {
                let (side, t) = ((k / 10) % 4, (k % 10) as f32 / 10.0);
                let (a, b) = (corners[side], corners[(side + 1) % 4]);
                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
            })
            .collect()
    }

    #[test]
    fn strokes_drawn_in_any_order_and_direction_join_into_one_loop() {
        let (a, b, c, d) = ([0.0, 0.0], [40.0, 0.0], [40.0, 60.0], [0.0, 60.0]);
        // The four sides: the bottom, then the top drawn backwards, the left, the right upwards.
        let strokes = vec![vec![a, b], vec![c, d], vec![a, d], vec![b, c]];
        assert_eq!(joined_strokes(&strokes), [a, b, b, c, c, d, d, a]);
        assert!(joined_strokes(&[vec![], vec![]]).is_empty());
    }

    #[test]
    fn a_drawing_past_its_start_is_cut_where_it_came_back_and_a_short_one_kept() {
        let once: Vec<[f32; 2]> = rectangle_drawn(1.0);
        let closed = closed_drawing(&rectangle_drawn(1.3));
        assert_eq!(
            closed,
            once[..40],
            "drawn on past the start: cut at the start"
        );
        let twice = closed_drawing(&rectangle_drawn(2.0));
        assert_eq!(twice, once[..40], "gone round twice: once");
        let short = rectangle_drawn(0.9);
        assert_eq!(
            closed_drawing(&short),
            short,
            "stopped short: kept, closed later"
        );
    }

    #[test]
    fn strokes_are_normalized_and_end_with_the_pen_lifted() {
        let (edges, mask) = square_edges();
        let points: Vec<[f32; 2]> = outline_polyline(&edges, &mask)
            .iter()
            .map(|p| [p[0] * 30.0 + 5.0, p[1] * 30.0 - 7.0])
            .collect();
        let strokes = strokes_from_polyline(&points).unwrap();
        assert_eq!(strokes.len(), SKETCH_STEPS);
        assert!(strokes[..SKETCH_STEPS - 1].iter().all(|s| s[2] == 0.0));
        assert_eq!(strokes[SKETCH_STEPS - 1][2], 1.0);
        let mut at = [0.0f32, 0.0];
        let mut reach = 0.0f32;
        for s in &strokes {
            at = [at[0] + s[0], at[1] + s[1]];
            reach = reach.max(at[0].abs()).max(at[1].abs());
        }
        assert!((reach - 0.5).abs() < 0.02, "{reach}");
        // A finer record reads back as the same encoder steps.
        let fine = strokes_in_steps(&points, 4 * SKETCH_STEPS).unwrap();
        let coarse = encoder_steps(&fine).unwrap();
        assert_eq!(coarse.len(), SKETCH_STEPS);
        for (a, b) in strokes.iter().zip(&coarse) {
            assert!(
                (a[0] - b[0]).abs() < 0.02 && (a[1] - b[1]).abs() < 0.02,
                "{a:?} {b:?}"
            );
        }
        // What was divided out: the 2 x 2 square at 30 times, from (5, -7).
        let (centre, extent) = drawing_box(&points).unwrap();
        assert!((centre[0] - 35.0).abs() < 1e-4 && (centre[1] - 23.0).abs() < 1e-4);
        assert!((extent - 60.0).abs() < 1e-4, "{extent}");
        // The same shape at another size and place gives the same strokes.
        let small: Vec<[f32; 2]> = points.iter().map(|p| [p[0] / 10.0, p[1] / 10.0]).collect();
        let again = strokes_from_polyline(&small).unwrap();
        for (a, b) in strokes.iter().zip(&again) {
            assert!((a[0] - b[0]).abs() < 1e-4 && (a[1] - b[1]).abs() < 1e-4);
        }
    }

    #[test]
    fn a_drawing_without_extent_gives_no_strokes() {
        assert!(strokes_from_polyline(&[]).is_none());
        assert!(strokes_from_polyline(&[[1.0, 1.0], [1.0, 1.0]]).is_none());
        assert!(strokes_from_polyline(&[[f32::NAN, 0.0], [1.0, 1.0]]).is_none());
    }

    #[test]
    fn jitter_keeps_the_shape_recognizable() {
        let (edges, mask) = square_edges();
        let points = outline_polyline(&edges, &mask);
        let mut state = 7u32;
        let mut random = || {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (state >> 8) as f32 / (1u32 << 24) as f32
        };
        let jittered = jitter_polyline(&points, &mut random);
        assert_eq!(jittered.len(), points.len());
        let far = jittered
            .iter()
            .fold(0.0f32, |m, p| m.max(p[0].abs()).max(p[1].abs()));
        assert!(far > 1.7 && far < 2.6, "{far}");
    }
}
