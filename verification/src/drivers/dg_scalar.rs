//! DGSEM convergence for scalar laws: linear advection (exact solution) and
//! Burgers' equation (manufactured solution with AD source terms).

use kinspray::dg::{
    BoundaryConditions, Dg, DgError, DgParams, Dirichlet, FluxDifferencing, NodeSet, VolumeIntegral, WeakForm,
};
use kinspray::equations::{Burgers, ConservationLaw, LinearAdvection};
use kinspray::mesh::{CartesianMesh, UnstructuredMesh, read_gmsh};
use kinspray::ode::{LowStorageRk, OdeSystem};
use kinspray::riemann::{BurgersEntropyConservative, NumericalFlux, Rusanov, Upwind};
use kinspray::verify::{AdvectedSine, ConvergenceResult, ExactSolution, ManufacturedSource, ProductSine};
use std::f64::consts::PI;
use std::path::PathBuf;

/// Which meshes a study runs on.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshSpec {
    /// Periodic Cartesian meshes of $[-1, 1]^D$ with the given cells per direction.
    Cartesian(Vec<usize>),
    /// A bounded Cartesian mesh of $[-1, 1]^D$ with `cells` per direction whose
    /// interior vertices are randomly perturbed by `amplitude` × the local edge
    /// length (seeded), then refined uniformly `levels - 1` times.
    Perturbed {
        /// Cells per direction of the coarsest mesh.
        cells: usize,
        /// Number of levels.
        levels: usize,
        /// Perturbation amplitude (fraction of the edge length).
        amplitude: f64,
        /// Random seed.
        seed: u64,
    },
    /// A Gmsh file of $[-1, 1]^2$ (any boundary tags), refined uniformly
    /// `levels - 1` times.
    Gmsh {
        /// The coarsest mesh.
        path: PathBuf,
        /// Number of levels.
        levels: usize,
    },
    /// Bounded Cartesian meshes of $[-1, 1]^D$ perturbed *independently at
    /// every level* (not a hierarchy): elements stay far from affine, and
    /// collocated LGL DGSEM converges at about order $N$ (documented, not the
    /// design order).
    PerturbedPerLevel {
        /// Cells per direction, per level.
        cells: Vec<usize>,
        /// Perturbation amplitude (fraction of the edge length).
        amplitude: f64,
        /// Random seed.
        seed: u64,
    },
    /// Bounded Cartesian meshes of $[-1, 1]^D$ with every vertex moved by the
    /// smooth map $x_d \mapsto x_d + a \prod_k \sin(\pi x_k)$.
    SmoothlyDistorted {
        /// Cells per direction, per level.
        cells: Vec<usize>,
        /// Distortion amplitude (m).
        amplitude: f64,
    },
}

