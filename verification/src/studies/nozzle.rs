//! The `nozzle` study: a choked planar nozzle run to a steady state (mass
//! flux against the 1-D choked value and the planar throat correction, mass
//! balance, cost with and without local time stepping, the viscous discharge
//! coefficient) and the acoustic reflection of the outlet conditions. The
//! cases are in [`crate::drivers::run_nozzle`] and
//! [`crate::drivers::outlet_reflection`].

use crate::drivers::{NozzleCase, NozzleRun, PulseOutlet, outlet_reflection, run_nozzle};
use crate::study::{Study, StudyOutput, Tier};
use serde_json::{Value, json};
use std::fmt::Write;

/// The `nozzle` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Nozzle;

impl Study for Nozzle {
    fn name(&self) -> &'static str {
        "nozzle"
    }
    fn description(&self) -> &'static str {
        "choked planar nozzle to steady state (mass flux vs 1-D and Hall-type 2-D value, balance, LTS cost, viscous C_d); outlet reflection"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        nozzle_study(tier.is_quick())
    }
}

/// The inviscid mesh hierarchy (elements along, across) and degrees of a tier.
fn inviscid_cases(quick: bool) -> Vec<(usize, [usize; 2])> {
    if quick {
        vec![(2, [14, 4]), (2, [28, 8])]
    } else {
        vec![(2, [14, 4]), (2, [28, 8]), (2, [56, 16]), (3, [14, 4]), (3, [28, 8]), (4, [14, 4]), (4, [28, 8])]
    }
}

fn case(viscous: bool, degree: usize, cells: [usize; 2], local_time_stepping: bool) -> NozzleCase {
    NozzleCase {
        viscous,
        degree,
        cells,
        local_time_stepping,
        tolerance: 1e-8,
        max_iterations: 400_000,
        progress: false,
    }
}

fn run(c: &NozzleCase) -> Result<NozzleRun, String> {
    run_nozzle(c).map_err(|e| format!("nozzle: {} N = {} {:?}: {e}", kind(c), c.degree, c.cells))
}

fn kind(c: &NozzleCase) -> &'static str {
    if c.viscous { "viscous" } else { "inviscid" }
}

fn mass_flux_row(r: &NozzleRun) -> Value {
    json!({
        "study": "nozzle", "kind": "mass-flux", "viscous": r.case.viscous, "degree": r.case.degree,
        "cells": r.case.cells, "elements": r.elements, "lts": r.case.local_time_stepping,
        "mass_flux": r.mass_flux_out, "reference": r.reference, "relative_error": r.relative_error(),
        "corrected_reference": r.corrected_reference, "corrected_error": r.corrected_error(),
        "discharge_coefficient": r.discharge_coefficient(), "iterations": r.iterations,
        "wall_time_s": r.wall_time, "final_drop": r.final_drop, "converged": r.converged,
    })
}

