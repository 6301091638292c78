//! Smooth Euler studies of the DGSEM: the isentropic vortex (`euler-vortex`),
//! manufactured solutions (`euler-mms`), free-stream preservation
//! (`free-stream`) and the work–precision trade (`work-precision`).
//!
//! * Isentropic vortex (Shu 1997, NASA/CR-97-206253; the Trixi.jl vortex,
//!   here on $[-5, 5]^2$ with exact Dirichlet data to $t = 1$, which needs a
//!   quarter of the nodes of the periodic $[-10, 10]^2$ for the same
//!   resolution of the unit vortex core; the work–precision study uses the
//!   periodic original): $\rho_\infty = 1$, $\mathbf v_\infty = (1, 1)$, $p_\infty = 25$,
//!   strength $\varepsilon = 5$; with $\mathbf r = \mathbf x - \mathbf x_0 - \mathbf v_\infty t$,
//!   $\delta\mathbf v = \frac{\varepsilon}{2\pi}e^{(1 - r^2)/2}(-r_y, r_x)$,
//!   $\theta = p/\rho = \theta_\infty - \frac{(\gamma - 1)\varepsilon^2}{8\gamma\pi^2}e^{1 - r^2}$,
//!   $\rho = \rho_\infty(\theta/\theta_\infty)^{1/(\gamma-1)}$ (isentropic, radially balanced, so
//!   the exact solution is the translated initial state).
//! * Periodic manufactured solution (Trixi.jl's, in $D$ dimensions):
//!   $\rho = \rho v_d = 2 + 0.1\sin(\pi(\sum_d x_d - t))$, $\rho E = \rho^2$ on $[-1, 1]^D$.
//! * Dimensional supersonic manufactured solution in the form of Roy et al.
//!   (IJNMF 44 (2004) 599): $\phi = \phi_0 + \phi_x\sin(a_x\pi x/L) + \phi_y\cos(a_y\pi y/L)$,
//!   $L = 1$ m, with their supersonic magnitudes $\rho = (1, 0.15, -0.1)$ kg/m³,
//!   $u = (800, 50, -30)$, $v = (800, -75, 40)$ m/s, $p = (10^5, 0.2\cdot10^5, 0.5\cdot10^5)$ Pa
//!   (Mach ≈ 3) and wavenumbers $a$ of our choosing (1, 0.5; 1.5, 0.6; 0.5, 2/3; 2, 1 for
//!   ρ, u, v, p), steady, with Dirichlet data from the exact solution.
//!
//! Sources come from [`ManufacturedSource`] (forward-mode AD through the
//! Euler flux); time integration is Carpenter–Kennedy RK4(5) at Courant number
//! 0.5, reduced on finer levels by $(h/h_0)^{(N+1)/4 - 1}$ when $N + 1 > 4$ so
//! that the time error stays below the spatial error.

use super::MeshSpec;
use super::dg_scalar::{integrate_ck45, mean_element_size, reduced_dt};
use super::shock_capturing::{ViscosityModel, hartmann_from_state};
use kinspray::dg::shock_capturing::{
    ArtificialViscosity, Density, DensityTimesPressure, HennemannGassner, PerssonPeraire, SubcellBlending,
};
use kinspray::dg::{
    BoundaryConditions, Dg, DgError, DgParams, Dirichlet, FluxDifferencing, NodeSet, ViscousScheme, VolumeIntegral,
    WeakForm,
};
use kinspray::equations::{ConservationLaw, Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::UnstructuredMesh;
use kinspray::ode::LowStorageRk;
use kinspray::real::Real;
use kinspray::riemann::{Hllc, NumericalFlux, Ranocha};
use kinspray::verify::cases::{IsentropicVortex, PeriodicEulerMms, SupersonicMms};
use kinspray::verify::{ConvergenceResult, ExactSolution, ManufacturedSource};

/// Which smooth Euler case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EulerCase {
    /// The isentropic vortex to $t = 1$ on $[-5, 5]^2$ with exact Dirichlet
    /// data (use bounded meshes: the vortex is not negligible at this boundary).
    Vortex,
    /// The periodic manufactured solution to $t = 0.5$ on $[-1, 1]^D$.
    PeriodicMms,
    /// The supersonic SI manufactured solution to $t = 2$ ms on $[-1, 1]^2$ m.
    SupersonicMms,
}

