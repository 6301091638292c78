//! The HLLE flux: HLL with Einfeldt's Roe-averaged speeds
//! $S_L = \min(v_L - a_L, \tilde v - \tilde a)$, $S_R = \max(v_R + a_R, \tilde v + \tilde a)$
//! (Einfeldt, SIAM J. Numer. Anal. 25 (1988) 294). Positively conservative:
//! the first-order update keeps density and pressure positive under the CFL
//! condition (Einfeldt, Munz, Roe & Sjögreen, JCP 92 (1991) 273), so it passes
//! the 123 problem where Roe fails.

use super::NumericalFlux;
use super::hll::hll_flux;
use crate::equations::{ConservationLaw, Euler, WaveSpeedEstimate};
use crate::real::Real;

/// HLLE flux.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Hlle;

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for Hlle {
    #[inline(always)]
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (sl, sr) = WaveSpeedEstimate::Einfeldt.bounds(law, ul, ur, n);
        hll_flux(&law.flux(ul, n), &law.flux(ur, n), ul, ur, sl, sr)
    }
}
