//! The critical-velocity search: a sweep of impact speeds, then bisection
//! between the last speed that does not deposit and the first that does.

use super::run::ImpactSummary;
use super::{ImpactOutcome, ImpactSetup};
use crate::hydro::HydroError;
use rayon::prelude::*;
use std::time::Instant;

/// What a search found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CvOutcome {
    /// A critical velocity between a speed that does not deposit and one that does.
    Found,
    /// The lowest speed of the sweep deposits: the critical velocity is at or below it.
    DepositsAtLowest,
    /// The particle rebounds at every speed of the sweep.
    ReboundsAtEveryVelocity,
    /// No speed deposits and some fracture the particle beyond identification.
    FracturesBeyondIdentification,
    /// No speed deposits, and some leave the particle neither stationary nor rebounding.
    Unsettled,
}

impl CvOutcome {
    /// The name used in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Found => "found",
            Self::DepositsAtLowest => "deposits-at-lowest",
            Self::ReboundsAtEveryVelocity => "rebounds-at-every-velocity",
            Self::FracturesBeyondIdentification => "fractures-beyond-identification",
            Self::Unsettled => "unsettled",
        }
    }
}

impl std::fmt::Display for CvOutcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A search: the impact (its velocity is replaced), the sweep and the tolerance.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalVelocitySearch {
    /// The impact; [`ImpactSetup::velocity`] is set by the search.
    pub setup: ImpactSetup,
    /// The sweep speeds (m/s), increasing (default 100, 150, …, 500).
    pub sweep: Vec<f64>,
    /// Bisection stops when the bracket is this narrow (m/s; default 10).
    pub tolerance: f64,
    /// Runs the sweep's impacts in parallel on the rayon pool (default true).
    pub parallel: bool,
}

impl CriticalVelocitySearch {
    /// The default search for `setup`.
    pub fn new(setup: ImpactSetup) -> Self {
        Self { setup, sweep: (0..9).map(|i| 100.0 + 50.0 * i as f64).collect(), tolerance: 10.0, parallel: true }
    }
}

/// The result of a search, with every impact's summary.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CriticalVelocity {
    /// Particle material.
    pub particle: String,
    /// Substrate material.
    pub substrate: String,
    /// Particle diameter (m).
    pub diameter: f64,
    /// Cells per diameter.
    pub cells_per_diameter: usize,
    /// The critical velocity (m/s): the lowest speed seen to deposit, when found.
    pub cv: Option<f64>,
    /// The last speed that did not deposit and the first that did (m/s).
    pub bracket: Option<[f64; 2]>,
    /// What the search found.
    pub outcome: CvOutcome,
    /// Every impact, sweep then bisection, in the order run.
    pub impacts: Vec<ImpactSummary>,
    /// Wall time (s).
    pub wall_time: f64,
    /// Threads of the rayon pool the sweep ran on.
    pub threads: usize,
}

impl CriticalVelocity {
    /// The impacts as CSV, one line per impact with a header.
    pub fn impacts_csv(&self) -> String {
        let mut s = String::from(
            "particle,substrate,diameter_m,velocity_m_s,angle_deg,cells_per_diameter,outcome,final_velocity_m_s,\
             rebound_velocity_m_s,contact_radius_m,crater_depth_m,max_pressure_pa,max_interface_temperature_rise_k,\
             intact_fraction,time_stationary_s,splat_diameter_m,splat_height_m,steps,wall_time_s\n",
        );
        for i in &self.impacts {
            s += &format!(
                "{},{},{:e},{},{},{},{},{},{},{:e},{:e},{:e},{},{},{:e},{:e},{:e},{},{:.3}\n",
                i.particle,
                i.substrate,
                i.diameter,
                i.velocity,
                i.angle,
                i.cells_per_diameter,
                i.outcome.name(),
                i.final_velocity,
                i.rebound_velocity,
                i.contact_radius,
                i.crater_depth,
                i.max_pressure,
                i.max_interface_temperature_rise,
                i.intact_fraction,
                i.time_stationary,
                i.splat_diameter,
                i.splat_height,
                i.steps,
                i.wall_time
            );
        }
        s
    }
}

/// Runs the search (see the module docs of [`super`]).
pub fn critical_velocity(search: &CriticalVelocitySearch) -> Result<CriticalVelocity, HydroError> {
    let start = Instant::now();
    search.setup.validate()?;
    let sweep = &search.sweep;
    if sweep.is_empty() {
        return Err(HydroError::SizeMismatch { what: "critical-velocity sweep speeds", expected: 1, got: 0 });
    }
    if !sweep.windows(2).all(|w| w[0] < w[1]) {
        return Err(HydroError::invalid("critical-velocity sweep", f64::NAN, "strictly increasing speeds"));
    }
    let tol = search.tolerance;
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(HydroError::invalid("critical-velocity tolerance (m/s)", tol, "> 0 and finite"));
    }
    let impact = |v: f64| -> Result<ImpactSummary, HydroError> {
        let mut setup = search.setup.clone();
        setup.velocity = v;
        Ok(setup.run()?.summary)
    };
    let mut impacts: Vec<ImpactSummary> = if search.parallel {
        sweep.par_iter().map(|&v| impact(v)).collect::<Result<_, _>>()?
    } else {
        sweep.iter().map(|&v| impact(v)).collect::<Result<_, _>>()?
    };
    let deposits = |s: &ImpactSummary| s.outcome == ImpactOutcome::Deposits;
    let first = impacts.iter().position(deposits);
    let (cv, bracket, outcome) = match first {
        Some(0) => (None, None, CvOutcome::DepositsAtLowest),
        Some(i) => {
            let (mut lo, mut hi) = (sweep[i - 1], sweep[i]);
            while hi - lo > tol {
                let mid = 0.5 * (lo + hi);
                let s = impact(mid)?;
                if deposits(&s) {
                    hi = mid;
                } else {
                    lo = mid;
                }
                impacts.push(s);
            }
            (Some(hi), Some([lo, hi]), CvOutcome::Found)
        }
        None if impacts.iter().all(|s| s.outcome == ImpactOutcome::Rebounds) => {
            (None, None, CvOutcome::ReboundsAtEveryVelocity)
        }
        None if impacts.iter().any(|s| s.outcome == ImpactOutcome::Fractures) => {
            (None, None, CvOutcome::FracturesBeyondIdentification)
        }
        None => (None, None, CvOutcome::Unsettled),
    };
    let s = &search.setup;
    Ok(CriticalVelocity {
        particle: s.particle.name.clone(),
        substrate: s.substrate.name.clone(),
        diameter: s.diameter,
        cells_per_diameter: s.cells_per_diameter,
        cv,
        bracket,
        outcome,
        impacts,
        wall_time: start.elapsed().as_secs_f64(),
        threads: if search.parallel { rayon::current_num_threads() } else { 1 },
    })
}
