//! A signed distance grid of a closed triangle mesh, built once and queried by trilinear lookup.

use crate::closest::closest_point_on_triangle;
use crate::mesh::TriMesh;
use crate::vec3::Vec3;

/// Signed distances (cm, negative inside) sampled at the nodes of a regular grid.
#[derive(Clone, Debug)]
pub struct SdfGrid {
    /// The position of node (0, 0, 0).
    pub origin: Vec3,
    /// The node spacing (cm).
    pub cell: f32,
    /// The node counts along x, y and z.
    pub dims: [usize; 3],
    /// The distances, x fastest, then y, then z.
    pub values: Vec<f32>,
}

impl SdfGrid {
    /// Build the grid of a closed mesh with node spacing `cell` and `margin` cm around its bounds.
    ///
    /// Distances are exact near the surface and propagated by fast sweeping (Bridson's
    /// `makelevelset3`); the sign comes from ray parity along z, so the mesh must be watertight.
    pub fn build(mesh: &TriMesh, cell: f32, margin: f32) -> Self {
        let (lo, hi) = mesh.bounds();
        let origin = lo - Vec3::new(margin, margin, margin);
        let size = hi - lo + Vec3::new(2.0 * margin, 2.0 * margin, 2.0 * margin);
        let dims = [
            (size.x / cell).ceil() as usize + 1,
            (size.y / cell).ceil() as usize + 1,
            (size.z / cell).ceil() as usize + 1,
        ];
        let mut grid = SdfGrid {
            origin,
            cell,
            dims,
            values: vec![f32::INFINITY; dims[0] * dims[1] * dims[2]],
        };
        let mut closest = vec![u32::MAX; grid.values.len()];
        grid.seed_near_surface(mesh, &mut closest);
        for dir in 0..8 {
            grid.sweep(mesh, &mut closest, dir);
        }
        grid.apply_sign(mesh);
        grid
    }

    fn index(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.dims[0] * (j + self.dims[1] * k)
    }

    fn node(&self, i: usize, j: usize, k: usize) -> Vec3 {
        self.origin + Vec3::new(i as f32, j as f32, k as f32) * self.cell
    }

    fn seed_near_surface(&mut self, mesh: &TriMesh, closest: &mut [u32]) {
        for t in 0..mesh.triangles.len() {
            let [a, b, c] = mesh.corners(t);
            let lo = (a.min(b).min(c) - self.origin) / self.cell;
            let hi = (a.max(b).max(c) - self.origin) / self.cell;
            let range = |l: f32, h: f32, d: usize| {
                let l = (l.floor() as isize - 1).max(0) as usize;
                let h = ((h.ceil() as isize + 1).max(0) as usize).min(d - 1);
                l..=h
            };
            for k in range(lo.z, hi.z, self.dims[2]) {
                for j in range(lo.y, hi.y, self.dims[1]) {
                    for i in range(lo.x, hi.x, self.dims[0]) {
                        let p = self.node(i, j, k);
                        let d = (p - closest_point_on_triangle(p, a, b, c)).length();
                        let n = self.index(i, j, k);
                        if d < self.values[n] {
                            self.values[n] = d;
                            closest[n] = t as u32;
                        }
                    }
                }
            }
        }
    }

