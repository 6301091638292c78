//! Viscosity laws $\mu(T)$ (Pa s, $T$ in K).

use super::GasError;
use crate::real::Real;
use num_dual::Dual64;

/// A viscosity law.
pub trait ViscosityLaw: Send + Sync {
    /// Checks the law's constants: an error naming the first one out of range.
    fn validate(&self) -> Result<(), GasError>;
    /// $\mu(T)$ (Pa s) at $T > 0$ (finite); an error for another temperature
    /// or invalid constants.
    fn viscosity<T: Real>(&self, t: T) -> Result<T, GasError>;
    /// $d\mu/dT$ (Pa s / K), by forward-mode differentiation of [`ViscosityLaw::viscosity`].
    fn derivative(&self, t: f64) -> Result<f64, GasError> {
        Ok(self.viscosity(Dual64::new(t, 1.0))?.eps)
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), GasError> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(GasError::InvalidParameter { field, value, reason: "must be positive and finite" })
    }
}

fn check_temperature<T: Real>(t: T) -> Result<(), GasError> {
    if t.value() > 0.0 && t.is_finite() {
        Ok(())
    } else {
        Err(GasError::InvalidState {
            quantity: "temperature (K)",
            value: t.value(),
            reason: "a viscosity law needs a positive, finite temperature",
        })
    }
}

/// The law's value, or an error where a finite temperature overflows it.
fn finite_viscosity<T: Real>(mu: T, t: T) -> Result<T, GasError> {
    if mu.is_finite() && mu.value() > 0.0 {
        Ok(mu)
    } else {
        Err(GasError::InvalidState {
            quantity: "temperature (K)",
            value: t.value(),
            reason: "outside the range where the law gives a finite viscosity",
        })
    }
}

/// Constant viscosity (Pa s, positive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantViscosity(pub f64);

impl ViscosityLaw for ConstantViscosity {
    fn validate(&self) -> Result<(), GasError> {
        positive("viscosity", self.0)
    }
    fn viscosity<T: Real>(&self, t: T) -> Result<T, GasError> {
        self.validate()?;
        check_temperature(t)?;
        Ok(T::c(self.0))
    }
}

/// Sutherland's law $\mu = C_1 T^{3/2}/(T + S)$, optionally with the
/// low-temperature correction $\mu = 6.93873\times10^{-8}\,T$ for
/// $40 \le T \le 110.4$ K, constant below 40 K (attributed to Mack 1969).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sutherland {
    /// $C_1$ (kg/(m s K^{1/2})).
    pub c1: f64,
    /// $S$ (K).
    pub s: f64,
    /// Apply the low-temperature correction.
    pub low_temperature_correction: bool,
}

impl Sutherland {
    /// Air: $C_1 = 1.458\times10^{-6}$, $S = 110.4$ K (equivalently 1.716e-5 Pa s at
    /// 273.15 K; White, *Viscous Fluid Flow*, Table 1-2; `docs/reference-values.md` (viscosity of air) \[V\]).
    pub const AIR: Self = Self { c1: 1.458e-6, s: 110.4, low_temperature_correction: false };
    /// Nitrogen: $\mu_{ref} = 1.663\times10^{-5}$ Pa s at 273.15 K, $S = 106.7$ K \[V\];
    /// $C_1 = \mu_{ref}(T_{ref} + S)/T_{ref}^{3/2}$.
    pub const NITROGEN: Self =
        Self { c1: 1.663e-5 * (273.15 + 106.7) / 4514.43, s: 106.7, low_temperature_correction: false };
}

impl ViscosityLaw for Sutherland {
    fn validate(&self) -> Result<(), GasError> {
        positive("c1", self.c1)?;
        if self.s >= 0.0 && self.s.is_finite() {
            Ok(())
        } else {
            Err(GasError::InvalidParameter { field: "s", value: self.s, reason: "must be non-negative and finite" })
        }
    }
    fn viscosity<T: Real>(&self, t: T) -> Result<T, GasError> {
        self.validate()?;
        check_temperature(t)?;
        if self.low_temperature_correction && t.value() <= 110.4 {
            return Ok(T::c(6.93873e-8) * t.max(T::c(40.0)));
        }
        // T^{3/2} as T √T: a root instead of a general power (within about an ulp of it).
        finite_viscosity(T::c(self.c1) * (t * t.sqrt()) / (t + T::c(self.s)), t)
    }
}

/// Keyes' law $\mu = a_0\sqrt T / (1 + (a/T)\,10^{-a_1/T})$ (Keyes, Trans.
/// ASME 73 (1951) 589–596), for cold hypersonic free streams (≈ 40–1000 K).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Keyes {
    /// $a_0$ (kg/(m s K^{1/2})).
    pub a0: f64,
    /// $a$ (K).
    pub a: f64,
    /// $a_1$ (K).
    pub a1: f64,
}

