//! Run statistics and conserved totals.

/// What limited a time step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum StepLimit {
    /// The sound-speed (and viscosity) Courant condition.
    #[default]
    SoundSpeed,
    /// The advection Courant condition.
    Advection,
    /// The relative volume change.
    VolumeChange,
    /// The growth limit from the previous step.
    Growth,
    /// The requested end time or the initial step.
    EndTime,
}

/// Totals over the grid: mass per material, momentum, energies.
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Totals {
    /// Mass of each material (kg; per radian in r–z).
    pub mass: Vec<f64>,
    /// Momentum $\sum_p m_p u_p$ (kg m/s).
    pub momentum: Vec<f64>,
    /// Internal energy $\sum_k m_k e_k$ (J).
    pub internal_energy: f64,
    /// Kinetic energy $\sum_p m_p|u_p|^2/2$ (J).
    pub kinetic_energy: f64,
}

impl Totals {
    /// Total energy (J).
    pub fn energy(&self) -> f64 {
        self.internal_energy + self.kinetic_energy
    }
}

/// Statistics of a run.
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct HydroStats {
    /// Steps taken.
    pub steps: u64,
    /// Smallest step (s).
    pub dt_min: f64,
    /// Largest step (s).
    pub dt_max: f64,
    /// Sum of the steps (s).
    pub dt_sum: f64,
    /// Steps limited by each criterion: sound speed, advection, volume change, growth, end time.
    pub limits: [u64; 5],
    /// Cell updates (cells × steps).
    pub cell_updates: u64,
    /// Wall time in `step` (s).
    pub wall_seconds: f64,
    /// Mass each material lost through the box boundary (kg; negative: gained).
    pub mass_outflow: Vec<f64>,
    /// Tiny material fragments moved by the cleanup.
    pub cleanups: u64,
    /// Energy (J) the kinetic-energy fix did not apply because it would have
    /// taken cold material below zero internal energy: the total energy
    /// changes by minus this (zero wherever the gas is not cold).
    pub energy_fix_withheld: f64,
    /// Internal energy (J) the materials gained where a cell's void closed
    /// faster within a step than its start-of-step velocities foretold: the
    /// compression beyond the void goes to the materials, whose forces did
    /// not include it; the total energy changes by plus this.
    #[serde(default)]
    pub void_closure_energy: f64,
    /// Void insertions (cells and materials pulled beyond their tensile limit).
    #[serde(default)]
    pub void_insertions: u64,
    /// Energy (J) the tractions of absorbing faces took out
    /// ([`super::BoxBoundary::Absorbing`]): the total energy changes by
    /// minus this (besides what flows out).
    #[serde(default)]
    pub absorbed_energy: f64,
    /// EOS evaluations that failed on a trace of material (below 1e-6 of a
    /// cell) and were given zero pressure instead of stopping the run.
    #[serde(default)]
    pub trace_failures: u64,
}

impl HydroStats {
    /// Mean step (s).
    pub fn dt_mean(&self) -> f64 {
        if self.steps == 0 { 0.0 } else { self.dt_sum / self.steps as f64 }
    }
    /// Cell updates per wall second.
    pub fn cell_updates_per_second(&self) -> f64 {
        if self.wall_seconds > 0.0 { self.cell_updates as f64 / self.wall_seconds } else { 0.0 }
    }
    pub(crate) fn record(&mut self, dt: f64, limit: StepLimit, cells: usize) {
        if self.steps == 0 {
            self.dt_min = dt;
            self.dt_max = dt;
        }
        self.steps += 1;
        self.dt_min = self.dt_min.min(dt);
        self.dt_max = self.dt_max.max(dt);
        self.dt_sum += dt;
        self.limits[limit as usize] += 1;
        self.cell_updates += cells as u64;
    }
}
