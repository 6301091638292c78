//! Epstein (1924) free-molecular drag $F = \delta\frac{4\pi}{3} r^2 \rho\,\bar c\,\Delta u$,
//! $\bar c = \sqrt{8RT/\pi}$; $\delta = 1$ for specular and $1 + \pi/8$ for diffuse
//! reflection (P. S. Epstein, Phys. Rev. 23 (1924) 710). With
//! $\lambda = (\mu/p)\sqrt{\pi R T/2}$ this is $f = 2\delta/(9\,Kn)$.

use super::{DragInput, DragLaw, LawError, check_input, check_parameter, finite_positive};
use crate::real::Real;

/// Epstein drag with accommodation factor $\delta$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Epstein {
    /// $\delta$: 1 (specular) to $1 + \pi/8$ (diffuse).
    pub delta: f64,
}

impl Epstein {
    /// Diffuse reflection, $\delta = 1 + \pi/8$.
    pub const DIFFUSE: Self = Self { delta: 1.0 + std::f64::consts::PI / 8.0 };
    /// Specular reflection, $\delta = 1$.
    pub const SPECULAR: Self = Self { delta: 1.0 };
}

impl DragLaw for Epstein {
    fn name(&self) -> &'static str {
        "Epstein"
    }
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        s.check(self.name())?;
        check_parameter(
            self.name(),
            "delta",
            self.delta,
            (1.0..=1.0 + std::f64::consts::PI / 8.0).contains(&self.delta),
            "[1, 1 + pi/8]",
        )?;
        check_input(self.name(), "Kn", s.kn.value(), s.kn.value() > 0.0, "> 0 (free-molecular law)")?;
        finite_positive(self.name(), s, T::c(2.0 * self.delta / 9.0) / s.kn)
    }
}
