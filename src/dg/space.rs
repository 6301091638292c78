//! The DG space: reference operators, geometry at the nodes and the
//! connectivity tables of a mesh at one polynomial degree.
//!
//! A [`DgSpace`] is everything about a discretisation that does not depend on
//! the equation: the nodes $\mathbf x_i$, the Jacobian $J_i$ and scaled
//! contravariant vectors $J\mathbf a^d_i$, the face normals and surface
//! Jacobians, and the gather tables that let an operator evaluate every face
//! flux once and lift it into both neighbours without searching. Spatial
//! operators ([`super::SpatialOperator`]) act on a space; error norms,
//! conserved totals, point sampling, VTK output and checkpoint fingerprints
//! need only the space and a solution.
//!
//! Solutions are stored node by node, element-major:
//! `u[e * nodes_per_element + i]`, with the tensor ordering of
//! [`crate::basis::TensorIndex`] inside an element.

use super::{DgError, DgOperators, NodeSet, Parallelism};
use crate::basis::TensorIndex;
use crate::mesh::{FaceLink, MeshGeometry, UnstructuredMesh};
use serde::{Deserialize, Serialize};

/// Settings of a DG space.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DgParams {
    /// Polynomial degree $N$ (0 to [`super::MAX_DEGREE`]; 0 is first-order finite volume).
    pub degree: usize,
    /// Serial or parallel evaluation of the operators on this space.
    pub parallelism: Parallelism,
    /// The collocation nodes (default Gauss–Lobatto; a scene that names
    /// none gets them).
    #[serde(default)]
    pub nodes: NodeSet,
}

impl Default for DgParams {
    fn default() -> Self {
        Self { degree: 3, parallelism: Parallelism::Rayon, nodes: NodeSet::GaussLobatto }
    }
}

/// Relative tolerance, against the largest metric entry, within which the
/// metric terms of an element's nodes count as one constant (the element
/// is affine, [`DgSpace::is_affine`]). Round-off of the metric
/// computation is about 1e-15.
pub const AFFINE_METRIC_TOLERANCE: f64 = 1e-12;

/// Whether the metric terms `metric[i][d]` of one element are the same at
/// every node to [`AFFINE_METRIC_TOLERANCE`]; false for non-finite terms.
#[inline(always)]
pub(crate) fn metric_is_constant<const D: usize>(metric: &[[[f64; D]; D]]) -> bool {
    let Some(first) = metric.first() else { return false };
    let mut scale = 0.0f64;
    for row in first {
        for v in row {
            if !v.is_finite() {
                return false;
            }
            scale = scale.max(v.abs());
        }
    }
    let tol = AFFINE_METRIC_TOLERANCE * scale;
    metric.iter().all(|m| (0..D).all(|d| (0..D).all(|x| (m[d][x] - first[d][x]).abs() <= tol)))
}

/// No neighbour across a face (a boundary face) in [`DgSpace::neighbour`]'s table.
const NO_NEIGHBOUR: u32 = u32::MAX;

/// The DG space of a mesh at one degree (see the module documentation).
#[derive(Clone, Debug)]
pub struct DgSpace<const D: usize> {
    pub(crate) ops: DgOperators,
    pub(crate) tensor: TensorIndex<D>,
    pub(crate) geometry: MeshGeometry<D>,
    pub(crate) inv_jacobian: Vec<f64>,
    pub(crate) n_elements: usize,
    pub(crate) n_interior: usize,
    /// Per interior face: where the state of face node `k` (side-0
    /// ordering) on side `s` is read, at `face_nodes[(2 * i + s) * fl + k]`:
    /// the global volume node index, or with [`Self::traced`] the index
    /// `(e * 2D + f) * fl + k'` into the element traces.
    pub(crate) face_nodes: Vec<u32>,
    /// Per boundary face node: where its interior state is read (as `face_nodes`).
    pub(crate) boundary_nodes: Vec<u32>,
    /// Whether face states are interpolated traces (Gauss–Legendre nodes of
    /// degree ≥ 1), not volume nodes.
    pub(crate) traced: bool,
    /// Per boundary face: the index of its tag in `boundary_tags`.
    pub(crate) boundary_tag: Vec<u32>,
    /// Per element and local face, per face node (element ordering): the
    /// face-node slot (interior faces first, then boundary faces).
    pub(crate) gather: Vec<u32>,
    /// Per element and local face: the sign of the stored flux as seen from outside.
    pub(crate) gather_sign: Vec<f64>,
    /// Per local face, per face node: element-local volume node index.
    pub(crate) local_face_nodes: Vec<u32>,
    /// Per element and local face: the neighbouring element, or [`NO_NEIGHBOUR`].
    neighbours: Vec<u32>,
    /// Per element: whether its metric terms are one constant ([`metric_is_constant`]).
    pub(crate) affine: Vec<bool>,
    boundary_tags: Vec<String>,
    pub(crate) parallelism: Parallelism,
}

