//! The quick tier of every verification study, from the same definitions as
//! the report (`kinspray_verification::studies`): every series must reach its
//! required order, errors of the DG studies must decrease with resolution,
//! and every error must equal the pinned one in
//! `tests/data/reference-errors/quick_tier.json` (relative 1e-8,
//! `kinspray::verify::reference`; regenerate with `KINSPRAY_BLESS=1`). The
//! full tiers run in `kinspray-verify report`.

use kinspray::verify::{ConvergenceResult, check_pinned};
use kinspray_verification::drivers::{
    MeshSpec, ScalarCase, TubeFlux, run_shock_tube, scalar_convergence, shock_tube_cases,
};
use kinspray_verification::studies::{
    AdamsOrder, Advection, BurgersMms, EulerMms, EulerVortex, FreeStream, GaussLegendre, Hydro, Impact, Nozzle,
    NsExact, NsMms, Peers, RkOrder, ShockCapturing, ShockCapturing2d, ShockTubes, ShockWorkPrecision, UnderexpandedJet,
    UnderexpandedJetDegree,
};
use kinspray_verification::study::{Study, Tier};
use std::path::PathBuf;

/// Runs `study`'s quick tier, asserts its orders (and decreasing errors when
/// `decreasing`), pins its errors, and returns its series.
fn quick(study: &dyn Study, decreasing: bool) -> Vec<ConvergenceResult> {
    let out = study.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    for r in &out.results {
        assert!(r.passes(), "order too low:\n{}", r.markdown());
        if decreasing {
            assert!(r.error.windows(2).all(|w| w[1] < w[0]), "error does not decrease:\n{}", r.markdown());
        }
    }
    pin(study.name(), &out.results);
    out.results
}

fn pin(test: &str, all: &[ConvergenceResult]) {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference-errors/quick_tier.json");
    check_pinned(&file, test, all).unwrap_or_else(|e| panic!("{e}"));
}

/// PyFR's vortex (issue #12's peer case): N = 3 on 16²–64² over t = 1,
/// order ≥ 3.3 (pre-asymptotic there: pairwise 3.42), errors pinned.
#[test]
fn peers() {
    assert_eq!(quick(&Peers, true).len(), 1);
    use kinspray_verification::drivers::pyfr_vortex_run;
    for (cells, t_end, threads) in [(0, 1.0, 1), (4, f64::NAN, 1), (4, -1.0, 1), (4, 1.0, 0)] {
        assert!(
            pyfr_vortex_run(kinspray::dg::NodeSet::GaussLobatto, 3, cells, t_end, threads).is_err(),
            "{cells} {t_end} {threads}"
        );
    }
}

/// The DGSEM on Gauss–Legendre nodes (issue #12): advection N = 3
/// (Cartesian) and N = 2 (perturbed), the vortex N = 2 on the Cartesian
/// levels of the `euler-vortex` quick tier, orders and pinned errors; the
/// vortex errors at least 2x below the Gauss–Lobatto ones on the same
/// meshes (measured 2.33-2.55x: the quadrature exact to degree 2N + 1).
#[test]
fn gauss_legendre() {
    let gl = quick(&GaussLegendre, true);
    let lgl = EulerVortex.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}")).results;
    let density = |r: &[ConvergenceResult]| r.iter().find(|r| r.norm == "L2(density)").unwrap().error.clone();
    for (a, b) in density(&gl).iter().zip(density(&lgl)) {
        assert!(*a < 0.5 * b, "Gauss-Legendre {a:e}, Gauss-Lobatto {b:e}");
    }
}

/// Exact viscous flows (issue #13): Couette N = 1, Poiseuille N = 2 marched
/// to their discrete steady states, Becker's shock N = 3, BR1; Couette and
/// Poiseuille N = 1 with LDG (its boundary penalty: Couette at order 2,
/// Poiseuille's steady iteration converging); errors pinned.
#[test]
fn ns_exact() {
    assert_eq!(quick(&NsExact, true).len(), 5 * 4);
}

