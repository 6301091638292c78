//! Helpers shared by the bad-input test files.

use proptest::prelude::*;

/// Any f64: NaN, the infinities, zero, moderate values of either sign and
/// arbitrary bit patterns.
pub fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        -1e12f64..1e12,
        proptest::num::f64::ANY,
    ]
}
