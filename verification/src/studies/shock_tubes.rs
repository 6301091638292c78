//! The `shock-tubes` study: first-order Euler fluxes on the classical Riemann problems.

use crate::drivers::{KNOWN_FAILURES, TubeFlux, shock_tube_cases, shock_tube_study};
use crate::study::{ExtraPlot, Study, StudyOutput, Tier};
use serde_json::json;
use std::fmt::Write;

/// The `shock-tubes` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShockTubes;

impl Study for ShockTubes {
    fn name(&self) -> &'static str {
        "shock-tubes"
    }
    fn description(&self) -> &'static str {
        "first-order Euler fluxes (DG p = 0) on Sod, Lax, Toro 1-5 and Leblanc against the exact solution"
    }
    fn intro(&self) -> &'static str {
        SHOCK_TUBES_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        shock_tubes(tier.is_quick())
    }
}

fn shock_tubes(quick: bool) -> Result<StudyOutput, String> {
    // The quick tier starts at 200 cells: Leblanc at 100 cells is pre-asymptotic (LLF-GP velocity order -0.2 on 100-200).
    let cells: Vec<usize> = if quick { vec![200, 400, 800] } else { vec![100, 200, 400, 800, 1600] };
    let cases = shock_tube_cases();
    let study = shock_tube_study(&cases, &TubeFlux::ALL, &cells);
    let mut md = String::new();
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    md.push_str("\n## Known failures\n\n");
    for (flux, case, why) in KNOWN_FAILURES {
        let _ = writeln!(md, "- **{flux}** on **{case}**: {why}.");
    }
    for r in study.runs.iter().filter(|r| r.failure.is_some()) {
        let _ = writeln!(md, "  - {} on {}, N = {}: {}", r.flux, r.case, r.n, r.failure.as_deref().unwrap_or(""));
    }
    if !study.unexpected.is_empty() {
        md.push_str("\n**Unexpected:**\n\n");
        for u in &study.unexpected {
            let _ = writeln!(md, "- ❌ {u}");
        }
    }
    for case in &cases {
        let _ = writeln!(
            md,
            "\n## {} (γ = {}, left {:?}, right {:?}, x0 = {}, t = {})\n\n![{0}](shock-tubes-{0}.svg)\n\n| flux | N | L1 ρ | L1 v | L1 p | min ρ | min p | steps | status |\n|---|---:|---:|---:|---:|---:|---:|---:|---|",
            case.name, case.gamma, case.left, case.right, case.x0, case.t_end
        );
        let mut series = Vec::new();
        for flux in TubeFlux::ALL {
            let mut pts = Vec::new();
            for r in study.runs.iter().filter(|r| r.case == case.name && r.flux == flux.name()) {
                let status = r.failure.as_ref().map_or("ok".to_string(), |_| "failed".to_string());
                let _ = writeln!(
                    md,
                    "| {} | {} | {:.4e} | {:.4e} | {:.4e} | {:.3e} | {:.3e} | {} | {status} |",
                    r.flux, r.n, r.l1_density, r.l1_velocity, r.l1_pressure, r.min_density, r.min_pressure, r.steps
                );
                rows.push(serde_json::to_value(r).map_err(|e| e.to_string())?);
                if r.failure.is_none() {
                    pts.push(((r.n as f64).log10(), r.l1_density.log10()));
                }
            }
            if !pts.is_empty() {
                series.push((flux.name().to_string(), pts));
            }
            let of = |var: &str| {
                study
                    .results
                    .iter()
                    .find(|s| s.case == format!("{} / {}", case.name, flux.name()) && s.norm == format!("L1({var})"))
                    .map(|s| s.observed_order)
            };
            if let (Some(d), Some(v), Some(p)) = (of("density"), of("velocity"), of("pressure")) {
                rows.push(json!({"kind": "order", "case": case.name, "flux": flux.name(), "density": d, "velocity": v, "pressure": p}));
            }
        }
        plots.push(ExtraPlot::Lines {
            stem: case.name.to_string(),
            title: format!("{}: L1 density error", case.name),
            x: "log10 N".into(),
            y: "log10 L1(rho)".into(),
            series,
        });
    }
    let mut results = study.results;
    if !study.unexpected.is_empty() {
        // An unexpected failure (or an unexpected pass) must fail the study.
        return Err(format!("shock-tubes: {}", study.unexpected.join("; ")));
    }
    results.sort_by(|a, b| a.case.cmp(&b.case).then(a.norm.cmp(&b.norm)));
    Ok(StudyOutput { results, extra_markdown: md, json_rows: rows, plots })
}

const SHOCK_TUBES_INTRO: &str = "First-order Godunov-type schemes (DG with degree 0, forward Euler at CFL 0.5 on \
each flux's own wave speeds) for every Euler flux on Sod, Lax, Toro's tests 1–5 (Toro 2009, Table 6.2; test 2 is the \
123 near-vacuum problem) and Leblanc, against the exact Riemann solution. L1 errors of density, velocity and pressure \
at the final time (midpoint rule per cell), observed least-squares order over the finest three resolutions, and \
positivity (minimum density and pressure over every step). Required orders: density ≥ 0.4 (design 1/2: contacts \
smear over O(h^1/2)), velocity and pressure ≥ 0.5 (design 1); Leblanc's velocity is reported only (pre-asymptotic \
in the near-vacuum state). A run stops at the first inadmissible state with the DG error (time, cell, state).";