/// The choked nozzle (issue #13): inviscid mass flux within 1 % of the 1-D
/// choked value on both meshes and closer to the corrected (planar throat)
/// value on the finer one, converged, the mass imbalance below 1e-6 of the
/// flux; local steps cheaper than global ones; the outlet reflections as the
/// page explains them (the fully imposed back pressure reflects with
/// R = −1 ± 0.05; the characteristic far field does not, |R| < 1e-5).
#[test]
fn nozzle() {
    let out = Nozzle.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    let rows = |kind: &'static str| out.json_rows.iter().filter(move |r| r["kind"] == kind);
    let flux: Vec<_> = rows("mass-flux").collect();
    assert_eq!(flux.len(), 2);
    // Within 0.3 % of the 1-D value on 14 x 4 elements (measured 0.26 %)
    // and 0.15 % on 28 x 8 (0.13 %): the planar correction is 0.107 %.
    for (r, bound) in flux.iter().zip([3e-3, 1.5e-3]) {
        assert!(r["converged"].as_bool().unwrap(), "{r}");
        assert!(r["relative_error"].as_f64().unwrap().abs() < bound, "{r}");
    }
    let corrected = |r: &serde_json::Value| r["corrected_error"].as_f64().unwrap().abs();
    assert!(corrected(flux[1]) < 0.5 * corrected(flux[0]), "{} then {}", flux[0], flux[1]);
    for r in rows("mass-balance") {
        assert!(r["imbalance"].as_f64().unwrap().abs() < 1e-6, "{r}");
    }
    let cost: Vec<_> = rows("steady-cost").collect();
    assert!(cost.iter().all(|r| r["converged"].as_bool().unwrap()), "{cost:?}");
    assert!(cost[0]["lts"].as_bool().unwrap() && cost[0]["iterations"].as_u64() < cost[1]["iterations"].as_u64());
    for r in rows("reflection") {
        let a = r["reflected_amplitude"].as_f64().unwrap();
        match r["outlet"].as_str().unwrap() {
            "pressure-outlet" => assert!((a + 1.0).abs() < 0.05, "{r}"),
            "far-field" => assert!(a.abs() < 1e-5, "{r}"),
            _ => assert!(a.abs() < 1e-2, "{r}"),
        }
    }
}

/// Linear advection, 1-D/2-D/3-D Cartesian (N = 1–5, 1–5, 1–3), perturbed
/// and Gmsh hierarchies (N = 1–4). Requirement (issue #2): least-squares L2
/// order ≥ N + 1 − 0.2 on three resolutions, L1 likewise, L∞ ≥ N + 1 − 0.5
/// (the study's `expectation` for generic meshes).
#[test]
fn advection() {
    assert_eq!(quick(&Advection, true).len(), 3 * (5 + 5 + 3 + 4 + 4));
}

/// Burgers with AD sources, weak and entropy-conservative split form, 1-D and 2-D, N = 1–4.
#[test]
fn burgers_mms() {
    assert_eq!(quick(&BurgersMms, true).len(), 3 * 2 * 2 * 4);
}

/// Every Runge–Kutta method on a scalar and a system problem.
#[test]
fn rk_order() {
    assert!(!quick(&RkOrder, false).is_empty());
}

/// Adams–Bashforth–Moulton, orders 1–5, four modes, three problems.
#[test]
fn adams_order() {
    assert_eq!(quick(&AdamsOrder, false).len(), 5 * 4 * 3);
}

/// Euler manufactured solutions: 1-D N = 2, 2-D N = 1, 2 weak and split,
/// 3-D N = 2 split, the supersonic SI case at N = 3. Requirement: L2 ≥ N + 1
/// − 0.2 for every conserved variable, L∞(ρ) ≥ N + 1 − 0.5 on Cartesian meshes.
#[test]
fn euler_mms() {
    assert!(!quick(&EulerMms, false).is_empty());
}

/// Navier–Stokes manufactured solutions in SI (Re ≈ 55): 2-D periodic BR1
/// and LDG, isothermal walls (BR1, Sutherland), 1-D (BR1, Sutherland), all
/// at N = 2. Requirement: L2 ≥ N + 1 − 0.2 for every conserved variable,
/// L∞(ρ) ≥ N + 1 − 0.5; errors decrease.
#[test]
fn ns_mms() {
    assert_eq!(quick(&NsMms, true).len(), 5 + 5 + 5 + 4);
}

/// The isentropic vortex at N = 2 on 16, 32, 64 elements per direction.
#[test]
fn euler_vortex() {
    assert!(!quick(&EulerVortex, false).is_empty());
}

/// First-order fluxes on the shock tubes; an unexpected failure (or pass) of
/// a flux on a case is an error of the study.
#[test]
fn shock_tubes() {
    assert!(!quick(&ShockTubes, false).is_empty());
}

