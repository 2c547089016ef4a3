//! Triangles from a primitive's index list, for each of glTF's triangle topologies.

use gltf::mesh::Mode;

/// The triangles that `indices` describe in `mode`, without degenerate ones (a vertex repeated),
/// or `None` for points and lines.
pub fn triangles(mode: Mode, indices: &[u32]) -> Option<Vec<[u32; 3]>> {
    let windows = || 0..indices.len().saturating_sub(2);
    let all: Vec<[u32; 3]> = match mode {
        Mode::Triangles => indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect(),
        Mode::TriangleStrip => windows()
            .map(|i| {
                let (a, b, c) = (indices[i], indices[i + 1], indices[i + 2]);
                if i % 2 == 0 { [a, b, c] } else { [b, a, c] }
            })
            .collect(),
        Mode::TriangleFan => windows()
            .map(|i| [indices[i + 1], indices[i + 2], indices[0]])
            .collect(),
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => return None,
    };
    Some(
        all.into_iter()
            .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            .collect(),
    )
}

/// An upper bound on the triangles `count` indices give in `mode`.
pub fn max_triangles(mode: Mode, count: u64) -> u64 {
    match mode {
        Mode::Triangles => count / 3,
        _ => count.saturating_sub(2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_alternate_winding_and_fans_pivot_on_the_first_vertex() {
        assert_eq!(
            triangles(Mode::TriangleStrip, &[0, 1, 2, 3, 4]).unwrap(),
            [[0, 1, 2], [2, 1, 3], [2, 3, 4]]
        );
        assert_eq!(
            triangles(Mode::TriangleFan, &[0, 1, 2, 3]).unwrap(),
            [[1, 2, 0], [2, 3, 0]]
        );
        assert_eq!(max_triangles(Mode::TriangleFan, 4), 2);
    }

    #[test]
    fn degenerate_triangles_and_a_ragged_tail_are_dropped() {
        assert_eq!(
            triangles(Mode::Triangles, &[0, 1, 2, 3, 3, 4, 5, 6]).unwrap(),
            [[0, 1, 2]]
        );
        assert!(triangles(Mode::TriangleStrip, &[0, 1]).unwrap().is_empty());
        assert_eq!(triangles(Mode::Lines, &[0, 1]), None);
    }
}
