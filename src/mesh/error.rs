//! Errors of mesh construction and input.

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
