//! The exact Riemann solution between two stiffened gases,
//! $p = (\gamma - 1)\rho e - \gamma p_\infty$, each side with its own
//! $(\gamma, p_\infty)$: the two-material shock tube (water–air) reference.
//!
//! With $\bar p = p + p_\infty$ every ideal-gas wave relation holds
//! (Ivings, Causon & Toro, IJNMF 28 (1998) 395; Toro, *Riemann Solvers and
//! Numerical Methods for Fluid Dynamics*, 3rd ed., ch. 4, with
//! $p \to p + p_\infty$). The star pressure solves
//! $f_L(p^*) + f_R(p^*) + u_R - u_L = 0$ with, for side $K$,
//! $f_K = (p^* - p_K)\sqrt{A_K/(p^* + p_{\infty K} + B_K)}$ (shock,
//! $A_K = 2/((\gamma_K+1)\rho_K)$, $B_K = (\gamma_K - 1)(p_K + p_{\infty K})/(\gamma_K + 1)$)
//! or $f_K = \frac{2c_K}{\gamma_K - 1}\big[(\bar p^*/\bar p_K)^{(\gamma_K-1)/2\gamma_K} - 1\big]$
//! (rarefaction), $c_K^2 = \gamma_K \bar p_K/\rho_K$; it is found by
//! bisection on $(-\min_K p_{\infty K}, \infty)$ to relative $10^{-14}$.
//! The contact separates the two materials.

use crate::riemann::RiemannError;

/// One side of a stiffened-gas Riemann problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffenedState {
    /// Density (kg/m³).
    pub density: f64,
    /// Velocity (m/s).
    pub velocity: f64,
    /// Pressure (Pa).
    pub pressure: f64,
    /// $\gamma > 1$.
    pub gamma: f64,
    /// $p_\infty \ge 0$ (Pa).
    pub p_inf: f64,
}

impl StiffenedState {
    fn check(&self, side: &'static str) -> Result<(), RiemannError> {
        let bad = |quantity, value, reason| Err(RiemannError::InvalidState { side, quantity, value, reason });
        if !(self.density > 0.0 && self.density.is_finite()) {
            return bad("density", self.density, "must be positive and finite");
        }
        if !self.velocity.is_finite() {
            return bad("velocity", self.velocity, "must be finite");
        }
        if !(self.gamma > 1.0 && self.gamma.is_finite()) {
            return bad("gamma", self.gamma, "must exceed 1");
        }
        if !(self.p_inf >= 0.0 && self.p_inf.is_finite()) {
            return bad("p_inf", self.p_inf, "must be >= 0 and finite");
        }
        if !(self.pressure + self.p_inf > 0.0 && self.pressure.is_finite()) {
            return bad("pressure", self.pressure, "must be finite with p + p_inf > 0");
        }
        Ok(())
    }
    fn sound_speed(&self) -> f64 {
        (self.gamma * (self.pressure + self.p_inf) / self.density).sqrt()
    }
    /// $f_K(p)$ and whether the wave is a shock.
    fn wave(&self, p: f64) -> f64 {
        let (g, pi) = (self.gamma, self.p_inf);
        if p > self.pressure {
            let a = 2.0 / ((g + 1.0) * self.density);
            let b = (g - 1.0) * (self.pressure + pi) / (g + 1.0);
            (p - self.pressure) * (a / (p + pi + b)).sqrt()
        } else {
            2.0 * self.sound_speed() / (g - 1.0) * (((p + pi) / (self.pressure + pi)).powf((g - 1.0) / (2.0 * g)) - 1.0)
        }
    }
    /// Density behind the wave at star pressure `p`.
    fn star_density(&self, p: f64) -> f64 {
        let (g, pi) = (self.gamma, self.p_inf);
        let r = (p + pi) / (self.pressure + pi);
        if p > self.pressure {
            let k = (g - 1.0) / (g + 1.0);
            self.density * (r + k) / (r * k + 1.0)
        } else {
            self.density * r.powf(1.0 / g)
        }
    }
}

