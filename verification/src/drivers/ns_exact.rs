//! The exact viscous flows of the `ns-exact` study:
//!
//! * **Couette flow with viscous heating** between an isothermal wall at rest
//!   ($y = 0$, $T_0$) and an adiabatic wall moving at $U$ ($y = H$), constant
//!   $\mu$ and Pr: $u = Uy/H$, $T = T_0 + (\mathrm{Pr}\,U^2/c_p)(\eta - \eta^2/2)$,
//!   $p$ uniform (`navier-stokes-and-shock-capturing.md` §3.1);
//! * **plane Poiseuille flow** driven by a body force $f$ between isothermal
//!   walls at $y = \pm H/2$: $u = (f/(2\mu))(H^2/4 - y^2)$,
//!   $T = T_0 + (\mathrm{Pr}\,u_\text{max}^2/(3c_p))(1 - (2y/H)^4)$ (§3.2);
//!
//! both marched from rest (at the exact density and $p_0$: the closed channel
//! keeps its mass, which sets the pressure level) to their discrete steady states
//! (local steps, SSP-RK3, residual drop 1e-10) and compared with the exact
//! profiles: $H = 0.1$ mm, $U = 50$ m/s, $p_0 = 1000$ Pa, $T_0 = 300$ K,
//! $\mu = 1.8\cdot10^{-5}$ Pa s, Pr = 0.72 (Re = ρUH/μ ≈ 3); and
//!
//! * **Becker's viscous shock** (Becker 1922; the explicit Pr = 3/4 case of
//!   Trixi.jl's elixir, §3.3), γ = 5/3, $\mu_L = (4/3)\mu = 0.225$,
//!   $\rho_0 = v_s = 1$, $M = \sqrt3$: with $y = x - v_s t$ and
//!   $\chi = 2e^{y/(2l)}$, $l = 2\gamma\mu_L/((\gamma+1)\rho_0v_s)$,
//!   $w = 1 + (1 - \sqrt{1 + 2\chi^2})/(2\chi^2)$, $\rho = \rho_0/w$,
//!   $u = v_s(1 - w)$, $p = (p_0/w)(1 + \tfrac12(\gamma-1)M^2(1 - w^2))$,
//!   travelling on $[-2, 2]$ to $t = 0.5$ with Dirichlet data from the exact
//!   profile (Carpenter–Kennedy RK4(5) at half the stable step).
//!
//! Where the exact flow is in the space (Couette for N ≥ 2, Poiseuille for
//! N ≥ 4) the discrete steady state is exact to round-off (the tests in
//! `tests/dg/navier_stokes.rs` check that); the study reports the degrees
//! below, where the error must converge at N + 1 (at order N for BR1 at odd
//! N on the channel flows, see [`ns_exact_convergence`]).

use super::dg_scalar::integrate_ck45;
use super::euler_smooth::SmoothSeries;
use kinspray::dg::boundary_conditions::NoSlipWall;
use kinspray::dg::steady::{SteadyParams, SteadyStop, steady_state};
use kinspray::dg::{
    BoundaryConditions, DgError, DgParams, DgSpace, Dirichlet, HyperbolicOperator, ParabolicOperator, Parallelism,
    Semidiscretization, ViscousScheme, WeakForm,
};
use kinspray::equations::{Euler, NavierStokes, Primitive};
use kinspray::gas::{ConstantViscosity, IdealGas};
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::Hllc;
use kinspray::verify::ConvergenceResult;

/// Channel height (m).
pub const CHANNEL_HEIGHT: f64 = 1e-4;
/// Wall or peak velocity (m/s).
pub const CHANNEL_VELOCITY: f64 = 50.0;
const T0: f64 = 300.0;
const P0: f64 = 1000.0;
const MU: f64 = 1.8e-5;
const PR: f64 = 0.72;
/// Poiseuille's body force $f = 8\mu U/H^2$ (N/m³), so $u_\text{max} = U$.
const F_BODY: f64 = 8.0 * MU * CHANNEL_VELOCITY / (CHANNEL_HEIGHT * CHANNEL_HEIGHT);

/// An exact channel profile.
type ChannelProfile = fn(&[f64; 2]) -> [f64; 4];

/// One flow's errors over the resolutions.
struct Errors {
    h: Vec<f64>,
    dim: usize,
    names: Vec<&'static str>,
    /// L2 per variable, then per level.
    l2: Vec<Vec<f64>>,
    /// L∞(ρ) per level.
    linf: Vec<f64>,
}

/// An exact flow of the study.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExactFlow {
    /// Couette flow with viscous heating.
    Couette,
    /// Plane Poiseuille flow.
    Poiseuille,
    /// Becker's viscous shock.
    Becker,
}

