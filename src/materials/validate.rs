//! Input checks shared by the material models: every parameter and state is
//! checked before use, and a bad one is a [`MaterialError`] naming it and its
//! allowed range.

use super::MaterialError;

/// `Ok` if `ok`, else [`MaterialError::InvalidParameter`] for `field` = `value`
/// with the allowed `range` (e.g. "> 0 and finite").
#[inline]
pub(crate) fn param(
    material: &str,
    field: &'static str,
    value: f64,
    ok: bool,
    range: &str,
) -> Result<(), MaterialError> {
    if ok { Ok(()) } else { Err(param_error(material, field, value, range)) }
}

// The error paths are cold and out of line, so that the checks in the hot
// material update stay a few compares and branches.
#[cold]
#[inline(never)]
fn param_error(material: &str, field: &'static str, value: f64, range: &str) -> MaterialError {
    MaterialError::InvalidParameter { material: material.into(), field, reason: format!("{value:e} must be {range}") }
}

#[cold]
#[inline(never)]
fn input_error(material: &str, quantity: &'static str, value: f64, range: &'static str) -> MaterialError {
    MaterialError::InvalidInput { material: material.into(), quantity, value, range }
}

/// A parameter that must be positive and finite.
#[inline]
pub(crate) fn positive(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value > 0.0 && value.is_finite(), "> 0 and finite")
}

/// A parameter that must be non-negative and finite.
#[inline]
pub(crate) fn non_negative(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value >= 0.0 && value.is_finite(), ">= 0 and finite")
}

/// A parameter that must be finite.
#[inline]
pub(crate) fn finite(material: &str, field: &'static str, value: f64) -> Result<(), MaterialError> {
    param(material, field, value, value.is_finite(), "finite")
}

/// `Ok` if `ok`, else [`MaterialError::InvalidInput`] for the state quantity
/// `quantity` = `value` with its allowed `range`.
#[inline]
pub(crate) fn input(
    material: &str,
    quantity: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), MaterialError> {
    if ok { Ok(()) } else { Err(input_error(material, quantity, value, range)) }
}
