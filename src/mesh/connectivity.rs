//! Building an [`UnstructuredMesh`] from its parts: checks of the element
//! list and element Jacobians, face matching (with periodic identification by
//! union–find), orientation of matched faces, and boundary tagging.

use super::faces::{face_corners, orientation_between};
use super::unstructured::check_jacobians;
use super::{BoundaryFace, FaceLink, InteriorFace, MeshError, UnstructuredMesh};
use std::collections::HashMap;

impl<const D: usize> UnstructuredMesh<D> {
    /// Builds a mesh from its parts.
    ///
    /// * `vertices`: coordinates;
    /// * `elements`: $2^D$ vertex indices per element in tensor order (see the
    ///   module docs), concatenated;
    /// * `boundary`: boundary faces as their vertex sets (any order) with the
    ///   tag name;
    /// * `periodic`: vertex pairs identified across a periodic boundary (each
    ///   periodic direction needs at least three elements across it).
    ///
    /// Faces whose vertex sets agree (after periodic identification) are
    /// connected; every remaining face must carry a boundary tag. Boundary
    /// entries that match no boundary face (internal lines of a mesh file) are
    /// ignored.
    pub fn from_parts(
        vertices: Vec<[f64; D]>,
        elements: Vec<usize>,
        boundary: &[(Vec<usize>, String)],
        periodic: &[(usize, usize)],
    ) -> Result<Self, MeshError> {
        let () = Self::DIM_OK;
        let nc = Self::CORNERS;
        if elements.is_empty() || !elements.len().is_multiple_of(nc) {
            return Err(MeshError::InvalidParameter {
                field: "elements",
                reason: format!("expected a non-empty multiple of {nc} vertex indices, got {}", elements.len()),
            });
        }
        let nv = vertices.len();
        for (e, chunk) in elements.chunks(nc).enumerate() {
            if let Some(&v) = chunk.iter().find(|&&v| v >= nv) {
                return Err(MeshError::VertexOutOfRange { element: e, vertex: v, n_vertices: nv });
            }
        }
        // Before connectivity: a tangled element's faces match nothing and would
        // otherwise be reported as untagged boundary faces.
        check_jacobians(&vertices, &elements)?;
        let mut parent: Vec<usize> = (0..nv).collect();
        let mut fixed = vec![false; nv];
        for &(a, b) in periodic {
            if a >= nv || b >= nv {
                return Err(MeshError::VertexOutOfRange { element: usize::MAX, vertex: a.max(b), n_vertices: nv });
            }
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
            fixed[a] = true;
            fixed[b] = true;
        }
        let canon: Vec<usize> = (0..nv).map(|v| find(&mut parent, v)).collect();

        let mut tag_names: Vec<String> = Vec::new();
        let mut tag_of_face: HashMap<Vec<usize>, usize> = HashMap::new();
        for (verts, name) in boundary {
            let t = match tag_names.iter().position(|n| n == name) {
                Some(t) => t,
                None => {
                    tag_names.push(name.clone());
                    tag_names.len() - 1
                }
            };
            let mut key: Vec<usize> = verts.iter().map(|&v| *canon.get(v).unwrap_or(&v)).collect();
            key.sort_unstable();
            tag_of_face.insert(key, t);
        }

        let n_elem = elements.len() / nc;
        let corner_sets: Vec<Vec<usize>> = (0..2 * D).map(face_corners::<D>).collect();
        let mut open: HashMap<Vec<usize>, (usize, usize)> = HashMap::new();
        let mut interior_faces = Vec::new();
        let mut links = vec![FaceLink::Boundary { index: usize::MAX }; n_elem * 2 * D];
        for e in 0..n_elem {
            let el = &elements[e * nc..(e + 1) * nc];
            for f in 0..2 * D {
                let mut key: Vec<usize> = corner_sets[f].iter().map(|&c| canon[el[c]]).collect();
                key.sort_unstable();
                match open.remove(&key) {
                    None => {
                        open.insert(key, (e, f));
                    }
                    Some((e0, f0)) => {
                        let a: Vec<usize> = corner_sets[f0].iter().map(|&c| canon[elements[e0 * nc + c]]).collect();
                        let b: Vec<usize> = corner_sets[f].iter().map(|&c| canon[el[c]]).collect();
                        let orientation = orientation_between(&a, &b, D - 1).ok_or(MeshError::NonConformingFace {
                            element_a: e0,
                            face_a: f0,
                            element_b: e,
                            face_b: f,
                        })?;
                        let idx = interior_faces.len();
                        interior_faces.push(InteriorFace { elements: [e0, e], local: [f0, f], orientation });
                        links[e0 * 2 * D + f0] = FaceLink::Interior { face: idx, side: 0 };
                        links[e * 2 * D + f] = FaceLink::Interior { face: idx, side: 1 };
                    }
                }
                // A third element on a connected face finds the key consumed and
                // reopens it; that is detected when the boundary is tagged below.
            }
        }
        let mut boundary_faces = Vec::new();
        let mut open: Vec<_> = open.into_iter().collect();
        open.sort_unstable_by_key(|(_, ef)| *ef);
        for (key, (e, f)) in open {
            let verts: Vec<usize> = corner_sets[f].iter().map(|&c| elements[e * nc + c]).collect();
            let Some(&tag) = tag_of_face.get(&key) else {
                // A face whose key matches an interior face means three elements share it.
                let shared = interior_faces.iter().any(|fc| {
                    let mut k: Vec<usize> =
                        corner_sets[fc.local[0]].iter().map(|&c| canon[elements[fc.elements[0] * nc + c]]).collect();
                    k.sort_unstable();
                    k == key
                });
                return Err(if shared {
                    MeshError::NonManifoldFace { element: e, face: f, vertices: verts }
                } else {
                    MeshError::UntaggedBoundary { element: e, face: f, vertices: verts }
                });
            };
            for &v in &verts {
                fixed[v] = true;
            }
            links[e * 2 * D + f] = FaceLink::Boundary { index: boundary_faces.len() };
            boundary_faces.push(BoundaryFace { element: e, local: f, tag });
        }
        Ok(Self { vertices, elements, fixed, boundary_tags: tag_names, interior_faces, boundary_faces, links })
    }