impl ExactFlow {
    /// The case name in the study's rows.
    pub fn name(self) -> &'static str {
        match self {
            ExactFlow::Couette => "couette",
            ExactFlow::Poiseuille => "poiseuille",
            ExactFlow::Becker => "becker",
        }
    }
}

fn state(rho: f64, v: [f64; 2], p: f64) -> [f64; 4] {
    Euler::<2>::new(IdealGas::AIR).conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

/// The exact Couette state at `x`.
pub fn couette(x: &[f64; 2]) -> [f64; 4] {
    let gas = IdealGas::AIR;
    let eta = x[1] / CHANNEL_HEIGHT;
    let t = T0 + PR * CHANNEL_VELOCITY * CHANNEL_VELOCITY / gas.cp() * (eta - 0.5 * eta * eta);
    state(P0 / (gas.gas_constant() * t), [CHANNEL_VELOCITY * eta, 0.0], P0)
}

/// The exact Poiseuille state at `x` (walls at $y = \pm H/2$).
pub fn poiseuille(x: &[f64; 2]) -> [f64; 4] {
    let gas = IdealGas::AIR;
    let h = CHANNEL_HEIGHT;
    let s = 2.0 * x[1] / h;
    let u = F_BODY / (2.0 * MU) * (0.25 * h * h - x[1] * x[1]);
    let t = T0 + PR * CHANNEL_VELOCITY * CHANNEL_VELOCITY / (3.0 * gas.cp()) * (1.0 - s.powi(4));
    state(P0 / (gas.gas_constant() * t), [u, 0.0], P0)
}

/// Becker's profile at `x`, `t` (see the module documentation), SI units with
/// R = 287.05 J/(kg K) (the profile does not depend on R).
pub fn becker(x: &[f64; 1], t: f64) -> [f64; 3] {
    let (gamma, l, p0, m2) = (5.0 / 3.0, 0.28125, 0.2, 3.0);
    let y = x[0] - t;
    let chi = 2.0 * (y / (2.0 * l)).exp();
    let w = if chi > 1e-6 {
        1.0 + (1.0 - (1.0 + 2.0 * chi * chi).sqrt()) / (2.0 * chi * chi)
    } else {
        0.5 + 0.25 * chi * chi
    };
    let rho = 1.0 / w;
    let u = 1.0 - w;
    let p = p0 / w * (1.0 + 0.5 * (gamma - 1.0) * m2 * (1.0 - w * w));
    [rho, rho * u, p / (gamma - 1.0) + 0.5 * rho * u * u]
}

/// The gas of Becker's shock (γ = 5/3).
pub fn becker_gas() -> IdealGas {
    IdealGas::new(5.0 / 3.0, 287.05).expect("valid constants")
}

/// The Becker shock's L2 errors (every variable) and L∞(ρ) at `t = 0.5` on
/// `cells` elements of degree `degree`.
pub fn becker_errors(degree: usize, scheme: ViscousScheme, cells: usize) -> Result<([f64; 3], f64), DgError> {
    let gas = becker_gas();
    let m = CartesianMesh::<1>::new([-2.0], [2.0], [cells], [false]).build()?;
    let space = DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() })?;
    let ns = NavierStokes::<1, _>::new(gas, 0.75, ConstantViscosity(0.75 * 0.225))
        .map_err(|e| DgError::InvalidParameter { field: "gas", reason: e.to_string() })?;
    let bcs = BoundaryConditions::new().with_all(m.boundary_tags(), || Dirichlet(becker));
    let hyp = HyperbolicOperator::new(&space, *ns.euler(), Hllc::default(), WeakForm, bcs.clone())?;
    let par = ParabolicOperator::new(&space, ns, scheme, bcs)?;
    let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(par);
    let u0 = semi.project(|x| becker(x, 0.0));
    let dt = semi.max_dt(&u0, 0.0, 0.5)?;
    let y = integrate_ck45(&mut semi, &u0, 0.5, dt)?;
    let (u, _) = y.as_chunks::<3>();
    let e = semi.space().errors(u, 0.5, becker)?;
    Ok(([e.l2[0], e.l2[1], e.l2[2]], e.linf[0]))
}

