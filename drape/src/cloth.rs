//! A cloth: a triangle mesh with a panel label per vertex and stitched vertex pairs.

use std::collections::HashMap;

use crate::mesh::TriMesh;

/// A garment's cloth before or after draping.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Cloth {
    /// The mesh (cm); panels are separate pieces of it.
    pub mesh: TriMesh,
    /// The panel of each vertex, as an index into `panel_names`.
    pub labels: Vec<u16>,
    /// The panels' names, in pattern order.
    pub panel_names: Vec<String>,
    /// Vertex pairs sewn together.
    pub stitches: Vec<[u32; 2]>,
}

impl Cloth {
    /// Each undirected mesh edge once, in a deterministic order.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        let mut seen = std::collections::HashSet::new();
        let mut out = Vec::new();
        for t in &self.mesh.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if seen.insert((a.min(b), a.max(b))) {
                    out.push([a.min(b), a.max(b)]);
                }
            }
        }
        out
    }

    /// For each edge shared by two triangles, the two vertices opposite it.
    pub fn bending_pairs(&self) -> Vec<[u32; 2]> {
        let mut opposite: HashMap<(u32, u32), u32> = HashMap::new();
        let mut out = Vec::new();
        for t in &self.mesh.triangles {
            for k in 0..3 {
                let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
                let key = (a.min(b), a.max(b));
                match opposite.remove(&key) {
                    Some(o) => out.push([o, c]),
                    None => {
                        opposite.insert(key, c);
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vec3::Vec3;

    #[test]
    fn edges_and_bending_pairs_of_a_quad() {
        let cloth = Cloth {
            mesh: TriMesh {
                positions: vec![Vec3::ZERO; 4],
                triangles: vec![[0, 1, 2], [0, 2, 3]],
            },
            labels: vec![0; 4],
            panel_names: vec!["p".into()],
            stitches: vec![],
        };
        assert_eq!(cloth.edges(), vec![[0, 1], [1, 2], [0, 2], [2, 3], [0, 3]]);
        assert_eq!(cloth.bending_pairs(), vec![[1, 3]]);
    }
}
