//! Strength and damage models: flow stress $\sigma_y$ (von Mises equivalent,
//! Pa) and the failure strain that drives damage $D = \sum \Delta\varepsilon_p/\varepsilon_f$.

use super::MaterialError;
use super::validate::{finite, input, non_negative, param, positive};
use crate::real::Real;

/// The state a strength model sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrengthInput<T> {
    /// Equivalent plastic strain.
    pub plastic_strain: T,
    /// Equivalent plastic (or total) strain rate (1/s).
    pub strain_rate: T,
    /// Temperature (K).
    pub temperature: T,
    /// Pressure (Pa, positive in compression).
    pub pressure: T,
    /// Damage in [0, 1].
    pub damage: T,
}

/// A stress or strain the model computed, or an error where finite inputs
/// overflow it.
fn finite_result<T: Real>(material: &str, quantity: &'static str, v: T) -> Result<T, MaterialError> {
    input(material, quantity, v.value(), v.is_finite(), "finite (the state overflows the model)")?;
    Ok(v)
}

/// A failure strain: positive, and infinite where the model accumulates no
/// damage (Johnson–Cook under strong compression, where $e^{D_3\sigma^*}$
/// overflows); NaN is an error.
fn failure_strain_result<T: Real>(material: &str, ef: T) -> Result<Option<T>, MaterialError> {
    let v = ef.value();
    input(material, "failure strain", v, v > 0.0, "> 0 (infinite: no damage)")?;
    Ok(Some(ef))
}

impl<T: Real> StrengthInput<T> {
    /// Checks the state for `material`: plastic strain and strain rate
    /// non-negative and finite, temperature positive and finite, pressure
    /// finite, damage in $[0, 1]$.
    pub fn check(&self, material: &str) -> Result<(), MaterialError> {
        let (eps, rate, t, p, d) = (
            self.plastic_strain.value(),
            self.strain_rate.value(),
            self.temperature.value(),
            self.pressure.value(),
            self.damage.value(),
        );
        input(material, "plastic strain", eps, eps >= 0.0 && eps.is_finite(), ">= 0 and finite")?;
        input(material, "strain rate (1/s)", rate, rate >= 0.0 && rate.is_finite(), ">= 0 and finite")?;
        input(material, "temperature (K)", t, t > 0.0 && t.is_finite(), "> 0 and finite")?;
        input(material, "pressure (Pa)", p, p.is_finite(), "finite")?;
        input(material, "damage", d, (0.0..=1.0).contains(&d), "[0, 1]")
    }
}

/// A strength (and optionally damage) model.
pub trait StrengthModel: Send + Sync {
    /// Name for messages.
    fn name(&self) -> &str;
    /// Shear modulus $G$ (Pa).
    fn shear_modulus(&self) -> f64;
    /// Checks the parameters: an error naming the first one out of its range.
    fn validate(&self) -> Result<(), MaterialError>;
    /// The flow-stress formula for a validated model and state, without the
    /// checks: what a model implements. Callers use
    /// [`StrengthModel::flow_stress`]; the material-point update, which checks
    /// model and state once, calls this in its radial-return iteration.
    fn flow_stress_unchecked<T: Real>(&self, s: &StrengthInput<T>) -> T;
    /// The failure-strain formula (`None` without damage) for a validated
    /// model, state and finite triaxiality, without the checks.
    fn failure_strain_unchecked<T: Real>(&self, _s: &StrengthInput<T>, _triaxiality: T) -> Option<T> {
        None
    }
    /// Flow stress $\sigma_y \ge 0$ (Pa); an error for invalid parameters
    /// ([`StrengthModel::validate`]), an invalid state ([`StrengthInput::check`])
    /// or a state that overflows the model.
    fn flow_stress<T: Real>(&self, s: &StrengthInput<T>) -> Result<T, MaterialError> {
        self.validate()?;
        s.check(self.name())?;
        finite_result(self.name(), "flow stress (Pa)", self.flow_stress_unchecked(s))
    }
    /// Failure strain $\varepsilon_f > 0$ (infinite: no damage) at stress
    /// triaxiality $\sigma_m/\sigma_{eq}$, or `None` without damage; an error
    /// for invalid parameters, state or a non-finite triaxiality.
    fn failure_strain<T: Real>(&self, s: &StrengthInput<T>, triaxiality: T) -> Result<Option<T>, MaterialError> {
        self.validate()?;
        s.check(self.name())?;
        input(self.name(), "triaxiality", triaxiality.value(), triaxiality.is_finite(), "finite")?;
        match self.failure_strain_unchecked(s, triaxiality) {
            Some(ef) => failure_strain_result(self.name(), ef),
            None => Ok(None),
        }
    }
    /// Most negative pressure the material sustains (Pa, ≤ 0) at damage `d`.
    fn min_pressure(&self, _d: f64) -> f64 {
        f64::NEG_INFINITY
    }
    /// Bulking factor $\beta$ and bulk modulus $K_1$ (JH-2), if the model bulks.
    fn bulking(&self) -> Option<(f64, f64)> {
        None
    }
}

