//! Gmsh MSH 4.1 input (ASCII or binary) through the `mshio` crate.
//!
//! Domain elements are the elements of dimension $D$ (`Qua4` in 2-D, `Hex8`
//! in 3-D, `Lin2` in 1-D); boundary faces are the elements of dimension
//! $D - 1$, tagged by the name of their entity's physical group (from
//! `$PhysicalNames`, or `physical_<tag>` if unnamed, or `entity_<tag>` for an
//! entity without physical group). Elements are reordered from Gmsh's
//! counter-clockwise numbering to tensor order and flipped if their Jacobian
//! is negative.
//!
//! `mshio` 0.4 drops node tags when a file's tags are contiguous; the tags are
//! then rebuilt from `min_node_tag` in block order, as Gmsh writes them.

use super::{MeshError, UnstructuredMesh};
use mshio::mshfile::ElementType;
use std::collections::HashMap;
use std::path::Path;

/// Gmsh corner order → tensor order: quad (0,1,2,3 counter-clockwise), hex
/// (bottom 0–3, top 4–7), Gmsh manual §9.3 "Node ordering".
const QUAD_TO_TENSOR: [usize; 4] = [0, 1, 3, 2];
const HEX_TO_TENSOR: [usize; 8] = [0, 1, 3, 2, 4, 5, 7, 6];

/// Reads a Gmsh MSH 4.1 file.
pub fn read_gmsh<const D: usize>(path: impl AsRef<Path>) -> Result<UnstructuredMesh<D>, MeshError> {
    let path = path.as_ref();
    let bytes =
        std::fs::read(path).map_err(|e| MeshError::File { path: path.display().to_string(), reason: e.to_string() })?;
    read_gmsh_bytes(&bytes).map_err(|e| match e {
        MeshError::File { reason, .. } => MeshError::File { path: path.display().to_string(), reason },
        other => other,
    })
}

fn file_err(reason: impl Into<String>) -> MeshError {
    MeshError::File { path: "<bytes>".into(), reason: reason.into() }
}

/// Parses `$PhysicalNames` (always ASCII, also in binary files).
fn physical_names(bytes: &[u8]) -> Result<HashMap<(i32, i32), String>, MeshError> {
    let mut names = HashMap::new();
    let Some(start) = find(bytes, b"$PhysicalNames") else { return Ok(names) };
    let end = find(&bytes[start..], b"$EndPhysicalNames")
        .ok_or_else(|| file_err("$PhysicalNames section has no $EndPhysicalNames"))?;
    let text = String::from_utf8_lossy(&bytes[start..start + end]);
    for (lineno, line) in text.lines().skip(2).enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let mut it = line.splitn(3, char::is_whitespace);
        let bad = || file_err(format!("$PhysicalNames entry {}: cannot read `{line}`", lineno + 1));
        let dim: i32 = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
        let tag: i32 = it.next().and_then(|s| s.trim().parse().ok()).ok_or_else(bad)?;
        let name = it.next().ok_or_else(bad)?.trim().trim_matches('"').to_string();
        names.insert((dim, tag), name);
    }
    Ok(names)
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// A parser error of mshio as one line: what failed, where (line of the
/// file), and in which section; a parse that ran out of input is a truncated
/// file. (mshio's own `Display` appends a hex dump of the rest of the file,
/// or prints "Unknown error occurred" for an incomplete input.)
fn describe_parse_error(bytes: &[u8], e: &mshio::MshParserError<&[u8]>) -> String {
    let trace = e.filtered_backtrace();
    let Some((rest, kind)) = trace.first() else {
        return "not a valid MSH 4.1 file: unexpected end of file (truncated?)".into();
    };
    let offset = bytes.len().saturating_sub(rest.len());
    let line = bytes[..offset].iter().filter(|&&b| b == b'\n').count() + 1;
    let within: Vec<String> =
        trace[1..].iter().rev().map(|(_, k)| k.context().map_or_else(|| k.to_string(), String::from)).collect();
    let within = if within.is_empty() { String::new() } else { format!(" (in {})", within.join(" > ")) };
    let at_end = if rest.is_empty() { " at the end of the file (truncated?)" } else { "" };
    format!("not a valid MSH 4.1 file: {kind} at line {line}{at_end}{within}")
}

