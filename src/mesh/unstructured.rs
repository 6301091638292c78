//! The unstructured quad/hex mesh: vertices, elements in tensor order,
//! faces and boundary tags; the multilinear element map and its Jacobian.

use super::{BoundaryFace, FaceLink, InteriorFace, MeshError};

/// A conforming mesh of straight-sided tensor-product elements.
#[derive(Clone, Debug)]
pub struct UnstructuredMesh<const D: usize> {
    pub(super) vertices: Vec<[f64; D]>,
    pub(super) elements: Vec<usize>,
    pub(super) fixed: Vec<bool>,
    pub(super) boundary_tags: Vec<String>,
    pub(super) interior_faces: Vec<InteriorFace>,
    pub(super) boundary_faces: Vec<BoundaryFace>,
    pub(super) links: Vec<FaceLink>,
}

impl<const D: usize> UnstructuredMesh<D> {
    pub(super) const DIM_OK: () = assert!(D >= 1 && D <= 3, "dimension must be 1, 2 or 3");
    pub(super) const CORNERS: usize = 1 << D;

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
    super::geometry::determinant(&a)
}

/// Checks that every element's Jacobian is positive at its corners and centre.
pub(super) fn check_jacobians<const D: usize>(vertices: &[[f64; D]], elements: &[usize]) -> Result<(), MeshError> {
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
