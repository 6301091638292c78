//! Wave-speed estimates for the approximate Riemann solvers of the Euler
//! equations along a unit normal (states assumed admissible).
//!
//! * `Naive`: $\pm\max(|v_{n,L}| + a_L, |v_{n,R}| + a_R)$, the usual local
//!   Lax–Friedrichs speed.
//! * `Davis` (Davis 1988): $S_L = \min(v_L - a_L, v_R - a_R)$,
//!   $S_R = \max(v_L + a_L, v_R + a_R)$.
//! * `Einfeldt` (Einfeldt 1988, SINUM 25:294; Einfeldt, Munz, Roe &
//!   Sjögreen 1991, JCP 92:273): $S_L = \min(v_L - a_L, \tilde v - \tilde a)$,
//!   $S_R = \max(v_R + a_R, \tilde v + \tilde a)$ with Roe averages; with these
//!   speeds HLL is positively conservative.
//! * `GuermondPopov` (Guermond & Popov 2016, JCP 321:908, eqs. 3.7–3.9 and
//!   4.3): the guaranteed bounds $\lambda_1^-(\hat p) = v_L - a_L\sqrt{1 +
//!   \frac{\gamma+1}{2\gamma}(\hat p/p_L - 1)_+}$ and $\lambda_3^+(\hat p) = v_R +
//!   a_R\sqrt{1 + \frac{\gamma+1}{2\gamma}(\hat p/p_R - 1)_+}$ evaluated at an
//!   upper bound $\hat p \ge p^*$ of the star pressure: for $1 < \gamma \le 5/3$
//!   the two-rarefaction pressure
//!   $\hat p = \Big(\frac{(a_L + a_R - \frac{\gamma-1}{2}(v_R - v_L))_+}
//!   {a_L p_L^{-z} + a_R p_R^{-z}}\Big)^{1/z}$, $z = \frac{\gamma - 1}{2\gamma}$,
//!   which bounds $p^*$ from above there (their §4; tested against the exact
//!   solver for γ = 1.1, 1.4, 5/3 and 2 in `tests/euler/fluxes.rs`); for $\gamma > 5/3$
//!   the exact star pressure (Newton, relative tolerance 1e-14) times
//!   $1 + 10^{-12}$.

use super::{Euler, dot};
use crate::real::Real;

/// How an approximate Riemann solver bounds the wave fan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum WaveSpeedEstimate {
    /// $\pm\max(|v_n| + a)$ over both sides.
    #[default]
    Naive,
    /// Davis (1988).
    Davis,
    /// Einfeldt (1988), Roe-averaged.
    Einfeldt,
    /// Guermond & Popov (2016), a guaranteed upper bound.
    GuermondPopov,
}

impl std::fmt::Display for WaveSpeedEstimate {
    /// `naive`, `Davis`, `Einfeldt`, `Guermond-Popov`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            WaveSpeedEstimate::Naive => "naive",
            WaveSpeedEstimate::Davis => "Davis",
            WaveSpeedEstimate::Einfeldt => "Einfeldt",
            WaveSpeedEstimate::GuermondPopov => "Guermond-Popov",
        })
    }
}

/// Everything a flux needs of one state along a normal, computed once.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SideState<T, const D: usize> {
    pub rho: T,
    pub v: [T; D],
    pub vn: T,
    pub p: T,
    pub a: T,
    /// Total enthalpy $H = (\rho E + p)/\rho$.
    pub h: T,
}

impl<const D: usize> Euler<D> {
    /// The side state of `u` along `n` (one division, one square root).
    #[inline(always)]
    pub(crate) fn side_state<T: Real, const NV: usize>(&self, u: &[T; NV], n: &[T; D]) -> SideState<T, D> {
        let inv = T::one() / u[0];
        let v: [T; D] = std::array::from_fn(|d| u[1 + d] * inv);
        let p = T::c(self.gamma() - 1.0) * (u[D + 1] - T::c(0.5) * u[0] * dot(&v, &v));
        SideState { rho: u[0], v, vn: dot(&v, n), p, a: (T::c(self.gamma()) * p * inv).sqrt(), h: (u[D + 1] + p) * inv }
    }

