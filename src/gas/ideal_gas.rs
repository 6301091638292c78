//! The calorically perfect (ideal) gas $p = \rho R T$, $e = c_v T$, with the
//! ratio of specific heats $\gamma$ and the specific gas constant $R$ as
//! parameters (SI).
//!
//! $$c_v = \frac{R}{\gamma - 1},\quad c_p = \frac{\gamma R}{\gamma - 1},\quad
//! a = \sqrt{\gamma p/\rho},\quad h = \frac{\gamma}{\gamma - 1}\frac{p}{\rho},\quad
//! s - s_{\mathrm{ref}} = c_v \ln\frac{p/p_{\mathrm{ref}}}{(\rho/\rho_{\mathrm{ref}})^\gamma}.$$
//!
//! Isentropic (stagnation) relations $T_0/T = 1 + \tfrac{\gamma-1}{2}M^2$,
//! $p_0/p = (T_0/T)^{\gamma/(\gamma-1)}$, $\rho_0/\rho = (T_0/T)^{1/(\gamma-1)}$, and the
//! normal-shock (Rankine–Hugoniot) relations
//! $M_2^2 = \frac{1 + \frac{\gamma-1}{2}M_1^2}{\gamma M_1^2 - \frac{\gamma-1}{2}}$,
//! $\frac{p_2}{p_1} = 1 + \frac{2\gamma}{\gamma+1}(M_1^2 - 1)$,
//! $\frac{\rho_2}{\rho_1} = \frac{(\gamma+1)M_1^2}{(\gamma-1)M_1^2 + 2}$
//! (NACA Report 1135, 1953, eqs. 43–50 and 93–99).
//!
//! Thermodynamic functions check their input: a density or pressure that is
//! not positive and finite is an error naming the value, never a NaN from a
//! square root of a negative number.

use crate::real::Real;
use thiserror::Error;

/// An invalid gas model or thermodynamic state.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum GasError {
    /// An invalid model parameter.
    #[error("invalid ideal-gas parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        /// The parameter.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// A state the gas cannot have.
    #[error("inadmissible gas state: {quantity} = {value:e} ({reason})")]
    InvalidState {
        /// The offending quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        reason: &'static str,
    },
}

/// A calorically perfect gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdealGas {
    gamma: f64,
    r: f64,
}

/// The state behind a normal shock, as ratios to the state ahead of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalShock {
    /// Downstream Mach number $M_2$.
    pub mach: f64,
    /// $p_2/p_1$.
    pub pressure_ratio: f64,
    /// $\rho_2/\rho_1$.
    pub density_ratio: f64,
    /// $T_2/T_1$.
    pub temperature_ratio: f64,
    /// Total-pressure ratio $p_{02}/p_{01}$.
    pub total_pressure_ratio: f64,
}

pub(crate) fn positive<T: Real>(quantity: &'static str, v: T) -> Result<T, GasError> {
    if v.is_finite() && v.value() > 0.0 {
        Ok(v)
    } else {
        let reason = if v.is_finite() { "must be positive" } else { "not finite" };
        Err(GasError::InvalidState { quantity, value: v.value(), reason })
    }
}

impl IdealGas {
    /// Dry air, $\gamma = 1.4$ and $R$ = [`R_AIR`](super::R_AIR).
    pub const AIR: IdealGas = IdealGas { gamma: 1.4, r: super::R_AIR };

    /// A gas with $\gamma > 1$ and $R > 0$ (J/(kg K)).
    pub fn new(gamma: f64, r: f64) -> Result<Self, GasError> {
        if !(gamma > 1.0 && gamma.is_finite()) {
            return Err(GasError::InvalidParameter { field: "gamma", value: gamma, reason: "must exceed 1" });
        }
        if !(r > 0.0 && r.is_finite()) {
            return Err(GasError::InvalidParameter { field: "r", value: r, reason: "must be positive" });
        }
        Ok(Self { gamma, r })
    }

    /// $\gamma$.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    /// $R$ (J/(kg K)).
    pub fn gas_constant(&self) -> f64 {
        self.r
    }
    /// $c_v$ (J/(kg K)).
    pub fn cv(&self) -> f64 {
        self.r / (self.gamma - 1.0)
    }
    /// $c_p$ (J/(kg K)).
    pub fn cp(&self) -> f64 {
        self.gamma * self.r / (self.gamma - 1.0)
    }

