//! Injection: start points on an inlet and start states at the local gas state.
//!
//! The aerosol-deposition study's scheme: the first `n_even` particles evenly
//! spaced along the inlet segment (both ends included), the rest uniformly
//! random along it (Xoshiro256++ seeded, so a seed fixes the run bitwise).

use super::{ParticleStart, TrackerError};
use crate::particles::flow_field::FlowField;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Start points on the segment `a`–`b` (any dimension): `n_even` evenly spaced
/// (both ends included), then `n - n_even` uniformly random (seeded with `seed`).
pub fn inject_on_segment<const D: usize>(
    a: [f64; D],
    b: [f64; D],
    n: usize,
    n_even: usize,
    seed: u64,
) -> Vec<[f64; D]> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let lerp = |s: f64| -> [f64; D] { std::array::from_fn(|k| a[k] + s * (b[k] - a[k])) };
    (0..n)
        .map(|i| {
            if i < n_even {
                lerp(if n_even > 1 { i as f64 / (n_even - 1) as f64 } else { 0.5 })
            } else {
                lerp(rng.random_range(0.0..1.0))
            }
        })
        .collect()
}

/// Start states at the local gas velocity and temperature; a point outside the
/// field is an error naming it.
pub fn at_gas_state<const D: usize, F: FlowField<D>>(
    field: &F,
    points: &[[f64; D]],
) -> Result<Vec<ParticleStart<D>>, TrackerError> {
    points
        .iter()
        .enumerate()
        .map(|(index, p)| match field.state(p, 0.0) {
            Some(g) => Ok(ParticleStart { position: *p, velocity: g.velocity, temperature: g.temperature }),
            None => Err(TrackerError::OutsideField { index, position: p.to_vec() }),
        })
        .collect()
}
