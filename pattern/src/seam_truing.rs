//! Truing seams: every stitched pair of edges made equal in length, and left/right counterparts
//! made mirror images of each other, moving the panels' vertices as little as possible.
//!
//! Two steps:
//! 1. **Mirror.** Each named left/right pair whose loops match under a reflection (same edge
//!    count, a small RMS distance) is replaced by the mean of the two shapes, so that the right
//!    panel is exactly the left one reflected. From then on the right panel's vertices are images
//!    of the left one's, so every later move keeps them mirrored.
//! 2. **Lengths.** A stitched edge's length is `k · |end − start|`: curves are stored relative to
//!    their chord (arcs have their radius scaled with it), so moving the endpoints scales the
//!    curve. Gauss-Newton projection onto "both sides of every stitch are equally long" takes, in
//!    each round, the smallest weighted move of the free vertices that meets the linearized
//!    constraints, until every stitch matches to [`SOLVE_TOLERANCE_CM`].
//!
//! Gathered seams ([`StitchMismatch::is_gathered`]) are meant to differ and are left so. Where
//! truing would make a panel's outline cross itself, the stitches that differ most are left as
//! they were, one at a time, until it does not.

use std::collections::BTreeMap;

use kurbo::{Point, Vec2};

use crate::curve::Curve;
use crate::linear_solve::solve;
use crate::panel::Panel;
use crate::pattern::Pattern;
use crate::stitch::StitchSide;
use crate::stitch_lengths::{StitchMismatch, stitch_mismatches};

/// What truing promises: stitched edges equal in length to within this many cm (1 mm).
pub const TRUE_WITHIN_CM: f64 = 0.1;

/// The rounds stop once every stitch matches to this many cm.
pub const SOLVE_TOLERANCE_CM: f64 = 0.005;

/// The most Gauss-Newton rounds (each usually gains several digits).
const MAX_ROUNDS: usize = 30;

/// Two panels are mirrored only when their loops, reflected and centred, lie within this share
/// of the left panel's size (the square root of its area) of each other, RMS over the vertices.
const MIRROR_TOLERANCE_SHARE: f64 = 0.25;

/// Chords shorter than this (cm) have no direction; their stitches are left as they are.
const SHORTEST_CHORD_CM: f64 = 1e-6;

/// What truing did to a pattern. The length figures are over the seams meant to match (every
/// stitch but the gathered ones).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TruingReport {
    /// The seams meant to match whose two edges could be compared.
    pub stitches: usize,
    /// The largest length difference of a seam's two edges before truing, in cm.
    pub worst_before_cm: f64,
    /// The mean length difference before truing, in cm.
    pub mean_before_cm: f64,
    /// The largest length difference after truing, in cm.
    pub worst_after_cm: f64,
    /// The mean length difference after truing, in cm.
    pub mean_after_cm: f64,
    /// The farthest any vertex moved, in cm.
    pub largest_move_cm: f64,
    /// The (left, right) panel pairs made mirror images of each other.
    pub mirrored: Vec<(String, String)>,
    /// The pairs left as they were, each with the reason.
    pub not_mirrored: Vec<(String, String, String)>,
    /// The gathered stitches (by index), left gathered.
    pub gathered: Vec<usize>,
    /// The stitches (by index) left as they were: truing them too would have made an outline
    /// cross itself.
    pub left_as_they_were: Vec<usize>,
    /// Why the truing was not applied at all, when it was not.
    pub not_applied: Option<String>,
}

impl TruingReport {
    /// One line for people: how far apart the stitched edges were and are, and what mirrors.
    pub fn describe(&self) -> String {
        if let Some(why) = &self.not_applied {
            return format!("seams not trued: {why}");
        }
        let numbers = |stitches: &[usize]| {
            let n: Vec<String> = stitches.iter().map(|s| (s + 1).to_string()).collect();
            n.join(", ")
        };
        let mut line = if self.stitches == 0 {
            "seams: none to true".to_string()
        } else {
            format!(
                "seams trued: the worst of {} stitched pairs differed by {}, now {} (mean {}, now {}); vertices moved up to {}",
                self.stitches,
                length(self.worst_before_cm),
                length(self.worst_after_cm),
                length(self.mean_before_cm),
                length(self.mean_after_cm),
                length(self.largest_move_cm)
            )
        };
        if !self.mirrored.is_empty() {
            let pairs: Vec<String> = self
                .mirrored
                .iter()
                .map(|(l, r)| format!("{l}/{r}"))
                .collect();
            line += &format!("; mirrored {}", pairs.join(", "));
        }
        for (l, r, why) in &self.not_mirrored {
            line += &format!("; {l}/{r} not mirrored: {why}");
        }
        if !self.gathered.is_empty() {
            line += &format!("; stitches {} gathered, left so", numbers(&self.gathered));
        }
        if !self.left_as_they_were.is_empty() {
            line += &format!(
                "; stitches {} left as they were (truing them would make an outline cross itself)",
                numbers(&self.left_as_they_were)
            );
        }
        line
    }
}