/// Parses the contents of a Gmsh MSH 4.1 file.
pub fn read_gmsh_bytes<const D: usize>(bytes: &[u8]) -> Result<UnstructuredMesh<D>, MeshError> {
    let msh = mshio::parse_msh_bytes(bytes).map_err(|e| file_err(describe_parse_error(bytes, &e)))?;
    let names = physical_names(bytes)?;
    let nodes = msh.data.nodes.as_ref().ok_or_else(|| file_err("no $Nodes section"))?;
    let elements = msh.data.elements.as_ref().ok_or_else(|| file_err("no $Elements section"))?;

    let mut vertices: Vec<[f64; D]> = Vec::with_capacity(nodes.num_nodes as usize);
    let mut index_of_tag: HashMap<u64, usize> = HashMap::with_capacity(nodes.num_nodes as usize);
    let mut next_tag = nodes.min_node_tag;
    for (b, block) in nodes.node_blocks.iter().enumerate() {
        let base = vertices.len();
        match &block.node_tags {
            Some(map) => {
                for (&tag, &i) in map {
                    if i >= block.nodes.len() {
                        return Err(file_err(format!("node block {b}: tag {tag} points past the block")));
                    }
                    index_of_tag.insert(tag, base + i);
                }
            }
            None => {
                for i in 0..block.nodes.len() {
                    index_of_tag.insert(next_tag, base + i);
                    next_tag += 1;
                }
            }
        }
        for (i, nd) in block.nodes.iter().enumerate() {
            let all = [nd.x, nd.y, nd.z];
            if let Some(d) = (D..3).find(|&d| all[d] != 0.0) {
                return Err(file_err(format!(
                    "node block {b}, node {i}: coordinate {d} is {} but the mesh is read as {D}-D",
                    all[d]
                )));
            }
            vertices.push(std::array::from_fn(|d| all[d]));
        }
    }
    let physical_of_entity: HashMap<(i32, i32), Vec<i32>> = msh
        .data
        .entities
        .as_ref()
        .map(|en| {
            let mut m = HashMap::new();
            for p in &en.points {
                m.insert((0, p.tag), p.physical_tags.clone());
            }
            for c in &en.curves {
                m.insert((1, c.tag), c.physical_tags.clone());
            }
            for s in &en.surfaces {
                m.insert((2, s.tag), s.physical_tags.clone());
            }
            for v in &en.volumes {
                m.insert((3, v.tag), v.physical_tags.clone());
            }
            m
        })
        .unwrap_or_default();
    let tag_name = |dim: i32, entity: i32| -> String {
        match physical_of_entity.get(&(dim, entity)).and_then(|p| p.first()) {
            Some(&pt) => names.get(&(dim, pt)).cloned().unwrap_or_else(|| format!("physical_{pt}")),
            None => format!("entity_{entity}"),
        }
    };
    let (cell_type, face_type, perm): (ElementType, ElementType, &[usize]) = match D {
        1 => (ElementType::Lin2, ElementType::Pnt, &[0, 1]),
        2 => (ElementType::Qua4, ElementType::Lin2, &QUAD_TO_TENSOR),
        _ => (ElementType::Hex8, ElementType::Qua4, &HEX_TO_TENSOR),
    };
    let vertex = |tag: u64, b: usize, e: usize| {
        index_of_tag
            .get(&tag)
            .copied()
            .ok_or_else(|| file_err(format!("element block {b}, element {e}: node tag {tag} is not in $Nodes")))
    };
    let mut conn = Vec::new();
    // (block, index in block, Gmsh element tag) of every cell, for messages.
    let mut origin = Vec::new();
    let mut boundary = Vec::new();
    for (b, block) in elements.element_blocks.iter().enumerate() {
        let dim = block.entity_dim as usize;
        if dim == D {
            if block.element_type != cell_type {
                return Err(file_err(format!(
                    "element block {b} (entity {}): {:?} elements are not supported in {D}-D (only {cell_type:?})",
                    block.entity_tag, block.element_type
                )));
            }
            for (e, el) in block.elements.iter().enumerate() {
                if el.nodes.len() != perm.len() {
                    return Err(file_err(format!("element block {b}, element {e}: {} nodes", el.nodes.len())));
                }
                for &p in perm {
                    conn.push(vertex(el.nodes[p], b, e)?);
                }
                origin.push((b, e, el.element_tag));
            }
        } else if dim + 1 == D {
            if block.element_type != face_type {
                return Err(file_err(format!(
                    "element block {b} (entity {}): {:?} boundary elements are not supported in {D}-D (only {face_type:?})",
                    block.entity_tag, block.element_type
                )));
            }
            let name = tag_name(block.entity_dim, block.entity_tag);
            for (e, el) in block.elements.iter().enumerate() {
                let verts = el.nodes.iter().map(|&t| vertex(t, b, e)).collect::<Result<Vec<_>, _>>()?;
                boundary.push((verts, name.clone()));
            }
        }
    }
    if conn.is_empty() {
        return Err(file_err(format!("no {cell_type:?} elements of dimension {D}")));
    }
    // Flip elements whose orientation is left-handed.
    let nc = 1 << D;
    for e in 0..conn.len() / nc {
        let el = &mut conn[e * nc..(e + 1) * nc];
        let corners: Vec<[f64; D]> = el.iter().map(|&v| vertices[v]).collect();
        if signed_volume(&corners) < 0.0 {
            let half = nc / 2;
            let (lo, hi) = el.split_at_mut(half);
            lo.swap_with_slice(hi); // reverses the last reference direction
        }
    }
    UnstructuredMesh::from_parts(vertices, conn, &boundary, &[]).map_err(|err| match err {
        MeshError::InvertedElement { element, .. } if element < origin.len() => {
            let (b, e, tag) = origin[element];
            file_err(format!(
                "element block {b}, element {e} (Gmsh tag {tag}) is tangled or degenerate (its corners are not in a \
                 valid order): {err}"
            ))
        }
        other => other,
    })
}

