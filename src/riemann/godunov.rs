//! Godunov's flux with the exact Riemann solver: the flux of the exact
//! solution of the 1-D Riemann problem along the normal, sampled at
//! $x/t = 0$, with the tangential velocity carried from the side of the
//! contact that contains $x/t = 0$ (Godunov 1959; Toro 2009, §6.3 and ch. 4).
//! The most accurate and most expensive first-order flux; invalid states give
//! a non-finite flux (the DG solver checks states before it calls fluxes).

use super::NumericalFlux;
use super::{ExactRiemannSolver, RiemannState};
use crate::equations::{ConservationLaw, Euler, Primitive, dot};
use crate::real::Real;

/// Godunov's flux with the exact Riemann solver.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExactGodunov;

impl<const D: usize, const NV: usize> NumericalFlux<D, NV, Euler<D>> for ExactGodunov {
    fn flux<T: Real>(&self, law: &Euler<D>, ul: &[T; NV], ur: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (wl, wr) = (law.primitive_unchecked(ul), law.primitive_unchecked(ur));
        let (vl, vr) = (dot(&wl.velocity, n), dot(&wr.velocity, n));
        let solver = ExactRiemannSolver::new(law.gamma());
        let sol = match solver
            .solve(RiemannState::new(wl.density, vl, wl.pressure), RiemannState::new(wr.density, vr, wr.pressure))
        {
            Ok(s) => s,
            Err(_) => return [T::c(f64::NAN); NV],
        };
        let s = sol.sample(T::zero());
        if s.density.value() == 0.0 {
            return [T::zero(); NV];
        }
        let contact = sol.star.map_or(s.velocity, |st| st.velocity);
        let (w, vn) = if contact >= T::zero() { (&wl, vl) } else { (&wr, vr) };
        let velocity: [T; D] = std::array::from_fn(|d| w.velocity[d] - vn * n[d] + s.velocity * n[d]);
        let u: [T; NV] = law.conservative(&Primitive { density: s.density, velocity, pressure: s.pressure });
        law.flux(&u, n)
    }
}
