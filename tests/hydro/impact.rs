//! The particle-impact set-up, its measures, the absorbing boundary it
//! relies on, and the critical-velocity search.

use kinspray::hydro::impact::{
    CriticalVelocitySearch, CvOutcome, ImpactGeometry, ImpactMaterial, ImpactOptions, ImpactOutcome, ImpactSetup,
    critical_velocity,
};
use kinspray::hydro::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroError, HydroGrid, HydroParams, Phase,
};
use kinspray::materials::cards::{CARD_NAMES, card};
use kinspray_verification::drivers::impact::piston_material;

fn material(name: &str) -> ImpactMaterial {
    ImpactMaterial::card(name).expect("a known card")
}

/// Copper on copper at 300 m/s, 1 µm, `cells` per diameter.
fn copper(cells: usize) -> ImpactSetup {
    let mut s = ImpactSetup::new(material("copper"), material("copper"), 1e-6, 300.0);
    s.cells_per_diameter = cells;
    s
}

#[test]
fn cards_are_found_by_name_and_an_unknown_name_lists_the_known_ones() {
    for name in CARD_NAMES {
        assert!(card(name).is_ok(), "{name}");
    }
    let e = card("unobtainium").unwrap_err().to_string();
    assert!(e.contains("unobtainium") && e.contains("alumina") && e.contains("steel-4340"), "{e}");
    assert!(ImpactMaterial::card("unobtainium").is_err());
}

/// An elastic wave driven by a piston (10 m/s, below the yield point) into
/// an absorbing face leaves without reflection: after 2.5 transits the solid
/// moves at the piston speed everywhere. A reflecting face doubles it, so
/// the test can fail.
#[test]
fn an_absorbing_face_lets_an_elastic_wave_leave_without_reflection() {
    let run = |far: BoxBoundary<1>| -> (f64, f64) {
        let n = 200;
        let length = 1e-3;
        let grid = HydroGrid::<1>::new([0.0], [length], [n], Geometry::Planar).unwrap();
        let boundaries = BoxBoundaries::all(BoxBoundary::FixedVelocity([10.0])).with(0, 1, far);
        let mut h =
            Hydro::new(grid, vec![Phase::material(piston_material())], boundaries, HydroParams::default()).unwrap();
        h.fill(|_, cell| cell[0] = CellFill::full(2790.0, 0.0)).unwrap();
        // c_L = sqrt((K + 4G/3)/rho) of the piston solid: about 6.4 km/s.
        h.run_to(2.5 * length / 6400.0).unwrap();
        let worst = h.velocity().iter().map(|u| (u[0] - 10.0).abs()).fold(0.0, f64::max);
        (worst, h.stats().absorbed_energy)
    };
    let (absorbing, absorbed) = run(BoxBoundary::Absorbing);
    assert!(absorbing < 0.3, "absorbing face: the solid's velocity is off the piston's by up to {absorbing} m/s");
    assert!(absorbed > 0.0, "{absorbed}");
    let (reflecting, _) = run(BoxBoundary::Reflecting);
    assert!(reflecting > 5.0, "a reflecting face should send the wave back ({reflecting} m/s)");
}

/// The same for a shear wave (the tangential impedance $\sqrt{\rho G}$): a
/// face moving at 10 m/s along y drives an elastic shear wave (c_s = 3.2
/// km/s) into an absorbing face that meets transmitting y faces at its
/// corners; after 2.5 transits the solid moves with the driven face
/// everywhere (within 0.3 m/s), where a face free in shear (reflecting)
/// doubles the wave. (The corner nodes once had half the dashpot and sent
/// back a third of the wave.)
#[test]
fn an_absorbing_face_lets_an_elastic_shear_wave_leave() {
    let run = |far: BoxBoundary<2>| -> f64 {
        let n = 200;
        let length = 1e-3;
        let h = length / n as f64;
        let grid = HydroGrid::<2>::new([0.0; 2], [length, 2.0 * h], [n, 2], Geometry::Planar).unwrap();
        let boundaries = BoxBoundaries::all(BoxBoundary::Transmitting)
            .with(0, 0, BoxBoundary::FixedVelocity([0.0, 10.0]))
            .with(0, 1, far);
        let mut h =
            Hydro::new(grid, vec![Phase::material(piston_material())], boundaries, HydroParams::default()).unwrap();
        h.fill(|_, cell| cell[0] = CellFill::full(2790.0, 0.0)).unwrap();
        h.run_to(2.5 * length / 3200.0).unwrap();
        h.velocity().iter().map(|u| (u[1] - 10.0).abs()).fold(0.0, f64::max)
    };
    let absorbing = run(BoxBoundary::Absorbing);
    let reflecting = run(BoxBoundary::Reflecting);
    assert!(reflecting > 8.0, "a face free in shear doubles the wave ({reflecting} m/s off)");
    assert!(absorbing < 0.3, "absorbing face: the solid's velocity is off the face's by up to {absorbing} m/s");
}

