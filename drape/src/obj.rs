//! Reading Wavefront OBJ triangle meshes.

use crate::mesh::TriMesh;
use crate::vec3::Vec3;

/// Why an OBJ text could not be read.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ObjError {
    /// A line could not be parsed.
    #[error("OBJ line {line}: {message}")]
    Syntax {
        /// The 1-based line number.
        line: usize,
        /// What was wrong.
        message: String,
    },
}

/// Parse the `v` and `f` lines of an OBJ text; polygons are fanned into triangles.
pub fn parse_obj(text: &str) -> Result<TriMesh, ObjError> {
    let mut mesh = TriMesh::default();
    let mut faces: Vec<(usize, Vec<i64>)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let err = |message: &str| ObjError::Syntax {
            line: n + 1,
            message: message.to_string(),
        };
        let mut parts = line.split_whitespace();
        match parts.next() {
            Some("v") => {
                let c: Vec<f32> = parts
                    .take(3)
                    .map(|s| s.parse::<f32>().map_err(|_| err("bad coordinate")))
                    .collect::<Result<_, _>>()?;
                if c.len() != 3 {
                    return Err(err("vertex needs 3 coordinates"));
                }
                mesh.positions.push(Vec3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let idx: Vec<i64> = parts
                    .map(|s| {
                        s.split('/')
                            .next()
                            .and_then(|i| i.parse::<i64>().ok())
                            .ok_or_else(|| err("bad face index"))
                    })
                    .collect::<Result<_, _>>()?;
                if idx.len() < 3 {
                    return Err(err("face needs 3 vertices"));
                }
                faces.push((n + 1, idx));
            }
            _ => {}
        }
    }
    let count = mesh.positions.len() as i64;
    for (line, idx) in faces {
        let resolved: Vec<u32> = idx
            .iter()
            .map(|&i| {
                let r = if i < 0 { count + i } else { i - 1 };
                if (0..count).contains(&r) {
                    Ok(r as u32)
                } else {
                    Err(ObjError::Syntax {
                        line,
                        message: format!("face index {i} out of range"),
                    })
                }
            })
            .collect::<Result<_, _>>()?;
        for k in 1..resolved.len() - 1 {
            mesh.triangles
                .push([resolved[0], resolved[k], resolved[k + 1]]);
        }
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_vertices_and_fans_polygons() {
        let m = parse_obj("# c\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1 2/2 3/3 -1\n").unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn rejects_out_of_range_index() {
        let e = parse_obj("v 0 0 0\nf 1 2 3\n").unwrap_err();
        assert!(matches!(e, ObjError::Syntax { line: 2, .. }));
    }
}
