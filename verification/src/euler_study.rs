//! The Euler studies: `shock-tubes` (first-order fluxes against the exact
//! Riemann solution) and the smooth DG studies.

use crate::studies::{ExtraPlot, StudyOutput};
use kinspray_verification::drivers::{KNOWN_FAILURES, TubeFlux, shock_tube_cases, shock_tube_study};
use serde_json::json;
use std::fmt::Write;

pub fn shock_tubes(quick: bool) -> Result<StudyOutput, String> {
    let cells: Vec<usize> = if quick { vec![100, 200, 400] } else { vec![100, 200, 400, 800, 1600] };
    let cases = shock_tube_cases();
    let study = shock_tube_study(&cases, &TubeFlux::ALL, &cells);
    let mut md = String::new();
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    md.push_str("\n## Known failures\n\n");
    for (flux, case, why) in KNOWN_FAILURES {
        let _ = writeln!(md, "- **{flux}** on **{case}**: {why}.");
    }
    for r in study.runs.iter().filter(|r| r.failure.is_some()) {
        let _ = writeln!(md, "  - {} on {}, N = {}: {}", r.flux, r.case, r.n, r.failure.as_deref().unwrap_or(""));
    }
    if !study.unexpected.is_empty() {
        md.push_str("\n**Unexpected:**\n\n");
        for u in &study.unexpected {
            let _ = writeln!(md, "- ❌ {u}");
        }
    }
    for case in &cases {
        let _ = writeln!(
            md,
            "\n## {} (γ = {}, left {:?}, right {:?}, x0 = {}, t = {})\n\n![{0}](shock-tubes-{0}.svg)\n\n| flux | N | L1 ρ | L1 v | L1 p | min ρ | min p | steps | status |\n|---|---:|---:|---:|---:|---:|---:|---:|---|",
            case.name, case.gamma, case.left, case.right, case.x0, case.t_end
        );
        let mut series = Vec::new();
        for flux in TubeFlux::ALL {
            let mut pts = Vec::new();
            for r in study.runs.iter().filter(|r| r.case == case.name && r.flux == flux.name()) {
                let status = r.failure.as_ref().map_or("ok".to_string(), |_| "failed".to_string());
                let _ = writeln!(
                    md,
                    "| {} | {} | {:.4e} | {:.4e} | {:.4e} | {:.3e} | {:.3e} | {} | {status} |",
                    r.flux, r.n, r.l1_density, r.l1_velocity, r.l1_pressure, r.min_density, r.min_pressure, r.steps
                );
                rows.push(serde_json::to_value(r).map_err(|e| e.to_string())?);
                if r.failure.is_none() {
                    pts.push(((r.n as f64).log10(), r.l1_density.log10()));
                }
            }
            if !pts.is_empty() {
                series.push((flux.name().to_string(), pts));
            }
            let of = |var: &str| {
                study
                    .results
                    .iter()
                    .find(|s| s.case == format!("{} / {}", case.name, flux.name()) && s.norm == format!("L1({var})"))
                    .map(|s| s.observed_order)
            };
            if let (Some(d), Some(v), Some(p)) = (of("density"), of("velocity"), of("pressure")) {
                rows.push(json!({"kind": "order", "case": case.name, "flux": flux.name(), "density": d, "velocity": v, "pressure": p}));
            }
        }
        plots.push(ExtraPlot::Lines {
            stem: case.name.to_string(),
            title: format!("{}: L1 density error", case.name),
            x: "log10 N".into(),
            y: "log10 L1(rho)".into(),
            series,
        });
    }
    let mut results = study.results;
    if !study.unexpected.is_empty() {
        // An unexpected failure (or an unexpected pass) must fail the study.
        return Err(format!("shock-tubes: {}", study.unexpected.join("; ")));
    }
    results.sort_by(|a, b| a.case.cmp(&b.case).then(a.norm.cmp(&b.norm)));
    Ok(StudyOutput { results, extra_markdown: md, json_rows: rows, plots })
}

pub const SHOCK_TUBES_INTRO: &str = "First-order Godunov-type schemes (DG with degree 0, forward Euler at CFL 0.5 on \
each flux's own wave speeds) for every Euler flux on Sod, Lax, Toro's tests 1–5 (Toro 2009, Table 6.2; test 2 is the \
123 near-vacuum problem) and Leblanc, against the exact Riemann solution. L1 errors of density, velocity and pressure \
at the final time (midpoint rule per cell), observed least-squares order over the finest three resolutions, and \
positivity (minimum density and pressure over every step). Required orders: density ≥ 0.4 (design 1/2: contacts \
smear over O(h^1/2)), velocity and pressure ≥ 0.5 (design 1); Leblanc's velocity is reported only (pre-asymptotic \
in the near-vacuum state). A run stops at the first inadmissible state with the DG error (time, cell, state).";

