//! The exact solution of the Riemann problem of the 1-D Euler equations for an
//! ideal gas (Toro 2009, *Riemann Solvers and Numerical Methods for Fluid
//! Dynamics*, 3rd ed., ch. 4), as a public reference.
//!
//! The star pressure solves $f(p) = f_L(p) + f_R(p) + v_R - v_L = 0$ with
//!
//! $$f_K(p) = \begin{cases} (p - p_K)\sqrt{\dfrac{A_K}{p + B_K}}, & p > p_K\ \text{(shock)},\\[1ex]
//! \dfrac{2a_K}{\gamma - 1}\Big[\big(\tfrac{p}{p_K}\big)^{\frac{\gamma-1}{2\gamma}} - 1\Big], & p \le p_K\ \text{(rarefaction)},\end{cases}
//! \qquad A_K = \frac{2}{(\gamma+1)\rho_K},\ B_K = \frac{\gamma-1}{\gamma+1}p_K,$$
//!
//! by Newton's method from Toro's adaptive guess (PVRS where the pressure
//! ratio is below 2 and the guess lies between the data, two-rarefaction
//! below, two-shock above; §9.5). $f$ is increasing and concave, so Newton
//! converges monotonically after at most one overshoot (guarded to stay
//! positive), until the relative change is below the tolerance or the residual
//! is at its round-off floor. Then $v^* = \tfrac12(v_L + v_R) + \tfrac12(f_R(p^*) - f_L(p^*))$, and
//! the self-similar solution is sampled at $\xi = x/t$ (§4.5). Vacuum (§4.6): a
//! side with $\rho = 0$ is a vacuum state (the other side's rarefaction runs
//! into it), and two rarefactions generate vacuum between them if
//! $v_R - v_L \ge 2(a_L + a_R)/(\gamma - 1)$.
//!
//! Invalid input (negative or non-finite density or pressure, a non-vacuum
//! side with zero pressure, a vacuum side with non-zero pressure) is an error
//! naming the side and quantity.

use crate::real::Real;
use thiserror::Error;

/// A 1-D primitive state $(\rho, v, p)$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RiemannState<T> {
    /// Density.
    pub density: T,
    /// Velocity along the problem's axis.
    pub velocity: T,
    /// Pressure.
    pub pressure: T,
}

impl<T: Real> RiemannState<T> {
    /// The state $(\rho, v, p)$.
    pub fn new(density: T, velocity: T, pressure: T) -> Self {
        Self { density, velocity, pressure }
    }
}

/// Errors of the exact Riemann solver.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum RiemannError {
    /// Invalid input.
    #[error("invalid {side} Riemann state: {quantity} = {value:e} ({reason})")]
    InvalidState {
        /// "left" or "right".
        side: &'static str,
        /// The quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// An invalid solver setting.
    #[error("invalid exact Riemann solver setting `{field}` = {value:e} ({reason})")]
    InvalidParameter {
        /// The setting.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// Newton's method did not converge.
    #[error("the star-pressure iteration did not converge in {iterations} iterations (last p = {pressure:e})")]
    NoConvergence {
        /// Iterations made.
        iterations: usize,
        /// Last iterate.
        pressure: f64,
    },
}

/// The wave on one side of the contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wave {
    /// A shock.
    Shock,
    /// A rarefaction fan.
    Rarefaction,
}

/// The star region of a Riemann solution without vacuum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StarState<T> {
    /// $p^*$.
    pub pressure: T,
    /// $v^*$ (contact speed).
    pub velocity: T,
    /// $\rho^*_L$.
    pub density_left: T,
    /// $\rho^*_R$.
    pub density_right: T,
    /// Left wave.
    pub left_wave: Wave,
    /// Right wave.
    pub right_wave: Wave,
    /// Newton iterations used.
    pub iterations: usize,
}

