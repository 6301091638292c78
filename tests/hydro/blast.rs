//! Sedov and Noh in 2-D planar (cylindrical) and r–z (spherical) geometry.

use super::common::{gas, noh};
use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams};

/// Sedov with gamma = 1.4, rho = 1 on [0, 1.2]^2 to t = 1: planar grid = cylinder
/// (E0 = 0.311357 per unit length, shock at 0.75), r–z grid = sphere
/// (E0 = 0.851072, shock at 1); ExactPack's energies.
pub fn sedov(n: usize, geometry: Geometry) -> Hydro<2> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.2; 2], [n; 2], geometry).unwrap();
    let mut h =
        Hydro::new(grid.clone(), vec![gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())
            .unwrap();
    let v0 = grid.cell_volume([0, 0]);
    // The quarter cylinder (planar) or the half sphere per radian (r–z) of the blast energy, in the corner cell.
    let e_blast = match geometry {
        Geometry::Planar => 0.311357 / 4.0,
        Geometry::Axisymmetric => 0.851072 / (4.0 * std::f64::consts::PI),
    } / v0;
    let h0 = 1.2 / n as f64;
    h.fill(|x, cell| cell[0] = CellFill::full(1.0, if x[0] < h0 && x[1] < h0 { e_blast } else { 1e-10 })).unwrap();
    h.run_to(1.0).unwrap();
    h
}

/// The radial profile binned by cell-centre radius (bins of one cell), the
/// shock radius as the outer crossing of (peak + 1)/2 (interpolated), and the
/// peak of the binned density.
pub fn shock_radius(h: &Hydro<2>) -> (f64, f64) {
    let g = h.grid();
    let dr = g.spacing()[0];
    let nb = (g.upper()[0] * std::f64::consts::SQRT_2 / dr) as usize + 2;
    let (mut sum, mut cnt) = (vec![0.0; nb], vec![0usize; nb]);
    for c in 0..g.num_cells() {
        let i = g.cell_multi(c);
        let x = g.cell_centre([i[0] as isize, i[1] as isize]);
        let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
        let b = (r / dr) as usize;
        sum[b] += h.density(c);
        cnt[b] += 1;
    }
    let prof: Vec<(f64, f64)> =
        (0..nb).filter(|&b| cnt[b] > 0).map(|b| ((b as f64 + 0.5) * dr, sum[b] / cnt[b] as f64)).collect();
    let (ip, peak) = prof.iter().enumerate().fold((0, 0.0), |a, (i, p)| if p.1 > a.1 { (i, p.1) } else { a });
    let half = 0.5 * (peak + 1.0);
    for w in prof[ip..].windows(2) {
        if w[0].1 >= half && w[1].1 < half {
            let t = (w[0].1 - half) / (w[0].1 - w[1].1);
            return (w[0].0 + t * (w[1].0 - w[0].0), peak);
        }
    }
    (f64::NAN, peak)
}

#[test]
fn sedov_cylindrical_and_spherical_shock_radii_and_energy() {
    for (geometry, reference) in [(Geometry::Planar, 0.75), (Geometry::Axisymmetric, 1.0)] {
        let mut errs = Vec::new();
        for n in [30, 60] {
            let h = sedov(n, geometry);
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
        let h = noh(n, Geometry::Axisymmetric);
        let g = h.grid();
        let (mut s, mut k) = (0.0, 0);
        for c in 0..g.num_cells() {
            let i = g.cell_multi(c);
            let x = g.cell_centre([i[0] as isize, i[1] as isize]);
            let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
            if r > 0.1 && r < 0.18 {
                s += h.density(c);
                k += 1;
            }
        }
        plateau.push(s / k as f64);
        // Symmetry: the density along the axis (r = 0 column) against the z = 0 row.
        let m = n * 15 / 100;
        let axis = h.density(g.cell_index([0, m]));
        let row = h.density(g.cell_index([m, 0]));
        assert!((axis / row - 1.0).abs() < 0.1, "n {n}: axis {axis} row {row}");
    }
    // Measured 28 / 40 (wall heating and the smeared shock; the exact value is 64).
    assert!(plateau[1] > plateau[0] && plateau[1] > 35.0, "{plateau:?}");
}
