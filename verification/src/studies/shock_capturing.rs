//! The `shock-capturing` study (issue #14), 1-D part: DG of degree 1–4 with
//! each shock-capturing scheme on the shock tubes, by degrees of freedom.

use super::{bounded, vortex_levels};
use crate::drivers::{
    CaptureScheme, CapturedTubeRun, EulerCase, EulerForm, SEDOV_ENERGY, SEDOV_RADIUS, SHU_OSHER_REFERENCE_DOFS,
    ShuOsherRun, ViscosityModel, becker_errors, becker_viscosity_ratio, capture_courant, euler_convergence,
    extreme_cases, run_captured_tube, run_sedov, run_shu_osher, shock_tube_cases, shu_osher_reference,
};
use crate::study::{ExtraPlot, Study, StudyOutput, Tier};
use kinspray::dg::ViscousScheme;
use kinspray::verify::{ConvergenceResult, least_squares_order};
use rayon::prelude::*;
use std::fmt::Write;

/// The `shock-capturing` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShockCapturing;

impl Study for ShockCapturing {
    fn name(&self) -> &'static str {
        "shock-capturing"
    }
    fn description(&self) -> &'static str {
        "DG N = 1-4 with subcell FV blending, artificial viscosity and the Zhang-Shu limiter on Sod, Lax, Toro 1-5 and Leblanc, by DOF"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        shock_capturing(tier.is_quick())
    }
}

/// Degrees of freedom of the full tier's resolutions.
pub const FULL_DOFS: [usize; 5] = [120, 240, 480, 960, 1920];

/// Largest |relative error| of the Sedov front radius on 16² elements at N =
/// 3 (the quick tier's regression guard; measured 2.8 %).
pub const SEDOV_TOLERANCE_16: f64 = 0.035;

/// Smallest least-squares L1 density order (finest three) required of
/// `blend-zs`, `av`, `av-zs` and `av-hr` where they finish: 0.5 (a contact smeared
/// over $O(h^{1/2})$ by first-order subcells is the worst case).
pub const REQUIRED_DENSITY_ORDER: f64 = 0.5;

