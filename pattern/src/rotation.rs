//! XYZ Euler angles (degrees, as in Maya) and 3×3 rotation matrices: R = Rz·Ry·Rx.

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
}
