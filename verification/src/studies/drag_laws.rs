//! The `drag-laws` study: every drag and viscosity law over its range.

use crate::study::{Extra, ExtraPlot, Study, Tier};
use kinspray::gas::{ConstantViscosity, Keyes, PowerLaw, Sutherland, ViscosityLaw};
use kinspray::particles::drag::{
    CunninghamConstants, DragInput, DragLaw, Epstein, Henderson, Loth, SchillerNaumann, Stokes, StokesCunningham,
};
use serde_json::{Value, json};
use std::fmt::Write;

/// The `drag-laws` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct DragLaws;

impl Study for DragLaws {
    fn name(&self) -> &'static str {
        "drag-laws"
    }
    fn description(&self) -> &'static str {
        "particle drag coefficients (Stokes to Loth) over Re and Mach; viscosity laws for air"
    }
    fn intro(&self) -> &'static str {
        DRAG_INTRO
    }
    fn extra(&self, _tier: Tier) -> Extra {
        drag_extra()
    }
}

fn input(re: f64, m: f64) -> DragInput<f64> {
    DragInput::from_re_mach(re, m, 1.4).expect("Re > 0, M >= 0")
}

fn laws(s: &DragInput<f64>) -> Vec<(&'static str, f64)> {
    vec![
        ("Stokes", Stokes.cd(s).expect("input in range")),
        ("Schiller-Naumann", SchillerNaumann.cd(s).expect("input in range")),
        ("Stokes-Cunningham (Davies)", StokesCunningham(CunninghamConstants::DAVIES).cd(s).expect("input in range")),
        ("Epstein (diffuse)", Epstein::DIFFUSE.cd(s).expect("input in range")),
        ("Henderson", Henderson.cd(s).expect("input in range")),
        ("Loth", Loth.cd(s).expect("input in range")),
    ]
}

fn drag_extra() -> (String, Vec<Value>, Vec<ExtraPlot>) {
    let mut rows = Vec::new();
    let mut md = String::from("## C_D against Re at fixed Mach\n\n");
    let mut plots = Vec::new();
    for m in [0.1, 0.5, 1.0, 1.5, 3.0, 10.0] {
        let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for k in 0..=48 {
            let re = 10f64.powf(-2.0 + 0.125 * k as f64);
            let s = input(re, m);
            for (name, cd) in laws(&s) {
                rows.push(json!({"law": name, "re": re, "mach": m, "kn": s.kn, "cd": cd}));
                if m >= 1.0
                    && (name == "Stokes"
                        || name == "Schiller-Naumann"
                        || name.starts_with("Stokes-C")
                        || name.starts_with("Epstein"))
                {
                    continue; // incompressible laws are not plotted beyond M = 1
                }
                match series.iter_mut().find(|(n, _)| n == name) {
                    Some((_, p)) => p.push((re.log10(), cd.log10())),
                    None => series.push((name.to_string(), vec![(re.log10(), cd.log10())])),
                }
            }
        }
        let stem = format!("cd-mach-{m}").replace('.', "p");
        let _ = writeln!(md, "![C_D at M = {m}](drag-laws-{stem}.svg)\n");
        plots.push(ExtraPlot::Lines {
            stem,
            title: format!("drag coefficient at M = {m}"),
            x: "log10 Re".into(),
            y: "log10 C_D".into(),
            series,
        });
    }
    md.push_str("## Selected values\n\n| Re | M | Kn | Stokes | Schiller–Naumann | Cunningham | Epstein | Henderson | Loth |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (re, m) in
        [(0.1, 0.1), (1.0, 0.5), (1.0, 1.5), (10.0, 0.3), (10.0, 2.0), (100.0, 0.5), (100.0, 2.0), (1000.0, 0.3)]
    {
        let s = input(re, m);
        let v = laws(&s);
        let _ = writeln!(
            md,
            "| {re} | {m} | {:.3} | {} |",
            s.kn,
            v.iter().map(|(_, c)| format!("{c:.4}")).collect::<Vec<_>>().join(" | ")
        );
    }
    md.push_str("\n## Viscosity laws (µPa s)\n\n| T (K) | Keyes | Sutherland | Sutherland, low-T corrected | power law 0.76 |\n|---:|---:|---:|---:|---:|\n");
    let corr = Sutherland { low_temperature_correction: true, ..Sutherland::AIR };
    let pl = PowerLaw { mu_ref: 1.8462e-5, t_ref: 300.0, omega: 0.76 };
    let mut visc: Vec<(String, Vec<(f64, f64)>)> =
        vec![("Keyes".into(), vec![]), ("Sutherland".into(), vec![]), ("Sutherland low-T".into(), vec![])];
    for t in [10.0, 14.0, 20.0, 30.0, 40.0, 50.0, 60.0, 80.0, 100.0, 150.0, 200.0, 300.0, 500.0, 1000.0] {
        let vals = [Keyes::AIR.viscosity(t), Sutherland::AIR.viscosity(t), corr.viscosity(t), pl.viscosity(t)]
            .map(|v| v.expect("T > 0"));
        let _ = writeln!(
            md,
            "| {t} | {:.3} | {:.3} | {:.3} | {:.3} |",
            vals[0] * 1e6,
            vals[1] * 1e6,
            vals[2] * 1e6,
            vals[3] * 1e6
        );
        for (name, v) in ["Keyes", "Sutherland", "Sutherland (low-T corrected)", "power law 0.76"].iter().zip(vals) {
            rows.push(json!({"law": name, "temperature": t, "viscosity": v}));
        }
        for (k, v) in vals.iter().take(3).enumerate() {
            visc[k].1.push((t, v * 1e6));
        }
    }
    let _ = ConstantViscosity(1.8e-5);
    md.push_str("\n![viscosity](drag-laws-viscosity.svg)\n");
    plots.push(ExtraPlot::Lines {
        stem: "viscosity".into(),
        title: "viscosity laws for air".into(),
        x: "T (K)".into(),
        y: "viscosity (µPa s)".into(),
        series: visc,
    });
    (md, rows, plots)
}

const DRAG_INTRO: &str = "Drag coefficients of every drag law over Re = 0.01–10^4 at Mach 0.1–10 (Kn from \
Kn = sqrt(pi gamma/2) M/Re, gamma = 1.4, T_w/T = 1), and the viscosity laws for air from 10 to 1000 K. The tests \
hold Henderson and Loth to the computed anchors of `docs/reference-values.md` (Henderson and Loth drag anchors) (0.2 %), the \
viscosity laws to its viscosity table. JSON rows: `law`, `re`, `mach`, `kn`, `cd`; for viscosity `law`, `temperature`, \
`viscosity`.";
