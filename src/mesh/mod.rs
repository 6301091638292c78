//! Meshes of tensor-product elements: segments (1-D), quadrilaterals (2-D),
//! hexahedra (3-D).
//!
//! Every mesh is an [`UnstructuredMesh<D>`]: vertices, elements given by
//! their $2^D$ corner vertices in *tensor order* (corner $c$ sits at
//! $\xi_d = -1$ where bit $d$ of $c$ is 0 and at $\xi_d = +1$ where it is 1),
//! conforming face connectivity with the relative orientation of the two
//! sides, and named boundary tags. Builders:
//!
//! * [`CartesianMesh`]: any axis-aligned box, per direction periodic or
//!   bounded, boundaries tagged `x-`, `x+`, `y-`, `y+`, `z-`, `z+`;
//! * [`UnstructuredMesh::from_parts`]: vertices, elements, tagged boundary
//!   faces and periodic vertex pairs;
//! * [`read_gmsh`]: Gmsh MSH 4.1 files of quads or hexes, physical groups as
//!   boundary tags.
//!
//! Local faces are numbered $f = 2d + s$: normal to reference direction $d$, at
//! $\xi_d = -1$ ($s = 0$) or $+1$ ($s = 1$). [`geometry`] computes the mapped
//! node coordinates and metric terms in the form that satisfies the discrete
//! metric identities (free-stream preservation).

mod cartesian;
pub mod geometry;
mod gmsh;
mod perturb;
mod refine;

pub use cartesian::CartesianMesh;
pub use geometry::MeshGeometry;
pub use gmsh::{read_gmsh, read_gmsh_bytes};

use std::collections::HashMap;
use thiserror::Error;

/// Errors building or reading a mesh.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum MeshError {
    /// A parameter of a mesh builder is out of range.
    #[error("invalid mesh parameter `{field}`: {reason}")]
    InvalidParameter {
        /// The parameter.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// An element refers to a vertex that does not exist.
    #[error("element {element} refers to vertex {vertex}, but the mesh has {n_vertices} vertices")]
    VertexOutOfRange {
        /// Element index.
        element: usize,
        /// The vertex index.
        vertex: usize,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// More than two element faces share the same vertices.
    #[error("face with vertices {vertices:?} is shared by more than two elements (element {element}, face {face})")]
    NonManifoldFace {
        /// Element index.
        element: usize,
        /// Local face.
        face: usize,
        /// The face's vertices.
        vertices: Vec<usize>,
    },
    /// Two faces share vertices but cannot be matched node by node.
    #[error(
        "faces {face_a} of element {element_a} and {face_b} of element {element_b} share vertices but are not conforming"
    )]
    NonConformingFace {
        /// First element.
        element_a: usize,
        /// Its local face.
        face_a: usize,
        /// Second element.
        element_b: usize,
        /// Its local face.
        face_b: usize,
    },
    /// A boundary face has no boundary tag.
    #[error("boundary face {face} of element {element} (vertices {vertices:?}) has no boundary tag")]
    UntaggedBoundary {
        /// Element index.
        element: usize,
        /// Local face.
        face: usize,
        /// The face's vertices.
        vertices: Vec<usize>,
    },
    /// An element has a non-positive Jacobian.
    #[error("element {element} is inverted or degenerate: Jacobian {jacobian:e} at reference point {at:?}")]
    InvertedElement {
        /// Element index.
        element: usize,
        /// The Jacobian found.
        jacobian: f64,
        /// Where (reference coordinates).
        at: Vec<f64>,
    },
    /// A mesh file cannot be read.
    #[error("mesh file {path}: {reason}")]
    File {
        /// The file (or `<bytes>`).
        path: String,
        /// What is wrong and where.
        reason: String,
    },
}

/// How the reference coordinates of one side of a face map onto the other's.
///
/// Tangential axis `a` of the first side runs along tangential axis
/// `axis[a]` of the second side, reversed where `flip[a]`. Only the first
/// $D - 1$ entries are used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct FaceOrientation {
    /// Matching tangential axis on the second side.
    pub axis: [u8; 2],
    /// Whether that axis runs the other way.
    pub flip: [bool; 2],
}

impl FaceOrientation {
    /// Both sides parametrised alike.
    pub const IDENTITY: Self = Self { axis: [0, 1], flip: [false, false] };

