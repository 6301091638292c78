//! Shared set-ups: the study's drivers ([`kinspray_verification::drivers::hydro`]).

pub use kinspray_verification::drivers::hydro::*;

/// An ideal gas with this gamma.
pub fn gas(gamma: f64) -> kinspray::hydro::Phase {
    ideal_gas(gamma)
}