    /// Einfeldt's bounds from two side states (no recomputation).
    #[inline(always)]
    pub(crate) fn einfeldt_bounds<T: Real>(&self, l: &SideState<T, D>, r: &SideState<T, D>, n: &[T; D]) -> (T, T) {
        let (sl, sr) = (l.rho.sqrt(), r.rho.sqrt());
        let inv = T::one() / (sl + sr);
        let v: [T; D] = std::array::from_fn(|d| (sl * l.v[d] + sr * r.v[d]) * inv);
        let h = (sl * l.h + sr * r.h) * inv;
        let a = (T::c(self.gamma() - 1.0) * (h - T::c(0.5) * dot(&v, &v))).max(T::zero()).sqrt();
        let vn = dot(&v, n);
        ((l.vn - l.a).min(vn - a), (r.vn + r.a).max(vn + a))
    }
}

/// The Guermond–Popov guaranteed maximum wave speed
/// $\max\big((\lambda_1^-)_-, (\lambda_3^+)_+\big)$ of the 1-D Riemann problem
/// $(\rho, v, p)_{L,R}$ for $\gamma$.
pub fn guermond_popov_max_speed<T: Real>(gamma: f64, l: (T, T, T), r: (T, T, T)) -> T {
    let (ll, lr) = guermond_popov_bounds(gamma, l, r);
    (-ll).max(lr).max(T::zero())
}

fn guermond_popov_bounds<T: Real>(gamma: f64, l: (T, T, T), r: (T, T, T)) -> (T, T) {
    let (al, ar) = ((T::c(gamma) * l.2 / l.0).sqrt(), (T::c(gamma) * r.2 / r.0).sqrt());
    let p_hat = if gamma <= 5.0 / 3.0 {
        let z = (gamma - 1.0) / (2.0 * gamma);
        let num = (al + ar - T::c(0.5 * (gamma - 1.0)) * (r.1 - l.1)).max(T::zero());
        let den = al * l.2.powf(-z) + ar * r.2.powf(-z);
        (num / den).powf(1.0 / z)
    } else {
        let solver = super::ExactRiemannSolver::new(gamma);
        match solver.star_pressure(l, r) {
            Ok(p) => p * T::c(1.0 + 1e-12),
            // Vacuum or invalid input: the rarefaction heads bound the fan.
            Err(_) => T::zero(),
        }
    };
    let factor = T::c((gamma + 1.0) / (2.0 * gamma));
    let l1 = l.1 - al * (T::one() + factor * ((p_hat - l.2) / l.2).max(T::zero())).sqrt();
    let l3 = r.1 + ar * (T::one() + factor * ((p_hat - r.2) / r.2).max(T::zero())).sqrt();
    (l1, l3)
}

impl WaveSpeedEstimate {
    /// Signed bounds $(S_L, S_R)$, $S_L \le S_R$, of the wave fan between `ul`
    /// and `ur` along the unit normal `n`.
    #[inline(always)]
    pub fn bounds<T: Real, const D: usize, const NV: usize>(
        &self,
        law: &Euler<D>,
        ul: &[T; NV],
        ur: &[T; NV],
        n: &[T; D],
    ) -> (T, T) {
        self.bounds_of_sides(law, &law.side_state(ul, n), &law.side_state(ur, n), n)
    }

    /// [`bounds`](Self::bounds) from side states a flux has already computed.
    #[inline(always)]
    pub(crate) fn bounds_of_sides<T: Real, const D: usize>(
        &self,
        law: &Euler<D>,
        l: &SideState<T, D>,
        r: &SideState<T, D>,
        n: &[T; D],
    ) -> (T, T) {
        match self {
            WaveSpeedEstimate::Naive => {
                let s = (l.vn.abs() + l.a).max(r.vn.abs() + r.a);
                (-s, s)
            }
            WaveSpeedEstimate::Davis => ((l.vn - l.a).min(r.vn - r.a), (l.vn + l.a).max(r.vn + r.a)),
            WaveSpeedEstimate::Einfeldt => law.einfeldt_bounds(l, r, n),
            WaveSpeedEstimate::GuermondPopov => {
                guermond_popov_bounds(law.gamma(), (l.rho, l.vn, l.p), (r.rho, r.vn, r.p))
            }
        }
    }

    /// The largest absolute speed of [`bounds`](Self::bounds).
    #[inline(always)]
    pub fn max_speed<T: Real, const D: usize, const NV: usize>(
        &self,
        law: &Euler<D>,
        ul: &[T; NV],
        ur: &[T; NV],
        n: &[T; D],
    ) -> T {
        let (sl, sr) = self.bounds(law, ul, ur, n);
        (-sl).max(sr)
    }
}
