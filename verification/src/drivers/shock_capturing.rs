//! The 1-D part of the `shock-capturing` study: DG of degree $N \ge 1$ with
//! each shock-capturing scheme on the shock tubes of [`shock_tube_cases`]
//! (Sod, Lax, Toro 1–5, Leblanc), against the exact solution.
//!
//! Schemes ([`CaptureScheme`]):
//! * `weak`: the plain weak form (no capturing), HLLC surface flux, the baseline;
//! * `split`: flux differencing with Ranocha's entropy-conservative flux, HLLC;
//! * `blend`: `split` blended with the HLLC subcell finite volume by the
//!   Hennemann et al. (2021) indicator on ρp (α_max = 0.5, α_min = 0.001, smoothing);
//! * `blend-zs`: `blend` with Rusanov surface and subcell fluxes and the
//!   Zhang–Shu limiter (the positivity-preserving variant);
//! * `weak-zs`: the weak form with the Rusanov flux and the Zhang–Shu limiter;
//! * `av`: the weak form, HLLC, with the Persson–Peraire artificial
//!   viscosity on ρ (defaults of [`PerssonPeraire`], BR1);
//! * `av-zs`: `av` with the Rusanov flux and the Zhang–Shu limiter;
//! * `av-hr`: the weak form, HLLC, with Hartmann's residual-based viscosity
//!   ([`HartmannResidual`], defaults, BR1), its scales from the initial
//!   state ([`hartmann_from_state`]) and the domain length as $\ell$.
//!
//! The limited schemes use Rusanov because its dissipation speed is the
//! nodal $|v| + c$ of `max_dt`, for which the Zhang–Shu mean-positivity
//! condition is Courant number $1/N$
//! ([`ZhangShuLimiter::courant_number`]); HLL-type fluxes need $1/(2N)$ in
//! their own bounding speeds.
//!
//! Boundaries: the exact solution as Dirichlet data at both ends. A
//! zero-gradient ("transmissive") end is no boundary condition at a
//! supersonic inflow: with the Rusanov flux, whose dissipation reaches
//! upstream, the inflow state drifts and a rarefaction runs into the domain
//! (seen on a Mach 3 shock and on Shu–Osher before this choice).
//!
//! Time integration: SSP RK3 (Shu–Osher form,
//! the stage limiter after every stage) at Courant number
//! $\min(0.4, 0.9/N)$ in the units of `max_dt` for every scheme, so the
//! condition holds with a 10 % margin for the stages' wave speeds and the
//! schemes are compared at the same steps. The bound must hold for the wave
//! speeds of every stage, while the step is sized from the state at its
//! start; a limited scheme whose stage goes bad (the limiter reports an
//! inadmissible mean, or a stage state is inadmissible) retries the step from
//! its start at half the step, at most [`MAX_HALVINGS`] times (counted in
//! `retries`). The unlimited schemes get no retries: their failures are the
//! oscillations the capturing is for. Errors: L1 norms of density, velocity and
//! pressure by the LGL quadrature of the nodal errors at the final time;
//! overshoot: the largest nodal density outside the exact solution's range,
//! relative to that range; positivity: minimum nodal density and pressure
//! over every step. A run that produces an inadmissible state stops with the
//! DG error (time, element, node, state) as its failure.

use kinspray::dg::shock_capturing::{
    ArtificialViscosity, Density, DensityTimesPressure, HartmannResidual, HennemannGassner, PerssonPeraire,
    SubcellBlending, ViscositySensor, ZhangShuLimiter,
};
use kinspray::dg::{
    BoundaryConditions, Dg, DgError, DgParams, DgSpace, Dirichlet, FluxDifferencing, Semidiscretization,
    SpatialOperator, ViscousScheme, VolumeIntegral, WeakForm,
};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::ode::{ButcherTableau, ExplicitRungeKutta, OdeSystem};
use kinspray::riemann::{ExactRiemannSolver, Hllc, NumericalFlux, Ranocha, RiemannState, Rusanov};
use kinspray::verify::cases::ShockTube;
use serde::Serialize;
use std::sync::Arc;