impl MeshSpec {
    /// Short name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            MeshSpec::Cartesian(_) => "cartesian",
            MeshSpec::Perturbed { amplitude, .. } if *amplitude == 0.0 => "bounded-cartesian",
            MeshSpec::Perturbed { .. } => "perturbed+refined",
            MeshSpec::Gmsh { .. } => "gmsh+refined",
            MeshSpec::PerturbedPerLevel { .. } => "perturbed-per-level",
            MeshSpec::SmoothlyDistorted { .. } => "smooth-distorted",
        }
    }

    pub(crate) fn levels(&self) -> usize {
        match self {
            MeshSpec::Cartesian(c)
            | MeshSpec::PerturbedPerLevel { cells: c, .. }
            | MeshSpec::SmoothlyDistorted { cells: c, .. } => c.len(),
            MeshSpec::Perturbed { levels, .. } | MeshSpec::Gmsh { levels, .. } => *levels,
        }
    }

    pub(crate) fn build<const D: usize>(&self, level: usize) -> Result<UnstructuredMesh<D>, DgError> {
        let refine = |mut m: UnstructuredMesh<D>| -> Result<UnstructuredMesh<D>, DgError> {
            for _ in 0..level {
                m = m.refine_uniform()?;
            }
            Ok(m)
        };
        Ok(match self {
            MeshSpec::Cartesian(c) => CartesianMesh::<D>::cube(-1.0, 1.0, c[level], true).build()?,
            MeshSpec::Perturbed { cells, amplitude, seed, .. } => {
                let mut m = CartesianMesh::<D>::cube(-1.0, 1.0, *cells, false).build()?;
                m.perturb(*amplitude, *seed)?;
                refine(m)?
            }
            MeshSpec::Gmsh { path, .. } => refine(read_gmsh::<D>(path)?)?,
            MeshSpec::PerturbedPerLevel { cells, amplitude, seed } => {
                let mut m = CartesianMesh::<D>::cube(-1.0, 1.0, cells[level], false).build()?;
                m.perturb(*amplitude, *seed)?;
                m
            }
            MeshSpec::SmoothlyDistorted { cells, amplitude } => {
                let m = CartesianMesh::<D>::cube(-1.0, 1.0, cells[level], false).build()?;
                m.map_vertices(|x| {
                    let bump: f64 = x.iter().map(|&v| (PI * v).sin()).product();
                    x.map(|v| v + amplitude * bump)
                })?
            }
        })
    }
}

/// The scalar test cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarCase {
    /// Linear advection of a product of sines, upwind flux, weak form.
    Advection,
    /// The same on Gauss–Legendre nodes.
    AdvectionGaussLegendre,
    /// Burgers' equation, manufactured solution with AD source, Rusanov flux, weak form.
    BurgersWeak,
    /// The same with the entropy-conservative flux-differencing volume integral.
    BurgersSplit,
}

impl ScalarCase {
    /// Case name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            ScalarCase::Advection => "advection-upwind-weak",
            ScalarCase::AdvectionGaussLegendre => "advection-upwind-weak-gauss-legendre",
            ScalarCase::BurgersWeak => "burgers-mms-rusanov-weak",
            ScalarCase::BurgersSplit => "burgers-mms-rusanov-split-ec",
        }
    }
}

const FINAL_TIME: f64 = 0.5;
const CFL: f64 = 0.8;

fn velocity<const D: usize>() -> [f64; D] {
    std::array::from_fn(|d| [1.0, 0.5, 0.25][d])
}

/// Runs one scalar case at degree `degree` on every level of `mesh` and
/// returns the convergence series in the L1, L2 and L∞ norms.
///
/// The time step is the CFL step at Courant number 0.8, reduced on finer
/// levels by $(h/h_0)^{(N+1)/4 - 1}$ when $N + 1 > 4$ so that the fourth-order
/// time error (Carpenter–Kennedy RK4(5)) converges at the spatial order.
pub fn scalar_convergence<const D: usize>(
    case: ScalarCase,
    degree: usize,
    mesh: &MeshSpec,
) -> Result<Vec<ConvergenceResult>, DgError> {
    let mut h = Vec::new();
    let mut dofs = Vec::new();
    let mut errs = [Vec::new(), Vec::new(), Vec::new()];
    for level in 0..mesh.levels() {
        let m = mesh.build::<D>(level)?;
        let hk = mean_element_size(&m);
        let e = match case {
            ScalarCase::Advection | ScalarCase::AdvectionGaussLegendre => {
                let a = velocity::<D>();
                let sol = AdvectedSine { velocity: a, mean: 1.0, amplitude: 0.5, wavenumber: PI };
                let nodes = if case == ScalarCase::Advection { NodeSet::GaussLobatto } else { NodeSet::GaussLegendre };
                let params = DgParams { degree, nodes, ..Default::default() };
                run(&m, LinearAdvection::new(a), Upwind, WeakForm, sol, false, params, hk, h.first().copied())?
            }
            ScalarCase::BurgersWeak | ScalarCase::BurgersSplit => {
                let lgl = DgParams { degree, ..Default::default() };
                let sol = ProductSine { mean: 2.0, amplitude: 0.5, wavenumber: PI, frequency: 1.0 };
                if case == ScalarCase::BurgersWeak {
                    run(&m, Burgers::<D>::new(), Rusanov, WeakForm, sol, true, lgl, hk, h.first().copied())?
                } else {
                    let v = FluxDifferencing(BurgersEntropyConservative);
                    run(&m, Burgers::<D>::new(), Rusanov, v, sol, true, lgl, hk, h.first().copied())?
                }
            }
        };
        h.push(hk);
        dofs.push(e.0);
        for k in 0..3 {
            errs[k].push(e.1[k]);
        }
    }
    let study = match case {
        ScalarCase::Advection => "advection",
        ScalarCase::AdvectionGaussLegendre => "gauss-legendre",
        _ => "burgers-mms",
    };
    let p = (degree + 1) as f64;
    let fit_from = match mesh {
        MeshSpec::Gmsh { levels, .. } => levels.saturating_sub(3),
        _ => 0,
    };
    Ok(["L1", "L2", "Linf"]
        .iter()
        .zip(errs)
        .map(|(norm, e)| {
            let r = ConvergenceResult::new(
                study,
                case.name(),
                D,
                degree,
                mesh.name(),
                norm,
                h.clone(),
                dofs.clone(),
                e,
                p,
                0.0,
            )
            .with_fit_from(fit_from);
            expectation(r, mesh, p)
        })
        .collect())
}

