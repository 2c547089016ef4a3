//! Centring and scaling of a scan's point cloud into the network's unit frame, keeping the
//! transform so that predictions map back to centimetres in the scan's own frame.

/// The similarity transform from scan coordinates (cm) to the unit frame: `(p - centre) / scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normalization {
    /// The cloud's centroid in scan coordinates (cm).
    pub centre: [f32; 3],
    /// The largest distance of a point from `centre` (cm); at least `f32::EPSILON`.
    pub scale: f32,
}

impl Normalization {
    /// The transform that centres a flat `[x, y, z, x, y, z, ...]` cloud on its centroid and
    /// scales it into the unit ball.
    pub fn fit(points: &[f32]) -> Self {
        let count = (points.len() / 3).max(1) as f64;
        let mut sum = [0.0f64; 3];
        for point in points.chunks_exact(3) {
            for axis in 0..3 {
                sum[axis] += point[axis] as f64;
            }
        }
        let centre = sum.map(|s| (s / count) as f32);
        let radius = points
            .chunks_exact(3)
            .map(|p| squared_distance(p, &centre).sqrt())
            .fold(0.0f32, f32::max);
        Self {
            centre,
            scale: radius.max(f32::EPSILON),
        }
    }

    /// The identity transform: the cloud is already in the unit frame.
    pub fn identity() -> Self {
        Self {
            centre: [0.0; 3],
            scale: 1.0,
        }
    }

    /// A flat cloud in scan coordinates mapped into the unit frame.
    pub fn to_unit(&self, points: &[f32]) -> Vec<f32> {
        points
            .chunks_exact(3)
            .flat_map(|p| self.point_to_unit([p[0], p[1], p[2]]))
            .collect()
    }

    /// One point in scan coordinates mapped into the unit frame.
    pub fn point_to_unit(&self, point: [f32; 3]) -> [f32; 3] {
        [0, 1, 2].map(|axis| (point[axis] - self.centre[axis]) / self.scale)
    }

    /// One point of the unit frame mapped back to scan coordinates (cm).
    pub fn point_to_scan(&self, point: [f32; 3]) -> [f32; 3] {
        [0, 1, 2].map(|axis| point[axis] * self.scale + self.centre[axis])
    }

    /// A length of the unit frame in centimetres.
    pub fn length_to_scan(&self, length: f32) -> f32 {
        length * self.scale
    }
}

fn squared_distance(point: &[f32], centre: &[f32; 3]) -> f32 {
    (0..3)
        .map(|axis| (point[axis] - centre[axis]).powi(2))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_cloud_is_centred_in_the_unit_ball() {
        let points = [
            10.0, 0.0, 0.0, 30.0, 0.0, 0.0, 20.0, 5.0, -5.0, 20.0, -5.0, 5.0,
        ];
        let normalization = Normalization::fit(&points);
        let unit = normalization.to_unit(&points);
        let radius = unit
            .chunks_exact(3)
            .map(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
            .fold(0.0f32, f32::max);
        assert!((radius - 1.0).abs() < 1e-6);
        for axis in 0..3 {
            let mean: f32 = unit.iter().skip(axis).step_by(3).sum::<f32>() / 4.0;
            assert!(mean.abs() < 1e-6);
        }
    }

    #[test]
    fn points_map_back_to_centimetres() {
        let normalization = Normalization {
            centre: [1.0, 2.0, 3.0],
            scale: 50.0,
        };
        let point = [12.5, -40.0, 7.0];
        let back = normalization.point_to_scan(normalization.point_to_unit(point));
        for axis in 0..3 {
            assert!((back[axis] - point[axis]).abs() < 1e-4);
        }
        assert_eq!(normalization.length_to_scan(0.1), 5.0);
    }

    #[test]
    fn a_single_point_has_a_positive_scale() {
        let normalization = Normalization::fit(&[1.0, 1.0, 1.0]);
        assert!(normalization.scale > 0.0);
        assert_eq!(normalization.point_to_unit([1.0, 1.0, 1.0]), [0.0; 3]);
    }
}