/// An exact Riemann solution, sampled by [`RiemannSolution::sample`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RiemannSolution<T> {
    gamma: f64,
    left: RiemannState<T>,
    right: RiemannState<T>,
    /// The star region (`None` if vacuum lies between the waves).
    pub star: Option<StarState<T>>,
}

/// The exact Riemann solver for an ideal gas with ratio of specific heats $\gamma$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExactRiemannSolver {
    gamma: f64,
    /// Relative tolerance of the pressure iteration (1e-14 by default).
    pub tolerance: f64,
    /// Iteration limit (100 by default).
    pub max_iterations: usize,
}

fn check<T: Real>(side: &'static str, s: &RiemannState<T>) -> Result<bool, RiemannError> {
    let err = |quantity, value: T, reason| RiemannError::InvalidState { side, quantity, value: value.value(), reason };
    for (q, v) in [("density", s.density), ("velocity", s.velocity), ("pressure", s.pressure)] {
        if !v.is_finite() {
            return Err(err(q, v, "not finite"));
        }
    }
    if s.density.value() < 0.0 {
        return Err(err("density", s.density, "negative"));
    }
    if s.pressure.value() < 0.0 {
        return Err(err("pressure", s.pressure, "negative"));
    }
    let vacuum = s.density.value() == 0.0;
    if vacuum && s.pressure.value() != 0.0 {
        return Err(err("pressure", s.pressure, "a vacuum state (zero density) needs zero pressure"));
    }
    if !vacuum && s.pressure.value() == 0.0 {
        return Err(err("pressure", s.pressure, "zero pressure with positive density"));
    }
    Ok(vacuum)
}

impl ExactRiemannSolver {
    /// The solver for $\gamma > 1$.
    pub fn new(gamma: f64) -> Self {
        Self { gamma, tolerance: 1e-14, max_iterations: 100 }
    }

    fn sound<T: Real>(&self, s: &RiemannState<T>) -> T {
        (T::c(self.gamma) * s.pressure / s.density).sqrt()
    }

    /// $f_K(p)$ and $f_K'(p)$.
    fn f_k<T: Real>(&self, p: T, s: &RiemannState<T>, a: T) -> (T, T) {
        let g = self.gamma;
        if p > s.pressure {
            let ak = T::c(2.0 / (g + 1.0)) / s.density;
            let bk = T::c((g - 1.0) / (g + 1.0)) * s.pressure;
            let q = (ak / (p + bk)).sqrt();
            ((p - s.pressure) * q, q * (T::one() - (p - s.pressure) / (T::c(2.0) * (bk + p))))
        } else {
            let r = p / s.pressure;
            let f = T::c(2.0 / (g - 1.0)) * a * (r.powf((g - 1.0) / (2.0 * g)) - T::one());
            (f, r.powf(-(g + 1.0) / (2.0 * g)) / (s.density * a))
        }
    }

    fn guess<T: Real>(&self, l: &RiemannState<T>, r: &RiemannState<T>, al: T, ar: T) -> T {
        let g = self.gamma;
        let (pmin, pmax) = (l.pressure.min(r.pressure), l.pressure.max(r.pressure));
        let du = r.velocity - l.velocity;
        let ppv = (T::c(0.5) * (l.pressure + r.pressure) - T::c(0.125) * du * (l.density + r.density) * (al + ar))
            .max(T::zero());
        if pmax / pmin <= T::c(2.0) && pmin <= ppv && ppv <= pmax {
            return ppv;
        }
        if ppv < pmin {
            let z = (g - 1.0) / (2.0 * g);
            let num = al + ar - T::c(0.5 * (g - 1.0)) * du;
            return (num / (al / l.pressure.powf(z) + ar / r.pressure.powf(z))).powf(1.0 / z);
        }
        let gk = |s: &RiemannState<T>| {
            let ak = T::c(2.0 / (g + 1.0)) / s.density;
            let bk = T::c((g - 1.0) / (g + 1.0)) * s.pressure;
            (ak / (ppv + bk)).sqrt()
        };
        let (gl, gr) = (gk(l), gk(r));
        ((gl * l.pressure + gr * r.pressure - du) / (gl + gr)).max(T::c(1e-6) * pmin)
    }

