//! Equations of state $p(\rho, e)$.

use super::MaterialError;
use super::validate::{non_negative, param, positive};
use crate::gas::IdealGas;
use crate::real::Real;
use num_dual::Dual64;

/// An equation of state: pressure (Pa) from density (kg/m³) and specific
/// internal energy (J/kg), sound speed, temperature where defined.
pub trait EquationOfState: Send + Sync {
    /// Name for messages.
    fn name(&self) -> &str;
    /// Reference (zero-pressure) density (kg/m³).
    fn reference_density(&self) -> f64;
    /// Checks the parameters: an error naming the first one out of its range.
    fn validate(&self) -> Result<(), MaterialError>;
    /// $p(\rho, e)$; an error for invalid parameters ([`EquationOfState::validate`])
    /// and outside the model's domain (non-finite input, $\rho \le 0$, and each
    /// model's own limits).
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError>;
    /// Adiabatic sound speed $c^2 = \partial_\rho p|_e + (p/\rho^2)\,\partial_e p|_\rho$,
    /// by forward-mode differentiation of [`EquationOfState::pressure`].
    fn sound_speed(&self, rho: f64, e: f64) -> Result<f64, MaterialError> {
        let p = self.pressure(rho, e)?;
        let dp_drho = self.pressure(Dual64::new(rho, 1.0), Dual64::from(e))?.eps;
        let dp_de = self.pressure(Dual64::from(rho), Dual64::new(e, 1.0))?.eps;
        real_sound_speed(self.name(), dp_drho + p / (rho * rho) * dp_de, rho, e)
    }
    /// Pressure and sound speed together: one evaluation of the pressure and
    /// one forward-mode derivative along $(1, p/\rho^2)$ in $(\rho, e)$,
    /// which is $c^2$ (the same quantity as [`EquationOfState::sound_speed`],
    /// in two evaluations instead of three).
    fn pressure_and_sound_speed(&self, rho: f64, e: f64) -> Result<(f64, f64), MaterialError> {
        let p = self.pressure(rho, e)?;
        let c2 = self.pressure(Dual64::new(rho, 1.0), Dual64::new(e, p / (rho * rho)))?.eps;
        Ok((p, real_sound_speed(self.name(), c2, rho, e)?))
    }
    /// Temperature (K), where the model defines it (`Ok(None)` where it does
    /// not); an error where the state is outside the model's domain, so a
    /// returned temperature is always positive.
    fn temperature(&self, _rho: f64, _e: f64) -> Result<Option<f64>, MaterialError> {
        Ok(None)
    }
}

/// $c = \sqrt{c^2}$, or an error where $c^2$ is not positive and finite.
fn real_sound_speed(name: &str, c2: f64, rho: f64, e: f64) -> Result<f64, MaterialError> {
    if c2 > 0.0 && c2.is_finite() {
        Ok(c2.sqrt())
    } else {
        Err(out_of_domain(name, format!("no real sound speed (c^2 = {c2:e})"), rho, e))
    }
}

fn out_of_domain(name: &str, reason: String, rho: f64, e: f64) -> MaterialError {
    MaterialError::OutOfDomain { material: name.into(), reason, density: rho, energy: e }
}

/// The pressure, or an error where finite inputs overflow the model.
fn finite_pressure<T: Real>(name: &str, p: T, rho: T, e: T) -> Result<T, MaterialError> {
    if p.is_finite() {
        Ok(p)
    } else {
        Err(out_of_domain(
            name,
            "the pressure overflows (state far outside the model's range)".into(),
            rho.value(),
            e.value(),
        ))
    }
}

fn check_rho<T: Real>(name: &str, rho: T, e: T) -> Result<(), MaterialError> {
    if !(rho.value() > 0.0 && rho.is_finite()) {
        return Err(out_of_domain(name, "density must be positive and finite".into(), rho.value(), e.value()));
    }
    if !e.is_finite() {
        return Err(out_of_domain(name, "specific internal energy must be finite".into(), rho.value(), e.value()));
    }
    Ok(())
}

/// The ideal-gas and stiffened-gas energy bound: $e \ge 0$ (Pa-free form).
fn check_energy_non_negative<T: Real>(name: &str, rho: T, e: T) -> Result<(), MaterialError> {
    if e.value() < 0.0 {
        return Err(out_of_domain(
            name,
            "specific internal energy must be >= 0 (the model's absolute energy)".into(),
            rho.value(),
            e.value(),
        ));
    }
    Ok(())
}

