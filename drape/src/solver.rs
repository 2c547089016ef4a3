//! A staged XPBD cloth solver with small substeps, as garment simulators do it: first sew with
//! gravity off and the body colliding, stitches closing gradually (their rest lengths shrink to
//! zero) while stretch is compliant; then weld the closed seams and let the garment settle under
//! gravity with stiff stretch, stopping once it is at rest.

use crate::cloth::Cloth;
use crate::constraints::{DistanceConstraint, StitchConstraint};
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// Settings of a simulation; lengths in cm, times in s. Compliances are per substep
/// (compliance / dt²) for particles of unit inverse mass: 0 is rigid, 1 undoes a third of an
/// error per pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimParams {
    /// The length of one frame.
    pub frame_dt: f32,
    /// Substeps per drape frame.
    pub substeps: u32,
    /// Substeps per sewing frame (no gravity to carry, so fewer suffice).
    pub sew_substeps: u32,
    /// Constraint passes per substep.
    pub iterations: u32,
    /// Gravity, applied while draping.
    pub gravity: Vec3,
    /// Stretch compliance while sewing, so that panels can give where the body is in the way.
    pub sew_stretch_alpha: f32,
    /// Stretch compliance while draping.
    pub stretch_alpha: f32,
    /// Compression compliance (both phases): cloth buckles rather than resisting compression.
    /// Gathered seams (a skirt twice its waistband's length) need it very soft: stiffer
    /// compression (2) left the rows under the seam stretched beyond 10%.
    pub compress_alpha: f32,
    /// Bending compliance.
    pub bend_alpha: f32,
    /// Stitch compliance while sewing.
    pub stitch_alpha: f32,
    /// Frames over which the stitches' rest lengths shrink from their initial gaps to zero.
    pub close_frames: u32,
    /// Sewing ends once every stitched pair is closer than this (cm).
    pub sew_tolerance: f32,
    /// The most frames spent sewing.
    pub max_sew_frames: u32,
    /// When sewing ends with a stitched pair further apart than this (cm), the garment cannot
    /// pass the checks and draping is skipped.
    pub abandon_gap: f32,
    /// The fewest frames spent draping.
    pub min_drape_frames: u32,
    /// The most frames spent draping.
    pub max_drape_frames: u32,
    /// Draping stops once the mean particle speed falls below this (cm/s).
    pub rest_speed: f32,
    /// How far outside the body surface the cloth is kept (cm).
    pub collision_offset: f32,
    /// The Coulomb friction coefficient between cloth and body while draping (sewing is
    /// frictionless, so that panels slide round the body to meet).
    pub friction: f32,
    /// Velocity damping while sewing (1/s).
    pub sew_damping: f32,
    /// Velocity damping while draping (1/s).
    pub drape_damping: f32,
    /// The fastest a particle may move while draping (cm/s): air drag gives light cloth a low
    /// terminal velocity, and a slow garment does not wedge itself onto the body.
    pub max_speed: f32,
    /// While draping, particles touching the body weigh this share of their inverse mass in the
    /// cloth constraints (shock propagation): what hangs is pulled up to what the body holds,
    /// instead of dragging it down, so a skirt stays on the hips.
    pub contact_weight: f32,
    /// Draping ramps gravity up linearly over this many frames, so that the garment lowers onto
    /// the body instead of dropping onto it and wedging itself on stretched.
    pub gravity_ramp_frames: u32,
    /// Over-relaxation of stretch corrections (1 is plain Gauss-Seidel; up to about 1.8 speeds
    /// up convergence of long chains).
    pub over_relaxation: f32,
    /// After every drape frame, edges longer than this share of their rest length are shortened
    /// to it (Provot's strain limiting), so that the iteration-limited solver ends inextensible.
    pub strain_limit: f32,
    /// The most strain-limiting sweeps per frame.
    pub strain_sweeps: u32,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            frame_dt: 1.0 / 50.0,
            substeps: 16,
            sew_substeps: 8,
            iterations: 2,
            gravity: Vec3::new(0.0, -981.0, 0.0),
            sew_stretch_alpha: 0.5,
            stretch_alpha: 0.0,
            compress_alpha: 200.0,
            bend_alpha: 50.0,
            stitch_alpha: 0.0,
            close_frames: 30,
            sew_tolerance: 0.5,
            max_sew_frames: 60,
            abandon_gap: 2.0,
            min_drape_frames: 15,
            max_drape_frames: 50,
            rest_speed: 3.0,
            collision_offset: 0.3,
            friction: 0.5,
            sew_damping: 8.0,
            drape_damping: 2.0,
            max_speed: 40.0,
            contact_weight: 0.1,
            gravity_ramp_frames: 20,
            over_relaxation: 1.0,
            strain_limit: 1.03,
            strain_sweeps: 8,
        }
    }
}

