//! Shared set-ups.

use kinspray::gas::IdealGas;
use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, Phase};
use kinspray::materials::{IdealGasEos, Material};
use kinspray::riemann::{ExactRiemannSolver, RiemannState};

/// An ideal gas with this gamma (R = 287 J/(kg K)).
pub fn gas(gamma: f64) -> Phase {
    Phase::material(Material::fluid(IdealGasEos { gas: IdealGas::new(gamma, 287.0).unwrap(), rho_ref: 1.0 }))
}

/// Sod on [0, 1] with `n` cells along direction 0 of a `D`-dimensional grid (2 cells across), run to t = 0.2.
pub fn sod<const D: usize>(n: usize, params: HydroParams) -> Hydro<D> {
    let mut cells = [2; D];
    cells[0] = n;
    let mut upper = [2.0 / n as f64; D];
    upper[0] = 1.0;
    let grid = HydroGrid::<D>::new([0.0; D], upper, cells, Geometry::Planar).unwrap();
    let mut h = Hydro::new(grid, vec![gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), params).unwrap();
    h.fill(|x, cell| cell[0] = if x[0] < 0.5 { CellFill::full(1.0, 2.5) } else { CellFill::full(0.125, 2.0) }).unwrap();
    h.run_to(0.2).unwrap();
    h
}

/// L1 density error of a 1-D-like Sod run along direction 0 against the exact solution.
pub fn sod_l1<const D: usize>(h: &Hydro<D>) -> f64 {
    let exact = ExactRiemannSolver::new(1.4)
        .solve(RiemannState::new(1.0, 0.0, 1.0), RiemannState::new(0.125, 0.0, 0.1))
        .unwrap();
    let g = h.grid();
    let n = g.cells()[0];
    let hx = g.spacing()[0];
    let mut err = 0.0;
    for i in 0..n {
        let mut idx = [0usize; D];
        idx[0] = i;
        let c = g.cell_index(idx);
        let x = (i as f64 + 0.5) * hx;
        err += (h.density(c) - exact.sample((x - 0.5) / 0.2).density).abs() * hx;
    }
    err
}

/// Noh's problem on [0, 1]^2 to t = 0.6 (gamma = 5/3, rho = 1, u = -x/|x|,
/// cold): cylindrical on a planar grid, spherical on an r–z grid. The axes
/// are reflecting, the outer faces zero-gradient (so only r < 0.4 is Noh's
/// solution at t = 0.6).
pub fn noh(n: usize, geometry: Geometry) -> Hydro<2> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [n; 2], geometry).unwrap();
    let b = BoxBoundaries::all(BoxBoundary::Transmitting).with(0, 0, BoxBoundary::Reflecting).with(
        1,
        0,
        BoxBoundary::Reflecting,
    );
    let mut h = Hydro::new(grid, vec![gas(5.0 / 3.0)], b, HydroParams::default()).unwrap();
    h.fill(|_, cell| cell[0] = CellFill::full(1.0, 1e-12)).unwrap();
    h.set_velocity(|x| {
        let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
        if r > 0.0 { [-x[0] / r, -x[1] / r] } else { [0.0, 0.0] }
    })
    .unwrap();
    h.run_to(0.6).unwrap();
    h
}
