//! A semidiscretization: operators on one DG space, summed, as an ODE system.
//!
//! $$\frac{d\mathbf u}{dt} = \mathcal L_0(\mathbf u) + \sum_{k\ge 1}\mathcal L_k(\mathbf u),$$
//! with the first operator $\mathcal L_0$ (usually the
//! [`HyperbolicOperator`]) statically dispatched, so the kernel is inlined,
//! and further operators (viscous terms, artificial viscosity) boxed: they
//! are called once per right-hand side, not per node. The stable explicit
//! step is the smallest of the operators' ([`SpatialOperator::max_dt`]), and
//! stage limiters run after every Runge–Kutta stage through
//! [`OdeSystem::limit`].
//!
//! [`Dg`] is the hyperbolic semidiscretization, with constructors that build
//! the space and the operator in one call.

use super::{
    Accumulate, BoundaryConditions, DgError, DgParams, DgSpace, HyperbolicOperator, Parallelism, Source,
    SpatialOperator, StageLimiter, VolumeIntegral,
};
use crate::equations::ConservationLaw;
use crate::mesh::UnstructuredMesh;
use crate::ode::OdeSystem;
use crate::riemann::NumericalFlux;

/// Operators on a DG space, summed (see the module documentation).
pub struct Semidiscretization<const D: usize, const NV: usize, H> {
    space: DgSpace<D>,
    first: H,
    added: Vec<Box<dyn SpatialOperator<D, NV>>>,
    limiters: Vec<Box<dyn StageLimiter<D, NV>>>,
    rhs_calls: u64,
    /// One operator's element limits in [`Self::element_dt`].
    element_scratch: Vec<f64>,
}

/// The hyperbolic semidiscretization of a conservation law `L` with surface
/// flux `F` and volume integral `V`.
pub type Dg<const D: usize, const NV: usize, L, F, V> = Semidiscretization<D, NV, HyperbolicOperator<D, NV, L, F, V>>;

impl<const D: usize, const NV: usize, H: SpatialOperator<D, NV>> Semidiscretization<D, NV, H> {
    /// The semidiscretization with `first` as its first operator on `space`
    /// (the operator must have been built on this space).
    pub fn from_operator(space: DgSpace<D>, first: H) -> Self {
        Self { space, first, added: Vec::new(), limiters: Vec::new(), rhs_calls: 0, element_scratch: Vec::new() }
    }

    /// Adds an operator, evaluated after the ones before it.
    pub fn with_operator(mut self, op: impl SpatialOperator<D, NV> + 'static) -> Self {
        self.added.push(Box::new(op));
        self
    }

    /// Adds a stage limiter, applied after the ones before it.
    pub fn with_limiter(mut self, limiter: impl StageLimiter<D, NV> + 'static) -> Self {
        self.limiters.push(Box::new(limiter));
        self
    }

    /// The DG space.
    pub fn space(&self) -> &DgSpace<D> {
        &self.space
    }

    /// The first operator.
    pub fn first_operator(&self) -> &H {
        &self.first
    }

    /// Sets serial or parallel evaluation.
    pub fn set_parallelism(&mut self, p: Parallelism) {
        self.space.set_parallelism(p);
    }

    /// Number of right-hand-side evaluations so far.
    pub fn rhs_calls(&self) -> u64 {
        self.rhs_calls
    }

    /// Total number of nodes (degrees of freedom per variable).
    pub fn n_nodes(&self) -> usize {
        self.space.n_nodes()
    }

    /// The nodal interpolant of `f` on the space.
    pub fn project(&self, f: impl Fn(&[f64; D]) -> [f64; NV]) -> Vec<[f64; NV]> {
        self.space.project(f)
    }

    /// The space's fingerprint for `NV` variables ([`DgSpace::fingerprint`]).
    pub fn fingerprint(&self) -> u64 {
        self.space.fingerprint(NV)
    }

