//! Boundary conditions on the faces of the box.
//!
//! The hydrocode sees a boundary through (i) the forces on the boundary
//! nodes and (ii) the material that crosses a boundary face in the remap:
//!
//! * [`BoxBoundary::Reflecting`]: symmetry plane or rigid wall; the normal
//!   node velocity is zero, so no volume crosses. The axis of an
//!   axisymmetric grid is one.
//! * [`BoxBoundary::Transmitting`]: zero-gradient ghost cells (a copy of the
//!   adjacent cell) push on the boundary nodes, so a uniform state leaves
//!   without reflection at normal incidence and material flows out (or in,
//!   with the adjacent cell's state).
//! * [`BoxBoundary::Absorbing`]: a viscous (impedance) boundary after
//!   Lysmer & Kuhlemeyer (J. Eng. Mech. Div. ASCE 95 (1969) 859): the
//!   boundary nodes feel the interior cells and the traction
//!   $t = -Z_n (u\cdot n)\,n - Z_t\,(u - (u\cdot n)\,n)$ with the
//!   longitudinal and shear impedances $Z_n = \rho c_L$, $Z_t = \sqrt{\rho G}$
//!   of the adjacent cells, applied implicitly (unconditionally stable). The
//!   medium outside is taken at rest and stress-free (no ambient pressure:
//!   a gas at pressure $p_0$ would drift out at about $p_0/Z$), which suits
//!   solids and void. Plane longitudinal and shear waves at normal incidence
//!   leave nearly without reflection (elastic waves in
//!   `tests/hydro/impact.rs`: within 3 % of their amplitude); oblique waves
//!   reflect more. Where the face meets a transmitting face, its corner
//!   nodes count the ghost cells in the dashpot as in their load and mass.
//!   Material flows out (or in) as through a transmitting face; the work the
//!   traction takes is
//!   [`super::HydroStats::absorbed_energy`].
//! * [`BoxBoundary::FixedVelocity`]: the boundary nodes move with the given
//!   velocity (a piston, or inflow with the adjacent cell's state).

use super::HydroError;

/// The condition on one face of the box.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum BoxBoundary<const D: usize> {
    /// Symmetry plane / rigid slip wall.
    Reflecting,
    /// Zero-gradient outflow (and inflow of the adjacent state).
    Transmitting,
    /// Viscous non-reflecting boundary (impedance traction, outflow).
    Absorbing,
    /// Boundary nodes move with this velocity (m/s).
    FixedVelocity(#[serde(with = "serde_arrays")] [f64; D]),
}

mod serde_arrays {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};
    pub fn serialize<S: Serializer, const D: usize>(v: &[f64; D], s: S) -> Result<S::Ok, S::Error> {
        v.as_slice().serialize(s)
    }
    pub fn deserialize<'de, De: Deserializer<'de>, const D: usize>(d: De) -> Result<[f64; D], De::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        v.try_into().map_err(|_| serde::de::Error::custom(format!("expected {D} velocity components")))
    }
}

/// The conditions on the `2 D` faces: `faces[d][0]` at the lower end of
/// direction `d`, `faces[d][1]` at the upper end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxBoundaries<const D: usize> {
    /// Per direction, (lower, upper).
    pub faces: [[BoxBoundary<D>; 2]; D],
}

impl<const D: usize> BoxBoundaries<D> {
    /// The same condition on every face.
    pub fn all(b: BoxBoundary<D>) -> Self {
        Self { faces: [[b; 2]; D] }
    }
    /// Sets the condition on side `side` (0 lower, 1 upper) of direction `d`.
    pub fn with(mut self, d: usize, side: usize, b: BoxBoundary<D>) -> Self {
        self.faces[d][side] = b;
        self
    }
    /// Checks velocities are finite.
    pub fn validate(&self) -> Result<(), HydroError> {
        for d in 0..D {
            for s in 0..2 {
                if let BoxBoundary::FixedVelocity(v) = self.faces[d][s]
                    && v.iter().any(|x| !x.is_finite())
                {
                    return Err(HydroError::invalid("boundary velocity", f64::NAN, "finite"));
                }
            }
        }
        Ok(())
    }
    /// Whether the face (d, side) is transmitting (zero-gradient ghosts).
    pub fn transmits(&self, d: usize, side: usize) -> bool {
        matches!(self.faces[d][side], BoxBoundary::Transmitting)
    }
    /// Whether the face (d, side) is absorbing.
    pub fn absorbs(&self, d: usize, side: usize) -> bool {
        matches!(self.faces[d][side], BoxBoundary::Absorbing)
    }
}
