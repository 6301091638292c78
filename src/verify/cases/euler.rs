//! Smooth reference solutions of the Euler equations.
//!
//! * [`IsentropicVortex`] (Shu 1997, NASA/CR-97-206253; the Trixi.jl vortex):
//!   with $\mathbf r = \mathbf x - \mathbf x_0 - \mathbf v_\infty t$,
//!   $\delta\mathbf v = \frac{\varepsilon}{2\pi}e^{(1 - r^2)/2}(-r_y, r_x)$,
//!   $\theta = p/\rho = \theta_\infty - \frac{(\gamma - 1)\varepsilon^2}{8\gamma\pi^2}e^{1 - r^2}$,
//!   $\rho = \rho_\infty(\theta/\theta_\infty)^{1/(\gamma-1)}$ (isentropic, radially
//!   balanced, so the exact solution is the translated initial state).
//! * [`PeriodicEulerMms`] (Trixi.jl's manufactured solution, in $D$ dimensions):
//!   $\rho = \rho v_d = 2 + 0.1\sin(\pi(\sum_d x_d - t))$, $\rho E = \rho^2$ on $[-1, 1]^D$.
//! * [`SupersonicMms`], dimensional and steady, in the form of Roy et al.
//!   (IJNMF 44 (2004) 599): $\phi = \phi_0 + \phi_x\sin(a_x\pi x/L) + \phi_y\cos(a_y\pi y/L)$,
//!   $L = 1$ m, with their supersonic magnitudes $\rho = (1, 0.15, -0.1)$ kg/m³,
//!   $u = (800, 50, -30)$, $v = (800, -75, 40)$ m/s, $p = (10^5, 0.2\cdot10^5, 0.5\cdot10^5)$ Pa
//!   (Mach ≈ 3) and wavenumbers $a$ (1, 0.5; 1.5, 0.6; 0.5, 2/3; 2, 1 for ρ, u, v, p).
//!
//! All are [`ExactSolution`]s generic over [`Real`], so
//! [`crate::verify::ManufacturedSource`] differentiates them for source terms.

use crate::equations::{Euler, Primitive};
use crate::gas::IdealGas;
use crate::real::Real;
use crate::verify::ExactSolution;
use std::f64::consts::PI;

/// The isentropic vortex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsentropicVortex {
    /// The Euler equations (their $\gamma$).
    pub law: Euler<2>,
    /// Free-stream density.
    pub rho_inf: f64,
    /// Free-stream velocity.
    pub v_inf: [f64; 2],
    /// Free-stream pressure.
    pub p_inf: f64,
    /// Vortex strength $\varepsilon$.
    pub strength: f64,
    /// Initial centre.
    pub centre: [f64; 2],
}

impl IsentropicVortex {
    /// The Trixi.jl / Shu setup in air's $\gamma$ (values read as SI).
    pub fn standard() -> Self {
        Self {
            law: Euler::new(IdealGas::AIR),
            rho_inf: 1.0,
            v_inf: [1.0, 1.0],
            p_inf: 25.0,
            strength: 5.0,
            centre: [0.0, 0.0],
        }
    }
}

impl ExactSolution<2, 4> for IsentropicVortex {
    fn eval<T: Real>(&self, x: &[T; 2], t: T) -> [T; 4] {
        let g = self.law.gamma();
        let r: [T; 2] = std::array::from_fn(|d| x[d] - T::c(self.centre[d]) - T::c(self.v_inf[d]) * t);
        let r2 = r[0] * r[0] + r[1] * r[1];
        let du = T::c(self.strength / (2.0 * PI)) * (T::c(0.5) * (T::one() - r2)).exp();
        let theta_inf = self.p_inf / self.rho_inf;
        let theta = T::c(theta_inf)
            - T::c((g - 1.0) * self.strength * self.strength / (8.0 * g * PI * PI)) * (T::one() - r2).exp();
        let rho = T::c(self.rho_inf) * (theta / T::c(theta_inf)).powf(1.0 / (g - 1.0));
        let w = Primitive {
            density: rho,
            velocity: [T::c(self.v_inf[0]) - r[1] * du, T::c(self.v_inf[1]) + r[0] * du],
            pressure: rho * theta,
        };
        self.law.conservative(&w)
    }
}

/// The periodic manufactured solution $\rho = \rho v_d = 2 + 0.1\sin(\pi(\sum x - t))$, $\rho E = \rho^2$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicEulerMms;

impl<const D: usize, const NV: usize> ExactSolution<D, NV> for PeriodicEulerMms {
    fn eval<T: Real>(&self, x: &[T; D], t: T) -> [T; NV] {
        let s = x.iter().fold(-t, |a, &b| a + b);
        let rho = T::c(2.0) + T::c(0.1) * (T::c(PI) * s).sin();
        std::array::from_fn(|k| if k == NV - 1 { rho * rho } else { rho })
    }
}

/// The dimensional supersonic manufactured solution (Roy et al. 2004 form).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SupersonicMms {
    /// The Euler equations.
    pub law: Euler<2>,
}

impl ExactSolution<2, 4> for SupersonicMms {
    fn eval<T: Real>(&self, x: &[T; 2], _t: T) -> [T; 4] {
        let f = |c: [f64; 3], ax: f64, ay: f64| {
            T::c(c[0]) + T::c(c[1]) * (T::c(ax * PI) * x[0]).sin() + T::c(c[2]) * (T::c(ay * PI) * x[1]).cos()
        };
        let w = Primitive {
            density: f([1.0, 0.15, -0.1], 1.0, 0.5),
            velocity: [f([800.0, 50.0, -30.0], 1.5, 0.6), f([800.0, -75.0, 40.0], 0.5, 2.0 / 3.0)],
            pressure: f([1e5, 0.2e5, 0.5e5], 2.0, 1.0),
        };
        self.law.conservative(&w)
    }
}