/// A shock-capturing scheme of the study.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum CaptureScheme {
    /// The weak form, no capturing.
    Weak,
    /// Entropy-conservative flux differencing, no capturing.
    Split,
    /// `Split` blended with the subcell finite volume (Hennemann et al. 2021).
    Blend,
    /// `Blend` with the Zhang–Shu limiter.
    BlendZhangShu,
    /// The weak form with the Zhang–Shu limiter.
    WeakZhangShu,
    /// The weak form with the Persson–Peraire artificial viscosity.
    Viscosity,
    /// `Viscosity` with the Zhang–Shu limiter.
    ViscosityZhangShu,
    /// The weak form with Hartmann's residual-based artificial viscosity.
    Hartmann,
}

/// The artificial viscosity of a scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViscosityModel {
    /// [`PerssonPeraire`] on ρ, defaults.
    PerssonPeraire,
    /// [`HartmannResidual`], defaults, scales from the initial state ([`hartmann_from_state`]).
    Hartmann,
}

/// Hartmann's viscosity (defaults) with the reference scales of the state
/// `u`: $q = (\rho_r, \rho_r c_r, \dots, \rho_r c_r^2)$ with $\rho_r$ the
/// largest density and $c_r$ the largest $|\mathbf v| + c$ over the nodes,
/// and the reference length `length` (m, the domain's extent).
pub fn hartmann_from_state<const D: usize, const NV: usize>(
    law: &Euler<D>,
    u: &[[f64; NV]],
    length: f64,
) -> Result<HartmannResidual<NV>, DgError>
where
    Euler<D>: kinspray::equations::ConservationLaw<D, NV>,
{
    let (mut rho, mut c) = (0.0f64, 0.0f64);
    for s in u {
        let p = law.pressure(s);
        let speed = (1..=D).map(|d| s[d] * s[d]).sum::<f64>().sqrt() / s[0] + (law.gamma() * p / s[0]).sqrt();
        if !(speed.is_finite() && s[0] > 0.0) {
            let reason = format!("state {s:?} has no finite density and sound speed for the scales");
            return Err(DgError::InvalidParameter { field: "u", reason });
        }
        (rho, c) = (rho.max(s[0]), c.max(speed));
    }
    HartmannResidual::new(
        length,
        std::array::from_fn(|i| {
            rho * c.powi(if i == 0 {
                0
            } else if i + 1 == NV {
                2
            } else {
                1
            })
        }),
    )
}

impl CaptureScheme {
    /// Every scheme.
    pub const ALL: [CaptureScheme; 8] = [
        CaptureScheme::Weak,
        CaptureScheme::Split,
        CaptureScheme::Blend,
        CaptureScheme::BlendZhangShu,
        CaptureScheme::WeakZhangShu,
        CaptureScheme::Viscosity,
        CaptureScheme::ViscosityZhangShu,
        CaptureScheme::Hartmann,
    ];

    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            CaptureScheme::Weak => "weak",
            CaptureScheme::Split => "split",
            CaptureScheme::Blend => "blend",
            CaptureScheme::BlendZhangShu => "blend-zs",
            CaptureScheme::WeakZhangShu => "weak-zs",
            CaptureScheme::Viscosity => "av",
            CaptureScheme::ViscosityZhangShu => "av-zs",
            CaptureScheme::Hartmann => "av-hr",
        }
    }

    /// Whether the scheme claims positivity: the Zhang–Shu limiter on a
    /// purely hyperbolic scheme, whose element means its condition covers.
    pub fn claims_positivity(&self) -> bool {
        // `av-zs` does not: the viscous face fluxes change the element means,
        // outside the Zhang–Shu mean condition, and it fails Toro 3 at N = 2, 4.
        matches!(self, CaptureScheme::BlendZhangShu | CaptureScheme::WeakZhangShu)
    }
}

