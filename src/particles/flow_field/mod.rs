//! Gas flow fields that particles fly through.
//!
//! A [`FlowField`] gives the gas state at a point and time, or `None` outside
//! the field. Analytic fields, for verification and for scenes that need only
//! estimates:
//!
//! * [`UniformFlow`];
//! * [`LinearShear`], $\mathbf u = (G y, 0)$;
//! * [`StagnationFlow`], plane stagnation-point flow against the wall $y = 0$,
//!   $\mathbf u = (a x, -a y)$ (Hiemenz inviscid outer flow);
//! * [`AxisymmetricStagnationFlow`], $\mathbf u = (a x, a y, -2 a z)$ against the
//!   wall $z = 0$ (3-D);
//! * [`NozzleJet`]: a channel and a quasi-1-D isentropic converging slit nozzle (subsonic
//!   branch of the area–Mach relation, choked at the throat) feeding a model
//!   free jet that spreads linearly at a given half-angle and expands
//!   isentropically (supersonic branch) until it reaches the back pressure,
//!   then holds that state. The model has no shocks: it underestimates the
//!   over-expansion of a real under-expanded plume (which reaches Mach ≈ 10 in
//!   the aerosol-deposition CFD) and is meant only as the cheapest fidelity
//!   level. Its velocity follows the streamlines $y/h(x) = $ const of the
//!   channel, $\tan\varphi = (y/h)\,h'(x)$, at the isentropic speed, so the
//!   flow follows the walls, and its channel and nozzle walls are surfaces
//!   for the tracker ([`NozzleJet::walls`]).
//!
//! And a computed field: [`EulerDgField`], an Euler DG solution sampled at the
//! particle position (point location and the DG interpolant, `dg::Sampler`).
//!
//! Isentropic relations: $T_0/T = 1 + \tfrac{\gamma-1}{2}M^2$,
//! $p_0/p = (T_0/T)^{\gamma/(\gamma-1)}$,
//! $A/A^* = \frac1M\big[\tfrac{2}{\gamma+1}(1 + \tfrac{\gamma-1}{2}M^2)\big]^{\frac{\gamma+1}{2(\gamma-1)}}$
//! (NACA Report 1135, 1953).

mod dg_field;
mod nozzle_jet;

use crate::particles::tracker::TrackerError;

pub use dg_field::EulerDgField;
pub use nozzle_jet::{
    CHANNEL_WALL_TAG, NOZZLE_WALL_TAG, NozzleJet, TabulatedNozzleJet, area_ratio, mach_from_area_ratio,
};

/// The gas state at a point (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasState<const D: usize> {
    /// Density (kg/m³).
    pub density: f64,
    /// Velocity (m/s).
    pub velocity: [f64; D],
    /// Pressure (Pa).
    pub pressure: f64,
    /// Temperature (K).
    pub temperature: f64,
    /// Dynamic viscosity (Pa s).
    pub viscosity: f64,
}

impl<const D: usize> GasState<D> {
    /// Checks density, pressure, temperature and viscosity positive and
    /// finite and the velocity finite; `field` names the state in the error.
    pub fn validate(&self, field: &'static str) -> Result<(), TrackerError> {
        let pos = |v: f64| v > 0.0 && v.is_finite();
        if pos(self.density)
            && pos(self.pressure)
            && pos(self.temperature)
            && pos(self.viscosity)
            && self.velocity.iter().all(|v| v.is_finite())
        {
            Ok(())
        } else {
            Err(TrackerError::InvalidParameter {
                field,
                reason: format!(
                    "{self:?}: density, pressure, temperature and viscosity must be positive and finite, the velocity finite"
                ),
            })
        }
    }
}

/// Checks $\gamma > 1$ and $R > 0$ (finite).
pub(crate) fn validate_gas(gamma: f64, r_gas: f64) -> Result<(), TrackerError> {
    if !(gamma > 1.0 && gamma.is_finite()) {
        return Err(TrackerError::InvalidParameter { field: "gamma", reason: format!("{gamma} must exceed 1") });
    }
    if !(r_gas > 0.0 && r_gas.is_finite()) {
        return Err(TrackerError::InvalidParameter {
            field: "r_gas",
            reason: format!("{r_gas} J/(kg K) must be positive and finite"),
        });
    }
    Ok(())
}

