//! The `shock-tubes` study: first-order Godunov-type schemes (DG with
//! degree 0, forward Euler at CFL 0.5 on each flux's own wave speeds: Naive
//! for Rusanov, Davis for HLL, Einfeldt for HLLE, HLLC and Roe, the
//! Guermond–Popov bound for LLF-GP and the exact Godunov flux) on the classical Riemann
//! problems, for every Euler flux, against the exact solution
//! ([`ExactRiemannSolver`]).
//!
//! Cases (all with transmissive boundaries): Sod (1978); Lax (1954); Toro's
//! tests 1–5 (Toro 2009, Table 6.2: modified Sod with a sonic rarefaction, the
//! 123 near-vacuum problem, the left and right halves of the blast wave, and
//! the collision of two shocks); Leblanc ($\gamma = 5/3$, density ratio 1000,
//! pressure ratio $10^9$). Errors are L1 norms (midpoint rule per cell) of
//! density, velocity and pressure at the final time; positivity is the
//! minimum density and pressure over every step. A run that produces an
//! inadmissible state stops with the DG error (time, cell, state) as its
//! failure.

use kinspray::dg::{BoundaryConditions, Dg, DgError, DgParams, Extrapolation, WeakForm};
use kinspray::equations::{Euler, Primitive, WaveSpeedEstimate};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::{
    ExactGodunov, ExactRiemannSolver, Hll, Hllc, Hlle, LocalLaxFriedrichs, NumericalFlux, RiemannState, Roe, Rusanov,
};
use kinspray::verify::ConvergenceResult;
use kinspray::verify::cases::ShockTube;
use serde::Serialize;

/// The fluxes of the study.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum TubeFlux {
    /// Rusanov with $|v| + a$.
    Rusanov,
    /// Local Lax–Friedrichs with the Guermond–Popov bound.
    LlfGuermondPopov,
    /// HLL with Davis speeds.
    HllDavis,
    /// HLLE.
    Hlle,
    /// HLLC (Einfeldt speeds).
    Hllc,
    /// Roe with the Harten–Hyman fix.
    Roe,
    /// Exact Godunov.
    Godunov,
}

impl TubeFlux {
    /// Every flux.
    pub const ALL: [TubeFlux; 7] = [
        TubeFlux::Rusanov,
        TubeFlux::LlfGuermondPopov,
        TubeFlux::HllDavis,
        TubeFlux::Hlle,
        TubeFlux::Hllc,
        TubeFlux::Roe,
        TubeFlux::Godunov,
    ];
    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            TubeFlux::Rusanov => "rusanov",
            TubeFlux::LlfGuermondPopov => "llf-guermond-popov",
            TubeFlux::HllDavis => "hll-davis",
            TubeFlux::Hlle => "hlle",
            TubeFlux::Hllc => "hllc",
            TubeFlux::Roe => "roe",
            TubeFlux::Godunov => "godunov",
        }
    }
}

/// One run of the study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShockTubeRun {
    /// Case name.
    pub case: &'static str,
    /// Flux name.
    pub flux: &'static str,
    /// Cells.
    pub n: usize,
    /// L1 error of density.
    pub l1_density: f64,
    /// L1 error of velocity.
    pub l1_velocity: f64,
    /// L1 error of pressure.
    pub l1_pressure: f64,
    /// Minimum density over the run.
    pub min_density: f64,
    /// Minimum pressure over the run.
    pub min_pressure: f64,
    /// Time steps taken.
    pub steps: usize,
    /// Why the run stopped early (`None` if it reached the final time).
    pub failure: Option<String>,
}

/// Runs `case` with `flux` on `n` cells.
pub fn run_shock_tube(case: &ShockTube, flux: TubeFlux, n: usize) -> ShockTubeRun {
    match flux {
        TubeFlux::Rusanov => run_with(case, flux, Rusanov, n),
        TubeFlux::LlfGuermondPopov => {
            run_with(case, flux, LocalLaxFriedrichs { speeds: WaveSpeedEstimate::GuermondPopov }, n)
        }
        TubeFlux::HllDavis => run_with(case, flux, Hll { speeds: WaveSpeedEstimate::Davis }, n),
        TubeFlux::Hlle => run_with(case, flux, Hlle, n),
        TubeFlux::Hllc => run_with(case, flux, Hllc::default(), n),
        TubeFlux::Roe => run_with(case, flux, Roe::default(), n),
        TubeFlux::Godunov => run_with(case, flux, ExactGodunov, n),
    }
}