/// What a simulation did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SimStats {
    /// Frames spent sewing.
    pub sew_frames: u32,
    /// Frames spent draping.
    pub drape_frames: u32,
    /// Whether sewing closed every stitch within the tolerance.
    pub sewn: bool,
    /// Whether draping came to rest before its frame limit.
    pub settled: bool,
}

/// The phase a frame belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase {
    /// Sewing, with the stitches' rest lengths at this share of their initial gaps.
    Sew(f32),
    /// Draping under gravity.
    Drape,
}

/// The simulation state of one cloth.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// Current positions.
    pub x: Vec<Vec3>,
    /// Current velocities.
    pub v: Vec<Vec3>,
    /// Inverse masses (0 pins a particle).
    pub w: Vec<f32>,
    /// Edge constraints, at the rest lengths of the flat panels.
    pub stretch: Vec<DistanceConstraint>,
    /// Bending constraints across each interior edge.
    pub bend: Vec<DistanceConstraint>,
    /// Stitched pairs.
    pub stitches: Vec<StitchConstraint>,
    /// Each stitched pair's distance when sewing ended, just before welding (cm).
    pub sew_gaps: Vec<f32>,
    /// For each particle, the particle it is welded to (itself unless welded).
    pub welded_to: Vec<u32>,
    prev: Vec<Vec3>,
    /// Inverse masses scaled for contact while draping (see `SimParams::contact_weight`).
    wc: Vec<f32>,
    /// Whether each particle was within [`CONTACT_MARGIN`] of the collision offset when the body
    /// was last checked.
    near: Vec<bool>,
    /// Where each particle was when the body's distance was last looked up, and that distance
    /// (cm): until it has moved far enough to come within the contact margin (see
    /// [`SDF_SLOPE`]), it needs no new lookup.
    looked_up_at: Vec<Vec3>,
    looked_up_distance: Vec<f32>,
    /// The grid those distances were looked up in (its address), so that another body's
    /// grid starts afresh.
    looked_up_in: usize,
}

/// A bound on how fast the body's distance grid can change along any direction (cm per cm): the
/// nodes hold distances (slope at most 1.1 between neighbours, checked in `sdf.rs`), trilinear
/// interpolation makes that at most √3 times as much, and outside the grid the distance to its
/// box adds 1.
const SDF_SLOPE: f32 = 3.0;

/// How far (cm) beyond the collision offset a particle still counts as touching the body.
const CONTACT_MARGIN: f32 = 0.3;