/// One run: the study's JSON row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CapturedTubeRun {
    /// Case name.
    pub case: &'static str,
    /// Scheme name.
    pub scheme: &'static str,
    /// Polynomial degree.
    pub degree: usize,
    /// Elements.
    pub elements: usize,
    /// Degrees of freedom per variable, elements × (N + 1).
    pub dofs: usize,
    /// L1 error of density.
    pub l1_density: f64,
    /// L1 error of velocity.
    pub l1_velocity: f64,
    /// L1 error of pressure.
    pub l1_pressure: f64,
    /// Largest nodal density outside the exact range, relative to the range.
    pub overshoot: f64,
    /// Minimum nodal density over the run.
    pub min_density: f64,
    /// Minimum nodal pressure over the run.
    pub min_pressure: f64,
    /// Time steps.
    pub steps: usize,
    /// Elements with α > 0 at the final time (blending schemes).
    pub flagged_elements: usize,
    /// Steps retried at half the step (limited schemes only; see [`MAX_HALVINGS`]).
    pub retries: usize,
    /// Wall time of the run (s, one thread), set by [`run_captured_tube`].
    pub wall_time: f64,
    /// Why the run stopped early (`None` if it reached the final time).
    pub failure: Option<String>,
}

/// The extreme Riemann problems of issue #14 (γ = 1.4, domain [0, 1],
/// the exact solution imposed at both ends), each against the exact solution:
/// * `mach-50`: a single right-moving Mach 50 shock into (ρ, v, p) = (1, 0, 1)
///   from x = 0.2 (left state from the Rankine–Hugoniot relations: ρ = 5.98802,
///   v = 49.2762, p = 2916.50; shock speed 50·√1.4 = 59.1608), to t = 0.5/59.1608;
/// * `density-1e8`: (1, 0, 1) | (1e-8, 0, 1e-8) at x = 0.5, to t = 0.07: the
///   expansion into a near vacuum (density and pressure ratio 1e8);
/// * `pressure-1e10`: (1, 0, 1) | (1, 0, 1e-10) at x = 0.5, to t = 0.1: a blast
///   wave with pressure ratio 1e10 (Toro 3 has 1e5).
pub fn extreme_cases() -> Vec<ShockTube> {
    let g: f64 = 1.4;
    let m: f64 = 50.0;
    let speed = m * g.sqrt();
    let rho = (g + 1.0) * m * m / ((g - 1.0) * m * m + 2.0);
    let p = 1.0 + 2.0 * g / (g + 1.0) * (m * m - 1.0);
    let v = speed * (1.0 - 1.0 / rho);
    let c = |name, left, right, x0, t_end| ShockTube { name, gamma: g, left, right, x0, domain: (0.0, 1.0), t_end };
    vec![
        c("mach-50", (rho, v, p), (1.0, 0.0, 1.0), 0.2, 0.5 / speed),
        c("density-1e8", (1.0, 0.0, 1.0), (1e-8, 0.0, 1e-8), 0.5, 0.07),
        c("pressure-1e10", (1.0, 0.0, 1.0), (1.0, 0.0, 1e-10), 0.5, 0.1),
    ]
}

/// How often a limited scheme may halve one step before the run fails.
pub const MAX_HALVINGS: usize = 10;

