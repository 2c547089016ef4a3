//! Parametric edits of one panel along a direction of its own 2D frame: longer or shorter at
//! its hem, a wider or narrower hem.
//!
//! Both keep the panel's upper third (its waist, its sleeve cap: where it is sewn on) as it is
//! and spread the change below it linearly, so the hem moves by the whole amount and the side
//! seams stay straight where they were straight. Curves are stored relative to their chords and
//! follow their endpoints.

use kurbo::{Point, Vec2};

use crate::panel::Panel;
use crate::pattern::Pattern;
use crate::stitch::StitchSide;

/// The share of a panel's length, from its top, that an edit leaves as it is.
pub const KEPT_TOP_SHARE: f64 = 1.0 / 3.0;

/// The hem factors [`scale_hem`] can make.
pub const HEM_FACTORS: std::ops::RangeInclusive<f64> = 0.2..=5.0;

/// Points within this many cm of the hem's level count as the hem when its width is measured.
const HEM_BAND_CM: f64 = 1.0;

/// A panel's extent along `along` (a unit vector of its 2D frame pointing towards the hem).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// The top's position along the direction.
    pub top: f64,
    /// The hem's position along the direction.
    pub hem: f64,
}

impl Span {
    /// The span of `panel`'s corner points along `along`.
    pub fn of(panel: &Panel, along: Vec2) -> Span {
        let t: Vec<f64> = panel
            .vertices
            .iter()
            .map(|v| v.to_vec2().dot(along))
            .collect();
        Span {
            top: t.iter().copied().fold(f64::INFINITY, f64::min),
            hem: t.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// The length from top to hem, in cm.
    pub fn length(self) -> f64 {
        self.hem - self.top
    }

    /// Where the kept top part ends.
    fn cut(self) -> f64 {
        self.top + KEPT_TOP_SHARE * self.length()
    }

    /// How much of an edit a point at position `t` takes: 0 above the cut, 1 at the hem.
    fn share(self, t: f64) -> f64 {
        self.share_below(self.cut(), t)
    }

    /// [`Self::share`] with the kept top ending at `cut`.
    fn share_below(self, cut: f64, t: f64) -> f64 {
        ((t - cut) / (self.hem - cut).max(1e-9)).clamp(0.0, 1.0)
    }
}

/// Why an edit cannot be made.
#[derive(Clone, Debug, PartialEq)]
pub struct ReshapeError(pub String);

/// The most of what lies below the kept top that a shortening takes away.
const MOST_TAKEN_BELOW: f64 = 0.9;

/// The least share of a panel's length, from its top, that a shortening keeps as it is.
const LEAST_KEPT_TOP_SHARE: f64 = 0.1;

/// Makes `panel` `cm` longer (shorter when negative) at its hem, along `along` (a unit vector
/// of the panel's frame pointing from its top to its hem). A shortening that would take more
/// than nine tenths of what lies below the kept top keeps less of the top, down to a tenth of
/// the panel's length (a long sleeve made short keeps less than a third of its cap as it was).
pub fn lengthen(panel: &mut Panel, along: Vec2, cm: f64) -> Result<(), ReshapeError> {
    let span = Span::of(panel, along);
    let cut = span.cut().min(span.hem + cm / MOST_TAKEN_BELOW);
    let least_cut = span.top + LEAST_KEPT_TOP_SHARE * span.length();
    if cut < least_cut {
        return Err(ReshapeError(format!(
            "it is {:.0} cm long and keeps at least its top {:.0} cm: it can be at most {:.0} cm shorter",
            span.length(),
            least_cut - span.top,
            MOST_TAKEN_BELOW * (span.hem - least_cut)
        )));
    }
    for v in &mut panel.vertices {
        let share = span.share_below(cut, v.to_vec2().dot(along));
        *v += along * (cm * share);
    }
    Ok(())
}

/// Scales the width of `panel`'s hem by `factor` about the panel's middle, the change spread
/// linearly from the kept top down to the hem (`along` as for [`lengthen`]).
pub fn scale_hem(panel: &mut Panel, along: Vec2, factor: f64) -> Result<(), ReshapeError> {
    if !HEM_FACTORS.contains(&factor) {
        return Err(ReshapeError(format!(
            "a hem {factor:.2} times as wide is out of reach"
        )));
    }
    let span = Span::of(panel, along);
    let across = Vec2::new(-along.y, along.x);
    let a: Vec<f64> = panel
        .vertices
        .iter()
        .map(|v| v.to_vec2().dot(across))
        .collect();
    let middle = (a.iter().copied().fold(f64::INFINITY, f64::min)
        + a.iter().copied().fold(f64::NEG_INFINITY, f64::max))
        / 2.0;
    for (v, a) in panel.vertices.iter_mut().zip(a) {
        let share = span.share(v.to_vec2().dot(along));
        *v += across * ((a - middle) * (factor - 1.0) * share);
    }
    Ok(())
}

/// The width of `panel` at its hem: the extent across `along` of its corner points within
/// 1 cm of the hem's level.
pub fn hem_width(panel: &Panel, along: Vec2) -> f64 {
    let span = Span::of(panel, along);
    let across = Vec2::new(-along.y, along.x);
    let at_hem: Vec<f64> = panel
        .vertices
        .iter()
        .filter(|v| v.to_vec2().dot(along) >= span.hem - HEM_BAND_CM)
        .map(|v| v.to_vec2().dot(across))
        .collect();
    at_hem.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - at_hem.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The length (cm) of `panel`'s hem, along its edges: the edges whose ends both lie within 1 cm
/// of the hem's level or, where none does (a slanted or pointed hem), the one edge whose middle
/// lies furthest along `along`.
pub fn hem_length(panel: &Panel, along: Vec2) -> f64 {
    let span = Span::of(panel, along);
    let at = |v: usize| panel.vertices[v].to_vec2().dot(along);
    let level: Vec<usize> = (0..panel.edges.len())
        .filter(|&e| {
            let [a, b] = panel.edges[e].endpoints;
            at(a).min(at(b)) >= span.hem - HEM_BAND_CM
        })
        .collect();
    if !level.is_empty() {
        return level.iter().map(|&e| panel.edge_length(e)).sum();
    }
    let middle = |e: usize| {
        let [a, b] = panel.edges[e].endpoints;
        at(a) + at(b)
    };
    (0..panel.edges.len())
        .max_by(|&x, &y| middle(x).total_cmp(&middle(y)))
        .map_or(0.0, |e| panel.edge_length(e))
}

/// The width of `panel`'s outline across `along` at the level where its kept top ends: the hem
/// factor that gives it straight sides below there is this over [`hem_width`].
pub fn width_below_top(panel: &Panel, along: Vec2) -> f64 {
    let level = Span::of(panel, along).cut();
    let across = Vec2::new(-along.y, along.x);
    let outline = panel.flatten(0.05);
    let mut crossings = Vec::new();
    for (k, a) in outline.iter().enumerate() {
        let b = outline[(k + 1) % outline.len()];
        let (ta, tb) = (a.to_vec2().dot(along), b.to_vec2().dot(along));
        if (ta - level) * (tb - level) <= 0.0 && (ta - tb).abs() > 1e-12 {
            let p = a.lerp(b, (level - ta) / (tb - ta));
            crossings.push(p.to_vec2().dot(across));
        }
    }
    crossings.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - crossings.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The unit direction (sign arbitrary) along which `panel`'s corners spread most: a sleeve's
/// length.
pub fn longest_direction(panel: &Panel) -> Vec2 {
    let points = panel.loop_points();
    let n = points.len().max(1) as f64;
    let mean = points.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2()) / n;
    let (mut xx, mut xy, mut yy) = (0.0, 0.0, 0.0);
    for p in &points {
        let d = p.to_vec2() - mean;
        xx += d.x * d.x;
        xy += d.x * d.y;
        yy += d.y * d.y;
    }
    let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
    Vec2::new(angle.cos(), angle.sin())
}

/// The unit vector of `panel`'s 2D frame whose image in 3D points most nearly along `world`
/// (a direction in the garment's frame); `None` when the panel lies across it.
pub fn panel_direction(panel: &Panel, world: [f64; 3]) -> Option<Vec2> {
    let origin = panel.point_3d(Point::ZERO);
    let image = |p: Point| {
        let q = panel.point_3d(p);
        [0, 1, 2]
            .iter()
            .map(|&i| (q[i] - origin[i]) * world[i])
            .sum::<f64>()
    };
    let d = Vec2::new(image(Point::new(1.0, 0.0)), image(Point::new(0.0, 1.0)));
    (d.hypot() > 1e-6).then(|| d.normalize())
}

/// The unit vector of panel `name`'s frame that points from its edges sewn to the panels
/// `sewn_to` accepts into the panel, square to those edges' chord: from a sleeve's armhole
/// towards its cuff. `None` when no such edge is sewn or the chord has no length.
pub fn away_from_sewn_edges(
    pattern: &Pattern,
    name: &str,
    sewn_to: impl Fn(&str) -> bool,
) -> Option<Vec2> {
    let panel = pattern.panels.get(name)?;
    let sewn: Vec<(Point, Point)> = (0..panel.edges.len())
        .filter(|&edge| {
            let side = StitchSide::new(name, edge);
            pattern.stitch_of(&side).is_some_and(|(_, stitch)| {
                stitch
                    .sides
                    .iter()
                    .any(|other| *other != side && sewn_to(&other.panel))
            })
        })
        .map(|edge| panel.edge_points(edge))
        .collect();
    // The edges run one way round the loop, so their chords add up to the whole seam's.
    let chord = sewn.iter().fold(Vec2::ZERO, |sum, (a, b)| sum + (*b - *a));
    if sewn.is_empty() || chord.hypot() < 1e-9 {
        return None;
    }
    let seam_middle = sewn
        .iter()
        .fold(Vec2::ZERO, |sum, (a, b)| sum + a.to_vec2() + b.to_vec2())
        / (2 * sewn.len()) as f64;
    let centre = panel
        .vertices
        .iter()
        .fold(Vec2::ZERO, |sum, v| sum + v.to_vec2())
        / panel.vertices.len().max(1) as f64;
    let square = Vec2::new(-chord.y, chord.x).normalize();
    Some(if square.dot(centre - seam_middle) >= 0.0 {
        square
    } else {
        -square
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 40 × 60 cm trapezoid skirt panel standing in the XY plane, waist (30 cm) up, hem
    /// (40 cm) down: its 2D y axis is the garment's up.
    fn skirt_panel() -> Panel {
        Panel::polygon(vec![
            Point::new(-20.0, -30.0),
            Point::new(20.0, -30.0),
            Point::new(15.0, 30.0),
            Point::new(-15.0, 30.0),
        ])
    }

    #[test]
    fn a_short_wide_sleeve_runs_from_its_armhole_not_along_its_longest_side() {
        // The tee's front sleeve: 14 cm from the armhole (right, slanted) to the cuff (left),
        // 47 cm round; sewn to the bodice along the armhole and to its back half along the rest.
        let sleeve = Panel::polygon(
            [(-7.0, -23.0), (7.0, -23.5), (3.0, 4.5), (-7.0, 23.5)]
                .map(|(x, y)| Point::new(x, y))
                .to_vec(),
        );
        let mut pattern = Pattern::default();
        pattern.panels.insert("sleeve".into(), sleeve);
        pattern.panels.insert("bodice".into(), skirt_panel());
        pattern.panels.insert("back".into(), skirt_panel());
        for (edge, other, their) in [(1, "bodice", 0), (0, "back", 2), (2, "back", 0)] {
            pattern.stitches.push(crate::stitch::Stitch::new(
                StitchSide::new("sleeve", edge),
                StitchSide::new(other, their),
            ));
        }
        let along = away_from_sewn_edges(&pattern, "sleeve", |p| p == "bodice").unwrap();
        // Square to the armhole's chord (-4, 28), towards the cuff.
        let expected = Vec2::new(-28.0, -4.0).normalize();
        assert!((along - expected).hypot() < 1e-9, "{along:?}");
        let length = Span::of(&pattern.panels["sleeve"], along).length();
        assert!((length - 13.79).abs() < 0.01, "{length}");
        assert!(away_from_sewn_edges(&pattern, "sleeve", |p| p == "hood").is_none());
    }

    #[test]
    fn a_panel_ten_cm_longer_keeps_its_top_and_moves_its_hem_ten_cm() {
        let mut p = skirt_panel();
        let down = panel_direction(&p, [0.0, -1.0, 0.0]).unwrap();
        assert!((down - Vec2::new(0.0, -1.0)).hypot() < 1e-12);
        let before = Span::of(&p, down);
        lengthen(&mut p, down, 10.0).unwrap();
        let after = Span::of(&p, down);
        assert!((after.length() - before.length() - 10.0).abs() < 1e-9);
        assert_eq!(
            &p.vertices[2..],
            &skirt_panel().vertices[2..],
            "the waist stays"
        );
        assert!((hem_width(&p, down) - 40.0).abs() < 1e-9);
    }

    #[test]
    fn a_hem_is_as_long_as_its_level_edges_or_a_slanted_hem_as_its_lowest_edge() {
        let level = skirt_panel();
        let down = Vec2::new(0.0, -1.0);
        assert!((hem_length(&level, down) - 40.0).abs() < 1e-9);
        // One hem corner 5 cm higher: no edge has both ends within 1 cm of the hem's level.
        let mut slanted = skirt_panel();
        slanted.vertices[1].y = -25.0;
        assert!((hem_length(&slanted, down) - 40.0f64.hypot(5.0)).abs() < 1e-9);
        assert!(
            hem_width(&slanted, down) < 1e-9,
            "the corners' rule sees no width"
        );
    }

    #[test]
    fn a_deep_shortening_keeps_less_of_the_top_and_one_past_a_tenth_is_refused() {
        let down = Vec2::new(0.0, -1.0);
        let mut p = skirt_panel();
        lengthen(&mut p, down, -15.0).unwrap();
        assert!((Span::of(&p, down).length() - 45.0).abs() < 1e-9);
        // 60 cm long: 45 cm off is more than nine tenths of the lower 40 cm, so the kept top
        // shrinks to the top 10 cm (45 cm is nine tenths of the 50 below it).
        let mut p = skirt_panel();
        lengthen(&mut p, down, -45.0).unwrap();
        assert!((Span::of(&p, down).length() - 15.0).abs() < 1e-9);
        assert_eq!(
            &p.vertices[2..],
            &skirt_panel().vertices[2..],
            "the waist stays"
        );
        let mut p = skirt_panel();
        let err = lengthen(&mut p, down, -50.0).unwrap_err();
        assert!(err.0.contains("at most 49 cm shorter"), "{err:?}");
        assert_eq!(p, skirt_panel(), "a refused edit changes nothing");
    }

    #[test]
    fn a_hem_a_fifth_wider_is_48_cm_and_the_waist_stays_30() {
        let mut p = skirt_panel();
        let down = Vec2::new(0.0, -1.0);
        scale_hem(&mut p, down, 1.2).unwrap();
        assert!(
            (hem_width(&p, down) - 48.0).abs() < 1e-9,
            "{}",
            hem_width(&p, down)
        );
        assert_eq!(&p.vertices[2..], &skirt_panel().vertices[2..]);
        assert!(scale_hem(&mut p, down, 9.0).is_err());
    }

    #[test]
    fn the_width_where_the_top_ends_makes_straight_sides() {
        let mut p = skirt_panel();
        let down = Vec2::new(0.0, -1.0);
        // A third of the way down the 60 cm, the sides are 30 + 10/3 = 33.3 cm apart.
        let width = width_below_top(&p, down);
        assert!((width - (30.0 + 10.0 / 3.0)).abs() < 1e-9, "{width}");
        let factor = width / hem_width(&p, down);
        scale_hem(&mut p, down, factor).unwrap();
        assert!((hem_width(&p, down) - width).abs() < 1e-9);
    }

    #[test]
    fn a_sleeve_lying_along_x_is_lengthened_along_x() {
        // A sleeve in the XZ plane, turned 90° about X, its 2D x axis along the arm.
        let mut sleeve = Panel::polygon(vec![
            Point::new(0.0, -8.0),
            Point::new(50.0, -6.0),
            Point::new(50.0, 6.0),
            Point::new(0.0, 8.0),
        ]);
        sleeve.rotation = [90.0, 0.0, 0.0];
        sleeve.translation = [20.0, 30.0, 0.0];
        let out = panel_direction(&sleeve, [1.0, 0.0, 0.0]).unwrap();
        assert!((out - Vec2::new(1.0, 0.0)).hypot() < 1e-9, "{out:?}");
        assert!(
            panel_direction(&sleeve, [0.0, 1.0, 0.0]).is_none(),
            "it lies flat"
        );
        assert!((longest_direction(&sleeve).x.abs() - 1.0).abs() < 1e-9);
        lengthen(&mut sleeve, out, 10.0).unwrap();
        assert!((Span::of(&sleeve, out).length() - 60.0).abs() < 1e-9);
    }
}
