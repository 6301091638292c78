//! Sedov and Noh in 2-D planar (cylindrical) and r–z (spherical) geometry.

use super::common::{noh, noh_measures, sedov, shock_radius};
use kinspray::hydro::Geometry;

#[test]
fn sedov_cylindrical_and_spherical_shock_radii_and_energy() {
    for (geometry, reference) in [(Geometry::Planar, 0.75), (Geometry::Axisymmetric, 1.0)] {
        let mut errs = Vec::new();
        for n in [30, 60] {
            let h = sedov(n, geometry).unwrap();
            let (r, peak) = shock_radius(&h);
            let (t0, t) = (h.initial_totals(), h.totals());
            let de = (t.energy() - t0.energy()) / t0.energy();
            let withheld = h.stats().energy_fix_withheld / t0.energy();
            println!("{geometry:?} n {n}: r {r} peak {peak} de {de:e} withheld {withheld:e} steps {}", h.stats().steps);
            // Both geometries conserve to round-off (r–z: the control-volume form),
            // apart from what the kinetic-energy fix withheld in the cold gas.
            assert!(
                (de + withheld).abs() < 1e-12 && withheld.abs() < 1e-10,
                "{geometry:?} n {n}: energy {de:e}, withheld {withheld:e}"
            );
            assert!(peak > 2.5 && peak < 6.5, "{geometry:?} n {n}: peak {peak}");
            errs.push((r / reference - 1.0).abs());
        }
        // The mid-jump radius of the smeared shock converges from outside (the study goes further).
        assert!(errs[1] < errs[0] && errs[1] < 0.035, "{geometry:?}: radius errors {errs:?}");
    }
}

#[test]
fn noh_spherical_compresses_towards_64_and_is_symmetric_between_the_axes() {
    let mut plateau = Vec::new();
    for n in [50, 100] {
        let h = noh(n, Geometry::Axisymmetric).unwrap();
        let (p, _, symmetry) = noh_measures(&h);
        assert!((symmetry - 1.0).abs() < 0.1, "n {n}: axis / row density {symmetry}");
        plateau.push(p);
    }
    // Measured 28 / 40 (wall heating and the smeared shock; the exact value is 64).
    assert!(plateau[1] > plateau[0] && plateau[1] > 35.0, "{plateau:?}");
}