#[test]
fn impact_setup_refuses_bad_input_naming_it() {
    let named = |s: &ImpactSetup, what: &str| {
        let e = s.run().unwrap_err().to_string();
        assert!(e.contains(what), "expected `{what}` in: {e}");
    };
    let base = copper(10);
    named(&ImpactSetup { diameter: 0.0, ..base.clone() }, "diameter");
    named(&ImpactSetup { velocity: f64::NAN, ..base.clone() }, "velocity");
    named(&ImpactSetup { angle_degrees: 10.0, ..base.clone() }, "angle");
    named(&base.clone().oblique(75.0), "angle");
    named(&ImpactSetup { cells_per_diameter: 2, ..base.clone() }, "cells per diameter");
    named(&ImpactSetup { substrate_depth: -1.0, ..base.clone() }, "substrate depth");
    named(&ImpactSetup { sample_interval: 1.0, ..base.clone() }, "sample interval");
    named(&ImpactSetup { stationary_fraction: 0.0, ..base.clone() }, "stationary fraction");
    named(&ImpactSetup { end_time: f64::NAN, ..base.clone() }, "end time");
    named(&ImpactSetup { stationary_time: f64::NAN, ..base.clone() }, "stationary time");
    named(&ImpactSetup { substrate_half_width: f64::INFINITY, ..base.clone() }, "half-width");
    named(&ImpactSetup { cells_per_diameter: 200, ..base.clone().oblique(10.0) }, "cells per diameter");
    let options = ImpactOptions { snapshots: vec![(1.0, "never.vtu".into())], progress: false };
    assert!(base.run_with(&options).unwrap_err().to_string().contains("snapshot time"));
    let mut gas = base.clone();
    gas.substrate.material = match kinspray_verification::drivers::hydro::ideal_gas(1.4) {
        Phase::Material(m) => *m,
        Phase::Void => unreachable!(),
    };
    named(&gas, "strength");
    let mut limit = base.clone();
    limit.particle.tensile_limit = Some(-1.0);
    named(&limit, "particle tensile limit");
    let mut limit = base.clone();
    limit.substrate.tensile_limit = Some(f64::NAN);
    named(&limit, "substrate tensile limit");
    assert!(matches!(base.build::<3>(), Err(HydroError::SizeMismatch { .. })));
    let search = CriticalVelocitySearch { sweep: vec![300.0, 200.0], ..CriticalVelocitySearch::new(base.clone()) };
    assert!(critical_velocity(&search).unwrap_err().to_string().contains("increasing"));
    let short = ImpactSetup { stationary_time: 30e-9, ..base.clone() };
    assert!(
        critical_velocity(&CriticalVelocitySearch::new(short)).unwrap_err().to_string().contains("stationary time")
    );
    let search = CriticalVelocitySearch { sweep: vec![f64::NAN], ..CriticalVelocitySearch::new(base.clone()) };
    assert!(critical_velocity(&search).unwrap_err().to_string().contains("sweep speed"));
    let search = CriticalVelocitySearch { tolerance: 0.0, ..CriticalVelocitySearch::new(base) };
    assert!(critical_velocity(&search).unwrap_err().to_string().contains("tolerance"));
}

/// Copper on copper at 300 m/s (10 cells per diameter): the particle starts
/// at the impact speed, the first-contact pressure is the planar
/// (water-hammer) impact pressure $\rho U_s u$ with $u = v/2$ and
/// $U_s = c_0 + s u$ within 10 % (the peak over a cell is a little below
/// it), a crater opens and the particle comes to rest on the substrate.
#[test]
fn a_copper_particle_deposits_on_copper_at_300_m_s_with_the_planar_impact_pressure() {
    let r = copper(10).run().unwrap();
    let s = &r.summary;
    assert!((r.history[0].normal_velocity - 300.0).abs() < 1e-9, "{:?}", r.history[0]);
    let c = card("copper").unwrap();
    let kinspray::materials::cards::Card::Metal(cu) = c else { unreachable!() };
    let u = 150.0;
    let planar = cu.eos.rho0 * (cu.eos.c0 + cu.eos.s * u) * u;
    assert!((s.max_pressure / planar - 1.0).abs() < 0.10, "max pressure {:e} vs planar {planar:e}", s.max_pressure);
    assert_eq!(s.outcome, ImpactOutcome::Deposits, "{s:?}");
    assert!(s.time_stationary >= 5e-9 && s.final_velocity < 6.0, "{s:?}");
    assert!(s.crater_depth > 0.05e-6 && s.crater_depth < 0.5e-6, "crater {:e}", s.crater_depth);
    assert!(s.contact_radius > 0.25e-6 && s.splat_diameter > 1.0e-6 && s.splat_height < 1.0e-6, "{s:?}");
    assert!(s.intact_fraction > 0.99 && s.max_interface_temperature_rise > 10.0, "{s:?}");
    assert_eq!(r.history.last().unwrap().time, 25e-9);
}