impl Simulation {
    /// A simulation of `cloth` starting at rest in its current (flat, placed) shape.
    pub fn new(cloth: &Cloth) -> Self {
        let x = cloth.mesh.positions.clone();
        let stretch = cloth
            .edges()
            .into_iter()
            .map(|[a, b]| DistanceConstraint::at_rest(&x, a, b))
            .collect();
        let bend = cloth
            .bending_pairs()
            .into_iter()
            .map(|[a, b]| DistanceConstraint::at_rest(&x, a, b))
            .collect();
        let stitches = cloth
            .stitches
            .iter()
            .map(|&[a, b]| StitchConstraint::new(&x, a, b))
            .collect();
        Simulation {
            sew_gaps: Vec::new(),
            welded_to: (0..x.len() as u32).collect(),
            v: vec![Vec3::ZERO; x.len()],
            w: vec![1.0; x.len()],
            wc: vec![1.0; x.len()],
            near: vec![false; x.len()],
            looked_up_at: x.clone(),
            looked_up_distance: vec![f32::NEG_INFINITY; x.len()],
            looked_up_in: 0,
            prev: x.clone(),
            x,
            stretch,
            bend,
            stitches,
        }
    }

    /// Advance one frame of `phase`; sewing starts the frame at `share` of the stitches' initial
    /// gaps and ends it at `share_end`, shrinking them evenly over the substeps.
    pub fn frame(&mut self, body: Option<&SdfGrid>, p: &SimParams, phase: Phase, share_end: f32) {
        self.frame_with_gravity(body, p, phase, share_end, 1.0);
    }

    /// [`Simulation::frame`] with gravity scaled by `gravity_share` while draping.
    pub fn frame_with_gravity(
        &mut self,
        body: Option<&SdfGrid>,
        p: &SimParams,
        phase: Phase,
        share_end: f32,
        gravity_share: f32,
    ) {
        let substeps = match phase {
            Phase::Sew(_) => p.sew_substeps,
            Phase::Drape => p.substeps,
        }
        .max(1);
        let dt = p.frame_dt / substeps as f32;
        let (gravity, damping, stretch_alpha, friction) = match phase {
            Phase::Sew(_) => (Vec3::ZERO, p.sew_damping, p.sew_stretch_alpha, 0.0),
            Phase::Drape => (
                p.gravity * gravity_share,
                p.drape_damping,
                p.stretch_alpha,
                p.friction,
            ),
        };
        let keep = (1.0 - damping * dt).max(0.0);
        for step in 0..substeps {
            for i in 0..self.x.len() {
                self.prev[i] = self.x[i];
                if self.w[i] > 0.0 {
                    self.v[i] += gravity * dt;
                    self.x[i] += self.v[i] * dt;
                }
            }
            let contact = matches!(phase, Phase::Drape) && body.is_some();
            for ((wc, &w), &near) in self.wc.iter_mut().zip(&self.w).zip(&self.near) {
                *wc = if contact && near {
                    w * p.contact_weight
                } else {
                    w
                };
            }
            let share = match phase {
                Phase::Sew(start) => {
                    let t = (step + 1) as f32 / substeps as f32;
                    Some(start + (share_end - start) * t)
                }
                Phase::Drape => None,
            };
            let margin = p.collision_offset + CONTACT_MARGIN;
            for iteration in 0..p.iterations {
                if let Some(share) = share {
                    for s in &self.stitches {
                        s.project(&mut self.x, &self.wc, share, p.stitch_alpha);
                    }
                }
                for c in &self.stretch {
                    c.project_relaxed(
                        &mut self.x,
                        &self.wc,
                        stretch_alpha,
                        p.compress_alpha,
                        p.over_relaxation,
                    );
                }
                for c in &self.bend {
                    c.project(&mut self.x, &self.wc, p.bend_alpha);
                }
                // Colliding once per substep, after the last pass, keeps the cloth out of the
                // body as well as colliding after every pass did, at half the distance lookups.
                if let (Some(sdf), true) = (body, iteration + 1 == p.iterations) {
                    self.collide(sdf, p.collision_offset, friction, margin);
                }
            }
            let cap = match phase {
                Phase::Sew(_) => f32::INFINITY,
                Phase::Drape => p.max_speed,
            };
            for i in 0..self.x.len() {
                let v = (self.x[i] - self.prev[i]) * (keep / dt);
                let speed = v.length();
                self.v[i] = if speed > cap { v * (cap / speed) } else { v };
            }
        }
        if phase == Phase::Drape {
            self.limit_strain(body, p);
        }
        self.follow_welds();
    }

