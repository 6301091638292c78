//! Eulerian multi-material shock hydrodynamics: a Lagrangian step on a
//! staggered grid, then a conservative remap back to the fixed grid (the
//! two-step scheme of CTH, McGlaun, Thompson & Elrick, Int. J. Impact Eng.
//! 10 (1990) 351; Benson, CMAME 99 (1992) 235).
//!
//! **Layout.** Nodes carry the velocity $u_p$; cells carry, per material $k$
//! (including void), the volume $V_k$, mass $m_k$, specific internal energy
//! $e_k$ and the fields strength needs (deviatoric stress, plastic strain,
//! damage, JH-2 bulking). The volume fraction is $f_k = V_k/V$.
//!
//! **Lagrangian step** (compatible, Caramana, Burton, Shashkov & Whalen, JCP
//! 146 (1998) 227). With corner vectors $\partial V_z/\partial x_p$ ([`HydroGrid`]),
//! node masses $m_p = \sum_z M_z/2^D$, cell pressure $p_z$ and artificial
//! viscosity $q_z$:
//! $$m_p\,(u_p^{n+1} - u_p^n) = \Delta t \sum_z (p_z + q_z)\,\frac{\partial V_z}{\partial x_p},\qquad
//!   \sum_k m_k\,(e_k^{n+1} - e_k^n) = -(p_z + q_z)\,\Delta V_z,\quad
//!   \Delta V_z = \Delta t\sum_p \frac{\partial V_z}{\partial x_p}\cdot u_p^{n+1/2},$$
//! with $u^{n+1/2} = (u^n + u^{n+1})/2$, so that kinetic plus internal energy
//! is conserved to round-off. The pressure is time-centred by a predictor
//! half step. $q = \bar\rho\,(c_q^2 L^2 (\nabla\cdot u)^2 + c_l\,c\,L\,|\nabla\cdot u|)$
//! in compression (von Neumann & Richtmyer, J. Appl. Phys. 21 (1950) 232;
//! Landshoff, LA-1930 (1955)), $L = \min_d h_d$; the default coefficients
//! $c_q = 1.2$, $c_l = 0.06$ are Abaqus/Explicit's ($b_2$, $b_1$ of its
//! "Bulk viscosity" section, which uses this form).
//!
//! **Remap** (directionally split, order alternating between steps): cell
//! quantities are fluxed through the faces with the volume swept by the
//! Lagrangian motion, second-order with the van Leer-type limiter of
//! CloverLeaf's `advec_cell` (Mallinson et al., CUG 2013); in mixed donor
//! cells the material volumes in the flux slab come from Youngs' PLIC
//! (`hydro/plic.rs`), materials reconstructed "onion-skin" in their order in the
//! material list. Node momentum is remapped on the dual grid with the same
//! limiter, and the kinetic energy the remap loses goes into internal
//! energy (DeBar, UCID-17366 (1974)), so total energy stays conserved.
//!
//! **Mixed cells**: [`MixedCellClosure::VolumeWeighted`] (each material
//! keeps its state, $p = \sum_k f_k p_k$, CTH's default) and
//! [`MixedCellClosure::PressureEquilibrium`] (volumes relaxed to a common
//! pressure, Miller & Puckett, JCP 128 (1996) 134; the relaxation exchanges
//! $\bar p\,\Delta V_k$ so energy is conserved). `docs/theory/hydro.md` has
//! the details and the references.
//!
//! **Strength**: materials with a shear modulus add their deviator to the
//! node forces ($\sigma = -(p + q)I + s$, the cell deviator from
//! [`MixedCellStrength`]), predicted half a step ahead like the pressure, with
//! the deviatoric work put into the materials' energy so that total energy
//! stays conserved; the deviators, plastic strains and damage are advanced by
//! [`crate::materials::update_material_point`]. Planar and r–z geometry.

mod boundary;
mod closure;
mod elvira;
mod fracture;
pub mod grid;
pub mod impact;
mod lagrange;
mod output;
mod params;
mod plic;
mod remap;
mod solver;
mod state;
mod stats;
mod strength;
mod tracers;

pub use boundary::{BoxBoundaries, BoxBoundary};
pub use grid::{Geometry, HydroGrid};
pub use params::{HydroParams, InterfaceReconstruction, MixedCellClosure, MixedCellStrength};
pub use solver::Hydro;
pub use state::{CellFill, MaterialCells, Phase};
pub use stats::{HydroStats, StepLimit, Totals};
pub use tracers::{Tracer, TracerSample};

use thiserror::Error;

/// Errors of the hydrocode, naming the parameter, or the time, cell and
/// material where a run failed.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum HydroError {
    /// A parameter is out of its range.
    #[error("invalid hydro parameter `{name}` = {value:e}: allowed {range}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: &'static str,
    },
    /// A combination the hydrocode does not (yet) support, with the reason.
    #[error("unsupported: {what}")]
    Unsupported {
        /// What, and why.
        what: String,
    },
    /// Two parts do not fit together (sizes, material counts).
    #[error("size mismatch: {what}: expected {expected}, got {got}")]
    SizeMismatch {
        /// What was compared.
        what: &'static str,
        /// Expected size.
        expected: usize,
        /// Given size.
        got: usize,
    },
    /// A material model failed on a cell's state.
    #[error("t = {time:e} s, cell {cell:?}, material {material} ({name}): {source}")]
    Material {
        /// Simulation time (s).
        time: f64,
        /// The cell (multi-index, padded with zeros beyond D).
        cell: [usize; 3],
        /// The material's index in the list.
        material: usize,
        /// The material's name.
        name: String,
        /// The model's error.
        source: Box<crate::materials::MaterialError>,
    },
    /// A state became inadmissible (negative mass or volume, non-finite value).
    #[error(
        "t = {time:e} s, cell {cell:?}, material {material}: {what} (volume {volume:e}, mass {mass:e}, energy {energy:e})"
    )]
    InvalidState {
        /// Simulation time (s).
        time: f64,
        /// The cell.
        cell: [usize; 3],
        /// The material.
        material: usize,
        /// What is wrong.
        what: String,
        /// Material volume.
        volume: f64,
        /// Material mass.
        mass: f64,
        /// Material specific internal energy.
        energy: f64,
    },
    /// The pressure-equilibrium iteration did not converge.
    #[error(
        "t = {time:e} s, cell {cell:?}: pressure equilibrium not reached in {iterations} iterations (spread {spread:e} Pa)"
    )]
    Equilibrium {
        /// Simulation time (s).
        time: f64,
        /// The cell.
        cell: [usize; 3],
        /// Iterations made.
        iterations: usize,
        /// Remaining pressure spread.
        spread: f64,
    },
    /// The time step fell below the smallest allowed.
    #[error("t = {time:e} s: time step {dt:e} s below the minimum {min:e} s, limited by {limit:?} in cell {cell:?}")]
    StepCollapsed {
        /// Simulation time (s).
        time: f64,
        /// The step.
        dt: f64,
        /// The minimum.
        min: f64,
        /// What limited it.
        limit: StepLimit,
        /// The limiting cell.
        cell: [usize; 3],
    },
}

impl HydroError {
    pub(crate) fn invalid(name: &'static str, value: f64, range: &'static str) -> Self {
        Self::InvalidParameter { name, value, range }
    }
}

/// A multi-index padded to three entries, for messages.
pub(crate) fn pad<const D: usize>(i: [usize; D]) -> [usize; 3] {
    let mut out = [0; 3];
    out[..D].copy_from_slice(&i);
    out
}