fn run_with<F: NumericalFlux<1, 3, Euler<1>>>(case: &ShockTube, which: TubeFlux, flux: F, n: usize) -> ShockTubeRun {
    let mut run = ShockTubeRun {
        case: case.name,
        flux: which.name(),
        n,
        l1_density: f64::NAN,
        l1_velocity: f64::NAN,
        l1_pressure: f64::NAN,
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        steps: 0,
        failure: None,
    };
    if let Err(e) = integrate(case, which, flux, n, &mut run) {
        run.failure = Some(e.to_string());
    }
    run
}

fn integrate<F: NumericalFlux<1, 3, Euler<1>>>(
    case: &ShockTube,
    which: TubeFlux,
    flux: F,
    n: usize,
    run: &mut ShockTubeRun,
) -> Result<(), DgError> {
    let gas = IdealGas::new(case.gamma, kinspray::gas::R_AIR)
        .map_err(|e| DgError::InvalidParameter { field: "gamma", reason: e.to_string() })?;
    let law = Euler::<1>::new(gas);
    let mesh = CartesianMesh::<1>::cube(case.domain.0, case.domain.1, n, false).build()?;
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let mut dg = Dg::new(&mesh, law, flux, WeakForm, bcs, DgParams { degree: 0, ..Default::default() })?;
    let state = |s: (f64, f64, f64)| -> [f64; 3] {
        law.conservative(&Primitive { density: s.0, velocity: [s.1], pressure: s.2 })
    };
    let (ul, ur) = (state(case.left), state(case.right));
    let mut u = dg.project(|x| if x[0] < case.x0 { ul } else { ur });
    let mut du = vec![[0.0; 3]; u.len()];
    let mut t = 0.0;
    let track = |u: &[[f64; 3]], run: &mut ShockTubeRun| {
        for c in u {
            run.min_density = run.min_density.min(c[0]);
            run.min_pressure = run.min_pressure.min(law.pressure(c));
        }
    };
    track(&u, run);
    let estimate = match which {
        TubeFlux::Rusanov => WaveSpeedEstimate::Naive,
        TubeFlux::HllDavis => WaveSpeedEstimate::Davis,
        TubeFlux::Hlle | TubeFlux::Hllc | TubeFlux::Roe => WaveSpeedEstimate::Einfeldt,
        TubeFlux::LlfGuermondPopov | TubeFlux::Godunov => WaveSpeedEstimate::GuermondPopov,
    };
    let h = (case.domain.1 - case.domain.0) / n as f64;
    while t < case.t_end {
        // CFL 0.5 on the flux's own wave speeds at every interface (boundary interfaces see the cell twice).
        let mut lambda: f64 = 0.0;
        for i in 0..u.len() {
            let next = if i + 1 < u.len() { &u[i + 1] } else { &u[i] };
            lambda = lambda.max(estimate.max_speed(&law, &u[i], next, &[1.0]));
            if i == 0 {
                lambda = lambda.max(estimate.max_speed(&law, &u[0], &u[0], &[1.0]));
            }
        }
        let dt = (0.5 * h / lambda).min(case.t_end - t);
        dg.rhs(&u, t, &mut du)?;
        for (c, d) in u.iter_mut().zip(&du) {
            for k in 0..3 {
                c[k] += dt * d[k];
            }
        }
        t += dt;
        run.steps += 1;
        track(&u, run);
        if case.t_end - t <= 1e-12 * case.t_end {
            break;
        }
    }
    // Errors at the final time against the exact solution at cell centres.
    let sol = ExactRiemannSolver::new(case.gamma)
        .solve(
            RiemannState::new(case.left.0, case.left.1, case.left.2),
            RiemannState::new(case.right.0, case.right.1, case.right.2),
        )
        .map_err(|e| DgError::InvalidParameter { field: "case", reason: e.to_string() })?;
    let (mut er, mut ev, mut ep) = (0.0, 0.0, 0.0);
    for (c, x) in u.iter().zip(dg.space().node_coordinates()) {
        let w = law.primitive(c).map_err(|e| DgError::InvalidState {
            time: t,
            element: 0,
            node: 0,
            x: x.to_vec(),
            state: c.to_vec(),
            reason: e.reason.to_string(),
        })?;
        let ex = sol.sample((x[0] - case.x0) / case.t_end);
        er += h * (w.density - ex.density).abs();
        ev += h * (w.velocity[0] - ex.velocity).abs();
        ep += h * (w.pressure - ex.pressure).abs();
    }
    (run.l1_density, run.l1_velocity, run.l1_pressure) = (er, ev, ep);
    Ok(())
}