    /// Shorten every edge stretched past `strain_limit` to it, sweeping from the top down until
    /// none is or the sweeps run out; the body pushes the cloth back out after each sweep. The
    /// lower end of a sloping edge takes most of the correction (shock propagation: what hangs
    /// is pulled up to what holds it), so one sweep carries the support down a whole panel.
    fn limit_strain(&mut self, body: Option<&SdfGrid>, p: &SimParams) {
        for _ in 0..p.strain_sweeps {
            let mut worst = 0.0f32;
            for c in &self.stretch {
                let (a, b) = (c.a as usize, c.b as usize);
                let d = self.x[b] - self.x[a];
                let len = d.length();
                let limit = c.rest * p.strain_limit;
                if len <= limit {
                    continue;
                }
                let slope = (d.y / len).clamp(-1.0, 1.0);
                let (wa, wb) = (
                    self.w[a] * (1.0 + slope) * 0.5,
                    self.w[b] * (1.0 - slope) * 0.5,
                );
                let wsum = wa + wb;
                if wsum == 0.0 {
                    continue;
                }
                worst = worst.max(len / c.rest);
                let dl = (len - limit) / wsum;
                let n = d / len;
                self.x[a] += n * (dl * wa);
                self.x[b] -= n * (dl * wb);
            }
            if let Some(sdf) = body {
                self.collide(
                    sdf,
                    p.collision_offset,
                    0.0,
                    p.collision_offset + CONTACT_MARGIN,
                );
            }
            if worst <= p.strain_limit + 0.01 {
                break;
            }
        }
    }

