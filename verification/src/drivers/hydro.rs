//! Hydrocode problems with exact answers (the `hydro` study and the tests):
//! Sod, Noh (cylindrical and spherical), Sedov (cylindrical and spherical),
//! the water–air two-material tube, a disc and a sphere carried through the
//! grid, flyer plates; each with its measures.

use kinspray::Error;
use kinspray::gas::IdealGas;
use kinspray::hydro::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, InterfaceReconstruction,
    MixedCellClosure, Phase,
};
use kinspray::materials::cards::MetalCard;
use kinspray::materials::{IdealGasEos, Material, StiffenedGas};
use kinspray::riemann::{ExactRiemannSolver, RiemannState};
use kinspray::verify::{StiffenedRiemann, StiffenedState};

/// An ideal gas with this gamma (R = 287 J/(kg K)).
pub fn ideal_gas(gamma: f64) -> Phase {
    Phase::material(Material::fluid(IdealGasEos { gas: IdealGas::new(gamma, 287.0).expect("valid gas"), rho_ref: 1.0 }))
}

/// Water as a stiffened gas (gamma 4.4, p_inf 6e8 Pa; Saurel & Abgrall, JCP 150 (1999) 425).
pub fn water() -> Phase {
    Phase::material(Material::fluid(StiffenedGas { name: "water".into(), gamma: 4.4, p_inf: 6e8, rho_ref: 1000.0 }))
}

/// Sod on [0, 1] with `n` cells along direction 0 of a `D`-dimensional grid (2 cells across), to t = 0.2.
pub fn sod<const D: usize>(n: usize, params: HydroParams) -> Result<Hydro<D>, Error> {
    let mut cells = [2; D];
    cells[0] = n;
    let mut upper = [2.0 / n as f64; D];
    upper[0] = 1.0;
    let grid = HydroGrid::<D>::new([0.0; D], upper, cells, Geometry::Planar)?;
    let mut h = Hydro::new(grid, vec![ideal_gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), params)?;
    h.fill(|x, cell| cell[0] = if x[0] < 0.5 { CellFill::full(1.0, 2.5) } else { CellFill::full(0.125, 2.0) })?;
    h.run_to(0.2)?;
    Ok(h)
}

/// L1 density error of a Sod run along direction 0 against the exact solution.
pub fn sod_l1<const D: usize>(h: &Hydro<D>) -> f64 {
    let exact = ExactRiemannSolver::new(1.4)
        .solve(RiemannState::new(1.0, 0.0, 1.0), RiemannState::new(0.125, 0.0, 0.1))
        .expect("Sod is solvable");
    let g = h.grid();
    let hx = g.spacing()[0];
    (0..g.cells()[0])
        .map(|i| {
            let mut idx = [0usize; D];
            idx[0] = i;
            let x = (i as f64 + 0.5) * hx;
            (h.density(g.cell_index(idx)) - exact.sample((x - 0.5) / 0.2).density).abs() * hx
        })
        .sum()
}

/// Noh's problem on [0, 1]^2 to t = 0.6 (gamma = 5/3, rho = 1, u = -x/|x|,
/// cold): cylindrical on a planar grid, spherical on an r–z grid. The axes
/// are reflecting, the outer faces zero-gradient (so only r < 0.4 is Noh's
/// solution at t = 0.6).
pub fn noh(n: usize, geometry: Geometry) -> Result<Hydro<2>, Error> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [n; 2], geometry)?;
    let b = BoxBoundaries::all(BoxBoundary::Transmitting).with(0, 0, BoxBoundary::Reflecting).with(
        1,
        0,
        BoxBoundary::Reflecting,
    );
    let mut h = Hydro::new(grid, vec![ideal_gas(5.0 / 3.0)], b, HydroParams::default())?;
    h.fill(|_, cell| cell[0] = CellFill::full(1.0, 1e-12))?;
    h.set_velocity(|x| {
        let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
        if r > 0.0 { [-x[0] / r, -x[1] / r] } else { [0.0, 0.0] }
    })?;
    h.run_to(0.6)?;
    Ok(h)
}

