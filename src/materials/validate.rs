//! Input checks shared by the material models: every parameter and state is
//! checked before use, and a bad one is a [`MaterialError`] naming it and its
//! allowed range.

use super::MaterialError;

/// `Ok` if `ok`, else [`MaterialError::InvalidParameter`] for `field` = `value`
/// with the allowed `range` (e.g. "> 0 and finite").
pub(crate) fn param(
    material: &str,
    field: &'static str,
    value: f64,
    ok: bool,
    range: &str,
) -> Result<(), MaterialError> {
    if ok {
        Ok(())
    } else {
        Err(MaterialError::InvalidParameter {
            material: material.into(),
            field,
            reason: format!("{value:e} must be {range}"),
        })
    }
}

/// A parameter that must be positive and finite.
pub(crate) fn positive(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value > 0.0 && value.is_finite(), "> 0 and finite")
}

/// A parameter that must be non-negative and finite.
pub(crate) fn non_negative(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value >= 0.0 && value.is_finite(), ">= 0 and finite")
}

/// A parameter that must be finite.
pub(crate) fn finite(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value.is_finite(), "finite")
}

/// `Ok` if `ok`, else [`MaterialError::InvalidInput`] for the state quantity
/// `quantity` = `value` with its allowed `range`.
pub(crate) fn input(
    material: &str,
    quantity: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), MaterialError> {
    if ok { Ok(()) } else { Err(MaterialError::InvalidInput { material: material.into(), quantity, value, range }) }
}