/// Shock capturing at N = 3 (issue #14) on Sod, the 123 problem and
/// Leblanc at 240, 480, 960 DOF: the blended scheme with the Zhang–Shu
/// limiter finishes every run with positive density and pressure, L1
/// errors falling (density order ≥ 0.5), errors pinned; the blending alone
/// fails the two near-vacuum cases with an error naming time, element and
/// state (the study asserts the positivity claim, this test the failures);
/// the same for the artificial viscosity alone (`av`, and Hartmann's
/// `av-hr`) and with the limiter (`av-zs`, which finishes all three at N =
/// 3); Becker's shock gets no Persson–Peraire viscosity on 8 elements and
/// more than the physical one on 4, and a Hartmann viscosity below a tenth
/// of the physical one on both;
/// the extremes (Mach 50 shock, density ratio 1e8, pressure ratio 1e10) at
/// N = 3, 240 DOF: both limited schemes finish with positive states; the
/// Sedov blast on 16² elements (p0 = 1e-5 and 1e-14), front within 3.5 % of R = 0.75.
#[test]
fn shock_capturing() {
    let out = ShockCapturing.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    for r in &out.results {
        assert!(r.passes(), "order too low:\n{}", r.markdown());
        assert!(r.error.windows(2).all(|w| w[1] < w[0]), "error does not decrease:\n{}", r.markdown());
    }
    pin("shock_capturing", &out.results);
    let runs: Vec<_> = out.json_rows.iter().filter(|r| r.get("kind").is_none()).collect();
    assert_eq!(runs.len(), 3 * 5 * 3, "three cases, five schemes, three resolutions");
    for row in &runs {
        let (case, scheme) = (row["case"].as_str().unwrap(), row["scheme"].as_str().unwrap());
        let failure = row["failure"].as_str();
        match (scheme, case) {
            ("blend-zs" | "av-zs", _) | ("blend" | "av" | "av-hr", "sod") => {
                assert!(failure.is_none(), "{row}");
                assert!(row["min_density"].as_f64().unwrap() > 0.0 && row["min_pressure"].as_f64().unwrap() > 0.0);
            }
            ("blend" | "av" | "av-hr", _) => {
                let msg = failure.unwrap_or_else(|| panic!("{scheme} alone is not positive: {row}"));
                assert!(msg.contains("is not positive") && msg.contains("element") && msg.contains("at t ="), "{msg}");
            }
            _ => panic!("unexpected row {row}"),
        }
    }
    // The extremes (Mach 50, density ratio 1e8, pressure ratio 1e10) at N = 3: the positivity-preserving
    // variant finishes each, every failure of the others names time, element and state.
    let extremes: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "extreme").collect();
    assert_eq!(extremes.len(), 3 * 8);
    let becker: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "smooth" && r["case"] == "becker").collect();
    assert_eq!(becker.len(), 4);
    let mut residual = [0.0; 2];
    for row in becker {
        let ratio = row["av_ratio"].as_f64().unwrap();
        match (row["scheme"].as_str().unwrap(), row["elements"].as_u64().unwrap()) {
            ("av", 8) => assert_eq!(ratio, 0.0, "resolved (h = 1.8 l): no artificial viscosity: {row}"),
            ("av", _) => assert!(ratio > 1.0, "under-resolved (h = 3.6 l): it switches on: {row}"),
            ("av-hr", 8) => residual[1] = ratio,
            ("av-hr", _) => residual[0] = ratio,
            _ => panic!("unexpected row {row}"),
        }
    }
    // Hartmann's viscosity is on everywhere but small against the physical one (measured 2.9e-2 on 4
    // elements, 1.3e-3 on 8) and falls fast with h.
    assert!(residual[0] < 0.1 && residual[1] > 0.0 && residual[1] < residual[0] / 10.0, "{residual:?}");
    for row in extremes {
        match (row["scheme"].as_str().unwrap(), row["failure"].as_str()) {
            ("blend-zs" | "weak-zs", Some(f)) => panic!("{row}: {f}"),
            (_, Some(f)) => assert!(f.contains("at t =") && f.contains("element") && f.contains("state"), "{f}"),
            _ => assert!(row["min_density"].as_f64().unwrap() > 0.0 && row["min_pressure"].as_f64().unwrap() > 0.0),
        }
    }
    // Sedov on 16² elements at N = 3 with p0 = 1e-5 and 1e-14: the study requires positivity, symmetry and a
    // front radius within 3.5 % (measured 2.8 %); here the rows must be there and say so.
    let sedov: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "sedov").collect();
    assert_eq!(sedov.len(), 2);
    for row in sedov {
        assert!(row["failure"].is_null() && row["relative_error"].as_f64().unwrap().abs() <= 0.035, "{row}");
    }
    // Sod: no overshoot above 0.1 % of the density range (measured 3e-4), 1 % for `av-hr` (measured
    // 2.4e-3 to 4.7e-3: the residual viscosity is smaller and smears less).
    for row in runs.iter().filter(|r| r["case"] == "sod") {
        let bound = if row["scheme"] == "av-hr" { 1e-2 } else { 1e-3 };
        assert!(row["overshoot"].as_f64().unwrap() < bound, "{row}");
    }
}

