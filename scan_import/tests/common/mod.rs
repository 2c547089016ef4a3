//! Real sample scans and small glTF files built in code for the reader's tests.

use serde_json::{Value, json};

/// The bundled sample scans, by file stem, sorted.
pub fn samples() -> Vec<(String, Vec<u8>)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../public/samples");
    let mut found: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "glb"))
        .map(|p| {
            let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
            (stem, std::fs::read(&p).unwrap())
        })
        .collect();
    found.sort();
    found
}

/// One sample scan's bytes.
pub fn sample(name: &str) -> Vec<u8> {
    samples().into_iter().find(|(n, _)| n == name).unwrap().1
}

fn u32_at(b: &[u8], at: usize) -> usize {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap()) as usize
}

/// The JSON and binary chunk of a GLB.
pub fn split(glb: &[u8]) -> (Value, Vec<u8>) {
    let json_len = u32_at(glb, 12);
    let json = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = u32_at(glb, bin_at);
    (json, glb[bin_at + 8..bin_at + 8 + bin_len].to_vec())
}

/// A GLB of `json` and `bin`, both padded to 4 bytes.
pub fn glb(json: &Value, bin: &[u8]) -> Vec<u8> {
    let mut text = serde_json::to_vec(json).unwrap();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let mut bin = bin.to_vec();
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + text.len() + 8 + bin.len();
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((text.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(text);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(bin);
    out
}

/// `glb` with its JSON changed by `edit`.
pub fn edited(glb_bytes: &[u8], edit: impl FnOnce(&mut Value)) -> Vec<u8> {
    let (mut json, bin) = split(glb_bytes);
    edit(&mut json);
    glb(&json, &bin)
}

/// A tube in metres (radius 0.25, 0.6 tall, axis +Y): a garment-sized closed-ish surface with
/// `rings` × `around` vertices.
pub fn tube(rings: u32, around: u32) -> (Vec<[f32; 3]>, Vec<u32>) {
    let mut positions = Vec::new();
    for r in 0..rings {
        for a in 0..around {
            let t = a as f32 / around as f32 * std::f32::consts::TAU;
            positions.push([
                0.25 * t.cos(),
                0.6 * r as f32 / (rings - 1) as f32,
                0.25 * t.sin(),
            ]);
        }
    }
    let mut indices = Vec::new();
    for r in 0..rings - 1 {
        for a in 0..around {
            let (i, j) = (r * around + a, r * around + (a + 1) % around);
            indices.extend([i, j, i + around, j, j + around, i + around]);
        }
    }
    (positions, indices)
}

/// A GLB with one primitive of `positions` and `indices` (u32) in `mode`.
pub fn mesh_glb(positions: &[[f32; 3]], indices: &[u32], mode: u32) -> Vec<u8> {
    let mut bin: Vec<u8> = positions
        .iter()
        .flatten()
        .flat_map(|c| c.to_le_bytes())
        .collect();
    let pos_len = bin.len();
    bin.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let mut min = [f32::MAX; 3];
    let mut max = [f32::MIN; 3];
    for p in positions {
        for a in 0..3 {
            min[a] = min[a].min(p[a]);
            max[a] = max[a].max(p[a]);
        }
    }
    let json = json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": mode}]}],
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": [
            {"buffer": 0, "byteLength": pos_len},
            {"buffer": 0, "byteOffset": pos_len, "byteLength": indices.len() * 4}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": positions.len(), "type": "VEC3",
             "min": min, "max": max},
            {"bufferView": 1, "componentType": 5125, "count": indices.len(), "type": "SCALAR"}
        ]
    });
    glb(&json, &bin)
}
