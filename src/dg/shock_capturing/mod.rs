//! Shock capturing and positivity for DG of degree $N \ge 1$.
//!
//! * [`SubcellBlending`]: a [`crate::dg::VolumeIntegral`] that blends the
//!   high-order volume term (weak or split form) with a first-order finite
//!   volume on the LGL subcells, element by element, by a factor
//!   $\alpha_e$ from a [`BlendingIndicator`]: the modal energy indicator
//!   [`HennemannGassner`] (Hennemann, Rueda-Ramírez, Hindenlang & Gassner,
//!   J. Comput. Phys. 426 (2021) 109935) on a chosen [`IndicatorVariable`]
//!   (ρp by default), or a [`FixedBlending`]. Any [`crate::riemann`] flux
//!   serves the subcell faces.
//! * [`ArtificialViscosity`]: an added operator $\nabla\cdot(\varepsilon\nabla\mathbf u)$
//!   through the second-order operator, with $\varepsilon$ per element from
//!   a [`ViscositySensor`] ([`PerssonPeraire`]'s modal sensor and ramp,
//!   [`HartmannResidual`]'s residual-based viscosity, or a
//!   [`FixedViscosity`]), made continuous through the vertices, capped,
//!   and in the step limit.
//! * [`ZhangShuLimiter`]: the positivity-preserving limiter of Zhang & Shu
//!   (J. Comput. Phys. 229 (2010) 8918) as a [`crate::dg::StageLimiter`],
//!   with its Courant number and a [`BoundsMonitor`] (minimum density,
//!   pressure and $p\rho^{-\gamma}$ over the run or each step).
//!
//! **The positivity-preserving variant** is the blending with the limiter:
//! the element means of the blended scheme change only through the element
//! face fluxes (both volume terms telescope), so they are the means of the
//! DG scheme that Zhang & Shu prove admissible under the limiter's Courant
//! number ([`ZhangShuLimiter::courant_number`] for the Rusanov flux,
//! [`ZhangShuLimiter::courant_number_hll`] for HLL-type fluxes, in the wave
//! speeds of every stage); the limiter then moves the nodes toward the mean. The blending
//! keeps oscillations down, the limiter keeps the nodes admissible. How
//! each is chosen, what they cost and where they fail: `docs/theory/shock-capturing.md`.
//!
//! The indicator $\alpha$ is in the operator's
//! [`crate::dg::HyperbolicOperator::volume_cache`] after each right-hand
//! side ([`SubcellBlending::alpha_per_node`] for VTK output).

mod artificial_viscosity;
mod hartmann;
mod indicator;
mod persson_peraire;
mod subcell_blending;
mod subcell_rusanov;
mod zhang_shu;

pub use artificial_viscosity::{
    ArtificialViscosity, ConservedDiffusion, ElementData, ElementViscosity, FixedViscosity, SENSOR_FLOOR,
    ViscosityFields, ViscositySensor,
};
pub use hartmann::{HARTMANN_CAP_SCALE, HARTMANN_CONSTANT, HARTMANN_EXPONENT, HARTMANN_ROUND_OFF, HartmannResidual};
pub use indicator::{
    BlendingIndicator, Component, Density, DensityTimesPressure, FixedBlending, HennemannGassner, IndicatorVariable,
    Pressure, SHARPNESS, THRESHOLD_A, THRESHOLD_C, modal_energy,
};
pub use persson_peraire::{PP_RAMP_HALF_WIDTH, PP_THRESHOLD_OFFSET, PP_VISCOSITY_SCALE, PerssonPeraire};
pub use subcell_blending::{BLENDING_CACHE_LEN, SubcellBlending};
pub use zhang_shu::{Bounds, BoundsMonitor, ZhangShuLimiter};

/// Calls `f(m, [i0, i1, i2])` for every node `m` of a tensor element with
/// `n` nodes per direction in `D` directions (unused indices 0), in storage
/// order, without integer division.
#[inline(always)]
pub(crate) fn for_each_tensor_node<const D: usize>(n: usize, mut f: impl FnMut(usize, [usize; 3])) {
    let (n1, n2) = (if D > 1 { n } else { 1 }, if D > 2 { n } else { 1 });
    let mut m = 0;
    for i2 in 0..n2 {
        for i1 in 0..n1 {
            for i0 in 0..n {
                f(m, [i0, i1, i2]);
                m += 1;
            }
        }
    }
}
