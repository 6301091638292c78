//! The `materials` study: single-point drivers of the material models.

use crate::study::{Extra, ExtraPlot, Study, Tier};
use kinspray::materials::cards::{self, CeramicCard, MetalCard};
use kinspray::materials::hugoniot::flyer_plate;
use kinspray::materials::{
    EquationOfState, MaterialPoint, StrengthInput, StrengthModel, ThermalProperties, update_material_point,
};
use serde_json::{Value, json};
use std::fmt::Write;

/// The `materials` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Materials;

impl Study for Materials {
    fn name(&self) -> &'static str {
        "materials"
    }
    fn description(&self) -> &'static str {
        "material models: Hugoniot tables, Johnson-Cook and JH-2 curves, stress-strain paths at 1e3-1e9 /s"
    }
    fn intro(&self) -> &'static str {
        MATERIALS_INTRO
    }
    fn extra(&self, _tier: Tier) -> Extra {
        materials_extra()
    }
}

const RATES: [f64; 3] = [1e3, 1e6, 1e9];

/// A deformation path: velocity gradient per unit rate.
fn path_gradient(kind: &str, rate: f64) -> [[f64; 3]; 3] {
    match kind {
        // Uniaxial strain, compression along x.
        "uniaxial-strain" => [[-rate, 0.0, 0.0], [0.0; 3], [0.0; 3]],
        // Pure shear: equal and opposite stretching (isochoric), equivalent rate = rate.
        _ => [[0.5 * 3f64.sqrt() * rate, 0.0, 0.0], [0.0, -0.5 * 3f64.sqrt() * rate, 0.0], [0.0; 3]],
    }
}

fn drive<E: EquationOfState, S: StrengthModel>(
    eos: &E,
    strength: &S,
    thermal: &ThermalProperties,
    rho0: f64,
    t0: f64,
    kind: &str,
    rate: f64,
    max_strain: f64,
    rows: &mut Vec<Value>,
) -> Vec<(f64, f64)> {
    let steps = 400;
    let dt = max_strain / rate / steps as f64;
    let mut l = path_gradient(kind, rate);
    let mut pt = MaterialPoint::<f64>::at_rest(rho0, t0).expect("valid point");
    let mut curve = vec![(0.0, 0.0)];
    let mut lateral = 0.3 * rate;
    for k in 1..=steps {
        if kind == "uniaxial-stress" {
            // Lateral rate r with sigma_yy = sigma_zz = 0 after the step (secant on a trial copy).
            let residual = |r: f64| {
                let mut trial = pt;
                let lt = [[-rate, 0.0, 0.0], [0.0, r, 0.0], [0.0, 0.0, r]];
                update_material_point(eos, strength, thermal, &lt, dt, &mut trial)
                    .map(|_| trial.cauchy()[1])
                    .unwrap_or(f64::NAN)
            };
            let (mut r0, mut r1) = (lateral, lateral * 1.01 + 1e-3 * rate);
            let (mut f0, mut f1) = (residual(r0), residual(r1));
            for _ in 0..30 {
                if !(f1.is_finite() && f0.is_finite()) || f1 == f0 || f1.abs() < 1e-3 {
                    break;
                }
                let r2 = r1 - f1 * (r1 - r0) / (f1 - f0);
                (r0, f0, r1) = (r1, f1, r2);
                f1 = residual(r1);
            }
            lateral = r1;
            l = [[-rate, 0.0, 0.0], [0.0, lateral, 0.0], [0.0, 0.0, lateral]];
        }
        if update_material_point(eos, strength, thermal, &l, dt, &mut pt).is_err() {
            break;
        }
        let strain = max_strain * k as f64 / steps as f64;
        let y = if kind == "pure-shear" { pt.equivalent_stress() } else { -pt.cauchy()[0] };
        curve.push((strain, y / 1e6));
        if k % 20 == 0 {
            rows.push(json!({
                "kind": kind, "material": strength.name(), "strain_rate": rate, "strain": strain,
                "stress_xx": pt.cauchy()[0], "pressure": pt.pressure, "equivalent_stress": pt.equivalent_stress(),
                "plastic_strain": pt.plastic_strain, "damage": pt.damage, "temperature": pt.temperature,
            }));
        }
    }
    curve
}