/// Trues the seams of `pattern` in place: makes each of `mirror_pairs` (left, right panel names;
/// pairs with a missing panel are skipped) mirror images, then the two edges of every stitch
/// that is not gathered equally long, moving the vertices the least. Where that would make an
/// outline cross itself, the stitches that differ most (relative to their length) are left as
/// they were, one at a time, until it does not. Returns what it did.
pub fn true_seams(pattern: &mut Pattern, mirror_pairs: &[(&str, &str)]) -> TruingReport {
    true_seams_holding(pattern, mirror_pairs, &[], &[])
}

/// How much less a vertex of a held panel moves than a free one, in [`true_seams_holding`].
const HELD_WEIGHT: f64 = 1000.0;

/// [`true_seams`], with the panels named in `held` (a panel the user just drew) moving a
/// thousandth as much as the others, so that the panels stitched to them adapt, and the
/// stitches numbered in `flat` trued even where they now look gathered (they were flat before
/// the user's drawing).
pub fn true_seams_holding(
    pattern: &mut Pattern,
    mirror_pairs: &[(&str, &str)],
    held: &[&str],
    flat: &[usize],
) -> TruingReport {
    let original = pattern.clone();
    let mut flat = flat.to_vec();
    loop {
        *pattern = original.clone();
        let report = true_seams_once(pattern, mirror_pairs, held, &flat);
        // A gathered stitch whose edges the truing of the seams around it brought within a
        // gather's share is no longer gathered: it is trued with the rest, in a pass of its own.
        let ungathered: Vec<usize> = stitch_mismatches(pattern, UNGATHERED_WITHIN_CM)
            .into_iter()
            .filter(|m| report.gathered.contains(&m.stitch) && !m.is_gathered())
            .map(|m| m.stitch)
            .collect();
        if ungathered.is_empty() {
            return report;
        }
        flat.extend(ungathered);
    }
}

/// A gathered stitch whose edges end up within a gather's share and differ by more than this
/// (cm) is trued after all, see [`true_seams_holding`].
const UNGATHERED_WITHIN_CM: f64 = 0.01;

/// One pass of [`true_seams_holding`] with the stitches of `flat` taken as flat.
fn true_seams_once(
    pattern: &mut Pattern,
    mirror_pairs: &[(&str, &str)],
    held: &[&str],
    flat: &[usize],
) -> TruingReport {
    let original = pattern.clone();
    let (gathered, mut worst_first): (Vec<StitchMismatch>, Vec<StitchMismatch>) =
        stitch_mismatches(&original, f64::NEG_INFINITY)
            .into_iter()
            .partition(|m| m.is_gathered() && !flat.contains(&m.stitch));
    let before: Vec<f64> = worst_first
        .iter()
        .map(StitchMismatch::difference_cm)
        .collect();
    let mut report = TruingReport {
        stitches: before.len(),
        worst_before_cm: worst(&before),
        mean_before_cm: mean(&before),
        gathered: gathered.iter().map(|m| m.stitch).collect(),
        ..TruingReport::default()
    };
    worst_first.sort_by(|a, b| relative_difference(b).total_cmp(&relative_difference(a)));
    let mut left_out: Vec<usize> = Vec::new();
    loop {
        let mut trial = original.clone();
        let (mirrors, not_mirrored) = mirror(&mut trial, mirror_pairs);
        let skipped: Vec<usize> = report.gathered.iter().chain(&left_out).copied().collect();
        equalize_lengths(&mut trial, &mirrors, &skipped, held);
        match damage(&original, &trial) {
            None => {
                *pattern = trial;
                report.mirrored = mirrors.into_iter().map(|(l, r, _)| (l, r)).collect();
                report.not_mirrored = not_mirrored;
                break;
            }
            Some(why) => match worst_first.get(left_out.len()) {
                Some(m) => left_out.push(m.stitch),
                None => {
                    report.not_applied = Some(why);
                    left_out.clear();
                    break;
                }
            },
        }
    }
    left_out.sort();
    report.left_as_they_were = left_out;
    let after: Vec<f64> = stitch_mismatches(pattern, f64::NEG_INFINITY)
        .iter()
        .filter(|m| !report.gathered.contains(&m.stitch))
        .map(StitchMismatch::difference_cm)
        .collect();
    report.worst_after_cm = worst(&after);
    report.mean_after_cm = mean(&after);
    report.largest_move_cm = largest_move(&original, pattern);
    report
}

