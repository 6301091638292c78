//! Fast subsets of the Euler DG studies (issue #3, item 6): `euler-mms`
//! (1-D, 2-D weak and split form, 3-D split form, the supersonic SI case),
//! `euler-vortex` (N = 2, asymptotic levels) and `free-stream`. The full
//! studies run in `kinspray-verify report`.
//!
//! Requirement: least-squares order over the finest three levels
//! L2 ≥ N + 1 − 0.2 for every conserved variable, L∞(ρ) ≥ N + 1 − 0.5 on
//! Cartesian meshes (≥ N − 0.2 on perturbed ones).

use kinspray::mesh::{CartesianMesh, UnstructuredMesh, read_gmsh};
use kinspray::verify::{ConvergenceResult, check_pinned};
use kinspray_verification::drivers::{EulerCase, EulerForm, MeshSpec, euler_convergence, euler_free_stream_residual};
use std::path::PathBuf;

fn assert_orders(all: &mut Vec<ConvergenceResult>, results: Vec<ConvergenceResult>) {
    for r in &results {
        assert!(r.passes(), "order too low:\n{}", r.markdown());
    }
    all.extend(results);
}

/// Compares the test's errors with the pinned ones in
/// `tests/data/reference-errors/euler_convergence.json` (`kinspray::verify::reference`).
fn pin(test: &str, all: &[ConvergenceResult]) {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference-errors/euler_convergence.json");
    check_pinned(&file, test, all).unwrap_or_else(|e| panic!("{e}"));
}

fn doubling(c: usize, n: usize) -> Vec<usize> {
    (0..n).map(|k| c << k).collect()
}

#[test]
fn periodic_mms_1d_and_3d() {
    let mut all = Vec::new();
    let m = MeshSpec::Cartesian(doubling(32, 4));
    assert_orders(&mut all, euler_convergence::<1, 3>(EulerCase::PeriodicMms, EulerForm::Weak, 2, &m).unwrap());
    let m = MeshSpec::Cartesian(doubling(4, 3));
    assert_orders(&mut all, euler_convergence::<3, 5>(EulerCase::PeriodicMms, EulerForm::SplitRanocha, 2, &m).unwrap());
    pin("periodic_mms_1d_and_3d", &all);
}

#[test]
fn periodic_mms_2d_weak_and_split() {
    let mut all = Vec::new();
    for (p, c) in [(1, 8), (2, 4)] {
        for form in [EulerForm::Weak, EulerForm::SplitRanocha] {
            let m = MeshSpec::Cartesian(doubling(c, 4));
            assert_orders(&mut all, euler_convergence::<2, 4>(EulerCase::PeriodicMms, form, p, &m).unwrap());
        }
    }
    pin("periodic_mms_2d_weak_and_split", &all);
}

#[test]
fn supersonic_si_mms() {
    let mut all = Vec::new();
    let m = MeshSpec::Perturbed { cells: 4, levels: 4, amplitude: 0.0, seed: 0 };
    assert_orders(&mut all, euler_convergence::<2, 4>(EulerCase::SupersonicMms, EulerForm::Weak, 3, &m).unwrap());
    pin("supersonic_si_mms", &all);
}

#[test]
fn isentropic_vortex_p2() {
    let mut all = Vec::new();
    // [-5, 5]^2 with exact Dirichlet data, 16, 32, 64 elements per direction.
    let m = MeshSpec::Perturbed { cells: 16, levels: 3, amplitude: 0.0, seed: 0 };
    assert_orders(&mut all, euler_convergence::<2, 4>(EulerCase::Vortex, EulerForm::Weak, 2, &m).unwrap());
    pin("isentropic_vortex_p2", &all);
}

#[test]
fn free_stream_is_preserved_to_round_off() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let g2: UnstructuredMesh<2> = read_gmsh(data.join("square_h0.25.msh")).unwrap();
    let g3: UnstructuredMesh<3> = read_gmsh(data.join("box_hex.msh")).unwrap();
    let mut p2 = CartesianMesh::<2>::cube(-1.0, 1.0, 6, false).build().unwrap();
    p2.perturb(0.2, 11).unwrap();
    let mut p3 = CartesianMesh::<3>::cube(-1.0, 1.0, 3, false).build().unwrap();
    p3.perturb(0.2, 11).unwrap();
    for p in [1, 3] {
        for r in [
            euler_free_stream_residual::<2, 4>(&g2, p).unwrap(),
            euler_free_stream_residual::<2, 4>(&p2, p).unwrap(),
            euler_free_stream_residual::<3, 5>(&g3, p).unwrap(),
            euler_free_stream_residual::<3, 5>(&p3, p).unwrap(),
        ] {
            assert!(r < 1e-12, "N = {p}: residual {r:e}");
        }
    }
}
