//! Material models for particle impact: equations of state, strength and
//! damage, and the material-point update that advances them.
//!
//! * [`EquationOfState`]: [`IdealGasEos`], [`StiffenedGas`], [`MieGruneisen`]
//!   (linear $U_s$–$u_p$ Hugoniot reference, compression and tension branches),
//!   [`Jh2Polynomial`] (with the bulking pressure carried in the state);
//!   [`hugoniot`] solves flyer-plate impacts by impedance matching.
//! * [`StrengthModel`]: [`ElasticPerfectlyPlastic`], [`JohnsonCook`] (with
//!   Johnson–Cook damage), [`JohnsonHolmquist2`] (JH-2, with damage and bulking).
//! * [`update_material_point`]: hypoelastic Jaumann-rate stress update with
//!   radial return, damage, plastic-work heating and pressure.
//! * [`AnyEos`], [`AnyStrength`], [`Material`]: enum dispatch over the
//!   models, so a mixed cell holds a list of materials of any kind; a
//!   [`Material`] is built from any card (`Material::from(ofhc_copper())`).
//! * [`cards`]: the five materials of the aerosol-deposition study with the
//!   source and provenance of every parameter.
//!
//! Units are SI: Pa, K, kg/m³, J/kg, s. Stresses are positive in tension,
//! pressure positive in compression ($\sigma = -p\,I + s$).

mod any;
pub mod cards;
mod eos;
pub mod hugoniot;
mod point_update;
mod strength;
mod validate;

pub use any::{AnyEos, AnyStrength, Material};
pub use eos::{EquationOfState, IdealGasEos, Jh2Polynomial, MieGruneisen, StiffenedGas};
pub use point_update::{
    MAX_STRAIN_INCREMENT, MaterialPoint, PointUpdateInfo, ThermalProperties, update_material_point,
};
pub use strength::{
    ElasticPerfectlyPlastic, JohnsonCook, JohnsonCookDamage, JohnsonHolmquist2, StrengthInput, StrengthModel,
};

use thiserror::Error;

/// Errors of material evaluation, naming the material and the state.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum MaterialError {
    /// The state lies outside the model's domain (e.g. beyond the Hugoniot singularity).
    #[error("{material}: {reason} (density {density} kg/m^3, energy {energy} J/kg)")]
    OutOfDomain {
        /// Material name.
        material: String,
        /// What is wrong.
        reason: String,
        /// Density (kg/m³).
        density: f64,
        /// Specific internal energy (J/kg).
        energy: f64,
    },
    /// A parameter is invalid.
    #[error("{material}: invalid parameter `{field}`: {reason}")]
    InvalidParameter {
        /// Material name.
        material: String,
        /// Parameter.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A state or step input (temperature, strain rate, time step, …) is out of range.
    #[error("{material}: {quantity} = {value:e} is outside the allowed range ({range})")]
    InvalidInput {
        /// Material name.
        material: String,
        /// The quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: &'static str,
    },
    /// The update produced a non-finite value.
    #[error("{material}: non-finite {what} after the update; state {state:?}")]
    NonFinite {
        /// Material name.
        material: String,
        /// Which quantity.
        what: &'static str,
        /// The state (density, energy, temperature, plastic strain, damage, pressure, bulking, deviatoric stress).
        state: Vec<f64>,
    },
}