/// Elastic–perfectly plastic: constant yield stress $Y$.
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticPerfectlyPlastic {
    /// Name.
    pub name: String,
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    /// Yield stress (Pa).
    pub yield_stress: f64,
}

impl StrengthModel for ElasticPerfectlyPlastic {
    fn name(&self) -> &str {
        &self.name
    }
    fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }
    fn validate(&self) -> Result<(), MaterialError> {
        positive(&self.name, "shear_modulus", self.shear_modulus)?;
        non_negative(&self.name, "yield_stress", self.yield_stress)
    }
    fn flow_stress_unchecked<T: Real>(&self, _s: &StrengthInput<T>) -> T {
        T::c(self.yield_stress)
    }
}

/// Johnson–Cook damage parameters $D_1..D_5$:
/// $\varepsilon_f = [D_1 + D_2 e^{D_3 \sigma^*}][1 + D_4 \ln\dot\varepsilon^*][1 + D_5 T^*]$,
/// $\sigma^* = \sigma_m/\sigma_{eq}$ (Johnson & Cook, Eng. Fract. Mech. 21 (1985) 31–48).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JohnsonCookDamage {
    /// $D_1$.
    pub d1: f64,
    /// $D_2$.
    pub d2: f64,
    /// $D_3$.
    pub d3: f64,
    /// $D_4$.
    pub d4: f64,
    /// $D_5$.
    pub d5: f64,
}

/// Johnson–Cook flow stress
/// $\sigma_y = (A + B\varepsilon_p^n)(1 + C\ln\dot\varepsilon^*)(1 - T^{*m})$,
/// $\dot\varepsilon^* = \max(\dot\varepsilon/\dot\varepsilon_0, 1)$ (rates below the
/// reference rate do not soften, the LS-DYNA convention), $T^* = (T - T_r)/(T_m - T_r)$
/// clamped to $[0, 1]$ (no strength at and above melt, no extra hardening
/// below $T_r$). Johnson & Cook, 7th Int. Symp. Ballistics (1983) 541–547.
///
/// Parameters: $A, B, C \ge 0$, $n, m > 0$, $0 < T_r < T_m$, $\dot\varepsilon_0 > 0$,
/// $G > 0$, damage constants finite. The failure strain is floored at 1e-6
/// (a negative product of the damage factors means immediate failure).
#[derive(Clone, Debug, PartialEq)]
pub struct JohnsonCook {
    /// Name.
    pub name: String,
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    /// $A$ (Pa).
    pub a: f64,
    /// $B$ (Pa).
    pub b: f64,
    /// $n$.
    pub n: f64,
    /// $C$.
    pub c: f64,
    /// $m$.
    pub m: f64,
    /// Reference temperature $T_r$ (K).
    pub t_ref: f64,
    /// Melting temperature $T_m$ (K).
    pub t_melt: f64,
    /// Reference strain rate $\dot\varepsilon_0$ (1/s).
    pub rate_ref: f64,
    /// Damage, if modelled.
    pub damage: Option<JohnsonCookDamage>,
}

impl JohnsonCook {
    fn homologous<T: Real>(&self, t: T) -> T {
        ((t - T::c(self.t_ref)) / T::c(self.t_melt - self.t_ref)).max(T::zero()).min(T::one())
    }
    fn log_rate<T: Real>(&self, rate: T) -> T {
        (rate / T::c(self.rate_ref)).max(T::one()).ln()
    }
}

