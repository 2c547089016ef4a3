//! Draping a pattern on a body: build the cloth, simulate, check the result.

use pattern::Pattern;

use crate::body::Body;
use crate::checks::{Quality, QualityLimits, Rejection};
use crate::cloth::Cloth;
use crate::garment::{GarmentError, build_cloth};
use crate::solver::{SimParams, SimStats, Simulation};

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