/// Symmetrizes every pair of `mirror_pairs` that mirrors (each panel in one pair at most);
/// returns the mirrors made and the pairs that do not mirror, with the reason.
#[allow(clippy::type_complexity)]
fn mirror(
    pattern: &mut Pattern,
    mirror_pairs: &[(&str, &str)],
) -> (
    Vec<(String, String, MirrorMatch)>,
    Vec<(String, String, String)>,
) {
    let mut mirrors: Vec<(String, String, MirrorMatch)> = Vec::new();
    let mut not_mirrored = Vec::new();
    for &(left, right) in mirror_pairs {
        let (Some(l), Some(r)) = (pattern.panels.get(left), pattern.panels.get(right)) else {
            continue;
        };
        let taken = |name: &str| mirrors.iter().any(|(l, r, _)| l == name || r == name);
        if left == right || taken(left) || taken(right) {
            continue;
        }
        match MirrorMatch::find(l, r) {
            Ok(found) => {
                found.symmetrize(pattern, left, right);
                mirrors.push((left.to_string(), right.to_string(), found));
            }
            Err(why) => not_mirrored.push((left.into(), right.into(), why)),
        }
    }
    (mirrors, not_mirrored)
}

/// What is wrong with `trial` that was not wrong with `original`: an outline that crosses
/// itself, or a vertex that is not a number.
fn damage(original: &Pattern, trial: &Pattern) -> Option<String> {
    for (name, panel) in &trial.panels {
        if panel.vertices.iter().any(|v| !v.is_finite()) {
            return Some(format!("the lengths could not be solved for on {name}"));
        }
        if panel.self_intersects() && !original.panels[name].self_intersects() {
            return Some(format!("it would make {name}'s outline cross itself"));
        }
    }
    None
}

/// A stitch's length difference per cm of its shorter edge.
fn relative_difference(m: &StitchMismatch) -> f64 {
    m.difference_cm() / m.lengths_cm[0].min(m.lengths_cm[1]).max(SHORTEST_CHORD_CM)
}

/// A length for people: in mm under a centimetre, in cm from there.
fn length(cm: f64) -> String {
    if cm < 1.0 {
        format!("{:.1} mm", cm * 10.0)
    } else {
        format!("{cm:.1} cm")
    }
}

fn worst(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, v| m.max(*v))
}

