//! The scheme on single-material problems with exact solutions: Sod, Noh
//! (cylindrical, planar grid), and conservation.

use super::common::{gas, noh, noh_measures, sod, sod_l1};
use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams};
use kinspray::verify::least_squares_order;

#[test]
fn sod_density_converges_at_first_order_and_conserves_mass_and_energy() {
    let ns = [50, 100, 200, 400];
    let mut errs = Vec::new();
    for n in ns {
        let h = sod::<1>(n, HydroParams::default()).unwrap();
        let (t0, t) = (h.initial_totals(), h.totals());
        assert!(((t.mass[0] - t0.mass[0]) / t0.mass[0]).abs() < 1e-13, "n {n}: mass");
        assert!(((t.energy() - t0.energy()) / t0.energy()).abs() < 1e-13, "n {n}: energy");
        errs.push(sod_l1(&h));
    }
    let h: Vec<f64> = ns.iter().map(|n| 1.0 / *n as f64).collect();
    let order = least_squares_order(&h, &errs);
    // Shocks and contacts limit L1 to first order (0.5 at a contact alone); measured 0.92 with c_q = 1.5.
    assert!(order > 0.8, "Sod L1 order {order} ({errs:?})");
    // Reference: 4.994e-3 at 100 cells (this scheme, default parameters); a 2 % band.
    assert!((errs[1] / 4.9943e-3 - 1.0).abs() < 0.02, "{}", errs[1]);
}

#[test]
fn sod_along_a_two_and_three_dimensional_grid_equals_the_one_dimensional_run() {
    let one = sod_l1(&sod::<1>(100, HydroParams::default()).unwrap());
    let two = sod_l1(&sod::<2>(100, HydroParams::default()).unwrap());
    let three = sod_l1(&sod::<3>(100, HydroParams::default()).unwrap());
    assert!((two / one - 1.0).abs() < 1e-10 && (three / one - 1.0).abs() < 1e-10, "{one} {two} {three}");
}

#[test]
fn first_order_remap_is_more_diffusive_than_second_order() {
    let second = sod_l1(&sod::<1>(200, HydroParams::default()).unwrap());
    let first = sod_l1(&sod::<1>(200, HydroParams { second_order: false, ..Default::default() }).unwrap());
    assert!(first > 1.3 * second, "first {first} second {second}");
}

#[test]
fn noh_cylindrical_approaches_the_plateau_and_its_error_converges() {
    let (p50, e50, _) = noh_measures(&noh(50, Geometry::Planar).unwrap());
    let (p100, e100, _) = noh_measures(&noh(100, Geometry::Planar).unwrap());
    // Measured: plateau 13.6 / 14.5, L1 3.3 / 1.7 (first order); the wall-heating
    // deficit shrinks with the mesh (the study runs to 400^2).
    assert!(p100 > p50 && p100 > 14.0 && p100 < 16.5, "plateau {p50} {p100}");
    assert!(e100 < 0.6 * e50, "L1 {e50} {e100}");
}

#[test]
fn an_off_centre_blast_in_a_closed_box_conserves_mass_momentum_and_energy() {
    // Before any wave reaches a wall the walls do no work and exert no net force.
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [40; 2], Geometry::Planar).unwrap();
    let mut h =
        Hydro::new(grid, vec![gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default()).unwrap();
    h.fill(|x, cell| {
        let r = ((x[0] - 0.4).powi(2) + (x[1] - 0.55).powi(2)).sqrt();
        cell[0] = CellFill::full(1.0, if r < 0.1 { 25.0 } else { 2.5 });
    })
    .unwrap();
    h.set_velocity(|x| {
        let r = ((x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2)).sqrt();
        [if r < 0.2 { 0.3 } else { 0.0 }, 0.0]
    })
    .unwrap();
    let t0 = h.initial_totals();
    h.run_to(0.05).unwrap();
    let t = h.totals();
    assert!(((t.mass[0] - t0.mass[0]) / t0.mass[0]).abs() < 1e-13);
    assert!(((t.energy() - t0.energy()) / t0.energy()).abs() < 1e-13, "{} {}", t.energy(), t0.energy());
    let p0 = t0.momentum[0];
    assert!(
        ((t.momentum[0] - p0) / p0).abs() < 1e-12 && t.momentum[1].abs() < 1e-12 * p0,
        "{:?} {:?}",
        t.momentum,
        t0.momentum
    );
}

#[test]
fn sod_oblique_to_the_grid_converges() {
    use super::common::{sod_oblique, sod_oblique_l1};
    let e: Vec<f64> = [50, 100].iter().map(|&n| sod_oblique_l1(&sod_oblique(n).unwrap())).collect();
    // Measured: see docs/verification/hydro.md; first order expected.
    assert!(e[1] < 0.65 * e[0], "{e:?}");
}
