//! Numerical fluxes.
//!
//! * [`NumericalFlux`]: the interface flux $\mathbf F^*(\mathbf u_L, \mathbf
//!   u_R, \hat{\mathbf n})$ along a **unit** normal, consistent
//!   ($\mathbf F^*(\mathbf u, \mathbf u, \hat{\mathbf n}) = \mathbf F(\mathbf u)
//!   \hat{\mathbf n}$) and conservative ($\mathbf F^*(\mathbf u_L, \mathbf u_R,
//!   \hat{\mathbf n}) = -\mathbf F^*(\mathbf u_R, \mathbf u_L, -\hat{\mathbf n})$).
//! * [`VolumeFlux`]: a symmetric two-point flux $\mathbf F^\#(\mathbf u_i,
//!   \mathbf u_m, \mathbf n)$ along a vector of any length (an averaged metric
//!   term) for the flux-differencing (split-form) volume integral.
//!
//! For any law: [`Central`], [`Rusanov`] (local Lax–Friedrichs with the law's
//! own wave speed). Scalar laws: [`Upwind`] (Murman–Roe) and
//! [`BurgersEntropyConservative`]. The Euler equations: [`LocalLaxFriedrichs`]
//! (choice of wave-speed estimate, the guaranteed Guermond–Popov bound among
//! them), [`Hll`], [`Hlle`], [`Hllc`], [`Roe`] (scale-invariant Harten–Hyman
//! fix), [`ExactGodunov`] (on [`ExactRiemannSolver`], Toro ch. 4) and
//! [`Ranocha`] (entropy-conservative, kinetic-energy-preserving two-point flux).
//! Which to pick when: `docs/theory/riemann.md`.

mod central;
mod entropy_conservative;
mod godunov;
mod hll;
mod hllc;
mod hlle;
mod lax_friedrichs;
mod ranocha;
mod roe;
mod rusanov;
mod upwind;

/// The exact Riemann solver lives with the Euler equations (it is their exact
/// solution, and the Guermond–Popov wave-speed bound needs it); re-exported here.
pub use crate::equations::euler::{ExactRiemannSolver, RiemannError, RiemannSolution, RiemannState, StarState, Wave};
pub use central::Central;
pub use entropy_conservative::BurgersEntropyConservative;
pub use godunov::ExactGodunov;
pub use hll::Hll;
pub use hllc::Hllc;
pub use hlle::Hlle;
pub use lax_friedrichs::LocalLaxFriedrichs;
pub use ranocha::{Ranocha, ln_mean};
pub use roe::Roe;
pub use rusanov::Rusanov;
pub use upwind::Upwind;

use crate::equations::ConservationLaw;
use crate::real::Real;

/// An interface flux along a unit normal.
pub trait NumericalFlux<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// $\mathbf F^*(\mathbf u_L, \mathbf u_R, \hat{\mathbf n})$; `normal` has unit length and points from L to R.
    fn flux<T: Real>(&self, law: &L, ul: &[T; NV], ur: &[T; NV], normal: &[T; D]) -> [T; NV];

    /// Whether the flux is exactly Rusanov's,
    /// $\tfrac12(\mathbf F(\mathbf u_L) + \mathbf F(\mathbf u_R))\hat{\mathbf n} -
    /// \tfrac12\max(\lambda_L, \lambda_R)(\mathbf u_R - \mathbf u_L)$ with
    /// $\lambda$ the law's own [`ConservationLaw::max_wave_speed`]. Then the
    /// subcell finite volume of [`crate::dg::shock_capturing::SubcellBlending`]
    /// on an affine element splits into nodal fluxes and nodal wave speeds
    /// and runs fused with the weak form. Default `false`; an implementor
    /// that sets it `true` for any other flux gets a wrong scheme.
    const RUSANOV_FORM: bool = false;
}

/// A symmetric, consistent two-point volume flux.
pub trait VolumeFlux<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// $\mathbf F^\#(\mathbf u_i, \mathbf u_m, \mathbf n)$ along `normal` (any length).
    fn two_point<T: Real>(&self, law: &L, ui: &[T; NV], um: &[T; NV], normal: &[T; D]) -> [T; NV];
}