/// Becker's shock with the artificial viscosity `model` added (defaults,
/// BR1, the exact profile as boundary data; Hartmann's scales from the
/// initial state and the domain length 4 as $\ell$) on `cells` elements
/// of degree `degree`, run as [`becker_errors`]: the largest ratio of the
/// artificial to the physical kinematic viscosity, $\max_i \varepsilon_i
/// \rho_i/\mu$, over the initial and the final state, and the L2 errors at
/// $t = 0.5$.
pub fn becker_viscosity_ratio(
    degree: usize,
    cells: usize,
    model: super::ViscosityModel,
) -> Result<(f64, [f64; 3]), DgError> {
    use kinspray::dg::shock_capturing::{ArtificialViscosity, Density, PerssonPeraire, ViscositySensor};
    let gas = becker_gas();
    let mu = 0.75 * 0.225;
    let m = CartesianMesh::<1>::new([-2.0], [2.0], [cells], [false]).build()?;
    let space = DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() })?;
    let ns = NavierStokes::<1, _>::new(gas, 0.75, ConstantViscosity(mu))
        .map_err(|e| DgError::InvalidParameter { field: "gas", reason: e.to_string() })?;
    let bcs = BoundaryConditions::new().with_all(m.boundary_tags(), || Dirichlet(becker));
    let hyp = HyperbolicOperator::new(&space, *ns.euler(), Hllc::default(), WeakForm, bcs.clone())?;
    let par = ParabolicOperator::new(&space, ns, ViscousScheme::Br1, bcs.clone())?;
    let u0 = space.project(|x| becker(x, 0.0));
    let semi = Semidiscretization::from_operator(space.clone(), hyp).with_operator(par);
    fn run<
        S: ViscositySensor<1, 3, kinspray::equations::Euler<1>> + 'static,
        H: kinspray::dg::SpatialOperator<1, 3>,
    >(
        semi: Semidiscretization<1, 3, H>,
        term: impl Fn() -> Result<ArtificialViscosity<1, 3, kinspray::equations::Euler<1>, S>, DgError>,
        u0: &[[f64; 3]],
        mu: f64,
    ) -> Result<(f64, [f64; 3]), DgError> {
        let (probe, space) = (term()?, semi.space().clone());
        let mut semi = semi.with_operator(term()?);
        let ratio = |u: &[[f64; 3]]| -> Result<f64, DgError> {
            let f = probe.fields(&space, u, 0.0)?;
            Ok(f.viscosity.iter().zip(u).map(|(e, s)| e * s[0] / mu).fold(0.0, f64::max))
        };
        let dt = semi.max_dt(u0, 0.0, 0.5)?;
        let y = integrate_ck45(&mut semi, u0, 0.5, dt)?;
        let (u, _) = y.as_chunks::<3>();
        let e = semi.space().errors(u, 0.5, becker)?;
        Ok((ratio(u0)?.max(ratio(u)?), [e.l2[0], e.l2[1], e.l2[2]]))
    }
    let euler = *ns.euler();
    match model {
        super::ViscosityModel::PerssonPeraire => run(
            semi,
            || ArtificialViscosity::new(&space, euler, PerssonPeraire::new(Density), ViscousScheme::Br1, bcs.clone()),
            &u0,
            mu,
        ),
        super::ViscosityModel::Hartmann => {
            let sensor = super::hartmann_from_state(&euler, &u0, 4.0)?;
            let term = || ArtificialViscosity::new(&space, euler, sensor.clone(), ViscousScheme::Br1, bcs.clone());
            run(semi, term, &u0, mu)
        }
    }
}

/// The channel flow's discrete steady state on `cells` elements across the
/// channel (two along it, periodic) at `degree`: L2 errors of every variable
/// and L∞(ρ) against the exact profile.
pub fn channel_errors(
    flow: ExactFlow,
    degree: usize,
    scheme: ViscousScheme,
    cells: usize,
) -> Result<([f64; 4], f64), DgError> {
    let h = CHANNEL_HEIGHT;
    let (lo, hi, exact): (f64, f64, ChannelProfile) = match flow {
        ExactFlow::Couette => (0.0, h, couette),
        ExactFlow::Poiseuille => (-0.5 * h, 0.5 * h, poiseuille),
        ExactFlow::Becker => {
            return Err(DgError::InvalidParameter { field: "flow", reason: "Becker is not a channel flow".into() });
        }
    };
    let m = CartesianMesh::<2>::new([0.0, lo], [2.0 * h, hi], [2, cells], [true, false]).build()?;
    let space = DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() })?;
    let ns = NavierStokes::<2, _>::new(IdealGas::AIR, PR, ConstantViscosity(MU))
        .map_err(|e| DgError::InvalidParameter { field: "gas", reason: e.to_string() })?;
    let euler = *ns.euler();
    let iso = NoSlipWall::isothermal(euler, T0)?;
    let bcs = match flow {
        ExactFlow::Couette => BoundaryConditions::new()
            .with("y-", iso)
            .with("y+", NoSlipWall::adiabatic(euler).moving([CHANNEL_VELOCITY, 0.0])?),
        _ => BoundaryConditions::new().with("y-", iso).with("y+", iso),
    };
    let mut hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs.clone())?;
    if flow == ExactFlow::Poiseuille {
        // The body force and its work.
        hyp = hyp.with_source(|u: &[f64; 4], _: &[f64; 2], _: f64| [0.0, F_BODY, 0.0, F_BODY * u[1] / u[0]]);
    }
    let par = ParabolicOperator::new(&space, ns, scheme, bcs)?;
    let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(par);
    // At rest at the exact density: the channel is closed (periodic along it,
    // walls across), so the start fixes the mass, and with it the pressure
    // level of the steady state.
    let mut u = semi.project(|x| state(exact(x)[0], [0.0, 0.0], P0));
    let params = SteadyParams { tolerance: 1e-10, max_iterations: 2_000_000, ..SteadyParams::default() };
    let stats = steady_state(&mut semi, &mut u, 0.0, &params)?;
    if stats.stop != SteadyStop::Converged {
        return Err(DgError::InvalidParameter {
            field: "steady state",
            reason: format!("{:?} after {} iterations (drop {:e})", stats.stop, stats.iterations, stats.final_drop),
        });
    }
    let e = semi.space().errors(&u, 0.0, |x, _| exact(x))?;
    Ok(([e.l2[0], e.l2[1], e.l2[2], e.l2[3]], e.linf[0]))
}