    /// Evaluates $d\mathbf u/dt$ at time `t` into `du` (same layout as `u`):
    /// the first operator writes, the others add. Returns
    /// [`DgError::SizeMismatch`] if `u` or `du` is not of this space, and the
    /// first failing operator's error.
    pub fn rhs(&mut self, u: &[[f64; NV]], t: f64, du: &mut [[f64; NV]]) -> Result<(), DgError> {
        self.space.check_len("u", u.len())?;
        self.space.check_len("du", du.len())?;
        self.rhs_calls += 1;
        self.first.apply(&self.space, u, t, du, Accumulate::Overwrite)?;
        for op in &mut self.added {
            op.apply(&self.space, u, t, du, Accumulate::Add)?;
        }
        Ok(())
    }

    /// Tells every operator that a time step starts from `u` at `t` and
    /// will evaluate `evaluations` right-hand sides
    /// ([`SpatialOperator::begin_step`]); the time integrators call it
    /// through [`OdeSystem::begin_step`]. Errors as the operators'.
    pub fn begin_step(&mut self, u: &[[f64; NV]], t: f64, evaluations: usize) -> Result<(), DgError> {
        self.space.check_len("u", u.len())?;
        self.first.begin_step(&self.space, u, t, evaluations)?;
        for op in &mut self.added {
            op.begin_step(&self.space, u, t, evaluations)?;
        }
        Ok(())
    }

    /// The largest stable explicit step at Courant number `cfl`: the smallest
    /// of the operators' limits (`f64::INFINITY` if none limits). This is the
    /// rule for terms of different kinds (a convective and a diffusive limit,
    /// each with its own `cfl` calibration); two operators of the same kind
    /// (two advection terms) add their rates, which the smallest limit does
    /// not see, so give such a sum one operator. Errors as
    /// the operators' ([`HyperbolicOperator`]: `cfl` not positive and
    /// finite, `u` of another length, an inadmissible state or a non-finite
    /// wave speed).
    pub fn max_dt(&self, u: &[[f64; NV]], t: f64, cfl: f64) -> Result<f64, DgError> {
        super::space::check_cfl(cfl)?;
        self.space.check_len("u", u.len())?;
        let mut dt = self.first.max_dt(&self.space, u, t, cfl)?;
        for op in &self.added {
            dt = dt.min(op.max_dt(&self.space, u, t, cfl)?);
        }
        Ok(dt)
    }

    /// The step limit of each element at Courant number `cfl` into `dt` (one
    /// per element): the smallest of the operators' element limits, for
    /// local time stepping ([`super::steady`]).
    pub fn element_dt(&mut self, u: &[[f64; NV]], t: f64, cfl: f64, dt: &mut [f64]) -> Result<(), DgError> {
        super::space::check_cfl(cfl)?;
        self.space.check_len("u", u.len())?;
        self.first.element_dt(&self.space, u, t, cfl, dt)?;
        let mut other = std::mem::take(&mut self.element_scratch);
        other.resize(dt.len(), 0.0);
        let mut r = Ok(());
        for op in &self.added {
            r = op.element_dt(&self.space, u, t, cfl, &mut other);
            if r.is_err() {
                break;
            }
            dt.iter_mut().zip(&other).for_each(|(d, o)| *d = d.min(*o));
        }
        self.element_scratch = other;
        r
    }

    /// Adds every operator's outward boundary flux of its last evaluation
    /// ([`SpatialOperator::add_boundary_flux`]) into `out`.
    pub(crate) fn add_boundary_flux(&self, out: &mut [[f64; NV]]) -> Result<(), DgError> {
        self.first.add_boundary_flux(&self.space, out)?;
        for op in &self.added {
            op.add_boundary_flux(&self.space, out)?;
        }
        Ok(())
    }

    /// Applies every stage limiter to `u` at time `t`, in order.
    pub fn limit(&mut self, u: &mut [[f64; NV]], t: f64) -> Result<(), DgError> {
        self.space.check_len("u", u.len())?;
        for l in &mut self.limiters {
            l.limit(&self.space, u, t)?;
        }
        Ok(())
    }
}

