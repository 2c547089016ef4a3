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
    pub fn project(&self, x: &mut [Vec3], w: &[f32], alpha_tilde: f32) {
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
        let dl = c / (wsum + alpha_tilde);
        let n = d / len;
        x[a] += n * (dl * w[a]);
        x[b] -= n * (dl * w[b]);
    }

    /// The current length divided by the rest length.
    pub fn strain(&self, x: &[Vec3]) -> f32 {
        (x[self.a as usize] - x[self.b as usize]).length() / self.rest.max(1e-9)
    }
}

/// Pulls two boundary particles of stitched edges together, at most `max_step` cm per projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StitchConstraint {
    /// The particle on the first edge.
    pub a: u32,
    /// The matching particle on the second edge.
    pub b: u32,
}

impl StitchConstraint {
    /// Move the pair towards each other by at most `max_step` (cm) in total.
    pub fn project(&self, x: &mut [Vec3], w: &[f32], max_step: f32) {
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
        let step = len.min(max_step) / wsum;
        let n = d / len;
        x[a] += n * (step * w[a]);
        x[b] -= n * (step * w[b]);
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
    fn stitch_moves_at_most_max_step_and_then_closes() {
        let mut x = vec![Vec3::ZERO, Vec3::new(0.0, 0.0, 10.0)];
        let s = StitchConstraint { a: 0, b: 1 };
        s.project(&mut x, &[1.0, 1.0], 1.0);
        assert!((s.gap(&x) - 9.0).abs() < 1e-6);
        assert!((x[0].z - 0.5).abs() < 1e-6);
        for _ in 0..20 {
            s.project(&mut x, &[1.0, 1.0], 1.0);
        }
        assert!(s.gap(&x) < 1e-6);
    }
}
