//! The `hydro` study: the Eulerian multi-material hydrocode on problems with
//! exact answers (Sod, Noh, Sedov, water–air, interface advection, flyer plates).

use crate::drivers::hydro::{
    FLYER_TIME, SEDOV_CYLINDER, SEDOV_SPHERE, ball, ball_measures, energy_error, flyer, flyer_measures, mass_error,
    noh, noh_measures, sedov, shock_radius, sod, sod_l1, sod_oblique, sod_oblique_l1, water_air, water_air_measures,
};
use crate::study::{Study, StudyOutput, Tier};
use kinspray::hydro::{Geometry, HydroParams, InterfaceReconstruction, MixedCellClosure};
use kinspray::materials::cards::{ofhc_copper, steel_4340};
use kinspray::materials::hugoniot::flyer_plate;
use kinspray::verify::ConvergenceResult;
use serde_json::{Value, json};
use std::fmt::Write;

/// The `hydro` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Hydro;

impl Study for Hydro {
    fn name(&self) -> &'static str {
        "hydro"
    }
    fn description(&self) -> &'static str {
        "Eulerian Lagrange-plus-remap hydrocode: Sod, Noh and Sedov (planar and r-z), water-air, interface advection, flyer plates"
    }
    fn intro(&self) -> &'static str {
        HYDRO_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        hydro_study(tier.is_quick()).map_err(|e| e.to_string())
    }
}

const HYDRO_INTRO: &str = "The hydrocode (`kinspray::hydro`, `docs/theory/hydro.md`) on problems with known answers, \
default parameters throughout (CFL 0.5, quadratic viscosity 1.2, linear 0.06, second-order remap with the kinetic-energy fix, Youngs' normals), \
except the advection rows marked `elvira` (ELVIRA's normals). \
Errors are L1 norms per unit length, area or volume of the problem's region; \
conservation errors are relative, with what left through open boundaries counted.";

struct Table {
    md: String,
    rows: Vec<Value>,
}

impl Table {
    fn row(&mut self, v: Value, cells: &[String]) {
        let _ = writeln!(self.md, "| {} |", cells.join(" | "));
        self.rows.push(v);
    }
}

/// A first-order series over `cells` per side (h = 1/cells).
fn series(case: &str, dim: usize, cells: &[usize], e: Vec<f64>, min: f64, note: &str) -> ConvergenceResult {
    let h = cells.iter().map(|n| 1.0 / *n as f64).collect();
    ConvergenceResult::new("hydro", case, dim, 0, "cartesian", "L1", h, cells.to_vec(), e, 1.0, min)
        .with_expectation(1.0, min, note)
}

