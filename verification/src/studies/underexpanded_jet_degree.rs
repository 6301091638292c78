//! The `underexpanded-jet-degree` study (issue #14): the planar jet of
//! [`super::UnderexpandedJet`] at $p_0/p_b = 500$ at N = 1, 2 and 3 on one
//! mesh (elements of D/2 at the slit), so that the degree alone changes: how
//! far the N = 1 sweep of `underexpanded-jet` is from a degree-converged
//! first shock. Its own study for its cost (N = 3 runs about an hour here).

use super::{jet_case, tagged_row};
use crate::drivers::{JetCase, JetRun, run_jet};
use crate::study::{ExtraPlot, Study, StudyOutput, Tier};
use std::fmt::Write;

/// The `underexpanded-jet-degree` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct UnderexpandedJetDegree;

impl Study for UnderexpandedJetDegree {
    fn name(&self) -> &'static str {
        "underexpanded-jet-degree"
    }
    fn description(&self) -> &'static str {
        "underexpanded planar jet at p0/pb = 500, N = 1-3 on one mesh: degree convergence of the first centreline shock"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        study(tier.is_quick())
    }
}

/// Slit element of the study, in units of D: the half slit is one element.
pub const DEGREE_STUDY_SLIT_ELEMENT: f64 = 0.5;

/// The runs of a tier: (degree, pressure ratio), all on [`DEGREE_STUDY_SLIT_ELEMENT`].
pub fn jet_degree_runs(quick: bool) -> Vec<(usize, f64)> {
    if quick { vec![(2, 20.0)] } else { vec![(1, 500.0), (2, 500.0), (3, 500.0)] }
}

/// The case of a run: [`jet_case`] with the slit element of this study.
pub fn jet_degree_case(degree: usize, ratio: f64, quick: bool) -> JetCase {
    JetCase { first_cell: DEGREE_STUDY_SLIT_ELEMENT, ..jet_case(degree, ratio, quick) }
}

fn study(quick: bool) -> Result<StudyOutput, String> {
    let mut md = String::from(
        "## First centreline shock against the degree\n\nOne mesh, elements of D/2 at the slit growing by 10 % \
         outward; mean over ten samples in the second half of each run, with their range; \"change\" is against the \
         next lower degree.\n\n\
         | N | p0/p_b | elements | nodes | finished | x_M/D | range | x_M/(D p0/p_b) | change | Mach disk | peak M | \
         min ρ (kg/m³) | min p (Pa) | steps | retries | wall time (s) |\n\
         |---:|---:|---|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    let mut rows = Vec::new();
    let mut lines = Vec::new();
    let mut previous: Option<f64> = None;
    let mut problems = Vec::new();
    for (degree, ratio) in jet_degree_runs(quick) {
        let r: JetRun = run_jet(&jet_degree_case(degree, ratio, quick));
        let nodes = r.elements[0] * r.elements[1] * (degree + 1) * (degree + 1);
        let change = match previous {
            Some(p) if p.is_finite() && r.mach_disk_distance.is_finite() => {
                format!("{:+.1} %", 100.0 * (r.mach_disk_distance / p - 1.0))
            }
            _ => "–".into(),
        };
        let _ = writeln!(
            md,
            "| {} | {} | {}×{} | {} | {} | {:.1} | {:.1}–{:.1} | {:.3} | {} | {:.0} % | {:.2} | {:.2e} | {:.2e} | {} | {} | {:.0} |",
            degree,
            ratio,
            r.elements[0],
            r.elements[1],
            nodes,
            if r.finished { "yes" } else { "**no**" },
            r.mach_disk_distance,
            r.range[0],
            r.range[1],
            r.mach_disk_distance / ratio,
            change,
            100.0 * r.mach_disk_fraction,
            r.peak_mach,
            r.min_density,
            r.min_pressure,
            r.steps,
            r.retries,
            r.wall_time
        );
        if let Some(f) = &r.failure {
            let _ = writeln!(md, "\nN = {degree} at p0/p_b = {ratio} failed: {f}\n");
            problems.push(format!("N = {degree} at p0/p_b = {ratio}: {f}"));
        } else if !(r.finished && r.min_density > 0.0 && r.min_pressure > 0.0) {
            problems.push(format!("N = {degree} at p0/p_b = {ratio}: not finished with positive states"));
        }
        previous = Some(r.mach_disk_distance);
        lines.push((format!("N = {degree}"), r.centreline.clone()));
        rows.push(tagged_row(&r, "underexpanded-jet-degree", "underexpanded-jet")?);
    }
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    md.push_str("\n![centreline](underexpanded-jet-degree-centreline.svg)\n\nThe centreline Mach number at the end.\n");
    let plots = vec![ExtraPlot::Lines {
        stem: "centreline".into(),
        title: "Underexpanded planar jet: centreline Mach number against the degree".into(),
        x: "x/D".into(),
        y: "M".into(),
        series: lines,
    }];
    Ok(StudyOutput { results: Vec::new(), extra_markdown: md, json_rows: rows, plots })
}

const INTRO: &str = "The `underexpanded-jet` study measures the first centreline shock of the planar sonic-slit jet \
at N = 1 over pressure ratios 20 to 500, and at N = 2 only at 100, where it moved 11 % closer and the peak Mach \
number rose from 6.5 to 9.5: N = 1 under-resolves the expansion. This study runs the ratio of the aerosol-deposition \
nozzle, 500, at N = 1, 2 and 3 on one mesh (elements of D/2 at the slit, half the slit one element; otherwise the set-up \
of `underexpanded-jet`), so the degree alone changes, and reports how much the first shock moves from one degree to \
the next. Expect the shock to move toward the slit with the degree, by less at each step if the degree converges; the \
jet is not steady, so the ranges matter as much as the means.";
