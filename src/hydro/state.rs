//! The materials of a run and their per-cell fields.

use crate::materials::{EquationOfState, Material, MaterialError, StrengthModel};

/// One entry of a run's material list: a material or void.
#[derive(Clone, Debug, PartialEq)]
pub enum Phase {
    /// A material from [`crate::materials`].
    Material(Box<Material>),
    /// Empty space: no mass, no pressure.
    Void,
}

impl Phase {
    /// A material.
    pub fn material(m: impl Into<Material>) -> Self {
        Self::Material(Box::new(m.into()))
    }
    /// The name (the material's, or "void").
    pub fn name(&self) -> &str {
        match self {
            Self::Material(m) => m.name(),
            Self::Void => "void",
        }
    }
    /// Whether this is void.
    pub fn is_void(&self) -> bool {
        matches!(self, Self::Void)
    }
    /// Whether the material has strength (its deviatoric fields are remapped).
    pub fn has_strength(&self) -> bool {
        match self {
            Self::Material(_) => self.shear_modulus() > 0.0,
            Self::Void => false,
        }
    }
    /// Shear modulus (Pa); zero for fluids and void.
    pub(crate) fn shear_modulus(&self) -> f64 {
        match self {
            Self::Material(m) => m.strength.shear_modulus(),
            Self::Void => 0.0,
        }
    }
    /// Pressure (Pa) at density `rho` and energy `e`; zero for void.
    pub(crate) fn pressure(&self, rho: f64, e: f64) -> Result<f64, MaterialError> {
        match self {
            Self::Material(m) => m.eos.pressure(rho, e),
            Self::Void => Ok(0.0),
        }
    }
    /// Pressure (Pa) and sound speed (m/s); zeros for void.
    pub(crate) fn pressure_and_sound_speed(&self, rho: f64, e: f64) -> Result<(f64, f64), MaterialError> {
        match self {
            Self::Material(m) => m.eos.pressure_and_sound_speed(rho, e),
            Self::Void => Ok((0.0, 0.0)),
        }
    }
    /// Temperature (K) where the EOS defines it.
    pub(crate) fn temperature(&self, rho: f64, e: f64) -> Result<Option<f64>, MaterialError> {
        match self {
            Self::Material(m) => m.eos.temperature(rho, e),
            Self::Void => Ok(None),
        }
    }
}

/// The fields of one material in every cell (structure of arrays). The
/// deviatoric stress (Voigt order xx, yy, zz, yz, xz, xy), plastic strain
/// and damage of materials with strength are advanced in the Lagrangian
/// step (`hydro/strength.rs`) and remapped, mass-weighted.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MaterialCells {
    /// Volume of the material in the cell (m³, per radian in r–z).
    pub volume: Vec<f64>,
    /// Mass (kg).
    pub mass: Vec<f64>,
    /// Specific internal energy (J/kg).
    pub energy: Vec<f64>,
    /// Deviatoric stress (Pa).
    pub stress: Vec<[f64; 6]>,
    /// Equivalent plastic strain.
    pub plastic_strain: Vec<f64>,
    /// Damage in [0, 1].
    pub damage: Vec<f64>,
    /// JH-2 bulking pressure $\Delta P$ (Pa), added to the EOS pressure; zero
    /// for every other model.
    pub bulking: Vec<f64>,
}

impl MaterialCells {
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            volume: vec![0.0; n],
            mass: vec![0.0; n],
            energy: vec![0.0; n],
            stress: vec![[0.0; 6]; n],
            plastic_strain: vec![0.0; n],
            damage: vec![0.0; n],
            bulking: vec![0.0; n],
        }
    }
    /// Density in cell `c` (0 where the material is absent).
    pub fn density(&self, c: usize) -> f64 {
        if self.volume[c] > 0.0 { self.mass[c] / self.volume[c] } else { 0.0 }
    }
}

/// What one material fills of a cell at the start: volume fraction,
/// density (kg/m³) and specific internal energy (J/kg).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CellFill {
    /// Volume fraction in [0, 1].
    pub fraction: f64,
    /// Density (kg/m³), > 0 where the fraction is positive (ignored for void).
    pub density: f64,
    /// Specific internal energy (J/kg).
    pub energy: f64,
}

impl CellFill {
    /// The whole cell.
    pub fn full(density: f64, energy: f64) -> Self {
        Self { fraction: 1.0, density, energy }
    }
}
