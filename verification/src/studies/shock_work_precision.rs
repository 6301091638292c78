//! The `shock-work-precision` study (issue #14): the speed/accuracy trade of
//! the shock-capturing schemes, error against wall time across degree, mesh
//! and scheme, on Sod's shock tube (L1 density error against the exact
//! solution) and the Sedov blast (relative error of the front radius).

use super::tagged_row;
use crate::drivers::{CaptureScheme, CapturedTubeRun, SedovRun, run_captured_tube, run_sedov_with, shock_tube_cases};
use crate::study::{ExtraPlot, Study, StudyOutput, Tier};
use std::fmt::Write;

/// The `shock-work-precision` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShockWorkPrecision;

impl Study for ShockWorkPrecision {
    fn name(&self) -> &'static str {
        "shock-work-precision"
    }
    fn description(&self) -> &'static str {
        "shock capturing: error against wall time across degree, mesh and scheme (Sod, Sedov)"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        study(tier.is_quick())
    }
}

/// Runs shorter than this are repeated three times and the fastest kept.
const REPEAT_BELOW: f64 = 0.5;

/// Sod error levels (L1 density) for the fastest-setting table.
pub const SOD_LEVELS: [f64; 5] = [1e-2, 5e-3, 2e-3, 1e-3, 5e-4];
/// Sedov error levels (|relative front error|) for the fastest-setting table.
pub const SEDOV_LEVELS: [f64; 5] = [0.05, 0.03, 0.02, 0.015, 0.01];

/// The Sod settings of a tier: (scheme, degree, degrees of freedom).
pub fn sod_settings(quick: bool) -> Vec<(CaptureScheme, usize, usize)> {
    let mut out = Vec::new();
    if quick {
        for p in [1, 3] {
            for dofs in [200, 400] {
                out.push((CaptureScheme::BlendZhangShu, p, dofs));
            }
        }
        return out;
    }
    let dofs = [100, 200, 400, 800, 1600];
    // First order: the weak form at N = 0 is the finite-volume scheme with the HLLC flux.
    for &n in &dofs {
        out.push((CaptureScheme::Weak, 0, n));
    }
    let schemes = [
        CaptureScheme::BlendZhangShu,
        CaptureScheme::Blend,
        CaptureScheme::WeakZhangShu,
        CaptureScheme::Viscosity,
        CaptureScheme::Hartmann,
    ];
    for scheme in schemes {
        for p in 1..=4 {
            for &n in &dofs {
                out.push((scheme, p, n));
            }
        }
    }
    out
}

/// The Sedov settings of a tier: (scheme, degree, elements per direction).
pub fn sedov_settings(quick: bool) -> Vec<(CaptureScheme, usize, usize)> {
    if quick {
        return vec![(CaptureScheme::BlendZhangShu, 3, 16)];
    }
    let (b, w) = (CaptureScheme::BlendZhangShu, CaptureScheme::WeakZhangShu);
    vec![
        (b, 1, 32),
        (b, 1, 64),
        (b, 1, 128),
        (b, 2, 16),
        (b, 2, 32),
        (b, 2, 64),
        (b, 3, 16),
        (b, 3, 32),
        (b, 3, 64),
        (b, 3, 128),
        // `weak-zs` only on the coarser meshes (the limiter alone holding the blast): even so,
        // N = 3 on 16² took 4.9 M steps, about 67 min of the study's 98 (the step collapses);
        // `SEDOV_STEP_BUDGET` now stops it as a failed run after 1e5 steps.
        (w, 1, 32),
        (w, 3, 16),
        (w, 3, 32),
    ]
}

/// A point of the plot: label of its series, error, wall time.
struct Point {
    series: String,
    setting: String,
    error: f64,
    wall_time: f64,
}

/// The fastest point reaching each level, as markdown rows.
fn fastest_rows(points: &[Point], levels: &[f64], percent: bool) -> String {
    let mut md = String::from("| error level | fastest setting | error | wall time (s) |\n|---:|---|---:|---:|\n");
    for &level in levels {
        let best = points.iter().filter(|p| p.error <= level).min_by(|a, b| a.wall_time.total_cmp(&b.wall_time));
        let show = |e: f64| if percent { format!("{:.2} %", 100.0 * e) } else { format!("{e:.1e}") };
        match best {
            Some(b) => {
                let _ = writeln!(md, "| {} | {} | {} | {:.3} |", show(level), b.setting, show(b.error), b.wall_time);
            }
            None => {
                let _ = writeln!(md, "| {} | none reached it | | |", show(level));
            }
        }
    }
    md
}