/// Ideal gas $p = (\gamma - 1)\rho e$, $T = e / c_v$ with $c_v = R/(\gamma - 1)$:
/// the gas of the Euler equations ([`crate::gas::IdealGas`], validated when
/// it is built) as an equation of state.
#[derive(Clone, Debug, PartialEq)]
pub struct IdealGasEos {
    /// The gas ($\gamma$ and $R$).
    pub gas: IdealGas,
    /// Density reported as the reference (kg/m³).
    pub rho_ref: f64,
}

impl EquationOfState for IdealGasEos {
    fn name(&self) -> &str {
        "ideal gas"
    }
    fn reference_density(&self) -> f64 {
        self.rho_ref
    }
    fn validate(&self) -> Result<(), MaterialError> {
        positive(self.name(), "rho_ref", self.rho_ref)
    }
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError> {
        self.validate()?;
        check_rho(self.name(), rho, e)?;
        check_energy_non_negative(self.name(), rho, e)?;
        finite_pressure(self.name(), self.gas.pressure(rho, e), rho, e)
    }
    fn temperature(&self, rho: f64, e: f64) -> Result<Option<f64>, MaterialError> {
        self.pressure(rho, e)?;
        Ok(Some(e / self.gas.cv()))
    }
}

/// Stiffened gas $p = (\gamma - 1)\rho e - \gamma p_\infty$ (Harlow & Amsden
/// 1971; for water $\gamma \approx 4.4$, $p_\infty \approx 6\times10^8$ Pa).
/// Its domain is $p > -p_\infty$ (equivalently $\rho e > p_\infty$), where
/// $c^2 = \gamma (p + p_\infty)/\rho$ is positive; below that the model
/// has no sound speed (cavitation) and the pressure is an error.
#[derive(Clone, Debug, PartialEq)]
pub struct StiffenedGas {
    /// Name.
    pub name: String,
    /// $\gamma$.
    pub gamma: f64,
    /// $p_\infty$ (Pa).
    pub p_inf: f64,
    /// Reference density (kg/m³).
    pub rho_ref: f64,
}

impl EquationOfState for StiffenedGas {
    fn name(&self) -> &str {
        &self.name
    }
    fn reference_density(&self) -> f64 {
        self.rho_ref
    }
    fn validate(&self) -> Result<(), MaterialError> {
        param(&self.name, "gamma", self.gamma, self.gamma > 1.0 && self.gamma.is_finite(), "> 1 and finite")?;
        non_negative(&self.name, "p_inf", self.p_inf)?;
        positive(&self.name, "rho_ref", self.rho_ref)
    }
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError> {
        self.validate()?;
        check_rho(&self.name, rho, e)?;
        check_energy_non_negative(&self.name, rho, e)?;
        if (rho * e).value() <= self.p_inf {
            return Err(out_of_domain(
                &self.name,
                format!("rho e must exceed p_inf = {:e} Pa (p > -p_inf, the cavitation limit)", self.p_inf),
                rho.value(),
                e.value(),
            ));
        }
        finite_pressure(&self.name, T::c(self.gamma - 1.0) * rho * e - T::c(self.gamma * self.p_inf), rho, e)
    }
}

