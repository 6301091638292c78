//! Schiller–Naumann (1933): $C_D = \frac{24}{Re}(1 + 0.15 Re^{0.687})$ for
//! $Re < 1000$, $C_D = 0.44$ above (Clift, Grace & Weber, *Bubbles, Drops and
//! Particles*, 1978, Table 5.2).

use super::{DragInput, DragLaw, LawError, finite_positive};
use crate::real::Real;

/// Schiller–Naumann drag.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SchillerNaumann;

impl DragLaw for SchillerNaumann {
    fn name(&self) -> &'static str {
        "Schiller-Naumann"
    }
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        s.check(self.name())?;
        let f = if s.re.value() < 1000.0 {
            T::one() + T::c(0.15) * if s.re.value() > 0.0 { s.re.powf(0.687) } else { T::zero() }
        } else {
            T::c(0.44 / 24.0) * s.re
        };
        finite_positive(self.name(), s, f)
    }
}