fn shock_capturing(quick: bool) -> Result<StudyOutput, String> {
    let all_cases = shock_tube_cases();
    let (cases, schemes, degrees, dofs): (Vec<_>, Vec<CaptureScheme>, Vec<usize>, Vec<usize>) = if quick {
        let pick = ["sod", "toro-2-123", "leblanc"];
        (
            all_cases.into_iter().filter(|c| pick.contains(&c.name)).collect(),
            vec![
                CaptureScheme::Blend,
                CaptureScheme::BlendZhangShu,
                CaptureScheme::Viscosity,
                CaptureScheme::ViscosityZhangShu,
                CaptureScheme::Hartmann,
            ],
            vec![3],
            vec![240, 480, 960],
        )
    } else {
        (all_cases, CaptureScheme::ALL.to_vec(), vec![1, 2, 3, 4], FULL_DOFS.to_vec())
    };
    let mut jobs = Vec::new();
    for c in &cases {
        for s in &schemes {
            for &p in &degrees {
                jobs.push((*c, *s, p));
            }
        }
    }
    let series: Vec<Vec<CapturedTubeRun>> =
        jobs.par_iter().map(|(c, s, p)| dofs.iter().map(|&n| run_captured_tube(c, *s, *p, n)).collect()).collect();
    let mut md = String::new();
    let mut rows = Vec::new();
    let mut results = Vec::new();
    let mut problems = Vec::new();
    let mut plots = Vec::new();
    let mut orders =
        vec!["| case | scheme | N | L1 ρ | L1 v | L1 p |".to_string(), "|---|---|---:|---:|---:|---:|".to_string()];
    for case in &cases {
        let _ = writeln!(
            md,
            "\n## {} (γ = {}, left {:?}, right {:?}, x0 = {}, t = {})\n\n![{0}](shock-capturing-{0}.svg)\n\n\
             | scheme | N | DOF | L1 ρ | L1 v | L1 p | overshoot | min ρ | min p | steps | retries | flagged | status |\n\
             |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|",
            case.name, case.gamma, case.left, case.right, case.x0, case.t_end
        );
        let mut lines = Vec::new();
        for ((c, scheme, degree), runs) in jobs.iter().zip(&series) {
            if c.name != case.name {
                continue;
            }
            for r in runs {
                let status = r.failure.as_ref().map_or("ok".to_string(), |f| format!("failed: {}", shorten(f)));
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.2e} | {:.3e} | {:.3e} | {} | {} | {} | {status} |",
                    r.scheme,
                    r.degree,
                    r.dofs,
                    r.l1_density,
                    r.l1_velocity,
                    r.l1_pressure,
                    r.overshoot,
                    r.min_density,
                    r.min_pressure,
                    r.steps,
                    r.retries,
                    r.flagged_elements
                );
                rows.push(serde_json::to_value(r).map_err(|e| e.to_string())?);
            }
            let failed = runs.iter().any(|r| r.failure.is_some());
            if failed && scheme.claims_positivity() {
                problems.push(format!(
                    "{} N = {degree} on {} failed although it claims positivity",
                    scheme.name(),
                    c.name
                ));
            }
            if failed {
                continue;
            }
            let h: Vec<f64> = runs.iter().map(|r| (c.domain.1 - c.domain.0) / r.dofs as f64).collect();
            let n: Vec<usize> = runs.iter().map(|r| r.dofs).collect();
            // Least-squares L1 orders over the finest three resolutions, for every scheme (reported);
            // a convergence series with its requirement only for the positivity-preserving variant's density.
            let fit = dofs.len().saturating_sub(3);
            let order = |e: &[f64]| least_squares_order(&h[fit..], &e[fit..]);
            let (ed, ev, ep): (Vec<f64>, Vec<f64>, Vec<f64>) = (
                runs.iter().map(|r| r.l1_density).collect(),
                runs.iter().map(|r| r.l1_velocity).collect(),
                runs.iter().map(|r| r.l1_pressure).collect(),
            );
            let (od, ov, op) = (order(&ed), order(&ev), order(&ep));
            orders.push(format!("| {} | {} | {degree} | {od:.2} | {ov:.2} | {op:.2} |", c.name, scheme.name()));
            rows.push(serde_json::json!({"kind": "order", "case": c.name, "scheme": scheme.name(), "degree": degree,
                "density": od, "velocity": ov, "pressure": op}));
            if *degree == 3 {
                lines.push((
                    format!("{} N = 3", scheme.name()),
                    runs.iter().map(|r| ((r.dofs as f64).log10(), r.l1_density.log10())).collect(),
                ));
            }
            if matches!(
                scheme,
                CaptureScheme::BlendZhangShu
                    | CaptureScheme::Viscosity
                    | CaptureScheme::ViscosityZhangShu
                    | CaptureScheme::Hartmann
            ) {
                let r = ConvergenceResult::new(
                    "shock-capturing",
                    &format!("{} / {}", c.name, scheme.name()),
                    1,
                    *degree,
                    "cartesian",
                    "L1(density)",
                    h.clone(),
                    n.clone(),
                    ed,
                    0.5,
                    REQUIRED_DENSITY_ORDER,
                )
                .with_fit_from(fit);
                results.push(r);
            }
        }
        plots.push(ExtraPlot::Lines {
            stem: case.name.to_string(),
            title: format!("{}: L1 density error against DOF", case.name),
            x: "log10 DOF".into(),
            y: "log10 L1(rho)".into(),
            series: lines,
        });
    }
    // The extremes at N = 3 with every scheme (the limited ones must finish).
    let extreme_dofs = if quick { vec![240] } else { vec![240, 960] };
    let mut extreme = Vec::new();
    for c in extreme_cases() {
        for s in CaptureScheme::ALL {
            for &n in &extreme_dofs {
                extreme.push((c, s, n));
            }
        }
    }
    let extreme_runs: Vec<CapturedTubeRun> =
        extreme.par_iter().map(|(c, s, n)| run_captured_tube(c, *s, 3, *n)).collect();
    let _ = writeln!(
        md,
        "\n## Extremes at N = 3\n\n`mach-50` (a Mach 50 shock), `density-1e8` (expansion into a 1e-8 near vacuum), \
         `pressure-1e10` (blast with pressure ratio 1e10); see `extreme_cases`. The schemes that claim positivity must \
         finish; the others report how they fail.\n\n| case | scheme | DOF | L1 ρ | L1 p | overshoot | min ρ | min p | \
         steps | retries | status |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    );
    for r in &extreme_runs {
        let status = r.failure.as_ref().map_or("ok".to_string(), |f| format!("failed: {}", shorten(f)));
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.3e} | {:.3e} | {:.2e} | {:.3e} | {:.3e} | {} | {} | {status} |",
            r.case,
            r.scheme,
            r.dofs,
            r.l1_density,
            r.l1_pressure,
            r.overshoot,
            r.min_density,
            r.min_pressure,
            r.steps,
            r.retries
        );
        let mut row = serde_json::to_value(r).map_err(|e| e.to_string())?;
        row["kind"] = "extreme".into();
        rows.push(row);
        let claims = CaptureScheme::ALL.iter().any(|s| s.name() == r.scheme && s.claims_positivity());
        if claims && r.failure.is_some() {
            problems.push(format!("{} on {} ({} DOF) failed although it claims positivity", r.scheme, r.case, r.dofs));
        }
    }
    // Shu–Osher against a computed reference (full tier only: the reference takes about two minutes).
    if !quick {
        let reference = shu_osher_reference(SHU_OSHER_REFERENCE_DOFS)?;
        let _ = writeln!(
            md,
            "\n## Shu–Osher (Mach 3 shock into entropy waves, t = 1.8)\n\nAgainst a computed reference: `blend-zs`, N = 3, \
             {} DOF; its L1 density difference to the same scheme at half the DOF is {:.3e} (the reference's own error \
             is about that or less). L1 density errors by DOF (`F`: failed):\n\n| scheme | N | 240 | 480 | 960 | 1920 |\n\
             |---|---:|---:|---:|---:|---:|",
            reference.dofs, reference.self_difference
        );
        rows.push(serde_json::json!({"kind": "shu-osher-reference", "dofs": reference.dofs, "self_difference": reference.self_difference}));
        let mut jobs = Vec::new();
        for scheme in [CaptureScheme::Split, CaptureScheme::Blend, CaptureScheme::BlendZhangShu] {
            for p in 1..=4 {
                for n in [240, 480, 960, 1920] {
                    jobs.push((scheme, p, n));
                }
            }
        }
        let runs: Vec<ShuOsherRun> = jobs.par_iter().map(|&(s, p, n)| run_shu_osher(s, p, n, &reference)).collect();
        for chunk in runs.chunks(4) {
            let cells: Vec<String> = chunk
                .iter()
                .map(|r| if r.failure.is_some() { "F".to_string() } else { format!("{:.3e}", r.l1_density) })
                .collect();
            let _ = writeln!(md, "| {} | {} | {} |", chunk[0].scheme, chunk[0].degree, cells.join(" | "));
            for r in chunk {
                let mut row = serde_json::to_value(r).map_err(|e| e.to_string())?;
                row["kind"] = "shu-osher".into();
                rows.push(row);
                if r.scheme == "blend-zs" && r.failure.is_some() {
                    problems
                        .push(format!("shu-osher blend-zs N = {} ({} DOF) failed: {:?}", r.degree, r.dofs, r.failure));
                }
            }
        }
    }
    // Sedov (2-D cylindrical blast), blend-zs.
    let sedov_cases: Vec<(usize, usize, f64)> = if quick {
        vec![(3, 16, 1e-5), (3, 16, 1e-14)]
    } else {
        vec![(3, 16, 1e-5), (3, 32, 1e-5), (3, 64, 1e-5), (3, 32, 1e-14), (2, 32, 1e-5)]
    };
    let _ = writeln!(
        md,
        "\n## Sedov blast (2-D cylindrical, quarter plane)\n\nE0 = {SEDOV_ENERGY} per unit length, γ = 1.4, ρ0 = 1: \
         the shock is at R = {SEDOV_RADIUS} at t = 1 (ExactPack). `blend-zs` (Rusanov), SSP RK3. R is the front of the \
         smeared shock (outermost radius at half-way from ρ0 to the peak); `inner` is the peak-density radius, `centre` \
         half-way between (reported only: the inner edge does not converge monotonically; see `drivers::sedov`). \
         Required: every run finishes with positive density and pressure; symmetry about the diagonal to 1e-10; the \
         front error at N = 3 decreases from 16² to 32² to 64² (full tier) and stays within {:.1} % on 16² (quick \
         tier, a regression guard). The issue's target, 1 % on a moderate mesh, is **not met** by the front: 1.2 % \
         on 64².\n\n\
         | N | elements | p0 | R | error | inner | centre | symmetry | peak ρ | min ρ | min p | steps | retries | status |\n\
         |---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|",
        100.0 * SEDOV_TOLERANCE_16
    );
    let mut front_errors = Vec::new();
    for (p, n, p0) in sedov_cases {
        let r = run_sedov(p, n, p0);
        let status = r.failure.as_ref().map_or("ok".to_string(), |f| format!("failed: {}", shorten(f)));
        let _ = writeln!(
            md,
            "| {p} | {n}² | {p0:.0e} | {:.4} | {:+.2} % | {:.4} | {:.4} | {:.1e} | {:.3} | {:.3e} | {:.3e} | {} | {} | {status} |",
            r.shock_radius,
            100.0 * r.relative_error,
            r.peak_radius,
            r.centre_radius,
            r.symmetry_error,
            r.peak_density,
            r.min_density,
            r.min_pressure,
            r.steps,
            r.retries
        );
        if r.failure.is_some() || !(r.min_density > 0.0 && r.min_pressure > 0.0) || !(r.symmetry_error <= 1e-10) {
            problems.push(format!("sedov N = {p}, {n}², p0 = {p0:e}: {r:?}"));
        } else if (p, n) == (3, 16) && !(r.relative_error.abs() <= SEDOV_TOLERANCE_16) {
            problems.push(format!("sedov N = 3, 16²: radius error {:+.2} %", 100.0 * r.relative_error));
        }
        if p == 3 && p0 == 1e-5 {
            front_errors.push(r.relative_error.abs());
        }
        let mut row = serde_json::to_value(&r).map_err(|e| e.to_string())?;
        row["kind"] = "sedov".into();
        rows.push(row);
    }
    if front_errors.len() > 1 && !front_errors.windows(2).all(|w| w[1] < w[0]) {
        problems.push(format!("sedov: the front error does not decrease with refinement: {front_errors:?}"));
    }
    let _ = writeln!(
        md,
        "\n## Observed L1 orders (least squares over the finest three resolutions; runs that failed have none)\n\n{}",
        orders.join("\n")
    );
    if !quick {
        // Smooth flow must not be touched: the vortex at N = 3 with the blending on keeps its order.
        let levels = vortex_levels(3, false);
        let mesh = bounded(levels[0], levels.len());
        for (form, scheme, what) in [
            (EulerForm::Blended, "blend", "split form with the blending as above"),
            (EulerForm::Viscosity, "av", "weak form with the Persson–Peraire viscosity on ρ (defaults)"),
            (
                EulerForm::Hartmann,
                "av-hr",
                "weak form with Hartmann's residual viscosity (defaults; on everywhere, vanishing as h^(N+2-β))",
            ),
        ] {
            let vortex = euler_convergence::<2, 4>(EulerCase::Vortex, form, 3, &mesh).map_err(|e| e.to_string())?;
            let _ = writeln!(
                md,
                "\n## Smooth flow: the isentropic vortex at N = 3 with `{scheme}`\n\nThe `euler-vortex` case \
                 (Cartesian levels {levels:?}), {what}; required L2 order ≥ N + 1 − 0.2 = 3.8 for every variable, \
                 as without capturing.\n\n| norm | observed order | errors |\n|---|---:|---|"
            );
            for r in &vortex {
                let _ = writeln!(
                    md,
                    "| {} | {:.2} | {:?} |",
                    r.norm,
                    r.observed_order,
                    r.error.iter().map(|e| format!("{e:.3e}")).collect::<Vec<_>>()
                );
                rows.push(serde_json::json!({"kind": "smooth", "case": "vortex", "scheme": scheme, "degree": 3, "norm": r.norm, "observed_order": r.observed_order}));
            }
            results.extend(vortex);
        }
    }
    // Becker's viscous shock with the artificial viscosity: small against the physical one once resolved.
    let becker_cells: &[usize] = if quick { &[4, 8] } else { &[2, 4, 6, 8, 16, 32, 64] };
    let _ = writeln!(
        md,
        "\n## Becker's viscous shock with the artificial viscosity (N = 3)\n\nThe `ns-exact` case (μ = 0.16875, \
         shock thickness parameter l = 0.28125 on [−2, 2]) with the Persson–Peraire viscosity on ρ (`av`) or \
         Hartmann's residual viscosity (`av-hr`) added (defaults): the largest ratio ε ρ/μ of the artificial to the \
         physical kinematic viscosity over the initial and final states, and L2(ρ) at t = 0.5 with and without \
         it.\n\n| scheme | elements | h/l | ε ρ/μ max | L2 ρ with AV | L2 ρ without |\n\
         |---|---:|---:|---:|---:|---:|"
    );
    for (model, scheme) in [(ViscosityModel::PerssonPeraire, "av"), (ViscosityModel::Hartmann, "av-hr")] {
        for &cells in becker_cells {
            let (ratio, e) = becker_viscosity_ratio(3, cells, model).map_err(|e| e.to_string())?;
            let (plain, _) = becker_errors(3, ViscousScheme::Br1, cells).map_err(|e| e.to_string())?;
            let _ = writeln!(
                md,
                "| {scheme} | {cells} | {:.2} | {ratio:.3e} | {:.3e} | {:.3e} |",
                4.0 / cells as f64 / 0.28125,
                e[0],
                plain[0]
            );
            rows.push(serde_json::json!({"kind": "smooth", "case": "becker", "scheme": scheme, "degree": 3,
                "elements": cells, "av_ratio": ratio, "l2_density": e[0], "l2_density_without": plain[0]}));
        }
    }
    let _ = writeln!(md, "\nCourant numbers (units of `max_dt`): {}.", {
        let v: Vec<String> = [1, 2, 3, 4].iter().map(|&p| format!("N = {p}: {:.3}", capture_courant(p))).collect();
        v.join(", ")
    });
    if !problems.is_empty() {
        return Err(format!("shock-capturing: {}", problems.join("; ")));
    }
    results.sort_by(|a, b| a.case.cmp(&b.case).then(a.degree.cmp(&b.degree)).then(a.norm.cmp(&b.norm)));
    Ok(StudyOutput { results, extra_markdown: md, json_rows: rows, plots })
}