/// The double Mach reflection (issue #14) at N = 3 on 60 × 15 elements (h =
/// 1/60) to t = 0.2 with the positivity-preserving blending: it finishes
/// with positive states, and the incident shock on y = 0.9, exact away from
/// the reflection, lies within 1.5 node spacings of x_s = 1/6 + (y + 20t)/√3
/// (measured +0.92 h) with the post-shock density 0.1 behind it within 6 %
/// of 8 (measured 7.64: six node spacings behind a shock smeared over about
/// four by the subcell FV); and the forward-facing step (below).
#[test]
fn shock_capturing_2d() {
    let out = ShockCapturing2d.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    let dmr: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "double-mach").collect();
    assert_eq!(dmr.len(), 1);
    for row in dmr {
        assert!(row["finished"].as_bool().unwrap() && row["failure"].is_null(), "{row}");
        assert!(row["min_density"].as_f64().unwrap() > 0.0 && row["min_pressure"].as_f64().unwrap() > 0.0, "{row}");
        assert!(row["position_error"].as_f64().unwrap().abs() < 1.5, "{row}");
        assert!((row["post_shock_density"].as_f64().unwrap() / 8.0 - 1.0).abs() < 0.06, "{row}");
    }
    // The forward-facing step at N = 3 on h = 1/40 to t = 4: positive throughout, the bow shock on y = 0.1
    // within 0.02 of where the full tier's finest runs put it (0.3190 and 0.3184 at h = 1/160 for N = 1
    // and 3; measured here 0.3064).
    let step: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "forward-step").collect();
    assert_eq!(step.len(), 1);
    for row in step {
        assert!(row["finished"].as_bool().unwrap() && row["failure"].is_null(), "{row}");
        assert!(row["min_density"].as_f64().unwrap() > 0.0 && row["min_pressure"].as_f64().unwrap() > 0.0, "{row}");
        assert!((row["bow_shock"].as_f64().unwrap() - 0.3187).abs() < 0.02, "{row}");
    }
}

/// The underexpanded planar jet (issue #14) at p0/pb = 20, N = 1, on the
/// quick tier's coarser graded mesh: it runs to t = 80 D/c0 with positive
/// states, finds a first centreline shock in every sample, and puts it where
/// the planar scaling does, x_M/D = (0.25–1.5) p0/pb (the momentum argument
/// gives 0.5–1.1; the round-jet fit would give 3.0 D, 0.15 p0/pb).
#[test]
fn underexpanded_jet() {
    let out = UnderexpandedJet.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    let jets: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "underexpanded-jet").collect();
    assert_eq!(jets.len(), 1);
    jets.into_iter().for_each(assert_developed_jet);
}

/// A jet row that finished with positive states and its first shock where
/// the planar scaling puts it, x_M/D = (0.25–1.5) p0/pb.
fn assert_developed_jet(row: &serde_json::Value) {
    assert!(row["finished"].as_bool().unwrap() && row["failure"].is_null(), "{row}");
    assert!(row["min_density"].as_f64().unwrap() > 0.0 && row["min_pressure"].as_f64().unwrap() > 0.0, "{row}");
    let scaled = row["mach_disk_distance"].as_f64().unwrap() / row["case"]["pressure_ratio"].as_f64().unwrap();
    assert!((0.25..=1.5).contains(&scaled), "{row}");
}

