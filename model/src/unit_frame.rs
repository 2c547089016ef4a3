//! Centring and scaling of a scan's point cloud into the network's unit frame, keeping the
//! transform so that predictions map back to centimetres in the scan's own frame.
//!
//! The scale is the same for every scan, so the network sees each garment's real size: scaled by
//! its own extent, a dress with sleeves and one without came out the same size, and the network
//! had to guess the size back from the proportions, which failed on the garment types it had not
//! seen.

/// The similarity transform from scan coordinates (cm) to the unit frame: `(p - centre) / scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normalization {
    /// The cloud's centroid in scan coordinates (cm).
    pub centre: [f32; 3],
    /// Centimetres per unit of the unit frame.
    pub scale: f32,
}

/// Centimetres per unit of the network's frame: about the mean distance of a garment's
/// farthest point from its centroid in the training data (39 cm for trousers, 72 cm for a
/// dress with sleeves).
pub const FRAME_SCALE_CM: f32 = 60.0;

impl Normalization {
    /// The transform that centres a flat `[x, y, z, x, y, z, ...]` cloud on its centroid and
    /// scales it by [`FRAME_SCALE_CM`].
    pub fn fit(points: &[f32]) -> Self {
        let count = (points.len() / 3).max(1) as f64;
        let mut sum = [0.0f64; 3];
        for point in points.chunks_exact(3) {
            for axis in 0..3 {
                sum[axis] += point[axis] as f64;
            }
        }
        Self {
            centre: sum.map(|s| (s / count) as f32),
            scale: FRAME_SCALE_CM,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_cloud_is_centred_and_keeps_its_size() {
        let points = [
            10.0, 0.0, 0.0, 30.0, 0.0, 0.0, 20.0, 5.0, -5.0, 20.0, -5.0, 5.0,
        ];
        let normalization = Normalization::fit(&points);
        let unit = normalization.to_unit(&points);
        for axis in 0..3 {
            let mean: f32 = unit.iter().skip(axis).step_by(3).sum::<f32>() / 4.0;
            assert!(mean.abs() < 1e-6);
        }
        let doubled: Vec<f32> = points.iter().map(|v| 2.0 * v).collect();
        let doubled_unit = Normalization::fit(&doubled).to_unit(&doubled);
        let span = |cloud: &[f32]| cloud[3] - cloud[0];
        assert!((span(&doubled_unit) - 2.0 * span(&unit)).abs() < 1e-6);
        assert!((span(&unit) - 20.0 / FRAME_SCALE_CM).abs() < 1e-6);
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
    fn a_single_point_maps_to_the_origin() {
        let normalization = Normalization::fit(&[1.0, 1.0, 1.0]);
        assert_eq!(normalization.point_to_unit([1.0, 1.0, 1.0]), [0.0; 3]);
    }
}