/// The order each norm must reach.
///
/// Design order $N + 1$ in L1 and L2 (margin 0.2), L∞ with margin 0.5. On
/// generic unstructured (Gmsh) meshes, faces nearly parallel to the
/// characteristics persist under refinement, and the sharp L2 estimate of
/// upwind DG is $N + 1/2$ (Johnson & Pitkäranta 1986; Peterson 1991): L2 is
/// held to that, L∞ to $N$, L1 keeps the design order.
fn expectation(r: ConvergenceResult, mesh: &MeshSpec, p: f64) -> ConvergenceResult {
    let generic = matches!(mesh, MeshSpec::Gmsh { .. });
    match (r.norm.as_str(), generic) {
        ("L2", true) => r.with_expectation(
            p - 0.5,
            p - 0.7,
            "generic unstructured mesh: sharp L2 estimate N+1/2 (Johnson-Pitkaranta 1986, Peterson 1991)",
        ),
        ("Linf", true) => r.with_expectation(
            p - 1.0,
            p - 1.2,
            "generic unstructured mesh: error concentrates near flow-aligned faces",
        ),
        ("Linf", false) => r.with_expectation(p, p - 0.5, ""),
        _ => r.with_expectation(p, p - 0.2, ""),
    }
}

/// The CFL step `dt`, reduced on finer levels by $(h/h_0)^{(N+1)/4 - 1}$ when
/// $N + 1 > 4$, so that the fourth-order time error stays below the spatial error.
/// $(|\Omega|/n_e)^{1/D}$: the mean element size of a mesh.
pub(crate) fn mean_element_size<const D: usize>(m: &UnstructuredMesh<D>) -> f64 {
    let volume: f64 = (0..m.n_elements()).map(|e| m.map_jacobian(e, [0.0; D]) * 2f64.powi(D as i32)).sum();
    (volume / m.n_elements() as f64).powf(1.0 / D as f64)
}

pub(crate) fn reduced_dt(dt: f64, degree: usize, h: f64, h0: Option<f64>) -> f64 {
    let p1 = (degree + 1) as f64;
    match h0 {
        Some(h0) if p1 > 4.0 => dt * (h / h0).powf(p1 / 4.0 - 1.0),
        _ => dt,
    }
}