use crate::studies::Job;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh, read_gmsh};
use kinspray_verification::drivers::{
    EulerCase, EulerForm, EulerRk, MeshSpec, VortexFlux, euler_convergence, euler_free_stream_residual,
    fastest_per_error, vortex_work_point,
};
use std::path::PathBuf;

fn euler_job<const D: usize, const NV: usize>(case: EulerCase, form: EulerForm, p: usize, mesh: MeshSpec) -> Job
where
    kinspray::equations::Euler<D>: kinspray::equations::ConservationLaw<D, NV>,
    kinspray_verification::drivers::PeriodicEulerMms: kinspray::verify::ExactSolution<D, NV>,
{
    Box::new(move || euler_convergence::<D, NV>(case, form, p, &mesh).map_err(|e| e.to_string()))
}

fn perturbed(cells: usize, levels: usize) -> MeshSpec {
    MeshSpec::Perturbed { cells, levels, amplitude: 0.15, seed: 3 }
}

/// Vortex levels on [-5, 5]^2 per degree (finest three fitted); perturbed
/// meshes at N >= 3 get a fifth level (still pre-asymptotic at four). The
/// quick subset is N = 2 on [16, 32, 64].
fn vortex_levels(p: usize, perturbed: bool) -> Vec<usize> {
    // The hierarchies are the shortest ones whose finest three levels are asymptotic
    // (pairwise orders within 0.1 of the fit): N = 1 perturbed and N = 3 need one more
    // level than the rest.
    match (p, perturbed) {
        (1, false) => doubling(16, 4),
        (1, true) => doubling(16, 5),
        (3, false) => doubling(8, 5),
        (3, true) => doubling(8, 6),
        (2, _) | (_, false) => doubling(8, 4),
        _ => doubling(8, 5),
    }
}

fn bounded(cells: usize, levels: usize) -> MeshSpec {
    MeshSpec::Perturbed { cells, levels, amplitude: 0.0, seed: 0 }
}

pub fn vortex_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    if quick {
        jobs.push((
            "vortex p=2 cartesian".into(),
            euler_job::<2, 4>(EulerCase::Vortex, EulerForm::Weak, 2, bounded(16, 3)),
        ));
        return jobs;
    }
    for p in 1..=5 {
        for pert in [false, true] {
            let levels = vortex_levels(p, pert);
            let (c, n) = (levels[0], levels.len());
            let mesh = if pert { perturbed(c, n) } else { bounded(c, n) };
            let name = if pert { "perturbed" } else { "cartesian" };
            jobs.push((format!("vortex p={p} {name}"), euler_job::<2, 4>(EulerCase::Vortex, EulerForm::Weak, p, mesh)));
        }
    }
    jobs
}

fn doubling(c: usize, n: usize) -> Vec<usize> {
    (0..n).map(|k| c << k).collect()
}

pub fn mms_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    let degrees = |full: usize, q: &[usize]| -> Vec<usize> { if quick { q.to_vec() } else { (1..=full).collect() } };
    for p in degrees(5, &[2]) {
        // N = 5 reaches round-off (3e-14) at 128 cells: stop at 64.
        let c = match p {
            1 | 2 => 32,
            5 => 8,
            _ => 16,
        };
        let m = MeshSpec::Cartesian(doubling(c, 4));
        jobs.push((format!("1-D p={p}"), euler_job::<1, 3>(EulerCase::PeriodicMms, EulerForm::Weak, p, m)));
    }
    for p in degrees(4, &[1, 2]) {
        let c = if p == 2 { 4 } else { 8 };
        for form in [EulerForm::Weak, EulerForm::SplitRanocha] {
            let m = MeshSpec::Cartesian(doubling(c, 4));
            jobs.push((format!("2-D p={p} {form:?}"), euler_job::<2, 4>(EulerCase::PeriodicMms, form, p, m)));
        }
    }
    // 3-D at N = 2, 3. N = 1 is not asymptotic below 64^3 elements (pairwise
    // orders 1.53, 1.84 on 8, 16, 32), which this machine cannot afford in the report.
    for p in if quick { 2..=2 } else { 2..=3 } {
        let m = if p == 2 { MeshSpec::Cartesian(doubling(4, 3)) } else { MeshSpec::Cartesian(doubling(2, 4)) };
        jobs.push((format!("3-D p={p}"), euler_job::<3, 5>(EulerCase::PeriodicMms, EulerForm::SplitRanocha, p, m)));
    }
    for p in degrees(5, &[3]) {
        // N = 1 on perturbed hierarchies needs four refinements of the perturbed mesh
        // before the element distortion stops dominating (pairwise 1.04, 1.30, 1.76 on 8..64).
        let (c, n) = match p {
            1 => (8, 5),
            2..=4 => (4, 4),
            _ => (2, 4),
        };
        jobs.push((
            format!("supersonic p={p} cartesian"),
            euler_job::<2, 4>(EulerCase::SupersonicMms, EulerForm::Weak, p, bounded(c, n)),
        ));
        if !quick {
            jobs.push((
                format!("supersonic p={p} perturbed"),
                euler_job::<2, 4>(EulerCase::SupersonicMms, EulerForm::Weak, p, perturbed(c, n)),
            ));
        }
    }
    jobs
}

fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data").join(file)
}

/// The free-stream residual must stay at round-off: at most this, relative to the flux-divergence scale.
pub const FREE_STREAM_TOLERANCE: f64 = 1e-12;

pub fn free_stream(quick: bool) -> Result<StudyOutput, String> {
    let mut md = String::from(
        "\n## Residual of a constant state\n\nmax |du/dt| relative to (|v| + a) max|u| / h, weak and split form (HLLC), constant supersonic SI state with Dirichlet data on every boundary; required ≤ 1e-12.\n\n| mesh | dim | N | residual | |\n|---|---:|---:|---:|---|\n",
    );
    let mut rows = Vec::new();
    let mut bad = Vec::new();
    let e = |x: kinspray::mesh::MeshError| x.to_string();
    let gmsh2: UnstructuredMesh<2> = read_gmsh(data("square_h0.25.msh")).map_err(e)?;
    let mut pert2 = CartesianMesh::<2>::cube(-1.0, 1.0, 6, false).build().map_err(e)?;
    pert2.perturb(0.2, 11).map_err(e)?;
    let hex3: UnstructuredMesh<3> = read_gmsh(data("box_hex.msh")).map_err(e)?;
    let mut pert3 = CartesianMesh::<3>::cube(-1.0, 1.0, 3, false).build().map_err(e)?;
    pert3.perturb(0.2, 11).map_err(e)?;
    // Degree 0 (finite volume) included: its face vectors come from the linear geometry.
    let degrees: Vec<usize> = if quick { vec![0, 1, 3] } else { (0..=5).collect() };
    let mut record = |name: &str, dim: usize, p: usize, r: Result<f64, kinspray::dg::DgError>| -> Result<(), String> {
        let r = r.map_err(|e| e.to_string())?;
        let ok = r <= FREE_STREAM_TOLERANCE;
        if !ok {
            bad.push(format!("{name} N = {p}: {r:e}"));
        }
        let _ = writeln!(md, "| {name} | {dim} | {p} | {r:.2e} | {} |", if ok { "✅" } else { "❌" });
        rows.push(json!({"mesh": name, "dim": dim, "degree": p, "residual": r}));
        Ok(())
    };
    for &p in &degrees {
        record("gmsh square_h0.25 (quads)", 2, p, euler_free_stream_residual::<2, 4>(&gmsh2, p))?;
        record("perturbed 6x6", 2, p, euler_free_stream_residual::<2, 4>(&pert2, p))?;
        record("gmsh box_hex (hexes)", 3, p, euler_free_stream_residual::<3, 5>(&hex3, p))?;
        record("perturbed 3x3x3", 3, p, euler_free_stream_residual::<3, 5>(&pert3, p))?;
    }
    if !bad.is_empty() {
        return Err(format!("free-stream residual above {FREE_STREAM_TOLERANCE:e}: {}", bad.join("; ")));
    }
    Ok(StudyOutput { results: vec![], extra_markdown: md, json_rows: rows, plots: vec![] })
}