impl<const D: usize> DgSpace<D> {
    /// The space of `mesh` at `params.degree`: an error for a degree above
    /// [`super::MAX_DEGREE`] or an element whose Jacobian is not positive at
    /// some node.
    pub fn new(mesh: &UnstructuredMesh<D>, params: DgParams) -> Result<Self, DgError> {
        let ops = DgOperators::with_nodes(params.degree, params.nodes)?;
        let n = ops.n();
        let tensor = TensorIndex::<D>::new(n);
        let geometry = MeshGeometry::new(mesh, &ops.nodes, &ops.d)?;
        let (nn, fl) = (tensor.len(), tensor.face_len());
        let n_elements = mesh.n_elements();
        let faces = mesh.interior_faces();
        let n_interior = faces.len();
        let local_face_node = |f: usize, k: usize| tensor.face_to_volume(f / 2, f % 2, k);
        // Where a face state is read: the volume node on LGL nodes, else the
        // element's interpolated trace (element-major, local face, face node).
        let traced = !ops.faces_are_nodes();
        let face_state = |e: usize, f: usize, k: usize| {
            if traced { (e * 2 * D + f) * fl + k } else { e * nn + local_face_node(f, k) }
        };
        let mut face_nodes = vec![0u32; 2 * n_interior * fl];
        for (i, fc) in faces.iter().enumerate() {
            for k in 0..fl {
                let k1 = fc.orientation.map_node(k, n, D - 1);
                face_nodes[2 * i * fl + k] = face_state(fc.elements[0], fc.local[0], k) as u32;
                face_nodes[(2 * i + 1) * fl + k] = face_state(fc.elements[1], fc.local[1], k1) as u32;
            }
        }
        let bfaces = mesh.boundary_faces();
        let mut boundary_nodes = Vec::with_capacity(bfaces.len() * fl);
        for bf in bfaces {
            for k in 0..fl {
                boundary_nodes.push(face_state(bf.element, bf.local, k) as u32);
            }
        }
        let boundary_tag = bfaces.iter().map(|b| b.tag as u32).collect();
        let mut gather = vec![0u32; n_elements * 2 * D * fl];
        let mut gather_sign = vec![1.0; n_elements * 2 * D];
        let mut neighbours = vec![NO_NEIGHBOUR; n_elements * 2 * D];
        for e in 0..n_elements {
            for f in 0..2 * D {
                let slot = e * 2 * D + f;
                match mesh.face_link(e, f) {
                    FaceLink::Interior { face, side } => {
                        let fc = faces[face];
                        for k in 0..fl {
                            // Side-0 node k sits at element-ordering node map(k) on side 1.
                            let here = if side == 0 { k } else { fc.orientation.map_node(k, n, D - 1) };
                            gather[slot * fl + here] = (face * fl + k) as u32;
                        }
                        gather_sign[slot] = if side == 0 { 1.0 } else { -1.0 };
                        neighbours[slot] = fc.elements[1 - side] as u32;
                    }
                    FaceLink::Boundary { index } => {
                        for k in 0..fl {
                            gather[slot * fl + k] = ((n_interior + index) * fl + k) as u32;
                        }
                    }
                }
            }
        }
        let local_face_nodes = (0..2 * D).flat_map(|f| (0..fl).map(move |k| local_face_node(f, k) as u32)).collect();
        let inv_jacobian = geometry.jacobian.iter().map(|j| 1.0 / j).collect();
        let affine = geometry.metric.chunks(nn).map(metric_is_constant).collect();
        Ok(Self {
            ops,
            tensor,
            geometry,
            inv_jacobian,
            n_elements,
            n_interior,
            face_nodes,
            boundary_nodes,
            traced,
            boundary_tag,
            gather,
            gather_sign,
            local_face_nodes,
            neighbours,
            affine,
            boundary_tags: mesh.boundary_tags().to_vec(),
            parallelism: params.parallelism,
        })
    }

