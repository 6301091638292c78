//! Observed-order tests of the DGSEM for scalar laws (fast subsets of the
//! `advection` and `burgers-mms` studies of `kinspray-verify`).
//!
//! Requirement (issue #2): least-squares L2 order ≥ N + 1 − 0.2 on three
//! resolutions; L1 likewise; L∞ ≥ N + 1 − 0.5. The coarsest resolution per
//! degree is the first in the asymptotic range (degree 1 needs finer meshes).

use kinspray::verify::{ConvergenceResult, check_pinned};
use kinspray_verification::drivers::{MeshSpec, ScalarCase, scalar_convergence};
use std::path::PathBuf;

fn assert_orders(all: &mut Vec<ConvergenceResult>, results: Vec<ConvergenceResult>) {
    for r in &results {
        assert!(r.passes(), "order too low:\n{}", r.markdown());
        assert!(r.error.windows(2).all(|w| w[1] < w[0]), "error does not decrease:\n{}", r.markdown());
    }
    all.extend(results);
}

/// Compares the test's errors with the pinned ones in
/// `tests/data/reference-errors/dg_convergence.json` (`kinspray::verify::reference`).
fn pin(test: &str, all: &[ConvergenceResult]) {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference-errors/dg_convergence.json");
    check_pinned(&file, test, all).unwrap_or_else(|e| panic!("{e}"));
}

/// Three levels of cells per direction whose coarsest is asymptotic for degree `p`.
fn cells(p: usize, finest_for_p1: usize) -> Vec<usize> {
    let n = match p {
        1 => finest_for_p1,
        2 => finest_for_p1 / 2,
        _ => finest_for_p1 / 4,
    };
    vec![n / 4, n / 2, n]
}

fn gmsh(levels: usize) -> MeshSpec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/square_h0.5.msh");
    MeshSpec::Gmsh { path, levels }
}

#[test]
fn advection_1d_cartesian_p1_to_p5() {
    let mut all = Vec::new();
    for p in 1..=5 {
        let c = MeshSpec::Cartesian(cells(p, 128));
        assert_orders(&mut all, scalar_convergence::<1>(ScalarCase::Advection, p, &c).unwrap());
    }
    pin("advection_1d_cartesian_p1_to_p5", &all);
}

#[test]
fn advection_2d_cartesian_p1_to_p5() {
    let mut all = Vec::new();
    for p in 1..=5 {
        let c = MeshSpec::Cartesian(cells(p, 128));
        assert_orders(&mut all, scalar_convergence::<2>(ScalarCase::Advection, p, &c).unwrap());
    }
    pin("advection_2d_cartesian_p1_to_p5", &all);
}

#[test]
fn advection_3d_cartesian_p1_to_p3() {
    let mut all = Vec::new();
    for p in 1..=3 {
        let c = MeshSpec::Cartesian(cells(p, 64));
        assert_orders(&mut all, scalar_convergence::<3>(ScalarCase::Advection, p, &c).unwrap());
    }
    pin("advection_3d_cartesian_p1_to_p3", &all);
}

#[test]
fn advection_2d_perturbed_unstructured_p1_to_p4() {
    let mut all = Vec::new();
    for p in 1..=4 {
        // A perturbed 4x4 mesh refined uniformly; degree 1 needs two more
        // levels before the hierarchy is asymptotically affine (fit the finest three).
        let levels = if p == 1 { 5 } else { 4 };
        let mesh = MeshSpec::Perturbed { cells: 4, levels, amplitude: 0.2, seed: 2026 };
        let results = scalar_convergence::<2>(ScalarCase::Advection, p, &mesh).unwrap();
        assert_orders(&mut all, results.into_iter().map(|r| r.with_fit_from(levels - 3)).collect::<Vec<_>>());
    }
    pin("advection_2d_perturbed_unstructured_p1_to_p4", &all);
}

/// Read from the committed Gmsh file and refined uniformly; the study fits
/// the finest three levels and holds each norm to its theoretical order (see
/// `expectation` in the study: L1 at N+1, L2 at N+1/2 on generic meshes).
#[test]
fn advection_2d_gmsh_p1_to_p4() {
    let mut all = Vec::new();
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 };
        assert_orders(&mut all, scalar_convergence::<2>(ScalarCase::Advection, p, &gmsh(levels)).unwrap());
    }
    pin("advection_2d_gmsh_p1_to_p4", &all);
}

#[test]
fn burgers_mms_1d_and_2d_p1_to_p4() {
    let mut all = Vec::new();
    for case in [ScalarCase::BurgersWeak, ScalarCase::BurgersSplit] {
        for p in 1..=4 {
            assert_orders(&mut all, scalar_convergence::<1>(case, p, &MeshSpec::Cartesian(cells(p, 128))).unwrap());
            assert_orders(&mut all, scalar_convergence::<2>(case, p, &MeshSpec::Cartesian(cells(p, 128))).unwrap());
        }
    }
    pin("burgers_mms_1d_and_2d_p1_to_p4", &all);
}

/// Degree 0 is the first-order upwind finite-volume scheme: order 1 (−0.2) in
/// L1 and L2, 1 − 0.5 in L∞, in 1-D and 2-D.
#[test]
fn advection_degree_0_is_first_order() {
    let mut all = Vec::new();
    let c = MeshSpec::Cartesian(vec![64, 128, 256]);
    assert_orders(&mut all, scalar_convergence::<1>(ScalarCase::Advection, 0, &c).unwrap());
    let c = MeshSpec::Cartesian(vec![32, 64, 128]);
    assert_orders(&mut all, scalar_convergence::<2>(ScalarCase::Advection, 0, &c).unwrap());
    pin("advection_degree_0_is_first_order", &all);
}
