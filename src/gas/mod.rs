//! Gas properties: the ideal-gas thermodynamics, transport laws and
//! rarefaction measures (SI).
//!
//! * [`IdealGas`]: $\gamma$ and $R$ as parameters; checked state functions,
//!   isentropic and normal-shock relations.
//! * [`ViscosityLaw`]: [`ConstantViscosity`], [`Sutherland`] (with the Mack
//!   low-temperature correction as an option), [`Keyes`] (air and nitrogen
//!   constants), [`PowerLaw`]; each with $d\mu/dT$ by automatic differentiation.
//! * Thermal conductivity through a Prandtl number, $k = \mu c_p / Pr$.
//! * [`mean_free_path`] $\lambda = (\mu/p)\sqrt{\pi R T/2}$ and the particle
//!   [`knudsen`], [`reynolds`], [`mach`] numbers.

mod ideal_gas;
mod viscosity;

pub use ideal_gas::{GasError, IdealGas, NormalShock};
pub use viscosity::{ConstantViscosity, Keyes, PowerLaw, Sutherland, ViscosityLaw};

use crate::real::Real;

/// Specific gas constant of dry air, $R = 287.05$ J/(kg K) ($R_u = 8.314462618$
/// J/(mol K), CODATA 2018, over $M = 28.9647$ g/mol, U.S. Standard Atmosphere 1976).
pub const R_AIR: f64 = 287.05;

fn positive<T: Real>(quantity: &'static str, v: T) -> Result<(), GasError> {
    if v.value() > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(GasError::InvalidState { quantity, value: v.value(), reason: "must be positive and finite" })
    }
}

fn non_negative<T: Real>(quantity: &'static str, v: T) -> Result<(), GasError> {
    if v.value() >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(GasError::InvalidState { quantity, value: v.value(), reason: "must be non-negative and finite" })
    }
}

/// Mean free path $\lambda = (\mu / p)\sqrt{\pi R T / 2}$ (m): the simple
/// kinetic-theory relation $\mu = \tfrac12\rho\bar c\lambda$ with
/// $\bar c = \sqrt{8RT/\pi}$, the definition the slip (Cunningham)
/// correlations use (Jennings 1988, J. Aerosol Sci. 19:159; Allen & Raabe
/// 1985). The Chapman–Enskog hard-sphere value (Bird, *Molecular Gas
/// Dynamics*, 1994, ch. 4: $\tfrac{16}{5}\mu/(\rho\sqrt{2\pi RT})$) is
/// $16/(5\pi) = 1.0186$ times this;
/// $\mu$, $p$, $R$ and $T$ positive and finite.
pub fn mean_free_path<T: Real>(mu: T, p: T, r_gas: f64, t: T) -> Result<T, GasError> {
    positive("viscosity (Pa s)", mu)?;
    positive("pressure (Pa)", p)?;
    positive("gas constant (J/(kg K))", r_gas)?;
    positive("temperature (K)", t)?;
    Ok(mu / p * (T::c(0.5 * std::f64::consts::PI * r_gas) * t).sqrt())
}

/// Particle Knudsen number $\lambda / d$ ($\lambda \ge 0$, $d > 0$).
pub fn knudsen<T: Real>(lambda: T, d: T) -> Result<T, GasError> {
    non_negative("mean free path (m)", lambda)?;
    positive("diameter (m)", d)?;
    Ok(lambda / d)
}

/// Particle Reynolds number $\rho |\Delta u| d / \mu$ ($\rho \ge 0$, $d, \mu > 0$, $\Delta u$ finite).
pub fn reynolds<T: Real>(rho: T, du: T, d: T, mu: T) -> Result<T, GasError> {
    non_negative("density (kg/m^3)", rho)?;
    non_negative("relative speed (m/s)", du.abs())?;
    positive("diameter (m)", d)?;
    positive("viscosity (Pa s)", mu)?;
    Ok(rho * du.abs() * d / mu)
}

/// Particle Mach number $|\Delta u| / \sqrt{\gamma R T}$ ($\gamma > 1$, $R, T > 0$).
pub fn mach<T: Real>(du: T, gamma: f64, r_gas: f64, t: T) -> Result<T, GasError> {
    if !(gamma > 1.0 && gamma.is_finite()) {
        return Err(GasError::InvalidParameter { field: "gamma", value: gamma, reason: "must exceed 1" });
    }
    non_negative("relative speed (m/s)", du.abs())?;
    positive("gas constant (J/(kg K))", r_gas)?;
    positive("temperature (K)", t)?;
    Ok(du.abs() / (T::c(gamma * r_gas) * t).sqrt())
}

/// Thermal conductivity $k = \mu c_p / Pr$ (W/(m K); $\mu$, $c_p$, $Pr$ positive).
pub fn conductivity<T: Real>(mu: T, cp: f64, prandtl: f64) -> Result<T, GasError> {
    positive("viscosity (Pa s)", mu)?;
    positive("specific heat cp (J/(kg K))", cp)?;
    positive("Prandtl number", prandtl)?;
    Ok(mu * T::c(cp / prandtl))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_free_path_at_the_chamber_pressure() {
        // docs/reference-values.md (mean free path and Cunningham correction) [C]: 1.33 mbar, 300 K: 51.1 um with Keyes, 50.9 um with Sutherland;
        // 101.325 kPa, 296 K: 0.066 um.
        let k = Keyes::AIR.viscosity(300.0f64).unwrap();
        let s = Sutherland::AIR.viscosity(300.0f64).unwrap();
        assert!((mean_free_path(k, 133.3, R_AIR, 300.0).unwrap() * 1e6 - 51.1).abs() < 0.1);
        assert!((mean_free_path(s, 133.3, R_AIR, 300.0).unwrap() * 1e6 - 50.9).abs() < 0.1);
        let lam = mean_free_path(Sutherland::AIR.viscosity(296.0f64).unwrap(), 101325.0, R_AIR, 296.0).unwrap();
        assert!((lam * 1e6 - 0.066).abs() < 0.001, "{lam:e}");
        // Kn = sqrt(pi gamma / 2) M / Re (Harrison 2021).
        let (rho, du, d, t) = (133.3 / (R_AIR * 300.0), 50.0, 1e-6, 300.0);
        let kn = knudsen(mean_free_path(k, 133.3, R_AIR, t).unwrap(), d).unwrap();
        let via = (std::f64::consts::PI * 1.4 / 2.0).sqrt() * mach(du, 1.4, R_AIR, t).unwrap()
            / reynolds(rho, du, d, k).unwrap();
        assert!((kn / via - 1.0).abs() < 1e-12);
    }
}