    /// The star pressure of $(\rho, v, p)_L$, $(\rho, v, p)_R$ (an error if
    /// the input is invalid or vacuum is generated).
    pub fn star_pressure<T: Real>(&self, l: (T, T, T), r: (T, T, T)) -> Result<T, RiemannError> {
        let s = self.solve(RiemannState::new(l.0, l.1, l.2), RiemannState::new(r.0, r.1, r.2))?;
        s.star.map(|st| st.pressure).ok_or(RiemannError::InvalidState {
            side: "both",
            quantity: "velocity jump",
            value: (r.1 - l.1).value(),
            reason: "vacuum is generated: no star pressure",
        })
    }

    /// Solves the Riemann problem.
    pub fn solve<T: Real>(
        &self,
        left: RiemannState<T>,
        right: RiemannState<T>,
    ) -> Result<RiemannSolution<T>, RiemannError> {
        if !(self.gamma > 1.0 && self.gamma.is_finite()) {
            return Err(RiemannError::InvalidParameter { field: "gamma", value: self.gamma, reason: "must exceed 1" });
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) || self.max_iterations == 0 {
            return Err(RiemannError::InvalidParameter {
                field: "tolerance/max_iterations",
                value: self.tolerance,
                reason: "the tolerance must be positive and finite, with at least one iteration",
            });
        }
        let (vl, vr) = (check("left", &left)?, check("right", &right)?);
        let sol = |star| Ok(RiemannSolution { gamma: self.gamma, left, right, star });
        if vl || vr {
            return sol(None);
        }
        let g = self.gamma;
        let (al, ar) = (self.sound(&left), self.sound(&right));
        let du = right.velocity - left.velocity;
        if du >= T::c(2.0 / (g - 1.0)) * (al + ar) {
            return sol(None);
        }
        let mut p = self.guess(&left, &right, al, ar);
        for it in 1..=self.max_iterations {
            let (fl, dl) = self.f_k(p, &left, al);
            let (fr, dr) = self.f_k(p, &right, ar);
            let residual = fl + fr + du;
            // Round-off floor of f: near vacuum the relative change cannot fall below ~1e-13.
            let floor = 16.0
                * f64::EPSILON
                * (fl.value().abs() + fr.value().abs() + du.value().abs() + 2.0 / (g - 1.0) * (al + ar).value());
            let mut next = p - residual / (dl + dr);
            if !(next.value() > 0.0) {
                next = p * T::c(0.1);
            }
            let change = ((next - p) / (T::c(0.5) * (next + p))).abs();
            p = next;
            if change.value() <= self.tolerance || residual.value().abs() <= floor {
                let (fl, _) = self.f_k(p, &left, al);
                let (fr, _) = self.f_k(p, &right, ar);
                let velocity = T::c(0.5) * (left.velocity + right.velocity) + T::c(0.5) * (fr - fl);
                let side = |s: &RiemannState<T>| {
                    let r = p / s.pressure;
                    if p > s.pressure {
                        let q = T::c((g - 1.0) / (g + 1.0));
                        (s.density * (r + q) / (q * r + T::one()), Wave::Shock)
                    } else {
                        (s.density * r.powf(1.0 / g), Wave::Rarefaction)
                    }
                };
                let ((rl, wl), (rr, wr)) = (side(&left), side(&right));
                return sol(Some(StarState {
                    pressure: p,
                    velocity,
                    density_left: rl,
                    density_right: rr,
                    left_wave: wl,
                    right_wave: wr,
                    iterations: it,
                }));
            }
        }
        Err(RiemannError::NoConvergence { iterations: self.max_iterations, pressure: p.value() })
    }
}