/// Noh's measures at t = 0.6: the mean density for 0.1 < r < 0.18 (the
/// plateau outside the wall-heating core; exact 16 or 64), the L1 density
/// error for r < 0.35 per unit area (ExactPack: 16 or 64 behind r = 0.2,
/// (1 + t/r)^(k-1) ahead), and the ratio of the density on the two axes at
/// r = 0.15 (1 for a symmetric solution).
pub fn noh_measures(h: &Hydro<2>) -> (f64, f64, f64) {
    let g = h.grid();
    let k = if g.geometry() == Geometry::Planar { 2 } else { 3 };
    let plateau = 4f64.powi(k);
    let a = g.spacing()[0] * g.spacing()[1];
    let (mut sum, mut cnt, mut l1, mut area) = (0.0, 0, 0.0, 0.0);
    for c in 0..g.num_cells() {
        let i = g.cell_multi(c);
        let x = g.cell_centre([i[0] as isize, i[1] as isize]);
        let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
        if r > 0.1 && r < 0.18 {
            sum += h.density(c);
            cnt += 1;
        }
        if r < 0.35 {
            let exact = if r < 0.2 { plateau } else { (1.0 + 0.6 / r).powi(k - 1) };
            l1 += (h.density(c) - exact).abs() * a;
            area += a;
        }
    }
    let m = g.cells()[0] * 15 / 100;
    let symmetry = h.density(g.cell_index([0, m])) / h.density(g.cell_index([m, 0]));
    (sum / cnt as f64, l1 / area, symmetry)
}

/// The Sedov energy (ExactPack, gamma = 1.4, rho = 1, t = 1): cylinder
/// 0.311357 per unit length (shock at 0.75), sphere 0.851072 (shock at 1).
pub const SEDOV_CYLINDER: (f64, f64) = (0.311357, 0.75);
/// See [`SEDOV_CYLINDER`].
pub const SEDOV_SPHERE: (f64, f64) = (0.851072, 1.0);

/// Sedov on [0, 1.2]^2 to t = 1: a planar grid is the cylinder (a quarter
/// of it), an r–z grid the sphere (half of it, per radian); the energy in
/// the corner cell, walls reflecting.
pub fn sedov(n: usize, geometry: Geometry) -> Result<Hydro<2>, Error> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.2; 2], [n; 2], geometry)?;
    let v0 = grid.cell_volume([0, 0]);
    let mut h =
        Hydro::new(grid, vec![ideal_gas(1.4)], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())?;
    let e_blast = match geometry {
        Geometry::Planar => SEDOV_CYLINDER.0 / 4.0,
        Geometry::Axisymmetric => SEDOV_SPHERE.0 / (4.0 * std::f64::consts::PI),
    } / v0;
    let h0 = 1.2 / n as f64;
    h.fill(|x, cell| cell[0] = CellFill::full(1.0, if x[0] < h0 && x[1] < h0 { e_blast } else { 1e-10 }))?;
    h.run_to(1.0)?;
    Ok(h)
}

