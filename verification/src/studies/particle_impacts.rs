//! The particle-impact tables of the `impact` study: one impact (both
//! tiers), the resolution study, the critical velocity at two resolutions,
//! the 0° symmetry check between r–z and 3-D, and the extremes (full tier).

use kinspray::hydro::HydroError;
use kinspray::hydro::impact::{CriticalVelocitySearch, ImpactMaterial, ImpactSetup, ImpactSummary, critical_velocity};
use rayon::prelude::*;
use serde_json::json;
use std::fmt::Write;

/// A normal 1 µm impact of `particle` on `substrate` at `velocity` and
/// `cells` per diameter, default everything else.
pub fn setup(particle: &str, substrate: &str, velocity: f64, cells: usize) -> Result<ImpactSetup, HydroError> {
    let mut s = ImpactSetup::new(ImpactMaterial::card(particle)?, ImpactMaterial::card(substrate)?, 1e-6, velocity);
    s.cells_per_diameter = cells;
    Ok(s)
}

fn run_all(setups: &[ImpactSetup]) -> Result<Vec<ImpactSummary>, HydroError> {
    setups.par_iter().map(|s| s.run().map(|r| r.summary)).collect()
}

/// One impact as a JSON row; `threads` is the impact's own (each runs on one
/// thread; several run side by side on the rayon pool).
fn impact_row(s: &ImpactSummary) -> serde_json::Value {
    json!({
        "kind": "impact", "particle": s.particle, "substrate": s.substrate, "diameter": s.diameter,
        "velocity": s.velocity, "angle": s.angle, "cells_per_diameter": s.cells_per_diameter,
        "outcome": s.outcome.name(), "final_velocity": s.final_velocity, "intact_fraction": s.intact_fraction,
        "crater_depth": s.crater_depth, "contact_radius": s.contact_radius, "max_pressure": s.max_pressure,
        "max_interface_temperature_rise": s.max_interface_temperature_rise, "splat_diameter": s.splat_diameter,
        "splat_height": s.splat_height, "rebound_velocity": s.rebound_velocity, "time_stationary": s.time_stationary,
        "steps": s.steps, "wall_time": s.wall_time, "threads": 1
    })
}

const HEADER: &str = "| particle | substrate | d (µm) | v (m/s) | angle | cells / d | outcome | final speed (m/s) | crater depth (nm) | contact radius (nm) | max p (GPa) | ΔT interface (K) | intact | splat D × H (nm) | steps | wall (s) |\n|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---:|";

fn impact_line(md: &mut String, s: &ImpactSummary) {
    let _ = writeln!(
        md,
        "| {} | {} | {:.1} | {:.0} | {:.0}° | {} | {} | {:.2} | {:.1} | {:.0} | {:.2} | {:.0} | {:.3} | {:.0} × {:.0} | {} | {:.1} |",
        s.particle,
        s.substrate,
        s.diameter * 1e6,
        s.velocity,
        s.angle,
        s.cells_per_diameter,
        s.outcome,
        s.final_velocity,
        s.crater_depth * 1e9,
        s.contact_radius * 1e9,
        s.max_pressure / 1e9,
        s.max_interface_temperature_rise,
        s.intact_fraction,
        s.splat_diameter * 1e9,
        s.splat_height * 1e9,
        s.steps,
        s.wall_time
    );
}

/// A table of impacts under `heading` (Markdown after the `##`), one JSON row each.
fn impact_table(md: &mut String, rows: &mut Vec<serde_json::Value>, heading: &str, impacts: &[ImpactSummary]) {
    let _ = writeln!(md, "\n## {heading}\n\n{HEADER}");
    for s in impacts {
        impact_line(md, s);
        rows.push(impact_row(s));
    }
}

/// One copper-on-copper impact at 300 m/s and 10 cells per diameter (both tiers).
pub fn single_impact(md: &mut String, rows: &mut Vec<serde_json::Value>) -> Result<(), HydroError> {
    let s = setup("copper", "copper", 300.0, 10)?.run()?.summary;
    impact_table(md, rows, "One particle impact (r–z, 25 ns)", &[s]);
    Ok(())
}

