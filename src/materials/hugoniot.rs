//! Shock states of planar impacts with linear $U_s = c_0 + s\,u_p$ Hugoniots.
//!
//! Rankine–Hugoniot: $p = \rho_0 U_s u_p$. A flyer at speed $v$ hitting a
//! target at rest: the interface particle velocity $u$ satisfies impedance
//! matching, $\rho_t (c_t + s_t u) u = \rho_f (c_f + s_f (v - u))(v - u)$,
//! solved for $u \in [0, v]$ (a quadratic; symmetric impact gives $u = v/2$).

use super::MaterialError;
use super::validate::{input, non_negative, positive};
use serde::{Deserialize, Serialize};

/// A linear Hugoniot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearHugoniot {
    /// $\rho_0$ (kg/m³).
    pub rho0: f64,
    /// $c_0$ (m/s).
    pub c0: f64,
    /// $s$.
    pub s: f64,
}

impl LinearHugoniot {
    /// Checks $\rho_0 > 0$, $c_0 > 0$, $s \ge 0$ (all finite); `role` names
    /// the material in the error ("flyer", "target", a card name).
    pub fn validate(&self, role: &str) -> Result<(), MaterialError> {
        positive(role, "rho0", self.rho0)?;
        positive(role, "c0", self.c0)?;
        non_negative(role, "s", self.s)
    }
    /// Shock velocity (m/s) at particle velocity `up` (the formula, for any `up`).
    pub fn shock_velocity(&self, up: f64) -> f64 {
        self.c0 + self.s * up
    }
    /// Shock pressure (Pa) at particle velocity `up` (the formula, for any `up`).
    pub fn pressure(&self, up: f64) -> f64 {
        self.rho0 * self.shock_velocity(up) * up
    }
}

/// The shocked state of a flyer-plate impact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImpactState {
    /// Interface pressure (Pa).
    pub pressure: f64,
    /// Particle velocity in the target (m/s).
    pub particle_velocity: f64,
    /// Shock velocity in the target (m/s).
    pub shock_velocity: f64,
    /// Shock velocity in the flyer, relative to its unshocked material (m/s).
    pub flyer_shock_velocity: f64,
}

/// The state after a flyer at `velocity` (m/s, ≥ 0 and finite) hits a target
/// at rest; an error for an invalid Hugoniot or velocity.
pub fn flyer_plate(
    flyer: &LinearHugoniot,
    target: &LinearHugoniot,
    velocity: f64,
) -> Result<ImpactState, MaterialError> {
    flyer.validate("flyer")?;
    target.validate("target")?;
    input("flyer", "impact velocity (m/s)", velocity, velocity >= 0.0 && velocity.is_finite(), ">= 0 and finite")?;
    let v = velocity;
    // a u^2 + b u + c = 0 from rho_t (c_t + s_t u) u - rho_f (c_f + s_f (v - u)) (v - u) = 0.
    let a = target.rho0 * target.s - flyer.rho0 * flyer.s;
    let b = target.rho0 * target.c0 + flyer.rho0 * flyer.c0 + 2.0 * flyer.rho0 * flyer.s * v;
    let c = -flyer.rho0 * (flyer.c0 + flyer.s * v) * v;
    let u = if a.abs() < 1e-12 * b.abs() {
        -c / b
    } else {
        // The root in [0, v], in the cancellation-free form.
        let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
        2.0 * c / (-b - disc)
    };
    // b > 0 for valid Hugoniots, and u = 0 at v = 0 (no 0/0: c = 0 gives 2c/(-b - b) = 0).
    Ok(ImpactState {
        pressure: target.pressure(u),
        particle_velocity: u,
        shock_velocity: target.shock_velocity(u),
        flyer_shock_velocity: flyer.shock_velocity(v - u),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_impact_halves_the_velocity_and_dissimilar_balances_pressure() {
        let cu = LinearHugoniot { rho0: 8930.0, c0: 3940.0, s: 1.489 };
        let st = LinearHugoniot { rho0: 7850.0, c0: 4578.0, s: 1.33 };
        let r = flyer_plate(&cu, &cu, 400.0).unwrap();
        assert!((r.particle_velocity - 200.0).abs() < 1e-9);
        let d = flyer_plate(&cu, &st, 500.0).unwrap();
        let pf = cu.pressure(500.0 - d.particle_velocity);
        assert!((pf - d.pressure).abs() < 1e-6 * d.pressure);
        assert!(d.particle_velocity > 0.0 && d.particle_velocity < 500.0);
    }
}