    /// Index on the second side of face node `k` of the first side, with `n`
    /// nodes per direction and `dt = D - 1` tangential directions.
    #[inline]
    pub fn map_node(&self, k: usize, n: usize, dt: usize) -> usize {
        match dt {
            0 => 0,
            1 => {
                if self.flip[0] {
                    n - 1 - k
                } else {
                    k
                }
            }
            _ => {
                let i = [k % n, k / n];
                let mut r = [0usize; 2];
                for a in 0..2 {
                    r[self.axis[a] as usize] = if self.flip[a] { n - 1 - i[a] } else { i[a] };
                }
                r[0] + n * r[1]
            }
        }
    }
}

/// A face between two elements (or an element and itself across a periodic
/// boundary).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InteriorFace {
    /// The two elements; the normal points out of `elements[0]`.
    pub elements: [usize; 2],
    /// Their local face numbers.
    pub local: [usize; 2],
    /// Orientation of side 1 relative to side 0.
    pub orientation: FaceOrientation,
}

/// A face on the domain boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryFace {
    /// The element.
    pub element: usize,
    /// Its local face number.
    pub local: usize,
    /// Index into [`UnstructuredMesh::boundary_tags`].
    pub tag: usize,
}

/// What lies behind one local face of an element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaceLink {
    /// Interior face `face`, this element being side `side` (0 or 1).
    Interior {
        /// Index into [`UnstructuredMesh::interior_faces`].
        face: usize,
        /// Which side of it.
        side: usize,
    },
    /// Boundary face `index`.
    Boundary {
        /// Index into [`UnstructuredMesh::boundary_faces`].
        index: usize,
    },
}

/// A conforming mesh of straight-sided tensor-product elements.
#[derive(Clone, Debug)]
pub struct UnstructuredMesh<const D: usize> {
    vertices: Vec<[f64; D]>,
    elements: Vec<usize>,
    fixed: Vec<bool>,
    boundary_tags: Vec<String>,
    interior_faces: Vec<InteriorFace>,
    boundary_faces: Vec<BoundaryFace>,
    links: Vec<FaceLink>,
}

/// Element corners of local face `f` in tangential tensor order.
pub(crate) fn face_corners<const D: usize>(f: usize) -> Vec<usize> {
    let (d, s) = (f / 2, f % 2);
    let tangential: Vec<usize> = (0..D).filter(|&k| k != d).collect();
    (0..1usize << (D - 1))
        .map(|c| {
            let mut corner = s << d;
            for (a, &t) in tangential.iter().enumerate() {
                corner |= ((c >> a) & 1) << t;
            }
            corner
        })
        .collect()
}

/// The orientation that maps the face with corner ids `a` onto the face with
/// corner ids `b` (both in tangential tensor order), if they match.
fn orientation_between(a: &[usize], b: &[usize], dt: usize) -> Option<FaceOrientation> {
    let pos = |v: usize| b.iter().position(|&w| w == v);
    let p0 = pos(a[0])?;
    let mut o = FaceOrientation::default();
    for ax in 0..dt {
        let pa = pos(a[1 << ax])?;
        let diff = p0 ^ pa;
        if diff.count_ones() != 1 {
            return None;
        }
        let bax = diff.trailing_zeros() as usize;
        o.axis[ax] = bax as u8;
        o.flip[ax] = (p0 >> bax) & 1 == 1;
    }
    // Every corner must map where the orientation says.
    for (c, &v) in a.iter().enumerate() {
        let mut r = 0;
        for ax in 0..dt {
            let bit = (c >> ax) & 1;
            let bit = if o.flip[ax] { 1 - bit } else { bit };
            r |= bit << o.axis[ax];
        }
        if b[r] != v {
            return None;
        }
    }
    Some(o)
}

