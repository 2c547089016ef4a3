//! Writing a draped garment as binary glTF (.glb): one primitive per panel, in panel order, with
//! positions, normals and triangle indices; a vertex's panel is its primitive's index.
//!
//! Positions are in metres, as glTF requires. The panel names are in the mesh's `extras`
//! (`panels`) and in each primitive's `extras` (`panel`). There is no custom `_PANEL` attribute:
//! the `gltf` crate rejects a file with one unless its `extras` feature is on.

use serde_json::{Value, json};

use crate::cloth::Cloth;
use crate::mesh::TriMesh;
use crate::vec3::Vec3;

/// glTF component type of 32-bit unsigned integers.
const UNSIGNED_INT: u32 = 5125;
/// glTF component type of 32-bit floats.
const FLOAT: u32 = 5126;
/// glTF buffer view target of vertex attributes.
const ARRAY_BUFFER: u32 = 34962;
/// glTF buffer view target of indices.
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// The vertices and triangles of one panel of a cloth, re-indexed from zero.
fn panel_mesh(cloth: &Cloth, label: u16) -> TriMesh {
    let mut index = vec![u32::MAX; cloth.mesh.positions.len()];
    let mut mesh = TriMesh::default();
    for (i, &l) in cloth.labels.iter().enumerate() {
        if l == label {
            index[i] = mesh.positions.len() as u32;
            mesh.positions.push(cloth.mesh.positions[i] * 0.01);
        }
    }
    for t in &cloth.mesh.triangles {
        if cloth.labels[t[0] as usize] == label {
            mesh.triangles.push(t.map(|v| index[v as usize]));
        }
    }
    mesh
}

/// Collects buffer views and accessors into one binary buffer.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    /// Append `bytes` as a new buffer view and an accessor over it; returns the accessor index.
    fn add(&mut self, bytes: &[u8], target: u32, accessor: Value) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.views.push(json!({
            "buffer": 0,
            "byteOffset": self.bin.len(),
            "byteLength": bytes.len(),
            "target": target,
        }));
        self.bin.extend_from_slice(bytes);
        let mut accessor = accessor;
        accessor["bufferView"] = json!(self.views.len() - 1);
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    fn vec3s(&mut self, v: &[Vec3], bounds: bool) -> usize {
        let bytes: Vec<u8> = v
            .iter()
            .flat_map(|p| p.to_array())
            .flat_map(f32::to_le_bytes)
            .collect();
        let mut acc = json!({"componentType": FLOAT, "count": v.len(), "type": "VEC3"});
        if bounds {
            let (lo, hi) = TriMesh {
                positions: v.to_vec(),
                triangles: vec![],
            }
            .bounds();
            acc["min"] = json!(lo.to_array());
            acc["max"] = json!(hi.to_array());
        }
        self.add(&bytes, ARRAY_BUFFER, acc)
    }
}

/// The .glb bytes of `cloth`, one primitive per panel that has triangles.
pub fn write_glb(cloth: &Cloth) -> Vec<u8> {
    let mut b = Builder::default();
    let mut primitives = Vec::new();
    for (label, name) in cloth.panel_names.iter().enumerate() {
        let mesh = panel_mesh(cloth, label as u16);
        if mesh.triangles.is_empty() {
            continue;
        }
        let position = b.vec3s(&mesh.positions, true);
        let normal = b.vec3s(&mesh.vertex_normals(), false);
        let indices: Vec<u8> = mesh
            .triangles
            .iter()
            .flatten()
            .flat_map(|i| i.to_le_bytes())
            .collect();
        let index = b.add(
            &indices,
            ELEMENT_ARRAY_BUFFER,
            json!({"componentType": UNSIGNED_INT, "count": mesh.triangles.len() * 3, "type": "SCALAR"}),
        );
        primitives.push(json!({
            "attributes": {"POSITION": position, "NORMAL": normal},
            "indices": index,
            "mode": 4,
            "extras": {"panel": name},
        }));
    }
    while !b.bin.len().is_multiple_of(4) {
        b.bin.push(0);
    }
    let doc = json!({
        "asset": {"version": "2.0", "generator": "PersonalTailor drape"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "garment", "mesh": 0}],
        "meshes": [{"name": "garment", "primitives": primitives, "extras": {"panels": cloth.panel_names}}],
        "buffers": [{"byteLength": b.bin.len()}],
        "bufferViews": b.views,
        "accessors": b.accessors,
    });
    let mut text = serde_json::to_vec(&doc).expect("JSON serializes");
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let total = 12 + 8 + text.len() + 8 + b.bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(text.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&text);
    out.extend_from_slice(&(b.bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&b.bin);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::sheet;

    fn two_panel_cloth() -> Cloth {
        let mut cloth = sheet(3, 2.0, 0.0);
        let n = cloth.mesh.positions.len() as u32;
        let other = sheet(2, 2.0, 10.0);
        cloth.mesh.positions.extend(other.mesh.positions);
        cloth
            .mesh
            .triangles
            .extend(other.mesh.triangles.iter().map(|t| t.map(|i| i + n)));
        cloth.labels.extend(std::iter::repeat_n(1, 9));
        cloth.panel_names = vec!["front".into(), "back".into()];
        cloth
    }

    #[test]
    fn glb_reads_back_with_the_gltf_crate() {
        let cloth = two_panel_cloth();
        let bytes = write_glb(&cloth);
        assert_eq!(bytes.len() % 4, 0);
        assert_eq!(
            u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize,
            bytes.len()
        );
        let (doc, buffers, _) = gltf::import_slice(&bytes).unwrap();
        let mesh = doc.meshes().next().unwrap();
        let prims: Vec<_> = mesh.primitives().collect();
        assert_eq!(prims.len(), 2);
        assert_eq!(
            mesh.extras().as_ref().unwrap().get(),
            r#"{"panels":["front","back"]}"#
        );
        let mut total_vertices = 0;
        for prim in &prims {
            let reader = prim.reader(|b| Some(&buffers[b.index()]));
            let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            let normals: Vec<[f32; 3]> = reader.read_normals().unwrap().collect();
            let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            assert_eq!(positions.len(), normals.len());
            assert!(indices.iter().all(|&i| (i as usize) < positions.len()));
            assert!(
                normals.iter().all(|n| (n[1].abs() - 1.0).abs() < 1e-5),
                "flat sheets face y"
            );
            total_vertices += positions.len();
        }
        assert_eq!(total_vertices, 16 + 9);
        let first: Vec<[f32; 3]> = prims[0]
            .reader(|b| Some(&buffers[b.index()]))
            .read_positions()
            .unwrap()
            .collect();
        assert!(
            (first[0][0] - (-0.03)).abs() < 1e-6,
            "positions are in metres"
        );
    }
}
