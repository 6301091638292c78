//! The HLL flux (Harten, Lax & van Leer, SIAM Rev. 25 (1983) 35) with a
//! chosen wave-speed estimate $S_L \le S_R$:
//! $$\mathbf F^* = \begin{cases}\mathbf F_L, & 0 \le S_L,\\
//! \dfrac{S_R\mathbf F_L - S_L\mathbf F_R + S_L S_R(\mathbf u_R - \mathbf u_L)}{S_R - S_L}, & S_L < 0 < S_R,\\
//! \mathbf F_R, & S_R \le 0,\end{cases}\qquad \mathbf F_K = \mathbf F(\mathbf u_K)\hat{\mathbf n}.$$
//! Upwind for supersonic states (when the estimate's bounds have one sign).
//! With Einfeldt's speeds it is [`Hlle`](super::Hlle).

use super::NumericalFlux;
use crate::equations::{ConservationLaw, Euler, WaveSpeedEstimate};
use crate::real::Real;

/// HLL flux with a chosen wave-speed estimate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Hll {
    /// The wave-speed estimate.
    pub speeds: WaveSpeedEstimate,
}

/// The HLL flux for the bounds `(sl, sr)`.
#[inline(always)]
pub(crate) fn hll_flux<T: Real, const NV: usize>(
    fl: &[T; NV],
    fr: &[T; NV],
    ul: &[T; NV],
    ur: &[T; NV],
    sl: T,
    sr: T,
) -> [T; NV] {
    if sl >= T::zero() {
        *fl
    } else if sr <= T::zero() {
        *fr
    } else {
        let inv = T::one() / (sr - sl);
        std::array::from_fn(|k| (sr * fl[k] - sl * fr[k] + sl * sr * (ur[k] - ul[k])) * inv)
    }
}

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for Hll {
    #[inline(always)]
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (sl, sr) = self.speeds.bounds(law, ul, ur, n);
        hll_flux(&law.flux(ul, n), &law.flux(ur, n), ul, ur, sl, sr)
    }
}
