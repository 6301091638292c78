//! Systems of conservation laws
//! $$\partial_t \mathbf u + \nabla\cdot\mathbf F(\mathbf u) = \mathbf s,
//! \qquad \mathbf u \in \mathbb R^{NV},\ \mathbf x \in \mathbb R^D.$$
//!
//! An equation is a small value type implementing [`ConservationLaw<D, NV>`];
//! stable Rust cannot compute `D + 2` in a type, so the number of variables is
//! a second const parameter, checked at compile time. Its pointwise functions
//! are generic over [`Real`], so the same code runs in `f64`, `f32` and dual
//! numbers (the manufactured-solution source terms in [`crate::verify`]
//! differentiate these very flux functions).
//!
//! To add an equation: implement [`ConservationLaw`] (flux along a normal,
//! largest wave speed along a normal, state check), then pick a numerical
//! flux from [`crate::riemann`] that supports it.

mod advection;
mod burgers;
mod diffusive;
pub(crate) mod euler;
mod navier_stokes;

pub use advection::LinearAdvection;
pub use burgers::Burgers;
pub use diffusive::{AdvectionDiffusion, DiffusiveLaw, normal_viscous_flux};
pub use euler::{Euler, Primitive, RoeAverage, WaveSpeedEstimate, guermond_popov_max_speed, tangents};
pub use navier_stokes::NavierStokes;

use crate::real::Real;
use thiserror::Error;

/// A state that an equation cannot accept.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("inadmissible state {state:?}: {reason}")]
pub struct StateError {
    /// The conservative state (values as `f64`).
    pub state: Vec<f64>,
    /// What is wrong with it.
    pub reason: &'static str,
}

/// A conservation law in `D` dimensions with `NV` conserved variables.
pub trait ConservationLaw<const D: usize, const NV: usize>: Clone + Send + Sync {
    /// Compile-time check of the dimension; evaluate it in constructors.
    const DIM_OK: () = assert!(D >= 1 && D <= 3, "dimension must be 1, 2 or 3");

    /// Names of the conserved variables, for output.
    fn variable_names(&self) -> [&'static str; NV];

    /// The flux along a (not necessarily unit) vector, $\mathbf F(\mathbf u)\,\mathbf n$.
    fn flux<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> [T; NV];

    /// The largest characteristic speed along `normal`, $\max_k |\lambda_k(\mathbf u, \mathbf n)|$
    /// (scales with $|\mathbf n|$).
    fn max_wave_speed<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> T;

    /// A velocity $\mathbf v$ and a speed $c$ with
    /// [`max_wave_speed`](Self::max_wave_speed)$(\mathbf u, \mathbf n) = |\mathbf v\cdot\mathbf n| + c\,|\mathbf n|$
    /// for every $\mathbf n$ (to round-off), if the law's largest wave
    /// speed has that form: kernels that need it along several directions
    /// then pay one evaluation per node. Default `None` (kernels call
    /// `max_wave_speed` per direction); Euler and Navier–Stokes give the
    /// flow velocity and the sound speed.
    #[inline(always)]
    fn wave_speed_parts<T: Real>(&self, _u: &[T; NV]) -> Option<([T; D], T)> {
        None
    }

    /// Whether the state is admissible (finite by default; Euler adds
    /// positivity of density and pressure).
    fn check_state<T: Real>(&self, u: &[T; NV]) -> Result<(), StateError> {
        if u.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(StateError { state: u.iter().map(|v| v.value()).collect(), reason: "non-finite value" })
        }
    }

    /// The contravariant fluxes $\tilde{\mathbf F}^d = \mathbf F(\mathbf u)\,\mathbf m_d$
    /// along each of `D` vectors $\mathbf m_d$ = `metric[d]` (the scaled
    /// contravariant vectors $J\mathbf a^d$ of the DG volume term). The
    /// default calls [`Self::flux`] `D` times; laws whose flux shares work
    /// across directions (the Euler pressure) override it.
    #[inline(always)]
    fn flux_contravariant<T: Real>(&self, u: &[T; NV], metric: &[[T; D]; D]) -> [[T; NV]; D] {
        std::array::from_fn(|d| self.flux(u, &metric[d]))
    }

    /// The Cartesian flux components $\mathbf F_d(\mathbf u)$.
    fn flux_cartesian<T: Real>(&self, u: &[T; NV]) -> [[T; NV]; D] {
        std::array::from_fn(|d| {
            let e: [T; D] = std::array::from_fn(|k| if k == d { T::one() } else { T::zero() });
            self.flux(u, &e)
        })
    }
}

/// A scalar conservation law, which also knows its characteristic speed.
pub trait ScalarLaw<const D: usize>: ConservationLaw<D, 1> {
    /// $f'(u)\cdot\mathbf n$.
    fn characteristic_speed<T: Real>(&self, u: T, normal: &[T; D]) -> T;
}

/// $\mathbf a \cdot \mathbf b$.
#[inline(always)]
pub fn dot<T: Real, const D: usize>(a: &[T; D], b: &[T; D]) -> T {
    let mut s = a[0] * b[0];
    for d in 1..D {
        s += a[d] * b[d];
    }
    s
}
