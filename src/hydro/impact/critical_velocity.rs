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
    let st = search.setup.stationary_time;
    if !(st < search.setup.end_time) {
        return Err(HydroError::invalid("stationary time (s)", st, "below the end time (else nothing can deposit)"));
    }
    let impact = |v: f64| -> Result<ImpactSummary, HydroError> {
        let mut setup = search.setup.clone();
        setup.velocity = v;
        Ok(setup.run()?.summary)
    };
    let (cv, bracket, outcome, impacts) = bracket_and_bisect(&search.sweep, search.tolerance, search.parallel, impact)?;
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

type Found = (Option<f64>, Option<[f64; 2]>, CvOutcome, Vec<ImpactSummary>);

/// The search on any `impact` (speed to summary): the sweep (checked: each
/// speed in (0, 5000] m/s, strictly increasing; in parallel if asked), then
/// bisection between the last speed that does not deposit and the first
/// that does until the bracket is `tolerance` wide (or its midpoint rounds
/// to an end).
fn bracket_and_bisect<F>(sweep: &[f64], tolerance: f64, parallel: bool, impact: F) -> Result<Found, HydroError>
where
    F: Fn(f64) -> Result<ImpactSummary, HydroError> + Sync,
{
    if sweep.is_empty() {
        return Err(HydroError::SizeMismatch { what: "critical-velocity sweep speeds", expected: 1, got: 0 });
    }
    for (i, &v) in sweep.iter().enumerate() {
        if !(v > 0.0 && v <= 5000.0) {
            return Err(HydroError::invalid("critical-velocity sweep speed (m/s)", v, "(0, 5000]"));
        }
        if i > 0 && v <= sweep[i - 1] {
            return Err(HydroError::invalid("critical-velocity sweep speed (m/s)", v, "strictly increasing speeds"));
        }
    }
    if !(tolerance > 0.0 && tolerance.is_finite()) {
        return Err(HydroError::invalid("critical-velocity tolerance (m/s)", tolerance, "> 0 and finite"));
    }
    let mut impacts: Vec<ImpactSummary> = if parallel {
        sweep.par_iter().map(|&v| impact(v)).collect::<Result<_, _>>()?
    } else {
        sweep.iter().map(|&v| impact(v)).collect::<Result<_, _>>()?
    };
    let deposits = |s: &ImpactSummary| s.outcome == ImpactOutcome::Deposits;
    let found = match impacts.iter().position(deposits) {
        Some(0) => (None, None, CvOutcome::DepositsAtLowest),
        Some(i) => {
            let (mut lo, mut hi) = (sweep[i - 1], sweep[i]);
            while hi - lo > tolerance {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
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
    Ok((found.0, found.1, found.2, impacts))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A summary with only the speed and the outcome set.
    fn summary(velocity: f64, outcome: ImpactOutcome) -> ImpactSummary {
        ImpactSummary {
            particle: "stub".into(),
            substrate: "stub".into(),
            diameter: 1e-6,
            velocity,
            angle: 0.0,
            cells_per_diameter: 20,
            outcome,
            time: 25e-9,
            final_velocity: 0.0,
            final_normal_velocity: 0.0,
            final_tangential_velocity: 0.0,
            rebound_velocity: 0.0,
            contact_radius: 0.0,
            max_contact_radius: 0.0,
            contact_area_kept: 0.0,
            crater_depth: 0.0,
            max_pressure: 0.0,
            max_interface_temperature_rise: 0.0,
            intact_fraction: 1.0,
            time_stationary: 0.0,
            splat_diameter: 0.0,
            splat_height: 0.0,
            steps: 0,
            trace_failures: 0,
            wall_time: 0.0,
        }
    }

    fn sweep() -> Vec<f64> {
        (0..9).map(|i| 100.0 + 50.0 * i as f64).collect()
    }

    /// Rebounds below `cv`, deposits from it up.
    fn threshold(cv: f64) -> impl Fn(f64) -> Result<ImpactSummary, HydroError> + Sync {
        move |v| Ok(summary(v, if v >= cv { ImpactOutcome::Deposits } else { ImpactOutcome::Rebounds }))
    }

    #[test]
    fn a_monotone_transition_is_bisected_to_the_tolerance() {
        for parallel in [false, true] {
            let (cv, bracket, outcome, impacts) =
                bracket_and_bisect(&sweep(), 10.0, parallel, threshold(237.0)).unwrap();
            assert_eq!(outcome, CvOutcome::Found);
            let [lo, hi] = bracket.unwrap();
            assert!(lo < 237.0 && hi >= 237.0 && hi - lo <= 10.0, "{bracket:?}");
            assert_eq!(cv, Some(hi));
            // 200..250 halved 3 times: 50 -> 25 -> 12.5 -> 6.25.
            assert_eq!(impacts.len(), 9 + 3);
        }
    }

    #[test]
    fn named_results_without_a_critical_velocity() {
        let run = |f: &(dyn Fn(f64) -> ImpactOutcome + Sync)| {
            let g = |v: f64| Ok(summary(v, f(v)));
            bracket_and_bisect(&sweep(), 10.0, false, g).unwrap()
        };
        let all = |o: ImpactOutcome| move |_: f64| o;
        assert_eq!(run(&all(ImpactOutcome::Deposits)).2, CvOutcome::DepositsAtLowest);
        assert_eq!(run(&all(ImpactOutcome::Rebounds)).2, CvOutcome::ReboundsAtEveryVelocity);
        let fractures = |v: f64| if v > 300.0 { ImpactOutcome::Fractures } else { ImpactOutcome::Rebounds };
        assert_eq!(run(&fractures).2, CvOutcome::FracturesBeyondIdentification);
        let unsettled = |v: f64| if v > 300.0 { ImpactOutcome::Unsettled } else { ImpactOutcome::Rebounds };
        let (cv, bracket, outcome, impacts) = run(&unsettled);
        assert_eq!((cv, bracket, outcome, impacts.len()), (None, None, CvOutcome::Unsettled, 9));
    }

    #[test]
    fn a_tolerance_below_the_float_spacing_stops() {
        let (cv, _, outcome, impacts) = bracket_and_bisect(&sweep(), 1e-300, false, threshold(237.0)).unwrap();
        assert_eq!(outcome, CvOutcome::Found);
        assert!((cv.unwrap() - 237.0).abs() < 1e-9 && impacts.len() < 9 + 80, "{cv:?} after {}", impacts.len());
    }

    #[test]
    fn bad_sweeps_are_refused_by_name() {
        for (sweep, tol, what) in [
            (vec![], 10.0, "sweep speeds"),
            (vec![100.0, f64::NAN], 10.0, "sweep speed"),
            (vec![-100.0], 10.0, "sweep speed"),
            (vec![300.0, 200.0], 10.0, "increasing"),
            (vec![100.0, 200.0], f64::NAN, "tolerance"),
        ] {
            let e = bracket_and_bisect(&sweep, tol, false, threshold(150.0)).unwrap_err().to_string();
            assert!(e.contains(what), "`{what}` not in {e}");
        }
    }
}