/// The convergence series of `flow` at `degree` with `scheme` on the
/// resolutions `cells` (elements across the channel, or along the Becker
/// domain): L2 of every conserved variable and L∞(ρ), least-squares order
/// over the finest three, required N + 1 − 0.2 (L2) and N + 1 − 0.5 (L∞).
pub fn ns_exact_convergence(
    flow: ExactFlow,
    degree: usize,
    scheme: ViscousScheme,
    cells: &[usize],
) -> Result<Vec<ConvergenceResult>, DgError> {
    let label = format!("{} {scheme}", flow.name());
    let Errors { h, dim, names, l2, linf } = match flow {
        ExactFlow::Becker => {
            let mut l2 = vec![Vec::new(); 3];
            let mut linf = Vec::new();
            for &n in cells {
                let (e, inf) = becker_errors(degree, scheme, n)?;
                (0..3).for_each(|k| l2[k].push(e[k]));
                linf.push(inf);
            }
            Errors {
                h: cells.iter().map(|&n| 4.0 / n as f64).collect(),
                dim: 1,
                names: vec!["rho", "rho_u", "rho_e"],
                l2,
                linf,
            }
        }
        _ => {
            let mut l2 = vec![Vec::new(); 4];
            let mut linf = Vec::new();
            for &n in cells {
                let (e, inf) = channel_errors(flow, degree, scheme, n)?;
                (0..4).for_each(|k| l2[k].push(e[k]));
                linf.push(inf);
            }
            let h = cells.iter().map(|&n| CHANNEL_HEIGHT / n as f64).collect();
            Errors { h, dim: 2, names: vec!["rho", "rho_u", "rho_v", "rho_e"], l2, linf }
        }
    };
    // rho_v is zero in both channel flows: its error is round-off, not a series.
    let keep: Vec<usize> = (0..names.len()).filter(|&k| !(dim == 2 && k == 2)).collect();
    let names: Vec<&str> = keep.iter().map(|&k| names[k]).collect();
    let l2: Vec<Vec<f64>> = keep.iter().map(|&k| l2[k].clone()).collect();
    let dofs = cells.iter().map(|&n| n * (degree + 1).pow(dim as u32)).collect();
    let series = SmoothSeries { study: "ns-exact", label: &label, dim, degree, mesh: "cartesian", h, dofs };
    let fit_from = cells.len().saturating_sub(3);
    // BR1 at odd degrees converges at order N for diffusion (the
    // `tests/dg/parabolic.rs` measurement; Kirby & Karniadakis 2005,
    // recalled): the diffusion-dominated channel flows show it, Becker's
    // shock (convection and diffusion in balance) keeps N + 1 and its requirement.
    let odd_br1 = scheme == ViscousScheme::Br1 && degree % 2 == 1 && flow != ExactFlow::Becker;
    let n = degree as f64;
    Ok(series
        .results(&names, l2, linf, fit_from)
        .into_iter()
        .map(|r| {
            let r = r.with_tag("scheme", scheme.to_string()).with_tag("case_kind", flow.name());
            if !odd_br1 {
                r
            } else if r.norm.starts_with("Linf") {
                r.with_expectation(n, n - 0.5, "BR1 at odd N: order N")
            } else {
                r.with_expectation(n, n - 0.2, "BR1 at odd N: order N")
            }
        })
        .collect())
}
