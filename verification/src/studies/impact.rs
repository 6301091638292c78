//! The `impact` study (issue #16): strength in the hydrocode on problems with
//! exact or measured answers (the elastic–plastic piston, Taylor anvils,
//! spall), then the particle impacts and the critical velocity
//! (`particle_impacts.rs`).

use super::particle_impacts;
use crate::drivers::impact::{
    COPPER_SPALL, DYNELA_42CRMO4, PISTON_TIME, PistonMeasures, SPALL_TIME, TAYLOR_LENGTH, TAYLOR_TIME, TaylorRod,
    piston, piston_exact, piston_measures, spall, spall_plane, taylor_run,
};
use crate::study::{Study, StudyOutput, Tier};
use kinspray::hydro::HydroParams;
use kinspray::materials::cards::{ofhc_copper, steel_42crmo4, steel_4340};
use kinspray::verify::ConvergenceResult;
use serde_json::json;
use std::fmt::Write;

/// The `impact` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Impact;

impl Study for Impact {
    fn name(&self) -> &'static str {
        "impact"
    }
    fn description(&self) -> &'static str {
        "Strength in the hydrocode: the elastic-plastic piston against its exact two-wave solution, Taylor anvils against Johnson & Cook (1983), spall, particle impacts and the critical velocity"
    }
    fn intro(&self) -> &'static str {
        IMPACT_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        impact_study(tier.is_quick()).map_err(|e| e.to_string())
    }
}

const IMPACT_INTRO: &str = "Strength in the hydrocode (`kinspray::hydro`, `docs/theory/hydro.md` §Strength), default \
parameters. **Elastic–plastic piston** (`../shared/reference/physics-models.md` §6.4, ExactPack `ep_piston`): an \
aluminium-like Mie–Grüneisen solid (ρ0 = 2790 kg/m³, c0 = 5330 m/s, s = 1.34, Γ0 = 2, G = 28.6 GPa, Y = 0.26 GPa, \
elastic–perfectly plastic, hypoelastic) streams at 100 m/s onto a rigid wall (the piston's frame) over 10 mm, \
measured at 1 µs. The reference is `kinspray::verify::ElasticPlasticPiston`: the jump conditions solved with the \
same equation of state (checked against an independent closed form in `tests/hydro/strength.rs`). Fronts are the \
crossings of the mean of their two plateau velocities; plateaus are means over the middle of each region. \
The issue's target is 2 % on the speeds and amplitudes. **Taylor anvils** (§6.6, full tier only): rods of \
D0 = 7.62 mm in r–z onto a rigid frictionless wall, Johnson–Cook strength without damage and the Mie–Grüneisen EOS \
of the cards, void around, default parameters, measured at 100 µs; Lf is the metal on the axis, \
Df twice the metal along the wall row (the thin radial jet along the wall counts, so Df runs above the \
experiment's footprint). References: the experiments of Johnson & Cook (1983) as tabulated in \
bbanerjee/HighRateExptData; the issue's target is Lf within 3 %. **Spall**: a 1 mm copper flyer at 400 m/s onto a \
2 mm copper target, void around, tensile limit 1.9 GPa (pyKO test 9's `pfrac`), at 1 µs; the spall plane is the \
void-weighted mean position of the void inside the plates, against the wave-analysis estimate of \
`tests/hydro/strength.rs` (2.72 mm, approximate: it uses an estimated release speed). **Particle impacts** (`kinspray::hydro::impact`, `docs/theory/impact.md`): a 1 µm sphere of one card onto a block of another, r–z for normal impacts and the 3-D half space for oblique ones, absorbing outer faces, 25 ns; the measures and the outcome (deposits, rebounds, fractures, unsettled) are defined in the module docs. No experiment or code result is a reference here: the tables show what the resolution, the substrate size and the geometry do to the answers, and the critical velocity is whatever the models give — no parameter is tuned to a published CV.";

