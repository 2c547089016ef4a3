//! An indexed triangle mesh.

use crate::vec3::Vec3;

/// An indexed triangle mesh: positions and counter-clockwise triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions (cm).
    pub positions: Vec<Vec3>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// The three corners of triangle `t`.
    pub fn corners(&self, t: usize) -> [Vec3; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        ]
    }

    /// The smallest and largest corner of the axis-aligned bounding box.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let inf = Vec3::new(f32::INFINITY, f32::INFINITY, f32::INFINITY);
        self.positions
            .iter()
            .fold((inf, -inf), |(lo, hi), &p| (lo.min(p), hi.max(p)))
    }

    /// The area of triangle `t`.
    pub fn triangle_area(&self, t: usize) -> f32 {
        let [a, b, c] = self.corners(t);
        0.5 * (b - a).cross(c - a).length()
    }

    /// Area-weighted vertex normals (unit length).
    pub fn vertex_normals(&self) -> Vec<Vec3> {
        let mut n = vec![Vec3::ZERO; self.positions.len()];
        for (t, tri) in self.triangles.iter().enumerate() {
            let [a, b, c] = self.corners(t);
            let face = (b - a).cross(c - a);
            for &v in tri {
                n[v as usize] += face;
            }
        }
        n.into_iter().map(Vec3::normalized).collect()
    }

    /// Translate every vertex by `offset`.
    pub fn translate(&mut self, offset: Vec3) {
        for p in &mut self.positions {
            *p += offset;
        }
    }

    /// Scale every vertex about the origin by `s`.
    pub fn scale(&mut self, s: f32) {
        for p in &mut self.positions {
            *p = *p * s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> TriMesh {
        TriMesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(2.0, 0.0, 0.0),
                Vec3::new(2.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        }
    }

    #[test]
    fn area_bounds_and_normals() {
        let m = quad();
        assert_eq!(m.triangle_area(0) + m.triangle_area(1), 2.0);
        assert_eq!(m.bounds(), (Vec3::ZERO, Vec3::new(2.0, 1.0, 0.0)));
        assert!(
            m.vertex_normals()
                .iter()
                .all(|n| *n == Vec3::new(0.0, 0.0, 1.0))
        );
    }

    #[test]
    fn translate_and_scale_move_every_vertex() {
        let mut m = quad();
        m.scale(10.0);
        m.translate(Vec3::new(0.0, -5.0, 0.0));
        assert_eq!(m.positions[2], Vec3::new(20.0, 5.0, 0.0));
    }
}