/// Flux–case pairs that are known to fail, with the reason (the study fails
/// if any other run fails, or if one of these starts to pass unnoticed).
pub const KNOWN_FAILURES: [(&str, &str, &str); 1] = [(
    "roe",
    "toro-2-123",
    "Roe's linearisation is not positively conservative: the two strong rarefactions of the 123 problem drive \
     the pressure negative in the first steps (Einfeldt, Munz, Roe & Sjögreen 1991)",
)];

/// The study's requirement on the least-squares L1 order over the finest three
/// resolutions, per variable: density 0.4 (first-order schemes smear contacts
/// over $O(h^{1/2})$, so the design order is 1/2), velocity and pressure 0.5
/// (continuous across contacts; design order 1, reduced by rarefaction
/// corners). Leblanc's velocity is reported only: in the near-vacuum right
/// state it is pre-asymptotic at 1600 cells.
pub fn shock_tube_required_order(case: &str, variable: &str) -> f64 {
    match (case, variable) {
        ("leblanc", "velocity") => 0.0,
        (_, "density") => 0.4,
        _ => 0.5,
    }
}

/// Every run and the convergence series of the study.
#[derive(Clone, Debug)]
pub struct ShockTubeStudy {
    /// All runs, by case, flux and resolution.
    pub runs: Vec<ShockTubeRun>,
    /// L1 series per case, flux and variable (failed runs have none).
    pub results: Vec<ConvergenceResult>,
    /// Failures that are not in [`KNOWN_FAILURES`], and known failures that did not fail.
    pub unexpected: Vec<String>,
}

/// Runs `cases` × `fluxes` on the resolutions `cells` (the full study uses
/// 100, 200, 400, 800, 1600), in parallel over (case, flux).
pub fn shock_tube_study(cases: &[ShockTube], fluxes: &[TubeFlux], cells: &[usize]) -> ShockTubeStudy {
    use rayon::prelude::*;
    let pairs: Vec<(ShockTube, TubeFlux)> = cases.iter().flat_map(|c| fluxes.iter().map(move |f| (*c, *f))).collect();
    let per_pair: Vec<Vec<ShockTubeRun>> =
        pairs.par_iter().map(|(c, f)| cells.iter().map(|&n| run_shock_tube(c, *f, n)).collect()).collect();
    let mut out = ShockTubeStudy { runs: Vec::new(), results: Vec::new(), unexpected: Vec::new() };
    for ((case, flux), runs) in pairs.iter().zip(per_pair) {
        let known = KNOWN_FAILURES.iter().any(|k| k.0 == flux.name() && k.1 == case.name);
        let failed = runs.iter().any(|r| r.failure.is_some());
        if failed != known {
            out.unexpected.push(format!(
                "{} on {}: {}",
                flux.name(),
                case.name,
                if failed { "failed unexpectedly" } else { "passed although listed as a known failure" }
            ));
        }
        if !failed {
            let h: Vec<f64> = runs.iter().map(|r| (case.domain.1 - case.domain.0) / r.n as f64).collect();
            let dofs: Vec<usize> = runs.iter().map(|r| r.n).collect();
            let series: [(&str, Vec<f64>); 3] = [
                ("density", runs.iter().map(|r| r.l1_density).collect()),
                ("velocity", runs.iter().map(|r| r.l1_velocity).collect()),
                ("pressure", runs.iter().map(|r| r.l1_pressure).collect()),
            ];
            for (var, e) in series {
                let expected = if var == "density" { 0.5 } else { 1.0 };
                let r = ConvergenceResult::new(
                    "shock-tubes",
                    &format!("{} / {}", case.name, flux.name()),
                    1,
                    0,
                    "cartesian",
                    &format!("L1({var})"),
                    h.clone(),
                    dofs.clone(),
                    e,
                    expected,
                    shock_tube_required_order(case.name, var),
                )
                .with_fit_from(cells.len().saturating_sub(3));
                out.results.push(r);
            }
        }
        out.runs.extend(runs);
    }
    out
}