fn impact_study(quick: bool) -> Result<StudyOutput, kinspray::Error> {
    let exact = piston_exact()?;
    let ns: Vec<usize> = if quick { vec![100, 200, 400] } else { vec![100, 200, 400, 800, 1600] };
    let mut md = String::new();
    let _ = writeln!(
        md,
        "\n## Elastic–plastic piston (exact: precursor {:.1} m/s, u₁ = {:.3} m/s, P₁ = {:.4} GPa; plastic shock {:.1} m/s, p₂ = {:.4} GPa, s_xx = {:.4} GPa)\n\n\
         | cells / 10 mm | precursor speed | plastic speed | u behind precursor | p − s_xx behind precursor | p behind plastic | s_xx behind plastic | mass error | steps |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        exact.precursor_speed,
        exact.elastic.velocity,
        exact.elastic.normal_stress() / 1e9,
        exact.plastic_speed,
        exact.plastic.pressure / 1e9,
        exact.plastic.deviator_xx / 1e9,
    );
    let mut rows = Vec::new();
    let mut speed_errors = Vec::new();
    for &n in &ns {
        let h = piston::<1>(n, HydroParams::default())?;
        let m = piston_measures(&h, &exact);
        let PistonMeasures {
            precursor_speed,
            plastic_speed,
            elastic_velocity,
            elastic_normal_stress,
            plastic_pressure,
            plastic_deviator,
        } = m;
        let quantities = [
            ("precursor_speed", precursor_speed, exact.precursor_speed),
            ("plastic_speed", plastic_speed, exact.plastic_speed),
            ("elastic_velocity", elastic_velocity, exact.elastic.velocity),
            ("elastic_normal_stress", elastic_normal_stress, exact.elastic.normal_stress()),
            ("plastic_pressure", plastic_pressure, exact.plastic.pressure),
            ("plastic_deviator", plastic_deviator, exact.plastic.deviator_xx),
        ];
        for (quantity, value, reference) in quantities {
            rows.push(json!({"kind": "piston", "quantity": quantity, "value": value, "reference": reference, "cells": n, "time": PISTON_TIME}));
        }
        let rel = |v: f64, r: f64| format!("{:+.3} %", 100.0 * (v / r - 1.0));
        // Mass: what streamed in through the open face counts.
        let (t0, t) = (h.initial_totals(), h.totals());
        let dm = (t.mass[0] + h.stats().mass_outflow[0] - t0.mass[0]) / t0.mass[0];
        let _ = writeln!(
            md,
            "| {n} | {:.1} ({}) | {:.1} ({}) | {:.3} ({}) | {:.4} GPa ({}) | {:.4} GPa ({}) | {:.4} GPa ({}) | {dm:.1e} | {} |",
            precursor_speed,
            rel(precursor_speed, exact.precursor_speed),
            plastic_speed,
            rel(plastic_speed, exact.plastic_speed),
            elastic_velocity,
            rel(elastic_velocity, exact.elastic.velocity),
            elastic_normal_stress / 1e9,
            rel(elastic_normal_stress, exact.elastic.normal_stress()),
            plastic_pressure / 1e9,
            rel(plastic_pressure, exact.plastic.pressure),
            plastic_deviator / 1e9,
            rel(plastic_deviator, exact.plastic.deviator_xx),
            h.stats().steps,
        );
        speed_errors.push(
            (precursor_speed / exact.precursor_speed - 1.0).abs() + (plastic_speed / exact.plastic_speed - 1.0).abs(),
        );
    }
    let h: Vec<f64> = ns.iter().map(|n| 10e-3 / *n as f64).collect();
    let r = ConvergenceResult::new(
        "impact",
        "piston-front-speeds",
        1,
        0,
        "cartesian",
        "relative",
        h,
        ns.clone(),
        speed_errors,
        1.0,
        0.75,
    )
    .with_expectation(1.0, 0.75, "captured fronts: first order");
    rows.push(json!({"kind": "piston", "quantity": "front_speed_order", "value": r.observed_order, "reference": 1.0, "cells": ns}));
    spall_table(&mut md, &mut rows, if quick { &[500] } else { &[250, 500, 1000] })?;
    particle_impacts::single_impact(&mut md, &mut rows)?;
    if !quick {
        taylor_table(&mut md, &mut rows)?;
        particle_impacts::convergence(&mut md, &mut rows, &[20, 40, 80])?;
        particle_impacts::critical_velocities(&mut md, &mut rows, &[10, 20, 40])?;
        particle_impacts::symmetry_and_oblique(&mut md, &mut rows, 10)?;
        particle_impacts::extremes(&mut md, &mut rows, 10)?;
    }
    Ok(StudyOutput { results: vec![r], extra_markdown: md, json_rows: rows, plots: Vec::new() })
}

