//! Stokes drag, $C_D = 24/Re$ (Stokes 1851), $f = 1$.

use super::{DragInput, DragLaw, LawError};
use crate::real::Real;

/// Stokes drag.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stokes;

impl DragLaw for Stokes {
    fn name(&self) -> &'static str {
        "Stokes"
    }
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        s.check(self.name())?;
        Ok(T::one())
    }
}
