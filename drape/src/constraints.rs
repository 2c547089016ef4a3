//! XPBD constraints on cloth particles: edge distance (stretch and bending) and stitches.

use crate::vec3::Vec3;

/// Keeps two particles at a rest distance, with a compliance given at projection time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistanceConstraint {
    /// The first particle.
    pub a: u32,
    /// The second particle.
    pub b: u32,
    /// The rest distance (cm).
    pub rest: f32,
}

impl DistanceConstraint {
    /// A constraint keeping the particles' current distance in `x`.
    pub fn at_rest(x: &[Vec3], a: u32, b: u32) -> Self {
        let rest = (x[a as usize] - x[b as usize]).length();
        DistanceConstraint { a, b, rest }
    }

    /// One XPBD projection with time-scaled compliance `alpha_tilde` (compliance / dt²).
    #[inline]
    pub fn project(&self, x: &mut [Vec3], w: &[f32], alpha_tilde: f32) {
        self.project_asymmetric(x, w, alpha_tilde, alpha_tilde);
    }

    /// One XPBD projection with one compliance when stretched (`stretch_alpha`) and another when
    /// compressed (`compress_alpha`): cloth resists stretch far more than compression, which it
    /// relieves by buckling.
    #[inline]
    pub fn project_asymmetric(
        &self,
        x: &mut [Vec3],
        w: &[f32],
        stretch_alpha: f32,
        compress_alpha: f32,
    ) {
        self.project_relaxed(x, w, stretch_alpha, compress_alpha, 1.0);
    }

    /// [`DistanceConstraint::project_asymmetric`] with the stretch correction scaled by
    /// `relaxation` (successive over-relaxation).
    #[inline]
    pub fn project_relaxed(
        &self,
        x: &mut [Vec3],
        w: &[f32],
        stretch_alpha: f32,
        compress_alpha: f32,
        relaxation: f32,
    ) {
        let (a, b) = (self.a as usize, self.b as usize);
        let wsum = w[a] + w[b];
        if wsum == 0.0 {
            return;
        }
        let d = x[b] - x[a];
        let len = d.length();
        if len < 1e-9 {
            return;
        }
        let c = len - self.rest;
        let (alpha, scale) = if c > 0.0 {
            (stretch_alpha, relaxation)
        } else {
            (compress_alpha, 1.0)
        };
        let dl = scale * c / (wsum + alpha);
        let n = d / len;
        x[a] += n * (dl * w[a]);
        x[b] -= n * (dl * w[b]);
    }

    /// The current length divided by the rest length.
    pub fn strain(&self, x: &[Vec3]) -> f32 {
        (x[self.a as usize] - x[self.b as usize]).length() / self.rest.max(1e-9)
    }
}

/// Pulls two boundary particles of stitched edges together: a one-sided distance constraint
/// whose rest length the solver shrinks from the pair's initial gap to zero while sewing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StitchConstraint {
    /// The particle on the first edge.
    pub a: u32,
    /// The matching particle on the second edge.
    pub b: u32,
    /// The pair's distance when sewing started (cm).
    pub initial: f32,
}

impl StitchConstraint {
    /// A stitch between `a` and `b` at their current distance in `x`.
    pub fn new(x: &[Vec3], a: u32, b: u32) -> Self {
        let initial = (x[a as usize] - x[b as usize]).length();
        StitchConstraint { a, b, initial }
    }

    /// One XPBD projection pulling the pair to at most `share` of its initial distance, with
    /// time-scaled compliance `alpha_tilde`; a pair already closer is left alone.
    #[inline]
    pub fn project(&self, x: &mut [Vec3], w: &[f32], share: f32, alpha_tilde: f32) {
        let (a, b) = (self.a as usize, self.b as usize);
        let wsum = w[a] + w[b];
        if wsum == 0.0 {
            return;
        }
        let d = x[b] - x[a];
        let len = d.length();
        let c = len - share * self.initial;
        if len < 1e-9 || c <= 0.0 {
            return;
        }
        let dl = c / (wsum + alpha_tilde);
        let n = d / len;
        x[a] += n * (dl * w[a]);
        x[b] -= n * (dl * w[b]);
    }

    /// The distance between the pair (cm).
    pub fn gap(&self, x: &[Vec3]) -> f32 {
        (x[self.a as usize] - x[self.b as usize]).length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiff_distance_restores_rest_length_by_weights() {
        let mut x = vec![Vec3::ZERO, Vec3::new(3.0, 0.0, 0.0)];
        let c = DistanceConstraint {
            a: 0,
            b: 1,
            rest: 2.0,
        };
        c.project(&mut x, &[1.0, 0.0], 0.0);
        assert_eq!(
            x[0],
            Vec3::new(1.0, 0.0, 0.0),
            "only the free particle moves"
        );
        assert!((c.strain(&x) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn compliance_softens_the_correction() {
        let mut x = vec![Vec3::ZERO, Vec3::new(4.0, 0.0, 0.0)];
        let c = DistanceConstraint {
            a: 0,
            b: 1,
            rest: 2.0,
        };
        c.project(&mut x, &[1.0, 1.0], 2.0);
        assert!(
            (c.strain(&x) * 2.0 - 3.0).abs() < 1e-6,
            "half the error remains"
        );
    }

    #[test]
    fn compression_is_softer_than_stretch() {
        let c = DistanceConstraint {
            a: 0,
            b: 1,
            rest: 2.0,
        };
        let mut long = vec![Vec3::ZERO, Vec3::new(3.0, 0.0, 0.0)];
        c.project_asymmetric(&mut long, &[1.0, 1.0], 0.0, 2.0);
        assert!((c.strain(&long) - 1.0).abs() < 1e-6, "stretch is undone");
        let mut short = vec![Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0)];
        c.project_asymmetric(&mut short, &[1.0, 1.0], 0.0, 2.0);
        assert!(
            (c.strain(&short) - 0.75).abs() < 1e-6,
            "half the compression remains"
        );
    }

    #[test]
    fn stitch_closes_to_its_shrinking_target_and_never_pushes() {
        let mut x = vec![Vec3::ZERO, Vec3::new(0.0, 0.0, 10.0)];
        let s = StitchConstraint::new(&x, 0, 1);
        assert_eq!(s.initial, 10.0);
        s.project(&mut x, &[1.0, 1.0], 0.6, 0.0);
        assert!((s.gap(&x) - 6.0).abs() < 1e-5);
        assert!(
            (x[0].z - 2.0).abs() < 1e-5,
            "both ends move by their weights"
        );
        s.project(&mut x, &[1.0, 1.0], 0.8, 0.0);
        assert!(
            (s.gap(&x) - 6.0).abs() < 1e-5,
            "a closer pair is left alone"
        );
        s.project(&mut x, &[1.0, 1.0], 0.0, 0.0);
        assert!(s.gap(&x) < 1e-5);
    }
}
