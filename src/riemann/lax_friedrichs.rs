//! Local Lax–Friedrichs (Rusanov) flux for the Euler equations with a choice
//! of wave-speed estimate:
//! $$\mathbf F^* = \tfrac12\big(\mathbf F(\mathbf u_L) + \mathbf F(\mathbf u_R)\big)\hat{\mathbf n}
//! \;-\; \tfrac12\lambda(\mathbf u_R - \mathbf u_L),$$
//! $\lambda$ from [`WaveSpeedEstimate::max_speed`]: with
//! [`WaveSpeedEstimate::GuermondPopov`] it is a guaranteed bound on the
//! Riemann fan, which makes the first-order scheme invariant-domain
//! preserving at CFL ≤ 1/2 (Guermond & Popov 2016, JCP 321:908). With
//! [`WaveSpeedEstimate::Naive`] it equals the generic [`Rusanov`](super::Rusanov).

use super::NumericalFlux;
use crate::equations::{ConservationLaw, Euler, WaveSpeedEstimate};
use crate::real::Real;

/// Local Lax–Friedrichs flux with a chosen wave-speed estimate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LocalLaxFriedrichs {
    /// The wave-speed estimate.
    pub speeds: WaveSpeedEstimate,
}

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for LocalLaxFriedrichs {
    #[inline(always)]
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (fl, fr) = (law.flux(ul, n), law.flux(ur, n));
        let lambda = self.speeds.max_speed(law, ul, ur, n);
        std::array::from_fn(|k| T::c(0.5) * (fl[k] + fr[k] - lambda * (ur[k] - ul[k])))
    }
}
