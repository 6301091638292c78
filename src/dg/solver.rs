//! The DGSEM solver: setup, projection, time-step estimate.

use super::{BoundaryCondition, BoundaryConditions, DgError, DgOperators, Source, VolumeIntegral};
use crate::basis::TensorIndex;
use crate::equations::ConservationLaw;
use crate::mesh::{FaceLink, MeshGeometry, UnstructuredMesh};
use crate::riemann::NumericalFlux;
use serde::{Deserialize, Serialize};

/// How the right-hand side is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Parallelism {
    /// One thread.
    Serial,
    /// Elements and faces in parallel on the current rayon pool.
    #[default]
    Rayon,
}

/// Settings of a DG discretisation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DgParams {
    /// Polynomial degree $N$ (0 to [`super::MAX_DEGREE`]; 0 is first-order finite volume).
    pub degree: usize,
    /// Serial or parallel evaluation.
    pub parallelism: Parallelism,
}

impl Default for DgParams {
    fn default() -> Self {
        Self { degree: 3, parallelism: Parallelism::Rayon }
    }
}

/// A DGSEM discretisation of a conservation law `L` with surface flux `F`
/// and volume integral `V` on an [`UnstructuredMesh`].
///
/// The solution is stored node by node, element-major: `u[e * nodes_per_element + i]`.
pub struct Dg<const D: usize, const NV: usize, L, F, V> {
    pub(super) law: L,
    pub(super) surface_flux: F,
    pub(super) volume: V,
    pub(super) ops: DgOperators,
    pub(super) tensor: TensorIndex<D>,
    pub(super) geometry: MeshGeometry<D>,
    pub(super) inv_jacobian: Vec<f64>,
    pub(super) n_elements: usize,
    pub(super) n_interior: usize,
    /// Per interior face: (element, face-node volume offsets) of both sides,
    /// flattened: `face_nodes[(2 * i + s) * fl + k]` is the volume node index
    /// (global) of face node `k` (side-0 ordering) on side `s`.
    pub(super) face_nodes: Vec<u32>,
    /// Per boundary face node: global volume node index.
    pub(super) boundary_nodes: Vec<u32>,
    pub(super) boundary_tag: Vec<u32>,
    /// Per element and local face, per face node (element ordering): index into
    /// `face_flux`, and the sign of the stored flux as seen from outside.
    pub(super) gather: Vec<u32>,
    pub(super) gather_sign: Vec<f64>,
    /// Per local face, per face node: element-local volume node index.
    pub(super) local_face_nodes: Vec<u32>,
    pub(super) bcs: Vec<Box<dyn BoundaryCondition<D, NV>>>,
    pub(super) source: Option<Box<dyn Source<D, NV>>>,
    pub(super) face_flux: Vec<[f64; NV]>,
    pub(super) parallelism: Parallelism,
    pub(super) rhs_calls: u64,
}