/// Series of (log10 wall time, log10 error) per label, in the points' order.
fn series(points: &[Point]) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut out: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for p in points.iter().filter(|p| p.error > 0.0 && p.wall_time > 0.0) {
        let xy = (p.wall_time.log10(), p.error.log10());
        match out.iter_mut().find(|s| s.0 == p.series) {
            Some(s) => s.1.push(xy),
            None => out.push((p.series.clone(), vec![xy])),
        }
    }
    out
}

/// `run_captured_tube`, repeated three times when it is shorter than [`REPEAT_BELOW`], the fastest kept.
fn timed_tube(scheme: CaptureScheme, degree: usize, dofs: usize) -> CapturedTubeRun {
    let sod = shock_tube_cases().into_iter().find(|c| c.name == "sod").expect("the Sod case");
    let mut run = run_captured_tube(&sod, scheme, degree, dofs);
    if run.wall_time < REPEAT_BELOW {
        for _ in 0..2 {
            let again = run_captured_tube(&sod, scheme, degree, dofs);
            run.wall_time = run.wall_time.min(again.wall_time);
        }
    }
    run
}

fn study(quick: bool) -> Result<StudyOutput, String> {
    let mut md = String::new();
    let mut rows = Vec::new();
    let mut problems = Vec::new();
    // Sod.
    let mut sod_points = Vec::new();
    let mut sod_table = String::from(
        "| scheme | N | DOF | L1 ρ | wall time (s) | steps | retries | status |\n|---|---:|---:|---:|---:|---:|---:|---|\n",
    );
    for (scheme, p, dofs) in sod_settings(quick) {
        let r = timed_tube(scheme, p, dofs);
        let status = match &r.failure {
            None => "ok".to_string(),
            Some(f) => format!("failed: {}", f.chars().take(80).collect::<String>()),
        };
        let _ = writeln!(
            sod_table,
            "| {} | {} | {} | {:.3e} | {:.4} | {} | {} | {} |",
            r.scheme, r.degree, r.dofs, r.l1_density, r.wall_time, r.steps, r.retries, status
        );
        if r.failure.is_none() {
            if !(r.l1_density.is_finite() && r.wall_time > 0.0) {
                problems.push(format!("sod {} N = {} at {} DOF: error {}", r.scheme, r.degree, r.dofs, r.l1_density));
            }
            let series =
                if r.degree == 0 { "FV (HLLC) N=0".to_string() } else { format!("{} N={}", r.scheme, r.degree) };
            sod_points.push(Point {
                series,
                setting: format!("{}, N = {}, {} DOF", r.scheme, r.degree, r.dofs),
                error: r.l1_density,
                wall_time: r.wall_time,
            });
        }
        if r.failure.is_some() && scheme.claims_positivity() {
            problems.push(format!("sod {} N = {} at {} DOF failed: {}", r.scheme, r.degree, r.dofs, status));
        }
        rows.push(tagged_row(&r, "shock-work-precision", "sod-work")?);
    }
    let _ = writeln!(md, "Threads: {} (the rayon pool; the Sod runs use one).", rayon::current_num_threads());
    md.push_str(
        "\n## Sod's shock tube: L1 density error against wall time\n\nt = 0.2, 1-D, one thread, SSP RK3 at Courant \
         number min(0.4, 0.9/N); runs under 0.5 s are the fastest of three. N = 0 is the first-order finite volume \
         (HLLC). Failed runs are not plotted.\n\n![sod](shock-work-precision-sod.svg)\n\n",
    );
    md.push_str(&fastest_rows(&sod_points, &SOD_LEVELS, false));
    md.push_str("\n<details><summary>Every Sod run</summary>\n\n");
    md.push_str(&sod_table);
    md.push_str("\n</details>\n");
    // Sedov.
    let mut sedov_points = Vec::new();
    let mut sedov_table = String::from(
        "| scheme | N | elements | nodes | R | error | wall time (s) | steps | retries | min p | status |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
    );
    let mut finest_n3: Option<SedovRun> = None;
    for (scheme, p, n) in sedov_settings(quick) {
        let r = run_sedov_with(scheme, p, n, 1e-5);
        let status = match &r.failure {
            None => "ok".to_string(),
            Some(f) => format!("failed: {}", f.chars().take(80).collect::<String>()),
        };
        let nodes = (n * (p + 1)).pow(2);
        let _ = writeln!(
            sedov_table,
            "| {} | {} | {n}² | {nodes} | {:.4} | {:+.2} % | {:.1} | {} | {} | {:.2e} | {} |",
            r.scheme,
            p,
            r.shock_radius,
            100.0 * r.relative_error,
            r.wall_time,
            r.steps,
            r.retries,
            r.min_pressure,
            status
        );
        if r.failure.is_none() {
            sedov_points.push(Point {
                series: format!("{} N={}", r.scheme, p),
                setting: format!("{}, N = {p}, {n}²", r.scheme),
                error: r.relative_error.abs(),
                wall_time: r.wall_time,
            });
            if !(r.min_density > 0.0 && r.min_pressure > 0.0) {
                problems.push(format!("sedov {} N = {p}, {n}²: not positive", r.scheme));
            }
        } else if scheme == CaptureScheme::BlendZhangShu {
            problems.push(format!("sedov blend-zs N = {p}, {n}² failed: {}", r.failure.as_deref().unwrap_or("")));
        }
        if scheme == CaptureScheme::BlendZhangShu && p == 3 && finest_n3.as_ref().is_none_or(|f| f.elements < n) {
            finest_n3 = Some(r.clone());
        }
        rows.push(tagged_row(&r, "shock-work-precision", "sedov-work")?);
    }
    md.push_str(
        "\n## Sedov blast: front error against wall time\n\nThe quarter-plane cylindrical blast of the `shock-capturing` \
         study (R = 0.75 at t = 1, p0 = 1e-5, SSP RK3, Rusanov surface flux, Zhang–Shu limiter), error = |R − 0.75| / \
         0.75 of the front of the smeared shock; one run each on all threads.\n\n\
         ![sedov](shock-work-precision-sedov.svg)\n\n",
    );
    md.push_str(&fastest_rows(&sedov_points, &SEDOV_LEVELS, true));
    md.push('\n');
    md.push_str(&sedov_table);
    if let Some(f) = &finest_n3 {
        let met = f.failure.is_none() && f.relative_error.abs() <= 0.01;
        let _ = writeln!(
            md,
            "\nThe issue's target, the radius within 1 % on a moderate mesh: `blend-zs` at N = 3 on {}² elements \
             ({} nodes per direction) gives {:+.2} %: **{}**.",
            f.elements,
            f.elements * 4,
            100.0 * f.relative_error,
            if met { "met" } else { "not met" }
        );
        rows.push(serde_json::json!({
            "study": "shock-work-precision", "kind": "sedov-target", "elements": f.elements, "degree": 3,
            "relative_error": f.relative_error, "met": met,
        }));
    }
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    let plots = vec![
        ExtraPlot::Lines {
            stem: "sod".into(),
            title: "Sod, t = 0.2: L1 density error against wall time".into(),
            x: "log10 wall time (s)".into(),
            y: "log10 L1 density error".into(),
            series: series(&sod_points),
        },
        ExtraPlot::Lines {
            stem: "sedov".into(),
            title: "Sedov blast, t = 1: front radius error against wall time".into(),
            x: "log10 wall time (s)".into(),
            y: "log10 |relative radius error|".into(),
            series: series(&sedov_points),
        },
    ];
    Ok(StudyOutput { results: Vec::new(), extra_markdown: md, json_rows: rows, plots })
}

const INTRO: &str = "The choice a user makes when a flow has shocks: which scheme, which degree, how fine a mesh, for \
an error at a cost. Sod's shock tube at t = 0.2 (L1 density error against the exact solution, 100 to 1600 degrees of \
freedom) with every scheme of the `shock-capturing` study that finishes it (`blend-zs`, `blend`, `weak-zs`, `av`, \
`av-hr` at N = 1–4, and the first-order finite volume), and the Sedov blast (the relative error of the front radius) \
with the two schemes that claim positivity (`blend-zs` at N = 1–3 from 16² to 128² elements, `weak-zs` at N = 1 \
and 3 on the coarser meshes). Wall times are from this machine (the Sod runs under 0.5 s are the fastest of three, the rest one run); \
compare settings, not machines. Shocks cap the \
order of accuracy at one, so a higher degree pays only through a smaller constant: the tables say where it does.";
