//! The triangle mesh read from a scan.

use crate::bounds::Bounds;
use crate::frame::Frame;

/// A scan's triangles in the model's frame: centimetres, +Y up.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScanMesh {
    /// Vertex positions in cm.
    pub positions: Vec<[f32; 3]>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// What was assumed while reading (unit, up axis, primitives skipped), one sentence each.
    pub notes: Vec<String>,
    /// The file's unit and axes, as assumed or chosen.
    pub frame: Frame,
}

impl ScanMesh {
    /// The box around the vertices, or `None` when there are none.
    pub fn bounds(&self) -> Option<Bounds> {
        Bounds::of(&self.positions)
    }

    /// The three corners of triangle `t`, or `None` when it names a vertex that does not exist.
    pub fn corners(&self, t: [u32; 3]) -> Option<[[f32; 3]; 3]> {
        let p = |i: u32| self.positions.get(i as usize).copied();
        Some([p(t[0])?, p(t[1])?, p(t[2])?])
    }
}

/// The area of the triangle with corners `c`.
pub fn triangle_area(c: [[f32; 3]; 3]) -> f64 {
    let d = |i: usize, a: usize| f64::from(c[i][a]) - f64::from(c[0][a]);
    let (u, v) = ([d(1, 0), d(1, 1), d(1, 2)], [d(2, 0), d(2, 1), d(2, 2)]);
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_refuse_missing_vertices() {
        let m = ScanMesh {
            positions: vec![[0.0; 3], [2.0, 0.0, 0.0], [0.0, 3.0, 0.0]],
            triangles: vec![[0, 1, 2]],
            ..ScanMesh::default()
        };
        let c = m.corners([0, 1, 2]).unwrap();
        assert_eq!(triangle_area(c), 3.0);
        assert_eq!(m.corners([0, 1, 3]), None);
    }
}
