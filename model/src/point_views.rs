//! Evenly strided views of a point cloud: how the network's fixed number of points is taken
//! from a cloud of any size, the same way in training and at inference.

/// The index in `0..n` of the `i`-th of `count` points taken evenly from `n` (cycling when
/// `n < count`), before any view offset.
pub fn strided_index(i: usize, n: usize, count: usize) -> usize {
    if n >= count { i * n / count } else { i % n }
}

/// View `view` of `cloud`: `count` of its points, evenly strided from the `view`-th, flattened
/// to `[x, y, z, ...]`; zeros when the cloud is empty. Views below `cloud.len() / count` share
/// no point.
pub fn strided_view(cloud: &[[f32; 3]], count: usize, view: usize) -> Vec<f32> {
    let n = cloud.len();
    if n == 0 {
        return vec![0.0; 3 * count];
    }
    (0..count)
        .flat_map(|i| cloud[(strided_index(i, n, count) + view) % n])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize) -> Vec<[f32; 3]> {
        (0..n).map(|i| [i as f32, 0.0, 0.0]).collect()
    }

    fn xs(flat: &[f32]) -> Vec<f32> {
        flat.chunks(3).map(|p| p[0]).collect()
    }

    #[test]
    fn views_stride_through_the_cloud_without_sharing_points() {
        let cloud = line(8);
        assert_eq!(xs(&strided_view(&cloud, 4, 0)), [0.0, 2.0, 4.0, 6.0]);
        assert_eq!(xs(&strided_view(&cloud, 4, 1)), [1.0, 3.0, 5.0, 7.0]);
    }

    #[test]
    fn a_small_cloud_repeats_its_points() {
        assert_eq!(xs(&strided_view(&line(3), 5, 0)), [0.0, 1.0, 2.0, 0.0, 1.0]);
        assert_eq!(strided_view(&[], 2, 0), [0.0; 6]);
    }
}
