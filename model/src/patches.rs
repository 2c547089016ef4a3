//! Patch selection on the CPU: farthest point sampling picks the patch centres and a k-nearest
//! neighbour search fills each patch. Indices are computed on plain vectors before any upload,
//! so no device read-back is needed (WebGPU forbids synchronous ones).

/// The point indices of one cloud's patches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PatchIndices {
    /// The index of each patch's centre point, `patch_count` of them.
    pub centres: Vec<usize>,
    /// The indices of each patch's points, nearest first, `patch_size` per patch, patch-major.
    pub neighbours: Vec<usize>,
    /// Points per patch (k).
    pub patch_size: usize,
}

impl PatchIndices {
    /// The patches of a flat `[x, y, z, ...]` cloud: `patch_count` centres by farthest point
    /// sampling, each with its `patch_size` nearest points (the nearest repeated when the cloud
    /// has fewer points). The cloud must hold at least one point.
    pub fn compute(points: &[f32], patch_count: usize, patch_size: usize) -> Self {
        let centres = farthest_point_sampling(points, patch_count);
        let neighbours = nearest_neighbours(points, &centres, patch_size);
        Self {
            centres,
            neighbours,
            patch_size,
        }
    }
}

/// `count` point indices, each the farthest from those chosen before, starting with point 0.
/// Indices repeat when the cloud has fewer than `count` points.
pub fn farthest_point_sampling(points: &[f32], count: usize) -> Vec<usize> {
    let total = points.len() / 3;
    assert!(
        total > 0,
        "farthest point sampling needs at least one point"
    );
    let mut nearest_chosen = vec![f32::INFINITY; total];
    let mut chosen = Vec::with_capacity(count);
    let mut next = 0;
    for _ in 0..count {
        chosen.push(next);
        let centre = point(points, next);
        let mut farthest = (0, f32::NEG_INFINITY);
        for (index, distance) in nearest_chosen.iter_mut().enumerate() {
            *distance = distance.min(squared_distance(point(points, index), centre));
            if *distance > farthest.1 {
                farthest = (index, *distance);
            }
        }
        next = farthest.0;
    }
    chosen
}

/// For each centre, the indices of its `k` nearest points (itself first), nearest first;
/// patch-major, `centres.len() * k` entries.
pub fn nearest_neighbours(points: &[f32], centres: &[usize], k: usize) -> Vec<usize> {
    let total = points.len() / 3;
    let mut out = Vec::with_capacity(centres.len() * k);
    let mut order: Vec<(f32, usize)> = Vec::with_capacity(total);
    for &centre in centres {
        let origin = point(points, centre);
        order.clear();
        order.extend((0..total).map(|i| (squared_distance(point(points, i), origin), i)));
        let kept = k.min(total);
        if kept < total {
            order.select_nth_unstable_by(kept, |a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        }
        order.truncate(kept);
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        out.extend(order.iter().map(|&(_, index)| index));
        out.extend(std::iter::repeat_n(order[0].1, k - kept));
    }
    out
}

fn point(points: &[f32], index: usize) -> &[f32] {
    &points[3 * index..3 * index + 3]
}

fn squared_distance(a: &[f32], b: &[f32]) -> f32 {
    (0..3).map(|axis| (a[axis] - b[axis]).powi(2)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(count: usize) -> Vec<f32> {
        (0..count).flat_map(|i| [i as f32, 0.0, 0.0]).collect()
    }

    #[test]
    fn farthest_point_sampling_spreads_the_centres() {
        let centres = farthest_point_sampling(&line(11), 3);
        assert_eq!(centres, vec![0, 10, 5]);
    }

    #[test]
    fn nearest_neighbours_are_sorted_by_distance() {
        let neighbours = nearest_neighbours(&line(11), &[5, 0], 3);
        assert_eq!(&neighbours[..3], &[5, 4, 6]);
        assert_eq!(&neighbours[3..], &[0, 1, 2]);
    }

    #[test]
    fn small_clouds_repeat_their_nearest_point() {
        let patches = PatchIndices::compute(&line(2), 3, 4);
        assert_eq!(patches.centres, vec![0, 1, 0]);
        assert_eq!(patches.neighbours.len(), 12);
        assert_eq!(&patches.neighbours[..4], &[0, 1, 0, 0]);
    }
}