impl StrengthModel for JohnsonCook {
    fn name(&self) -> &str {
        &self.name
    }
    fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }
    fn validate(&self) -> Result<(), MaterialError> {
        let name = &self.name;
        positive(name, "shear_modulus", self.shear_modulus)?;
        non_negative(name, "a", self.a)?;
        non_negative(name, "b", self.b)?;
        positive(name, "n", self.n)?;
        non_negative(name, "c", self.c)?;
        positive(name, "m", self.m)?;
        positive(name, "t_ref", self.t_ref)?;
        param(name, "t_melt", self.t_melt, self.t_melt > self.t_ref && self.t_melt.is_finite(), "> t_ref and finite")?;
        positive(name, "rate_ref", self.rate_ref)?;
        if let Some(d) = &self.damage {
            for (field, v) in [("d1", d.d1), ("d2", d.d2), ("d3", d.d3), ("d4", d.d4), ("d5", d.d5)] {
                finite(name, field, v)?;
            }
        }
        Ok(())
    }
    fn flow_stress_unchecked<T: Real>(&self, s: &StrengthInput<T>) -> T {
        if s.damage.value() >= 1.0 {
            return T::zero();
        }
        let eps = s.plastic_strain;
        let hard = T::c(self.a) + T::c(self.b) * if eps.value() > 0.0 { eps.powf(self.n) } else { T::zero() };
        let rate = T::one() + T::c(self.c) * self.log_rate(s.strain_rate);
        let ts = self.homologous(s.temperature);
        let thermal = T::one() - if ts.value() > 0.0 { ts.powf(self.m) } else { T::zero() };
        hard * rate * thermal
    }
    fn failure_strain_unchecked<T: Real>(&self, s: &StrengthInput<T>, triax: T) -> Option<T> {
        let d = self.damage?;
        let ef = (T::c(d.d1) + T::c(d.d2) * (T::c(d.d3) * triax).exp())
            * (T::one() + T::c(d.d4) * self.log_rate(s.strain_rate))
            * (T::one() + T::c(d.d5) * self.homologous(s.temperature));
        Some(ef.max(T::c(1e-6)))
    }
    fn min_pressure(&self, d: f64) -> f64 {
        if d >= 1.0 { 0.0 } else { f64::NEG_INFINITY }
    }
}

/// JH-2 (Johnson & Holmquist 1994, AIP Conf. Proc. 309, 981): normalised
/// strength $\sigma^* = \sigma^*_i - D(\sigma^*_i - \sigma^*_f)$ with
/// $\sigma^*_i = A(P^* + T^*)^N(1 + C\ln\dot\varepsilon^*)$,
/// $\sigma^*_f = \min(B P^{*M}(1 + C\ln\dot\varepsilon^*), \sigma^*_{f,\max})$,
/// $\sigma = \sigma^*\sigma_{HEL}$, $\sigma_{HEL} = \tfrac32(HEL - P_{HEL})$,
/// $P^* = P/P_{HEL}$, $T^* = T/P_{HEL}$; failure strain
/// $\varepsilon^f_p = D_1 (P^* + T^*)^{D_2}$ (at least `eps_f_min`); bulking
/// factor $\beta$. As in LS-DYNA, HEL and $P_{HEL}$ are taken as given
/// normalisers (many published sets are not self-consistent).
///
/// Parameters: $0 < P_{HEL} <$ HEL, $A, B, C, M, N, D_1, D_2 \ge 0$,
/// $T \ge 0$, $\sigma^*_{f,\max} > 0$, $\varepsilon_{f,\min} \ge 0$,
/// $\beta \in [0, 1]$, $K_1 > 0$, $\dot\varepsilon_0 > 0$, $G > 0$.
#[derive(Clone, Debug, PartialEq)]
pub struct JohnsonHolmquist2 {
    /// Name.
    pub name: String,
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    /// $A$.
    pub a: f64,
    /// $B$.
    pub b: f64,
    /// $C$.
    pub c: f64,
    /// $M$.
    pub m: f64,
    /// $N$.
    pub n: f64,
    /// Maximum tensile hydrostatic pressure $T$ (Pa, positive).
    pub tensile_strength: f64,
    /// $\sigma^*_{f,\max}$ (normalised).
    pub sf_max: f64,
    /// Hugoniot elastic limit (Pa).
    pub hel: f64,
    /// Pressure at the HEL (Pa).
    pub p_hel: f64,
    /// $D_1$.
    pub d1: f64,
    /// $D_2$.
    pub d2: f64,
    /// Smallest failure strain.
    pub eps_f_min: f64,
    /// Bulking factor $\beta \in [0, 1]$.
    pub beta: f64,
    /// Bulk modulus $K_1$ (Pa), for bulking.
    pub k1: f64,
    /// Reference strain rate (1/s).
    pub rate_ref: f64,
}

