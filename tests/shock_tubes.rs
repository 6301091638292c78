//! Fast subset of the `shock-tubes` study (issue #3, item 6): first-order
//! schemes on every case for the positivity-preserving fluxes, at 200, 400
//! and 800 cells: no failure (density and pressure stay positive), the
//! required L1 orders, and Roe's known failure on the 123 problem reported as
//! an error naming time, cell and state.

use kinspray_verification::drivers::{TubeFlux, run_shock_tube, shock_tube_cases, shock_tube_study};

#[test]
fn positive_fluxes_converge_on_every_case() {
    let cases = shock_tube_cases();
    let fluxes = [TubeFlux::Rusanov, TubeFlux::LlfGuermondPopov, TubeFlux::Hlle, TubeFlux::Hllc];
    let study = shock_tube_study(&cases, &fluxes, &[200, 400, 800]);
    assert!(study.unexpected.is_empty(), "{:?}", study.unexpected);
    for r in &study.runs {
        assert!(r.failure.is_none() && r.min_density > 0.0 && r.min_pressure > 0.0, "{r:?}");
    }
    for s in &study.results {
        assert!(s.passes(), "{}", s.markdown());
        assert!(s.error.windows(2).all(|w| w[1] < w[0]) || s.min_order == 0.0, "{}", s.markdown());
    }
    assert_eq!(study.results.len(), cases.len() * fluxes.len() * 3);
    pin("positive_fluxes_converge_on_every_case", &study.results);
}

#[test]
fn roe_fails_the_123_problem_with_a_clear_error() {
    let case = shock_tube_cases().into_iter().find(|c| c.name == "toro-2-123").unwrap();
    let r = run_shock_tube(&case, TubeFlux::Roe, 100);
    let msg = r.failure.expect("Roe is not positively conservative");
    assert!(msg.contains("pressure is not positive") && msg.contains("element") && msg.contains("at t ="), "{msg}");
    // The exact Godunov flux passes the same problem.
    assert!(run_shock_tube(&case, TubeFlux::Godunov, 100).failure.is_none());
}

/// Compares the test's errors with the pinned ones in
/// `tests/data/reference-errors/shock_tubes.json` (`kinspray::verify::reference`).
fn pin(test: &str, all: &[kinspray::verify::ConvergenceResult]) {
    let file =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference-errors/shock_tubes.json");
    kinspray::verify::check_pinned(&file, test, all).unwrap_or_else(|e| panic!("{e}"));
}