/// The density profile binned by cell-centre radius (one cell per bin), the
/// shock radius as the outer crossing of (peak + 1)/2 (interpolated), and
/// the peak of the binned profile.
pub fn shock_radius(h: &Hydro<2>) -> (f64, f64) {
    let g = h.grid();
    let dr = g.spacing()[0];
    let nb = (g.upper()[0] * std::f64::consts::SQRT_2 / dr) as usize + 2;
    let (mut sum, mut cnt) = (vec![0.0; nb], vec![0usize; nb]);
    for c in 0..g.num_cells() {
        let i = g.cell_multi(c);
        let x = g.cell_centre([i[0] as isize, i[1] as isize]);
        let b = ((x[0] * x[0] + x[1] * x[1]).sqrt() / dr) as usize;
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

/// Water (1000 kg/m³, 1e9 Pa) for x < 0.7 m, air (50 kg/m³, 1e5 Pa) beyond, at rest, to time `t`.
pub fn water_air(n: usize, closure: MixedCellClosure, t: f64) -> Result<Hydro<1>, Error> {
    let grid = HydroGrid::<1>::new([0.0], [1.0], [n], Geometry::Planar)?;
    let params = HydroParams { closure, ..Default::default() };
    let mut h = Hydro::new(grid, vec![water(), ideal_gas(1.4)], BoxBoundaries::all(BoxBoundary::Transmitting), params)?;
    let e_water = (1e9 + 4.4 * 6e8) / (3.4 * 1000.0);
    let e_air = 1e5 / (0.4 * 50.0);
    h.fill(|x, cell| {
        if x[0] < 0.7 {
            cell[0] = CellFill::full(1000.0, e_water);
        } else {
            cell[1] = CellFill::full(50.0, e_air);
        }
    })?;
    h.run_to(t)?;
    Ok(h)
}

/// The exact solution of the water–air tube.
pub fn water_air_exact() -> StiffenedRiemann {
    StiffenedRiemann::solve(
        StiffenedState { density: 1000.0, velocity: 0.0, pressure: 1e9, gamma: 4.4, p_inf: 6e8 },
        StiffenedState { density: 50.0, velocity: 0.0, pressure: 1e5, gamma: 1.4, p_inf: 0.0 },
    )
    .expect("the water-air problem is solvable")
}

/// Interface position error (cells; the water volume against the exact
/// contact), the largest relative deviation of the pressure from p* over
/// the three cells on each side of the interface, and the L1 density error.
pub fn water_air_measures(h: &Hydro<1>, t: f64) -> (f64, f64, f64) {
    let exact = water_air_exact();
    let n = h.grid().cells()[0];
    let hx = 1.0 / n as f64;
    let x_iface: f64 = (0..n).map(|c| h.volume_fraction(0, c) * hx).sum();
    let ic = (x_iface / hx) as usize;
    let dev = (ic - 3..=ic + 3).map(|c| (h.pressure()[c] / exact.p_star - 1.0).abs()).fold(0.0, f64::max);
    let l1 = (0..n)
        .map(|c| {
            let x = (c as f64 + 0.5) * hx;
            (h.density(c) - exact.sample((x - 0.7) / t).density).abs() * hx
        })
        .sum();
    ((x_iface - 0.7 - exact.u_star * t) / hx, dev, l1)
}

/// Bisection depth of [`ball_fraction`] for the ball problems: 10 levels in
/// 2-D, 8 in 3-D (leaves of 1/1024 and 1/256 of the cell side; worst case
/// about 1e-3 and 4e-3 of a cut cell, typically about 1e-5 as the
/// misclassified leaves have random signs). With Youngs' normals these runs
/// and the same runs with 16^D (12^3) sampled points per cell gave L1 errors
/// within 2.5 % of each other (2026-12-22).
const fn ball_depth(dim: usize) -> u32 {
    if dim <= 2 { 10 } else { 8 }
}

/// A ball of radius 0.15 (gas at 10 kg/m³) in gas at 1 kg/m³, both at 1 Pa
/// (a disc in 2-D, a sphere in 3-D), carried with velocity (1, …, 1) from
/// (0.3, …) to (0.7, …) in the unit box with the interface normals
/// `interface`; cell fractions from [`ball_fraction`].
pub fn ball<const D: usize>(n: usize, interface: InterfaceReconstruction) -> Result<Hydro<D>, Error> {
    let grid = HydroGrid::<D>::new([0.0; D], [1.0; D], [n; D], Geometry::Planar)?;
    let params = HydroParams { interface, ..Default::default() };
    let mut h =
        Hydro::new(grid, vec![ideal_gas(1.4), ideal_gas(1.4)], BoxBoundaries::all(BoxBoundary::Transmitting), params)?;
    let hx = 1.0 / n as f64;
    h.fill(|x, cell| {
        let f = ball_fraction(x.map(|v| v - 0.5 * hx), hx, [0.3; D], 0.15, ball_depth(D));
        cell[0] = CellFill { fraction: f, density: 10.0, energy: 1.0 / (0.4 * 10.0) };
        cell[1] = CellFill { fraction: 1.0 - f, density: 1.0, energy: 1.0 / 0.4 };
    })?;
    h.set_velocity(|_| [1.0; D])?;
    h.run_to(0.4)?;
    Ok(h)
}

/// Symmetric-difference L1 error of the ball's volume fraction against the
/// exact ball at (0.7, …) ([`ball_fraction`]), and the ball's volume found
/// more than two cells outside the exact ball.
pub fn ball_measures<const D: usize>(h: &Hydro<D>) -> (f64, f64) {
    let g = h.grid();
    let hx = g.spacing()[0];
    let cell_volume = hx.powi(D as i32);
    let (mut l1, mut stray) = (0.0, 0.0);
    for c in 0..g.num_cells() {
        let x0 = g.cell_centre(g.cell_multi(c).map(|v| v as isize));
        let exact = ball_fraction(x0.map(|v| v - 0.5 * hx), hx, [0.7; D], 0.15, ball_depth(D));
        let f = h.volume_fraction(0, c);
        l1 += (f - exact).abs() * cell_volume;
        let r = x0.iter().map(|v| (v - 0.7) * (v - 0.7)).sum::<f64>().sqrt();
        if r > 0.15 + 2.0 * hx {
            stray += f * cell_volume;
        }
    }
    (l1, stray)
}

/// The volume fraction of the ball $|\mathbf x - \mathbf c| < r$ in the cube
/// with lower corner `lo` and side `h`, by bisection: a box wholly inside or
/// outside the ball counts exactly, a cut box is split into $2^D$ halves down
/// to `depth` levels, where its centre decides. The interface crosses about
/// $c\,2^{(D-1)\,\mathrm{depth}}$ leaves of $2^{-D\,\mathrm{depth}}$ of the
/// cell each, so the error is at most about $c\,2^{-\mathrm{depth}}$ of the
/// cell volume and, the misclassifications having random signs, typically
/// far less.
fn ball_fraction<const D: usize>(lo: [f64; D], h: f64, centre: [f64; D], radius: f64, depth: u32) -> f64 {
    let r2 = radius * radius;
    let (mut near, mut far) = (0.0, 0.0);
    for d in 0..D {
        let a = lo[d] - centre[d];
        let b = a + h;
        let n = if a > 0.0 {
            a
        } else if b < 0.0 {
            b
        } else {
            0.0
        };
        near += n * n;
        far += a.abs().max(b.abs()).powi(2);
    }
    if far <= r2 {
        return 1.0;
    }
    if near >= r2 {
        return 0.0;
    }
    if depth == 0 {
        let d2: f64 = (0..D).map(|d| (lo[d] + 0.5 * h - centre[d]).powi(2)).sum();
        return if d2 < r2 { 1.0 } else { 0.0 };
    }
    let half = 0.5 * h;
    let children = 1usize << D;
    let sum: f64 = (0..children)
        .map(|b| {
            let l = std::array::from_fn(|d| lo[d] + if (b >> d) & 1 == 1 { half } else { 0.0 });
            ball_fraction(l, half, centre, radius, depth - 1)
        })
        .sum();
    sum / children as f64
}

/// A 2 mm flyer of `flyer` at `v` (m/s) onto a 4 mm target of `target` at
/// rest, on `n` cells over 6 mm, run for 0.4 µs (hydrodynamic: EOS only).
pub fn flyer(flyer: &MetalCard, target: &MetalCard, v: f64, n: usize) -> Result<Hydro<1>, Error> {
    let grid = HydroGrid::<1>::new([0.0], [6e-3], [n], Geometry::Planar)?;
    let phases =
        vec![Phase::material(Material::fluid(flyer.eos.clone())), Phase::material(Material::fluid(target.eos.clone()))];
    let mut h = Hydro::new(grid, phases, BoxBoundaries::all(BoxBoundary::Transmitting), HydroParams::default())?;
    h.fill(|x, cell| {
        if x[0] < 2e-3 {
            cell[0] = CellFill::full(flyer.eos.rho0, 0.0)
        } else {
            cell[1] = CellFill::full(target.eos.rho0, 0.0)
        }
    })?;
    h.set_velocity(|x| {
        [if x[0] < 2e-3 - 1e-12 {
            v
        } else if x[0] < 2e-3 + 1e-12 {
            0.5 * v
        } else {
            0.0
        }]
    })?;
    h.run_to(FLYER_TIME)?;
    Ok(h)
}

/// The time the flyer runs are measured at (s).
pub const FLYER_TIME: f64 = 0.4e-6;

/// The plateau pressure (mean over 10 cells half-way between the interface
/// at 2 mm and `x_shock_guess`) and the target shock position (the
/// outermost crossing of half the plateau, interpolated).
pub fn flyer_measures(h: &Hydro<1>, x_shock_guess: f64) -> (f64, f64) {
    let n = h.grid().cells()[0];
    let hx = h.grid().spacing()[0];
    let p = h.pressure();
    let mid = ((2e-3 + 0.5 * (x_shock_guess - 2e-3)) / hx) as usize;
    let plateau: f64 = (mid - 5..mid + 5).map(|c| p[c]).sum::<f64>() / 10.0;
    let half = 0.5 * plateau;
    for c in (1..n).rev() {
        if p[c - 1] >= half && p[c] < half {
            let t = (p[c - 1] - half) / (p[c - 1] - p[c]);
            return (plateau, (c as f64 - 0.5 + t) * hx);
        }
    }
    (plateau, f64::NAN)
}

/// Relative mass error of material `k` (what left through the boundary counted).
pub fn mass_error<const D: usize>(h: &Hydro<D>, k: usize) -> f64 {
    let (t0, t) = (h.initial_totals(), h.totals());
    (t.mass[k] + h.stats().mass_outflow[k] - t0.mass[k]) / t0.mass[k]
}

/// Relative total-energy error, the energy the kinetic-energy fix withheld and the void-closure energy counted.
pub fn energy_error<const D: usize>(h: &Hydro<D>) -> f64 {
    let (t0, t) = (h.initial_totals(), h.totals());
    (t.energy() - t0.energy() + h.stats().energy_fix_withheld - h.stats().void_closure_energy) / t0.energy()
}

/// Sod oblique to the grid: the interface x + y = 1 of the unit square,
/// transmitting faces, to t = 0.1; `n`² cells.
pub fn sod_oblique(n: usize) -> Result<Hydro<2>, Error> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [n; 2], Geometry::Planar)?;
    let mut h =
        Hydro::new(grid, vec![ideal_gas(1.4)], BoxBoundaries::all(BoxBoundary::Transmitting), HydroParams::default())?;
    h.fill_sampled(8, |x| if x[0] + x[1] < 1.0 { (0, 1.0, 2.5) } else { (0, 0.125, 2.0) })?;
    h.run_to(SOD_OBLIQUE_TIME)?;
    Ok(h)
}