/// Doubling the substrate's half-width and depth (1.5 to 3 diameters)
/// moves the crater depth by less than 5 %, the peak pressure by less than
/// 1 %, the final speed by less than 2 m/s and the final contact radius by at
/// most two cells (it counts whole columns): the absorbing faces let the waves go. (At 10 cells per
/// diameter the final speed, 6 m/s, sits at the stationary threshold, 2 % of
/// 300 m/s, so the outcome's label itself can flip between the two; at 20
/// cells the creep is below 1 m/s.)
#[test]
fn doubling_the_substrate_changes_the_summary_little() {
    let small = copper(10).run().unwrap().summary;
    let big = ImpactSetup { substrate_half_width: 3.0, substrate_depth: 3.0, ..copper(10) }.run().unwrap().summary;
    let close = |a: f64, b: f64, tol: f64| (a / b - 1.0).abs() < tol;
    assert!(close(small.crater_depth, big.crater_depth, 0.05), "{small:?}\n{big:?}");
    assert!(close(small.max_pressure, big.max_pressure, 0.01), "{small:?}\n{big:?}");
    assert!((small.final_velocity - big.final_velocity).abs() < 2.0, "{small:?}\n{big:?}");
    assert!((small.contact_radius - big.contact_radius).abs() <= 0.2e-6 + 1e-12, "{small:?}\n{big:?}");
}

/// The search on copper onto alumina (10 cells per diameter): a sweep of
/// 100 and 300 m/s, then bisection to 50 m/s. Whatever the critical velocity
/// is, the bracket's lower end does not deposit, its upper end does, every
/// impact is kept, and the result goes to CSV and JSON.
#[test]
fn the_critical_velocity_search_brackets_and_bisects() {
    let mut setup = ImpactSetup::new(material("copper"), material("alumina"), 1e-6, 100.0);
    setup.cells_per_diameter = 10;
    let search =
        CriticalVelocitySearch { sweep: vec![100.0, 300.0], tolerance: 50.0, ..CriticalVelocitySearch::new(setup) };
    let cv = critical_velocity(&search).unwrap();
    let outcome_at = |v: f64| cv.impacts.iter().find(|s| s.velocity == v).map(|s| s.outcome);
    match cv.outcome {
        CvOutcome::Found => {
            let [lo, hi] = cv.bracket.unwrap();
            assert!(hi - lo <= 50.0 && lo >= 100.0 && hi <= 300.0, "{:?}", cv.bracket);
            assert_eq!(cv.cv, Some(hi));
            assert_eq!(outcome_at(hi), Some(ImpactOutcome::Deposits));
            assert_ne!(outcome_at(lo), Some(ImpactOutcome::Deposits));
            // Sweep of two, then log2(200 / 50) = 2 bisections.
            assert_eq!(cv.impacts.len(), 4);
        }
        other => {
            // The other named results have no bracket.
            assert!(cv.cv.is_none() && cv.bracket.is_none(), "{other:?}");
            assert_eq!(cv.impacts.len(), 2);
        }
    }
    let csv = cv.impacts_csv();
    assert_eq!(csv.lines().count(), cv.impacts.len() + 1);
    assert!(csv.starts_with("particle,substrate,diameter_m,velocity_m_s"));
    let json = serde_json::to_string(&cv).unwrap();
    let back: kinspray::hydro::impact::CriticalVelocity = serde_json::from_str(&json).unwrap();
    assert_eq!(back, cv);
}

/// An oblique impact runs in 3-D on the half space: 30° at 300 m/s (6 cells
/// per diameter, 3 ns) keeps a tangential velocity and makes contact.
#[test]
fn an_oblique_impact_runs_in_3d_with_a_tangential_velocity() {
    let mut s = copper(6).oblique(30.0);
    s.end_time = 3e-9;
    assert_eq!(s.geometry, ImpactGeometry::HalfSpace3d);
    let r = s.run().unwrap();
    let first = r.history[0];
    assert!((first.normal_velocity - 300.0 * 30f64.to_radians().cos()).abs() < 1e-9, "{first:?}");
    assert!((first.tangential_velocity - 150.0).abs() < 1e-9, "{first:?}");
    let last = r.history.last().unwrap();
    assert!(last.contact_area > 0.0 && last.tangential_velocity > 0.0, "{last:?}");
    assert!(last.normal_velocity < first.normal_velocity, "{last:?}");
}