impl<const D: usize, const NV: usize, L, F, V> Dg<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    /// Builds the space of `mesh` at `params` and the hyperbolic operator on
    /// it. Every boundary tag of the mesh needs a condition in `bcs`.
    pub fn new(
        mesh: &UnstructuredMesh<D>,
        law: L,
        surface_flux: F,
        volume: V,
        bcs: BoundaryConditions<D, NV>,
        params: DgParams,
    ) -> Result<Self, DgError> {
        let space = DgSpace::new(mesh, params)?;
        let op = HyperbolicOperator::new(&space, law, surface_flux, volume, bcs)?;
        Ok(Self::from_operator(space, op))
    }

    /// Adds a source term $\mathbf s(\mathbf u, \mathbf x, t)$ to the hyperbolic operator.
    pub fn with_source(mut self, source: impl Source<D, NV> + 'static) -> Self {
        self.first = self.first.with_source(source);
        self
    }

    /// The conservation law.
    pub fn law(&self) -> &L {
        self.first.law()
    }

    /// Writes the solution `u` to the `.vtu` file `path` with the law's
    /// variable names ([`DgSpace::write_vtu`]).
    #[cfg(feature = "vtk")]
    pub fn write_vtu(
        &self,
        path: &std::path::Path,
        u: &[[f64; NV]],
        extra: &[crate::io::vtk::PointField],
    ) -> Result<(), crate::io::vtk::VtkError> {
        self.space.write_vtu(path, &self.law().variable_names(), u, extra)
    }
}

/// A semidiscretization is an ODE system on the flattened nodal state
/// (`u.as_flattened()`), so any integrator of [`crate::ode`] advances it.
impl<const D: usize, const NV: usize, H: SpatialOperator<D, NV>> OdeSystem for Semidiscretization<D, NV, H> {
    type Error = DgError;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), DgError> {
        let (u, du) = (nodal(self, y, "y")?, nodal_mut(self, dy, "dy")?);
        Semidiscretization::rhs(self, u, t, du)
    }

    fn begin_step(&mut self, t: f64, y: &[f64], evaluations: usize) -> Result<(), DgError> {
        let u = nodal(self, y, "y")?;
        Semidiscretization::begin_step(self, u, t, evaluations)
    }

    fn limit(&mut self, t: f64, y: &mut [f64]) -> Result<(), DgError> {
        if self.limiters.is_empty() {
            return Ok(());
        }
        let u = nodal_mut(self, y, "y")?;
        Semidiscretization::limit(self, u, t)
    }

    fn limits(&self) -> bool {
        !self.limiters.is_empty()
    }

    fn stable_step(&self, t: f64, y: &[f64]) -> Result<f64, DgError> {
        self.max_dt(nodal(self, y, "y")?, t, 1.0)
    }
    /// The space's parallelism: rayon (on a pool of more than one thread) lets
    /// the time integrators update the state in parallel chunks too.
    fn parallel(&self) -> bool {
        self.space.effective_parallelism() == super::Parallelism::Rayon
    }
}

/// `y` as nodal states, or [`DgError::SizeMismatch`].
fn nodal<'a, const D: usize, const NV: usize, H>(
    s: &Semidiscretization<D, NV, H>,
    y: &'a [f64],
    what: &'static str,
) -> Result<&'a [[f64; NV]], DgError> {
    let (u, rest) = y.as_chunks::<NV>();
    if rest.is_empty() {
        Ok(u)
    } else {
        Err(DgError::SizeMismatch { what, expected: s.space.n_nodes() * NV, got: y.len() })
    }
}

/// `y` as mutable nodal states, or [`DgError::SizeMismatch`].
fn nodal_mut<'a, const D: usize, const NV: usize, H>(
    s: &Semidiscretization<D, NV, H>,
    y: &'a mut [f64],
    what: &'static str,
) -> Result<&'a mut [[f64; NV]], DgError> {
    let expected = s.space.n_nodes() * NV;
    let got = y.len();
    let (u, rest) = y.as_chunks_mut::<NV>();
    if rest.is_empty() { Ok(u) } else { Err(DgError::SizeMismatch { what, expected, got }) }
}