    fn sweep(&mut self, mesh: &TriMesh, closest: &mut [u32], dir: usize) {
        let [nx, ny, nz] = self.dims;
        let order = |n: usize, rev: bool| -> Vec<usize> {
            if rev {
                (0..n).rev().collect()
            } else {
                (0..n).collect()
            }
        };
        let (di, dj, dk) = (dir & 1 != 0, dir & 2 != 0, dir & 4 != 0);
        let step = |rev: bool| if rev { 1isize } else { -1 };
        for &k in &order(nz, dk) {
            for &j in &order(ny, dj) {
                for &i in &order(nx, di) {
                    let n = self.index(i, j, k);
                    let p = self.node(i, j, k);
                    let neighbours = [
                        (i as isize + step(di), j as isize, k as isize),
                        (i as isize, j as isize + step(dj), k as isize),
                        (i as isize, j as isize, k as isize + step(dk)),
                    ];
                    for (a, b, c) in neighbours {
                        if a < 0 || b < 0 || c < 0 {
                            continue;
                        }
                        let (a, b, c) = (a as usize, b as usize, c as usize);
                        if a >= nx || b >= ny || c >= nz {
                            continue;
                        }
                        let t = closest[self.index(a, b, c)];
                        if t == u32::MAX || t == closest[n] {
                            continue;
                        }
                        let [ta, tb, tc] = mesh.corners(t as usize);
                        let d = (p - closest_point_on_triangle(p, ta, tb, tc)).length();
                        if d < self.values[n] {
                            self.values[n] = d;
                            closest[n] = t;
                        }
                    }
                }
            }
        }
    }

    fn apply_sign(&mut self, mesh: &TriMesh) {
        let [nx, ny, nz] = self.dims;
        let mut crossings = vec![0u32; nx * ny * nz];
        for t in 0..mesh.triangles.len() {
            let [a, b, c] = mesh.corners(t);
            let to_grid = |p: Vec3| (p - self.origin) / self.cell;
            let (ga, gb, gc) = (to_grid(a), to_grid(b), to_grid(c));
            let i0 = ga.x.min(gb.x).min(gc.x).floor().max(0.0) as usize;
            let i1 = (ga.x.max(gb.x).max(gc.x).ceil() as isize).min(nx as isize - 1);
            let j0 = ga.y.min(gb.y).min(gc.y).floor().max(0.0) as usize;
            let j1 = (ga.y.max(gb.y).max(gc.y).ceil() as isize).min(ny as isize - 1);
            for j in j0..=j1.max(-1) as usize {
                for i in i0..=i1.max(-1) as usize {
                    let (x, y) = (i as f64 + COLUMN_JITTER.0, j as f64 + COLUMN_JITTER.1);
                    if let Some(z) = column_hit(ga, gb, gc, x, y) {
                        let k = z.ceil().max(0.0) as usize;
                        if k < nz {
                            crossings[self.index(i, j, k)] += 1;
                        }
                    }
                }
            }
        }
        for j in 0..ny {
            for i in 0..nx {
                let mut count = 0;
                for k in 0..nz {
                    let n = self.index(i, j, k);
                    count += crossings[n];
                    if count % 2 == 1 {
                        self.values[n] = -self.values[n];
                    }
                }
            }
        }
    }

    /// The grid of the mesh scaled by `s` about the origin: exactly the distances of this grid
    /// scaled (the distance to a uniformly scaled surface is the scaled distance), at no cost
    /// of building.
    pub fn scaled(&self, s: f32) -> SdfGrid {
        SdfGrid {
            origin: self.origin * s,
            cell: self.cell * s,
            dims: self.dims,
            values: self.values.iter().map(|v| v * s).collect(),
        }
    }

    /// The signed distance at `p`; points outside the grid get their distance to its box added.
    pub fn distance(&self, p: Vec3) -> f32 {
        self.distance_and_gradient(p).0
    }

    /// The unit gradient of the distance at `p` (the outward surface normal near the surface).
    pub fn gradient(&self, p: Vec3) -> Vec3 {
        self.distance_and_gradient(p).1
    }

    /// The signed distance at `p` and its unit gradient, from one trilinear cell lookup (the
    /// gradient is the interpolant's own, so it is exact for the distance returned). Outside the
    /// grid the distance to its box is added and the gradient points away from the box.
    pub fn distance_and_gradient(&self, p: Vec3) -> (f32, Vec3) {
        let g = (p - self.origin) / self.cell;
        let max = |d: usize| (d - 1) as f32;
        let c = Vec3::new(
            g.x.clamp(0.0, max(self.dims[0])),
            g.y.clamp(0.0, max(self.dims[1])),
            g.z.clamp(0.0, max(self.dims[2])),
        );
        let out = g - c;
        let (d, grad) = self.trilinear(c);
        if out == Vec3::ZERO {
            return (d, grad.normalized());
        }
        (d + out.length() * self.cell, out.normalized())
    }