/// Jacobian of the multilinear map at the reference centre (sign decides the orientation).
fn signed_volume<const D: usize>(c: &[[f64; D]]) -> f64 {
    let mut a = [[0.0; D]; D];
    for (k, p) in c.iter().enumerate() {
        for j in 0..D {
            let s = if (k >> j) & 1 == 1 { 1.0 } else { -1.0 };
            for n in 0..D {
                a[j][n] += s * p[n];
            }
        }
    }
    super::geometry::determinant(&a)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_QUADS: &str = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 \"wall\"\n2 2 \"fluid\"\n$EndPhysicalNames\n$Entities\n0 1 1 0\n1 0 0 0 2 1 0 1 1 0\n1 0 0 0 2 1 0 1 2 0\n$EndEntities\n$Nodes\n2 6 1 6\n1 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 1 0 2\n5\n6\n2 0 0\n2 1 0\n$EndNodes\n$Elements\n2 8 1 8\n1 1 1 6\n1 1 2\n2 2 5\n3 5 6\n4 6 3\n5 3 4\n6 4 1\n2 1 3 2\n7 1 2 3 4\n8 2 5 6 3\n$EndElements\n";

    #[test]
    fn reads_a_small_file() {
        let m: UnstructuredMesh<2> = read_gmsh_bytes(TWO_QUADS.as_bytes()).unwrap();
        assert_eq!(m.n_elements(), 2);
        assert_eq!(m.interior_faces().len(), 1);
        assert_eq!(m.boundary_faces().len(), 6);
        assert_eq!(m.boundary_tags(), &["wall".to_string()]);
    }

    #[test]
    fn malformed_files_are_errors_not_panics() {
        // A node tag that does not exist.
        let bad = TWO_QUADS.replace("8 2 5 6 3", "8 2 5 6 99");
        let err = read_gmsh_bytes::<2>(bad.as_bytes()).unwrap_err().to_string();
        assert!(err.contains("node tag 99"), "{err}");
        // Truncated file.
        let err = read_gmsh_bytes::<2>(&TWO_QUADS.as_bytes()[..200]).unwrap_err().to_string();
        assert!(err.contains("MSH"), "{err}");
        // Missing boundary line: an untagged face.
        let bad = TWO_QUADS.replace("2 8 1 8\n1 1 1 6\n1 1 2\n", "2 7 2 8\n1 1 1 5\n");
        assert!(read_gmsh_bytes::<2>(bad.as_bytes()).is_err());
        // Read as 3-D: no hexes.
        let err = read_gmsh_bytes::<3>(TWO_QUADS.as_bytes()).unwrap_err().to_string();
        assert!(err.contains("Hex8"), "{err}");
        assert!(read_gmsh::<2>("/nonexistent.msh").unwrap_err().to_string().contains("/nonexistent.msh"));
    }
}
