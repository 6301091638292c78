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

/// Mean free path $\lambda = (\mu / p)\sqrt{\pi R T / 2}$ (m), the
/// Chapman–Enskog hard-sphere relation (e.g. Bird, *Molecular Gas Dynamics*, 1994, eq. 4.52).
pub fn mean_free_path<T: Real>(mu: T, p: T, r_gas: f64, t: T) -> T {
    mu / p * (T::c(0.5 * std::f64::consts::PI * r_gas) * t).sqrt()
}

/// Particle Knudsen number $\lambda / d$.
pub fn knudsen<T: Real>(lambda: T, d: T) -> T {
    lambda / d
}

/// Particle Reynolds number $\rho |\Delta u| d / \mu$.
pub fn reynolds<T: Real>(rho: T, du: T, d: T, mu: T) -> T {
    rho * du.abs() * d / mu
}

/// Particle Mach number $|\Delta u| / \sqrt{\gamma R T}$.
pub fn mach<T: Real>(du: T, gamma: f64, r_gas: f64, t: T) -> T {
    du.abs() / (T::c(gamma * r_gas) * t).sqrt()
}

/// Thermal conductivity $k = \mu c_p / Pr$ (W/(m K)).
pub fn conductivity<T: Real>(mu: T, cp: f64, prandtl: f64) -> T {
    mu * T::c(cp / prandtl)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_free_path_at_the_chamber_pressure() {
        // physics-models.md §2.1 [C]: 1.33 mbar, 300 K: 51.1 um with Keyes, 50.9 um with Sutherland;
        // 101.325 kPa, 296 K: 0.066 um.
        let k = Keyes::AIR.viscosity(300.0f64);
        let s = Sutherland::AIR.viscosity(300.0f64);
        assert!((mean_free_path(k, 133.3, R_AIR, 300.0) * 1e6 - 51.1).abs() < 0.1);
        assert!((mean_free_path(s, 133.3, R_AIR, 300.0) * 1e6 - 50.9).abs() < 0.1);
        let lam = mean_free_path(Sutherland::AIR.viscosity(296.0f64), 101325.0, R_AIR, 296.0);
        assert!((lam * 1e6 - 0.066).abs() < 0.001, "{lam:e}");
        // Kn = sqrt(pi gamma / 2) M / Re (Harrison 2021).
        let (rho, du, d, t) = (133.3 / (R_AIR * 300.0), 50.0, 1e-6, 300.0);
        let kn = knudsen(mean_free_path(k, 133.3, R_AIR, t), d);
        let via = (std::f64::consts::PI * 1.4 / 2.0).sqrt() * mach(du, 1.4, R_AIR, t) / reynolds(rho, du, d, k);
        assert!((kn / via - 1.0).abs() < 1e-12);
    }
}
