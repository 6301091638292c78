//! PyFR's two-dimensional Euler vortex, kinspray's side of issue #12's peer
//! comparison.
//!
//! PyFR's example `euler_vortex_2d` (PyFR 3.x `examples/`, and the
//! PyFR-Test-Cases `2d-euler-vortex`): doubly periodic $[-10, 10]^2$,
//! $\gamma = 1.4$, $S = 13.5$, $M = 0.4$, $R = 1.5$,
//! $f = (1 - x^2 - y^2)/(2R^2)$,
//! $\rho = (1 - S^2M^2(\gamma-1)e^{2f}/(8\pi^2))^{1/(\gamma-1)}$,
//! $u = S y e^f/(2\pi R)$, $v = 1 - S x e^f/(2\pi R)$, $p = \rho^\gamma/(\gamma M^2)$
//! (dimensionless, read as SI). The vortex is isentropic and radially
//! balanced, so it travels unchanged at $(0, 1)$: after one period $t = 20$
//! the exact field is the initial one. The error is the un-normalised $L^2$
//! norm of density over the domain, $\sqrt{\int(\rho - \rho_{exact})^2\,dA}$,
//! as in the issue.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, NodeSet, Parallelism, WeakForm};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::ode::LowStorageRk;
use kinspray::riemann::Rusanov;
use std::f64::consts::PI;

/// Vortex strength $S$ (PyFR's example).
pub const PYFR_VORTEX_STRENGTH: f64 = 13.5;
/// Mach number $M$ (PyFR's example).
pub const PYFR_VORTEX_MACH: f64 = 0.4;
/// Radius $R$ (PyFR's example).
pub const PYFR_VORTEX_RADIUS: f64 = 1.5;
/// One period: the vortex crosses the 20-long domain at unit speed.
pub const PYFR_VORTEX_PERIOD: f64 = 20.0;

/// The exact conservative state at `x` and time `t` (the initial field
/// moved by $(0, t)$, periodic in $y$).
pub fn pyfr_vortex_state(law: &Euler<2>, x: &[f64; 2], t: f64) -> [f64; 4] {
    let (s, m, r) = (PYFR_VORTEX_STRENGTH, PYFR_VORTEX_MACH, PYFR_VORTEX_RADIUS);
    let g = law.gamma();
    let (xx, yy) = (x[0], (x[1] - t + 10.0).rem_euclid(20.0) - 10.0);
    let f = (1.0 - xx * xx - yy * yy) / (2.0 * r * r);
    let rho = (1.0 - s * s * m * m * (g - 1.0) * (2.0 * f).exp() / (8.0 * PI * PI)).powf(1.0 / (g - 1.0));
    let w = Primitive {
        density: rho,
        velocity: [s * yy * f.exp() / (2.0 * PI * r), 1.0 - s * xx * f.exp() / (2.0 * PI * r)],
        pressure: rho.powf(g) / (g * m * m),
    };
    law.conservative(&w)
}

/// One run of the vortex.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PyfrVortexRun {
    /// The collocation nodes.
    pub nodes: NodeSet,
    /// Degree.
    pub degree: usize,
    /// Elements per direction.
    pub cells: usize,
    /// Threads of the rayon pool.
    pub threads: usize,
    /// Nodes.
    pub dofs: usize,
    /// End time.
    pub t_end: f64,
    /// $\sqrt{\int(\rho - \rho_{exact})^2 dA}$ at the end time.
    pub error: f64,
    /// Wall time of the time integration (s), set-up and error excluded.
    pub wall_time: f64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// Runs the vortex on `cells`² elements of degree `degree` to `t_end`:
/// DGSEM on `nodes`, weak form, Rusanov flux (PyFR's example's Riemann
/// solver), Carpenter–Kennedy RK4(5) at Courant number 0.5, on a rayon pool
/// of `threads` threads.
pub fn pyfr_vortex_run(
    nodes: NodeSet,
    degree: usize,
    cells: usize,
    t_end: f64,
    threads: usize,
) -> Result<PyfrVortexRun, String> {
    if threads == 0 || cells == 0 || !(t_end.is_finite() && t_end > 0.0) {
        return Err(format!(
            "threads ({threads}) and cells ({cells}) must be at least 1 and t_end ({t_end}) positive and finite"
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())?;
    let mesh = CartesianMesh::<2>::cube(-10.0, 10.0, cells, true).build().map_err(|e| e.to_string())?;
    let law = Euler::<2>::new(IdealGas::AIR);
    let params = DgParams { degree, parallelism: Parallelism::Rayon, nodes };
    let mut dg: Dg<2, 4, Euler<2>, Rusanov, WeakForm> =
        Dg::new(&mesh, law, Rusanov, WeakForm, BoundaryConditions::new(), params).map_err(|e| e.to_string())?;
    let u0 = dg.project(|x| pyfr_vortex_state(&law, x, 0.0));
    let dt = dg.max_dt(&u0, 0.0, 0.5).map_err(|e| e.to_string())?;
    let mut y: Vec<f64> = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
    let start = std::time::Instant::now();
    let stats = pool.install(|| rk.integrate(&mut dg, &mut y, 0.0, t_end, dt, None)).map_err(|e| e.to_string())?;
    let wall_time = start.elapsed().as_secs_f64();
    let (u, _) = y.as_chunks::<4>();
    let error = dg.space().errors(u, t_end, |x, t| pyfr_vortex_state(&law, x, t)).map_err(|e| e.to_string())?.l2[0];
    if !error.is_finite() {
        return Err(format!("N = {degree}, {cells}^2: non-finite error"));
    }
    Ok(PyfrVortexRun {
        nodes,
        degree,
        cells,
        threads,
        dofs: dg.n_nodes(),
        t_end,
        error,
        wall_time,
        rhs_evaluations: stats.rhs_evaluations,
    })
}