/// The end time of [`sod_oblique`] (s): waves from the corners, where the
/// zero-gradient faces are not the planar solution, stay 0.2 from [0.2, 0.8]².
pub const SOD_OBLIQUE_TIME: f64 = 0.1;

/// L1 density error per unit area over [0.2, 0.8]² of [`sod_oblique`]
/// against the exact solution along $s = (x + y - 1)/\sqrt 2$.
pub fn sod_oblique_l1(h: &Hydro<2>) -> f64 {
    let exact = ExactRiemannSolver::new(1.4)
        .solve(RiemannState::new(1.0, 0.0, 1.0), RiemannState::new(0.125, 0.0, 0.1))
        .expect("Sod is solvable");
    let g = h.grid();
    let a = g.spacing()[0] * g.spacing()[1];
    let (mut l1, mut area) = (0.0, 0.0);
    for c in 0..g.num_cells() {
        let i = g.cell_multi(c);
        let x = g.cell_centre([i[0] as isize, i[1] as isize]);
        if x.iter().all(|v| (0.2..=0.8).contains(v)) {
            let s = (x[0] + x[1] - 1.0) / std::f64::consts::SQRT_2;
            l1 += (h.density(c) - exact.sample(s / SOD_OBLIQUE_TIME).density).abs() * a;
            area += a;
        }
    }
    l1 / area
}
