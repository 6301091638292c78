//! The double Mach reflection of Woodward & Colella (1984, *J. Comput.
//! Phys.* 54, 115–173) for the `shock-capturing-2d` study: a Mach 10 shock
//! in a γ = 1.4 gas meets a wall at 60°.
//!
//! Set-up (W&C §IV.c; `gas-dynamics.md` §3): the domain $[0, 4]\times[0, 1]$;
//! pre-shock $(\rho, u, v, p) = (1.4, 0, 0, 1)$ (sound speed 1), post-shock
//! $(8,\ 8.25\cos 30°,\ -8.25\sin 30°,\ 116.5)$. At $t = 0$ the shock passes
//! through $(1/6, 0)$ at 60° to the $x$-axis and moves at speed 10 along its
//! normal $(\sqrt3/2, -1/2)$, so on a line $y$ = const it lies at
//! $$x_s(y, t) = \tfrac16 + \frac{y + 20t}{\sqrt3}.$$
//! Boundaries: the post-shock state on the left and on the bottom for
//! $x < 1/6$; a slip (reflecting) wall on the bottom from $x = 1/6$ on; on
//! the top the exact moving shock (post-shock for $x < x_s(1, t)$, pre-shock
//! beyond); every state weakly through the Riemann flux, the bottom's two
//! parts by [`Partitioned`]; zero-gradient outflow on the right.
//!
//! Resolution: `resolution` $= 1/h$ with $h$ the node spacing (element size
//! over $N + 1$), so runs of different degree with the same `resolution`
//! have the same degrees of freedom, $4/h^2$ (W&C's $h$ is a cell of their
//! finite-volume grid; "$h = 1/120$" here is the same count of unknowns per
//! variable). Scheme: `blend-zs` as in the Sedov case (Ranocha's split form
//! blended with the Rusanov subcell FV by the Hennemann et al. indicator on
//! $\rho p$, Rusanov surface flux, Zhang–Shu limiter), SSP RK3 at
//! [`capture_courant`], a failed step retried at half the step
//! (`limited_step`), to $t = 0.2$.
//!
//! There is no exact solution; the checks are the run itself (no
//! inadmissible state, minimum density and pressure over every step) and
//! the incident shock, which is exact away from the reflection: its position
//! on $y = 0.9$ at $t = 0.2$ (the largest $x$ where the density, sampled at
//! $h/4$ from the right, reaches 4.7, half-way from 1.4 to 8, linearly
//! interpolated), against $x_s(0.9, 0.2) = 2.9957$, in node spacings, and the
//! density a tenth behind it (8 in the undisturbed post-shock region). A
//! density field sampled on $[0, 3]\times[0, 1]$ is kept for the picture.

use super::shock_capturing::{capture_courant, march_bounded};
use kinspray::dg::boundary_conditions::SlipWall;
use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending, ZhangShuLimiter};
use kinspray::dg::{
    BoundaryConditions, Dg, DgParams, Dirichlet, Extrapolation, FluxDifferencing, Parallelism, Partitioned, Sampler,
};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::{Ranocha, Rusanov};
use serde::Serialize;
use std::time::Instant;

/// End time of the double Mach reflection (W&C).
pub const DOUBLE_MACH_END: f64 = 0.2;
/// The height of the line on which the incident shock is measured.
pub const DOUBLE_MACH_PROBE: f64 = 0.9;
/// The density between which the incident shock is located (half-way from 1.4 to 8).
const HALF_WAY: f64 = 4.7;

/// The incident shock's position $x_s(y, t) = 1/6 + (y + 20t)/\sqrt3$.
pub fn incident_shock(y: f64, t: f64) -> f64 {
    1.0 / 6.0 + (y + 20.0 * t) / 3f64.sqrt()
}

/// A density field sampled on a regular grid (cell centres), row by row from the bottom.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SampledField {
    /// Samples along $x$.
    pub nx: usize,
    /// Samples along $y$.
    pub ny: usize,
    /// The sampled rectangle $[x_0, x_1]\times[y_0, y_1]$.
    pub extent: [f64; 4],
    /// `nx * ny` values, `values[i + nx * j]` at the centre of cell `(i, j)`.
    pub values: Vec<f64>,
}

/// One double-Mach-reflection run: the study's `kind: "double-mach"` row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DoubleMachRun {
    /// Scheme name.
    pub scheme: &'static str,
    /// Polynomial degree.
    pub degree: usize,
    /// $1/h$, $h$ the node spacing.
    pub resolution: usize,
    /// Elements along $x$ and $y$.
    pub elements: [usize; 2],
    /// Reached $t = 0.2$.
    pub finished: bool,
    /// Measured incident-shock position on $y = 0.9$ at the end.
    pub shock_position: f64,
    /// The exact one, $x_s(0.9, 0.2)$.
    pub reference_position: f64,
    /// (measured − exact) in node spacings $h$.
    pub position_error: f64,
    /// Density 0.1 behind the measured incident shock on $y = 0.9$ (8 exactly).
    pub post_shock_density: f64,
    /// Minimum nodal density over every step.
    pub min_density: f64,
    /// Minimum nodal pressure over every step.
    pub min_pressure: f64,
    /// Time steps.
    pub steps: usize,
    /// Steps retried at half the step.
    pub retries: usize,
    /// Wall time (s).
    pub wall_time: f64,
    /// Why the run stopped early.
    pub failure: Option<String>,
    /// Density on $[0, 3]\times[0, 1]$ at the end (not in the JSON).
    #[serde(skip)]
    pub density: SampledField,
}

