//! The Rusanov (local Lax–Friedrichs) flux
//! $$\mathbf F^* = \tfrac12\big(\mathbf F(\mathbf u_L) + \mathbf F(\mathbf u_R)\big)\hat{\mathbf n} -
//! \tfrac12 \lambda_{\max} (\mathbf u_R - \mathbf u_L),\quad
//! \lambda_{\max} = \max\big(\lambda(\mathbf u_L), \lambda(\mathbf u_R)\big),$$
//! with the equation's own largest wave speed along $\hat{\mathbf n}$.
//!
//! Reference: V. V. Rusanov, *The calculation of the interaction of
//! non-stationary shock waves with barriers*, Zh. Vychisl. Mat. Mat. Fiz. 1
//! (1961) 267–279.

use super::NumericalFlux;
use crate::equations::ConservationLaw;
use crate::real::Real;

/// Local Lax–Friedrichs flux.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rusanov;

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> NumericalFlux<D, NV, L> for Rusanov {
    const RUSANOV_FORM: bool = true;

    #[inline(always)]
    fn flux<T: Real>(&self, law: &L, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (fl, fr) = (law.flux(ul, n), law.flux(ur, n));
        let lambda = law.max_wave_speed(ul, n).max(law.max_wave_speed(ur, n));
        std::array::from_fn(|k| T::c(0.5) * (fl[k] + fr[k] - lambda * (ur[k] - ul[k])))
    }
}
