//! Rotations, in one place: XYZ Euler angles (degrees, as in Maya; the pattern format's), 3×3
//! rotation matrices and unit quaternions (the network's), all with R = Rz·Ry·Rx.

/// A row-major 3×3 rotation matrix.
pub type Matrix3 = [[f64; 3]; 3];

/// The rotation matrix R = Rz·Ry·Rx of XYZ Euler angles in degrees.
pub fn euler_xyz_to_matrix(degrees: [f64; 3]) -> Matrix3 {
    let [x, y, z] = degrees.map(f64::to_radians);
    let (sx, cx) = x.sin_cos();
    let (sy, cy) = y.sin_cos();
    let (sz, cz) = z.sin_cos();
    [
        [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
        [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
        [-sy, cy * sx, cy * cx],
    ]
}

/// XYZ Euler angles in degrees of a rotation matrix (inverse of [`euler_xyz_to_matrix`]).
pub fn matrix_to_euler_xyz(m: &Matrix3) -> [f64; 3] {
    let sy = -m[2][0].clamp(-1.0, 1.0);
    let y = sy.asin();
    let (x, z) = if m[2][0].abs() < 1.0 - 1e-12 {
        (m[2][1].atan2(m[2][2]), m[1][0].atan2(m[0][0]))
    } else {
        ((-m[1][2]).atan2(m[1][1]), 0.0)
    };
    [x, y, z].map(f64::to_degrees)
}

/// The product a·b.
pub fn multiply(a: &Matrix3, b: &Matrix3) -> Matrix3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// The matrix applied to a vector.
pub fn apply(m: &Matrix3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// A rotation as a unit quaternion, as the network reads and writes it (`[x, y, z, w]`, f32).
///
/// Quaternions from Euler angles have `w ≥ 0`; `q` and `−q` are the same rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quaternion {
    /// The x component of the vector part.
    pub x: f32,
    /// The y component of the vector part.
    pub y: f32,
    /// The z component of the vector part.
    pub z: f32,
    /// The scalar part.
    pub w: f32,
}

impl Quaternion {
    /// No rotation.
    pub const IDENTITY: Quaternion = Quaternion::from_xyzw([0.0, 0.0, 0.0, 1.0]);

    /// The quaternion of the components `[x, y, z, w]` (not normalized).
    pub const fn from_xyzw([x, y, z, w]: [f32; 4]) -> Quaternion {
        Quaternion { x, y, z, w }
    }

    /// The components `[x, y, z, w]`.
    pub const fn to_xyzw(self) -> [f32; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// The unit quaternion (`w ≥ 0`) of XYZ Euler angles in degrees, R = Rz·Ry·Rx.
    pub fn from_euler_xyz(degrees: [f64; 3]) -> Quaternion {
        let half = degrees.map(|d| d.to_radians() / 2.0);
        let (sx, cx) = half[0].sin_cos();
        let (sy, cy) = half[1].sin_cos();
        let (sz, cz) = half[2].sin_cos();
        // qz · qy · qx (Hamilton products).
        let mut q = [
            cz * cy * sx - sz * sy * cx,
            cz * sy * cx + sz * cy * sx,
            sz * cy * cx - cz * sy * sx,
            cz * cy * cx + sz * sy * sx,
        ];
        if q[3] < 0.0 {
            q = q.map(|v| -v);
        }
        Quaternion::from_xyzw(q.map(|v| v as f32))
    }

    /// The rotation matrix, normalizing first; the identity when the quaternion is zero.
    pub fn to_matrix(self) -> Matrix3 {
        let q = self.to_xyzw();
        let norm = q.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>().sqrt();
        if norm.is_nan() || norm <= 1e-9 {
            return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        }
        let [x, y, z, w] = q.map(|v| f64::from(v) / norm);
        [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - z * w),
                2.0 * (x * z + y * w),
            ],
            [
                2.0 * (x * y + z * w),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - x * w),
            ],
            [
                2.0 * (x * z - y * w),
                2.0 * (y * z + x * w),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ]
    }

    /// The XYZ Euler angles in degrees (the pattern format's convention) of the rotation.
    pub fn to_euler_xyz(self) -> [f64; 3] {
        matrix_to_euler_xyz(&self.to_matrix())
    }

    /// The L2 distance to the unit quaternion `truth`, this one normalized first, sign-blind
    /// (q and −q are the same rotation).
    pub fn distance_to(self, truth: Quaternion) -> f64 {
        let a = self.to_xyzw();
        let norm = a
            .iter()
            .map(|v| f64::from(*v).powi(2))
            .sum::<f64>()
            .sqrt()
            .max(1e-12);
        let a = a.map(|v| f64::from(v) / norm);
        let b = truth.to_xyzw().map(f64::from);
        let minus: f64 = (0..4).map(|i| (a[i] - b[i]).powi(2)).sum();
        let plus: f64 = (0..4).map(|i| (a[i] + b[i]).powi(2)).sum();
        minus.min(plus).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn z_rotation_by_90_turns_x_into_y() {
        let m = euler_xyz_to_matrix([0.0, 0.0, 90.0]);
        assert!(close(apply(&m, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
    }

    #[test]
    fn order_is_x_first_then_y_then_z() {
        let m = euler_xyz_to_matrix([90.0, 90.0, 0.0]);
        // Rx takes y to z, then Ry takes z to x.
        assert!(close(apply(&m, [0.0, 1.0, 0.0]), [1.0, 0.0, 0.0]));
    }

    #[test]
    fn euler_round_trips_through_the_matrix() {
        let angles = [20.0, -35.0, 150.0];
        let back = matrix_to_euler_xyz(&euler_xyz_to_matrix(angles));
        assert!(close(back, angles));
    }

    #[test]
    fn multiply_composes_rotations() {
        let a = euler_xyz_to_matrix([0.0, 0.0, 30.0]);
        let b = euler_xyz_to_matrix([0.0, 0.0, 60.0]);
        let ab = multiply(&a, &b);
        assert!(close(apply(&ab, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
    }

    #[test]
    fn quaternions_follow_rz_ry_rx() {
        // Rz(180)·Rx(180) is a half turn about y.
        let q = Quaternion::from_euler_xyz([180.0, 0.0, 180.0]).to_xyzw();
        let expected = [0.0, 1.0, 0.0, 0.0];
        for (a, b) in q.iter().zip(expected) {
            assert!((a.abs() - b).abs() < 1e-6, "{q:?}");
        }
        // Compare a general rotation with the matrix.
        let angles = [30.0, -50.0, 70.0];
        let from_q = Quaternion::from_euler_xyz(angles).to_matrix();
        let m = euler_xyz_to_matrix(angles);
        for i in 0..3 {
            for j in 0..3 {
                assert!((m[i][j] - from_q[i][j]).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn a_half_turn_about_y_is_180_degrees_of_y() {
        let m = Quaternion::from_xyzw([0.0, 1.0, 0.0, 0.0]).to_matrix();
        let expected = euler_xyz_to_matrix([0.0, 180.0, 0.0]);
        for i in 0..3 {
            for j in 0..3 {
                assert!((m[i][j] - expected[i][j]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn euler_angles_give_back_the_same_rotation() {
        let half = |deg: f64| (deg.to_radians() / 2.0).sin_cos();
        // Rz(40)·Ry(-25)·Rx(10) as a quaternion product qz·qy·qx.
        let (sx, cx) = half(10.0);
        let (sy, cy) = half(-25.0);
        let (sz, cz) = half(40.0);
        let q = [
            cz * cy * sx - sz * sy * cx,
            cz * sy * cx + sz * cy * sx,
            sz * cy * cx - cz * sy * sx,
            cz * cy * cx + sz * sy * sx,
        ]
        .map(|v| v as f32);
        let angles = Quaternion::from_xyzw(q).to_euler_xyz();
        for (a, b) in angles.iter().zip([10.0, -25.0, 40.0]) {
            assert!((a - b).abs() < 1e-3, "{angles:?}");
        }
        assert_eq!(
            Quaternion::from_xyzw([0.0; 4]).to_euler_xyz(),
            [0.0, 0.0, 0.0]
        );
    }

    #[test]
    fn quaternion_distance_ignores_the_sign() {
        let q = Quaternion::from_xyzw([0.0, 0.6, 0.0, 0.8]);
        assert!(q.distance_to(Quaternion::from_xyzw([0.0, -0.6, 0.0, -0.8])) < 1e-6);
        let doubled = Quaternion::from_xyzw([0.0, 0.0, 0.0, 2.0]);
        assert!(
            (doubled.distance_to(Quaternion::from_xyzw([0.0, 0.0, 1.0, 0.0])) - 2f64.sqrt()).abs()
                < 1e-6
        );
    }
}
