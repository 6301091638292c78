//! Mixed cells: the two-material shock tube (water–air) against the exact
//! stiffened-gas solution, and a disc carried diagonally through the grid.

use super::common::gas;
use kinspray::hydro::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, MixedCellClosure, Phase,
};
use kinspray::materials::{Material, StiffenedGas};
use kinspray::verify::{StiffenedRiemann, StiffenedState};

/// Water as a stiffened gas (gamma 4.4, p_inf 6e8 Pa; Saurel & Abgrall, JCP 150 (1999) 425).
pub fn water() -> Phase {
    Phase::material(Material::fluid(StiffenedGas { name: "water".into(), gamma: 4.4, p_inf: 6e8, rho_ref: 1000.0 }))
}

/// Water (1000 kg/m³, 1e9 Pa) for x < 0.7 m, air (50 kg/m³, 1e5 Pa) beyond, at rest, to time `t`.
pub fn water_air(n: usize, closure: MixedCellClosure, t: f64) -> Hydro<1> {
    let grid = HydroGrid::<1>::new([0.0], [1.0], [n], Geometry::Planar).unwrap();
    let params = HydroParams { closure, ..Default::default() };
    let mut h =
        Hydro::new(grid, vec![water(), gas(1.4)], BoxBoundaries::all(BoxBoundary::Transmitting), params).unwrap();
    let e_water = (1e9 + 4.4 * 6e8) / (3.4 * 1000.0);
    let e_air = 1e5 / (0.4 * 50.0);
    h.fill(|x, cell| {
        if x[0] < 0.7 {
            cell[0] = CellFill::full(1000.0, e_water);
        } else {
            cell[1] = CellFill::full(50.0, e_air);
        }
    })
    .unwrap();
    h.run_to(t).unwrap();
    h
}

/// The exact solution of the water–air tube.
pub fn water_air_exact() -> StiffenedRiemann {
    StiffenedRiemann::solve(
        StiffenedState { density: 1000.0, velocity: 0.0, pressure: 1e9, gamma: 4.4, p_inf: 6e8 },
        StiffenedState { density: 50.0, velocity: 0.0, pressure: 1e5, gamma: 1.4, p_inf: 0.0 },
    )
    .unwrap()
}

/// Interface position error (cells), the largest relative pressure deviation
/// from p* over the three cells on each side of the interface, and the L1
/// density error.
pub fn water_air_measures(h: &Hydro<1>, t: f64) -> (f64, f64, f64) {
    let exact = water_air_exact();
    let n = h.grid().cells()[0];
    let hx = 1.0 / n as f64;
    let x_iface: f64 = (0..n).map(|c| h.volume_fraction(0, c) * hx).sum();
    let x_exact = 0.7 + exact.u_star * t;
    let ic = (x_iface / hx) as usize;
    let dev = (ic - 3..=ic + 3).map(|c| (h.pressure()[c] / exact.p_star - 1.0).abs()).fold(0.0, f64::max);
    let l1 = (0..n)
        .map(|c| {
            let x = (c as f64 + 0.5) * hx;
            (h.density(c) - exact.sample((x - 0.7) / t).density).abs() * hx
        })
        .sum();
    ((x_iface - x_exact) / hx, dev, l1)
}

#[test]
fn water_air_interface_and_pressure_with_both_closures() {
    let t = 200e-6;
    let mut l1 = Vec::new();
    for n in [200, 400] {
        for closure in [MixedCellClosure::VolumeWeighted, MixedCellClosure::pressure_equilibrium()] {
            let h = water_air(n, closure, t);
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

/// A disc of radius 0.15 (gas at 10 kg/m³) in gas at 1 kg/m³, both at 1 Pa,
/// carried with velocity (1, 1) from (0.3, 0.3) to (0.7, 0.7).
pub fn disc(n: usize) -> Hydro<2> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [n; 2], Geometry::Planar).unwrap();
    let mut h = Hydro::new(
        grid,
        vec![gas(1.4), gas(1.4)],
        BoxBoundaries::all(BoxBoundary::Transmitting),
        HydroParams::default(),
    )
    .unwrap();
    h.fill_sampled(16, |x| {
        let r = ((x[0] - 0.3).powi(2) + (x[1] - 0.3).powi(2)).sqrt();
        if r < 0.15 { (0, 10.0, 1.0 / (0.4 * 10.0)) } else { (1, 1.0, 1.0 / 0.4) }
    })
    .unwrap();
    h.set_velocity(|_| [1.0, 1.0]).unwrap();
    h.run_to(0.4).unwrap();
    h
}

/// Symmetric-difference L1 error of the disc's volume fraction against the
/// exact disc at (0.7, 0.7) (16^2 samples per cell, as the initial fill),
/// and the disc volume found more than two cells outside the exact disc.
pub fn disc_measures(h: &Hydro<2>) -> (f64, f64) {
    let g = h.grid();
    let hx = g.spacing()[0];
    let s = 16;
    let (mut l1, mut stray) = (0.0, 0.0);
    for c in 0..g.num_cells() {
        let i = g.cell_multi(c);
        let x0 = g.cell_centre([i[0] as isize, i[1] as isize]);
        let mut k = 0;
        for a in 0..s {
            for b in 0..s {
                let x = x0[0] + hx * ((a as f64 + 0.5) / s as f64 - 0.5);
                let y = x0[1] + hx * ((b as f64 + 0.5) / s as f64 - 0.5);
                if ((x - 0.7).powi(2) + (y - 0.7).powi(2)).sqrt() < 0.15 {
                    k += 1;
                }
            }
        }
        let f = h.volume_fraction(0, c);
        l1 += (f - k as f64 / (s * s) as f64).abs() * hx * hx;
        let r = ((x0[0] - 0.7).powi(2) + (x0[1] - 0.7).powi(2)).sqrt();
        if r > 0.15 + 2.0 * hx {
            stray += f * hx * hx;
        }
    }
    (l1, stray)
}

#[test]
fn a_disc_carried_diagonally_keeps_its_mass_shape_and_pressure() {
    let mut errs = Vec::new();
    for n in [32, 64, 128] {
        let h = disc(n);
        let (l1, stray) = disc_measures(&h);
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
