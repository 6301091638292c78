//! Stokes drag with the Cunningham slip correction,
//! $f = 1/C_c$, $C_c = 1 + Kn_2\,[A_1 + A_2 e^{-A_3/Kn_2}]$, $Kn_2 = 2\lambda/d$.

use super::{DragInput, DragLaw, LawError, check_parameter, finite_positive};
use crate::real::Real;

/// Cunningham constants $A_1, A_2, A_3$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CunninghamConstants {
    /// $A_1$.
    pub a1: f64,
    /// $A_2$.
    pub a2: f64,
    /// $A_3$.
    pub a3: f64,
}

impl CunninghamConstants {
    /// Davies (1945), Proc. Phys. Soc. 57, 259: 1.257, 0.400, 1.10 \[R\]; the same
    /// constants that Loth (2008) writes as $f(Kn)$ \[V\].
    pub const DAVIES: Self = Self { a1: 1.257, a2: 0.400, a3: 1.10 };
    /// Allen & Raabe (1985), Aerosol Sci. Technol. 4, 269: 1.142, 0.558, 0.999 \[R\].
    pub const ALLEN_RAABE: Self = Self { a1: 1.142, a2: 0.558, a3: 0.999 };
}

/// Stokes–Cunningham drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StokesCunningham(pub CunninghamConstants);

impl StokesCunningham {
    /// The slip correction $C_c(Kn) \ge 1$ for $Kn \ge 0$ and non-negative
    /// constants (the formula; [`DragLaw::stokes_factor`] checks both).
    pub fn correction<T: Real>(&self, kn: T) -> T {
        let kn2 = T::c(2.0) * kn;
        let c = self.0;
        T::one() + kn2 * (T::c(c.a1) + T::c(c.a2) * (T::c(-c.a3) / kn2).exp())
    }
}

impl DragLaw for StokesCunningham {
    fn name(&self) -> &'static str {
        "Stokes-Cunningham"
    }
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        s.check(self.name())?;
        let c = self.0;
        for (field, v) in [("a1", c.a1), ("a2", c.a2), ("a3", c.a3)] {
            check_parameter(self.name(), field, v, v >= 0.0 && v.is_finite(), ">= 0 and finite")?;
        }
        finite_positive(self.name(), s, T::one() / self.correction(s.kn))
    }
}