/// A point of the solution: density, velocity, pressure and which side's material (0 left, 1 right).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffenedSample {
    /// Density (kg/m³).
    pub density: f64,
    /// Velocity (m/s).
    pub velocity: f64,
    /// Pressure (Pa).
    pub pressure: f64,
    /// 0: the left material, 1: the right.
    pub material: usize,
}

/// The solved problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffenedRiemann {
    /// Left state.
    pub left: StiffenedState,
    /// Right state.
    pub right: StiffenedState,
    /// Star pressure (Pa).
    pub p_star: f64,
    /// Star (contact) velocity (m/s).
    pub u_star: f64,
    /// Density left of the contact.
    pub rho_star_left: f64,
    /// Density right of the contact.
    pub rho_star_right: f64,
}

impl StiffenedRiemann {
    /// Solves the problem; an error for invalid states or when vacuum
    /// (cavitation) would form.
    pub fn solve(left: StiffenedState, right: StiffenedState) -> Result<Self, RiemannError> {
        left.check("left")?;
        right.check("right")?;
        let g = |p: f64| left.wave(p) + right.wave(p) + right.velocity - left.velocity;
        // Lowest admissible: p + p_inf > 0 on both sides.
        let floor = -(left.p_inf.min(right.p_inf));
        let mut lo = floor + 1e-12 * (1.0 + floor.abs());
        if g(lo) > 0.0 {
            return Err(RiemannError::InvalidState {
                side: "both",
                quantity: "velocity jump",
                value: right.velocity - left.velocity,
                reason: "the waves would cavitate (no star pressure above -p_inf)",
            });
        }
        let mut hi = 10.0 * left.pressure.abs().max(right.pressure.abs()).max(1.0);
        while g(hi) < 0.0 {
            hi *= 10.0;
            if !hi.is_finite() {
                return Err(RiemannError::NoConvergence { iterations: 0, pressure: hi });
            }
        }
        for _ in 0..400 {
            let mid = 0.5 * (lo + hi);
            if g(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi - lo <= 1e-14 * hi.abs().max(1.0) {
                break;
            }
        }
        let p = 0.5 * (lo + hi);
        let u = 0.5 * (left.velocity + right.velocity) + 0.5 * (right.wave(p) - left.wave(p));
        Ok(Self {
            left,
            right,
            p_star: p,
            u_star: u,
            rho_star_left: left.star_density(p),
            rho_star_right: right.star_density(p),
        })
    }

    /// Speed of the left wave: the shock, or the (head, tail) of the fan.
    pub fn left_wave_speeds(&self) -> (f64, f64) {
        wave_speeds(&self.left, self.p_star, self.u_star, self.rho_star_left, -1.0)
    }
    /// Speed of the right wave: the shock, or the (head, tail) of the fan.
    pub fn right_wave_speeds(&self) -> (f64, f64) {
        wave_speeds(&self.right, self.p_star, self.u_star, self.rho_star_right, 1.0)
    }

    /// The state at $\xi = x/t$ (m/s).
    pub fn sample(&self, xi: f64) -> StiffenedSample {
        let (s, sign, rho_star, material) = if xi < self.u_star {
            (&self.left, -1.0, self.rho_star_left, 0)
        } else {
            (&self.right, 1.0, self.rho_star_right, 1)
        };
        let out = |density, velocity, pressure| StiffenedSample { density, velocity, pressure, material };
        let (head, tail) = wave_speeds(s, self.p_star, self.u_star, rho_star, sign);
        // Outside the wave: the initial state; between wave and contact: the star state.
        let outside = if sign < 0.0 { xi <= head } else { xi >= head };
        let inside_star = if sign < 0.0 { xi >= tail } else { xi <= tail };
        if outside {
            return out(s.density, s.velocity, s.pressure);
        }
        if inside_star {
            return out(rho_star, self.u_star, self.p_star);
        }
        // Inside a fan (Toro eqs. 4.56, 4.63 with p -> p + p_inf).
        let (g, pi) = (s.gamma, s.p_inf);
        let c = s.sound_speed();
        let k = 2.0 / (g + 1.0);
        let cf = k * (c - sign * 0.5 * (g - 1.0) * (s.velocity - xi));
        let v = k * (-sign * c + 0.5 * (g - 1.0) * s.velocity + xi);
        let rho = s.density * (cf / c).powf(2.0 / (g - 1.0));
        let p = (s.pressure + pi) * (cf / c).powf(2.0 * g / (g - 1.0)) - pi;
        out(rho, v, p)
    }
}

/// (head, tail) of the wave on side `sign` (−1 left, +1 right); equal for a shock.
fn wave_speeds(s: &StiffenedState, p: f64, u: f64, rho_star: f64, sign: f64) -> (f64, f64) {
    let c = s.sound_speed();
    if p > s.pressure {
        // Shock: mass flux over the density jump.
        let speed = if (rho_star - s.density).abs() > 0.0 {
            (rho_star * u - s.density * s.velocity) / (rho_star - s.density)
        } else {
            s.velocity + sign * c
        };
        (speed, speed)
    } else {
        let c_star = (s.gamma * (p + s.p_inf) / rho_star).sqrt();
        (s.velocity + sign * c, u + sign * c_star)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn water_air() -> StiffenedRiemann {
        StiffenedRiemann::solve(
            StiffenedState { density: 1000.0, velocity: 0.0, pressure: 1e9, gamma: 4.4, p_inf: 6e8 },
            StiffenedState { density: 50.0, velocity: 0.0, pressure: 1e5, gamma: 1.4, p_inf: 0.0 },
        )
        .unwrap()
    }

    #[test]
    fn water_air_matches_the_reference_values() {
        // ../shared/reference/hydro-methods.md §5 (derived there with an independent solver).
        let s = water_air();
        assert!((s.p_star / 1.419e7 - 1.0).abs() < 5e-4, "{}", s.p_star);
        assert!((s.u_star / 482.6 - 1.0).abs() < 5e-4, "{}", s.u_star);
        assert!((s.rho_star_left / 804.4 - 1.0).abs() < 5e-4, "{}", s.rho_star_left);
        assert!((s.rho_star_right / 288.2 - 1.0).abs() < 5e-4, "{}", s.rho_star_right);
        let (shock, _) = s.right_wave_speeds();
        assert!((shock / 583.9 - 1.0).abs() < 5e-4, "{shock}");
        let (head, tail) = s.left_wave_speeds();
        assert!((head / -2653.3 - 1.0).abs() < 5e-4 && (tail / -1350.3 - 1.0).abs() < 5e-4, "{head} {tail}");
    }

    #[test]
    fn ideal_gases_reproduce_sod_and_the_fan_is_continuous() {
        let s = StiffenedRiemann::solve(
            StiffenedState { density: 1.0, velocity: 0.0, pressure: 1.0, gamma: 1.4, p_inf: 0.0 },
            StiffenedState { density: 0.125, velocity: 0.0, pressure: 0.1, gamma: 1.4, p_inf: 0.0 },
        )
        .unwrap();
        // Toro, table 4.3 (test 1): p* = 0.30313, u* = 0.92745.
        assert!((s.p_star - 0.30313).abs() < 1e-5 && (s.u_star - 0.92745).abs() < 1e-5);
        let w = water_air();
        let (head, tail) = w.left_wave_speeds();
        let a = w.sample(head + 1e-9);
        let b = w.sample(tail - 1e-9);
        assert!((a.pressure - 1e9).abs() < 1e-3 * 1e9 && (b.pressure - w.p_star).abs() < 1e-3 * w.p_star);
        assert_eq!(w.sample(w.u_star + 1.0).material, 1);
    }

    #[test]
    fn bad_states_are_refused() {
        let ok = StiffenedState { density: 1.0, velocity: 0.0, pressure: 1.0, gamma: 1.4, p_inf: 0.0 };
        assert!(StiffenedRiemann::solve(StiffenedState { gamma: 1.0, ..ok }, ok).is_err());
        assert!(StiffenedRiemann::solve(ok, StiffenedState { density: -1.0, ..ok }).is_err());
        assert!(StiffenedRiemann::solve(ok, StiffenedState { pressure: f64::NAN, ..ok }).is_err());
        // Strong separation cavitates ideal gases (vacuum).
        assert!(
            StiffenedRiemann::solve(
                StiffenedState { velocity: -100.0, ..ok },
                StiffenedState { velocity: 100.0, ..ok }
            )
            .is_err()
        );
    }
}
