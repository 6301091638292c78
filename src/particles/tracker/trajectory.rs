//! Sampled trajectories: every `every`-th particle's state at multiples of a
//! sampling interval (and at its end), for plots and ParaView (CSV).
//!
//! The sampled particles are integrated a second time, in a batch of their
//! own whose steps end on the sample times, so the impact records of the main
//! run are untouched; the two agree to the integration tolerance.

use serde::{Deserialize, Serialize};

/// Which particles' trajectories to record, and how often.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectorySampling {
    /// Record particles `0, every, 2 every, ...` (≥ 1).
    pub every: usize,
    /// Sampling interval (s, > 0).
    pub interval: f64,
}

/// One particle's sampled trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Particle index.
    pub particle: usize,
    /// Sample times (s).
    pub times: Vec<f64>,
    /// States at the sample times: position, velocity (and temperature), flat.
    pub states: Vec<f64>,
}

/// CSV of trajectories with columns `particle,t,x0..,v0..[,temperature]`.
pub fn trajectories_csv(dim: usize, trajectories: &[Trajectory]) -> String {
    let d = dim / 2;
    let mut s = String::from("particle,t");
    for k in 0..d {
        s.push_str(&format!(",x{k}"));
    }
    for k in 0..d {
        s.push_str(&format!(",v{k}"));
    }
    if dim % 2 == 1 {
        s.push_str(",temperature");
    }
    s.push('\n');
    for tr in trajectories {
        for (j, t) in tr.times.iter().enumerate() {
            s.push_str(&format!("{},{t}", tr.particle));
            for v in &tr.states[j * dim..(j + 1) * dim] {
                s.push_str(&format!(",{v}"));
            }
            s.push('\n');
        }
    }
    s
}
