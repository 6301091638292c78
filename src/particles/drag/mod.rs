//! Drag laws, one file per law, generic over [`Real`].
//!
//! | law | valid for |
//! |---|---|
//! | [`Stokes`] | $Re \ll 1$, continuum ($Kn \ll 1$), $M \ll 1$ |
//! | [`SchillerNaumann`] | $Re < 800$, continuum, incompressible |
//! | [`StokesCunningham`] | $Re \ll 1$, any $Kn$, $M \ll 1$ (Davies, Allen–Raabe constants) |
//! | [`Epstein`] | free molecular ($Kn \gg 1$), $M \ll 1$ |
//! | [`Henderson`] | continuum to rarefied, sub- to supersonic (1976) |
//! | [`Loth`] | continuum to rarefied, sub- to supersonic (2008, with Harrison's errata) |

mod cunningham;
mod epstein;
mod henderson;
mod loth;
mod schiller_naumann;
mod stokes;

pub use cunningham::{CunninghamConstants, StokesCunningham};
pub use epstein::Epstein;
pub use henderson::Henderson;
pub use loth::Loth;
pub use schiller_naumann::SchillerNaumann;
pub use stokes::Stokes;

use crate::real::Real;

/// Errors of the drag and heat-transfer laws: an input or parameter outside
/// its range, named with the range.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum LawError {
    /// A state input (Re, M, Kn, γ, Pr, …) outside its range.
    #[error("{law}: {quantity} = {value:e} is outside the allowed range ({range})")]
    InvalidInput {
        /// The law.
        law: &'static str,
        /// The quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: &'static str,
    },
    /// In-range inputs whose combination the law cannot evaluate (overflow).
    #[error("{law}: no finite positive value at Re = {re:e}, M = {mach:e}, Kn = {kn:e} (got {value:e})")]
    Overflow {
        /// The law.
        law: &'static str,
        /// Reynolds number.
        re: f64,
        /// Mach number.
        mach: f64,
        /// Knudsen number.
        kn: f64,
        /// The value computed.
        value: f64,
    },
    /// A model parameter outside its range.
    #[error("{law}: parameter `{field}` = {value:e} is outside the allowed range ({range})")]
    InvalidParameter {
        /// The law.
        law: &'static str,
        /// The parameter.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: &'static str,
    },
}

/// `Ok` if `ok`, else [`LawError::InvalidInput`].
pub(crate) fn check_input(
    law: &'static str,
    quantity: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), LawError> {
    if ok { Ok(()) } else { Err(LawError::InvalidInput { law, quantity, value, range }) }
}

/// A law's value, or an error where the inputs, each in range, combine to a
/// value the formula cannot represent (an overflow at extreme Re, M or Kn).
pub(crate) fn finite_positive<T: Real>(law: &'static str, s: &DragInput<T>, f: T) -> Result<T, LawError> {
    if f.is_finite() && f.value() > 0.0 {
        Ok(f)
    } else {
        Err(LawError::Overflow { law, re: s.re.value(), mach: s.mach.value(), kn: s.kn.value(), value: f.value() })
    }
}

/// `Ok` if `ok`, else [`LawError::InvalidParameter`].
pub(crate) fn check_parameter(
    law: &'static str,
    field: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), LawError> {
    if ok { Ok(()) } else { Err(LawError::InvalidParameter { law, field, value, range }) }
}

/// The dimensionless state a drag law sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragInput<T> {
    /// Particle Reynolds number $\rho|\Delta u|d/\mu$.
    pub re: T,
    /// Particle Mach number $|\Delta u|/a$.
    pub mach: T,
    /// Knudsen number $\lambda/d$ (fixes $M/Re = Kn\sqrt{2/(\pi\gamma)}$ as $\Delta u \to 0$).
    pub kn: T,
    /// Ratio of specific heats $\gamma$.
    pub gamma: f64,
    /// Sphere-to-gas temperature ratio $T_w/T$.
    pub wall_temperature_ratio: f64,
}

impl DragInput<f64> {
    /// The input at `re` > 0 and `mach` ≥ 0 with the Knudsen number of the
    /// identity $Kn = \sqrt{\pi\gamma/2}\,M/Re$ (Harrison 2021) and $T_w = T$;
    /// an error where that identity does not define $Kn$ ($Re = 0$: give the
    /// Knudsen number directly) or an input is out of range.
    pub fn from_re_mach(re: f64, mach: f64, gamma: f64) -> Result<Self, LawError> {
        check_input("drag input", "Re", re, re > 0.0 && re.is_finite(), "> 0 and finite (Kn = sqrt(pi gamma/2) M/Re)")?;
        let kn = (std::f64::consts::PI * gamma / 2.0).sqrt() * mach / re;
        let s = Self { re, mach, kn, gamma, wall_temperature_ratio: 1.0 };
        s.check("drag input")?;
        Ok(s)
    }
}

impl<T: Real> DragInput<T> {
    /// Checks the state for `law`: $Re, M, Kn \ge 0$ and finite, $\gamma > 1$,
    /// $T_w/T > 0$ (finite).
    pub fn check(&self, law: &'static str) -> Result<(), LawError> {
        let (re, m, kn) = (self.re.value(), self.mach.value(), self.kn.value());
        let nonneg = |x: f64| x >= 0.0 && x.is_finite();
        check_input(law, "Re", re, nonneg(re), ">= 0 and finite")?;
        check_input(law, "M", m, nonneg(m), ">= 0 and finite")?;
        check_input(law, "Kn", kn, nonneg(kn), ">= 0 and finite")?;
        check_input(law, "gamma", self.gamma, self.gamma > 1.0 && self.gamma.is_finite(), "> 1 and finite")?;
        let tw = self.wall_temperature_ratio;
        check_input(law, "T_w/T", tw, tw > 0.0 && tw.is_finite(), "> 0 and finite")
    }
    /// $M/Re$, from the Knudsen number so that it stays finite as $\Delta u \to 0$.
    pub fn mach_over_re(&self) -> T {
        self.kn * T::c((2.0 / (std::f64::consts::PI * self.gamma)).sqrt())
    }
    /// Molecular speed ratio $S = M\sqrt{\gamma/2}$.
    pub fn speed_ratio(&self) -> T {
        self.mach * T::c((0.5 * self.gamma).sqrt())
    }
}

/// A drag law.
pub trait DragLaw: Send + Sync {
    /// Name for reports.
    fn name(&self) -> &'static str;
    /// The Stokes correction factor $f = C_D Re / 24$ (finite as $Re \to 0$);
    /// an error for an input out of range ([`DragInput::check`], and each
    /// law's own limits) or an invalid parameter.
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError>;
    /// The drag coefficient $C_D = 24 f / Re$, for $Re > 0$.
    fn cd<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        check_input(self.name(), "Re", s.re.value(), s.re.value() > 0.0, "> 0 (C_D = 24 f/Re)")?;
        Ok(T::c(24.0) * self.stokes_factor(s)? / s.re)
    }
}