impl EulerCase {
    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            EulerCase::Vortex => "isentropic-vortex",
            EulerCase::PeriodicMms => "periodic-mms",
            EulerCase::SupersonicMms => "supersonic-mms-si",
        }
    }
    fn scale(&self) -> f64 {
        if *self == EulerCase::Vortex { 5.0 } else { 1.0 }
    }
    fn t_end(&self) -> f64 {
        match self {
            EulerCase::Vortex => 1.0,
            EulerCase::PeriodicMms => 0.5,
            EulerCase::SupersonicMms => 2e-3,
        }
    }
}

/// The volume integral of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EulerForm {
    /// Weak form, HLLC surface flux.
    Weak,
    /// Weak form, HLLC surface flux, on Gauss–Legendre nodes.
    WeakGaussLegendre,
    /// Flux differencing with Ranocha's flux, HLLC surface flux.
    SplitRanocha,
    /// `SplitRanocha` blended with the HLLC subcell finite volume by the
    /// Hennemann et al. (2021) indicator on ρp (defaults): a smooth flow
    /// should not switch it on.
    Blended,
    /// The weak form with the Persson–Peraire artificial viscosity on ρ
    /// (defaults, BR1): a smooth flow should not switch it on either.
    Viscosity,
    /// The weak form with Hartmann's residual-based viscosity (defaults,
    /// BR1, scales from the initial state, the mesh's extent as the
    /// reference length): it is on everywhere, but vanishes as $h^{N+2-\beta}$.
    Hartmann,
}

impl EulerForm {
    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            EulerForm::Weak => "weak/HLLC",
            EulerForm::WeakGaussLegendre => "weak/HLLC on Gauss-Legendre nodes",
            EulerForm::SplitRanocha => "split-Ranocha/HLLC",
            EulerForm::Blended => "blend(split-Ranocha, FV-HLLC, HG rho*p)/HLLC",
            EulerForm::Viscosity => "weak/HLLC + AV(Persson-Peraire rho)",
            EulerForm::Hartmann => "weak/HLLC + AV(Hartmann residual)",
        }
    }
}

/// Runs one smooth case at `degree` on every level of `mesh` and returns L2
/// series of every conserved variable and the L∞ series of density; the
/// requirement is order ≥ N + 1 − 0.2 (L2) and N + 1 − 0.5 (L∞).
pub fn euler_convergence<const D: usize, const NV: usize>(
    case: EulerCase,
    form: EulerForm,
    degree: usize,
    mesh: &MeshSpec,
) -> Result<Vec<ConvergenceResult>, DgError>
where
    Euler<D>: ConservationLaw<D, NV>,
    PeriodicEulerMms: ExactSolution<D, NV>,
{
    let (mut h, mut dofs, mut l2, mut linf) = (Vec::new(), Vec::new(), vec![Vec::new(); NV], Vec::new());
    for level in 0..mesh.levels() {
        let s = case.scale();
        let m = mesh.build::<D>(level)?.map_vertices(|x| x.map(|v| v * s))?;
        let hk = mean_element_size(&m);
        let (n, e2, einf) = run_case::<D, NV>(case, form, &m, degree, hk, h.first().copied())?;
        h.push(hk);
        dofs.push(n);
        for k in 0..NV {
            l2[k].push(e2[k]);
        }
        linf.push(einf);
    }
    let study = match (case, form) {
        (_, EulerForm::WeakGaussLegendre) => "gauss-legendre",
        (EulerCase::Vortex, _) => "euler-vortex",
        _ => "euler-mms",
    };
    let form_name = form.name();
    let names = <Euler<D> as ConservationLaw<D, NV>>::variable_names(&Euler::new(IdealGas::AIR));
    let label = format!("{} {form_name}", case.name());
    let series = SmoothSeries { study, label: &label, dim: D, degree, mesh: mesh.name(), h, dofs };
    // The least-squares order over the finest three levels: coarser levels are
    // pre-asymptotic for the vortex and the supersonic case (reported, not fitted).
    Ok(series.results(&names, l2, linf, mesh.levels().saturating_sub(3)))
}

/// The convergence series of a smooth system: L2 of every conserved variable
/// and L∞ of density, on one mesh hierarchy.
pub(crate) struct SmoothSeries<'a> {
    pub(crate) study: &'a str,
    pub(crate) label: &'a str,
    pub(crate) dim: usize,
    pub(crate) degree: usize,
    pub(crate) mesh: &'static str,
    pub(crate) h: Vec<f64>,
    pub(crate) dofs: Vec<usize>,
}