    /// Sets serial or parallel evaluation for the operators on this space.
    pub fn set_parallelism(&mut self, p: Parallelism) {
        self.parallelism = p;
    }

    /// Serial or parallel evaluation.
    pub fn parallelism(&self) -> Parallelism {
        self.parallelism
    }

    /// The evaluation the operators use now: [`Self::parallelism`], except
    /// that `Rayon` on a pool of one thread runs the serial loops (rayon's
    /// task splitting cost 10–60 % per right-hand side there with nothing
    /// to gain, issue #12). The results are the same either way: every
    /// parallel loop writes disjoint data and its reductions are minima,
    /// maxima, integer counts or the lowest failing element.
    pub fn effective_parallelism(&self) -> Parallelism {
        match self.parallelism {
            Parallelism::Rayon if rayon::current_num_threads() == 1 => Parallelism::Serial,
            p => p,
        }
    }

    /// Whether `element`'s scaled contravariant vectors $J\mathbf a^d$ are
    /// the same at every node to a relative [`AFFINE_METRIC_TOLERANCE`]
    /// (an affine map: every Cartesian element); false for an element
    /// index out of range. Kernels take cheaper paths on such elements
    /// (the Rusanov subcell blend).
    pub fn is_affine(&self, element: usize) -> bool {
        self.affine.get(element).copied().unwrap_or(false)
    }

    /// The collocation nodes of the space.
    pub fn node_set(&self) -> NodeSet {
        self.ops.node_set
    }

    /// Whether face states are interpolated from the volume nodes
    /// (Gauss–Legendre nodes at degree ≥ 1) rather than read at nodes.
    pub fn interpolates_faces(&self) -> bool {
        self.traced
    }

    /// Face traces per element, $2D\,(N+1)^{D-1}$ of them: the length of an
    /// operator's trace buffer on a space that [interpolates its
    /// faces](Self::interpolates_faces).
    pub(crate) fn n_traces(&self) -> usize {
        self.n_elements * 2 * D * self.tensor.face_len()
    }

    /// An error naming `what` unless the faces carry nodes (Gauss–Lobatto,
    /// or degree 0): the parts of the library that read face states at
    /// volume nodes refuse a Gauss–Legendre space with it.
    pub(crate) fn require_face_nodes(&self, what: &str) -> Result<(), DgError> {
        if self.traced {
            Err(DgError::InvalidParameter {
                field: "nodes",
                reason: format!(
                    "{what} needs Gauss-Lobatto nodes (faces that carry nodes); this space has {} nodes at degree {}",
                    self.ops.node_set, self.ops.degree
                ),
            })
        } else {
            Ok(())
        }
    }

    /// The reference operators.
    pub fn operators(&self) -> &DgOperators {
        &self.ops
    }

    /// The geometry at the solution nodes.
    pub fn geometry(&self) -> &MeshGeometry<D> {
        &self.geometry
    }

    /// $1/J_i$ at every node.
    pub fn inverse_jacobian(&self) -> &[f64] {
        &self.inv_jacobian
    }

    /// The tensor-product node numbering of an element.
    pub fn tensor(&self) -> &TensorIndex<D> {
        &self.tensor
    }

    /// Polynomial degree.
    pub fn degree(&self) -> usize {
        self.ops.degree
    }

    /// Number of elements.
    pub fn n_elements(&self) -> usize {
        self.n_elements
    }

    /// Nodes per element, $(N+1)^D$.
    pub fn nodes_per_element(&self) -> usize {
        self.tensor.len()
    }

    /// Nodes per element face, $(N+1)^{D-1}$.
    pub fn nodes_per_face(&self) -> usize {
        self.tensor.face_len()
    }

    /// Total number of nodes (degrees of freedom per variable).
    pub fn n_nodes(&self) -> usize {
        self.n_elements * self.tensor.len()
    }

    /// Number of interior (two-sided) faces.
    pub fn n_interior_faces(&self) -> usize {
        self.n_interior
    }