fn materials_extra() -> (String, Vec<Value>, Vec<ExtraPlot>) {
    let mut rows = Vec::new();
    let mut md = String::new();
    let metals: Vec<MetalCard> = vec![cards::ofhc_copper(), cards::steel_4340()];
    let ceramics: Vec<CeramicCard> = vec![
        cards::alumina_ad995(),
        cards::aluminium_nitride(),
        cards::silicon_carbide(),
        cards::jh2_example_ceramic(),
    ];
    // Hugoniot tables.
    md.push_str("## Flyer-plate Hugoniot (linear Us–up, impedance matching)\n\n| flyer | target | v (m/s) | p (GPa) | Us target (m/s) | up (m/s) |\n|---|---|---:|---:|---:|---:|\n");
    for f in &metals {
        for t in &metals {
            for v in [100.0, 200.0, 300.0, 400.0, 500.0, 1000.0] {
                let r = flyer_plate(&f.hugoniot(), &t.hugoniot(), v).expect("valid input");
                let _ = writeln!(
                    md,
                    "| {} | {} | {v} | {:.3} | {:.1} | {:.2} |",
                    f.eos.name,
                    t.eos.name,
                    r.pressure / 1e9,
                    r.shock_velocity,
                    r.particle_velocity
                );
                rows.push(json!({"kind": "hugoniot", "material": f.eos.name, "target": t.eos.name, "impact_velocity": v,
                    "pressure": r.pressure, "shock_velocity": r.shock_velocity, "particle_velocity": r.particle_velocity}));
            }
        }
    }
    // The EOS on its own Hugoniot.
    md.push_str("\n## Mie–Grüneisen EOS on its own Hugoniot\n\nAt the Hugoniot state of each card's linear Us–up line (ρ_H = ρ0 Us/(Us − up), e_H = up²/2 from rest, p_H = ρ0 Us up), the EOS pressure p(ρ_H, e_H) against p_H, up to the card's limit (95 % of the singular compression μ = 1/(s − 1)). Until issue #11 the EOS used the factor (1 − Γ0μ/2) instead of (1 − Γ0μ/(2(1 + μ))): on this table that was 1.3 % low at up = 500 m/s and 28 % at up = 4000 m/s for copper (0.4 % and 12 % at the symmetric impact velocities 500 and 4000 m/s, up = v/2).\n\n| material | up (m/s) | p_H (GPa) | p_EOS (GPa) | relative difference |\n|---|---:|---:|---:|---:|\n");
    for m in &metals {
        let e = &m.eos;
        let mu = 0.95 / (e.s - 1.0);
        let eta = mu / (1.0 + mu);
        let up_max = eta * e.c0 / (1.0 - e.s * eta);
        let mut ups: Vec<f64> = [250.0, 500.0, 1000.0, 2000.0, 4000.0].into_iter().filter(|u| *u < up_max).collect();
        ups.push(0.999 * up_max);
        for up in ups {
            let us = e.c0 + e.s * up;
            let (rho, energy, p_h) = (e.rho0 * us / (us - up), 0.5 * up * up, e.rho0 * us * up);
            let p = e.pressure(rho, energy).expect("inside the card's range");
            let _ =
                writeln!(md, "| {} | {up:.0} | {:.4} | {:.4} | {:.1e} |", e.name, p_h / 1e9, p / 1e9, p / p_h - 1.0);
            rows.push(json!({"kind": "eos-hugoniot", "material": e.name, "particle_velocity": up, "hugoniot_pressure": p_h, "eos_pressure": p}));
        }
    }
    // Johnson-Cook.
    md.push_str("\n## Johnson–Cook flow stress (MPa) at ε_p = 0.1\n\n| material | T (K) | 1e-3 /s | 1 /s | 1e3 /s | 1e6 /s | 1e9 /s |\n|---|---:|---:|---:|---:|---:|---:|\n");
    for m in &metals {
        for t in [298.0, 600.0, 1000.0] {
            let mut line = format!("| {} | {t} |", m.strength.name);
            for rate in [1e-3, 1.0, 1e3, 1e6, 1e9] {
                let s = m
                    .strength
                    .flow_stress(&StrengthInput {
                        plastic_strain: 0.1,
                        strain_rate: rate,
                        temperature: t,
                        pressure: 0.0,
                        damage: 0.0,
                    })
                    .expect("valid input");
                let _ = write!(line, " {:.1} |", s / 1e6);
                rows.push(json!({"kind": "jc-flow-stress", "material": m.strength.name, "plastic_strain": 0.1, "strain_rate": rate, "temperature": t, "flow_stress": s}));
            }
            md.push_str(&line);
            md.push('\n');
        }
        for triax in [-0.33, 0.0, 0.33, 0.67, 1.0] {
            let ef = m
                .strength
                .failure_strain(
                    &StrengthInput {
                        plastic_strain: 0.0,
                        strain_rate: 1.0,
                        temperature: 298.0,
                        pressure: 0.0,
                        damage: 0.0,
                    },
                    triax,
                )
                .expect("valid input")
                .unwrap_or(f64::NAN);
            rows.push(json!({"kind": "jc-failure-strain", "material": m.strength.name, "triaxiality": triax, "strain_rate": 1.0, "temperature": 298.0, "failure_strain": ef}));
        }
    }
    // JH-2 curves.
    md.push_str("\n## JH-2 strength (GPa) against pressure\n\n| material | P (GPa) | intact | fractured |\n|---|---:|---:|---:|\n");
    for c in &ceramics {
        for pg in [0.0, 1.0, 2.0, 5.0, 10.0, 20.0] {
            let p = pg * 1e9;
            let si = c.strength.intact(p / c.strength.p_hel, 1.0f64) * c.strength.sigma_hel();
            let sf = c.strength.fractured(p / c.strength.p_hel, 1.0f64) * c.strength.sigma_hel();
            let _ = writeln!(md, "| {} | {pg} | {:.3} | {:.3} |", c.strength.name, si / 1e9, sf / 1e9);
            rows.push(json!({"kind": "jh2-strength", "material": c.strength.name, "pressure": p, "intact_strength": si, "fractured_strength": sf}));
        }
    }
    // Paths and plots.
    let mut plots = Vec::new();
    md.push_str("\n## Stress–strain paths\n\nMetals in pure shear (equivalent stress against equivalent strain) and in uniaxial-stress compression (lateral stresses held at zero by a secant iteration on the lateral strain rate each step), ceramics in uniaxial-strain compression (longitudinal stress), at 1e3, 1e6 and 1e9 /s.\n\n");
    for m in &metals {
        let series: Vec<(String, Vec<(f64, f64)>)> = RATES
            .iter()
            .map(|&r| {
                (
                    format!("{r:.0e} /s"),
                    drive(&m.eos, &m.strength, &m.thermal, m.eos.rho0, 298.0, "pure-shear", r, 0.5, &mut rows),
                )
            })
            .collect();
        let stem = format!("path-{}", slug(&m.strength.name));
        let _ = writeln!(md, "![{}](materials-{stem}.svg)\n", m.strength.name);
        plots.push(ExtraPlot::Lines {
            stem,
            title: format!("{}: pure shear", m.strength.name),
            x: "equivalent strain".into(),
            y: "equivalent stress (MPa)".into(),
            series,
        });
        let series: Vec<(String, Vec<(f64, f64)>)> = RATES
            .iter()
            .map(|&r| {
                let c = drive(&m.eos, &m.strength, &m.thermal, m.eos.rho0, 298.0, "uniaxial-stress", r, 0.3, &mut rows);
                (format!("{r:.0e} /s"), c)
            })
            .collect();
        let stem = format!("uniaxial-stress-{}", slug(&m.strength.name));
        let _ = writeln!(md, "![{} uniaxial stress](materials-{stem}.svg)\n", m.strength.name);
        plots.push(ExtraPlot::Lines {
            stem,
            title: format!("{}: uniaxial stress (compression)", m.strength.name),
            x: "axial strain".into(),
            y: "axial stress (MPa)".into(),
            series,
        });
    }
    for c in &ceramics {
        let series: Vec<(String, Vec<(f64, f64)>)> = RATES
            .iter()
            .map(|&r| {
                (
                    format!("{r:.0e} /s"),
                    drive(&c.eos, &c.strength, &c.thermal, c.eos.rho0, 300.0, "uniaxial-strain", r, 0.05, &mut rows),
                )
            })
            .collect();
        let stem = format!("path-{}", slug(&c.strength.name));
        let _ = writeln!(md, "![{}](materials-{stem}.svg)\n", c.strength.name);
        plots.push(ExtraPlot::Lines {
            stem,
            title: format!("{}: uniaxial strain", c.strength.name),
            x: "compressive strain".into(),
            y: "longitudinal stress (MPa)".into(),
            series,
        });
    }
    (md, rows, plots)
}

fn slug(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect()
}

const MATERIALS_INTRO: &str = "Single-point drivers of the material models with the cards of \
`kinspray::materials::cards` (parameters and provenance in their documentation): flyer-plate Hugoniot \
states, Johnson–Cook flow stress and failure strain, JH-2 intact and fractured strength, and deformation \
paths through the material-point update (hypoelastic Jaumann rate, radial return, damage, plastic-work \
heating, bulking). JSON rows carry `kind`, `material` and every input and output in SI units.";