/// Mie–Grüneisen with a linear $U_s = c_0 + s\,u_p$ Hugoniot as reference
/// and $\Gamma\rho = \Gamma_0\rho_0$. With $\mu = \rho/\rho_0 - 1$ and
/// $\eta = 1 - \rho_0/\rho = \mu/(1 + \mu)$, the Hugoniot is
/// $p_H = \rho_0 c_0^2\mu(1+\mu)/(1 - (s-1)\mu)^2$ with energy
/// $e_H = p_H\eta/(2\rho_0)$ (Rankine–Hugoniot from the reference state at rest),
/// and $p = p_H + \Gamma_0\rho_0(e - e_H)$ gives
/// $$p = \frac{\rho_0 c_0^2 \mu (1 + \mu)}{(1 - (s - 1)\mu)^2}\Big(1 - \frac{\Gamma_0 \mu}{2(1 + \mu)}\Big) + \Gamma_0 \rho_0 e\quad(\mu > 0),
/// \qquad p = \rho_0 c_0^2 \mu + \Gamma_0 \rho_0 e\quad(\mu \le 0),$$
/// the usual hydrocode form (LS-DYNA `*EOS_GRUNEISEN` with $S_2 = S_3 = 0$,
/// $a = 0$: numerator $\rho_0 c_0^2\mu[1 + (1 - \Gamma_0/2)\mu]$; Meyers,
/// *Dynamic Behavior of Materials*, 1994, §5.5). The compression branch is
/// singular at $\mu = 1/(s - 1)$; states beyond 95 % of that compression are
/// an error, and so are compressions with $\Gamma_0\eta \ge 2$, where the
/// cold-curve factor would reverse the sign of the pressure. $T = T_0 + e / c_v$
/// with $e$ measured from the reference state, so $e < -c_v T_0$ (below 0 K)
/// is an error.
#[derive(Clone, Debug, PartialEq)]
pub struct MieGruneisen {
    /// Name.
    pub name: String,
    /// $\rho_0$ (kg/m³).
    pub rho0: f64,
    /// $c_0$ (m/s).
    pub c0: f64,
    /// $s$.
    pub s: f64,
    /// $\Gamma_0$.
    pub gamma0: f64,
    /// Specific heat (J/(kg K)).
    pub cv: f64,
    /// Reference temperature $T_0$ (K).
    pub t0: f64,
}

impl EquationOfState for MieGruneisen {
    fn name(&self) -> &str {
        &self.name
    }
    fn reference_density(&self) -> f64 {
        self.rho0
    }
    fn validate(&self) -> Result<(), MaterialError> {
        positive(&self.name, "rho0", self.rho0)?;
        positive(&self.name, "c0", self.c0)?;
        non_negative(&self.name, "s", self.s)?;
        non_negative(&self.name, "gamma0", self.gamma0)?;
        positive(&self.name, "cv", self.cv)?;
        positive(&self.name, "t0", self.t0)
    }
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError> {
        self.validate()?;
        check_rho(&self.name, rho, e)?;
        if e.value() < -self.cv * self.t0 {
            return Err(out_of_domain(
                &self.name,
                format!("energy below the 0 K limit -cv T0 = {:e} J/kg", -self.cv * self.t0),
                rho.value(),
                e.value(),
            ));
        }
        let mu = rho / T::c(self.rho0) - T::one();
        let k = T::c(self.rho0 * self.c0 * self.c0);
        let thermal = T::c(self.gamma0 * self.rho0) * e;
        if mu.value() <= 0.0 {
            return finite_pressure(&self.name, k * mu + thermal, rho, e);
        }
        if self.s > 1.0 && mu.value() >= 0.95 / (self.s - 1.0) {
            return Err(out_of_domain(
                &self.name,
                format!("compression mu = {:.3} beyond 95% of the Hugoniot singularity 1/(s-1)", mu.value()),
                rho.value(),
                e.value(),
            ));
        }
        let eta = mu / (T::one() + mu);
        if self.gamma0 * eta.value() >= 2.0 {
            return Err(out_of_domain(
                &self.name,
                format!("compression eta = {:.3} with Gamma0 eta >= 2 reverses the cold-curve pressure", eta.value()),
                rho.value(),
                e.value(),
            ));
        }
        let den = T::one() - T::c(self.s - 1.0) * mu;
        let p_h = k * mu * (T::one() + mu) / (den * den);
        finite_pressure(&self.name, p_h * (T::one() - T::c(0.5 * self.gamma0) * eta) + thermal, rho, e)
    }
    fn temperature(&self, rho: f64, e: f64) -> Result<Option<f64>, MaterialError> {
        self.pressure(rho, e)?;
        Ok(Some(self.t0 + e / self.cv))
    }
}

/// The JH-2 polynomial EOS $p = K_1\mu + K_2\mu^2 + K_3\mu^3$ in compression,
/// $p = K_1\mu$ in tension (Johnson & Holmquist 1994); independent of $e$
/// (any finite energy is accepted). A compression where the polynomial is
/// not positive (a card with a strongly negative $K_2$) is an error. The bulking pressure
/// $\Delta P$ of damaged material is part of the material-point state and is
/// added by the point update, not here.
#[derive(Clone, Debug, PartialEq)]
pub struct Jh2Polynomial {
    /// Name.
    pub name: String,
    /// $\rho_0$ (kg/m³).
    pub rho0: f64,
    /// $K_1$ (Pa), the bulk modulus.
    pub k1: f64,
    /// $K_2$ (Pa).
    pub k2: f64,
    /// $K_3$ (Pa).
    pub k3: f64,
}