/// The resolution study: one ceramic and one metal pair at 300 m/s at
/// `resolutions` cells per diameter, with the change from the previous one.
pub fn convergence(
    md: &mut String,
    rows: &mut Vec<serde_json::Value>,
    resolutions: &[usize],
) -> Result<(), HydroError> {
    let mut setups = Vec::new();
    for (p, s) in [("alumina", "alumina"), ("copper", "copper")] {
        for &n in resolutions {
            setups.push(setup(p, s, 300.0, n)?);
        }
    }
    let done = run_all(&setups)?;
    let heading = format!(
        "Impact resolution study (1 µm, 300 m/s, r–z, 25 ns)\n\nEach pair at {resolutions:?} cells per diameter; the impacts run in parallel on the rayon pool, the wall times are each impact's own."
    );
    impact_table(md, rows, &heading, &done);
    let _ = writeln!(
        md,
        "\nChange from the previous resolution:\n\n| pair | cells / d | crater depth | contact radius | max p | final speed (m/s) |\n|---|---:|---:|---:|---:|---:|"
    );
    for pair in done.chunks(resolutions.len()) {
        for w in pair.windows(2) {
            let rel = |a: f64, b: f64| if a != 0.0 { format!("{:+.1} %", 100.0 * (b / a - 1.0)) } else { "—".into() };
            let _ = writeln!(
                md,
                "| {} on {} | {} → {} | {} | {} | {} | {:+.2} |",
                w[1].particle,
                w[1].substrate,
                w[0].cells_per_diameter,
                w[1].cells_per_diameter,
                rel(w[0].crater_depth, w[1].crater_depth),
                rel(w[0].contact_radius, w[1].contact_radius),
                rel(w[0].max_pressure, w[1].max_pressure),
                w[1].final_velocity - w[0].final_velocity
            );
        }
    }
    Ok(())
}

/// The critical velocity of the two pairs at `resolutions` cells per
/// diameter (the default sweep, 100–500 m/s by 50, bisection to 10 m/s).
pub fn critical_velocities(
    md: &mut String,
    rows: &mut Vec<serde_json::Value>,
    resolutions: &[usize],
) -> Result<(), HydroError> {
    let _ = writeln!(
        md,
        "\n## Critical velocity (1 µm, r–z; sweep 100–500 m/s by 50, bisection to 10 m/s)\n\n| particle | substrate | cells / d | outcome | CV (m/s) | bracket (m/s) | impacts | outcomes of the sweep | wall (s) | threads |\n|---|---|---:|---|---:|---|---:|---|---:|---:|"
    );
    for (p, s) in [("alumina", "alumina"), ("copper", "copper")] {
        for &n in resolutions {
            let search = CriticalVelocitySearch::new(setup(p, s, 300.0, n)?);
            let cv = critical_velocity(&search)?;
            let sweep: Vec<String> = cv
                .impacts
                .iter()
                .take(search.sweep.len())
                .map(|i| format!("{:.0}: {}", i.velocity, i.outcome))
                .collect();
            let _ = writeln!(
                md,
                "| {p} | {s} | {n} | {} | {} | {} | {} | {} | {:.0} | {} |",
                cv.outcome,
                cv.cv.map_or("—".into(), |v| format!("{v:.1}")),
                cv.bracket.map_or("—".into(), |[a, b]| format!("{a:.1}–{b:.1}")),
                cv.impacts.len(),
                sweep.join(", "),
                cv.wall_time,
                cv.threads
            );
            rows.push(json!({"kind": "cv", "particle": p, "substrate": s, "diameter": cv.diameter, "cells_per_diameter": n, "cv": cv.cv, "outcome": cv.outcome.name(), "impacts": cv.impacts.len(), "wall_time": cv.wall_time, "threads": cv.threads}));
            for i in &cv.impacts {
                rows.push(impact_row(i));
            }
        }
    }
    Ok(())
}

/// The 0° impact in 3-D (half space) against r–z, and 15° and 30° oblique
/// impacts, copper on copper at 300 m/s and `cells` per diameter.
pub fn symmetry_and_oblique(
    md: &mut String,
    rows: &mut Vec<serde_json::Value>,
    cells: usize,
) -> Result<(), HydroError> {
    let rz = setup("copper", "copper", 300.0, cells)?;
    let setups = vec![rz.clone(), rz.clone().oblique(0.0), rz.clone().oblique(15.0), rz.oblique(30.0)];
    let heading = format!(
        "Oblique impacts and the 0° symmetry check (copper on copper, 300 m/s, {cells} cells / d)\n\nThe r–z run and the 3-D runs on the half space y ≥ 0 (the plane of incidence a symmetry plane). The 3-D columns are square, the r–z ones rings, so the two differ by the resolution of the contact."
    );
    impact_table(md, rows, &heading, &run_all(&setups)?);
    Ok(())
}

/// The extremes: a 500 m/s ceramic-on-ceramic impact, a 10 µm particle and
/// metal jetting into void at 500 m/s run without NaN or panic.
pub fn extremes(md: &mut String, rows: &mut Vec<serde_json::Value>, cells: usize) -> Result<(), HydroError> {
    let mut big = setup("alumina", "alumina", 300.0, cells)?;
    big.diameter = 10e-6;
    let setups = vec![
        setup("alumina", "alumina", 500.0, cells)?,
        setup("silicon-carbide", "silicon-carbide", 500.0, cells)?,
        big,
        setup("copper", "copper", 500.0, cells)?,
    ];
    impact_table(md, rows, &format!("Extremes ({cells} cells / d)"), &run_all(&setups)?);
    Ok(())
}
