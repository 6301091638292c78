//! Parameters of the hydrocode.

use super::HydroError;

/// How a mixed cell's materials share the cell's volume change and pressure.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum MixedCellClosure {
    /// Each material keeps its own density and energy; the volume change is
    /// shared in proportion to the volume fractions (equal strain); the cell
    /// pressure is $\sum_k f_k p_k$ with void counting as zero (CTH's default, `mmp0`).
    VolumeWeighted,
    /// After every step the materials' volumes are relaxed to a common
    /// pressure: $\Delta V_k = V_k(p_k - \bar p)/B_k$ with $B_k = \rho_k c_k^2$
    /// and $\bar p = \sum (V_k p_k/B_k)/\sum(V_k/B_k)$, each step clamped to half
    /// the volume, energy exchanged as $-\bar p\,\Delta V_k$ (Miller & Puckett,
    /// JCP 128 (1996) 134), iterated until
    /// $\max_k|p_k - \bar p| \le$ `tolerance` $(|\bar p| + p_\mathrm{ref}) + 64\,\epsilon\max_k B_k$ with
    /// $p_\mathrm{ref} = \min_k B_k\cdot 10^{-6}$ (the last term is the round-off
    /// of the stiffest material's pressure, $\epsilon$ the machine epsilon); not converging in
    /// `max_iterations` is an error. Void and materials below a volume fraction
    /// of 1e-6 take no part (their volumes stay).
    PressureEquilibrium {
        /// Relative tolerance.
        tolerance: f64,
        /// Iteration limit.
        max_iterations: usize,
    },
}

impl MixedCellClosure {
    /// Pressure equilibrium to a relative 1e-6 in at most 100 iterations.
    pub fn pressure_equilibrium() -> Self {
        Self::PressureEquilibrium { tolerance: 1e-6, max_iterations: 100 }
    }
}

/// How a mixed cell's materials with strength share the cell's deviatoric
/// stress (the stress that enters the node forces). Every material with
/// strength updates its own deviator $s_k$ with its own model under the
/// cell's velocity gradient; the cell deviator is
/// $s = \sum_k f_k s_k / N$ over the materials with strength, and the
/// deviatoric work $\Delta t\,V\,s:\nabla u$ is shared as
/// $\Delta t\,V f_k\,s_k:\nabla u / N$. Under a common strain this is
/// a cell with the volume-fraction-weighted shear modulus and yield stress
/// of the CTH options (`../shared/reference/physics-models.md` §5.4; McGlaun,
/// Thompson & Elrick, IJIE 10 (1990) 351). Void weakens under neither: in a
/// cell with void the void-first share $\phi/(1 - f_v)$ of the Lagrangian step
/// scales the whole load (pressure, viscosity, deviator), so a cell of metal
/// and void carries $\phi$ times the metal's stress under both options, which
/// differ only in how fluids count. Materials with strength below a volume fraction of
/// 1e-6 take no part.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum MixedCellStrength {
    /// $N = 1$: fluids count as zero strength (CTH `mix=1`); a cell half
    /// water carries half the stress, and each material's mass takes the
    /// work of its own volume. The default.
    #[default]
    VolumeWeighted,
    /// $N = \sum_{k\ \mathrm{with\ strength}} f_k / (1 - f_v)$ (the share of
    /// the materials that have strength): fluids do not weaken the cell
    /// (CTH `mix=3`). Caution: a sliver of metal in a fluid cell then carries
    /// the full stress on the cell's faces and its small mass takes the
    /// cell's deviatoric work; a copper block crossing air does not survive
    /// that (its slivers reach negative energies within 20 ns), so it is not
    /// the default. (CTH's usual choice for impact is `mix=3`; its void
    /// handling is what the void-first share does here.)
    StrengthNormalised,
}

/// How the remap places a material's interface in a mixed donor cell (PLIC
/// normal; the plane constant always matches the cell's volume fraction).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum InterfaceReconstruction {
    /// Youngs' normal from the $3^D$ stencil (Youngs 1982): one pass over
    /// the stencil; first-order (its normal error at a line depends on the
    /// angle, not on the cell size). The default (CTH's).
    #[default]
    Youngs,
    /// ELVIRA (Pilliod & Puckett, JCP 199 (2004) 465): the candidate normal
    /// from column heights (6 in 2-D, 27 in 3-D, plus Youngs') whose plane
    /// best fits the $3^D$ block; reproduces lines exactly, second-order
    /// reconstruction in planar geometry (in r–z the fractions are volumes
    /// weighted by the radius, which the unit-cell planes do not see). 7
    /// (2-D) or 28 (3-D) plane fits per normal (each mixed donor face and
    /// material level) instead of one. `hydro/elvira.rs`.
    Elvira,
}