impl EquationOfState for Jh2Polynomial {
    fn name(&self) -> &str {
        &self.name
    }
    fn reference_density(&self) -> f64 {
        self.rho0
    }
    fn validate(&self) -> Result<(), MaterialError> {
        positive(&self.name, "rho0", self.rho0)?;
        positive(&self.name, "k1", self.k1)?;
        super::validate::finite(&self.name, "k2", self.k2)?;
        super::validate::finite(&self.name, "k3", self.k3)
    }
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError> {
        self.validate()?;
        check_rho(&self.name, rho, e)?;
        let mu = rho / T::c(self.rho0) - T::one();
        let p = if mu.value() > 0.0 {
            mu * (T::c(self.k1) + mu * (T::c(self.k2) + mu * T::c(self.k3)))
        } else {
            T::c(self.k1) * mu
        };
        if mu.value() > 0.0 && p.value() <= 0.0 {
            return Err(out_of_domain(
                &self.name,
                format!("the polynomial K1 mu + K2 mu^2 + K3 mu^3 is not positive at mu = {:.3}", mu.value()),
                rho.value(),
                e.value(),
            ));
        }
        finite_pressure(&self.name, p, rho, e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sound_speeds_match_closed_forms() {
        let gas = IdealGas::new(1.4, 287.04).unwrap();
        let g = IdealGasEos { gas, rho_ref: 1.2 };
        let (rho, e) = (1.2, 2.5e5);
        let p = 0.4 * rho * e;
        assert!((g.sound_speed(rho, e).unwrap() - (1.4 * p / rho).sqrt()).abs() < 1e-9);
        // One ideal gas: the EOS gives the Euler gas's pressure and temperature.
        assert_eq!(g.pressure(rho, e).unwrap(), gas.pressure(rho, e));
        assert_eq!(g.temperature(rho, e).unwrap().unwrap(), e / gas.cv());
        assert!((gas.temperature(rho, p).unwrap() - e / gas.cv()).abs() < 1e-12 * e / gas.cv());
        // Mie-Grüneisen at the reference state: c = c0.
        let cu =
            MieGruneisen { name: "Cu".into(), rho0: 8930.0, c0: 3940.0, s: 1.489, gamma0: 2.02, cv: 383.0, t0: 298.0 };
        assert!((cu.sound_speed(8930.0, 0.0).unwrap() - 3940.0).abs() < 1e-9);
        assert!(cu.pressure(8930.0 * 3.2, 0.0).is_err(), "beyond the singularity");
        assert!(cu.pressure(-1.0, 0.0).is_err());
        let jh = Jh2Polynomial { name: "x".into(), rho0: 3000.0, k1: 2e11, k2: 1e11, k3: 0.0 };
        assert!((jh.sound_speed(3000.0, 0.0).unwrap() - (2e11f64 / 3000.0).sqrt()).abs() < 1e-6);
    }

    #[test]
    fn the_one_pass_sound_speed_equals_the_three_evaluation_one() {
        let cu =
            MieGruneisen { name: "Cu".into(), rho0: 8930.0, c0: 3940.0, s: 1.489, gamma0: 2.02, cv: 383.0, t0: 298.0 };
        let sg = StiffenedGas { name: "water".into(), gamma: 4.4, p_inf: 6e8, rho_ref: 1000.0 };
        let g = IdealGasEos { gas: IdealGas::new(1.4, 287.04).unwrap(), rho_ref: 1.2 };
        fn check<E: EquationOfState>(eos: &E, rho: f64, e: f64) {
            let (p1, c1) = eos.pressure_and_sound_speed(rho, e).unwrap();
            let (p, c) = (eos.pressure(rho, e).unwrap(), eos.sound_speed(rho, e).unwrap());
            assert!((p1 - p).abs() <= 1e-14 * p.abs().max(1.0) && (c1 / c - 1.0).abs() < 1e-13, "{p1} {p} {c1} {c}");
        }
        check(&cu, 9500.0, 2e5);
        check(&sg, 1010.0, 1.1e6);
        check(&g, 1.2, 2.5e5);
        assert!(g.pressure_and_sound_speed(1.2, 0.0).is_err(), "no sound speed in a gas at 0 K");
    }
}