    /// The interpolated value at grid coordinates `g` (inside the grid) and its gradient per cm.
    fn trilinear(&self, g: Vec3) -> (f32, Vec3) {
        // `g` is clamped to the grid, so truncation is the floor.
        let i = (g.x as usize).min(self.dims[0] - 2);
        let j = (g.y as usize).min(self.dims[1] - 2);
        let k = (g.z as usize).min(self.dims[2] - 2);
        let (fx, fy, fz) = (g.x - i as f32, g.y - j as f32, g.z - k as f32);
        let sx = 1;
        let sy = self.dims[0];
        let sz = self.dims[0] * self.dims[1];
        let n = self.index(i, j, k);
        let v = &self.values;
        let (v000, v100) = (v[n], v[n + sx]);
        let (v010, v110) = (v[n + sy], v[n + sx + sy]);
        let (v001, v101) = (v[n + sz], v[n + sx + sz]);
        let (v011, v111) = (v[n + sy + sz], v[n + sx + sy + sz]);
        let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
        let x00 = lerp(v000, v100, fx);
        let x10 = lerp(v010, v110, fx);
        let x01 = lerp(v001, v101, fx);
        let x11 = lerp(v011, v111, fx);
        let y0 = lerp(x00, x10, fy);
        let y1 = lerp(x01, x11, fy);
        let dx0 = lerp(v100 - v000, v110 - v010, fy);
        let dx1 = lerp(v101 - v001, v111 - v011, fy);
        let gradient =
            Vec3::new(lerp(dx0, dx1, fz), lerp(x10 - x00, x11 - x01, fz), y1 - y0) / self.cell;
        (lerp(y0, y1, fz), gradient)
    }
}

/// How far (grid units) the parity rays are moved off the nodes, so that they miss mesh edges.
const COLUMN_JITTER: (f64, f64) = (0.013_7, 0.029_1);