impl Keyes {
    /// Air: $a_0 = 1.488\times10^{-6}$, $a = 122.1$ K, $a_1 = 5.0$ K [V, three
    /// public codes; Roy & Blottner, Prog. Aerosp. Sci. 42 (2006) 469].
    pub const AIR: Self = Self { a0: 1.488e-6, a: 122.1, a1: 5.0 };
    /// Nitrogen: $a_0 = 1.418\times10^{-6}$, $a = 116.4$ K, $a_1 = 5.0$ K \[V\].
    pub const NITROGEN: Self = Self { a0: 1.418e-6, a: 116.4, a1: 5.0 };
}

impl ViscosityLaw for Keyes {
    fn validate(&self) -> Result<(), GasError> {
        positive("a0", self.a0)?;
        for (field, value) in [("a", self.a), ("a1", self.a1)] {
            if !(value >= 0.0 && value.is_finite()) {
                return Err(GasError::InvalidParameter { field, value, reason: "must be non-negative and finite" });
            }
        }
        Ok(())
    }
    fn viscosity<T: Real>(&self, t: T) -> Result<T, GasError> {
        self.validate()?;
        check_temperature(t)?;
        let ten = (T::c(-self.a1 * std::f64::consts::LN_10) / t).exp();
        finite_viscosity(T::c(self.a0) * t.sqrt() / (T::one() + T::c(self.a) / t * ten), t)
    }
}

/// Power law $\mu = \mu_{ref}(T/T_{ref})^\omega$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw {
    /// $\mu_{ref}$ (Pa s).
    pub mu_ref: f64,
    /// $T_{ref}$ (K).
    pub t_ref: f64,
    /// Exponent $\omega$.
    pub omega: f64,
}

impl ViscosityLaw for PowerLaw {
    fn validate(&self) -> Result<(), GasError> {
        positive("mu_ref", self.mu_ref)?;
        positive("t_ref", self.t_ref)?;
        if self.omega.is_finite() {
            Ok(())
        } else {
            Err(GasError::InvalidParameter { field: "omega", value: self.omega, reason: "must be finite" })
        }
    }
    fn viscosity<T: Real>(&self, t: T) -> Result<T, GasError> {
        self.validate()?;
        check_temperature(t)?;
        finite_viscosity(T::c(self.mu_ref) * (t / T::c(self.t_ref)).powf(self.omega), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabulated_values_of_physics_models_1_3() {
        // [C] table in µPa s: Keyes, Sutherland, Sutherland low-T corrected.
        let table = [
            (20.0, 1.501, 1.000, 2.775),
            (30.0, 2.160, 1.706, 2.775),
            (40.0, 2.861, 2.452, 2.775),
            (50.0, 3.579, 3.214, 3.469),
            (60.0, 4.301, 3.977, 4.163),
            (100.0, 7.126, 6.930, 6.939),
            (300.0, 18.519, 18.460, 18.460),
        ];
        let corr = Sutherland { low_temperature_correction: true, ..Sutherland::AIR };
        for (t, k, s, c) in table {
            assert!((Keyes::AIR.viscosity(t).unwrap() * 1e6 - k).abs() < 1.5e-3, "Keyes {t}");
            assert!((Sutherland::AIR.viscosity(t).unwrap() * 1e6 - s).abs() < 1.5e-3, "Sutherland {t}");
            assert!((corr.viscosity(t).unwrap() * 1e6 - c).abs() < 1.5e-3, "corrected {t}");
        }
        // Sutherland reference value 1.716e-5 Pa s at 273.15 K.
        assert!((Sutherland::AIR.viscosity(273.15).unwrap() - 1.716e-5).abs() < 2e-9);
        assert!((Sutherland::NITROGEN.viscosity(273.15).unwrap() - 1.663e-5).abs() < 1e-9);
        // Keyes/Sutherland ratio in the cold plume: Sutherland 8-33 % below Keyes for 20-60 K.
        for t in [20.0, 40.0, 60.0] {
            let r = Sutherland::AIR.viscosity(t).unwrap() / Keyes::AIR.viscosity(t).unwrap();
            assert!(r > 0.66 && r < 0.93, "{t}: {r}");
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for t in [15.0, 50.0, 300.0, 1000.0] {
            for (d, f) in [
                (
                    Keyes::AIR.derivative(t).unwrap(),
                    (Keyes::AIR.viscosity(t + 1e-4).unwrap() - Keyes::AIR.viscosity(t - 1e-4).unwrap()) / 2e-4,
                ),
                (
                    Sutherland::AIR.derivative(t).unwrap(),
                    (Sutherland::AIR.viscosity(t + 1e-4).unwrap() - Sutherland::AIR.viscosity(t - 1e-4).unwrap())
                        / 2e-4,
                ),
            ] {
                assert!((d - f).abs() < 1e-6 * d.abs(), "{t}: {d} vs {f}");
            }
        }
        let p = PowerLaw { mu_ref: 1.8e-5, t_ref: 300.0, omega: 0.76 };
        assert!((p.derivative(300.0).unwrap() - 0.76 * 1.8e-5 / 300.0).abs() < 1e-15);
    }
}