    /// Weld every stitched pair into one particle at the pair's centroid; constraints then act on
    /// the welded particle, so seams stay closed and their tension spreads over the cloth.
    pub fn weld(&mut self) {
        let n = self.x.len();
        let mut parent: Vec<u32> = (0..n as u32).collect();
        fn root(parent: &mut [u32], mut i: u32) -> u32 {
            while parent[i as usize] != i {
                parent[i as usize] = parent[parent[i as usize] as usize];
                i = parent[i as usize];
            }
            i
        }
        for s in &self.stitches {
            let (a, b) = (root(&mut parent, s.a), root(&mut parent, s.b));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
        let rep: Vec<u32> = (0..n as u32).map(|i| root(&mut parent, i)).collect();
        let mut sum = vec![Vec3::ZERO; n];
        let mut count = vec![0u32; n];
        for i in 0..n {
            sum[rep[i] as usize] += self.x[i];
            count[rep[i] as usize] += 1;
        }
        for i in 0..n {
            let r = rep[i] as usize;
            if r == i {
                self.x[i] = sum[i] / count[i] as f32;
                self.w[i] /= count[i] as f32;
            } else {
                self.w[i] = 0.0;
            }
            self.v[i] = Vec3::ZERO;
        }
        let remap = |c: &DistanceConstraint| DistanceConstraint {
            a: rep[c.a as usize],
            b: rep[c.b as usize],
            rest: c.rest,
        };
        self.stretch = self
            .stretch
            .iter()
            .map(remap)
            .filter(|c| c.a != c.b)
            .collect();
        self.bend = self.bend.iter().map(remap).filter(|c| c.a != c.b).collect();
        self.welded_to = rep;
        self.follow_welds();
        self.sort_from_the_top();
    }

    /// Order the stretch constraints from the highest to the lowest, so that each Gauss-Seidel
    /// sweep carries the support of a hanging garment (shoulders, hips) all the way down.
    pub fn sort_from_the_top(&mut self) {
        let x = &self.x;
        let top = |c: &DistanceConstraint| -x[c.a as usize].y.max(x[c.b as usize].y);
        self.stretch.sort_by(|a, b| top(a).total_cmp(&top(b)));
    }

    fn follow_welds(&mut self) {
        for i in 0..self.x.len() {
            let r = self.welded_to[i] as usize;
            if r != i {
                self.x[i] = self.x[r];
                self.v[i] = self.v[r];
            }
        }
    }

    /// Push every particle that is closer to the body than `offset` back out along the normal;
    /// with `friction` > 0, position-based Coulomb friction (Macklin et al. 2014) then cancels
    /// the substep's tangential motion when it is under `friction` times the push (static), and
    /// shortens it by that much otherwise (kinetic).
    fn collide(&mut self, sdf: &SdfGrid, offset: f32, friction: f32, margin: f32) {
        let grid = std::ptr::from_ref(sdf) as usize;
        if self.looked_up_in != grid {
            self.looked_up_in = grid;
            self.looked_up_distance.fill(f32::NEG_INFINITY);
        }
        for i in 0..self.x.len() {
            if self.w[i] == 0.0 {
                continue;
            }
            // Far enough from the body when last looked up, and not moved enough since to
            // come within the margin: no push, not near, as a lookup would find.
            let clearance = self.looked_up_distance[i] - margin.max(offset);
            let moved = (self.x[i] - self.looked_up_at[i]).length_squared();
            if clearance > 0.0 && moved * SDF_SLOPE * SDF_SLOPE < clearance * clearance {
                self.near[i] = false;
                continue;
            }
            let (d, n) = sdf.distance_and_gradient(self.x[i]);
            self.looked_up_at[i] = self.x[i];
            self.looked_up_distance[i] = d;
            self.near[i] = d < margin;
            if d >= offset {
                continue;
            }
            let push = offset - d;
            self.x[i] += n * push;
            if friction > 0.0 {
                let step = self.x[i] - self.prev[i];
                let tangential = step - n * n.dot(step);
                let slide = tangential.length();
                let stop = friction * push;
                self.x[i] -= if slide <= stop {
                    tangential
                } else {
                    tangential * (stop / slide)
                };
            }
        }
    }

    /// The distance between each stitched pair (cm).
    pub fn stitch_gaps(&self) -> Vec<f32> {
        self.stitches.iter().map(|s| s.gap(&self.x)).collect()
    }

    /// The largest distance between stitched pairs (cm).
    pub fn max_stitch_gap(&self) -> f32 {
        self.stitch_gaps().into_iter().fold(0.0, f32::max)
    }

    /// The mean particle speed (cm/s).
    pub fn mean_speed(&self) -> f32 {
        self.v.iter().map(|v| v.length()).sum::<f32>() / self.v.len().max(1) as f32
    }

    /// Sew (closing the stitches over `close_frames`, then holding them until every gap is
    /// within the tolerance), weld the stitched pairs, then drape until at rest. Draping is
    /// skipped when sewing leaves a gap over `abandon_gap`.
    pub fn run(&mut self, body: Option<&SdfGrid>, p: &SimParams) -> SimStats {
        let mut stats = SimStats::default();
        let close = p.close_frames.max(1) as f32;
        while stats.sew_frames < p.max_sew_frames && !self.stitches.is_empty() {
            let k = stats.sew_frames as f32;
            let start = (1.0 - k / close).max(0.0);
            let end = (1.0 - (k + 1.0) / close).max(0.0);
            self.frame(body, p, Phase::Sew(start), end);
            stats.sew_frames += 1;
            if end == 0.0 && self.max_stitch_gap() < p.sew_tolerance {
                stats.sewn = true;
                break;
            }
        }
        stats.sewn |= self.stitches.is_empty();
        self.sew_gaps = self.stitch_gaps();
        if self
            .sew_gaps
            .iter()
            .any(|&g| g.is_nan() || g > p.abandon_gap)
        {
            return stats;
        }
        self.weld();
        while stats.drape_frames < p.max_drape_frames {
            let ramp = p.gravity_ramp_frames.max(1) as f32;
            let g = ((stats.drape_frames + 1) as f32 / ramp).min(1.0);
            self.frame_with_gravity(body, p, Phase::Drape, 0.0, g);
            stats.drape_frames += 1;
            if stats.drape_frames >= p.min_drape_frames && self.mean_speed() < p.rest_speed {
                stats.settled = true;
                break;
            }
        }
        stats
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::mesh::TriMesh;
    use crate::sdf::tests::sphere;

    /// A flat square sheet in the x-z plane at height `y`, `n` by `n` cells of `h` cm.
    pub(crate) fn sheet(n: u32, h: f32, y: f32) -> Cloth {
        let mut mesh = TriMesh::default();
        let half = n as f32 * h / 2.0;
        for j in 0..=n {
            for i in 0..=n {
                mesh.positions
                    .push(Vec3::new(i as f32 * h - half, y, j as f32 * h - half));
            }
        }
        let id = |i: u32, j: u32| j * (n + 1) + i;
        for j in 0..n {
            for i in 0..n {
                mesh.triangles.push([id(i, j), id(i, j + 1), id(i + 1, j)]);
                mesh.triangles
                    .push([id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)]);
            }
        }
        let count = mesh.positions.len();
        Cloth {
            mesh,
            labels: vec![0; count],
            panel_names: vec!["sheet".into()],
            stitches: vec![],
        }
    }

    #[test]
    fn pinned_sheet_hangs_without_stretching() {
        let cloth = sheet(10, 2.0, 0.0);
        let mut sim = Simulation::new(&cloth);
        sim.w[0] = 0.0;
        sim.w[10] = 0.0;
        let p = SimParams::default();
        let stats = sim.run(None, &p);
        assert!(stats.drape_frames >= p.min_drape_frames);
        let lowest = sim.x.iter().map(|x| x.y).fold(f32::INFINITY, f32::min);
        assert!(lowest < -15.0, "the free edge falls: {lowest}");
        let worst = sim
            .stretch
            .iter()
            .map(|c| c.strain(&sim.x))
            .fold(0.0, f32::max);
        assert!(worst < 1.1, "max strain {worst}");
        assert_eq!(sim.x[0], cloth.mesh.positions[0], "pinned corner stays");
    }

    #[test]
    fn sheet_dropped_on_a_sphere_stays_outside() {
        let body = SdfGrid::build(&sphere(10.0, 24, 48), 1.0, 6.0);
        let mut sim = Simulation::new(&sheet(16, 2.0, 11.0));
        sim.run(Some(&body), &SimParams::default());
        let deepest = sim
            .x
            .iter()
            .map(|&x| body.distance(x))
            .fold(f32::INFINITY, f32::min);
        assert!(deepest > -0.1, "deepest {deepest}");
        let lowest = sim.x.iter().map(|x| x.y).fold(f32::INFINITY, f32::min);
        assert!(lowest < 0.0, "the sheet drapes over the sphere: {lowest}");
    }

    #[test]
    fn sewing_closes_stitches_gradually() {
        let mut cloth = sheet(4, 2.0, 0.0);
        cloth.stitches = vec![[0, 4], [20, 24]];
        let mut sim = Simulation::new(&cloth);
        let p = SimParams {
            max_drape_frames: 0,
            ..SimParams::default()
        };
        sim.frame(None, &p, Phase::Sew(1.0), 0.9);
        let gap = sim.max_stitch_gap();
        assert!(gap > 6.5 && gap < 7.8, "a tenth of the gap closes: {gap}");
        let stats = sim.run(None, &p);
        assert!(stats.sewn && stats.sew_frames >= p.close_frames);
        assert!(sim.sew_gaps.iter().all(|&g| g < p.sew_tolerance));
        assert_eq!(sim.x[0], sim.x[4], "the closed pairs are welded");
    }
}
