//! Enum dispatch over the material models: [`AnyEos`], [`AnyStrength`] and a
//! [`Material`] built from any card, so a mixed cell can hold a list of
//! materials of different kinds (`Vec<Material>`) without trait objects
//! (the model traits have generic methods, which trait objects cannot have).

use super::cards::{CeramicCard, MetalCard};
use super::{
    ElasticPerfectlyPlastic, EquationOfState, IdealGasEos, Jh2Polynomial, JohnsonCook, JohnsonHolmquist2,
    MaterialError, MieGruneisen, StiffenedGas, StrengthInput, StrengthModel, ThermalProperties,
};
use crate::real::Real;

/// Any equation of state of the library.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum AnyEos {
    /// Ideal gas.
    IdealGas(IdealGasEos),
    /// Stiffened gas.
    StiffenedGas(StiffenedGas),
    /// Mie–Grüneisen.
    MieGruneisen(MieGruneisen),
    /// The JH-2 polynomial.
    Jh2Polynomial(Jh2Polynomial),
}

/// `match` over the variants of an [`AnyEos`], binding the model to `$m`.
macro_rules! each_eos {
    ($self:expr, $m:ident => $body:expr) => {
        match $self {
            AnyEos::IdealGas($m) => $body,
            AnyEos::StiffenedGas($m) => $body,
            AnyEos::MieGruneisen($m) => $body,
            AnyEos::Jh2Polynomial($m) => $body,
        }
    };
}

impl EquationOfState for AnyEos {
    fn name(&self) -> &str {
        each_eos!(self, m => m.name())
    }
    fn reference_density(&self) -> f64 {
        each_eos!(self, m => m.reference_density())
    }
    fn validate(&self) -> Result<(), MaterialError> {
        each_eos!(self, m => m.validate())
    }
    fn pressure<T: Real>(&self, rho: T, e: T) -> Result<T, MaterialError> {
        each_eos!(self, m => m.pressure(rho, e))
    }
    fn sound_speed(&self, rho: f64, e: f64) -> Result<f64, MaterialError> {
        each_eos!(self, m => m.sound_speed(rho, e))
    }
    fn pressure_and_sound_speed(&self, rho: f64, e: f64) -> Result<(f64, f64), MaterialError> {
        each_eos!(self, m => m.pressure_and_sound_speed(rho, e))
    }
    fn temperature(&self, rho: f64, e: f64) -> Result<Option<f64>, MaterialError> {
        each_eos!(self, m => m.temperature(rho, e))
    }
}

impl From<IdealGasEos> for AnyEos {
    fn from(m: IdealGasEos) -> Self {
        AnyEos::IdealGas(m)
    }
}
impl From<StiffenedGas> for AnyEos {
    fn from(m: StiffenedGas) -> Self {
        AnyEos::StiffenedGas(m)
    }
}
impl From<MieGruneisen> for AnyEos {
    fn from(m: MieGruneisen) -> Self {
        AnyEos::MieGruneisen(m)
    }
}
impl From<Jh2Polynomial> for AnyEos {
    fn from(m: Jh2Polynomial) -> Self {
        AnyEos::Jh2Polynomial(m)
    }
}

/// Any strength model of the library, or none (a fluid).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum AnyStrength {
    /// No deviatoric strength (gas, liquid): zero shear modulus and flow stress.
    Fluid,
    /// Elastic–perfectly plastic.
    ElasticPerfectlyPlastic(ElasticPerfectlyPlastic),
    /// Johnson–Cook with its damage model.
    JohnsonCook(JohnsonCook),
    /// Johnson–Holmquist 2.
    JohnsonHolmquist2(JohnsonHolmquist2),
}

/// `match` over the solid variants of an [`AnyStrength`], `$fluid` for [`AnyStrength::Fluid`].
macro_rules! each_strength {
    ($self:expr, $m:ident => $body:expr, fluid => $fluid:expr) => {
        match $self {
            AnyStrength::Fluid => $fluid,
            AnyStrength::ElasticPerfectlyPlastic($m) => $body,
            AnyStrength::JohnsonCook($m) => $body,
            AnyStrength::JohnsonHolmquist2($m) => $body,
        }
    };
}

impl StrengthModel for AnyStrength {
    fn name(&self) -> &str {
        each_strength!(self, m => m.name(), fluid => "fluid")
    }
    fn shear_modulus(&self) -> f64 {
        each_strength!(self, m => m.shear_modulus(), fluid => 0.0)
    }
    fn validate(&self) -> Result<(), MaterialError> {
        each_strength!(self, m => m.validate(), fluid => Ok(()))
    }
    fn flow_stress_unchecked<T: Real>(&self, s: &StrengthInput<T>) -> T {
        each_strength!(self, m => m.flow_stress_unchecked(s), fluid => T::zero())
    }
    fn failure_strain_unchecked<T: Real>(&self, s: &StrengthInput<T>, triaxiality: T) -> Option<T> {
        each_strength!(self, m => m.failure_strain_unchecked(s, triaxiality), fluid => None)
    }
    fn min_pressure(&self, d: f64) -> f64 {
        each_strength!(self, m => m.min_pressure(d), fluid => f64::NEG_INFINITY)
    }
    fn bulking(&self) -> Option<(f64, f64)> {
        each_strength!(self, m => m.bulking(), fluid => None)
    }
}

impl From<ElasticPerfectlyPlastic> for AnyStrength {
    fn from(m: ElasticPerfectlyPlastic) -> Self {
        AnyStrength::ElasticPerfectlyPlastic(m)
    }
}
impl From<JohnsonCook> for AnyStrength {
    fn from(m: JohnsonCook) -> Self {
        AnyStrength::JohnsonCook(m)
    }
}
impl From<JohnsonHolmquist2> for AnyStrength {
    fn from(m: JohnsonHolmquist2) -> Self {
        AnyStrength::JohnsonHolmquist2(m)
    }
}

/// One material of a cell: equation of state, strength and thermal
/// properties (`thermal` is `None` for a material without strength heating,
/// e.g. a gas).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// Equation of state.
    pub eos: AnyEos,
    /// Strength and damage.
    pub strength: AnyStrength,
    /// Thermal properties (plastic-work heating, melting).
    pub thermal: Option<ThermalProperties>,
}

impl Material {
    /// A fluid (no strength) with equation of state `eos`.
    pub fn fluid(eos: impl Into<AnyEos>) -> Self {
        Self { eos: eos.into(), strength: AnyStrength::Fluid, thermal: None }
    }

    /// The material's name (its strength model's, or its EOS's for a fluid).
    pub fn name(&self) -> &str {
        match self.strength {
            AnyStrength::Fluid => self.eos.name(),
            _ => self.strength.name(),
        }
    }

    /// Checks every model's parameters.
    pub fn validate(&self) -> Result<(), MaterialError> {
        self.eos.validate()?;
        self.strength.validate()?;
        if let Some(t) = &self.thermal {
            t.validate(self.name())?;
        }
        Ok(())
    }
}

impl From<MetalCard> for Material {
    fn from(c: MetalCard) -> Self {
        Self { eos: c.eos.into(), strength: c.strength.into(), thermal: Some(c.thermal) }
    }
}

impl From<CeramicCard> for Material {
    fn from(c: CeramicCard) -> Self {
        Self { eos: c.eos.into(), strength: c.strength.into(), thermal: Some(c.thermal) }
    }
}
