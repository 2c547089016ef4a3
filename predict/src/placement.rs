//! Predicted rotations (unit quaternions) as the pattern format's XYZ Euler angles.

use model::dataset::quaternion_to_matrix;
use pattern::rotation::matrix_to_euler_xyz;

/// The XYZ Euler angles in degrees (R = Rz·Ry·Rx, the pattern format's convention) of the
/// quaternion `[x, y, z, w]`.
pub fn quaternion_to_euler_xyz(q: [f32; 4]) -> [f64; 3] {
    matrix_to_euler_xyz(&quaternion_to_matrix(q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::rotation::euler_xyz_to_matrix;

    #[test]
    fn a_half_turn_about_y_is_180_degrees_of_y() {
        let m = quaternion_to_matrix([0.0, 1.0, 0.0, 0.0]);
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
        let angles = quaternion_to_euler_xyz(q);
        for (a, b) in angles.iter().zip([10.0, -25.0, 40.0]) {
            assert!((a - b).abs() < 1e-3, "{angles:?}");
        }
        assert_eq!(quaternion_to_euler_xyz([0.0; 4]), [0.0, 0.0, 0.0]);
    }
}
