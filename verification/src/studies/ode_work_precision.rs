//! The `ode-work-precision` study: the integrators on particle-drag relaxation, error against work.

use crate::drivers::{DragRelaxation, cheapest_per_error, ode_work_precision};
use crate::study::{Extra, ExtraPlot, Study, Tier};

/// The `ode-work-precision` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct OdeWorkPrecision;

impl Study for OdeWorkPrecision {
    fn name(&self) -> &'static str {
        "ode-work-precision"
    }
    fn description(&self) -> &'static str {
        "ODE integrators on particle-drag relaxation: error against RHS evaluations and wall time"
    }
    fn intro(&self) -> &'static str {
        WORK_INTRO
    }
    fn extra(&self, tier: Tier) -> Extra {
        let _ = tier;
        work_extra()
    }
}

fn work_extra() -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>) {
    let (mut s, mut rows, mut plots) = work_case(DragRelaxation::default(), "moderate", "work");
    let stiff = DragRelaxation { tau: 2e-9, ..DragRelaxation::default() };
    s.push_str("\n# Stiff case: a 10 nm-class particle\n\n");
    let (s2, r2, p2) = work_case(stiff, "stiff", "work-stiff");
    s.push_str(&s2);
    rows.extend(r2);
    plots.extend(p2);
    (s, rows, plots)
}

fn work_case(prob: DragRelaxation, label: &str, plot: &str) -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>) {
    let pts = ode_work_precision(prob);
    let mut s = format!(
        "Problem: $u(x) = U(1 + \\tfrac12\\sin(2\\pi x/L))$, $U$ = {} m/s, $L$ = {} m, $\\tau$ = {} s, $T$ = {} s \
         (ten relaxation times). Fixed-step runs from $h = 4\\tau$ down; runs that blow up (explicit methods \
         beyond their stability limit) are left out.\n\n\
         ![work-precision](ode-work-precision-{plot}.svg)\n\n## Cheapest setting per error level ({label})\n\n\
         | error ≤ | method | setting | RHS evaluations | wall time (s) |\n|---:|---|---:|---:|---:|\n",
        prob.speed, prob.wavelength, prob.tau, prob.t_end
    );
    let _ = label;
    for (target, method, best) in cheapest_per_error(&pts) {
        match best {
            Some(p) => s.push_str(&format!(
                "| {target:.0e} | {method} | {:.3e} | {} | {:.2e} |\n",
                p.setting, p.rhs_evaluations, p.wall_time
            )),
            None => s.push_str(&format!("| {target:.0e} | {method} | not reached | | |\n")),
        }
    }
    s.push_str("\n## All points\n\n| method | setting | error | RHS evaluations | wall time (s) |\n|---|---:|---:|---:|---:|\n");
    for p in &pts {
        s.push_str(&format!(
            "| {} | {:.3e} | {:.3e} | {} | {:.2e} |\n",
            p.method, p.setting, p.error, p.rhs_evaluations, p.wall_time
        ));
    }
    let rows = pts
        .iter()
        .map(|p| {
            let mut v = serde_json::to_value(p).expect("serialisable");
            v["case"] = serde_json::Value::from(label);
            v["tau"] = serde_json::Value::from(prob.tau);
            v
        })
        .collect();
    (s, rows, vec![ExtraPlot::WorkPrecision(plot.to_string(), pts)])
}

const WORK_INTRO: &str = "Work–precision of the integrators on particle-drag relaxation (1 µm-class particle, \
$\\tau$ = 2 µs, in a 300 m/s flow with a 1 mm feature): ABM4 PECE with fixed and variable steps, RK4, \
Dormand–Prince 5(4) and the exponential ETD2 integrator (the stiffness remedy). Error: relative error of the final \
velocity against Dormand–Prince at tolerance 1e-14. Wall times are the best of three on this machine (see \
`docs/performance.md`).";
