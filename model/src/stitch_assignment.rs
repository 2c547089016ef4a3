//! Turning stitch probabilities into 1-to-1 stitches on the CPU: greedily take the most
//! probable pair of free edges above a threshold until none is left.

/// One stitch between two edges, as flat edge indices (`slot * max_edges + edge`), `first <
/// second`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stitch {
    /// The lower flat edge index.
    pub first: usize,
    /// The higher flat edge index.
    pub second: usize,
    /// The pair's stitch probability.
    pub probability: f32,
}

/// 1-to-1 stitches from the `[M, M]` probabilities (row-major) among the edges where `valid`
/// is true: pairs are taken by decreasing probability while both edges are free and the
/// probability is at least `threshold`.
pub fn assign_stitches(probabilities: &[f32], valid: &[bool], threshold: f32) -> Vec<Stitch> {
    let nodes = valid.len();
    assert_eq!(
        probabilities.len(),
        nodes * nodes,
        "probabilities must be [M, M]"
    );
    let mut candidates: Vec<Stitch> = (0..nodes)
        .filter(|&i| valid[i])
        .flat_map(|i| (i + 1..nodes).filter(|&j| valid[j]).map(move |j| (i, j)))
        .map(|(i, j)| Stitch {
            first: i,
            second: j,
            probability: 0.5 * (probabilities[i * nodes + j] + probabilities[j * nodes + i]),
        })
        .filter(|s| s.probability >= threshold)
        .collect();
    candidates.sort_by(|a, b| b.probability.total_cmp(&a.probability));
    let mut taken = vec![false; nodes];
    let mut stitches = Vec::new();
    for candidate in candidates {
        if !taken[candidate.first] && !taken[candidate.second] {
            taken[candidate.first] = true;
            taken[candidate.second] = true;
            stitches.push(candidate);
        }
    }
    stitches
}

#[cfg(test)]
mod tests {
    use super::*;

    fn symmetric(nodes: usize, pairs: &[(usize, usize, f32)]) -> Vec<f32> {
        let mut p = vec![0.0; nodes * nodes];
        for &(i, j, v) in pairs {
            p[i * nodes + j] = v;
            p[j * nodes + i] = v;
        }
        p
    }

    #[test]
    fn each_edge_is_stitched_at_most_once() {
        let p = symmetric(4, &[(0, 1, 0.9), (0, 2, 0.8), (2, 3, 0.7), (1, 3, 0.95)]);
        let stitches = assign_stitches(&p, &[true; 4], 0.5);
        let pairs: Vec<_> = stitches.iter().map(|s| (s.first, s.second)).collect();
        assert_eq!(pairs, vec![(1, 3), (0, 2)]);
    }

    #[test]
    fn improbable_and_padding_pairs_are_skipped() {
        let p = symmetric(3, &[(0, 1, 0.4), (1, 2, 0.9)]);
        assert!(assign_stitches(&p, &[true, true, false], 0.5).is_empty());
    }
}