    /// Pressure from density and specific internal energy, $p = (\gamma-1)\rho e$ (unchecked).
    #[inline(always)]
    pub fn pressure<T: Real>(&self, rho: T, e: T) -> T {
        T::c(self.gamma - 1.0) * rho * e
    }
    /// Specific internal energy $e = p / ((\gamma - 1)\rho)$ (unchecked).
    #[inline(always)]
    pub fn internal_energy<T: Real>(&self, rho: T, p: T) -> T {
        p / (T::c(self.gamma - 1.0) * rho)
    }
    /// Temperature $T = p / (\rho R)$ (K).
    pub fn temperature<T: Real>(&self, rho: T, p: T) -> Result<T, GasError> {
        Ok(positive("pressure", p)? / (positive("density", rho)? * T::c(self.r)))
    }
    /// Density $\rho = p / (R T)$.
    pub fn density<T: Real>(&self, p: T, t: T) -> Result<T, GasError> {
        Ok(positive("pressure", p)? / (positive("temperature", t)? * T::c(self.r)))
    }
    /// Sound speed $a = \sqrt{\gamma p/\rho}$ (m/s).
    pub fn sound_speed<T: Real>(&self, rho: T, p: T) -> Result<T, GasError> {
        Ok((T::c(self.gamma) * positive("pressure", p)? / positive("density", rho)?).sqrt())
    }
    /// Sound speed from temperature, $a = \sqrt{\gamma R T}$.
    pub fn sound_speed_at<T: Real>(&self, t: T) -> Result<T, GasError> {
        Ok((T::c(self.gamma * self.r) * positive("temperature", t)?).sqrt())
    }
    /// Specific enthalpy $h = c_p T$ (J/kg).
    pub fn enthalpy<T: Real>(&self, rho: T, p: T) -> Result<T, GasError> {
        Ok(T::c(self.cp()) * self.temperature(rho, p)?)
    }
    /// Specific entropy relative to $(\rho_{\mathrm{ref}}, p_{\mathrm{ref}})$, J/(kg K).
    pub fn entropy<T: Real>(&self, rho: T, p: T, rho_ref: f64, p_ref: f64) -> Result<T, GasError> {
        let (rho, p) = (positive("density", rho)?, positive("pressure", p)?);
        Ok(T::c(self.cv()) * ((p / T::c(p_ref)).ln() - T::c(self.gamma) * (rho / T::c(rho_ref)).ln()))
    }

    /// $T_0/T$ at Mach `m`.
    pub fn total_temperature_ratio<T: Real>(&self, m: T) -> T {
        T::one() + T::c(0.5 * (self.gamma - 1.0)) * m * m
    }
    /// $p_0/p$ at Mach `m`.
    pub fn total_pressure_ratio<T: Real>(&self, m: T) -> T {
        self.total_temperature_ratio(m).powf(self.gamma / (self.gamma - 1.0))
    }
    /// $\rho_0/\rho$ at Mach `m`.
    pub fn total_density_ratio<T: Real>(&self, m: T) -> T {
        self.total_temperature_ratio(m).powf(1.0 / (self.gamma - 1.0))
    }
    /// Total (stagnation) temperature, pressure and density of the state
    /// $(\rho, |\mathbf u|, p)$.
    pub fn total_state<T: Real>(&self, rho: T, speed: T, p: T) -> Result<(T, T, T), GasError> {
        let a = self.sound_speed(rho, p)?;
        let m = speed.abs() / a;
        let t = self.temperature(rho, p)?;
        Ok((t * self.total_temperature_ratio(m), p * self.total_pressure_ratio(m), rho * self.total_density_ratio(m)))
    }
    /// Mach number of isentropic expansion from total pressure `p0` to `p`.
    pub fn mach_from_pressure_ratio(&self, p0_over_p: f64) -> Result<f64, GasError> {
        if !(p0_over_p >= 1.0 && p0_over_p.is_finite()) {
            return Err(GasError::InvalidState { quantity: "p0/p", value: p0_over_p, reason: "must be at least 1" });
        }
        let g = self.gamma;
        Ok((2.0 / (g - 1.0) * (p0_over_p.powf((g - 1.0) / g) - 1.0)).sqrt())
    }