/// One SSP RK step of at most `dt` from `(t, u)`; with `retry`, a step that
/// fails (an inadmissible stage mean or state) is retried from its start
/// (kept in `start`) at half the step, at most [`MAX_HALVINGS`] times, each
/// counted in `retries`. Returns the step taken.
pub(crate) fn limited_step<S: OdeSystem, const NV: usize>(
    rk: &mut ExplicitRungeKutta,
    sys: &mut S,
    t: f64,
    (u, start): (&mut [[f64; NV]], &mut [[f64; NV]]),
    mut dt: f64,
    retry: bool,
    retries: &mut usize,
) -> Result<f64, String> {
    start.copy_from_slice(u);
    let mut halvings = 0;
    loop {
        match rk.step(sys, t, u.as_flattened_mut(), dt, None) {
            Ok(()) => return Ok(dt),
            Err(_) if retry && halvings < MAX_HALVINGS => {
                u.copy_from_slice(start);
                dt *= 0.5;
                halvings += 1;
                *retries += 1;
            }
            Err(e) => return Err(e.to_string()),
        }
    }
}

/// Marches `u` from `t = 0` to `t_end` with SSP RK3 steps of `courant` times
/// `max_dt`, each a [`limited_step`] with retries (counted in `retries`);
/// `after_step` sees every accepted state. Returns the number of steps; a
/// march that would need more than `max_steps` fails naming the time, the
/// end time and the next step.
#[allow(clippy::too_many_arguments)]
pub(crate) fn march_limited<const D: usize, const NV: usize, H: SpatialOperator<D, NV>>(
    dg: &mut Semidiscretization<D, NV, H>,
    u: &mut [[f64; NV]],
    t_end: f64,
    courant: f64,
    max_steps: usize,
    retries: &mut usize,
    mut after_step: impl FnMut(&[[f64; NV]]),
) -> Result<usize, String> {
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), u.len() * NV);
    let (mut t, mut steps) = (0.0, 0);
    let mut start = u.to_vec();
    while t_end - t > 1e-12 * t_end.max(1.0) {
        let dt = (courant * dg.max_dt(u, t, 1.0).map_err(|e| e.to_string())?).min(t_end - t);
        if steps >= max_steps {
            return Err(format!(
                "step budget of {max_steps} steps exhausted at t = {t:.6e} of {t_end:.6e} (next step {dt:.3e})"
            ));
        }
        t += limited_step(&mut rk, dg, t, (u, &mut start), dt, true, retries)?;
        steps += 1;
        after_step(u);
    }
    Ok(steps)
}

/// [`march_limited`] to `t_end` at `courant` in at most `max_steps` steps
/// that lowers `bounds` to the smallest nodal density and `pressure` of
/// every accepted state (kept when the march fails).
pub(crate) fn march_bounded<const D: usize, const NV: usize, H: SpatialOperator<D, NV>>(
    dg: &mut Semidiscretization<D, NV, H>,
    u: &mut [[f64; NV]],
    (t_end, courant, max_steps): (f64, f64, usize),
    retries: &mut usize,
    bounds: &mut (f64, f64),
    pressure: impl Fn(&[f64; NV]) -> f64,
) -> Result<usize, String> {
    march_limited(dg, u, t_end, courant, max_steps, retries, |u| {
        for c in u {
            bounds.0 = bounds.0.min(c[0]);
            bounds.1 = bounds.1.min(pressure(c));
        }
    })
}

impl CapturedTubeRun {
    /// A run not yet made: `dofs / (degree + 1)` elements, errors NaN, bounds at infinity.
    pub fn blank(case: &'static str, scheme: CaptureScheme, degree: usize, dofs: usize) -> Self {
        let elements = (dofs / (degree + 1)).max(1);
        Self {
            case,
            scheme: scheme.name(),
            degree,
            elements,
            dofs: elements * (degree + 1),
            l1_density: f64::NAN,
            l1_velocity: f64::NAN,
            l1_pressure: f64::NAN,
            overshoot: f64::NAN,
            min_density: f64::INFINITY,
            min_pressure: f64::INFINITY,
            steps: 0,
            flagged_elements: 0,
            retries: 0,
            wall_time: f64::NAN,
            failure: None,
        }
    }
}

/// The Courant number of every scheme at degree `degree`: $\min(0.4, 0.9/N)$.
pub fn capture_courant(degree: usize) -> f64 {
    0.4f64.min(0.9 * ZhangShuLimiter::<1>::courant_number(degree))
}

