//! Spatial operators and stage limiters: the pieces a [`super::Semidiscretization`] sums.
//!
//! A semidiscretization of $\partial_t\mathbf u = \sum_k \mathcal L_k(\mathbf u)$
//! evaluates its operators in order on one [`DgSpace`]: the first writes
//! $d\mathbf u/dt$, each further one adds its term. The hyperbolic operator
//! ([`super::HyperbolicOperator`]) is the first; a viscous operator or an
//! artificial-viscosity term is an added one. Each operator states its own
//! explicit step limit ([`SpatialOperator::max_dt`]), the semidiscretization
//! takes the smallest. A [`StageLimiter`] runs on every Runge–Kutta stage
//! state and step result (a positivity limiter), and may fail.

use super::{DgError, DgSpace};

/// Whether an operator writes or adds its term of $d\mathbf u/dt$.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Accumulate {
    /// Overwrite `du` (the first operator).
    Overwrite,
    /// Add to `du` (every further operator).
    Add,
}

/// A term $\mathcal L(\mathbf u)$ of the semidiscretization on a DG space.
pub trait SpatialOperator<const D: usize, const NV: usize>: Send {
    /// Writes or adds (`mode`) $\mathcal L(\mathbf u)$ at time `t` into `du`;
    /// `u` and `du` have the space's length (the semidiscretization checks).
    /// An error names the time, element, node and state where it can.
    fn apply(
        &mut self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
        mode: Accumulate,
    ) -> Result<(), DgError>;

    /// A time step starts from `u` at `t` and will evaluate the next
    /// `evaluations` [`apply`](Self::apply) calls (called once per step by
    /// the semidiscretization's time integrators). Default: nothing.
    fn begin_step(
        &mut self,
        _space: &DgSpace<D>,
        _u: &[[f64; NV]],
        _t: f64,
        _evaluations: usize,
    ) -> Result<(), DgError> {
        Ok(())
    }

    /// The largest stable explicit step of this operator alone at Courant
    /// number `cfl` (default: no limit, `f64::INFINITY`, after checking that
    /// `cfl` is positive and finite).
    fn max_dt(&self, _space: &DgSpace<D>, _u: &[[f64; NV]], _t: f64, cfl: f64) -> Result<f64, DgError> {
        super::space::check_cfl(cfl)?;
        Ok(f64::INFINITY)
    }

    /// The step limit of each element alone at Courant number `cfl` into
    /// `dt` (one per element), for local time stepping. Default: the global
    /// [`max_dt`](Self::max_dt) everywhere (always safe, no local gain); an
    /// error if `dt` has another length than the space's element count.
    fn element_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64, dt: &mut [f64]) -> Result<(), DgError> {
        space.check_elements("dt", dt.len())?;
        let global = self.max_dt(space, u, t, cfl)?;
        dt.iter_mut().for_each(|d| *d = global);
        Ok(())
    }

    /// Adds this operator's outward flux of the conserved variables at every
    /// boundary face node, from its last [`apply`](Self::apply), scaled by the
    /// surface Jacobian, into `out` (`out[b * nodes_per_face + k]` for
    /// boundary face `b`, face node `k`; the space's
    /// `n_boundary_faces() * nodes_per_face()` entries). "Outward" means the
    /// term removes $\oint \mathbf G\,dA$ from the domain: the numerical
    /// flux $\mathbf F^*\cdot\mathbf n$ for a hyperbolic operator,
    /// $-(\mathbf F^v\cdot\mathbf n)^*$ for a viscous one; the
    /// semidiscretization sums them into [`crate::dg::diagnostics::BoundaryFluxes`].
    /// An error if `out` has another length.
    ///
    /// Default: nothing, which is right only for an operator without boundary
    /// terms (a source, a volume-only term). **An operator with boundary terms
    /// must override it**, or the boundary fluxes miss its part and no longer
    /// balance the change of the totals.
    fn add_boundary_flux(&self, space: &DgSpace<D>, out: &mut [[f64; NV]]) -> Result<(), DgError> {
        space.check_boundary_len(out.len())
    }
}

/// A limiter applied to every Runge–Kutta stage state and step result.
pub trait StageLimiter<const D: usize, const NV: usize>: Send {
    /// Limits the solution `u` at time `t` in place; an error (a state no
    /// limiter can repair) stops the integration.
    fn limit(&mut self, space: &DgSpace<D>, u: &mut [[f64; NV]], t: f64) -> Result<(), DgError>;
}

impl<const D: usize, const NV: usize, F> StageLimiter<D, NV> for F
where
    F: FnMut(&DgSpace<D>, &mut [[f64; NV]], f64) -> Result<(), DgError> + Send,
{
    fn limit(&mut self, space: &DgSpace<D>, u: &mut [[f64; NV]], t: f64) -> Result<(), DgError> {
        self(space, u, t)
    }
}