impl<const D: usize, const NV: usize, L, F, V> Dg<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    /// Sets up the discretisation. Every boundary tag of the mesh needs a
    /// condition in `bcs`.
    pub fn new(
        mesh: &UnstructuredMesh<D>,
        law: L,
        surface_flux: F,
        volume: V,
        bcs: BoundaryConditions<D, NV>,
        params: DgParams,
    ) -> Result<Self, DgError> {
        let ops = DgOperators::new(params.degree)?;
        let n = ops.n();
        let tensor = TensorIndex::<D>::new(n);
        let geometry = MeshGeometry::new(mesh, &ops.nodes, &ops.d)?;
        let bcs = bcs.resolve(mesh)?;
        let (nn, fl) = (tensor.len(), tensor.face_len());
        let n_elements = mesh.n_elements();
        let faces = mesh.interior_faces();
        let n_interior = faces.len();
        let local_face_node = |f: usize, k: usize| tensor.face_to_volume(f / 2, f % 2, k);
        let mut face_nodes = vec![0u32; 2 * n_interior * fl];
        for (i, fc) in faces.iter().enumerate() {
            for k in 0..fl {
                let k1 = fc.orientation.map_node(k, n, D - 1);
                face_nodes[2 * i * fl + k] = (fc.elements[0] * nn + local_face_node(fc.local[0], k)) as u32;
                face_nodes[(2 * i + 1) * fl + k] = (fc.elements[1] * nn + local_face_node(fc.local[1], k1)) as u32;
            }
        }
        let bfaces = mesh.boundary_faces();
        let mut boundary_nodes = Vec::with_capacity(bfaces.len() * fl);
        for bf in bfaces {
            for k in 0..fl {
                boundary_nodes.push((bf.element * nn + local_face_node(bf.local, k)) as u32);
            }
        }
        let boundary_tag = bfaces.iter().map(|b| b.tag as u32).collect();
        let mut gather = vec![0u32; n_elements * 2 * D * fl];
        let mut gather_sign = vec![1.0; n_elements * 2 * D];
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
        let face_flux = vec![[0.0; NV]; (n_interior + bfaces.len()) * fl];
        Ok(Self {
            law,
            surface_flux,
            volume,
            ops,
            tensor,
            geometry,
            inv_jacobian,
            n_elements,
            n_interior,
            face_nodes,
            boundary_nodes,
            boundary_tag,
            gather,
            gather_sign,
            local_face_nodes,
            bcs,
            source: None,
            face_flux,
            parallelism: params.parallelism,
            rhs_calls: 0,
        })
    }

    /// Adds a source term $\mathbf s(\mathbf u, \mathbf x, t)$.
    pub fn with_source(mut self, source: impl Source<D, NV> + 'static) -> Self {
        self.source = Some(Box::new(source));
        self
    }

    /// Sets serial or parallel evaluation.
    pub fn set_parallelism(&mut self, p: Parallelism) {
        self.parallelism = p;
    }

    /// The conservation law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The reference operators.
    pub fn operators(&self) -> &DgOperators {
        &self.ops
    }

    /// The geometry at the solution nodes.
    pub fn geometry(&self) -> &MeshGeometry<D> {
        &self.geometry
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

    /// Total number of nodes (degrees of freedom per variable).
    pub fn n_nodes(&self) -> usize {
        self.n_elements * self.tensor.len()
    }

    /// Number of right-hand-side evaluations so far.
    pub fn rhs_calls(&self) -> u64 {
        self.rhs_calls
    }

    /// Physical coordinates of every node.
    pub fn node_coordinates(&self) -> &[[f64; D]] {
        &self.geometry.x
    }

    /// A fingerprint of the discretisation (dimension, variables, degree,
    /// element count and every node coordinate, FNV-1a hashed): a checkpoint
    /// written by one discretisation is refused by another
    /// ([`crate::io::checkpoint::Checkpoint::expect`]).
    pub fn fingerprint(&self) -> u64 {
        use crate::io::checkpoint::{FNV_OFFSET, fnv1a};
        let mut h = FNV_OFFSET;
        for v in [D as u64, NV as u64, self.ops.degree as u64, self.n_elements as u64] {
            h = fnv1a(h, &v.to_le_bytes());
        }
        self.geometry.x.iter().flatten().fold(h, |h, c| fnv1a(h, &c.to_le_bytes()))
    }

    /// The nodal interpolant of `f`.
    pub fn project(&self, f: impl Fn(&[f64; D]) -> [f64; NV]) -> Vec<[f64; NV]> {
        self.geometry.x.iter().map(f).collect()
    }

    /// A slice of this discretisation's length, or [`DgError::SizeMismatch`].
    pub(crate) fn check_len(&self, what: &'static str, got: usize) -> Result<(), DgError> {
        let expected = self.n_nodes();
        if got == expected { Ok(()) } else { Err(DgError::SizeMismatch { what, expected, got }) }
    }

    /// The largest stable time step for explicit Runge–Kutta at Courant number
    /// `cfl` for the solution `u` at time `t`:
    /// $\Delta t = \text{cfl}\cdot 2 / \big((N+1)\max_i \sum_d \lambda(\mathbf u_i, J\mathbf a^d_i)/J_i\big)$.
    ///
    /// Errors: `cfl` not positive and finite, `u` of another length, an
    /// inadmissible state (the first in element order, named with `t`) or a
    /// non-finite wave speed. Where every wave speed is zero (e.g. advection
    /// at zero velocity) no step is limited and the result is `f64::INFINITY`.
    pub fn max_dt(&self, u: &[[f64; NV]], t: f64, cfl: f64) -> Result<f64, DgError> {
        if !(cfl > 0.0 && cfl.is_finite()) {
            return Err(DgError::InvalidParameter {
                field: "cfl",
                reason: format!("{cfl} must be positive and finite"),
            });
        }
        self.check_len("u", u.len())?;
        let nn = self.tensor.len();
        let mut worst: f64 = 0.0;
        for (i, ui) in u.iter().enumerate() {
            if let Err(err) = self.law.check_state(ui) {
                return Err(self.state_error(t, i / nn, i % nn, ui, err.reason.to_string()));
            }
            let mut s = 0.0;
            for d in 0..D {
                s += self.law.max_wave_speed(ui, &self.geometry.metric[i][d]);
            }
            let rate = s * self.inv_jacobian[i];
            if !rate.is_finite() {
                return Err(self.state_error(t, i / nn, i % nn, ui, format!("non-finite wave speed ({s:e})")));
            }
            worst = worst.max(rate);
        }
        Ok(if worst > 0.0 { cfl * 2.0 / (self.ops.n() as f64 * worst) } else { f64::INFINITY })
    }
}

/// A DG discretisation is an ODE system on the flattened nodal state
/// (`u.as_flattened()`), so any integrator of [`crate::ode`] advances it.
impl<const D: usize, const NV: usize, L, F, V> crate::ode::OdeSystem for Dg<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    type Error = DgError;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DgError> {
        let (u, ru) = y.as_chunks::<NV>();
        let (du, rdu) = dy.as_chunks_mut::<NV>();
        if !ru.is_empty() || !rdu.is_empty() {
            let what = if ru.is_empty() { "dy" } else { "y" };
            let got = if ru.is_empty() { dy.len() } else { y.len() };
            return Err(DgError::SizeMismatch { what, expected: self.n_nodes() * NV, got });
        }
        Dg::rhs(self, u, t, du)
    }
}