impl SmoothSeries<'_> {
    /// Requirements: L2 ≥ N + 1 − 0.2; L∞(ρ) ≥ N + 1 − 0.5 on Cartesian
    /// meshes and, on non-affine (perturbed, Gmsh) hierarchies, at least N
    /// − 0.2, the sharp pointwise estimate of DG on general meshes (as in the
    /// advection study, `docs/theory/dgsem.md`). Fitted from level `fit_from`.
    pub(crate) fn results(
        self,
        names: &[&str],
        l2: Vec<Vec<f64>>,
        linf: Vec<f64>,
        fit_from: usize,
    ) -> Vec<ConvergenceResult> {
        let p = (self.degree + 1) as f64;
        let result = |norm: String, e: Vec<f64>, expected: f64, min: f64| {
            ConvergenceResult::new(
                self.study,
                self.label,
                self.dim,
                self.degree,
                self.mesh,
                &norm,
                self.h.clone(),
                self.dofs.clone(),
                e,
                expected,
                min,
            )
            .with_fit_from(fit_from)
        };
        let mut out: Vec<ConvergenceResult> =
            l2.into_iter().zip(names).map(|(e, name)| result(format!("L2({name})"), e, p, p - 0.2)).collect();
        let affine = matches!(self.mesh, "cartesian" | "bounded-cartesian");
        let (linf_expected, linf_min) = if affine { (p, p - 0.5) } else { (p - 1.0, p - 1.2) };
        out.push(result("Linf(density)".into(), linf, linf_expected, linf_min));
        out
    }
}

fn run_case<const D: usize, const NV: usize>(
    case: EulerCase,
    form: EulerForm,
    mesh: &UnstructuredMesh<D>,
    degree: usize,
    h: f64,
    h0: Option<f64>,
) -> Result<(usize, [f64; NV], f64), DgError>
where
    Euler<D>: ConservationLaw<D, NV>,
    PeriodicEulerMms: ExactSolution<D, NV>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let nodes = if form == EulerForm::WeakGaussLegendre { NodeSet::GaussLegendre } else { NodeSet::GaussLobatto };
    let params = DgParams { degree, nodes, ..Default::default() };
    macro_rules! go {
        ($sol:expr, $source:expr) => {
            match form {
                EulerForm::Weak | EulerForm::WeakGaussLegendre | EulerForm::Viscosity | EulerForm::Hartmann => {
                    run_with(
                        mesh,
                        law,
                        Hllc::default(),
                        WeakForm,
                        $sol,
                        (
                            $source,
                            match form {
                                EulerForm::Viscosity => Some(ViscosityModel::PerssonPeraire),
                                EulerForm::Hartmann => Some(ViscosityModel::Hartmann),
                                _ => None,
                            },
                        ),
                        params,
                        case.t_end(),
                        h,
                        h0,
                    )
                }
                EulerForm::Blended => run_with(
                    mesh,
                    law,
                    Hllc::default(),
                    SubcellBlending::new(
                        FluxDifferencing(Ranocha),
                        Hllc::default(),
                        HennemannGassner::new(DensityTimesPressure),
                    ),
                    $sol,
                    ($source, None),
                    params,
                    case.t_end(),
                    h,
                    h0,
                ),
                EulerForm::SplitRanocha => run_with(
                    mesh,
                    law,
                    Hllc::default(),
                    FluxDifferencing(Ranocha),
                    $sol,
                    ($source, None),
                    params,
                    case.t_end(),
                    h,
                    h0,
                ),
            }
        };
    }
    match case {
        EulerCase::PeriodicMms => go!(PeriodicEulerMms, true),
        EulerCase::Vortex | EulerCase::SupersonicMms => {
            // Both are 2-D; other dimensions are a caller error.
            if D != 2 {
                return Err(DgError::InvalidParameter {
                    field: "case",
                    reason: format!("{} is 2-D only", case.name()),
                });
            }
            let any = AnyDim::<D, NV>(case);
            go!(any, case == EulerCase::SupersonicMms)
        }
    }
}

/// The 2-D cases behind a `D`-generic face (only `D = 2, NV = 4` is ever built).
#[derive(Clone, Copy, Debug)]
struct AnyDim<const D: usize, const NV: usize>(EulerCase);

impl<const D: usize, const NV: usize> ExactSolution<D, NV> for AnyDim<D, NV> {
    fn eval<T: Real>(&self, x: &[T; D], t: T) -> [T; NV] {
        let x2 = [x[0], x[1.min(D - 1)]];
        let u = match self.0 {
            EulerCase::Vortex => IsentropicVortex::standard().eval(&x2, t),
            _ => SupersonicMms { law: Euler::new(IdealGas::AIR) }.eval(&x2, t),
        };
        std::array::from_fn(|k| u[k.min(3)])
    }
}