/// Integrates `u0` to `t_end` with Carpenter–Kennedy RK4(5) steps of at most
/// `dt`; a DG error inside a stage comes back as itself.
pub(crate) fn integrate_ck45<const NV: usize, S: OdeSystem>(
    system: &mut S,
    u0: &[[f64; NV]],
    t_end: f64,
    dt: f64,
) -> Result<Vec<f64>, DgError> {
    let mut y: Vec<f64> = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
    rk.integrate(system, &mut y, 0.0, t_end, dt, None).map_err(|e| match e {
        kinspray::ode::OdeError::Rhs { source, .. } => match source.downcast::<DgError>() {
            Ok(d) => *d,
            Err(other) => DgError::InvalidParameter { field: "time integration", reason: other.to_string() },
        },
        other => DgError::InvalidParameter { field: "time integration", reason: other.to_string() },
    })?;
    Ok(y)
}

/// Runs to [`FINAL_TIME`]; returns (nodes, [L1, L2, L∞] errors).
#[allow(clippy::type_complexity)]
fn run<const D: usize, L, F, V, S>(
    mesh: &UnstructuredMesh<D>,
    law: L,
    flux: F,
    volume: V,
    sol: S,
    with_source: bool,
    params: DgParams,
    h: f64,
    h0: Option<f64>,
) -> Result<(usize, [f64; 3]), DgError>
where
    L: ConservationLaw<D, 1> + 'static,
    F: NumericalFlux<D, 1, L>,
    V: VolumeIntegral<D, 1, L>,
    S: ExactSolution<D, 1> + Clone + 'static,
{
    let bc_sol = sol.clone();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || {
        let s = bc_sol.clone();
        Dirichlet(move |x: &[f64; D], t: f64| s.at(x, t))
    });
    let degree = params.degree;
    let mut dg = Dg::new(mesh, law.clone(), flux, volume, bcs, params)?;
    if with_source {
        dg = dg.with_source(ManufacturedSource { law, solution: sol.clone() });
    }
    let u0 = dg.project(|x| sol.at(x, 0.0));
    let dt = reduced_dt(dg.max_dt(&u0, 0.0, CFL)?, degree, h, h0);
    let y = integrate_ck45(&mut dg, &u0, FINAL_TIME, dt)?;
    let (u, _) = y.as_chunks::<1>();
    let e = dg.space().errors(u, FINAL_TIME, |x, t| sol.at(x, t))?;
    Ok((dg.n_nodes(), [e.l1[0], e.l2[0], e.linf[0]]))
}

/// Largest $|d\mathbf u/dt|$ for a constant state (linear advection and
/// Burgers, weak and split form) on `mesh` at `degree`: zero up to round-off
/// if the discretisation preserves a free stream.
pub fn free_stream_residual<const D: usize>(mesh: &UnstructuredMesh<D>, degree: usize) -> Result<f64, DgError> {
    let params = DgParams { degree, ..Default::default() };
    let c = 1.7;
    let bcs = || BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(move |_: &[f64; D], _| [c]));
    let max_abs = |du: &[[f64; 1]]| du.iter().fold(0.0f64, |w, v| w.max(v[0].abs()));
    let mut a = Dg::new(mesh, LinearAdvection::new(velocity::<D>()), Upwind, WeakForm, bcs(), params)?;
    let u = a.project(|_| [c]);
    let mut du = vec![[0.0]; u.len()];
    a.rhs(&u, 0.0, &mut du)?;
    let mut worst = max_abs(&du);
    let mut b = Dg::new(mesh, Burgers::<D>::new(), Rusanov, WeakForm, bcs(), params)?;
    b.rhs(&u, 0.0, &mut du)?;
    worst = worst.max(max_abs(&du));
    let mut s =
        Dg::new(mesh, Burgers::<D>::new(), Rusanov, FluxDifferencing(BurgersEntropyConservative), bcs(), params)?;
    s.rhs(&u, 0.0, &mut du)?;
    worst = worst.max(max_abs(&du));
    Ok(worst)
}