/// A gas flow field.
pub trait FlowField<const D: usize>: Sync {
    /// The state at `x` (m) and `t` (s), or `None` outside the field.
    fn state(&self, x: &[f64; D], t: f64) -> Option<GasState<D>>;
    /// Whether `x` lies in the field at `t`: exactly where
    /// [`FlowField::state`] is `Some` (the default asks it; fields override it
    /// with a cheaper test). The tracker ends a particle that leaves the field
    /// with `Outcome::LeftField`.
    fn contains(&self, x: &[f64; D], t: f64) -> bool {
        self.state(x, t).is_some()
    }
    /// Checks the field's parameters (the tracker calls it before a run); the
    /// default accepts, for fields whose every state is checked where it is made.
    fn validate(&self) -> Result<(), TrackerError> {
        Ok(())
    }
    /// Ratio of specific heats.
    fn gamma(&self) -> f64;
    /// Specific gas constant (J/(kg K)).
    fn gas_constant(&self) -> f64;
}

/// A uniform state everywhere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformFlow<const D: usize> {
    /// The state.
    pub state: GasState<D>,
    /// $\gamma$.
    pub gamma: f64,
    /// $R$ (J/(kg K)).
    pub r_gas: f64,
}

impl<const D: usize> FlowField<D> for UniformFlow<D> {
    fn state(&self, _x: &[f64; D], _t: f64) -> Option<GasState<D>> {
        Some(self.state)
    }
    fn validate(&self) -> Result<(), TrackerError> {
        validate_gas(self.gamma, self.r_gas)?;
        self.state.validate("state")
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}

fn validate_rate(field: &'static str, rate: f64) -> Result<(), TrackerError> {
    if rate.is_finite() {
        Ok(())
    } else {
        Err(TrackerError::InvalidParameter { field, reason: format!("{rate} 1/s must be finite") })
    }
}

/// Linear shear $\mathbf u = (G y, 0)$ with otherwise uniform properties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearShear {
    /// The state at $y = 0$ (its velocity is ignored).
    pub base: GasState<2>,
    /// Shear rate $G$ (1/s).
    pub shear_rate: f64,
    /// $\gamma$.
    pub gamma: f64,
    /// $R$ (J/(kg K)).
    pub r_gas: f64,
}

impl FlowField<2> for LinearShear {
    fn state(&self, x: &[f64; 2], _t: f64) -> Option<GasState<2>> {
        Some(GasState { velocity: [self.shear_rate * x[1], 0.0], ..self.base })
    }
    fn validate(&self) -> Result<(), TrackerError> {
        validate_gas(self.gamma, self.r_gas)?;
        validate_rate("shear_rate", self.shear_rate)?;
        self.base.validate("base")
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}

/// Plane stagnation-point flow $\mathbf u = (a x, -a y)$ above the wall $y = 0$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StagnationFlow {
    /// Thermodynamic state (its velocity is ignored).
    pub base: GasState<2>,
    /// Strain rate $a$ (1/s).
    pub strain_rate: f64,
    /// $\gamma$.
    pub gamma: f64,
    /// $R$ (J/(kg K)).
    pub r_gas: f64,
}

impl FlowField<2> for StagnationFlow {
    fn state(&self, x: &[f64; 2], _t: f64) -> Option<GasState<2>> {
        (x[1] >= 0.0).then(|| GasState { velocity: [self.strain_rate * x[0], -self.strain_rate * x[1]], ..self.base })
    }
    fn contains(&self, x: &[f64; 2], _t: f64) -> bool {
        x[1] >= 0.0
    }
    fn validate(&self) -> Result<(), TrackerError> {
        validate_gas(self.gamma, self.r_gas)?;
        validate_rate("strain_rate", self.strain_rate)?;
        self.base.validate("base")
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}

/// Axisymmetric stagnation-point flow $\mathbf u = (a x, a y, -2 a z)$ above
/// the wall $z = 0$ (Homann's inviscid outer flow); on the axis a Stokes
/// particle obeys $\tau \ddot z + \dot z + 2 a z = 0$ and reaches the wall only
/// for $St = a\tau > 1/8$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisymmetricStagnationFlow {
    /// Thermodynamic state (its velocity is ignored).
    pub base: GasState<3>,
    /// Strain rate $a$ (1/s).
    pub strain_rate: f64,
    /// $\gamma$.
    pub gamma: f64,
    /// $R$ (J/(kg K)).
    pub r_gas: f64,
}

impl FlowField<3> for AxisymmetricStagnationFlow {
    fn state(&self, x: &[f64; 3], _t: f64) -> Option<GasState<3>> {
        let a = self.strain_rate;
        (x[2] >= 0.0).then(|| GasState { velocity: [a * x[0], a * x[1], -2.0 * a * x[2]], ..self.base })
    }
    fn contains(&self, x: &[f64; 3], _t: f64) -> bool {
        x[2] >= 0.0
    }
    fn validate(&self) -> Result<(), TrackerError> {
        validate_gas(self.gamma, self.r_gas)?;
        validate_rate("strain_rate", self.strain_rate)?;
        self.base.validate("base")
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}