#[allow(clippy::too_many_arguments)]
fn run_with<const D: usize, const NV: usize, F, V, S>(
    mesh: &UnstructuredMesh<D>,
    law: Euler<D>,
    flux: F,
    volume: V,
    sol: S,
    (with_source, viscosity): (bool, Option<ViscosityModel>),
    params: DgParams,
    t_end: f64,
    h: f64,
    h0: Option<f64>,
) -> Result<(usize, [f64; NV], f64), DgError>
where
    Euler<D>: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, Euler<D>>,
    V: VolumeIntegral<D, NV, Euler<D>>,
    S: ExactSolution<D, NV> + Clone + 'static,
{
    let bc_sol = sol.clone();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || {
        let s = bc_sol.clone();
        Dirichlet(move |x: &[f64; D], t: f64| s.at(x, t))
    });
    let degree = params.degree;
    let mut dg = Dg::new(mesh, law, flux, volume, bcs.clone(), params)?;
    let u0 = dg.project(|x| sol.at(x, 0.0));
    match viscosity {
        Some(ViscosityModel::PerssonPeraire) => {
            let term =
                ArtificialViscosity::new(dg.space(), law, PerssonPeraire::new(Density), ViscousScheme::Br1, bcs)?;
            dg = dg.with_operator(term);
        }
        Some(ViscosityModel::Hartmann) => {
            let x = dg.space().node_coordinates();
            let extent = (0..D)
                .map(|d| {
                    let (lo, hi) =
                        x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[d]), b.max(p[d])));
                    hi - lo
                })
                .fold(0.0, f64::max);
            let sensor = hartmann_from_state(&law, &u0, extent)?;
            let term = ArtificialViscosity::new(dg.space(), law, sensor, ViscousScheme::Br1, bcs)?;
            dg = dg.with_operator(term);
        }
        None => {}
    }
    if with_source {
        dg = dg.with_source(ManufacturedSource { law, solution: sol.clone() });
    }
    let dt = reduced_dt(dg.max_dt(&u0, 0.0, 0.5)?, degree, h, h0);
    let y = integrate_ck45(&mut dg, &u0, t_end, dt)?;
    let (u, _) = y.as_chunks::<NV>();
    let e = dg.space().errors(u, t_end, |x, t| sol.at(x, t))?;
    Ok((dg.n_nodes(), std::array::from_fn(|k| e.l2[k]), e.linf[0]))
}

/// Free-stream preservation: the largest $|d\mathbf u/dt|$ of a constant
/// supersonic SI state ($\rho = 1.2$ kg/m³, $\mathbf v = (300, -150, 90)$ m/s,
/// $p = 10^5$ Pa; Dirichlet data on every boundary) on `mesh` at `degree`,
/// weak and split (Ranocha) form with HLLC on Gauss–Lobatto nodes and the
/// weak form on Gauss–Legendre nodes (the largest of the three), relative to the flux-divergence
/// scale $(|\mathbf v| + a)\max_k|u_k|/h$. Round-off (≈ 1e-14) if the
/// discretisation preserves a free stream.
pub fn euler_free_stream_residual<const D: usize, const NV: usize>(
    mesh: &UnstructuredMesh<D>,
    degree: usize,
) -> Result<f64, DgError>
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let v = [300.0, -150.0, 90.0];
    let state: [f64; NV] =
        law.conservative(&Primitive { density: 1.2, velocity: std::array::from_fn(|d| v[d]), pressure: 1e5 });
    let bcs = || BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(move |_: &[f64; D], _| state));
    let params = DgParams { degree, ..Default::default() };
    let h = mean_element_size(mesh) / (degree + 1) as f64;
    let speed = v[..D].iter().map(|x| x * x).sum::<f64>().sqrt() + (1.4f64 * 1e5 / 1.2).sqrt();
    let scale = speed * state.iter().fold(0.0f64, |m, x| m.max(x.abs())) / h;
    let worst = |du: &[[f64; NV]]| du.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut weak = Dg::new(mesh, law, Hllc::default(), WeakForm, bcs(), params)?;
    let u = weak.project(|_| state);
    let mut du = vec![[0.0; NV]; u.len()];
    weak.rhs(&u, 0.0, &mut du)?;
    let mut w = worst(&du);
    let mut split = Dg::new(mesh, law, Hllc::default(), FluxDifferencing(Ranocha), bcs(), params)?;
    split.rhs(&u, 0.0, &mut du)?;
    w = w.max(worst(&du));
    // Gauss-Legendre nodes, weak form: face states and normals interpolated.
    let gl = DgParams { nodes: NodeSet::GaussLegendre, ..params };
    let mut weak_gl = Dg::new(mesh, law, Hllc::default(), WeakForm, bcs(), gl)?;
    let u = weak_gl.project(|_| state);
    weak_gl.rhs(&u, 0.0, &mut du)?;
    w = w.max(worst(&du));
    Ok(w / scale)
}

