//! Quality checks on a draped garment; a garment that fails any of them is rejected.

use std::fmt;

use crate::constraints::DistanceConstraint;
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// The limits a drape must meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QualityLimits {
    /// The largest mean distance between stitched vertex pairs (cm).
    pub mean_stitch_gap: f32,
    /// The largest distance between any stitched pair (cm).
    pub max_stitch_gap: f32,
    /// How deep (cm) inside the body a vertex must be to count as inside.
    pub inside_depth: f32,
    /// The largest share of vertices inside the body.
    pub max_inside_share: f32,
    /// The largest edge length over rest length.
    pub max_strain: f32,
}

impl Default for QualityLimits {
    fn default() -> Self {
        QualityLimits {
            mean_stitch_gap: 0.5,
            max_stitch_gap: 2.0,
            inside_depth: 0.5,
            max_inside_share: 0.01,
            max_strain: 1.10,
        }
    }
}

/// The measured quality of a drape.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quality {
    /// Whether every position is finite.
    pub finite: bool,
    /// The mean stitched-pair distance (cm).
    pub mean_stitch_gap: f32,
    /// The largest stitched-pair distance (cm).
    pub max_stitch_gap: f32,
    /// The share of vertices deeper inside the body than the limit's depth.
    pub inside_share: f32,
    /// The largest edge length over rest length.
    pub max_strain: f32,
}

/// One reason to reject a drape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rejection {
    /// A position is NaN or infinite.
    NonFinite,
    /// The mean stitch gap is over the limit (cm).
    MeanStitchGap(f32),
    /// Some stitch gap is over the limit (cm).
    MaxStitchGap(f32),
    /// Too many vertices are inside the body (share).
    InsideBody(f32),
    /// Some edge is stretched over the limit (strain).
    Stretched(f32),
}

impl Rejection {
    /// A short stable name, for counting rejections by reason.
    pub fn kind(&self) -> &'static str {
        match self {
            Rejection::NonFinite => "non_finite",
            Rejection::MeanStitchGap(_) => "mean_stitch_gap",
            Rejection::MaxStitchGap(_) => "max_stitch_gap",
            Rejection::InsideBody(_) => "inside_body",
            Rejection::Stretched(_) => "stretched",
        }
    }
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rejection::NonFinite => write!(f, "a vertex position is not finite"),
            Rejection::MeanStitchGap(g) => write!(f, "mean stitch gap {g:.2} cm"),
            Rejection::MaxStitchGap(g) => write!(f, "max stitch gap {g:.2} cm"),
            Rejection::InsideBody(s) => write!(f, "{:.1}% of vertices inside the body", 100.0 * s),
            Rejection::Stretched(s) => {
                write!(f, "an edge is stretched by {:.1}%", 100.0 * (s - 1.0))
            }
        }
    }
}

impl Quality {
    /// Measure positions `x` against their rest edges and the body, with the stitched pairs'
    /// gaps as sewing left them.
    pub fn measure(
        x: &[Vec3],
        edges: &[DistanceConstraint],
        gaps: &[f32],
        body: &SdfGrid,
        limits: &QualityLimits,
    ) -> Self {
        let finite = x.iter().all(|p| p.is_finite()) && gaps.iter().all(|g| g.is_finite());
        let inside = x
            .iter()
            .filter(|&&p| body.distance(p) < -limits.inside_depth)
            .count();
        Quality {
            finite,
            mean_stitch_gap: gaps.iter().sum::<f32>() / gaps.len().max(1) as f32,
            max_stitch_gap: gaps.iter().copied().fold(0.0, f32::max),
            inside_share: inside as f32 / x.len().max(1) as f32,
            max_strain: edges.iter().map(|e| e.strain(x)).fold(0.0, f32::max),
        }
    }

    /// Every limit this drape breaks; empty when it passes.
    pub fn rejections(&self, limits: &QualityLimits) -> Vec<Rejection> {
        if !self.finite {
            return vec![Rejection::NonFinite];
        }
        let mut out = Vec::new();
        if self.mean_stitch_gap > limits.mean_stitch_gap {
            out.push(Rejection::MeanStitchGap(self.mean_stitch_gap));
        }
        if self.max_stitch_gap > limits.max_stitch_gap {
            out.push(Rejection::MaxStitchGap(self.max_stitch_gap));
        }
        if self.inside_share > limits.max_inside_share {
            out.push(Rejection::InsideBody(self.inside_share));
        }
        if self.max_strain > limits.max_strain {
            out.push(Rejection::Stretched(self.max_strain));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdf::tests::sphere;

    fn setup() -> (SdfGrid, Vec<Vec3>, Vec<DistanceConstraint>) {
        let body = SdfGrid::build(&sphere(10.0, 16, 32), 1.0, 4.0);
        let x: Vec<Vec3> = (0..100)
            .map(|i| Vec3::new(i as f32 * 0.1 - 5.0, 11.0, 0.0))
            .collect();
        let edges = (0..99)
            .map(|i| DistanceConstraint::at_rest(&x, i, i + 1))
            .collect();
        (body, x, edges)
    }

    #[test]
    fn a_good_drape_passes() {
        let (body, x, edges) = setup();
        let limits = QualityLimits::default();
        let q = Quality::measure(&x, &edges, &[0.1, 0.3], &body, &limits);
        assert!(q.rejections(&limits).is_empty(), "{q:?}");
        assert!((q.max_strain - 1.0).abs() < 1e-5);
    }

    #[test]
    fn each_limit_rejects() {
        let (body, mut x, edges) = setup();
        let limits = QualityLimits::default();
        x[50].y += 0.8;
        x[60] = Vec3::ZERO;
        x[61] = Vec3::new(0.0, 1.0, 0.0);
        let q = Quality::measure(&x, &edges, &[0.1, 2.5], &body, &limits);
        let kinds: Vec<_> = q.rejections(&limits).iter().map(Rejection::kind).collect();
        assert_eq!(
            kinds,
            [
                "mean_stitch_gap",
                "max_stitch_gap",
                "inside_body",
                "stretched"
            ]
        );
        x[3].x = f32::NAN;
        let q = Quality::measure(&x, &edges, &[], &body, &limits);
        assert_eq!(q.rejections(&limits), vec![Rejection::NonFinite]);
    }
}