fn nozzle_study(quick: bool) -> Result<StudyOutput, String> {
    let mut rows = Vec::new();
    let mut md = String::from(
        "## Mass flux\n\nPer unit throat area of the half nozzle, at a residual drop of 1e-8 (SSP-RK3, local steps). \
         Reference: 1-D choked ṁ/A* and the same times the planar throat correction C_d = 1 − (γ+1)/(90R²) at R = 5.\n\n\
         | wall | N | elements | ṁ (kg/(s m²)) | vs 1-D | vs corrected | C_d | iterations | wall time (s) |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    let mut runs = Vec::new();
    for (degree, cells) in inviscid_cases(quick) {
        runs.push(run(&case(false, degree, cells, true))?);
    }
    // Viscous runs that fail are reported, not fatal: an explicit start from
    // the inviscid profile against a no-slip wall is an impulsive start.
    let mut failures = String::new();
    if !quick {
        for (degree, cells) in [(3, [14, 4]), (3, [28, 8]), (4, [28, 8])] {
            match run(&case(true, degree, cells, true)) {
                Ok(r) => runs.push(r),
                Err(e) => {
                    let _ = writeln!(failures, "- viscous N = {degree}, {cells:?} elements: **failed**: {e}");
                    rows.push(json!({
                        "study": "nozzle", "kind": "mass-flux", "viscous": true, "degree": degree, "cells": cells,
                        "error": e,
                    }));
                }
            }
        }
    }
    for r in &runs {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.4} | {:+.3e} | {:+.3e} | {:.5} | {} | {:.1} |",
            if r.case.viscous { "no-slip" } else { "slip" },
            r.case.degree,
            r.elements,
            r.mass_flux_out,
            r.relative_error(),
            r.corrected_error(),
            r.discharge_coefficient(),
            r.iterations,
            r.wall_time
        );
        rows.push(mass_flux_row(r));
    }
    // Richardson extrapolation of C_d from the three N = 2 inviscid meshes
    // (refinement ratio 2): the observed order and the mesh-converged value.
    let n2: Vec<&NozzleRun> = runs.iter().filter(|r| !r.case.viscous && r.case.degree == 2).collect();
    if let [a, b, c] = n2[..] {
        let (fa, fb, fc) = (a.discharge_coefficient(), b.discharge_coefficient(), c.discharge_coefficient());
        let ratio = (fb - fa) / (fc - fb);
        if ratio > 1.0 && ratio.is_finite() {
            let order = ratio.log2();
            let limit = fc + (fc - fb) / (ratio - 1.0);
            let _ = writeln!(
                md,
                "\nRichardson extrapolation of the N = 2 slip-wall C_d from the three meshes: observed order \
                 {order:.2}, mesh-converged C_d = {limit:.5}, against the planar throat correction {:.5} (whose \
                 next terms are O(R⁻³)).",
                a.corrected_reference / a.reference
            );
            rows.push(json!({
                "study": "nozzle", "kind": "discharge-extrapolation", "degree": 2, "observed_order": order,
                "discharge_coefficient": limit, "reference": a.corrected_reference / a.reference,
            }));
        } else {
            let _ = writeln!(
                md,
                "\nThe N = 2 slip-wall C_d is not monotone in the mesh ({fa:.5}, {fb:.5}, {fc:.5}): no extrapolation."
            );
        }
    }
    if !failures.is_empty() {
        md.push_str("\nRuns that did not reach a steady state:\n\n");
        md.push_str(&failures);
    }
    md.push_str(
        "\n## Mass balance\n\nInflow minus outflow over inflow at the converged state, from the boundary fluxes the \
         operators applied (`dg::diagnostics::BoundaryFluxes`).\n\n| wall | N | elements | imbalance |\n|---|---:|---:|---:|\n",
    );
    for r in &runs {
        let _ = writeln!(md, "| {} | {} | {} | {:.2e} |", kind(&r.case), r.case.degree, r.elements, r.imbalance());
        rows.push(json!({
            "study": "nozzle", "kind": "mass-balance", "viscous": r.case.viscous, "degree": r.case.degree,
            "elements": r.elements, "imbalance": r.imbalance(),
        }));
    }
    md.push_str(
        "\n## Steady-state cost\n\nThe same inviscid case with local (element-wise) and global pseudo-time steps.\n\n\
         | N | elements | steps | iterations | wall time (s) | ṁ vs 1-D |\n|---:|---:|---|---:|---:|---:|\n",
    );
    let cost_cells = if quick { [14, 4] } else { [28, 8] };
    for lts in [true, false] {
        let r = run(&case(false, 2, cost_cells, lts))?;
        let steps = if lts { "local" } else { "global" };
        let _ = writeln!(
            md,
            "| 2 | {} | {steps} | {} | {:.1} | {:+.3e} |",
            r.elements,
            r.iterations,
            r.wall_time,
            r.relative_error()
        );
        rows.push(json!({
            "study": "nozzle", "kind": "steady-cost", "degree": 2, "elements": r.elements, "lts": lts,
            "iterations": r.iterations, "wall_time_s": r.wall_time, "converged": r.converged,
        }));
    }
    md.push_str(
        "\n## Outlet reflection\n\nAn acoustic pulse (1e-3 of the pressure) leaving a Mach 0.29 stream; reflected \
         over incident amplitude, with its sign.\n\n| outlet | N | elements | reflection coefficient |\n|---|---:|---:|---:|\n",
    );
    let pulse_cells: &[usize] = if quick { &[100] } else { &[50, 100, 200] };
    for outlet in [PulseOutlet::Pressure, PulseOutlet::FarField, PulseOutlet::Extrapolation] {
        for &cells in pulse_cells {
            let r = outlet_reflection(outlet, 3, cells).map_err(|e| format!("nozzle: reflection {outlet:?}: {e}"))?;
            let _ = writeln!(md, "| {} | 3 | {cells} | {r:+.3e} |", outlet.name());
            rows.push(json!({
                "study": "nozzle", "kind": "reflection", "outlet": outlet.name(), "degree": 3, "elements": cells,
                "reflected_amplitude": r,
            }));
        }
    }
    md.push_str(REFLECTION_NOTE);
    Ok(StudyOutput { results: Vec::new(), extra_markdown: md, json_rows: rows, plots: Vec::new() })
}