/// The extremes run to the end without NaN or panic (10 cells per
/// diameter): 500 m/s alumina and silicon carbide on themselves (the alumina
/// loses about half its intact mass), a 10 µm alumina particle (still moving
/// at 25 ns, unsettled) and aluminium nitride on 4340 at 500 m/s.
#[test]
fn extreme_impacts_run_without_nan_or_panic() {
    for (p, s, v, d) in [
        ("alumina", "alumina", 500.0, 1e-6),
        ("silicon-carbide", "silicon-carbide", 500.0, 1e-6),
        ("alumina", "alumina", 300.0, 10e-6),
        ("aluminium-nitride", "steel-4340", 500.0, 1e-6),
    ] {
        let mut setup = ImpactSetup::new(material(p), material(s), d, v);
        setup.cells_per_diameter = 10;
        let r = setup.run().unwrap_or_else(|e| panic!("{p} on {s} at {v} m/s, d = {d:e}: {e}"));
        let m = &r.summary;
        let values =
            [m.final_velocity, m.crater_depth, m.max_pressure, m.max_interface_temperature_rise, m.splat_diameter];
        assert!(values.iter().all(|x| x.is_finite()), "{m:?}");
        assert!((0.0..=1.0).contains(&m.intact_fraction) && m.time > 0.0, "{m:?}");
        assert!(r.history.iter().all(|s| s.normal_velocity.is_finite() && s.contact_area.is_finite()));
    }
}

/// Symmetry: the 0° impact in 3-D (half space) reproduces the r–z one at the
/// same cell size (6 per diameter, 5 ns) within the difference between
/// square columns and rings: crater depth within 15 %, the particle's normal
/// velocity within 10 m/s (of 300). The peak pressure, a maximum over
/// single cells, is not compared at this resolution: the first contact falls
/// on one axis ring in r–z and on four columns in 3-D (4.3 against 5.2 GPa at
/// 6 cells per diameter; the study compares it at 10). The tangential
/// velocity at 0° is zero by symmetry; the split remap is not exactly
/// mirror-symmetric in x and leaves 0.2 % of the speed, so it is held below 1 %.
#[test]
fn a_normal_impact_in_3d_reproduces_the_axisymmetric_one() {
    let mut rz = copper(6);
    rz.end_time = 5e-9;
    let a = rz.run().unwrap().summary;
    let b = rz.clone().oblique(0.0).run().unwrap().summary;
    assert!((a.crater_depth / b.crater_depth - 1.0).abs() < 0.15, "r–z {a:?}\n3-D {b:?}");
    assert!((a.final_normal_velocity - b.final_normal_velocity).abs() < 10.0, "r–z {a:?}\n3-D {b:?}");
    assert!(b.final_tangential_velocity.abs() < 0.01 * 300.0, "{b:?}");
}

/// JH-2 bulking is carried per material and cell: in a 500 m/s alumina
/// impact (10 cells per diameter, 4 ns) damaged particle cells hold a
/// positive bulking pressure, and every such cell's pressure is the
/// volume-weighted sum of its materials' EOS pressures plus their bulking.
#[test]
fn jh2_bulking_is_carried_and_adds_to_the_pressure() {
    use kinspray::materials::EquationOfState;
    let mut s = ImpactSetup::new(material("alumina"), material("alumina"), 1e-6, 500.0);
    s.cells_per_diameter = 10;
    let mut h = s.build::<2>().unwrap();
    h.run_to(4e-9).unwrap();
    let m = h.material(0);
    let bulked: Vec<usize> = (0..h.grid().num_cells()).filter(|&c| m.bulking[c] > 0.0 && m.mass[c] > 0.0).collect();
    assert!(!bulked.is_empty(), "no bulking in a damaged alumina particle");
    assert!(bulked.iter().all(|&c| m.damage[c] > 0.0), "bulking without damage");
    // Every bulked cell: p = sum over the materials present of f_k (EOS_k + bulking_k).
    for &c in &bulked {
        let mut expected = 0.0;
        for k in 0..2 {
            let mk = h.material(k);
            let Phase::Material(model) = &h.phases()[k] else { unreachable!() };
            if mk.mass[c] > 0.0 && mk.volume[c] > 0.0 {
                let eos = model.eos.pressure(mk.density(c), mk.energy[c]).unwrap();
                expected += h.volume_fraction(k, c) * (eos + mk.bulking[c]);
            }
        }
        let p = h.pressure()[c];
        assert!((p - expected).abs() <= 1e-9 * p.abs().max(1e6), "cell {c}: p {p:e}, expected {expected:e}");
    }
    assert!(bulked.iter().any(|&c| m.bulking[c] > 1e6), "bulking below 1 MPa everywhere");
}
