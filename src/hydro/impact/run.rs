//! Running one impact: the step loop with samples, snapshots and the early
//! stop, and the summary with its outcome.

use super::measure::{ImpactSample, Measurer};
use super::{FRACTURED_INTACT_FRACTION, ImpactOutcome, ImpactSetup};
use crate::hydro::{Hydro, HydroError};
use std::path::PathBuf;
use std::time::Instant;

/// How long a particle out of contact and moving away is followed before
/// the run stops as a rebound (s).
const DETACHED_TIME: f64 = 1e-9;

/// What a run writes on the way.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ImpactOptions {
    /// VTK snapshots: at each time (s), the `.vtu` file (written at the first
    /// step at or after it; needs the `vtk` feature).
    pub snapshots: Vec<(f64, PathBuf)>,
    /// A progress bar on standard error.
    pub progress: bool,
}

/// The summary of one impact.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ImpactSummary {
    /// Particle material.
    pub particle: String,
    /// Substrate material.
    pub substrate: String,
    /// Particle diameter (m).
    pub diameter: f64,
    /// Impact speed (m/s).
    pub velocity: f64,
    /// Angle from the normal (degrees).
    pub angle: f64,
    /// Cells per diameter.
    pub cells_per_diameter: usize,
    /// Where the particle ends.
    pub outcome: ImpactOutcome,
    /// Simulated time reached (s; less than the end time after an early stop).
    pub time: f64,
    /// Final speed $|\bar u|$ of the particle (m/s).
    pub final_velocity: f64,
    /// Final mean normal velocity towards the substrate (m/s).
    pub final_normal_velocity: f64,
    /// Final mean tangential velocity (m/s).
    pub final_tangential_velocity: f64,
    /// Rebound speed: the final mean normal velocity away from the substrate, or 0 (m/s).
    pub rebound_velocity: f64,
    /// Final contact radius (m).
    pub contact_radius: f64,
    /// Largest contact radius (m).
    pub max_contact_radius: f64,
    /// Final contact area over the largest contact area.
    pub contact_area_kept: f64,
    /// Largest crater depth (m).
    pub crater_depth: f64,
    /// Largest cell pressure over every step (Pa).
    pub max_pressure: f64,
    /// Largest interface temperature rise over the samples (K).
    pub max_interface_temperature_rise: f64,
    /// Final intact fraction of the particle.
    pub intact_fraction: f64,
    /// Time stationary in contact at the end (s).
    pub time_stationary: f64,
    /// Final splat diameter (m).
    pub splat_diameter: f64,
    /// Final splat height (m).
    pub splat_height: f64,
    /// Hydro steps.
    pub steps: u64,
    /// EOS failures on traces given zero pressure ([`crate::hydro::HydroStats::trace_failures`]).
    pub trace_failures: u64,
    /// Wall time (s).
    pub wall_time: f64,
}

/// One impact: its summary and the samples.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ImpactResult {
    /// The summary.
    pub summary: ImpactSummary,
    /// The samples, every sample interval.
    pub history: Vec<ImpactSample>,
}

