//! Flyer-plate impacts with the Mie–Grüneisen EOS against impedance matching.

use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, Phase};
use kinspray::materials::Material;
use kinspray::materials::cards::{MetalCard, ofhc_copper, steel_4340};
use kinspray::materials::hugoniot::flyer_plate;

/// A 2 mm flyer of `flyer` at `v` onto a 4 mm target of `target` at rest, on
/// `n` cells over 6 mm, run for 0.4 µs (hydrodynamic: the EOS only).
pub fn flyer_run(flyer: &MetalCard, target: &MetalCard, v: f64, n: usize) -> Hydro<1> {
    let grid = HydroGrid::<1>::new([0.0], [6e-3], [n], Geometry::Planar).unwrap();
    let phases =
        vec![Phase::material(Material::fluid(flyer.eos.clone())), Phase::material(Material::fluid(target.eos.clone()))];
    let mut h =
        Hydro::new(grid, phases, BoxBoundaries::all(BoxBoundary::Transmitting), HydroParams::default()).unwrap();
    h.fill(|x, cell| {
        if x[0] < 2e-3 {
            cell[0] = CellFill::full(flyer.eos.rho0, 0.0)
        } else {
            cell[1] = CellFill::full(target.eos.rho0, 0.0)
        }
    })
    .unwrap();
    h.set_velocity(|x| {
        [if x[0] < 2e-3 - 1e-12 {
            v
        } else if x[0] < 2e-3 + 1e-12 {
            0.5 * v
        } else {
            0.0
        }]
    })
    .unwrap();
    h.run_to(0.4e-6).unwrap();
    h
}

/// The plateau pressure (mean over 10 cells half-way between the interface
/// and the target shock) and the target shock position (the outermost
/// crossing of half the plateau, interpolated).
pub fn plateau_and_shock(h: &Hydro<1>, x_interface: f64, x_shock_guess: f64) -> (f64, f64) {
    let n = h.grid().cells()[0];
    let hx = h.grid().spacing()[0];
    let p = h.pressure();
    let mid = ((x_interface + 0.5 * (x_shock_guess - x_interface)) / hx) as usize;
    let plateau: f64 = (mid - 5..mid + 5).map(|c| p[c]).sum::<f64>() / 10.0;
    let half = 0.5 * plateau;
    let mut shock = f64::NAN;
    for c in (1..n).rev() {
        if p[c - 1] >= half && p[c] < half {
            let t = (p[c - 1] - half) / (p[c - 1] - p[c]);
            shock = (c as f64 - 0.5 + t) * hx;
            break;
        }
    }
    (plateau, shock)
}

#[test]
fn copper_and_steel_flyer_plates_match_impedance_matching() {
    // §6.5 of physics-models.md: Cu on Cu at 400 m/s 7.57 GPa, 4340 on 4340 7.61 GPa.
    for (a, b, quoted) in [
        (ofhc_copper(), ofhc_copper(), Some(7.57e9)),
        (steel_4340(), steel_4340(), Some(7.61e9)),
        (ofhc_copper(), steel_4340(), None),
    ] {
        let exact = flyer_plate(&a.hugoniot(), &b.hugoniot(), 400.0).unwrap();
        if let Some(q) = quoted {
            assert!((exact.pressure / q - 1.0).abs() < 1e-3, "{} vs {q}", exact.pressure);
        }
        let t = 0.4e-6;
        let xs = 2e-3 + exact.shock_velocity * t;
        let h = flyer_run(&a, &b, 400.0, 300);
        let (plateau, shock) = plateau_and_shock(&h, 2e-3, xs);
        assert!((plateau / exact.pressure - 1.0).abs() < 1e-3, "plateau {plateau} vs {}", exact.pressure);
        let speed = (shock - 2e-3) / t;
        assert!((speed / exact.shock_velocity - 1.0).abs() < 0.01, "shock speed {speed} vs {}", exact.shock_velocity);
        let (t0, t1) = (h.initial_totals(), h.totals());
        for k in 0..2 {
            assert!(((t1.mass[k] + h.stats().mass_outflow[k] - t0.mass[k]) / t0.mass[k]).abs() < 1e-13);
        }
    }
}
