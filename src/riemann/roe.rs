//! Roe's flux (Roe, JCP 43 (1981) 357) with the Harten–Hyman entropy fix:
//! $$\mathbf F^* = \tfrac12(\mathbf F_L + \mathbf F_R) - \tfrac12\sum_k |\tilde\lambda_k|\,\alpha_k\,\tilde{\mathbf r}_k,$$
//! eigenvectors at the Roe average and wave strengths from the primitive jumps
//! (Roe & Pike 1984): $\alpha_\mp = (\Delta p \mp \tilde\rho\tilde a\Delta v_n)/(2\tilde a^2)$,
//! $\alpha_s = \Delta\rho - \Delta p/\tilde a^2$, and the shear waves together
//! $\tilde\rho(0, \Delta\mathbf v_t, \tilde{\mathbf v}\cdot\Delta\mathbf v_t)$ with
//! $\Delta\mathbf v_t = \Delta\mathbf v - \Delta v_n\mathbf n$, $\tilde\rho = \sqrt{\rho_L\rho_R}$ (no
//! tangent basis, so the flux is rotation invariant to round-off). The fix (Harten & Hyman, JCP 50
//! (1983) 235, second form) replaces $|\tilde\lambda|$ of the two acoustic waves
//! at a transonic rarefaction ($\lambda(\mathbf u_L) < 0 < \lambda(\mathbf u_R)$)
//! by $\tfrac12(\tilde\lambda^2/\delta + \delta)$ where $|\tilde\lambda| < \delta$, with
//! $\delta = \max(0, \tilde\lambda - \lambda(\mathbf u_L), \lambda(\mathbf u_R) - \tilde\lambda)$:
//! built from the data's own wave speeds, so it is scale-invariant (no absolute
//! $\delta$, which in SI units would be meaningless). Without it, Roe admits
//! expansion shocks at sonic points (Toro's test 1).
//!
//! Roe's linearisation is not positively conservative: it fails on the 123
//! problem (Einfeldt, Munz, Roe & Sjögreen, JCP 92 (1991) 273), producing
//! negative density or pressure, which the DG solver then reports as an error
//! naming time, element and state.

use super::NumericalFlux;
use crate::equations::{ConservationLaw, Euler, dot};
use crate::real::Real;

/// Roe flux with the Harten–Hyman entropy fix (on by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Roe {
    /// Apply the Harten–Hyman entropy fix.
    pub entropy_fix: bool,
}

impl Default for Roe {
    fn default() -> Self {
        Self { entropy_fix: true }
    }
}

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for Roe {
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let roe = law.roe_average(ul, ur);
        let (wl, wr) = (law.primitive_unchecked(ul), law.primitive_unchecked(ur));
        let (a, h, v) = (roe.sound_speed, roe.enthalpy, roe.velocity);
        let rho = (wl.density * wr.density).sqrt();
        let vn = dot(&v, n);
        let (vnl, vnr) = (dot(&wl.velocity, n), dot(&wr.velocity, n));
        let (al, ar) = (
            (T::c(law.gamma()) * wl.pressure / wl.density).sqrt(),
            (T::c(law.gamma()) * wr.pressure / wr.density).sqrt(),
        );
        // Wave strengths from primitive jumps (Roe & Pike 1984; Toro 2009, eqs. 11.68-11.70).
        let (dp, drho, dvn) = (wr.pressure - wl.pressure, wr.density - wl.density, vnr - vnl);
        let dv: [T; D] = std::array::from_fn(|d| wr.velocity[d] - wl.velocity[d]);
        let dv_t: [T; D] = std::array::from_fn(|d| dv[d] - dvn * n[d]);
        let a2 = a * a;
        let alpha_minus = (dp - rho * a * dvn) / (T::c(2.0) * a2);
        let alpha_plus = (dp + rho * a * dvn) / (T::c(2.0) * a2);
        let alpha_entropy = drho - dp / a2;
        // Wave speeds with the entropy fix at transonic rarefactions only, so supersonic data stay upwinded.
        let fixed = |lam: T, lam_l: T, lam_r: T| {
            let speed = lam.abs();
            if !self.entropy_fix || lam_l >= T::zero() || lam_r <= T::zero() {
                return speed;
            }
            let delta = (lam - lam_l).max(lam_r - lam).max(T::zero());
            if speed < delta { T::c(0.5) * (lam * lam / delta + delta) } else { speed }
        };
        let s_minus = fixed(vn - a, vnl - al, vnr - ar) * alpha_minus;
        let s_plus = fixed(vn + a, vnl + al, vnr + ar) * alpha_plus;
        let s_entropy = vn.abs() * alpha_entropy;
        let s_shear = vn.abs() * rho;
        let (fl, fr) = (law.flux(ul, n), law.flux(ur, n));
        let v2 = dot(&v, &v);
        std::array::from_fn(|k| {
            let diss = if k == 0 {
                s_minus + s_plus + s_entropy
            } else if k <= D {
                let d = k - 1;
                s_minus * (v[d] - a * n[d]) + s_plus * (v[d] + a * n[d]) + s_entropy * v[d] + s_shear * dv_t[d]
            } else {
                s_minus * (h - vn * a) + s_plus * (h + vn * a) + s_entropy * T::c(0.5) * v2 + s_shear * dot(&v, &dv_t)
            };
            T::c(0.5) * (fl[k] + fr[k] - diss)
        })
    }
}