pub fn work_precision(quick: bool) -> Result<StudyOutput, String> {
    let mut settings = Vec::new();
    let degrees: Vec<usize> = if quick { vec![2, 3] } else { (1..=5).collect() };
    for &p in &degrees {
        let base = vortex_levels(p, false)[0];
        let sizes: Vec<usize> = if quick { vec![base] } else { vec![base, 2 * base, 4 * base] };
        for cells in sizes {
            settings.push((p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Hllc));
            settings.push((p, cells, EulerRk::Ssprk33, VortexFlux::Hllc));
            settings.push((p, cells, EulerRk::Rk4, VortexFlux::Hllc));
            settings.push((p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Rusanov));
            settings.push((p, cells, EulerRk::CarpenterKennedy45, VortexFlux::Roe));
        }
    }
    let mut points = Vec::new();
    let mut md = String::from(
        "\n## Isentropic vortex: error against wall time\n\nWeak form, periodic Cartesian meshes of [-10, 10]^2, Courant number 0.5, t = 2; one run per setting on this machine (2 cores, all threads). ★ marks the fastest setting reaching each error level.\n\n",
    );
    let mut failed = Vec::new();
    for (p, cells, rk, flux) in settings {
        match vortex_work_point(p, cells, rk, flux) {
            Some(pt) => points.push(pt),
            None => failed.push(format!("N = {p}, {cells}^2, {rk:?}, {flux:?}")),
        }
    }
    let fastest = fastest_per_error(&points);
    md.push_str("| error level | fastest setting | error | wall time (s) |\n|---:|---|---:|---:|\n");
    for (level, best) in &fastest {
        if let Some(b) = best {
            let _ = writeln!(
                md,
                "| {level:.0e} | N = {}, {}², {:?}, {:?} | {:.3e} | {:.3} |",
                b.degree, b.cells, b.rk, b.flux, b.error, b.wall_time
            );
        }
    }
    md.push_str("\n![work-precision](work-precision-vortex.svg)\n\n| N | cells | RK | flux | nodes | L2 ρ error | wall time (s) | RHS evaluations | |\n|---:|---:|---|---|---:|---:|---:|---:|---|\n");
    let mut rows = Vec::new();
    for pt in &points {
        let star = fastest.iter().any(|(_, b)| b.is_some_and(|b| std::ptr::eq(b, pt)));
        let _ = writeln!(
            md,
            "| {} | {} | {:?} | {:?} | {} | {:.3e} | {:.3} | {} | {} |",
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
        let label = format!("N={} {:?} {:?}", pt.degree, pt.rk, pt.flux);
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

pub const VORTEX_INTRO: &str = "The isentropic vortex (Shu 1997; the Trixi.jl vortex: ρ∞ = 1, v∞ = (1, 1), p∞ = 25, \
ε = 5, γ = 1.4) on [-5, 5]^2 with exact Dirichlet data to t = 1 (a quarter of the nodes of the periodic [-10, 10]^2 \
setup for the same resolution of the unit vortex core), weak-form DGSEM with the HLLC flux, Carpenter–Kennedy RK4(5) \
at Courant number 0.5 (reduced with h for N + 1 > 4), on Cartesian meshes and on randomly perturbed (15 %) \
unstructured hierarchies. Four levels, except five at N = 3 on Cartesian meshes and at N = 1, 4, 5 on perturbed \
ones, and six at N = 3 on perturbed ones (each hierarchy is the shortest whose finest three levels are \
asymptotic); the least-squares order is fitted over \
the finest three (coarser levels, 1.25 m elements for a 1 m vortex core, are pre-asymptotic). Required: L2 ≥ N + 1 \
− 0.2 for every variable; L∞(ρ) ≥ N + 1 − 0.5 on Cartesian meshes and ≥ N − 0.2 on perturbed ones (the pointwise \
estimate of DG on non-affine meshes, as in the advection study).";

pub const MMS_INTRO: &str = "Manufactured solutions of the Euler equations with sources by forward-mode AD through \
the Euler flux: the periodic solution ρ = ρv_d = 2 + 0.1 sin(π(Σx − t)), ρE = ρ² (Trixi.jl's, in 1-D, 2-D and 3-D; \
weak form and Ranocha's entropy-conservative split form, HLLC surface flux; 3-D at N = 2, 3, since N = 1 is not \
asymptotic below 64^3 elements), and a dimensional supersonic (Mach ≈ 3) \
solution in the form of Roy et al. 2004 with their supersonic magnitudes (ρ = 1 kg/m³, v = 800 m/s, p = 1e5 Pa) on \
[-1, 1]^2 m with Dirichlet data, on Cartesian and perturbed meshes. Finest three levels fitted; required L2 ≥ N + 1 − \
0.2; L∞(ρ) ≥ N + 1 − 0.5 on Cartesian meshes, ≥ N − 0.2 on perturbed ones.";

pub const FREE_STREAM_INTRO: &str = "Free-stream preservation: a constant supersonic SI state must have a zero \
right-hand side to round-off on randomly perturbed and Gmsh unstructured meshes in 2-D and 3-D, weak and \
split form, degrees 1–5 (the metric terms are computed in conservative curl form, so the discrete metric \
identities hold).";

pub const WORK_PRECISION_INTRO: &str = "The speed/accuracy trade of the Euler solver: the isentropic vortex at t = 2 \
across degree (1–5), mesh size, Runge–Kutta scheme (Carpenter–Kennedy RK4(5), SSPRK(3,3), RK4) and surface flux \
(HLLC, Rusanov, Roe), error against wall time, with the fastest setting for each error level marked. Wall times are \
from one run on this machine; compare settings, not machines.";