/// Runs `hydro` (built by `setup`) to the end time or the early stop.
pub(super) fn run<const D: usize>(
    setup: &ImpactSetup,
    mut hydro: Hydro<D>,
    options: &ImpactOptions,
) -> Result<ImpactResult, HydroError> {
    if cfg!(not(feature = "vtk")) && !options.snapshots.is_empty() {
        return Err(HydroError::Unsupported { what: "impact snapshots: VTK output needs the `vtk` feature".into() });
    }
    for (t, _) in &options.snapshots {
        if !(t.is_finite() && *t >= 0.0 && *t <= setup.end_time) {
            return Err(HydroError::invalid("snapshot time (s)", *t, "[0, end time]"));
        }
    }
    let start = Instant::now();
    let mut measurer = Measurer::new(&hydro)?;
    let mut history = vec![measurer.sample(&hydro)?];
    let v_s = setup.stationary_speed();
    let end = setup.end_time;
    let mut next = setup.sample_interval;
    let mut max_pressure = hydro.pressure().iter().fold(0.0f64, |a, &b| a.max(b));
    let (mut had_contact, mut detached_since, mut stationary_since) = (false, None::<f64>, None::<f64>);
    let mut gone = false;
    let mut snapshots: Vec<&(f64, PathBuf)> = options.snapshots.iter().collect();
    snapshots.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut snapshots = snapshots.into_iter().peekable();
    let bar = options.progress.then(|| {
        let bar = indicatif::ProgressBar::new(1000);
        if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% {msg} [{elapsed_precise}]") {
            bar.set_style(style);
        }
        bar
    });
    while hydro.time() < end {
        hydro.step(end)?;
        max_pressure = hydro.pressure().iter().fold(max_pressure, |a, &b| a.max(b));
        while let Some((t, path)) = snapshots.peek() {
            if *t > hydro.time() {
                break;
            }
            write_snapshot(&hydro, path)?;
            snapshots.next();
        }
        if hydro.time() < next && hydro.time() < end {
            continue;
        }
        next += setup.sample_interval;
        let s = measurer.sample(&hydro)?;
        history.push(s);
        let t = s.time;
        if let Some(bar) = &bar {
            bar.set_position((1000.0 * t / end) as u64);
            bar.set_message(format!("t = {t:.3e} s, v_n = {:.1} m/s", s.normal_velocity));
        }
        let in_contact = s.contact_area > 0.0;
        had_contact |= in_contact;
        let speed = s.normal_velocity.hypot(s.tangential_velocity);
        stationary_since = if in_contact && speed < v_s { stationary_since.or(Some(t)) } else { None };
        let leaving = had_contact && !in_contact && s.normal_velocity < -v_s;
        detached_since = if leaving { detached_since.or(Some(t)) } else { None };
        gone = s.particle_mass_left < 0.5;
        if detached_since.is_some_and(|t0| t - t0 >= DETACHED_TIME) || gone {
            break;
        }
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let last = *history.last().expect("the initial sample");
    let max_contact = history.iter().map(|s| s.contact_area).fold(0.0, f64::max);
    let time_stationary = stationary_since.map_or(0.0, |t0| last.time - t0);
    let speed = last.normal_velocity.hypot(last.tangential_velocity);
    // A particle that left the grid rebounded (its intact fraction is of what is left).
    let outcome = if gone {
        ImpactOutcome::Rebounds
    } else if last.intact_fraction < FRACTURED_INTACT_FRACTION {
        ImpactOutcome::Fractures
    } else if last.normal_velocity < -v_s {
        ImpactOutcome::Rebounds
    } else if stationary_since.is_some() && time_stationary >= setup.stationary_time {
        ImpactOutcome::Deposits
    } else {
        ImpactOutcome::Unsettled
    };
    let summary = ImpactSummary {
        particle: setup.particle.name.clone(),
        substrate: setup.substrate.name.clone(),
        diameter: setup.diameter,
        velocity: setup.velocity,
        angle: setup.angle_degrees,
        cells_per_diameter: setup.cells_per_diameter,
        outcome,
        time: last.time,
        final_velocity: speed,
        final_normal_velocity: last.normal_velocity,
        final_tangential_velocity: last.tangential_velocity,
        rebound_velocity: (-last.normal_velocity).max(0.0),
        contact_radius: last.contact_radius,
        max_contact_radius: (max_contact / std::f64::consts::PI).sqrt(),
        contact_area_kept: if max_contact > 0.0 { last.contact_area / max_contact } else { 0.0 },
        crater_depth: history.iter().map(|s| s.crater_depth).fold(0.0, f64::max),
        max_pressure,
        max_interface_temperature_rise: history.iter().map(|s| s.interface_temperature_rise).fold(0.0, f64::max),
        intact_fraction: last.intact_fraction,
        time_stationary,
        splat_diameter: last.splat_diameter,
        splat_height: last.splat_height,
        steps: hydro.stats().steps,
        trace_failures: hydro.stats().trace_failures,
        wall_time: start.elapsed().as_secs_f64(),
    };
    Ok(ImpactResult { summary, history })
}

#[cfg(feature = "vtk")]
fn write_snapshot<const D: usize>(h: &Hydro<D>, path: &std::path::Path) -> Result<(), HydroError> {
    h.write_vtu(path).map_err(|e| HydroError::Unsupported { what: format!("impact snapshot {}: {e}", path.display()) })
}

#[cfg(not(feature = "vtk"))]
fn write_snapshot<const D: usize>(_: &Hydro<D>, path: &std::path::Path) -> Result<(), HydroError> {
    Err(HydroError::Unsupported {
        what: format!("impact snapshot {}: VTK output needs the `vtk` feature", path.display()),
    })
}