/// The z (grid units) where the line along z through (x, y) crosses triangle `abc`, if it does.
fn column_hit(a: Vec3, b: Vec3, c: Vec3, x: f64, y: f64) -> Option<f32> {
    let edge = |p: Vec3, q: Vec3| {
        let (px, py, qx, qy) = (p.x as f64, p.y as f64, q.x as f64, q.y as f64);
        (qx - px) * (y - py) - (qy - py) * (x - px)
    };
    let (w0, w1, w2) = (edge(b, c), edge(c, a), edge(a, b));
    let inside = (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0) || (w0 <= 0.0 && w1 <= 0.0 && w2 <= 0.0);
    let sum = w0 + w1 + w2;
    if !inside || sum == 0.0 {
        return None;
    }
    Some(((w0 * a.z as f64 + w1 * b.z as f64 + w2 * c.z as f64) / sum) as f32)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::body::{Body, BodyPose};

    #[test]
    fn the_bodys_distances_change_by_at_most_a_cell_from_node_to_node() {
        // The solver skips lookups for cloth that cannot have come near the body since the
        // last one, on this bound (`solver::SDF_SLOPE`).
        for pose in [BodyPose::TPose, BodyPose::APose] {
            let g = &Body::shared(pose).sdf;
            let [nx, ny, nz] = g.dims;
            let mut steepest = 0.0f32;
            for k in 0..nz {
                for j in 0..ny {
                    for i in 0..nx {
                        let v = g.values[g.index(i, j, k)];
                        for (a, b, c) in [(i + 1, j, k), (i, j + 1, k), (i, j, k + 1)] {
                            if a < nx && b < ny && c < nz {
                                let step = (g.values[g.index(a, b, c)] - v).abs() / g.cell;
                                steepest = steepest.max(step);
                            }
                        }
                    }
                }
            }
            // Fast sweeping keeps a node's distance to the nearest triangle it has seen, a
            // little over the true one at places (1.05 on the T-pose body).
            assert!(steepest <= 1.1, "{pose:?}: {steepest}");
        }
    }

    /// A closed UV sphere of radius `r` around the origin.
    pub(crate) fn sphere(r: f32, rings: usize, segments: usize) -> TriMesh {
        let mut m = TriMesh::default();
        m.positions.push(Vec3::new(0.0, r, 0.0));
        for i in 1..rings {
            let phi = std::f32::consts::PI * i as f32 / rings as f32;
            for j in 0..segments {
                let th = std::f32::consts::TAU * j as f32 / segments as f32;
                m.positions.push(Vec3::new(
                    r * phi.sin() * th.cos(),
                    r * phi.cos(),
                    r * phi.sin() * th.sin(),
                ));
            }
        }
        m.positions.push(Vec3::new(0.0, -r, 0.0));
        let s = segments as u32;
        let ring = |i: u32, j: u32| 1 + i * s + j % s;
        let bottom = m.positions.len() as u32 - 1;
        for j in 0..s {
            m.triangles.push([0, ring(0, j + 1), ring(0, j)]);
            let last = rings as u32 - 2;
            m.triangles.push([bottom, ring(last, j), ring(last, j + 1)]);
            for i in 0..last {
                m.triangles
                    .push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
                m.triangles
                    .push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
            }
        }
        m
    }

    #[test]
    fn sphere_distances_are_signed_and_accurate() {
        let grid = SdfGrid::build(&sphere(10.0, 24, 48), 1.0, 4.0);
        for p in [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(3.0, -2.0, 1.0),
            Vec3::new(9.5, 0.3, 0.0),
            Vec3::new(0.0, 11.0, 0.0),
            Vec3::new(-8.0, 5.0, 5.0),
        ] {
            let exact = p.length() - 10.0;
            assert!(
                (grid.distance(p) - exact).abs() < 0.25,
                "{p:?}: {} vs {exact}",
                grid.distance(p)
            );
        }
        assert!((grid.distance(Vec3::new(30.0, 0.0, 0.0)) - 20.0).abs() < 0.5);
    }

    #[test]
    fn gradient_points_outwards() {
        let grid = SdfGrid::build(&sphere(10.0, 24, 48), 1.0, 4.0);
        let n = grid.gradient(Vec3::new(0.0, 0.0, 9.0));
        assert!(n.dot(Vec3::new(0.0, 0.0, 1.0)) > 0.98, "{n:?}");
        let far = grid.gradient(Vec3::new(0.0, -40.0, 0.0));
        assert!(far.dot(Vec3::new(0.0, -1.0, 0.0)) > 0.99, "{far:?}");
    }

    #[test]
    fn gradient_matches_finite_differences_of_the_distance() {
        let grid = SdfGrid::build(&sphere(10.0, 24, 48), 1.0, 4.0);
        for p in [Vec3::new(3.3, 7.1, 5.2), Vec3::new(-6.4, -2.2, 8.7)] {
            let (d, n) = grid.distance_and_gradient(p);
            assert_eq!(d, grid.distance(p));
            let h = 0.01;
            let fd = Vec3::new(
                grid.distance(p + Vec3::new(h, 0.0, 0.0))
                    - grid.distance(p - Vec3::new(h, 0.0, 0.0)),
                grid.distance(p + Vec3::new(0.0, h, 0.0))
                    - grid.distance(p - Vec3::new(0.0, h, 0.0)),
                grid.distance(p + Vec3::new(0.0, 0.0, h))
                    - grid.distance(p - Vec3::new(0.0, 0.0, h)),
            )
            .normalized();
            assert!(n.dot(fd) > 0.999, "{p:?}: {n:?} vs {fd:?}");
            assert!(n.dot(p.normalized()) > 0.97, "{p:?}: {n:?}");
        }
    }
}
