//! An XPBD cloth solver with small substeps: sew the panels together without gravity, then let
//! the garment settle on the body under gravity, stopping once it is at rest.

use crate::cloth::Cloth;
use crate::constraints::{DistanceConstraint, StitchConstraint};
use crate::sdf::SdfGrid;
use crate::vec3::Vec3;

/// Settings of a simulation; lengths in cm, times in s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimParams {
    /// The length of one frame.
    pub frame_dt: f32,
    /// Substeps per frame (one constraint pass each).
    pub substeps: u32,
    /// Gravity, applied while draping.
    pub gravity: Vec3,
    /// Stretch compliance per substep (compliance / dt²; 0 is inextensible).
    pub stretch_alpha: f32,
    /// Bending compliance per substep (compliance / dt²).
    pub bend_alpha: f32,
    /// How fast stitched pairs approach each other while sewing (cm/s).
    pub sew_speed: f32,
    /// Sewing stops once every stitched pair is closer than this (cm).
    pub sew_tolerance: f32,
    /// The most frames spent sewing.
    pub max_sew_frames: u32,
    /// Sewing gives up after this many frames without the largest gap shrinking by 2%.
    pub sew_stall_frames: u32,
    /// The fewest frames spent draping.
    pub min_drape_frames: u32,
    /// The most frames spent draping.
    pub max_drape_frames: u32,
    /// Draping stops once the mean particle speed falls below this (cm/s).
    pub rest_speed: f32,
    /// How far outside the body surface the cloth is kept (cm).
    pub collision_offset: f32,
    /// The share of tangential motion removed on contact with the body while draping (sewing
    /// is frictionless, so that panels slide round the body to meet).
    pub friction: f32,
    /// Velocity damping while sewing (1/s).
    pub sew_damping: f32,
    /// Stretch passes per substep.
    pub stretch_iterations: u32,
    /// Velocity damping while draping (1/s).
    pub drape_damping: f32,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            frame_dt: 1.0 / 50.0,
            substeps: 16,
            gravity: Vec3::new(0.0, -981.0, 0.0),
            stretch_alpha: 0.0,
            bend_alpha: 100.0,
            sew_speed: 400.0,
            sew_tolerance: 0.2,
            max_sew_frames: 120,
            sew_stall_frames: 10,
            min_drape_frames: 20,
            max_drape_frames: 80,
            rest_speed: 2.0,
            collision_offset: 0.3,
            friction: 0.6,
            sew_damping: 5.0,
            stretch_iterations: 1,
            drape_damping: 2.0,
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
}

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
            .map(|&[a, b]| StitchConstraint { a, b })
            .collect();
        Simulation {
            sew_gaps: Vec::new(),
            welded_to: (0..x.len() as u32).collect(),
            v: vec![Vec3::ZERO; x.len()],
            w: vec![1.0; x.len()],
            prev: x.clone(),
            x,
            stretch,
            bend,
            stitches,
        }
    }

    /// Advance one frame; `sewing` selects the sewing phase: no gravity, no friction, and
    /// stitches pulled together at most at the sew speed.
    pub fn frame(&mut self, body: Option<&SdfGrid>, p: &SimParams, sewing: bool) {
        let dt = p.frame_dt / p.substeps as f32;
        let gravity = if sewing { Vec3::ZERO } else { p.gravity };
        let damping = (1.0
            - if sewing {
                p.sew_damping
            } else {
                p.drape_damping
            } * dt)
            .max(0.0);
        let max_step = p.sew_speed * dt;
        for _ in 0..p.substeps {
            for i in 0..self.x.len() {
                self.prev[i] = self.x[i];
                if self.w[i] > 0.0 {
                    self.v[i] += gravity * dt;
                    self.x[i] += self.v[i] * dt;
                }
            }
            if sewing {
                for s in &self.stitches {
                    s.project(&mut self.x, &self.w, max_step);
                }
            }
            for _ in 0..p.stretch_iterations {
                for c in &self.stretch {
                    c.project(&mut self.x, &self.w, p.stretch_alpha);
                }
            }
            for c in &self.bend {
                c.project(&mut self.x, &self.w, p.bend_alpha);
            }
            if let Some(sdf) = body {
                self.collide(
                    sdf,
                    p.collision_offset,
                    if sewing { 0.0 } else { p.friction },
                );
            }
            for i in 0..self.x.len() {
                self.v[i] = (self.x[i] - self.prev[i]) * (damping / dt);
            }
        }
        self.follow_welds();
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

    fn collide(&mut self, sdf: &SdfGrid, offset: f32, friction: f32) {
        for i in 0..self.x.len() {
            if self.w[i] == 0.0 {
                continue;
            }
            let d = sdf.distance(self.x[i]);
            if d >= offset {
                continue;
            }
            let n = sdf.gradient(self.x[i]);
            self.x[i] += n * (offset - d);
            let step = self.x[i] - self.prev[i];
            let tangential = step - n * n.dot(step);
            self.x[i] -= tangential * friction;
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

    /// Sew, weld the stitched pairs, then drape, each phase until converged or out of frames.
    pub fn run(&mut self, body: Option<&SdfGrid>, p: &SimParams) -> SimStats {
        let mut stats = SimStats::default();
        let mut best = f32::INFINITY;
        let mut stalled = 0;
        while stats.sew_frames < p.max_sew_frames && !self.stitches.is_empty() {
            self.frame(body, p, true);
            stats.sew_frames += 1;
            let gap = self.max_stitch_gap();
            if gap < p.sew_tolerance {
                stats.sewn = true;
                break;
            }
            if gap < 0.98 * best {
                best = gap;
                stalled = 0;
            } else {
                stalled += 1;
                if stalled >= p.sew_stall_frames {
                    break;
                }
            }
        }
        stats.sewn |= self.stitches.is_empty();
        self.sew_gaps = self.stitch_gaps();
        self.weld();
        while stats.drape_frames < p.max_drape_frames {
            self.frame(body, p, false);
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
    fn sewing_closes_stitches_at_the_sew_speed() {
        let mut cloth = sheet(4, 2.0, 0.0);
        cloth.stitches = vec![[0, 4], [20, 24]];
        let mut sim = Simulation::new(&cloth);
        let p = SimParams {
            stretch_alpha: 1e3,
            max_drape_frames: 0,
            ..SimParams::default()
        };
        sim.frame(None, &p, true);
        let moved = 8.0 - sim.max_stitch_gap();
        let bound = p.sew_speed * p.frame_dt;
        assert!(
            moved > 0.0 && moved <= bound + 1e-3,
            "moved {moved} > {bound}"
        );
        let stats = sim.run(None, &p);
        assert!(stats.sewn && sim.max_stitch_gap() < p.sew_tolerance);
    }
}