const INTRO: &str = "A choked planar converging–diverging nozzle (half, with a symmetry plane): throat half-height \
h* = 0.2 mm, wall h(x) = h* + x²/(2R_c) with R_c = 5h*, from x = −4h* (inlet Mach 0.23) to 3h* (isentropic exit Mach \
2.14); air at p0 = 660 mbar and T0 = 293 K through `TotalInflow`, `PressureOutlet` at 0.1 p0 (supersonic exit), \
`SlipWall` on the symmetry plane and, inviscid, on the wall; viscous runs have an adiabatic `NoSlipWall`, \
Sutherland's viscosity and Pr = 0.72 (throat Re ≈ 2000) on meshes clustered toward the wall. HLLC with Ranocha's \
split form, BR1, SSP-RK3 pseudo-time steps at Courant number 0.8, from the quasi-1-D isentropic solution to a \
residual drop of 1e-8. The 1-D reference is ṁ/A* = p0 √(γ/(R T0)) (2/(γ+1))^((γ+1)/(2(γ−1))) = 155.83 kg/(s m²); \
the two-dimensional throat lowers it by the planar transonic correction C_d = 1 − (γ+1)/(90R²) = 0.99893 at R = 5 \
(the leading term of the Sauer/Hall small-perturbation solution for a planar throat; the same steps give Hall's \
axisymmetric 1 − (γ+1)/(96R²)); its next terms are O(R⁻³), a few 1e-4 at R = 5 (Hall's axisymmetric series changes \
by 30 % of its leading term there). The elements are straight-sided with their vertices on the wall.";

const REFLECTION_NOTE: &str = "\nWhat is achievable: an outlet that imposes the back pressure exactly reflects an \
outgoing acoustic wave with coefficient −1 — the boundary's pressure stays at p_b, so the reflected wave cancels the \
incident one there (Poinsot & Lele 1992, J. Comput. Phys. 101:104, the perfectly reflecting limit of their relaxed \
outlet). Any instantaneous ghost-state rule whose only fixed point is p = p_b has this property, whatever weight it \
gives p_b; a partially non-reflecting outlet needs a relaxation in time (Poinsot & Lele's K(p − p_b) on the incoming \
wave amplitude), which the library does not have yet. The characteristic far field, used as an outlet with the \
expected outlet state, reflects about 1e-7 of the pulse (it fixes an incoming Riemann invariant, not the pressure; \
the outlet pressure then follows the flow). Extrapolation reflects 2e-3 but fixes no pressure at all. For a nozzle \
with a supersonic exit the choice does not matter (every characteristic leaves); for a subsonic outlet whose \
acoustics matter, use `FarField` with the expected exit state.\n";