impl<T: Real> RiemannSolution<T> {
    /// The state at $\xi = x/t$ (a vacuum is $\rho = p = 0$ with the velocity
    /// of the adjacent rarefaction tail).
    pub fn sample(&self, xi: T) -> RiemannState<T> {
        let g = self.gamma;
        let (l, r) = (self.left, self.right);
        let fan = |s: &RiemannState<T>, a: T, sign: T| {
            // Inside a left (sign = +1) or right (sign = -1) fan: Toro eqs. 4.56 and 4.63.
            let c = T::c(2.0 / (g + 1.0)) * (a + sign * T::c(0.5 * (g - 1.0)) * (s.velocity - xi));
            let v = T::c(2.0 / (g + 1.0)) * (sign * a + T::c(0.5 * (g - 1.0)) * s.velocity + xi);
            let ratio = c / a;
            RiemannState {
                density: s.density * ratio.powf(2.0 / (g - 1.0)),
                velocity: v,
                pressure: s.pressure * ratio.powf(2.0 * g / (g - 1.0)),
            }
        };
        let vacuum = |v: T| RiemannState { density: T::zero(), velocity: v, pressure: T::zero() };
        let lvac = l.density.value() == 0.0;
        let rvac = r.density.value() == 0.0;
        if lvac && rvac {
            return vacuum(T::zero());
        }
        let a_of = |s: &RiemannState<T>| (T::c(g) * s.pressure / s.density).sqrt();
        let Some(st) = self.star else {
            // Vacuum: left fan into it, right fan into it, or both.
            if !lvac {
                let al = a_of(&l);
                let tail = l.velocity + T::c(2.0 / (g - 1.0)) * al;
                if xi <= l.velocity - al {
                    return l;
                }
                if xi < tail {
                    return fan(&l, al, T::one());
                }
                if rvac {
                    return vacuum(tail);
                }
            }
            let ar = a_of(&r);
            let tail = r.velocity - T::c(2.0 / (g - 1.0)) * ar;
            if xi >= r.velocity + ar {
                return r;
            }
            if xi > tail {
                return fan(&r, ar, -T::one());
            }
            return vacuum(if lvac { tail } else { xi });
        };
        let star = |rho: T| RiemannState { density: rho, velocity: st.velocity, pressure: st.pressure };
        if xi <= st.velocity {
            let al = a_of(&l);
            let ratio = st.pressure / l.pressure;
            match st.left_wave {
                Wave::Shock => {
                    let s =
                        l.velocity - al * (T::c((g + 1.0) / (2.0 * g)) * ratio + T::c((g - 1.0) / (2.0 * g))).sqrt();
                    if xi <= s { l } else { star(st.density_left) }
                }
                Wave::Rarefaction => {
                    let a_star = al * ratio.powf((g - 1.0) / (2.0 * g));
                    if xi <= l.velocity - al {
                        l
                    } else if xi >= st.velocity - a_star {
                        star(st.density_left)
                    } else {
                        fan(&l, al, T::one())
                    }
                }
            }
        } else {
            let ar = a_of(&r);
            let ratio = st.pressure / r.pressure;
            match st.right_wave {
                Wave::Shock => {
                    let s =
                        r.velocity + ar * (T::c((g + 1.0) / (2.0 * g)) * ratio + T::c((g - 1.0) / (2.0 * g))).sqrt();
                    if xi >= s { r } else { star(st.density_right) }
                }
                Wave::Rarefaction => {
                    let a_star = ar * ratio.powf((g - 1.0) / (2.0 * g));
                    if xi >= r.velocity + ar {
                        r
                    } else if xi <= st.velocity + a_star {
                        star(st.density_right)
                    } else {
                        fan(&r, ar, -T::one())
                    }
                }
            }
        }
    }

    /// The left and right states.
    pub fn data(&self) -> (RiemannState<T>, RiemannState<T>) {
        (self.left, self.right)
    }
}
