//! Which meshes the scene shows and where: node hierarchies walked with their transforms.

use crate::error::ImportError;
use crate::limits::MAX_NODE_DEPTH;

/// A column-major 4×4 matrix, as glTF stores them.
pub type Matrix = [[f32; 4]; 4];

const IDENTITY: Matrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// A mesh placed in the scene by a node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// The mesh's index.
    pub mesh: usize,
    /// The node's transform in the scene.
    pub matrix: Matrix,
}

/// `a · b`.
fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    let mut m = [[0.0; 4]; 4];
    for (c, column) in m.iter_mut().enumerate() {
        for (r, value) in column.iter_mut().enumerate() {
            *value = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

/// `m` applied to the point `p`.
pub fn transform(m: &Matrix, p: [f32; 3]) -> [f32; 3] {
    [0, 1, 2].map(|r| m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r])
}

/// Whether `m` mirrors space, which reverses triangles' winding.
pub fn mirrors(m: &Matrix) -> bool {
    let [a, b, c] = [m[0], m[1], m[2]];
    let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
        + c[0] * (a[1] * b[2] - a[2] * b[1]);
    det < 0.0
}

/// The root nodes to draw: the default scene's, else every scene's, else every parentless node.
fn roots(doc: &gltf::Document, notes: &mut Vec<String>) -> Vec<usize> {
    if let Some(scene) = doc.default_scene() {
        return scene.nodes().map(|n| n.index()).collect();
    }
    let scenes = doc.scenes().len();
    if scenes > 0 {
        if scenes > 1 {
            notes.push(format!(
                "the file names no default scene; read the nodes of all {scenes} scenes"
            ));
        }
        let mut roots: Vec<usize> = doc
            .scenes()
            .flat_map(|s| s.nodes())
            .map(|n| n.index())
            .collect();
        roots.sort_unstable();
        roots.dedup();
        return roots;
    }
    let mut is_child = vec![false; doc.nodes().len()];
    for child in doc.nodes().flat_map(|n| n.children()) {
        is_child[child.index()] = true;
    }
    notes.push("the file has no scene; read every node without a parent".into());
    (0..is_child.len()).filter(|&i| !is_child[i]).collect()
}

/// Every mesh the scene draws, with its transform, and notes on what was assumed.
pub fn instances(
    doc: &gltf::Document,
    notes: &mut Vec<String>,
) -> Result<Vec<Instance>, ImportError> {
    let nodes: Vec<gltf::Node> = doc.nodes().collect();
    let mut visited = vec![false; nodes.len()];
    let mut stack: Vec<(usize, Matrix, usize)> = roots(doc, notes)
        .into_iter()
        .rev()
        .map(|r| (r, IDENTITY, 1))
        .collect();
    let mut found = Vec::new();
    let mut skinned = false;
    while let Some((index, parent, depth)) = stack.pop() {
        if std::mem::replace(&mut visited[index], true) {
            return Err(ImportError::Malformed(format!(
                "node {index} is reached twice: the node hierarchy has a cycle or a shared child"
            )));
        }
        if depth > MAX_NODE_DEPTH {
            return Err(ImportError::Malformed(format!(
                "the node hierarchy is deeper than {MAX_NODE_DEPTH} levels"
            )));
        }
        let node = &nodes[index];
        let matrix = multiply(&parent, &node.transform().matrix());
        if let Some(mesh) = node.mesh() {
            skinned |= node.skin().is_some();
            found.push(Instance {
                mesh: mesh.index(),
                matrix,
            });
        }
        let children: Vec<usize> = node.children().map(|c| c.index()).collect();
        stack.extend(children.into_iter().rev().map(|c| (c, matrix, depth + 1)));
    }
    if skinned {
        notes.push("skinned meshes were read in their bind pose".into());
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(json: &str) -> gltf::Document {
        gltf::Document::from_json(serde_json::from_str(json).unwrap()).unwrap()
    }

    const MESH: &str = r#""buffers": [{"byteLength": 36}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0,0,0], "max": [1,1,1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]"#;

    #[test]
    fn child_transforms_compose_with_their_parents() {
        let d = doc(&format!(
            r#"{{"asset": {{"version": "2.0"}}, {MESH}, "scene": 0, "scenes": [{{"nodes": [0]}}],
            "nodes": [{{"translation": [10, 0, 0], "children": [1]}},
                      {{"scale": [2, 2, 2], "mesh": 0}}, {{"mesh": 0}}]}}"#
        ));
        let mut notes = vec![];
        let found = instances(&d, &mut notes).unwrap();
        assert_eq!(found.len(), 1, "node 2 is outside the default scene");
        assert_eq!(
            transform(&found[0].matrix, [1.0, 1.0, 0.0]),
            [12.0, 2.0, 0.0]
        );
        assert!(!mirrors(&found[0].matrix));
        assert!(notes.is_empty());
    }

    #[test]
    fn without_a_scene_every_parentless_node_is_drawn() {
        let d = doc(&format!(
            r#"{{"asset": {{"version": "2.0"}}, {MESH},
            "nodes": [{{"children": [1]}}, {{"mesh": 0, "scale": [-1, 1, 1]}}, {{"mesh": 0}}]}}"#
        ));
        let mut notes = vec![];
        let found = instances(&d, &mut notes).unwrap();
        assert_eq!(found.len(), 2);
        assert!(mirrors(&found[0].matrix));
        assert_eq!(
            notes,
            ["the file has no scene; read every node without a parent"]
        );
    }

    #[test]
    fn cycles_and_shared_children_are_refused() {
        for nodes in [
            r#"[{"children": [0], "mesh": 0}]"#,
            r#"[{"children": [1, 1]}, {"mesh": 0}]"#,
        ] {
            let d = doc(&format!(
                r#"{{"asset": {{"version": "2.0"}}, {MESH}, "scenes": [{{"nodes": [0]}}], "nodes": {nodes}}}"#
            ));
            let e = instances(&d, &mut vec![]).unwrap_err();
            assert!(e.to_string().contains("cycle or a shared child"), "{e}");
        }
    }

    #[test]
    fn very_deep_hierarchies_are_refused() {
        let nodes: Vec<String> = (0..200)
            .map(|i| format!(r#"{{"children": [{}]}}"#, i + 1))
            .chain(["{}".into()])
            .collect();
        let d = doc(&format!(
            r#"{{"asset": {{"version": "2.0"}}, {MESH}, "scenes": [{{"nodes": [0]}}], "nodes": [{}]}}"#,
            nodes.join(",")
        ));
        let e = instances(&d, &mut vec![]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "malformed glTF: the node hierarchy is deeper than 128 levels"
        );
    }
}