/// The Taylor anvils of §6.6 at 10 and 20 cells per radius (copper) and 10
/// (4340; its Mie–Grüneisen constants are [R], unverified), and the
/// 42CrMo4 code-to-code case of §6.7 (DynELA) at 10 and 20.
fn taylor_table(md: &mut String, rows: &mut Vec<serde_json::Value>) -> Result<(), kinspray::Error> {
    let _ = writeln!(
        md,
        "\n## Taylor anvils (r–z; Johnson & Cook 1983 at {:.0} µs against the experiment, 42CrMo4 at 80 µs against DynELA)\n\n| material | v (m/s) | L0 (mm) | cells / radius | Lf/L0 | reference | error | Df/D0 | reference | max ε_p | energy error | steps | wall (s) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        TAYLOR_TIME * 1e6
    );
    let jc = TaylorRod::johnson_cook;
    let (lf, df, _) = DYNELA_42CRMO4;
    let dynela = TaylorRod::dynela();
    let cases = [
        ("OFHC copper", ofhc_copper(), jc(TAYLOR_LENGTH, 130.0), 0.770, 9.91e-3, &[10, 20][..]),
        ("OFHC copper", ofhc_copper(), jc(TAYLOR_LENGTH, 146.0), 0.736, 10.67e-3, &[10, 20][..]),
        ("OFHC copper", ofhc_copper(), jc(TAYLOR_LENGTH, 190.0), 0.638, 13.56e-3, &[10, 20][..]),
        ("4340 steel", steel_4340(), jc(25.4e-3, 208.0), 0.885, 11.1e-3, &[10][..]),
        ("4340 steel", steel_4340(), jc(12.7e-3, 282.0), 0.843, 10.4e-3, &[10][..]),
        ("4340 steel", steel_4340(), jc(8.1e-3, 343.0), 0.808, 12.0e-3, &[10][..]),
        ("42CrMo4 steel (DynELA)", steel_42crmo4(), dynela, lf / dynela.length, df, &[10, 20][..]),
    ];
    for (name, card, rod, lf_ref, df_ref, resolutions) in cases {
        for &cpr in resolutions {
            let start = std::time::Instant::now();
            let (m, de, h) = taylor_run(&card, rod, cpr)?;
            let wall = start.elapsed().as_secs_f64();
            let df_over_d0_ref = df_ref / rod.diameter;
            let (v, l0) = (rod.velocity, rod.length);
            rows.push(json!({"kind": "taylor", "material": name, "velocity": v, "l0": l0, "lf_over_l0": m.lf_over_l0, "df_over_d0": m.df_over_d0, "reference_lf_over_l0": lf_ref, "reference_df_over_d0": df_over_d0_ref, "cells": cpr, "max_plastic_strain": m.max_plastic_strain, "energy_error": de, "wall_time": wall}));
            let _ = writeln!(
                md,
                "| {name} | {v:.0} | {:.1} | {cpr} | {:.4} | {lf_ref:.3} | {:+.1} % {} | {:.3} | {:.2} | {:.2} | {de:.1e} | {} | {wall:.1} |",
                l0 * 1e3,
                m.lf_over_l0,
                100.0 * (m.lf_over_l0 / lf_ref - 1.0),
                if (m.lf_over_l0 / lf_ref - 1.0).abs() <= 0.03 { "✅" } else { "❌" },
                m.df_over_d0,
                df_over_d0_ref,
                m.max_plastic_strain,
                h.stats().steps,
            );
        }
    }
    let _ = writeln!(
        md,
        "\nDynELA's 42CrMo4 rod (5 × 50 axisymmetric elements, Lagrangian) ends with ε_p = {:.2} at the impact face; Abaqus gives Lf = 26.56 mm, Df = 11.16 mm, ε_p = 1.81 (§6.7).",
        DYNELA_42CRMO4.2
    );
    Ok(())
}

/// The symmetric copper spall at the given resolutions.
fn spall_table(md: &mut String, rows: &mut Vec<serde_json::Value>, ns: &[usize]) -> Result<(), kinspray::Error> {
    const ESTIMATE: f64 = 2.72e-3;
    let _ = writeln!(
        md,
        "\n## Spall (copper on copper, 400 m/s, tensile limit {:.1} GPa, at {:.1} µs)\n\n| cells / 5 mm | spall plane (mm) | estimate (mm) | void insertions | without the limit |\n|---:|---:|---:|---:|---|",
        COPPER_SPALL / 1e9,
        SPALL_TIME * 1e6
    );
    for &n in ns {
        let h = spall(n, Some(COPPER_SPALL))?;
        let plane = spall_plane(&h);
        let whole = spall_plane(&spall(n, None)?);
        rows.push(json!({"kind": "spall", "cells": n, "spall_plane": plane, "reference": ESTIMATE, "void_insertions": h.stats().void_insertions, "without_limit": whole}));
        let _ = writeln!(
            md,
            "| {n} | {} | {:.2} | {} | {} |",
            plane.map_or("none".into(), |x| format!("{:.3}", x * 1e3)),
            ESTIMATE * 1e3,
            h.stats().void_insertions,
            if whole.is_none() { "no void inside" } else { "void inside" },
        );
    }
    Ok(())
}