    /// Number of boundary faces.
    pub fn n_boundary_faces(&self) -> usize {
        self.boundary_tag.len()
    }

    /// The mesh's boundary tags, in the order of their indices.
    pub fn boundary_tags(&self) -> &[String] {
        &self.boundary_tags
    }

    /// The element across local face `face` (`2 * direction + side`) of
    /// element `element`, or `None` on the boundary (periodic faces have a
    /// neighbour) and for an element or face out of range. An indicator
    /// smoothed across neighbours reads it.
    pub fn neighbour(&self, element: usize, face: usize) -> Option<usize> {
        if element >= self.n_elements || face >= 2 * D {
            return None;
        }
        match self.neighbours[element * 2 * D + face] {
            NO_NEIGHBOUR => None,
            e => Some(e as usize),
        }
    }

    /// Physical coordinates of every node.
    pub fn node_coordinates(&self) -> &[[f64; D]] {
        &self.geometry.x
    }

    /// A fingerprint of the space for a solution of `n_variables` variables
    /// (dimension, variables, degree, element count, the node set if it is
    /// Gauss–Legendre, and every node coordinate, FNV-1a hashed): a checkpoint written on one space is
    /// refused by another ([`crate::io::checkpoint::Checkpoint::expect`]).
    pub fn fingerprint(&self, n_variables: usize) -> u64 {
        use crate::io::checkpoint::{FNV_OFFSET, fnv1a};
        let mut h = FNV_OFFSET;
        for v in [D as u64, n_variables as u64, self.ops.degree as u64, self.n_elements as u64] {
            h = fnv1a(h, &v.to_le_bytes());
        }
        if self.traced {
            // Gauss-Legendre: a tag of its own (LGL fingerprints unchanged).
            h = fnv1a(h, b"gauss-legendre");
        }
        self.geometry.x.iter().flatten().fold(h, |h, c| fnv1a(h, &c.to_le_bytes()))
    }

    /// The nodal interpolant of `f`.
    pub fn project<const NV: usize>(&self, f: impl Fn(&[f64; D]) -> [f64; NV]) -> Vec<[f64; NV]> {
        self.geometry.x.iter().map(f).collect()
    }

    /// A slice of this space's length, or [`DgError::SizeMismatch`].
    pub fn check_len(&self, what: &'static str, got: usize) -> Result<(), DgError> {
        let expected = self.n_nodes();
        if got == expected { Ok(()) } else { Err(DgError::SizeMismatch { what, expected, got }) }
    }

    /// A slice of one value per boundary face node
    /// (`n_boundary_faces() * nodes_per_face()`), or [`DgError::SizeMismatch`].
    pub fn check_boundary_len(&self, got: usize) -> Result<(), DgError> {
        let expected = self.n_boundary_faces() * self.nodes_per_face();
        if got == expected { Ok(()) } else { Err(DgError::SizeMismatch { what: "boundary face nodes", expected, got }) }
    }

    /// A slice of one value per element, or [`DgError::SizeMismatch`].
    pub fn check_elements(&self, what: &'static str, got: usize) -> Result<(), DgError> {
        let expected = self.n_elements;
        if got == expected { Ok(()) } else { Err(DgError::SizeMismatch { what, expected, got }) }
    }

    /// [`DgError::InvalidState`] at node `i` of element `e` with state `u` at
    /// time `t` (with no coordinates if the node is not in the space).
    pub fn state_error<const NV: usize>(&self, t: f64, e: usize, i: usize, u: &[f64; NV], reason: String) -> DgError {
        let x = (i < self.tensor.len()).then(|| self.geometry.x.get(e * self.tensor.len() + i)).flatten();
        DgError::InvalidState {
            time: t,
            element: e,
            node: i,
            x: x.map_or_else(Vec::new, |x| x.to_vec()),
            state: u.to_vec(),
            reason,
        }
    }