fn mean(values: &[f64]) -> f64 {
    if values.is_empty() {
        0.0
    } else {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

/// The farthest any vertex of `after` lies from where it was in `before`, in cm.
fn largest_move(before: &Pattern, after: &Pattern) -> f64 {
    before
        .panels
        .iter()
        .flat_map(|(name, panel)| {
            let moved = &after.panels[name].vertices;
            panel
                .vertices
                .iter()
                .zip(moved)
                .map(|(a, b)| a.distance(*b))
        })
        .fold(0.0, f64::max)
}

/// The vertex id at which each edge of `panel`'s loop starts.
fn loop_vertices(panel: &Panel) -> Vec<usize> {
    panel.edges.iter().map(|e| e.start()).collect()
}

/// The mean of a panel's loop points.
fn loop_centre(panel: &Panel) -> Point {
    let points = panel.loop_points();
    let sum = points.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2());
    (sum / points.len().max(1) as f64).to_point()
}

/// How a right panel's loop follows its left counterpart's when it is the left one reflected:
/// right loop point `j`, taken from its centre, is the left loop point [`Self::left_point`]
/// taken from the left centre, with coordinate `axis` negated.
#[derive(Clone, Debug)]
struct MirrorMatch {
    /// The coordinate the reflection negates (0: x, 1: y).
    axis: usize,
    /// The left loop point that right loop point 0 is the image of.
    shift: usize,
    /// Whether the right loop runs the other way round (a reflection turns a loop over).
    reversed: bool,
    /// The loop length of both panels.
    edges: usize,
    left_centre: Point,
    right_centre: Point,
}

impl MirrorMatch {
    /// The reflection of `right` onto `left` that fits best, or why there is none.
    fn find(left: &Panel, right: &Panel) -> Result<MirrorMatch, String> {
        let n = left.edges.len();
        if n != right.edges.len() || n < 3 {
            return Err(format!(
                "{} edges on the left, {} on the right",
                n,
                right.edges.len()
            ));
        }
        let (lp, rp) = (left.loop_points(), right.loop_points());
        let mut best: Option<(f64, MirrorMatch)> = None;
        for axis in 0..2 {
            for shift in 0..n {
                for reversed in [true, false] {
                    let m = MirrorMatch {
                        axis,
                        shift,
                        reversed,
                        edges: n,
                        left_centre: loop_centre(left),
                        right_centre: loop_centre(right),
                    };
                    let error: f64 = (0..n)
                        .map(|j| m.image(lp[m.left_point(j)]).distance_squared(rp[j]))
                        .sum();
                    if best.as_ref().is_none_or(|(e, _)| error < *e) {
                        best = Some((error, m));
                    }
                }
            }
        }
        let (error, found) = best.expect("at least one candidate");
        let rms = (error / n as f64).sqrt();
        let limit = MIRROR_TOLERANCE_SHARE * left.area().sqrt();
        if rms > limit {
            return Err(format!(
                "reflected, they lie {rms:.1} cm apart (RMS over the vertices; at most {limit:.1} cm mirror)"
            ));
        }
        Ok(found)
    }

    /// The left loop point that right loop point `j` is the image of.
    fn left_point(&self, j: usize) -> usize {
        let n = self.edges;
        if self.reversed {
            (self.shift + n - j % n) % n
        } else {
            (self.shift + j) % n
        }
    }

    /// The left edge that right edge `j` is the image of.
    fn left_edge(&self, j: usize) -> usize {
        let n = self.edges;
        if self.reversed {
            (self.shift + 2 * n - j % n - 1) % n
        } else {
            (self.shift + j) % n
        }
    }

    /// The reflection itself, about the origin.
    fn reflect(&self, v: Vec2) -> Vec2 {
        if self.axis == 0 {
            Vec2::new(-v.x, v.y)
        } else {
            Vec2::new(v.x, -v.y)
        }
    }

    /// The right panel's point that is the image of the left panel's point `p`.
    fn image(&self, p: Point) -> Point {
        self.right_centre + self.reflect(p - self.left_centre)
    }

    /// The left panel's point whose image is the right panel's point `p`.
    fn preimage(&self, p: Point) -> Point {
        self.left_centre + self.reflect(p - self.right_centre)
    }

    /// The right edge's curve that is the image of the left edge's `curve`.
    fn image_curve(&self, curve: &Curve) -> Curve {
        if self.reversed {
            curve.mirrored().reversed()
        } else {
            curve.mirrored()
        }
    }

    /// Replaces both panels by the mean of the left one and the right one reflected back.
    fn symmetrize(&self, pattern: &mut Pattern, left: &str, right: &str) {
        let right_panel = pattern.panels[right].clone();
        let right_vertices = loop_vertices(&right_panel);
        let l = pattern.panels.get_mut(left).expect("the pair's left panel");
        let left_vertices = loop_vertices(l);
        for (j, &rv) in right_vertices.iter().enumerate() {
            let lv = left_vertices[self.left_point(j)];
            let back = self.preimage(right_panel.vertices[rv]);
            l.vertices[lv] = l.vertices[lv].midpoint(back);
            let e = self.left_edge(j);
            let back_curve = self.image_curve(&right_panel.edges[j].curve);
            l.edges[e].curve = mean_curve(&l.edges[e].curve, &back_curve);
        }
        let l = l.clone();
        self.copy_image(
            &l,
            pattern
                .panels
                .get_mut(right)
                .expect("the pair's right panel"),
        );
    }

    /// Sets the right panel's loop to the image of the left panel's.
    fn copy_image(&self, left: &Panel, right: &mut Panel) {
        let left_vertices = loop_vertices(left);
        for (j, rv) in loop_vertices(right).into_iter().enumerate() {
            right.vertices[rv] = self.image(left.vertices[left_vertices[self.left_point(j)]]);
            right.edges[j].curve = self.image_curve(&left.edges[self.left_edge(j)].curve);
        }
    }
}

/// The mean of two curves of the same kind; the first where their kinds differ.
fn mean_curve(a: &Curve, b: &Curve) -> Curve {
    match (a, b) {
        (Curve::Quadratic { control: p }, Curve::Quadratic { control: q }) => Curve::Quadratic {
            control: p.midpoint(*q),
        },
        (
            Curve::Cubic {
                control1: p1,
                control2: p2,
            },
            Curve::Cubic {
                control1: q1,
                control2: q2,
            },
        ) => Curve::Cubic {
            control1: p1.midpoint(*q1),
            control2: p2.midpoint(*q2),
        },
        (
            Curve::Arc {
                radius: r,
                large_arc,
                right,
            },
            Curve::Arc {
                radius: s,
                large_arc: l2,
                right: r2,
            },
        ) if large_arc == l2 && right == r2 => Curve::Arc {
            radius: (r + s) / 2.0,
            large_arc: *large_arc,
            right: *right,
        },
        _ => a.clone(),
    }
}

/// Where a panel vertex comes from in the solve: a free variable, or the image of one under a
/// mirror.
#[derive(Clone, Copy, Debug)]
enum Source {
    Free(usize),
    Image(usize, usize),
}

/// One side of a stitch as the solve sees it: its endpoints and its length per cm of chord.
struct SolvedEdge {
    start: Source,
    end: Source,
    length_per_chord: f64,
}

/// Moves the vertices of `pattern` the least so that every stitch's edges (but those of the
/// stitches `left_out`) are equally long, keeping the right panel of every mirror a reflection
/// of the left one; the vertices of the `held` panels weigh [`HELD_WEIGHT`] times more.
fn equalize_lengths(
    pattern: &mut Pattern,
    mirrors: &[(String, String, MirrorMatch)],
    left_out: &[usize],
    held: &[&str],
) {
    // 1. Variables: the vertices of every panel that is not the right side of a mirror.
    let mut sources: BTreeMap<(String, usize), Source> = BTreeMap::new();
    let mut x: Vec<Point> = Vec::new();
    let mut weight: Vec<f64> = Vec::new();
    let is_image = |name: &str| mirrors.iter().any(|(_, r, _)| r == name);
    for (name, panel) in &pattern.panels {
        if is_image(name) {
            continue;
        }
        for v in loop_vertices(panel) {
            sources.entry((name.clone(), v)).or_insert_with(|| {
                x.push(panel.vertices[v]);
                weight.push(if held.contains(&name.as_str()) {
                    HELD_WEIGHT
                } else {
                    1.0
                });
                Source::Free(x.len() - 1)
            });
        }
    }
    for (m, (left, right, mirror)) in mirrors.iter().enumerate() {
        let left_vertices = loop_vertices(&pattern.panels[left]);
        for (j, rv) in loop_vertices(&pattern.panels[right])
            .into_iter()
            .enumerate()
        {
            if let Some(Source::Free(var)) = sources
                .get(&(left.clone(), left_vertices[mirror.left_point(j)]))
                .copied()
            {
                weight[var] += 1.0;
                sources.insert((right.clone(), rv), Source::Image(var, m));
            }
        }
    }
    let position = |x: &[Point], s: Source| match s {
        Source::Free(v) => x[v],
        Source::Image(v, m) => mirrors[m].2.image(x[v]),
    };
    // 2. The stitches, each as two edges of fixed length per cm of chord.
    let solved_edge = |side: &StitchSide| -> Option<SolvedEdge> {
        let panel = pattern.panels.get(&side.panel)?;
        let edge = panel.edges.get(side.edge)?;
        let (a, b) = panel.edge_points(side.edge);
        let chord = a.distance(b);
        if chord <= SHORTEST_CHORD_CM {
            return None;
        }
        Some(SolvedEdge {
            start: *sources.get(&(side.panel.clone(), edge.start()))?,
            end: *sources.get(&(side.panel.clone(), edge.end()))?,
            length_per_chord: panel.edge_length(side.edge) / chord,
        })
    };
    let stitches: Vec<[SolvedEdge; 2]> = pattern
        .stitches
        .iter()
        .enumerate()
        .filter(|(k, _)| !left_out.contains(k))
        .filter_map(|(_, s)| Some([solved_edge(&s.sides[0])?, solved_edge(&s.sides[1])?]))
        .collect();
    if stitches.is_empty() {
        return;
    }
    // The length of one edge and its gradient with respect to the variables it depends on.
    let length_and_gradient = |x: &[Point], e: &SolvedEdge| -> (f64, [(usize, Vec2); 2]) {
        let chord = position(x, e.end) - position(x, e.start);
        let along = chord / chord.hypot().max(SHORTEST_CHORD_CM) * e.length_per_chord;
        let through = |s: Source, g: Vec2| match s {
            Source::Free(v) => (v, g),
            Source::Image(v, m) => (v, mirrors[m].2.reflect(g)),
        };
        (
            e.length_per_chord * chord.hypot(),
            [through(e.end, along), through(e.start, -along)],
        )
    };
    // 3. Gauss-Newton projection: dx = −W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹c, a little damped so that the duplicate
    //    rows a mirror makes (its two stitches become one) do not make the system singular.
    for _ in 0..MAX_ROUNDS {
        let mut residuals = Vec::with_capacity(stitches.len());
        let mut rows: Vec<Vec<(usize, Vec2)>> = Vec::with_capacity(stitches.len());
        for [a, b] in &stitches {
            let (la, ga) = length_and_gradient(&x, a);
            let (lb, gb) = length_and_gradient(&x, b);
            residuals.push(la - lb);
            let mut row: Vec<(usize, Vec2)> = ga.to_vec();
            row.extend(gb.iter().map(|(v, g)| (*v, -*g)));
            rows.push(row);
        }
        if residuals.iter().all(|r| r.abs() <= SOLVE_TOLERANCE_CM) {
            break;
        }
        let dense = |row: &[(usize, Vec2)]| {
            let mut d: BTreeMap<usize, Vec2> = BTreeMap::new();
            for (v, g) in row {
                *d.entry(*v).or_insert(Vec2::ZERO) += *g;
            }
            d
        };
        let rows: Vec<BTreeMap<usize, Vec2>> = rows.iter().map(|r| dense(r)).collect();
        let m = rows.len();
        let mut system: Vec<Vec<f64>> = (0..m)
            .map(|i| {
                let mut line: Vec<f64> = (0..m)
                    .map(|k| {
                        rows[i]
                            .iter()
                            .filter_map(|(v, g)| rows[k].get(v).map(|h| g.dot(*h) / weight[*v]))
                            .sum()
                    })
                    .collect();
                line.push(residuals[i]);
                line
            })
            .collect();
        let damping = 1e-9 * (0..m).map(|i| system[i][i]).fold(0.0, f64::max) + 1e-12;
        for (i, line) in system.iter_mut().enumerate() {
            line[i] += damping;
        }
        let Some(y) = solve(system) else { break };
        for (row, yi) in rows.iter().zip(&y) {
            for (v, g) in row {
                x[*v] -= *g * (*yi / weight[*v]);
            }
        }
    }
    // 4. Back into the panels; arcs keep their bulge per cm of chord.
    let chords_before: BTreeMap<(String, usize), f64> = pattern
        .panels
        .iter()
        .flat_map(|(name, p)| {
            (0..p.edges.len()).map(move |k| {
                let (a, b) = p.edge_points(k);
                ((name.clone(), k), a.distance(b))
            })
        })
        .collect();
    for ((name, v), source) in &sources {
        let p = position(&x, *source);
        pattern
            .panels
            .get_mut(name)
            .expect("a solved panel")
            .vertices[*v] = p;
    }
    for (name, panel) in pattern.panels.iter_mut() {
        for k in 0..panel.edges.len() {
            let (a, b) = panel.edge_points(k);
            let before = chords_before[&(name.clone(), k)];
            if let Curve::Arc { radius, .. } = &mut panel.edges[k].curve
                && before > SHORTEST_CHORD_CM
            {
                *radius *= a.distance(b) / before;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classes::{class_slot, mirror_slot_pairs};
    use crate::stitch::Stitch;
    use crate::stitch_lengths::stitch_mismatches;
    use crate::templates::{GARMENT_TYPES, template};

    /// Two rectangles sewn side to side: a's right side (edge 1) to b's left side (edge 3).
    fn two_rectangles(a_height: f64, b_height: f64) -> Pattern {
        let mut p = Pattern::default();
        p.panels
            .insert("a".into(), Panel::rectangle(10.0, a_height));
        p.panels
            .insert("b".into(), Panel::rectangle(10.0, b_height));
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 1),
            StitchSide::new("b", 3),
        ));
        p
    }

    #[test]
    fn a_20_and_a_24_cm_side_meet_at_22_cm_each() {
        let mut p = two_rectangles(20.0, 24.0);
        let report = true_seams(&mut p, &[]);
        assert!((report.worst_before_cm - 4.0).abs() < 1e-9, "{report:?}");
        assert!(report.worst_after_cm <= SOLVE_TOLERANCE_CM, "{report:?}");
        let (a, b) = (p.panels["a"].edge_length(1), p.panels["b"].edge_length(3));
        // Each of the four end vertices moves 1 cm along its side: both sides end at 22 cm.
        assert!(
            (a - 22.0).abs() < 0.01 && (b - 22.0).abs() < 0.01,
            "{a} {b}"
        );
        assert!((report.largest_move_cm - 1.0).abs() < 0.01, "{report:?}");
        assert!(
            report.describe().contains("differed by 4.0 cm"),
            "{}",
            report.describe()
        );
    }

    #[test]
    fn a_curved_edge_keeps_its_bulge_and_its_length_is_matched() {
        let mut p = two_rectangles(20.0, 20.0);
        let b = p.panels.get_mut("b").unwrap();
        b.edges[3].curve = Curve::Quadratic {
            control: Point::new(0.5, 0.3),
        };
        let curved = b.edge_length(3);
        assert!(curved > 21.0, "the bulge adds length: {curved}");
        true_seams(&mut p, &[]);
        let (a, b) = (&p.panels["a"], &p.panels["b"]);
        assert!((a.edge_length(1) - b.edge_length(3)).abs() <= SOLVE_TOLERANCE_CM);
        assert_eq!(
            b.edges[3].curve,
            Curve::Quadratic {
                control: Point::new(0.5, 0.3)
            }
        );
    }

    #[test]
    fn a_stretched_tee_is_trued_to_a_millimetre_with_its_sleeves_mirrored() {
        let mut tee = template("tee").unwrap();
        let names: Vec<(String, usize)> = tee
            .panels
            .keys()
            .map(|n| (n.clone(), class_slot("tee", n).unwrap()))
            .collect();
        let mut renamed = Pattern {
            stitches: tee.stitches.clone(),
            ..Pattern::default()
        };
        // The template under the network's slot names, so the slot pairs name its panels.
        let key = |panel: &str| {
            let slot = names.iter().find(|(n, _)| n == panel).unwrap().1;
            crate::classes::CLASS_SLOTS[slot].0.to_string()
        };
        for (name, panel) in std::mem::take(&mut tee.panels) {
            renamed.panels.insert(key(&name), panel);
        }
        for s in &mut renamed.stitches {
            for side in &mut s.sides {
                side.panel = key(&side.panel);
            }
        }
        // Stretch one sleeve's and one bodice's vertex by 3 cm.
        renamed.panels.get_mut("sleeve_lf").unwrap().vertices[1] += Vec2::new(3.0, 1.0);
        renamed.panels.get_mut("top_front").unwrap().vertices[2] += Vec2::new(0.0, -3.0);
        assert!(!stitch_mismatches(&renamed, 1.0).is_empty());
        let pairs = mirror_slot_pairs();
        let report = true_seams(&mut renamed, &pairs);
        assert!(report.not_applied.is_none(), "{report:?}");
        assert!(report.worst_after_cm <= TRUE_WITHIN_CM, "{report:?}");
        assert!(stitch_mismatches(&renamed, TRUE_WITHIN_CM).is_empty());
        assert!(
            report
                .mirrored
                .contains(&("sleeve_lf".into(), "sleeve_rf".into())),
            "{report:?}"
        );
        let (l, r) = (&renamed.panels["sleeve_lf"], &renamed.panels["sleeve_rf"]);
        let m = MirrorMatch::find(l, r).unwrap();
        let lp = l.loop_points();
        for (j, p) in r.loop_points().iter().enumerate() {
            assert!(m.image(lp[m.left_point(j)]).distance(*p) < 1e-9);
        }
    }

    #[test]
    fn every_template_mirror_pair_is_found_to_mirror() {
        let pairs = mirror_slot_pairs();
        for garment in GARMENT_TYPES {
            let t = template(garment).unwrap();
            let by_key = |key: &str| {
                t.panels
                    .iter()
                    .find(|(n, _)| {
                        class_slot(garment, n).map(|s| crate::classes::CLASS_SLOTS[s].0)
                            == Some(key)
                    })
                    .map(|(_, p)| p)
            };
            for (left, right) in &pairs {
                if let (Some(l), Some(r)) = (by_key(left), by_key(right)) {
                    let found = MirrorMatch::find(l, r);
                    assert!(found.is_ok(), "{garment} {left}/{right}: {found:?}");
                }
            }
        }
    }

    #[test]
    fn left_and_right_with_different_edge_counts_are_not_mirrored_but_still_trued() {
        let mut p = two_rectangles(20.0, 23.0);
        p.panels
            .get_mut("b")
            .unwrap()
            .vertices
            .push(Point::new(5.0, 30.0));
        let b = p.panels.get_mut("b").unwrap();
        b.edges[2] = crate::edge::Edge::straight(2, 4);
        b.edges.insert(3, crate::edge::Edge::straight(4, 3));
        p.stitches[0].sides[1].edge = 4;
        let report = true_seams(&mut p, &[("a", "b")]);
        assert_eq!(report.not_mirrored.len(), 1, "{report:?}");
        assert!(report.not_mirrored[0].2.contains("4 edges on the left, 5"));
        assert!(report.worst_after_cm <= SOLVE_TOLERANCE_CM, "{report:?}");
    }

    #[test]
    fn a_ten_cm_edge_gathered_from_thirty_cm_stays_gathered_and_the_rest_is_trued() {
        let mut p = two_rectangles(20.0, 24.0);
        p.panels.insert("c".into(), Panel::rectangle(30.0, 5.0));
        p.stitches.push(Stitch::new(
            StitchSide::new("a", 2),
            StitchSide::new("c", 0),
        ));
        let report = true_seams(&mut p, &[]);
        assert_eq!(report.gathered, vec![1], "{report:?}");
        let (a, b) = (p.panels["a"].edge_length(1), p.panels["b"].edge_length(3));
        assert!((a - b).abs() <= SOLVE_TOLERANCE_CM, "{a} {b}");
        assert_eq!(
            p.panels["c"],
            Panel::rectangle(30.0, 5.0),
            "c is in no trued stitch"
        );
        assert!(report.worst_after_cm <= SOLVE_TOLERANCE_CM, "{report:?}");
        assert!(
            report.describe().contains("stitches 2 gathered"),
            "{}",
            report.describe()
        );
    }

    #[test]
    fn a_stitch_whose_truing_would_cross_an_outline_is_left_and_the_others_trued() {
        let mut p = two_rectangles(20.0, 22.0);
        p.panels.insert("tall".into(), Panel::rectangle(10.0, 15.0));
        // A notch whose inner corner sits 3 mm above the bottom edge: lengthening the notch's
        // side (10.9 cm, sewn to 15 cm) pulls the corner through the bottom.
        let notched = Panel::polygon(vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(5.0, 0.3),
            Point::new(0.0, 10.0),
        ]);
        assert!(!notched.self_intersects());
        p.panels.insert("notched".into(), notched.clone());
        p.stitches.push(Stitch::new(
            StitchSide::new("tall", 1),
            StitchSide::new("notched", 2),
        ));
        let report = true_seams(&mut p, &[]);
        assert_eq!(report.left_as_they_were, vec![1], "{report:?}");
        assert!(report.gathered.is_empty(), "{report:?}");
        assert_eq!(p.panels["notched"], notched);
        let (a, b) = (p.panels["a"].edge_length(1), p.panels["b"].edge_length(3));
        assert!((a - b).abs() <= SOLVE_TOLERANCE_CM, "{a} {b}");
        assert!(report.describe().contains("stitches 2 left as they were"));
    }
}