/// The jet's degree study (issue #14), quick tier: N = 2 at p0/pb = 20 on
/// elements of D/2 at the slit (the half slit is one element), to the
/// quick tier's end time with positive states and a first shock where the
/// planar scaling puts it, as in `underexpanded_jet`.
#[test]
fn underexpanded_jet_degree() {
    let out = UnderexpandedJetDegree.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    let jets: Vec<_> = out.json_rows.iter().filter(|r| r["kind"] == "underexpanded-jet").collect();
    assert_eq!(jets.len(), 1);
    let row = jets[0];
    assert_eq!(row["case"]["first_cell"], 0.5);
    assert_developed_jet(row);
}

/// The shock-capturing work-precision study (issue #14), quick tier: Sod with
/// `blend-zs` at N = 1 and 3 on 200 and 400 DOF and the Sedov blast at N = 3
/// on 16²: every run finishes with a wall time, the Sod error falls with the
/// DOF at each degree, the Sedov front is within 3.5 % (as in the
/// `shock-capturing` study) and the 1 % verdict row names its mesh.
#[test]
fn shock_work_precision() {
    let out = ShockWorkPrecision.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
    let rows = |kind: &'static str| out.json_rows.iter().filter(move |r| r["kind"] == kind);
    let sod: Vec<_> = rows("sod-work").collect();
    assert_eq!(sod.len(), 4);
    for row in &sod {
        assert!(row["failure"].is_null() && row["wall_time"].as_f64().unwrap() > 0.0, "{row}");
    }
    for pair in sod.chunks(2) {
        assert_eq!(pair[0]["degree"], pair[1]["degree"]);
        assert!(pair[1]["l1_density"].as_f64().unwrap() < pair[0]["l1_density"].as_f64().unwrap(), "{pair:?}");
    }
    let sedov: Vec<_> = rows("sedov-work").collect();
    assert_eq!(sedov.len(), 1);
    assert!(sedov[0]["relative_error"].as_f64().unwrap().abs() < 0.035, "{}", sedov[0]);
    assert!(sedov[0]["wall_time"].as_f64().unwrap() > 0.0);
    let target: Vec<_> = rows("sedov-target").collect();
    assert_eq!(target.len(), 1);
    assert_eq!(target[0]["elements"], 16);
    assert_eq!(out.plots.len(), 2);
}

/// The hydrocode (issue #15): Sod, Noh, water–air and disc-advection orders,
/// decreasing errors, pinned L1 errors (the other measures are asserted in
/// `tests/hydro/`).
#[test]
fn hydro() {
    quick(&Hydro, true);
}

/// The `impact` study's quick tier (issue #16): the elastic–plastic piston's
/// front speeds converge at first order; errors pinned (the 2 % targets are
/// asserted in `tests/hydro/strength.rs`).
#[test]
fn impact() {
    quick(&Impact, true);
}

/// A constant state keeps a round-off residual (the study fails above 1e-12).
#[test]
fn free_stream() {
    FreeStream.run(Tier::Quick).unwrap_or_else(|e| panic!("{e}"));
}

/// Degree 0 (first-order finite volume) is first order in 1-D and 2-D.
#[test]
fn advection_degree_0_is_first_order() {
    let c = MeshSpec::Cartesian(vec![64, 128, 256]);
    let mut all = scalar_convergence::<1>(ScalarCase::Advection, 0, &c).unwrap();
    let c = MeshSpec::Cartesian(vec![32, 64, 128]);
    all.extend(scalar_convergence::<2>(ScalarCase::Advection, 0, &c).unwrap());
    for r in &all {
        assert!(r.passes(), "order too low:\n{}", r.markdown());
        assert!(r.error.windows(2).all(|w| w[1] < w[0]), "error does not decrease:\n{}", r.markdown());
    }
    pin("advection_degree_0_is_first_order", &all);
}

/// Roe's known failure on the 123 problem is an error naming time, cell and
/// state, not a NaN; Godunov passes the same case.
#[test]
fn roe_fails_the_123_problem_with_a_clear_error() {
    let case = shock_tube_cases().into_iter().find(|c| c.name == "toro-2-123").unwrap();
    let r = run_shock_tube(&case, TubeFlux::Roe, 100);
    let msg = r.failure.expect("Roe is not positively conservative");
    assert!(msg.contains("pressure is not positive") && msg.contains("element") && msg.contains("at t ="), "{msg}");
    // The exact Godunov flux passes the same problem.
    assert!(run_shock_tube(&case, TubeFlux::Godunov, 100).failure.is_none());
}