/// Time integrators of the work–precision study.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum EulerRk {
    /// Carpenter–Kennedy 2N-storage RK4(5) (five stages).
    CarpenterKennedy45,
    /// SSPRK(3,3).
    Ssprk33,
    /// Classical RK4.
    Rk4,
}

/// Surface fluxes of the work–precision study.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum VortexFlux {
    /// HLLC.
    Hllc,
    /// Rusanov.
    Rusanov,
    /// Roe.
    Roe,
}

/// One point of the vortex work–precision study.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EulerWorkPoint {
    /// The collocation nodes.
    pub nodes: NodeSet,
    /// Degree.
    pub degree: usize,
    /// Elements per direction.
    pub cells: usize,
    /// Time integrator.
    pub rk: EulerRk,
    /// Surface flux.
    pub flux: VortexFlux,
    /// Nodes.
    pub dofs: usize,
    /// L2 error of density at $t = 2$.
    pub error: f64,
    /// Wall time of the integration (s).
    pub wall_time: f64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// Runs the isentropic vortex (weak form on `nodes`, periodic Cartesian
/// mesh with `cells`² elements, Courant number 0.5) and measures error and
/// wall time; `None` if the run is unstable.
pub fn vortex_work_point(
    nodes: NodeSet,
    degree: usize,
    cells: usize,
    rk: EulerRk,
    flux: VortexFlux,
) -> Option<EulerWorkPoint> {
    use kinspray::mesh::CartesianMesh;
    use kinspray::ode::{ButcherTableau, ExplicitRungeKutta};
    use kinspray::riemann::{Roe, Rusanov};
    let mesh = CartesianMesh::<2>::cube(-10.0, 10.0, cells, true).build().ok()?;
    let sol = IsentropicVortex::standard();
    let law = sol.law;
    let t_end = 2.0;
    macro_rules! go {
        ($flux:expr) => {{
            let mut dg = Dg::new(
                &mesh,
                law,
                $flux,
                WeakForm,
                BoundaryConditions::new(),
                DgParams { degree, nodes, ..Default::default() },
            )
            .ok()?;
            let u0 = dg.project(|x| sol.at(x, 0.0));
            let dt = dg.max_dt(&u0, 0.0, 0.5).ok()?;
            let mut y: Vec<f64> = u0.as_flattened().to_vec();
            let start = std::time::Instant::now();
            let ode = &mut dg;
            let stats = match rk {
                EulerRk::CarpenterKennedy45 => {
                    LowStorageRk::carpenter_kennedy_rk45(y.len()).integrate(ode, &mut y, 0.0, t_end, dt, None)
                }
                EulerRk::Ssprk33 | EulerRk::Rk4 => {
                    let tableau = if rk == EulerRk::Rk4 { ButcherTableau::rk4() } else { ButcherTableau::ssprk33() };
                    ExplicitRungeKutta::new(tableau, y.len()).integrate(ode, &mut y, 0.0, t_end, dt, None)
                }
            }
            .ok()?;
            let wall_time = start.elapsed().as_secs_f64();
            let (u, _) = y.as_chunks::<4>();
            let error = dg.space().errors(u, t_end, |x, t| sol.at(x, t)).ok()?.l2[0];
            error.is_finite().then_some(EulerWorkPoint {
                nodes,
                degree,
                cells,
                rk,
                flux,
                dofs: dg.n_nodes(),
                error,
                wall_time,
                rhs_evaluations: stats.rhs_evaluations,
            })
        }};
    }
    match flux {
        VortexFlux::Hllc => go!(Hllc::default()),
        VortexFlux::Rusanov => go!(Rusanov),
        VortexFlux::Roe => go!(Roe::default()),
    }
}

/// For each error level $10^{-k}$ ($k = 1 \dots 8$), the fastest point reaching it.
pub fn fastest_per_error(points: &[EulerWorkPoint]) -> Vec<(f64, Option<&EulerWorkPoint>)> {
    (1..=8)
        .map(|k| {
            let target = 10f64.powi(-k);
            let best = points
                .iter()
                .filter(|p| p.error <= target)
                .min_by(|a, b| a.wall_time.partial_cmp(&b.wall_time).unwrap_or(std::cmp::Ordering::Equal));
            (target, best)
        })
        .collect()
}
