//! Draping a pattern on a body: build the cloth, simulate, check the result.

use pattern::Pattern;

use crate::body::Body;
use crate::checks::{Quality, QualityLimits, Rejection};
use crate::cloth::Cloth;
use crate::solver::{SimParams, SimStats, Simulation};
use crate::unsewn_cloth::{GarmentError, build_cloth};

/// Settings of a drape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrapeParams {
    /// The target triangle edge length (cm).
    pub edge: f64,
    /// The simulation settings.
    pub sim: SimParams,
    /// The quality limits.
    pub limits: QualityLimits,
}

impl Default for DrapeParams {
    fn default() -> Self {
        DrapeParams {
            edge: 2.5,
            sim: SimParams::default(),
            limits: QualityLimits::default(),
        }
    }
}

/// A draped garment with what the simulation did and how good the result is.
#[derive(Clone, Debug)]
pub struct Draped {
    /// The cloth at rest on the body.
    pub cloth: Cloth,
    /// Simulation figures.
    pub stats: SimStats,
    /// Measured quality.
    pub quality: Quality,
    /// The limits the drape broke; empty when it is accepted.
    pub rejections: Vec<Rejection>,
}

impl Draped {
    /// Whether the drape passed every check.
    pub fn accepted(&self) -> bool {
        self.rejections.is_empty()
    }
}

/// Sew and drape `pattern` on `body`, then check the result.
pub fn drape(pattern: &Pattern, body: &Body, params: &DrapeParams) -> Result<Draped, GarmentError> {
    let mut cloth = build_cloth(pattern, params.edge)?;
    let mut sim = Simulation::new(&cloth);
    let stats = sim.run(Some(&body.sdf), &params.sim);
    let quality = Quality::measure(
        &sim.x,
        &sim.stretch,
        &sim.sew_gaps,
        &body.sdf,
        &params.limits,
    );
    cloth.mesh.positions = sim.x;
    Ok(Draped {
        rejections: quality.rejections(&params.limits),
        cloth,
        stats,
        quality,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{BodyPose, body_for};

    #[test]
    fn a_skirt_drapes_on_the_apose_body() {
        let skirt = pattern::templates::template("skirt_4_panels").unwrap();
        let body = body_for(&skirt, BodyPose::APose);
        let (lo, hi) = body.mesh.bounds();
        assert!(
            hi.x - lo.x < 130.0,
            "the A-pose arms hang: span {}",
            hi.x - lo.x
        );
        let params = DrapeParams {
            edge: 4.0,
            ..DrapeParams::default()
        };
        let draped = drape(&skirt, body, &params).unwrap();
        assert!(draped.accepted(), "{:?}", draped.rejections);
        let (lo, hi) = draped.cloth.mesh.bounds();
        assert!(
            lo.y < -45.0 && hi.y > -20.0 && hi.y < 0.0,
            "the skirt hangs from the waist: hem at {}, waist at {}",
            lo.y,
            hi.y
        );
    }
}
