//! Bad input: every constructor and entry names the parameter or the cell.

use super::common::gas;
use kinspray::hydro::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroError, HydroGrid, HydroParams, MixedCellClosure,
};

fn grid() -> HydroGrid<2> {
    HydroGrid::<2>::new([0.0; 2], [1.0; 2], [4; 2], Geometry::Planar).unwrap()
}

fn run() -> Hydro<2> {
    Hydro::new(grid(), vec![gas(1.4), gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())
        .unwrap()
}

fn names(e: HydroError, what: &str) {
    assert!(e.to_string().contains(what), "`{e}` does not name `{what}`");
}

#[test]
fn parameters_out_of_range_are_refused_by_name() {
    let b = BoxBoundaries::all(BoxBoundary::Reflecting);
    for (params, name) in [
        (HydroParams { cfl: 0.0, ..Default::default() }, "cfl"),
        (HydroParams { cfl: f64::NAN, ..Default::default() }, "cfl"),
        (HydroParams { advection_cfl: 1.5, ..Default::default() }, "advection_cfl"),
        (HydroParams { volume_change: 1.0, ..Default::default() }, "volume_change"),
        (HydroParams { growth: 0.5, ..Default::default() }, "growth"),
        (HydroParams { initial_dt: Some(-1.0), ..Default::default() }, "initial_dt"),
        (HydroParams { quadratic_viscosity: -1.0, ..Default::default() }, "quadratic_viscosity"),
        (HydroParams { linear_viscosity: f64::INFINITY, ..Default::default() }, "linear_viscosity"),
        (HydroParams { min_fraction: 0.7, ..Default::default() }, "min_fraction"),
        (
            HydroParams {
                closure: MixedCellClosure::PressureEquilibrium { tolerance: 0.0, max_iterations: 5 },
                ..Default::default()
            },
            "tolerance",
        ),
    ] {
        names(Hydro::new(grid(), vec![gas(1.4)], b, params).unwrap_err(), name);
    }
    names(Hydro::new(grid(), vec![], b, HydroParams::default()).unwrap_err(), "materials");
    let nan_piston =
        BoxBoundaries::all(BoxBoundary::Reflecting).with(0, 0, BoxBoundary::FixedVelocity([f64::NAN, 0.0]));
    names(Hydro::new(grid(), vec![gas(1.4)], nan_piston, HydroParams::default()).unwrap_err(), "boundary velocity");
    let rz = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [4; 2], Geometry::Axisymmetric).unwrap();
    names(
        Hydro::new(rz, vec![gas(1.4)], BoxBoundaries::all(BoxBoundary::Transmitting), HydroParams::default())
            .unwrap_err(),
        "axis",
    );
}

#[test]
fn bad_fills_velocities_and_times_are_refused() {
    let mut h = run();
    names(h.fill(|_, c| c[0] = CellFill { fraction: 0.5, density: 1.0, energy: 1.0 }).unwrap_err(), "sum");
    names(h.fill(|_, c| c[0] = CellFill::full(-1.0, 1.0)).unwrap_err(), "density");
    names(h.fill(|_, c| c[0] = CellFill::full(1.0, f64::NAN)).unwrap_err(), "energy");
    names(
        h.fill(|_, c| {
            c[0] = CellFill { fraction: 1.5, density: 1.0, energy: 1.0 };
            c[1] = CellFill { fraction: -0.5, density: 1.0, energy: 1.0 };
        })
        .unwrap_err(),
        "fraction",
    );
    names(h.fill_sampled(2, |_| (5, 1.0, 1.0)).unwrap_err(), "material index");
    names(h.fill_sampled(0, |_| (0, 1.0, 1.0)).unwrap_err(), "samples");
    h.fill(|_, c| c[0] = CellFill::full(1.0, 2.5)).unwrap();
    names(h.set_velocity(|_| [f64::NAN, 0.0]).unwrap_err(), "velocity");
    names(h.step(0.0).unwrap_err(), "t_end");
    names(h.step(f64::NAN).unwrap_err(), "t_end");
    names(h.run_to(f64::NAN).unwrap_err(), "t_end");
    names(h.run_to_with_progress(f64::INFINITY).unwrap_err(), "t_end");
    // A material state outside its EOS at the start: named with the material.
    let e = h.fill(|_, c| c[1] = CellFill::full(1.0, -1.0)).unwrap_err();
    assert!(matches!(e, HydroError::Material { material: 1, .. }), "{e}");
}
