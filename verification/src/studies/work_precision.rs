//! The `work-precision` study: the isentropic vortex, error against wall time across node set, degree, mesh, RK scheme and flux.

use super::vortex_levels;
use crate::drivers::{EulerRk, VortexFlux, fastest_per_error, vortex_work_point};
use crate::study::{ExtraPlot, Study, StudyOutput, Tier};
use kinspray::dg::NodeSet;
use std::fmt::Write;

/// The `work-precision` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct WorkPrecision;

impl Study for WorkPrecision {
    fn name(&self) -> &'static str {
        "work-precision"
    }
    fn description(&self) -> &'static str {
        "Euler DGSEM, isentropic vortex: error against wall time across node set, degree, mesh, RK scheme and flux"
    }
    fn intro(&self) -> &'static str {
        WORK_PRECISION_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        work_precision(tier.is_quick())
    }
}

fn work_precision(quick: bool) -> Result<StudyOutput, String> {
    let mut settings = Vec::new();
    let degrees: Vec<usize> = if quick { vec![2, 3] } else { (1..=5).collect() };
    for &p in &degrees {
        let base = vortex_levels(p, false)[0];
        let sizes: Vec<usize> = if quick { vec![base] } else { vec![base, 2 * base, 4 * base] };
        let (lobatto, legendre) = (NodeSet::GaussLobatto, NodeSet::GaussLegendre);
        for cells in sizes {
            settings.push((lobatto, p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Hllc));
            settings.push((lobatto, p, cells, EulerRk::Ssprk33, VortexFlux::Hllc));
            settings.push((lobatto, p, cells, EulerRk::Rk4, VortexFlux::Hllc));
            settings.push((lobatto, p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Rusanov));
            settings.push((lobatto, p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Roe));
            settings.push((legendre, p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Hllc));
            settings.push((legendre, p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Rusanov));
        }
    }
    let mut points = Vec::new();
    let mut md = String::from(
        "\n## Isentropic vortex: error against wall time\n\nWeak form on Gauss–Lobatto or Gauss–Legendre nodes, periodic Cartesian meshes of [-10, 10]^2, Courant number 0.5, t = 2; one run per setting on this machine (2 cores, all threads). ★ marks the fastest setting reaching each error level.\n\n",
    );
    let mut failed = Vec::new();
    for (nodes, p, cells, rk, flux) in settings {
        match vortex_work_point(nodes, p, cells, rk, flux) {
            Some(pt) => points.push(pt),
            None => failed.push(format!("{nodes} N = {p}, {cells}^2, {rk:?}, {flux:?}")),
        }
    }
    let fastest = fastest_per_error(&points);
    md.push_str("| error level | fastest setting | error | wall time (s) |\n|---:|---|---:|---:|\n");
    for (level, best) in &fastest {
        if let Some(b) = best {
            let _ = writeln!(
                md,
                "| {level:.0e} | {}, N = {}, {}², {:?}, {:?} | {:.3e} | {:.3} |",
                b.nodes, b.degree, b.cells, b.rk, b.flux, b.error, b.wall_time
            );
        }
    }
    md.push_str("\n![work-precision](work-precision-vortex.svg)\n\n| node set | N | cells | RK | flux | nodes | L2 ρ error | wall time (s) | RHS evaluations | |\n|---|---:|---:|---|---|---:|---:|---:|---:|---|\n");
    let mut rows = Vec::new();
    for pt in &points {
        let star = fastest.iter().any(|(_, b)| b.is_some_and(|b| std::ptr::eq(b, pt)));
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:?} | {:?} | {} | {:.3e} | {:.3} | {} | {} |",
            pt.nodes,
            pt.degree,
            pt.cells,
            pt.rk,
            pt.flux,
            pt.dofs,
            pt.error,
            pt.wall_time,
            pt.rhs_evaluations,
            if star { "★" } else { "" }
        );
        rows.push(serde_json::to_value(pt).map_err(|e| e.to_string())?);
    }
    if !failed.is_empty() {
        let _ = writeln!(md, "\nUnstable at Courant number 0.5 (not plotted): {}.", failed.join("; "));
    }
    let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for pt in &points {
        let label = format!("{} N={} {:?} {:?}", pt.nodes, pt.degree, pt.rk, pt.flux);
        let xy = (pt.wall_time.log10(), pt.error.log10());
        match series.iter_mut().find(|s| s.0 == label) {
            Some(s) => s.1.push(xy),
            None => series.push((label, vec![xy])),
        }
    }
    let plots = vec![ExtraPlot::Lines {
        stem: "vortex".into(),
        title: "isentropic vortex: L2 density error against wall time".into(),
        x: "log10 wall time (s)".into(),
        y: "log10 L2 error".into(),
        series,
    }];
    Ok(StudyOutput { results: vec![], extra_markdown: md, json_rows: rows, plots })
}

const WORK_PRECISION_INTRO: &str = "The speed/accuracy trade of the Euler solver: the isentropic vortex at t = 2 \
across node set (Gauss–Lobatto, Gauss–Legendre), degree (1–5), mesh size, Runge–Kutta scheme (Carpenter–Kennedy RK4(5), SSPRK(3,3), RK4) and surface flux \
(HLLC, Rusanov, Roe), error against wall time, with the fastest setting for each error level marked. Wall times are \
from one run on this machine; compare settings, not machines.";
