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
mod connectivity;
mod error;
mod faces;
pub mod geometry;
mod gmsh;
mod perturb;
mod refine;
mod unstructured;

pub use cartesian::CartesianMesh;
pub use error::MeshError;
pub(crate) use faces::face_corners;
pub use faces::{BoundaryFace, FaceLink, FaceOrientation, InteriorFace};
pub use geometry::MeshGeometry;
pub use gmsh::{read_gmsh, read_gmsh_bytes};
pub use unstructured::UnstructuredMesh;