impl InterfaceReconstruction {
    /// Whether this is the default ([`InterfaceReconstruction::Youngs`]).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Parameters of [`super::Hydro`]; `Default` gives the documented defaults.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HydroParams {
    /// Sound-speed Courant number: $\Delta t \le C\,h_\mathrm{min}/\sqrt{c^2 + 2q/\rho}$ (0.5, BookLeaf's CFL safety).
    pub cfl: f64,
    /// Advection Courant number: $\Delta t \le C_u\,h_d/|u_d|$ (0.5, CloverLeaf's `dtu_safe`).
    pub advection_cfl: f64,
    /// Relative volume change per step: $\Delta t \le C_V V/|\dot V|$ (0.25, BookLeaf's divergence safety).
    pub volume_change: f64,
    /// Largest growth of the step from one step to the next (1.5, CloverLeaf's `dtrise`).
    pub growth: f64,
    /// First step (s); `None`: the stability limit times 0.1.
    pub initial_dt: Option<f64>,
    /// Smallest step before the run stops with an error (s).
    pub min_dt: f64,
    /// Quadratic artificial-viscosity coefficient $c_q$ (1.2, Abaqus/Explicit's default $b_2$).
    pub quadratic_viscosity: f64,
    /// Linear artificial-viscosity coefficient $c_l$ (0.06, Abaqus/Explicit's default $b_1$).
    pub linear_viscosity: f64,
    /// Mixed-cell closure.
    pub closure: MixedCellClosure,
    /// Mixed-cell strength (the cell deviator from the materials' deviators).
    #[serde(default)]
    pub strength: MixedCellStrength,
    /// Interface normals in mixed donor cells of the remap. Not written when
    /// it is the default, so the parameters of earlier runs serialise (and
    /// fingerprint checkpoints) as before.
    #[serde(default, skip_serializing_if = "InterfaceReconstruction::is_default")]
    pub interface: InterfaceReconstruction,
    /// Materials whose volume fraction falls below this are moved to the
    /// face neighbour holding most of them (mass and energy conserved); 1e-8.
    pub min_fraction: f64,
    /// Second-order (limited) remap; `false` gives first-order donor cell.
    pub second_order: bool,
    /// Puts the kinetic energy the momentum remap loses into internal energy (DeBar).
    pub kinetic_energy_fix: bool,
}

impl Default for HydroParams {
    fn default() -> Self {
        Self {
            cfl: 0.5,
            advection_cfl: 0.5,
            volume_change: 0.25,
            growth: 1.5,
            initial_dt: None,
            min_dt: 1e-30,
            quadratic_viscosity: 1.2,
            linear_viscosity: 0.06,
            closure: MixedCellClosure::VolumeWeighted,
            strength: MixedCellStrength::VolumeWeighted,
            interface: InterfaceReconstruction::Youngs,
            min_fraction: 1e-8,
            second_order: true,
            kinetic_energy_fix: true,
        }
    }
}

impl HydroParams {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), HydroError> {
        let check = |name, v: f64, ok: bool, range| {
            if ok && v.is_finite() { Ok(()) } else { Err(HydroError::invalid(name, v, range)) }
        };
        check("cfl", self.cfl, self.cfl > 0.0 && self.cfl <= 1.0, "(0, 1]")?;
        check("advection_cfl", self.advection_cfl, self.advection_cfl > 0.0 && self.advection_cfl <= 1.0, "(0, 1]")?;
        check("volume_change", self.volume_change, self.volume_change > 0.0 && self.volume_change < 1.0, "(0, 1)")?;
        check("growth", self.growth, self.growth >= 1.0, ">= 1")?;
        if let Some(dt) = self.initial_dt {
            check("initial_dt", dt, dt > 0.0, "> 0")?;
        }
        check("min_dt", self.min_dt, self.min_dt >= 0.0, ">= 0")?;
        check("quadratic_viscosity", self.quadratic_viscosity, self.quadratic_viscosity >= 0.0, ">= 0")?;
        check("linear_viscosity", self.linear_viscosity, self.linear_viscosity >= 0.0, ">= 0")?;
        check("min_fraction", self.min_fraction, self.min_fraction >= 0.0 && self.min_fraction < 0.5, "[0, 0.5)")?;
        if let MixedCellClosure::PressureEquilibrium { tolerance, max_iterations } = self.closure {
            check("closure tolerance", tolerance, tolerance > 0.0 && tolerance < 1.0, "(0, 1)")?;
            if max_iterations == 0 {
                return Err(HydroError::invalid("closure max_iterations", 0.0, ">= 1"));
            }
        }
        Ok(())
    }
}