impl JohnsonHolmquist2 {
    /// $\sigma_{HEL} = \tfrac32 (HEL - P_{HEL})$ (Pa).
    pub fn sigma_hel(&self) -> f64 {
        1.5 * (self.hel - self.p_hel)
    }
    fn rate_factor<T: Real>(&self, rate: T) -> T {
        T::one() + T::c(self.c) * (rate / T::c(self.rate_ref)).max(T::one()).ln()
    }
    /// Normalised intact strength $\sigma^*_i(P^*)$.
    pub fn intact<T: Real>(&self, p_star: T, rate: T) -> T {
        let x = p_star + T::c(self.tensile_strength / self.p_hel);
        if x.value() <= 0.0 { T::zero() } else { T::c(self.a) * x.powf(self.n) * self.rate_factor(rate) }
    }
    /// Normalised fractured strength $\sigma^*_f(P^*)$.
    pub fn fractured<T: Real>(&self, p_star: T, rate: T) -> T {
        if p_star.value() <= 0.0 {
            T::zero()
        } else {
            (T::c(self.b) * p_star.powf(self.m) * self.rate_factor(rate)).min(T::c(self.sf_max))
        }
    }
}

impl StrengthModel for JohnsonHolmquist2 {
    fn name(&self) -> &str {
        &self.name
    }
    fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }
    fn validate(&self) -> Result<(), MaterialError> {
        let name = &self.name;
        positive(name, "shear_modulus", self.shear_modulus)?;
        positive(name, "p_hel", self.p_hel)?;
        param(name, "hel", self.hel, self.hel > self.p_hel && self.hel.is_finite(), "> p_hel and finite")?;
        for (field, v) in [
            ("a", self.a),
            ("b", self.b),
            ("c", self.c),
            ("m", self.m),
            ("n", self.n),
            ("d1", self.d1),
            ("d2", self.d2),
            ("tensile_strength", self.tensile_strength),
            ("eps_f_min", self.eps_f_min),
        ] {
            non_negative(name, field, v)?;
        }
        positive(name, "sf_max", self.sf_max)?;
        param(name, "beta", self.beta, (0.0..=1.0).contains(&self.beta), "in [0, 1]")?;
        positive(name, "k1", self.k1)?;
        positive(name, "rate_ref", self.rate_ref)
    }
    fn flow_stress_unchecked<T: Real>(&self, s: &StrengthInput<T>) -> T {
        let ps = s.pressure / T::c(self.p_hel);
        let d = s.damage;
        let si = self.intact(ps, s.strain_rate);
        let sf = self.fractured(ps, s.strain_rate);
        ((si - d * (si - sf)) * T::c(self.sigma_hel())).max(T::zero())
    }
    fn failure_strain_unchecked<T: Real>(&self, s: &StrengthInput<T>, _triax: T) -> Option<T> {
        let x = s.pressure / T::c(self.p_hel) + T::c(self.tensile_strength / self.p_hel);
        let ef = if x.value() > 0.0 { T::c(self.d1) * x.powf(self.d2) } else { T::zero() };
        Some(ef.max(T::c(self.eps_f_min.max(1e-12))))
    }
    fn min_pressure(&self, d: f64) -> f64 {
        -self.tensile_strength * (1.0 - d.clamp(0.0, 1.0))
    }
    fn bulking(&self) -> Option<(f64, f64)> {
        Some((self.beta, self.k1))
    }
}