    /// Builds a mesh with connectivity given explicitly (used by structured
    /// builders, where periodic faces need no vertex matching).
    pub(crate) fn from_connectivity(
        vertices: Vec<[f64; D]>,
        elements: Vec<usize>,
        fixed: Vec<bool>,
        boundary_tags: Vec<String>,
        interior_faces: Vec<InteriorFace>,
        boundary_faces: Vec<BoundaryFace>,
    ) -> Result<Self, MeshError> {
        let n_elem = elements.len() / Self::CORNERS;
        let mut links = vec![FaceLink::Boundary { index: usize::MAX }; n_elem * 2 * D];
        for (i, fc) in interior_faces.iter().enumerate() {
            for s in 0..2 {
                links[fc.elements[s] * 2 * D + fc.local[s]] = FaceLink::Interior { face: i, side: s };
            }
        }
        for (i, bf) in boundary_faces.iter().enumerate() {
            links[bf.element * 2 * D + bf.local] = FaceLink::Boundary { index: i };
        }
        if let Some(pos) = links.iter().position(|l| *l == FaceLink::Boundary { index: usize::MAX }) {
            return Err(MeshError::UntaggedBoundary { element: pos / (2 * D), face: pos % (2 * D), vertices: vec![] });
        }
        let mesh = Self { vertices, elements, fixed, boundary_tags, interior_faces, boundary_faces, links };
        mesh.check_jacobians()?;
        Ok(mesh)
    }
}

fn find(parent: &mut [usize], mut v: usize) -> usize {
    while parent[v] != v {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::MeshError;

    #[test]
    fn untagged_boundary_is_an_error() {
        let v = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        let err = UnstructuredMesh::<2>::from_parts(v, vec![0, 1, 2, 3], &[], &[]).unwrap_err();
        assert!(matches!(err, MeshError::UntaggedBoundary { element: 0, .. }), "{err}");
    }

    #[test]
    fn inverted_element_is_an_error() {
        let v = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        let all: Vec<(Vec<usize>, String)> = vec![
            (vec![0, 1], "w".into()),
            (vec![1, 3], "w".into()),
            (vec![3, 2], "w".into()),
            (vec![2, 0], "w".into()),
        ];
        let err = UnstructuredMesh::<2>::from_parts(v, vec![3, 2, 1, 0], &all, &[]);
        assert!(err.is_ok(), "a rotation by 180° is valid: {err:?}");
        let v = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        let err = UnstructuredMesh::<2>::from_parts(v, vec![1, 0, 3, 2], &all, &[]).unwrap_err();
        assert!(matches!(err, MeshError::InvertedElement { .. }), "{err}");
    }
}
