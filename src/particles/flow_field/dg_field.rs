//! A compressible-Euler DG solution as the gas field of the particle tracker.
//!
//! The conservative state is evaluated at the particle's position by
//! [`Sampler`] (point location and the DG interpolant), converted to
//! $(\rho, \mathbf v, p)$, $T = p/(\rho R)$, and $\mu(T)$ from a viscosity law.
//! Where the interpolated state is not admissible ($\rho \le 0$ or $p \le 0$,
//! possible next to unresolved shocks at high degree) or the point is outside
//! the mesh, [`FlowField::state`] returns `None`: the tracker stops a particle
//! that gets there with `Outcome::LeftField` (its time and position), and
//! [`EulerDgField::checked_state`] reports the reason.

use super::{FlowField, GasState};
use crate::dg::{DgError, DgSpace, Sampler};
use crate::equations::{ConservationLaw, Euler, StateError};
use crate::gas::ViscosityLaw;

/// A frozen (steady) Euler DG solution with a viscosity law.
#[derive(Clone, Debug)]
pub struct EulerDgField<const D: usize, const NV: usize, V> {
    sampler: Sampler<D>,
    u: Vec<[f64; NV]>,
    law: Euler<D>,
    viscosity: V,
}

impl<const D: usize, const NV: usize, V: ViscosityLaw> EulerDgField<D, NV, V>
where
    Euler<D>: ConservationLaw<D, NV>,
{
    /// The solution `u` (copied) on `space` of the Euler equations `law`,
    /// with `viscosity` for $\mu(T)$; an error if `u` is not of `space`
    /// (length) or the viscosity law is invalid.
    pub fn new(space: &DgSpace<D>, law: Euler<D>, u: &[[f64; NV]], viscosity: V) -> Result<Self, DgError> {
        space.check_len("u", u.len())?;
        viscosity.validate().map_err(|e| DgError::InvalidParameter { field: "viscosity", reason: e.to_string() })?;
        Ok(Self { sampler: Sampler::new(space), u: u.to_vec(), law, viscosity })
    }

    /// The state at `x`: `Ok(None)` outside the mesh, an error naming the
    /// interpolated state where it is not admissible.
    pub fn checked_state(&self, x: &[f64; D]) -> Result<Option<GasState<D>>, StateError> {
        // `u` has the sampler's length (checked in `new`).
        let Some(c) = self.sampler.sample(&self.u, x).ok().flatten() else { return Ok(None) };
        let w = self.law.primitive(&c)?;
        let temperature = w.pressure / (w.density * self.law.gas().gas_constant());
        // The law was validated in `new` and an admissible state has T > 0; a
        // temperature that still fails (non-finite) is an inadmissible state.
        let viscosity = self
            .viscosity
            .viscosity(temperature)
            .map_err(|_| StateError { state: c.to_vec(), reason: "no viscosity at this temperature" })?;
        Ok(Some(GasState { density: w.density, velocity: w.velocity, pressure: w.pressure, temperature, viscosity }))
    }
}

impl<const D: usize, const NV: usize, V: ViscosityLaw> FlowField<D> for EulerDgField<D, NV, V>
where
    Euler<D>: ConservationLaw<D, NV>,
{
    fn state(&self, x: &[f64; D], _t: f64) -> Option<GasState<D>> {
        self.checked_state(x).ok().flatten()
    }
    fn gamma(&self) -> f64 {
        self.law.gamma()
    }
    fn gas_constant(&self) -> f64 {
        self.law.gas().gas_constant()
    }
}