    /// The explicit step limit of a diffusion term with diffusivity
    /// $\lambda_v(\mathbf u_i) \ge 0$ (m²/s; the kinematic viscosity, or
    /// $\max(\mu/\rho, \gamma\mu/(\rho\,\mathrm{Pr}))$ for Navier–Stokes) at
    /// Courant number `cfl`, in the form of FLEXI's viscous limit (Krais et
    /// al., Comput. Math. Appl. 81 (2021) 186; `calctimestep.f90`, see
    /// `navier-stokes-and-shock-capturing.md` §1.6, where FLEXI's DFL scale
    /// times $\alpha_v(N)\,r_{RK}$ is the `cfl` here):
    /// $$\Delta t_v = \text{cfl}\,\frac{4}{(2N+1)^2\,\max_i \lambda_v(\mathbf u_i)\sum_d |\nabla\xi_d|_i^2},
    /// \qquad \nabla\xi_d = J\mathbf a^d / J,$$
    /// where `cfl` absorbs the method's stability factor. `f64::INFINITY`
    /// where every diffusivity is zero; errors for `cfl` not positive and
    /// finite, `u` of another length, or a negative or non-finite
    /// diffusivity (named with `t`, element, node and state).
    pub fn diffusive_dt<const NV: usize>(
        &self,
        u: &[[f64; NV]],
        t: f64,
        cfl: f64,
        diffusivity: impl Fn(&[f64; NV]) -> f64,
    ) -> Result<f64, DgError> {
        check_cfl(cfl)?;
        self.check_len("u", u.len())?;
        self.diffusive_dt_range(u, t, 0..u.len(), cfl, |i| Ok(diffusivity(&u[i])))
    }

    /// [`Self::diffusive_dt`] over the nodes `range` only (one element for
    /// local time stepping), with a fallible diffusivity of the node index
    /// whose error is named with the node. `u` has the space's length
    /// (checked by callers).
    pub(crate) fn diffusive_dt_range<const NV: usize>(
        &self,
        u: &[[f64; NV]],
        t: f64,
        range: std::ops::Range<usize>,
        cfl: f64,
        diffusivity: impl Fn(usize) -> Result<f64, crate::equations::StateError>,
    ) -> Result<f64, DgError> {
        let nn = self.tensor.len();
        let mut worst: f64 = 0.0;
        for i in range {
            let ui = &u[i];
            let nu = diffusivity(i).map_err(|e| self.state_error(t, i / nn, i % nn, ui, e.reason.to_string()))?;
            if !(nu >= 0.0 && nu.is_finite()) {
                return Err(self.state_error(t, i / nn, i % nn, ui, format!("diffusivity {nu:e} is not in [0, inf)")));
            }
            let ij = self.inv_jacobian[i];
            let g: f64 = self.geometry.metric[i].iter().map(|a| a.iter().map(|c| c * c).sum::<f64>()).sum();
            worst = worst.max(nu * g * ij * ij);
        }
        let p = 2.0 * self.ops.degree as f64 + 1.0;
        Ok(if worst > 0.0 { cfl * 4.0 / (p * p * worst) } else { f64::INFINITY })
    }

    /// [`DgError::InvalidState`] at the first node of element `e` (states
    /// `ue`) whose result in `out` is not finite, with `reason`; one
    /// branch-free pass, a search only on failure.
    #[inline(always)]
    pub(crate) fn check_finite_element<const NV: usize>(
        &self,
        t: f64,
        e: usize,
        ue: &[[f64; NV]],
        out: &[[f64; NV]],
        reason: &str,
    ) -> Result<(), DgError> {
        if !out.iter().flatten().fold(true, |ok, v| ok & (v.abs() <= f64::MAX))
            && let Some(i) = out.iter().position(|o| o.iter().any(|v| !v.is_finite()))
        {
            return Err(self.state_error(t, e, i, &ue[i], reason.into()));
        }
        Ok(())
    }

    /// Nodes, elements, degree, interior faces, boundary faces, tags and
    /// whether faces are interpolated: an
    /// operator built on one space checks that it is applied on one of the
    /// same shape (its tables index the operator's buffers).
    pub(crate) fn shape(&self) -> [usize; 7] {
        [
            self.n_nodes(),
            self.n_elements(),
            self.degree(),
            self.n_interior_faces(),
            self.n_boundary_faces(),
            self.boundary_tags().len(),
            self.traced as usize,
        ]
    }
}

/// A Courant number that is positive and finite.
pub(crate) fn check_cfl(cfl: f64) -> Result<(), DgError> {
    if cfl > 0.0 && cfl.is_finite() {
        Ok(())
    } else {
        Err(DgError::InvalidParameter { field: "cfl", reason: format!("{cfl} must be positive and finite") })
    }
}