/// Runs `case` with `scheme` at `degree` on `dofs / (degree + 1)` elements.
pub fn run_captured_tube(case: &ShockTube, scheme: CaptureScheme, degree: usize, dofs: usize) -> CapturedTubeRun {
    let mut run = CapturedTubeRun::blank(case.name, scheme, degree, dofs);
    let start = std::time::Instant::now();
    let r = integrate(case, scheme, &mut run);
    run.wall_time = start.elapsed().as_secs_f64();
    if let Err(e) = r {
        run.failure = Some(e);
    }
    run
}

/// The primitive state $(\rho, v, p)$ at `(x, t)`.
pub(crate) type PrimitiveAt = Arc<dyn Fn(f64, f64) -> (f64, f64, f64) + Send + Sync>;

/// A 1-D Euler initial-boundary-value problem: γ, domain, final time, the
/// initial primitive state $(\rho, v, p)(x)$ and the boundary data
/// $(\rho, v, p)(x, t)$ imposed at both ends (Dirichlet: the exact solution
/// for a Riemann problem, so no boundary treatment enters the error).
pub(crate) struct Problem<'a> {
    pub(crate) gamma: f64,
    pub(crate) domain: (f64, f64),
    pub(crate) t_end: f64,
    pub(crate) init: &'a dyn Fn(f64) -> (f64, f64, f64),
    pub(crate) boundary: PrimitiveAt,
}

/// [`evolve`] with `scheme`'s fluxes, volume integral and limiter.
pub(crate) fn evolve_scheme(
    problem: &Problem<'_>,
    scheme: CaptureScheme,
    run: &mut CapturedTubeRun,
) -> Result<(DgSpace<1>, Vec<[f64; 3]>, f64), String> {
    let hg = || HennemannGassner::new(DensityTimesPressure);
    let split = FluxDifferencing(Ranocha);
    let (pp, hr) = (Some(ViscosityModel::PerssonPeraire), Some(ViscosityModel::Hartmann));
    match scheme {
        CaptureScheme::Weak => evolve(problem, Hllc::default(), WeakForm, false, None, run),
        CaptureScheme::Split => evolve(problem, Hllc::default(), split, false, None, run),
        CaptureScheme::Blend => {
            evolve(problem, Hllc::default(), SubcellBlending::new(split, Hllc::default(), hg()), false, None, run)
        }
        CaptureScheme::BlendZhangShu => {
            evolve(problem, Rusanov, SubcellBlending::new(split, Rusanov, hg()), true, None, run)
        }
        CaptureScheme::WeakZhangShu => evolve(problem, Rusanov, WeakForm, true, None, run),
        CaptureScheme::Viscosity => evolve(problem, Hllc::default(), WeakForm, false, pp, run),
        CaptureScheme::ViscosityZhangShu => evolve(problem, Rusanov, WeakForm, true, pp, run),
        CaptureScheme::Hartmann => evolve(problem, Hllc::default(), WeakForm, false, hr, run),
    }
}

