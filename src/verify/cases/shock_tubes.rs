//! The classical shock-tube (Riemann) problems as data: Sod (1978); Lax
//! (1954); Toro's tests 1–5 (Toro 2009, *Riemann Solvers and Numerical
//! Methods for Fluid Dynamics*, Table 6.2: modified Sod with a sonic
//! rarefaction, the 123 near-vacuum problem, the left and right halves of the
//! blast wave, and the collision of two shocks); Leblanc ($\gamma = 5/3$,
//! density ratio 1000, pressure ratio $10^9$). The exact solutions come from
//! [`crate::riemann::ExactRiemannSolver`].

use serde::Serialize;

/// A Riemann problem $(\rho, v, p)_{L,R}$ with its interface, domain and final time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ShockTube {
    /// Name.
    pub name: &'static str,
    /// $\gamma$.
    pub gamma: f64,
    /// Left state $(\rho, v, p)$.
    pub left: (f64, f64, f64),
    /// Right state $(\rho, v, p)$.
    pub right: (f64, f64, f64),
    /// Initial interface position.
    pub x0: f64,
    /// Domain $[a, b]$.
    pub domain: (f64, f64),
    /// Final time.
    pub t_end: f64,
}

/// The study's cases (Sod, Lax, Toro 1–5, Leblanc). Non-dimensional data,
/// read as SI values; the gas constant does not enter the Euler equations.
pub fn shock_tube_cases() -> Vec<ShockTube> {
    let c = |name, gamma, left, right, x0, domain, t_end| ShockTube { name, gamma, left, right, x0, domain, t_end };
    let g = 5.0 / 3.0;
    vec![
        c("sod", 1.4, (1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 0.5, (0.0, 1.0), 0.2),
        c("lax", 1.4, (0.445, 0.698, 3.528), (0.5, 0.0, 0.571), 0.5, (0.0, 1.0), 0.14),
        c("toro-1", 1.4, (1.0, 0.75, 1.0), (0.125, 0.0, 0.1), 0.3, (0.0, 1.0), 0.2),
        c("toro-2-123", 1.4, (1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.5, (0.0, 1.0), 0.15),
        c("toro-3", 1.4, (1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 0.5, (0.0, 1.0), 0.012),
        c("toro-4", 1.4, (5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 0.4, (0.0, 1.0), 0.035),
        c("toro-5", 1.4, (1.0, -19.59745, 1000.0), (1.0, -19.59745, 0.01), 0.8, (0.0, 1.0), 0.012),
        c("leblanc", g, (1.0, 0.0, (g - 1.0) * 0.1), (1e-3, 0.0, (g - 1.0) * 1e-10), 3.0, (0.0, 9.0), 6.0),
    ]
}
