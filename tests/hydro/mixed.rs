//! Mixed cells: the two-material shock tube (water–air) against the exact
//! stiffened-gas solution, and a disc carried diagonally through the grid.

use super::common::{ball, ball_measures, water_air, water_air_measures};
use kinspray::hydro::MixedCellClosure;

#[test]
fn water_air_interface_and_pressure_with_both_closures() {
    let t = 200e-6;
    let mut l1 = Vec::new();
    for n in [200, 400] {
        for closure in [MixedCellClosure::VolumeWeighted, MixedCellClosure::pressure_equilibrium()] {
            let h = water_air(n, closure, t).unwrap();
            let (di, dev, e) = water_air_measures(&h, t);
            assert!(di.abs() < 1.0, "{closure:?} n {n}: interface off by {di} cells");
            let (t0, t1) = (h.initial_totals(), h.totals());
            for k in 0..2 {
                let err = (t1.mass[k] + h.stats().mass_outflow[k] - t0.mass[k]) / t0.mass[k];
                assert!(err.abs() < 1e-13, "material {k}: mass error {err:e}");
            }
            if n == 400 {
                // Measured 0.47 % (volume-weighted) and 0.20 % (pressure equilibrium).
                let bound = if matches!(closure, MixedCellClosure::VolumeWeighted) { 0.01 } else { 0.005 };
                assert!(dev < bound, "{closure:?}: pressure deviation {dev} at the interface");
            }
            l1.push(e);
        }
    }
    assert!(l1[2] < 0.6 * l1[0] && l1[3] < 0.6 * l1[1], "{l1:?}");
}

#[test]
fn a_disc_carried_diagonally_keeps_its_mass_shape_and_pressure() {
    let mut errs = Vec::new();
    for n in [32, 64, 128] {
        let h = ball::<2>(n, 16).unwrap();
        let (l1, stray) = ball_measures(&h, 16);
        let (t0, t1) = (h.initial_totals(), h.totals());
        // The disc never touches the boundary: its mass is conserved to round-off.
        assert!(((t1.mass[0] - t0.mass[0]) / t0.mass[0]).abs() < 1e-13, "n {n}");
        assert!(stray == 0.0, "n {n}: {stray:e} of the disc more than two cells away");
        // Uniform pressure stays uniform (no spurious forces from mixed cells).
        assert!(h.pressure().iter().all(|p| (p - 1.0).abs() < 1e-9), "n {n}");
        errs.push(l1);
    }
    // Measured 3.8e-4 / 5.4e-4 / 3.8e-4 (and 2.0e-4 on 256^2, in the study):
    // Youngs' normals with split sweeps are pre-asymptotic here; a bound, not an order.
    assert!(errs.iter().all(|e| *e < 6e-4) && errs[2] < errs[1], "{errs:?}");
}