/// Runs `problem` on `run.elements` elements at `run.degree` (its boundary
/// data imposed as Dirichlet states at both ends, SSP RK3 at [`capture_courant`], [`limited_step`] with retries when
/// `zhang_shu`, the artificial viscosity `viscosity` added), recording steps, retries, positivity and the flagged
/// elements (α > 0, or ε > 0 with the viscosity) in `run`; the space, the
/// final state and the final time.
pub(crate) fn evolve<F: NumericalFlux<1, 3, Euler<1>>, V: VolumeIntegral<1, 3, Euler<1>>>(
    problem: &Problem<'_>,
    surface: F,
    volume: V,
    zhang_shu: bool,
    viscosity: Option<ViscosityModel>,
    run: &mut CapturedTubeRun,
) -> Result<(DgSpace<1>, Vec<[f64; 3]>, f64), String> {
    let gas = IdealGas::new(problem.gamma, kinspray::gas::R_AIR).map_err(|e| e.to_string())?;
    let law = Euler::<1>::new(gas);
    let mesh = CartesianMesh::<1>::cube(problem.domain.0, problem.domain.1, run.elements, false)
        .build()
        .map_err(|e| e.to_string())?;
    let boundary = problem.boundary.clone();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || {
        let b = boundary.clone();
        Dirichlet(move |x: &[f64; 1], t: f64| {
            let s = b(x[0], t);
            law.conservative(&Primitive { density: s.0, velocity: [s.1], pressure: s.2 })
        })
    });
    let params = DgParams { degree: run.degree, parallelism: kinspray::dg::Parallelism::Serial, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, surface, volume, bcs.clone(), params).map_err(|e| e.to_string())?;
    let mut u = dg.project(|x| {
        let s = (problem.init)(x[0]);
        law.conservative(&Primitive { density: s.0, velocity: [s.1], pressure: s.2 })
    });
    let hartmann = match viscosity {
        Some(ViscosityModel::Hartmann) => {
            let length = problem.domain.1 - problem.domain.0;
            Some(hartmann_from_state(&law, &u, length).map_err(|e| e.to_string())?)
        }
        _ => None,
    };
    let pp = PerssonPeraire::new(Density);
    match (viscosity, &hartmann) {
        (Some(ViscosityModel::PerssonPeraire), _) => {
            let term = viscosity_term(dg.space(), law, pp.clone(), &bcs)?;
            dg = dg.with_operator(term);
        }
        (Some(ViscosityModel::Hartmann), Some(h)) => {
            let term = viscosity_term(dg.space(), law, h.clone(), &bcs)?;
            dg = dg.with_operator(term);
        }
        _ => {}
    }
    if zhang_shu {
        dg = dg.with_limiter(ZhangShuLimiter::new(law));
    }
    let track = |u: &[[f64; 3]], run: &mut CapturedTubeRun| {
        for c in u {
            run.min_density = run.min_density.min(c[0]);
            run.min_pressure = run.min_pressure.min(law.pressure(c));
        }
    };
    track(&u, run);
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), u.len() * 3);
    let courant = capture_courant(run.degree);
    let t_end = problem.t_end;
    let mut t = 0.0;
    let mut start = u.clone();
    while t < t_end {
        let mut dt = (courant * dg.max_dt(&u, t, 1.0).map_err(|e| e.to_string())?).min(t_end - t);
        let mut redone = 0;
        let dt = loop {
            let retry = zhang_shu || viscosity == Some(ViscosityModel::Hartmann);
            let taken = limited_step(&mut rk, &mut dg, t, (&mut u, &mut start), dt, retry, &mut run.retries)?;
            // After MAX_HALVINGS redos the step is kept (counted in `retries` like the others).
            if viscosity != Some(ViscosityModel::Hartmann) || redone == MAX_HALVINGS {
                break taken;
            }
            // A residual viscosity can switch on within the step (a jump of a
            // linear field inside an element has no residual until the faces
            // jump): redo a step longer than its end state allows.
            let limit = courant * dg.max_dt(&u, t + taken, 1.0).map_err(|e| e.to_string())?;
            if taken <= limit * (1.0 + 1e-9) {
                break taken;
            }
            u.copy_from_slice(&start);
            (dt, redone, run.retries) = (limit, redone + 1, run.retries + 1);
        };
        t += dt;
        run.steps += 1;
        track(&u, run);
        if t_end - t <= 1e-12 * t_end {
            break;
        }
    }
    // The indicator at the final state (one more right-hand side).
    let mut du = vec![[0.0; 3]; u.len()];
    dg.rhs(&u, t, &mut du).map_err(|e| e.to_string())?;
    let cache = dg.first_operator().volume_cache();
    let flagged =
        |f: kinspray::dg::shock_capturing::ViscosityFields| f.element_viscosity.iter().filter(|&&v| v > 0.0).count();
    let fields = |e: DgError| e.to_string();
    run.flagged_elements = match (viscosity, hartmann) {
        (Some(ViscosityModel::PerssonPeraire), _) => {
            flagged(viscosity_term(dg.space(), law, pp, &bcs)?.fields(dg.space(), &u, t).map_err(fields)?)
        }
        (Some(ViscosityModel::Hartmann), Some(h)) => {
            flagged(viscosity_term(dg.space(), law, h, &bcs)?.fields(dg.space(), &u, t).map_err(fields)?)
        }
        _ => cache.chunks(2).filter(|c| c[0] > 0.0).count(),
    };
    Ok((dg.space().clone(), u, t))
}

