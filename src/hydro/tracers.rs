//! Lagrangian tracers: points that move with the flow and record time
//! histories of pressure, velocity and stress.
//!
//! After every step a tracer moves by $\Delta t\,u(x)$ with $u$ the
//! multilinear interpolant of the node velocities at its position (forward
//! Euler with the end-of-step field; first order in time, exact in uniform
//! flow), and records the time, its position, the pressure of the cell it is
//! in, the interpolated velocity and the mass-weighted deviatoric stress of
//! the cell's materials. A tracer that leaves the box stops recording.

use super::{Hydro, HydroError};

/// One record of a tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracerSample<const D: usize> {
    /// Time (s).
    pub time: f64,
    /// Position (m).
    pub position: [f64; D],
    /// Pressure of the cell (Pa).
    pub pressure: f64,
    /// Velocity (m/s).
    pub velocity: [f64; D],
    /// Mass-weighted deviatoric stress of the cell's materials (Pa, Voigt order).
    pub stress: [f64; 6],
}

/// A tracer and its history.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracer<const D: usize> {
    /// Current position (m).
    pub position: [f64; D],
    /// Whether it is still inside the box.
    pub inside: bool,
    /// The records, one per step from when it was added.
    pub history: Vec<TracerSample<D>>,
}

impl<const D: usize> Hydro<D> {
    /// Adds a tracer at `x` (inside the box); returns its index. It records
    /// its first sample now.
    pub fn add_tracer(&mut self, x: [f64; D]) -> Result<usize, HydroError> {
        let (lo, hi) = (self.grid.lower(), self.grid.upper());
        if (0..D).any(|d| !(x[d] >= lo[d] && x[d] <= hi[d])) {
            return Err(HydroError::invalid("tracer position", x[0], "inside the box (every coordinate)"));
        }
        let mut t = Tracer { position: x, inside: true, history: Vec::new() };
        t.history.push(self.sample_at(x));
        self.tracers.push(t);
        Ok(self.tracers.len() - 1)
    }

    /// The tracers.
    pub fn tracers(&self) -> &[Tracer<D>] {
        &self.tracers
    }

    /// The cell holding `x` and its local coordinates in [0, 1]^D.
    fn locate(&self, x: [f64; D]) -> ([usize; D], [f64; D]) {
        let (lo, h, n) = (self.grid.lower(), self.grid.spacing(), self.grid.cells());
        let mut i = [0usize; D];
        let mut s = [0.0; D];
        for d in 0..D {
            let q = ((x[d] - lo[d]) / h[d]).clamp(0.0, n[d] as f64);
            i[d] = (q.floor() as usize).min(n[d] - 1);
            s[d] = q - i[d] as f64;
        }
        (i, s)
    }

    /// Multilinear interpolation of the node velocities at `x`.
    fn velocity_at(&self, x: [f64; D]) -> [f64; D] {
        let (i, s) = self.locate(x);
        let mut u = [0.0; D];
        for b in 0..(1usize << D) {
            let mut w = 1.0;
            for d in 0..D {
                w *= if (b >> d) & 1 == 1 { s[d] } else { 1.0 - s[d] };
            }
            let p = self.grid.node_index(std::array::from_fn(|d| i[d] + ((b >> d) & 1)));
            for d in 0..D {
                u[d] += w * self.velocity[p][d];
            }
        }
        u
    }

    fn sample_at(&self, x: [f64; D]) -> TracerSample<D> {
        let (i, _) = self.locate(x);
        let c = self.grid.cell_index(i);
        let mut stress = [0.0; 6];
        let mass: f64 = self.materials.iter().map(|m| m.mass[c]).sum();
        if mass > 0.0 {
            for m in &self.materials {
                for q in 0..6 {
                    stress[q] += m.mass[c] * m.stress[c][q] / mass;
                }
            }
        }
        TracerSample {
            time: self.time,
            position: x,
            pressure: self.work.pressure[c],
            velocity: self.velocity_at(x),
            stress,
        }
    }

    /// Moves the tracers by `dt` and records a sample (called after each step).
    pub(super) fn advance_tracers(&mut self, dt: f64) {
        let (lo, hi) = (self.grid.lower(), self.grid.upper());
        for k in 0..self.tracers.len() {
            if !self.tracers[k].inside {
                continue;
            }
            let x = self.tracers[k].position;
            let u = self.velocity_at(x);
            let new: [f64; D] = std::array::from_fn(|d| x[d] + dt * u[d]);
            if (0..D).any(|d| new[d] < lo[d] || new[d] > hi[d]) {
                self.tracers[k].inside = false;
                continue;
            }
            let s = self.sample_at(new);
            let t = &mut self.tracers[k];
            t.position = new;
            t.history.push(s);
        }
    }
}