fn find(parent: &mut [usize], mut v: usize) -> usize {
    while parent[v] != v {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    v
}

impl<const D: usize> UnstructuredMesh<D> {
    const DIM_OK: () = assert!(D >= 1 && D <= 3, "dimension must be 1, 2 or 3");
    const CORNERS: usize = 1 << D;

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

    /// Number of elements.
    pub fn n_elements(&self) -> usize {
        self.elements.len() / Self::CORNERS
    }

    /// Vertex coordinates.
    pub fn vertices(&self) -> &[[f64; D]] {
        &self.vertices
    }

    /// Corner vertex indices of element `e` (tensor order).
    pub fn element_vertices(&self, e: usize) -> &[usize] {
        &self.elements[e * Self::CORNERS..(e + 1) * Self::CORNERS]
    }

    /// Corner coordinates of element `e` (tensor order).
    pub fn element_corners(&self, e: usize) -> Vec<[f64; D]> {
        self.element_vertices(e).iter().map(|&v| self.vertices[v]).collect()
    }

    /// Boundary tag names.
    pub fn boundary_tags(&self) -> &[String] {
        &self.boundary_tags
    }

    /// Index of a boundary tag by name.
    pub fn tag_index(&self, name: &str) -> Option<usize> {
        self.boundary_tags.iter().position(|t| t == name)
    }

    /// Interior faces.
    pub fn interior_faces(&self) -> &[InteriorFace] {
        &self.interior_faces
    }

    /// Boundary faces.
    pub fn boundary_faces(&self) -> &[BoundaryFace] {
        &self.boundary_faces
    }

    /// What lies behind local face `f` of element `e`.
    pub fn face_link(&self, e: usize, f: usize) -> FaceLink {
        self.links[e * 2 * D + f]
    }

    /// Whether vertex `v` lies on a boundary or periodic seam (and so must not
    /// be moved by [`UnstructuredMesh::perturb`]).
    pub fn is_fixed_vertex(&self, v: usize) -> bool {
        self.fixed[v]
    }

    /// The multilinear map of element `e` at reference point `xi`.
    pub fn map_point(&self, e: usize, xi: [f64; D]) -> [f64; D] {
        let mut x = [0.0; D];
        for (c, &v) in self.element_vertices(e).iter().enumerate() {
            let mut w = 1.0;
            for d in 0..D {
                w *= if (c >> d) & 1 == 1 { 0.5 * (1.0 + xi[d]) } else { 0.5 * (1.0 - xi[d]) };
            }
            for d in 0..D {
                x[d] += w * self.vertices[v][d];
            }
        }
        x
    }

    /// Jacobian of the multilinear map of element `e` at `xi`.
    pub fn map_jacobian(&self, e: usize, xi: [f64; D]) -> f64 {
        element_jacobian(&self.vertices, self.element_vertices(e), xi)
    }

    /// Checks that every element's Jacobian is positive at its corners and centre.
    pub(crate) fn check_jacobians(&self) -> Result<(), MeshError> {
        check_jacobians(&self.vertices, &self.elements)
    }
}

/// Jacobian at `xi` of the multilinear map of the element with vertex indices `ev` (tensor order).
fn element_jacobian<const D: usize>(vertices: &[[f64; D]], ev: &[usize], xi: [f64; D]) -> f64 {
    let mut a = [[0.0; D]; D]; // a[j][n] = d x_n / d xi_j
    for (c, &v) in ev.iter().enumerate() {
        for j in 0..D {
            let mut w = 1.0;
            for d in 0..D {
                let sgn = if (c >> d) & 1 == 1 { 1.0 } else { -1.0 };
                w *= if d == j { 0.5 * sgn } else { 0.5 * (1.0 + sgn * xi[d]) };
            }
            for n in 0..D {
                a[j][n] += w * vertices[v][n];
            }
        }
    }
    geometry::determinant(&a)
}

/// Checks that every element's Jacobian is positive at its corners and centre.
fn check_jacobians<const D: usize>(vertices: &[[f64; D]], elements: &[usize]) -> Result<(), MeshError> {
    let nc = 1 << D;
    for (e, ev) in elements.chunks(nc).enumerate() {
        let corners = (0..nc).map(|c| std::array::from_fn(|d| if (c >> d) & 1 == 1 { 1.0 } else { -1.0 }));
        for xi in corners.chain(std::iter::once([0.0; D])) {
            let j = element_jacobian(vertices, ev, xi);
            if !(j > 0.0) {
                return Err(MeshError::InvertedElement { element: e, jacobian: j, at: xi.to_vec() });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_of_a_rotated_face() {
        // Face corners a (tensor order) and the same face seen rotated by 90°.
        let a = [10, 11, 12, 13];
        let b = [11, 13, 10, 12];
        let o = orientation_between(&a, &b, 2).unwrap();
        for (c, &v) in a.iter().enumerate() {
            // corner c of a is node (i0, i1) in {0, n-1}^2 with n = 2
            assert_eq!(b[o.map_node(c, 2, 2)], v);
        }
        assert!(orientation_between(&a, &[10, 12, 13, 11], 2).is_none());
    }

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
