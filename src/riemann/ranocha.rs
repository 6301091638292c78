//! Ranocha's entropy-conservative and kinetic-energy-preserving two-point
//! flux for the Euler equations (Ranocha, *Comparison of some entropy
//! conservative numerical fluxes for the Euler equations*, J. Sci. Comput. 76
//! (2018) 216; Ranocha, Commun. Appl. Math. Comput. 1 (2020)), with
//! $\{\cdot\}$ the arithmetic and $\{\cdot\}_{\ln}$ the logarithmic mean:
//! $$F_\rho = \{\rho\}_{\ln}\{v_n\},\quad
//! \mathbf F_{\rho\mathbf v} = F_\rho\{\mathbf v\} + \{p\}\mathbf n,\quad
//! F_{\rho E} = F_\rho\Big(\tfrac12\mathbf v_L\cdot\mathbf v_R + \frac{1}{(\gamma-1)\{\rho/p\}_{\ln}}\Big)
//! \;+\; \tfrac12(p_L v_{n,R} + p_R v_{n,L}),$$
//! along a normal of any length. It conserves the entropy
//! $S = -\rho s/(\gamma - 1)$: $(\mathbf w_R - \mathbf w_L)\cdot\mathbf F = \psi_R - \psi_L$,
//! $\psi = \rho v_n$ (tested as a property), and kinetic energy, and preserves
//! pressure equilibria. For the split-form (flux-differencing) volume
//! integral, with a dissipative surface flux (HLLC, HLLE, LLF).
//!
//! The logarithmic mean $\{a\}_{\ln} = (a - b)/(\ln a - \ln b)$ is evaluated
//! stably: for $f^2 = ((a - b)/(a + b))^2 < 10^{-4}$ by the series
//! $(a + b)/(2 + \tfrac23 f^2 + \tfrac25 f^4 + \tfrac27 f^6)$ (error $O(f^8)$; Ismail &
//! Roe, JCP 228 (2009) 5410, improved as in Ranocha 2018).

use super::{NumericalFlux, VolumeFlux};
use crate::equations::{Euler, dot};
use crate::real::Real;

/// Ranocha's entropy-conservative, kinetic-energy-preserving flux.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ranocha;

/// The logarithmic mean of two positive numbers.
#[inline(always)]
pub fn ln_mean<T: Real>(a: T, b: T) -> T {
    let f2 = (a * (a - T::c(2.0) * b) + b * b) / (a * (a + T::c(2.0) * b) + b * b);
    if f2.value() < 1e-4 {
        (a + b) / (T::c(2.0) + f2 * (T::c(2.0 / 3.0) + f2 * (T::c(0.4) + f2 * T::c(2.0 / 7.0))))
    } else {
        (b - a) / (b / a).ln()
    }
}

impl<const D: usize, const NV: usize> VolumeFlux<D, NV, Euler<D>> for Ranocha {
    #[inline(always)]
    fn two_point<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (wl, wr) = (law.primitive_unchecked(ul), law.primitive_unchecked(ur));
        let (vl, vr) = (dot(&wl.velocity, n), dot(&wr.velocity, n));
        let half = T::c(0.5);
        let rho_mean = ln_mean(wl.density, wr.density);
        let inv_beta_mean = wl.pressure * wr.pressure / ln_mean(wl.density * wr.pressure, wr.density * wl.pressure);
        let f_rho = rho_mean * half * (vl + vr);
        let p_avg = half * (wl.pressure + wr.pressure);
        let v_dot = half * dot(&wl.velocity, &wr.velocity);
        std::array::from_fn(|k| {
            if k == 0 {
                f_rho
            } else if k <= D {
                f_rho * half * (wl.velocity[k - 1] + wr.velocity[k - 1]) + p_avg * n[k - 1]
            } else {
                f_rho * (v_dot + inv_beta_mean / T::c(law.gamma() - 1.0)) + half * (wl.pressure * vr + wr.pressure * vl)
            }
        })
    }
}

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for Ranocha {
    #[inline(always)]
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        self.two_point(law, ul, ur, n)
    }
}
