//! Mixed cells: the two-material shock tube (water–air) against the exact
//! stiffened-gas solution, and a disc carried diagonally through the grid.

use super::common::{ball, ball_measures, water_air, water_air_measures};
use kinspray::hydro::{InterfaceReconstruction, MixedCellClosure};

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
    for interface in [InterfaceReconstruction::Youngs, InterfaceReconstruction::Elvira] {
        for n in [32, 64, 128] {
            let h = ball::<2>(n, interface).unwrap();
            let (l1, stray) = ball_measures(&h);
            let (t0, t1) = (h.initial_totals(), h.totals());
            // The disc never touches the boundary: its mass is conserved to round-off.
            assert!(((t1.mass[0] - t0.mass[0]) / t0.mass[0]).abs() < 1e-13, "{interface:?} n {n}");
            assert!(stray == 0.0, "{interface:?} n {n}: {stray:e} of the disc more than two cells away");
            // Uniform pressure stays uniform (no spurious forces from mixed cells).
            assert!(h.pressure().iter().all(|p| (p - 1.0).abs() < 1e-9), "{interface:?} n {n}");
            errs.push(l1);
        }
    }
    // Youngs, measured 3.68e-4 / 5.38e-4 / 3.83e-4 (1.96e-4 and 9.9e-5 on 256^2
    // and 512^2, in the study): pre-asymptotic below 128^2, a bound here.
    assert!(errs[..3].iter().all(|e| *e < 6e-4) && errs[2] < errs[1], "Youngs {errs:?}");
    // ELVIRA, measured 7.65e-4 / 9.79e-5 / 5.97e-5 (the disc's radius is 4.8
    // cells on 32^2, where a 3x3 block sees its curvature and ELVIRA is worse
    // than Youngs): below a quarter of Youngs' from 64^2 on, and decreasing.
    // Its order is the study's (64^2-512^2).
    assert!(errs[4] < 0.25 * errs[1] && errs[5] < 0.25 * errs[2], "{errs:?}");
    assert!(errs[5] < 0.7 * errs[4], "{errs:?}");
}