/// The pre- and post-shock states (conservative).
fn states(law: &Euler<2>) -> ([f64; 4], [f64; 4]) {
    let (s, c) = (0.5, 0.5 * 3f64.sqrt());
    let pre: [f64; 4] = law.conservative(&Primitive { density: 1.4, velocity: [0.0, 0.0], pressure: 1.0 });
    let post: [f64; 4] =
        law.conservative(&Primitive { density: 8.0, velocity: [8.25 * c, -8.25 * s], pressure: 116.5 });
    (pre, post)
}

/// Runs the double Mach reflection at `degree` with node spacing `1/resolution`
/// (`resolution` a multiple of `degree + 1`), sampling the final density on
/// `samples` × `samples / 3` points of $[0, 3]\times[0, 1]$.
pub fn run_double_mach(degree: usize, resolution: usize, samples: usize) -> DoubleMachRun {
    let per = resolution / (degree + 1).max(1);
    let mut run = DoubleMachRun {
        scheme: "blend-zs",
        degree,
        resolution,
        elements: [4 * per, per],
        finished: false,
        shock_position: f64::NAN,
        reference_position: incident_shock(DOUBLE_MACH_PROBE, DOUBLE_MACH_END),
        position_error: f64::NAN,
        post_shock_density: f64::NAN,
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        steps: 0,
        retries: 0,
        wall_time: 0.0,
        failure: None,
        density: SampledField::default(),
    };
    let start = Instant::now();
    if let Err(e) = integrate(&mut run, samples) {
        run.failure = Some(e);
    }
    run.wall_time = start.elapsed().as_secs_f64();
    run
}

fn integrate(run: &mut DoubleMachRun, samples: usize) -> Result<(), String> {
    let degree = run.degree;
    if degree == 0 || !run.resolution.is_multiple_of(degree + 1) || run.resolution < degree + 1 {
        return Err(format!("resolution {} is not a positive multiple of N + 1 = {}", run.resolution, degree + 1));
    }
    let law = Euler::<2>::new(IdealGas::new(1.4, kinspray::gas::R_AIR).map_err(|e| e.to_string())?);
    let (pre, post) = states(&law);
    let mesh = CartesianMesh::<2>::new([0.0, 0.0], [4.0, 1.0], run.elements, [false, false])
        .build()
        .map_err(|e| e.to_string())?;
    let bottom = Partitioned::new(
        |x: &[f64; 2], _t: f64| x[0] < 1.0 / 6.0,
        Dirichlet(move |_: &[f64; 2], _| post),
        SlipWall::new(law),
    );
    let top = Dirichlet(move |x: &[f64; 2], t: f64| if x[0] < incident_shock(1.0, t) { post } else { pre });
    let bcs = BoundaryConditions::new()
        .with("x-", Dirichlet(move |_: &[f64; 2], _| post))
        .with("x+", Extrapolation)
        .with("y-", bottom)
        .with("y+", top);
    let volume = SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, HennemannGassner::new(DensityTimesPressure));
    let params = DgParams { degree, parallelism: Parallelism::Rayon, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, Rusanov, volume, bcs, params)
        .map_err(|e| e.to_string())?
        .with_limiter(ZhangShuLimiter::new(law));
    let mut u = dg.project(|x| if x[0] < incident_shock(x[1], 0.0) { post } else { pre });
    let mut bounds = u.iter().fold((f64::INFINITY, f64::INFINITY), |b, c| (b.0.min(c[0]), b.1.min(law.pressure(c))));
    let courant = capture_courant(degree);
    let result =
        march_bounded(&mut dg, &mut u, (DOUBLE_MACH_END, courant, usize::MAX), &mut run.retries, &mut bounds, |c| {
            law.pressure(c)
        });
    (run.min_density, run.min_pressure) = bounds;
    run.steps = result?;
    run.finished = true;
    let sampler = Sampler::new(dg.space());
    let density = |x: f64, y: f64| -> Result<f64, String> {
        sampler.sample(&u, &[x, y]).map_err(|e| e.to_string())?.map(|c| c[0]).ok_or(format!("({x}, {y}) is outside"))
    };
    // The incident shock on y = 0.9: from the right, the first sample at or above half-way.
    let h = 1.0 / run.resolution as f64;
    let step = 0.25 * h;
    let (mut x, mut right) = (4.0 - 0.5 * step, density(4.0 - 0.5 * step, DOUBLE_MACH_PROBE)?);
    loop {
        let xl = x - step;
        if xl < 1.0 {
            return Err("no incident shock on y = 0.9".into());
        }
        let left = density(xl, DOUBLE_MACH_PROBE)?;
        if left >= HALF_WAY {
            run.shock_position = xl + step * (left - HALF_WAY) / (left - right);
            break;
        }
        (x, right) = (xl, left);
    }
    run.position_error = (run.shock_position - run.reference_position) / h;
    run.post_shock_density = density(run.shock_position - 0.1, DOUBLE_MACH_PROBE)?;
    let (nx, ny) = (samples, (samples / 3).max(1));
    let mut values = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            values.push(density(3.0 * (i as f64 + 0.5) / nx as f64, (j as f64 + 0.5) / ny as f64)?);
        }
    }
    run.density = SampledField { nx, ny, extent: [0.0, 3.0, 0.0, 1.0], values };
    Ok(())
}