fn hydro_study(quick: bool) -> Result<StudyOutput, kinspray::Error> {
    let pick = |q: &[usize], f: &[usize]| if quick { q.to_vec() } else { f.to_vec() };
    let mut results = Vec::new();
    let mut t = Table { md: String::new(), rows: Vec::new() };

    // Sod.
    let ns = pick(&[50, 100, 200], &[50, 100, 200, 400, 800]);
    t.md.push_str(
        "\n## Sod (1-D)\n\n| cells | L1 ρ | mass error | energy error | steps |\n|---:|---:|---:|---:|---:|\n",
    );
    let mut e = Vec::new();
    for &n in &ns {
        let h = sod::<1>(n, HydroParams::default())?;
        let (l1, dm, de) = (sod_l1(&h), mass_error(&h, 0), energy_error(&h));
        e.push(l1);
        t.row(
            json!({"case": "sod", "cells": n, "l1_density": l1, "mass_error": dm, "energy_error": de}),
            &[
                n.to_string(),
                format!("{l1:.4e}"),
                format!("{dm:.1e}"),
                format!("{de:.1e}"),
                h.stats().steps.to_string(),
            ],
        );
    }
    let r = series("sod", 1, &ns, e, 0.8, "shock and contact: first order");
    t.rows.push(json!({"case": "sod", "cells": ns, "observed_order": r.observed_order}));
    results.push(r);

    // Sod oblique to the 2-D grid.
    let ns = pick(&[100, 200], &[50, 100, 200, 400]);
    t.md.push_str("\n## Sod oblique to the grid (interface x + y = 1, t = 0.1, L1 over [0.2, 0.8]²)\n\n| cells | L1 ρ | mass error |\n|---:|---:|---:|\n");
    let mut e = Vec::new();
    for &n in &ns {
        let h = sod_oblique(n)?;
        let (l1, dm) = (sod_oblique_l1(&h), mass_error(&h, 0));
        e.push(l1);
        t.row(
            json!({"case": "sod", "orientation": "oblique", "cells": n, "l1_density": l1, "mass_error": dm}),
            &[n.to_string(), format!("{l1:.4e}"), format!("{dm:.1e}")],
        );
    }
    let r = series("sod-oblique", 2, &ns, e, 0.8, "shock and contact: first order");
    t.rows.push(json!({"case": "sod", "orientation": "oblique", "cells": ns, "observed_order": r.observed_order}));
    results.push(r);

    // Noh, cylindrical (planar grid) and spherical (r-z).
    let ns = pick(&[50, 100], &[50, 100, 200, 400, 800]);
    for (case, geometry, exact) in
        [("noh-cylindrical", Geometry::Planar, 16.0), ("noh-spherical", Geometry::Axisymmetric, 64.0)]
    {
        let _ = writeln!(
            t.md,
            "\n## {case} (plateau {exact}, shock at r = 0.2 at t = 0.6)\n\n| cells | plateau ρ (0.1 < r < 0.18) | L1 ρ (r < 0.35) | axis/row ρ at r = 0.15 | mass error | steps |\n|---:|---:|---:|---:|---:|---:|"
        );
        let mut e = Vec::new();
        for &n in &ns {
            let h = noh(n, geometry)?;
            let (plateau, l1, sym) = noh_measures(&h);
            e.push(l1);
            let dm = mass_error(&h, 0);
            t.row(
                json!({"case": case, "cells": n, "plateau_density": plateau, "reference_density": exact, "l1_density": l1, "symmetry": sym, "mass_error": dm}),
                &[n.to_string(), format!("{plateau:.3}"), format!("{l1:.4e}"), format!("{sym:.4}"), format!("{dm:.1e}"), h.stats().steps.to_string()],
            );
        }
        let r = series(case, 2, &ns, e, 0.5, "wall heating converges slowly");
        t.rows.push(json!({"case": case, "cells": ns, "observed_order": r.observed_order}));
        results.push(r);
    }

    // Sedov, cylindrical and spherical.
    for (case, geometry, (_, reference), ns) in [
        ("sedov-cylindrical", Geometry::Planar, SEDOV_CYLINDER, pick(&[30, 60], &[30, 60, 120, 240])),
        ("sedov-spherical", Geometry::Axisymmetric, SEDOV_SPHERE, pick(&[30], &[30, 60, 120])),
    ] {
        let _ = writeln!(
            t.md,
            "\n## {case} (shock at r = {reference} at t = 1, peak 6)\n\n| cells | shock radius | error | peak ρ | energy error | steps |\n|---:|---:|---:|---:|---:|---:|"
        );
        for &n in &ns {
            let h = sedov(n, geometry)?;
            let (r, peak) = shock_radius(&h);
            let de = energy_error(&h);
            t.row(
                json!({"case": case, "cells": n, "shock_radius": r, "reference_radius": reference, "peak_density": peak, "energy_error": de}),
                &[n.to_string(), format!("{r:.4}"), format!("{:+.2} %", 100.0 * (r / reference - 1.0)), format!("{peak:.3}"), format!("{de:.1e}"), h.stats().steps.to_string()],
            );
        }
    }

    // Water-air.
    let ns = pick(&[200, 400], &[100, 200, 400, 800]);
    let time = 200e-6;
    for (name, closure) in [
        ("volume-weighted", MixedCellClosure::VolumeWeighted),
        ("pressure-equilibrium", MixedCellClosure::pressure_equilibrium()),
    ] {
        let _ = writeln!(
            t.md,
            "\n## water-air, {name} closure (t = 200 µs)\n\n| cells | interface error (cells) | max \\|p/p* − 1\\| near the interface | L1 ρ | water mass error | air mass error |\n|---:|---:|---:|---:|---:|---:|"
        );
        let mut e = Vec::new();
        for &n in &ns {
            let h = water_air(n, closure, time)?;
            let (di, dev, l1) = water_air_measures(&h, time);
            e.push(l1);
            let (mw, ma) = (mass_error(&h, 0), mass_error(&h, 1));
            t.row(
                json!({"case": "water-air", "closure": name, "cells": n, "interface_position_error": di, "pressure_deviation": dev, "l1_density": l1, "mass_error": mw.abs().max(ma.abs())}),
                &[n.to_string(), format!("{di:+.3}"), format!("{dev:.2e}"), format!("{l1:.4e}"), format!("{mw:.1e}"), format!("{ma:.1e}")],
            );
        }
        let r =
            series(&format!("water-air ({name})"), 1, &ns, e, 0.7, "shock, contact and fan").with_tag("closure", name);
        t.rows.push(json!({"case": "water-air", "closure": name, "cells": ns, "observed_order": r.observed_order}));
        results.push(r);
    }

    // Interface advection, with Youngs' (the default) and ELVIRA's normals.
    let _ = writeln!(
        t.md,
        "\n## advection (radius 0.15, (0.3, …) → (0.7, …) at velocity (1, …, 1); exact cell fractions)\n\n| case | normals | cells per side | L1 symmetric difference | volume > 2 cells outside | ball mass error | wall (s) |\n|---|---|---:|---:|---:|---:|---:|"
    );
    for (interface, tag) in [(InterfaceReconstruction::Youngs, "youngs"), (InterfaceReconstruction::Elvira, "elvira")] {
        let youngs = tag == "youngs";
        for dim in [2usize, 3] {
            let ns = match (dim, youngs) {
                (2, true) => pick(&[64, 128, 256], &[32, 64, 128, 256, 512]),
                (2, false) => pick(&[64, 128, 256], &[32, 64, 128, 256, 512]),
                _ => pick(&[16], &[16, 32, 48]),
            };
            let shape = if dim == 2 { "disc" } else { "sphere" };
            let case = format!("advection-{shape}");
            let mut e = Vec::new();
            for &n in &ns {
                let start = std::time::Instant::now();
                let (l1, stray, dm) = if dim == 2 {
                    let h = ball::<2>(n, interface)?;
                    let (l1, stray) = ball_measures(&h);
                    (l1, stray, mass_error(&h, 0))
                } else {
                    let h = ball::<3>(n, interface)?;
                    let (l1, stray) = ball_measures(&h);
                    (l1, stray, mass_error(&h, 0))
                };
                let wall = start.elapsed().as_secs_f64();
                e.push(l1);
                t.row(
                    json!({"case": case, "interface": tag, "cells": n, "l1_fraction": l1, "stray_volume": stray, "mass_error": dm, "wall_time": wall}),
                    &[shape.into(), tag.into(), n.to_string(), format!("{l1:.3e}"), format!("{stray:.1e}"), format!("{dm:.1e}"), format!("{wall:.1}")],
                );
            }
            if ns.len() < 3 {
                continue;
            }
            // The discs: Youngs' is pre-asymptotic below 128^2 (its error grows from 32^2 to 64^2), ELVIRA's
            // is worse than Youngs' on 32^2 (radius 4.8 cells); the fits start at 128^2 and 64^2.
            let start = match (youngs, dim) {
                (true, 2) => 128,
                (false, 2) => 64,
                _ => 0,
            };
            let fit = ns.iter().position(|&n| n == start).unwrap_or(0);
            let (expected, note) = match (youngs, dim) {
                (true, 2) => (
                    1.0,
                    "Youngs normals (first order), split sweeps: pre-asymptotic below 128^2, fitted on 128^2-512^2",
                ),
                (true, _) => (
                    1.0,
                    "Youngs normals (first order): pre-asymptotic at these sizes (radius 2.4-7.2 cells; the disc needs about 19), 96^3 and up beyond this study's budget; see the ELVIRA row",
                ),
                (false, 2) => (
                    2.0,
                    "ELVIRA normals (reproduce lines: second-order reconstruction), split sweeps; fitted on 64^2-512^2 (on 32^2 the radius is 4.8 cells)",
                ),
                (false, _) => (2.0, "ELVIRA normals (reproduce planes: second-order reconstruction), split sweeps"),
            };
            let name = if youngs { case.clone() } else { format!("{case} (elvira)") };
            let r = ConvergenceResult::new(
                "hydro",
                &name,
                dim,
                0,
                "cartesian",
                "L1",
                ns.iter().map(|n| 1.0 / *n as f64).collect(),
                ns.clone(),
                e,
                expected,
                0.8,
            )
            .with_expectation(expected, if youngs { 0.8 } else { 1.0 }, note)
            .with_tag("interface", tag)
            .with_fit_from(fit);
            t.rows.push(json!({"case": case, "interface": tag, "cells": ns, "observed_order": r.observed_order}));
            results.push(r);
        }
    }

    // Flyer plates.
    let _ = writeln!(
        t.md,
        "\n## flyer plates at 400 m/s (Mie–Grüneisen; impedance matching, `materials::hugoniot`)\n\n| case | cells / 6 mm | plateau (GPa) | reference (GPa) | error | shock speed (m/s) | reference (m/s) | error |\n|---|---:|---:|---:|---:|---:|---:|---:|"
    );
    let ns = pick(&[300], &[150, 300, 600]);
    for (case, a, b) in [
        ("flyer-cu-cu", ofhc_copper(), ofhc_copper()),
        ("flyer-4340-4340", steel_4340(), steel_4340()),
        ("flyer-cu-4340", ofhc_copper(), steel_4340()),
    ] {
        let exact = flyer_plate(&a.hugoniot(), &b.hugoniot(), 400.0)?;
        for &n in &ns {
            let h = flyer(&a, &b, 400.0, n)?;
            let xs = 2e-3 + exact.shock_velocity * FLYER_TIME;
            let (p, shock) = flyer_measures(&h, xs);
            let us = (shock - 2e-3) / FLYER_TIME;
            t.row(
                json!({"case": case, "cells": n, "plateau_pressure": p, "reference_pressure": exact.pressure, "shock_speed": us, "reference_shock_speed": exact.shock_velocity, "mass_error": mass_error(&h, 0).abs().max(mass_error(&h, 1).abs())}),
                &[case.into(), n.to_string(), format!("{:.4}", p / 1e9), format!("{:.4}", exact.pressure / 1e9), format!("{:+.3} %", 100.0 * (p / exact.pressure - 1.0)), format!("{us:.1}"), format!("{:.1}", exact.shock_velocity), format!("{:+.2} %", 100.0 * (us / exact.shock_velocity - 1.0))],
            );
        }
    }
    Ok(StudyOutput { results, extra_markdown: t.md, json_rows: t.rows, plots: Vec::new() })
}
