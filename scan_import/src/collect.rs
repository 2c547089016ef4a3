//! Gathering every triangle primitive the scene draws into one mesh, in the file's units, with
//! the size limits enforced before anything is read.

use std::borrow::Cow;

use gltf::mesh::{Mode, Semantic};

use crate::accessor::{Role, check};
use crate::buffers;
use crate::error::{ImportError, Measure};
use crate::limits::{MAX_TRIANGLES, MAX_VERTICES};
use crate::scene::{self, Instance, mirrors, transform};
use crate::topology::{max_triangles, triangles};

/// Positions in the file's units, placed by their nodes, and triangles over them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Soup {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

/// A primitive to read, placed by an instance.
struct Part<'a> {
    instance: Instance,
    primitive: gltf::Primitive<'a>,
}

fn limit(measure: Measure, found: u64, limit: u64) -> Result<(), ImportError> {
    if found > limit {
        return Err(ImportError::TooLarge {
            measure,
            found,
            limit,
        });
    }
    Ok(())
}

fn where_(p: &gltf::Primitive, mesh: usize) -> String {
    format!("mesh {mesh} primitive {}", p.index())
}

/// Checks the primitives the scene draws and lists those with triangles.
fn plan<'a>(
    doc: &'a gltf::Document,
    instances: &[Instance],
    needed: &mut [bool],
    notes: &mut Vec<String>,
) -> Result<Vec<Part<'a>>, ImportError> {
    let meshes: Vec<gltf::Mesh> = doc.meshes().collect();
    let (mut vertices, mut triangle_bound) = (0u64, 0u64);
    let (mut skipped, mut converted) = (0usize, 0usize);
    let mut parts = Vec::new();
    for instance in instances {
        for primitive in meshes[instance.mesh].primitives() {
            let mode = primitive.mode();
            match mode {
                Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => {
                    skipped += 1;
                    continue;
                }
                Mode::TriangleStrip | Mode::TriangleFan => converted += 1,
                Mode::Triangles => {}
            }
            let Some(positions) = primitive.get(&Semantic::Positions) else {
                return Err(ImportError::Malformed(format!(
                    "{} has no POSITION attribute",
                    where_(&primitive, instance.mesh)
                )));
            };
            let positions = check(doc, &positions, Role::Positions)?;
            needed[positions.buffer] = true;
            let elements = match primitive.indices() {
                Some(indices) => {
                    let indices = check(doc, &indices, Role::Indices)?;
                    needed[indices.buffer] = true;
                    indices.count
                }
                None => positions.count,
            };
            vertices = vertices.saturating_add(positions.count);
            triangle_bound = triangle_bound.saturating_add(max_triangles(mode, elements));
            limit(Measure::Vertices, vertices, MAX_VERTICES)?;
            limit(Measure::Triangles, triangle_bound, MAX_TRIANGLES)?;
            parts.push(Part {
                instance: *instance,
                primitive,
            });
        }
    }
    if skipped > 0 {
        notes.push(format!("skipped {skipped} points or lines primitive(s)"));
    }
    if converted > 0 {
        notes.push(format!(
            "converted {converted} triangle strip or fan primitive(s) to triangles"
        ));
    }
    if parts.is_empty() {
        let detail = if skipped > 0 {
            format!(" (only {skipped} points or lines primitive(s))")
        } else {
            String::new()
        };
        return Err(ImportError::NoTriangles(detail));
    }
    Ok(parts)
}

/// Reads one planned primitive into `soup`.
fn read(part: &Part, data: &[Cow<[u8]>], soup: &mut Soup) -> Result<(), ImportError> {
    let p = &part.primitive;
    let at = || where_(p, part.instance.mesh);
    let reader = p.reader(|b| data.get(b.index()).map(|d| &d[..]));
    let Some(positions) = reader.read_positions() else {
        return Err(ImportError::Malformed(format!(
            "{}: its positions cannot be read",
            at()
        )));
    };
    let base = soup.positions.len() as u32;
    let m = &part.instance.matrix;
    soup.positions.extend(positions.map(|v| transform(m, v)));
    let added = &soup.positions[base as usize..];
    if added.iter().flatten().any(|c| !c.is_finite()) {
        return Err(ImportError::Malformed(format!(
            "{} has a vertex position that is not a finite number",
            at()
        )));
    }
    let count = added.len() as u32;
    let indices: Vec<u32> = match reader.read_indices() {
        Some(indices) => indices.into_u32().collect(),
        None => (0..count).collect(),
    };
    if let Some(&bad) = indices.iter().find(|&&i| i >= count) {
        return Err(ImportError::Malformed(format!(
            "{}: index {bad} is out of range for its {count} vertices",
            at()
        )));
    }
    let flip = mirrors(m);
    let found = triangles(p.mode(), &indices).unwrap_or_default();
    soup.triangles.extend(found.into_iter().map(|t| {
        let t = t.map(|i| i + base);
        if flip { [t[0], t[2], t[1]] } else { t }
    }));
    Ok(())
}

/// Every triangle the scene of `doc` draws; `bin` is the GLB binary chunk.
pub fn collect(
    doc: &gltf::Document,
    bin: Option<&[u8]>,
    notes: &mut Vec<String>,
) -> Result<Soup, ImportError> {
    let instances = scene::instances(doc, notes)?;
    let mut needed = vec![false; doc.buffers().len()];
    let parts = plan(doc, &instances, &mut needed, notes)?;
    let data = buffers::load(doc, bin, |i| needed[i])?;
    let mut soup = Soup::default();
    for part in &parts {
        read(part, &data, &mut soup)?;
    }
    Ok(soup)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One triangle drawn by two nodes, the second mirrored in x.
    fn two_instances() -> (gltf::Document, Vec<u8>) {
        let json = r#"{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
            "nodes": [{"mesh": 0}, {"mesh": 0, "scale": [-1, 1, 1]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}, {"attributes": {"POSITION": 0}, "mode": 1}]}],
            "buffers": [{"byteLength": 36}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]}"#;
        let bin = [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
            .iter()
            .flatten()
            .flat_map(|c| c.to_le_bytes())
            .collect();
        (crate::document::parse(json.as_bytes()).unwrap(), bin)
    }

    #[test]
    fn every_instance_is_read_and_mirrored_ones_keep_their_winding() {
        let (doc, bin) = two_instances();
        let mut notes = vec![];
        let soup = collect(&doc, Some(&bin), &mut notes).unwrap();
        assert_eq!(soup.positions[4], [-1.0, 0.0, 0.0]);
        assert_eq!(soup.triangles, [[0, 1, 2], [3, 5, 4]]);
        assert_eq!(notes, ["skipped 2 points or lines primitive(s)"]);
    }

    #[test]
    fn a_buffer_without_data_is_an_error() {
        let (doc, _) = two_instances();
        let e = collect(&doc, None, &mut vec![]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "malformed glTF: buffer 0 has no URI and the file has no GLB binary chunk"
        );
    }
}