/// The artificial-viscosity term of `sensor` on `space` (BR1, the boundary conditions `bcs`).
fn viscosity_term<S: ViscositySensor<1, 3, Euler<1>>>(
    space: &DgSpace<1>,
    law: Euler<1>,
    sensor: S,
    bcs: &BoundaryConditions<1, 3>,
) -> Result<ArtificialViscosity<1, 3, Euler<1>, S>, String> {
    ArtificialViscosity::new(space, law, sensor, ViscousScheme::Br1, bcs.clone()).map_err(|e| e.to_string())
}

fn integrate(case: &ShockTube, scheme: CaptureScheme, run: &mut CapturedTubeRun) -> Result<(), String> {
    let sol = ExactRiemannSolver::new(case.gamma)
        .solve(
            RiemannState::new(case.left.0, case.left.1, case.left.2),
            RiemannState::new(case.right.0, case.right.1, case.right.2),
        )
        .map_err(|e| e.to_string())?;
    let init = |x: f64| if x < case.x0 { case.left } else { case.right };
    let (x0, initial) = (case.x0, *case);
    let boundary: PrimitiveAt = Arc::new(move |x: f64, t: f64| {
        if t > 0.0 {
            let s = sol.sample((x - x0) / t);
            (s.density, s.velocity, s.pressure)
        } else if x < x0 {
            initial.left
        } else {
            initial.right
        }
    });
    let problem = Problem { gamma: case.gamma, domain: case.domain, t_end: case.t_end, init: &init, boundary };
    let (space, u, t) = evolve_scheme(&problem, scheme, run)?;
    let law = Euler::<1>::new(IdealGas::new(case.gamma, kinspray::gas::R_AIR).map_err(|e| e.to_string())?);
    // Exact density range: the initial states and the star states (a rarefaction is monotone between them).
    let range = match &sol.star {
        Some(star) => [case.left.0, case.right.0, star.density_left, star.density_right],
        None => [case.left.0, case.right.0, 0.0, 0.0],
    };
    let (lo, hi) = range.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &r| (a.min(r), b.max(r)));
    let n = space.nodes_per_element();
    let mut over = 0.0f64;
    let mut errors = Vec::with_capacity(u.len());
    for (g, (c, x)) in u.iter().zip(space.node_coordinates()).enumerate() {
        let p = law.primitive(c).map_err(|e| {
            DgError::InvalidState {
                time: t,
                element: g / n,
                node: g % n,
                x: x.to_vec(),
                state: c.to_vec(),
                reason: e.reason.to_string(),
            }
            .to_string()
        })?;
        let ex = sol.sample((x[0] - case.x0) / case.t_end);
        errors.push([
            (p.density - ex.density).abs(),
            (p.velocity[0] - ex.velocity).abs(),
            (p.pressure - ex.pressure).abs(),
        ]);
        over = over.max((p.density - hi).max(lo - p.density).max(0.0) / (hi - lo));
    }
    let [er, ev, ep] = space.integral(&errors).map_err(|e| e.to_string())?;
    (run.l1_density, run.l1_velocity, run.l1_pressure, run.overshoot) = (er, ev, ep, over);
    Ok(())
}
