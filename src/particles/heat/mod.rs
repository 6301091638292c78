//! Particle heat-transfer laws: the Nusselt number $Nu = h d / k$.
//!
//! * [`RanzMarshall`]: $Nu = 2 + 0.6 Re^{1/2} Pr^{1/3}$ (Ranz & Marshall, Chem.
//!   Eng. Prog. 48 (1952) 141) \[R\], continuum;
//! * [`CarlsonHoglund`]: $Nu = Nu_0 / (1 + 3.42\, M\, Nu_0/(Re\,Pr))$,
//!   $Nu_0 = 2 + 0.459 Re^{0.55} Pr^{0.33}$ (Carlson & Hoglund, AIAA J. 2 (1964)
//!   1980) \[R\], rarefied and compressible; $M/Re$ from the Knudsen number so it
//!   stays finite as $\Delta u \to 0$.

use crate::particles::drag::{DragInput, LawError, check_input, finite_positive};
use crate::real::Real;

/// A heat-transfer law.
pub trait HeatTransferLaw: Send + Sync {
    /// Name for reports.
    fn name(&self) -> &'static str;
    /// $Nu$ at the particle state and Prandtl number `pr` (> 0, finite); an
    /// error for an input out of range ([`DragInput::check`]).
    fn nusselt<T: Real>(&self, s: &DragInput<T>, pr: f64) -> Result<T, LawError>;
}

fn check<T: Real>(law: &'static str, s: &DragInput<T>, pr: f64) -> Result<(), LawError> {
    s.check(law)?;
    check_input(law, "Pr", pr, pr > 0.0 && pr.is_finite(), "> 0 and finite")
}

/// Ranz–Marshall.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RanzMarshall;

impl HeatTransferLaw for RanzMarshall {
    fn name(&self) -> &'static str {
        "Ranz-Marshall"
    }
    fn nusselt<T: Real>(&self, s: &DragInput<T>, pr: f64) -> Result<T, LawError> {
        check(self.name(), s, pr)?;
        finite_positive(self.name(), s, T::c(2.0) + T::c(0.6 * pr.powf(1.0 / 3.0)) * s.re.sqrt())
    }
}

/// Carlson–Hoglund.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CarlsonHoglund;

impl HeatTransferLaw for CarlsonHoglund {
    fn name(&self) -> &'static str {
        "Carlson-Hoglund"
    }
    fn nusselt<T: Real>(&self, s: &DragInput<T>, pr: f64) -> Result<T, LawError> {
        check(self.name(), s, pr)?;
        let re = s.re;
        let nu0 = T::c(2.0) + T::c(0.459 * pr.powf(0.33)) * if re.value() > 0.0 { re.powf(0.55) } else { T::zero() };
        finite_positive(self.name(), s, nu0 / (T::one() + T::c(3.42 / pr) * s.mach_over_re() * nu0))
    }
}