/// The first line of a failure, at most 160 characters, without table-breaking bars.
fn shorten(s: &str) -> String {
    let line = s.lines().next().unwrap_or("").replace('|', "/");
    if line.chars().count() > 160 { format!("{}…", line.chars().take(160).collect::<String>()) } else { line }
}

const INTRO: &str = "DG of degree N = 1–4 on the shock tubes of the `shock-tubes` study (Sod, Lax, Toro 1–5, \
Leblanc) with eight schemes and SSP RK3 at Courant number min(0.4, 0.9/N): `weak` (plain weak form, HLLC), `split` \
(flux differencing with Ranocha's entropy-conservative flux, HLLC), `blend` (`split` blended with the HLLC subcell \
finite volume by the Hennemann et al. 2021 indicator on ρp, α_max = 0.5, α_min = 0.001, smoothing), `blend-zs` \
(`blend` with Rusanov surface and subcell fluxes and the Zhang–Shu limiter: the positivity-preserving variant) and \
`weak-zs` (the weak form, Rusanov, with the limiter alone), `av` (the weak form, HLLC, with the Persson–Peraire \
artificial viscosity on ρ, defaults c0 = 3, κ = 1, ε0 = λh/N, BR1) and `av-zs` (`av` with Rusanov and the limiter; it \
does not claim positivity: the viscous face fluxes change the element means outside the Zhang–Shu condition), `av-hr` \
(the weak form, HLLC, with Hartmann's residual-based viscosity, defaults C = 1, β = 0.1, capped at λh/N, its scales from \
the initial state's largest ρ and |v| + c and the domain length as reference length; it retries a failed step at half \
the step like the limited schemes and redoes a step longer than its end state allows, because a residual viscosity \
switches on within a step). The limited schemes use Rusanov because the Zhang–Shu \
mean-positivity condition, Courant number 1/N in `max_dt` units, is proven for the Lax–Friedrichs flux in the nodal \
wave speeds (HLL-type fluxes need 1/(2N) in their bounding speeds). The exact solution is imposed at both ends (Dirichlet). Errors are L1 norms by the LGL quadrature of the nodal errors at the final time, \
by degrees of freedom (elements × (N + 1)); overshoot is the largest nodal density outside the exact range, relative \
to that range; min ρ and min p are over every step; `flagged` counts the elements with α > 0 (ε > 0 for `av`, `av-zs`, `av-hr`) at the final time. \
A limited scheme whose stage goes bad (wave speeds outgrowing the step's) retries the step at half the step, \
at most 10 times (`retries`). Requirements: every run of a scheme that claims positivity (`-zs`) finishes; \
`blend-zs`, `av`, `av-zs` and `av-hr` reach L1 density order ≥ 0.5 over the finest three resolutions where they finish; the other schemes are reported (the plain schemes are expected to fail on the strong cases: \
that is what the capturing is for).";