    /// Normal shock with upstream Mach number $M_1 \ge 1$.
    pub fn normal_shock(&self, m1: f64) -> Result<NormalShock, GasError> {
        if !(m1 >= 1.0 && m1.is_finite()) {
            return Err(GasError::InvalidState { quantity: "M1", value: m1, reason: "a normal shock needs M1 >= 1" });
        }
        let g = self.gamma;
        let m1s = m1 * m1;
        let m2 = ((1.0 + 0.5 * (g - 1.0) * m1s) / (g * m1s - 0.5 * (g - 1.0))).sqrt();
        let pr = 1.0 + 2.0 * g / (g + 1.0) * (m1s - 1.0);
        let rr = (g + 1.0) * m1s / ((g - 1.0) * m1s + 2.0);
        let tr = pr / rr;
        let p0r = pr * self.total_pressure_ratio(m2) / self.total_pressure_ratio(m1);
        Ok(NormalShock {
            mach: m2,
            pressure_ratio: pr,
            density_ratio: rr,
            temperature_ratio: tr,
            total_pressure_ratio: p0r,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn naca_1135_normal_shock_and_isentropic_values() {
        // NACA Report 1135 (1953), Table II, gamma = 1.4, M1 = 2: M2 = 0.5774, p2/p1 = 4.500,
        // rho2/rho1 = 2.667, T2/T1 = 1.687, p02/p01 = 0.7209.
        let s = IdealGas::AIR.normal_shock(2.0).unwrap();
        assert!((s.mach - 0.57735).abs() < 5e-5);
        assert!((s.pressure_ratio - 4.5).abs() < 1e-12);
        assert!((s.density_ratio - 8.0 / 3.0).abs() < 1e-12);
        assert!((s.temperature_ratio - 1.6875).abs() < 1e-12);
        assert!((s.total_pressure_ratio - 0.72087).abs() < 5e-5);
        // Table I, M = 2: p/p0 = 0.1278, T/T0 = 0.5556, rho/rho0 = 0.2300.
        let g = IdealGas::AIR;
        assert!((1.0 / g.total_pressure_ratio(2.0) - 0.12780).abs() < 5e-5);
        assert!((1.0 / g.total_temperature_ratio(2.0) - 0.55556).abs() < 5e-5);
        assert!((1.0 / g.total_density_ratio(2.0) - 0.23005).abs() < 5e-5);
        assert!((g.mach_from_pressure_ratio(g.total_pressure_ratio(3.7)).unwrap() - 3.7).abs() < 1e-12);
        // M1 = 1 is the identity.
        let one = g.normal_shock(1.0).unwrap();
        assert!((one.mach - 1.0).abs() < 1e-15 && (one.total_pressure_ratio - 1.0).abs() < 1e-15);
    }

    #[test]
    fn state_functions_and_errors() {
        let g = IdealGas::new(1.4, 287.05).unwrap();
        // Sea level: 101325 Pa, 288.15 K -> rho = 1.2250 kg/m^3, a = 340.29 m/s (US Standard Atmosphere 1976).
        let rho = g.density(101_325.0, 288.15).unwrap();
        assert!((rho - 1.2250).abs() < 1e-4);
        assert!((g.sound_speed(rho, 101_325.0).unwrap() - 340.29).abs() < 0.01);
        assert!((g.enthalpy(rho, 101_325.0).unwrap() - g.cp() * 288.15).abs() < 1e-9);
        assert_eq!(g.entropy(rho, 101_325.0, rho, 101_325.0).unwrap(), 0.0);
        let e = g.sound_speed(1.0, -1.0).unwrap_err();
        assert!(e.to_string().contains("pressure = -1"), "{e}");
        assert!(g.temperature(f64::NAN, 1.0).is_err());
        assert!(IdealGas::new(1.0, 287.0).is_err() && IdealGas::new(1.4, 0.0).is_err());
        assert!(g.normal_shock(0.5).is_err() && g.mach_from_pressure_ratio(0.5).is_err());
    }
}
