//! Steady states by explicit pseudo-time marching, with local (element-wise)
//! time stepping.
//!
//! Each iteration is one step of an explicit Runge–Kutta method
//! ([`ButcherTableau`]) in which every node advances with its element's own
//! stable step $\Delta t_e$ (the smallest of the operators' element limits,
//! [`Semidiscretization::element_dt`]) or, without local time stepping, with
//! the global one:
//! $$\mathbf U^{(i)} = \mathbf u^n + \Delta t_e\sum_{j<i} a_{ij}\mathbf k_j,\quad
//! \mathbf k_i = \mathbf R(\mathbf U^{(i)}),\quad
//! \mathbf u^{n+1} = \mathbf u^n + \Delta t_e\sum_i b_i\mathbf k_i.$$
//! A steady state of the iteration is a steady state of the
//! semidiscretization, whatever the steps (Mavriplis' pseudo-time argument;
//! local steps change the path, not the fixed point).
//!
//! The residual is the normalised $L^2$ norm of $d\mathbf u/dt$ per
//! variable, $R_k = \big(\int (du_k/dt)^2\,d\Omega / |\Omega|\big)^{1/2}$ with
//! the collocation quadrature. The convergence measure is the drop of the
//! scaled total $\|R\| = \big(\sum_k (R_k/s_k)^2\big)^{1/2}$, with $s_k$ the
//! same norm of $u_k$ at the start (so that variables of different SI sizes
//! count alike and a variable that starts at rest, whose own residual ratio
//! would be unbounded, does not decide): converged when
//! $\|R^n\|/\|R^0\| \le$ the tolerance ($R^0$ at the first iteration; it and
//! the scales are kept in the checkpoint, so a resumed run measures the
//! same drop and ends where the uninterrupted one does, bit for bit). A
//! variable that is zero at the start gets the scale 1 in its SI unit (a
//! known weakness: its round-off then counts in that unit). A run stops
//! with an error when a state becomes inadmissible (the operators name time,
//! element, node and state) or when the residual grows past
//! [`SteadyParams::divergence_factor`] times its initial value (the error
//! names the iteration and the node with the largest $|du/dt|$).

use super::{DgError, Semidiscretization, SpatialOperator};
use crate::io::checkpoint::Checkpoint;
use crate::ode::ButcherTableau;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Where and how often a steady run saves its state.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckpointPolicy {
    /// The checkpoint file (replaced at every save).
    pub path: PathBuf,
    /// Save every this many iterations (≥ 1).
    pub every: u64,
    /// Start from the file if it exists (its fingerprint, and the scheme,
    /// Courant number and step kind it was written with, must match).
    pub resume: bool,
}

/// Settings of a steady run.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyParams {
    /// The explicit Runge–Kutta method of each iteration.
    pub scheme: ButcherTableau,
    /// Courant number of the step limits.
    pub cfl: f64,
    /// Element-wise steps (`true`) or the global smallest one.
    pub local_time_stepping: bool,
    /// Converged when the residual drop $\|R^n\|/\|R^0\|$ is at most this (in (0, 1)).
    pub tolerance: f64,
    /// Stop (without error, [`SteadyStop::MaxIterations`]) after this many iterations.
    pub max_iterations: u64,
    /// Keep the residual every this many iterations in the history (≥ 1).
    pub history_every: u64,
    /// Fail when the residual drop exceeds this (> 1).
    pub divergence_factor: f64,
    /// Show a progress bar (indicatif) with the residual drop.
    pub progress: bool,
    /// Periodic checkpoints, if any.
    pub checkpoint: Option<CheckpointPolicy>,
}

impl Default for SteadyParams {
    /// SSP-RK3 at Courant number 0.8 with local steps, a drop of 1e-8, at most
    /// 100 000 iterations, history every 10, divergence at 1e8, no progress bar.
    fn default() -> Self {
        Self {
            scheme: ButcherTableau::ssprk33(),
            cfl: 0.8,
            local_time_stepping: true,
            tolerance: 1e-8,
            max_iterations: 100_000,
            history_every: 10,
            divergence_factor: 1e8,
            progress: false,
            checkpoint: None,
        }
    }
}

impl SteadyParams {
    fn validate(&self) -> Result<(), DgError> {
        let bad = |field, reason: String| Err(DgError::InvalidParameter { field, reason });
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return bad("tolerance", format!("{} must be in (0, 1)", self.tolerance));
        }
        if !(self.divergence_factor > 1.0) {
            return bad("divergence_factor", format!("{} must exceed 1", self.divergence_factor));
        }
        if self.history_every == 0 {
            return bad("history_every", "0 must be at least 1".into());
        }
        if self.checkpoint.as_ref().is_some_and(|c| c.every == 0) {
            return bad("checkpoint.every", "0 must be at least 1".into());
        }
        if self
            .scheme
            .a
            .iter()
            .enumerate()
            .any(|(k, a)| k % self.scheme.stages() >= k / self.scheme.stages() && *a != 0.0)
        {
            return bad("scheme", format!("{} is not explicit", self.scheme.name));
        }
        super::space::check_cfl(self.cfl)
    }
}

/// Why a steady run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SteadyStop {
    /// The residual dropped below the tolerance.
    Converged,
    /// The iteration limit was reached first.
    MaxIterations,
}

/// What a steady run did.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyStats<const NV: usize> {
    /// Iterations taken, including those before a resumed checkpoint.
    pub iterations: u64,
    /// The iteration a run resumed from, if it did.
    pub resumed_from: Option<u64>,
    /// $R^0$ per variable (at the first iteration of this run).
    pub initial_residual: [f64; NV],
    /// $(n, R^n)$ every [`SteadyParams::history_every`] iterations and at the end.
    pub history: Vec<(u64, [f64; NV])>,
    /// The residual drop $\|R^n\|/\|R^0\|$ at the end.
    pub final_drop: f64,
    /// Wall time of this run.
    pub wall_time: Duration,
    /// Why it stopped.
    pub stop: SteadyStop,
    /// Right-hand-side evaluations of this run.
    pub rhs_evaluations: u64,
}

/// Marches `u` to a steady state of `semi` at time `t` (see the module
/// documentation). `u` holds the start and, on return, the last iterate.
pub fn steady_state<const D: usize, const NV: usize, H: SpatialOperator<D, NV>>(
    semi: &mut Semidiscretization<D, NV, H>,
    u: &mut [[f64; NV]],
    t: f64,
    params: &SteadyParams,
) -> Result<SteadyStats<NV>, DgError> {
    params.validate()?;
    semi.space().check_len("u", u.len())?;
    let start = Instant::now();
    let calls0 = semi.rhs_calls();
    let mut iteration = 0u64;
    let mut resumed_from = None;
    let mut initial: Option<[f64; NV]> = None;
    let mut resumed_scale: Option<[f64; NV]> = None;
    if let Some(c) = params.checkpoint.as_ref().filter(|c| c.resume && c.path.exists()) {
        let cp = Checkpoint::read(&c.path).map_err(|e| checkpoint_error(&c.path, e))?;
        cp.expect(semi.fingerprint(), NV, u.len() * NV).map_err(|e| checkpoint_error(&c.path, e))?;
        u.copy_from_slice(&cp.state::<NV>().map_err(|e| checkpoint_error(&c.path, e))?);
        iteration = cp.step;
        resumed_from = Some(cp.step);
        let (r0, s0) = references_from_label(&cp.label).ok_or_else(|| DgError::InvalidParameter {
            field: "checkpoint",
            reason: format!("{}: no residual references in its label {:?}", c.path.display(), cp.label),
        })?;
        // The pseudo-time stepping must be the one the checkpoint was written
        // with, or the resumed run is another iteration (the space's
        // fingerprint does not cover it).
        if let Some(written) = cp.label.split("stepping = ").nth(1).and_then(|r| r.split(';').next()) {
            let now = stepping_label(params);
            if written.trim() != now {
                return Err(DgError::InvalidParameter {
                    field: "checkpoint",
                    reason: format!(
                        "{} was written with stepping `{}`, this run uses `{now}`: resume with the same scheme, \
                         Courant number and steps, or start afresh",
                        c.path.display(),
                        written.trim()
                    ),
                });
            }
        }
        initial = Some(r0);
        resumed_scale = Some(s0);
    }
    let weights = quadrature_weights(semi);
    let volume: f64 = weights.iter().sum();
    // Each variable's residual relative to the size of the variable itself
    // (SI variables differ by orders of magnitude), from the start state.
    // A resumed run keeps the uninterrupted run's scales.
    let scale: [f64; NV] =
        resumed_scale.unwrap_or_else(|| residual(u, &weights, volume).map(|v| if v > 0.0 { v } else { 1.0 }));
    let s = params.scheme.stages();
    let n = u.len();
    let mut k = vec![vec![[0.0; NV]; n]; s];
    let mut stage = vec![[0.0; NV]; n];
    let ne = semi.space().n_elements();
    let nn = semi.space().nodes_per_element();
    let mut dt = vec![0.0; ne];
    let bar = progress_bar(params);
    let mut history = Vec::new();
    let mut drop;
    let stop = loop {
        // Steps first: they check every state.
        let at = |e| at_iteration(iteration, e);
        if params.local_time_stepping {
            semi.element_dt(u, t, params.cfl, &mut dt).map_err(at)?;
        } else {
            let g = semi.max_dt(u, t, params.cfl).map_err(at)?;
            dt.iter_mut().for_each(|d| *d = g);
        }
        if let Some(e) = dt.iter().position(|d| !(d.is_finite() && *d > 0.0)) {
            let i = e * nn;
            let reason = format!("iteration {iteration}: no finite positive step ({:e}) in this element", dt[e]);
            return Err(semi.space().state_error(t, e, 0, &u[i], reason));
        }
        semi.begin_step(u, t, s).map_err(at)?;
        semi.rhs(u, t, &mut k[0]).map_err(at)?;
        let r = residual(&k[0], &weights, volume);
        let r0 = *initial.get_or_insert(r);
        drop = scaled(&r, &scale) / scaled(&r0, &scale).max(f64::MIN_POSITIVE);
        if (iteration - resumed_from.unwrap_or(0)).is_multiple_of(params.history_every) {
            history.push((iteration, r));
        }
        if let Some(b) = &bar {
            b.set_position(iteration);
            b.set_message(format!("residual drop {drop:.2e}"));
        }
        if !drop.is_finite() || drop > params.divergence_factor {
            let (g, _) = k[0].iter().enumerate().fold((0, 0.0), |(gi, m), (i, v)| {
                let a = v.iter().fold(0.0f64, |x, y| x.max(y.abs()));
                if a > m { (i, a) } else { (gi, m) }
            });
            let reason =
                format!("iteration {iteration}: diverged, residual drop {drop:e} > {:e}", params.divergence_factor);
            return Err(semi.space().state_error(t, g / nn, g % nn, &u[g], reason));
        }
        if drop <= params.tolerance {
            break SteadyStop::Converged;
        }
        if iteration >= params.max_iterations {
            break SteadyStop::MaxIterations;
        }
        for i in 1..s {
            for (g, st) in stage.iter_mut().enumerate() {
                let h = dt[g / nn];
                let mut v = u[g];
                for j in 0..i {
                    let a = params.scheme.a(i, j);
                    if a != 0.0 {
                        for c in 0..NV {
                            v[c] += h * a * k[j][g][c];
                        }
                    }
                }
                *st = v;
            }
            semi.limit(&mut stage, t).map_err(at)?;
            semi.rhs(&stage, t, &mut k[i]).map_err(at)?;
        }
        for (g, ug) in u.iter_mut().enumerate() {
            let h = dt[g / nn];
            for (i, ki) in k.iter().enumerate() {
                let b = params.scheme.b[i];
                if b != 0.0 {
                    for c in 0..NV {
                        ug[c] += h * b * ki[g][c];
                    }
                }
            }
        }
        semi.limit(u, t).map_err(at)?;
        iteration += 1;
        if let Some(c) = &params.checkpoint
            && iteration.is_multiple_of(c.every)
        {
            Checkpoint::of_state(
                &format!("{}; stepping = {}", references_label(&r0, &scale), stepping_label(params)),
                t,
                iteration,
                semi.fingerprint(),
                u,
            )
            .write(&c.path)
            .map_err(|e| checkpoint_error(&c.path, e))?;
        }
    };
    if history.last().map(|h| h.0) != Some(iteration) {
        let r = residual(&k[0], &weights, volume);
        history.push((iteration, r));
    }
    if let Some(b) = bar {
        b.finish_with_message(format!("{stop:?} after {iteration} iterations, residual drop {drop:.2e}"));
    }
    Ok(SteadyStats {
        iterations: iteration,
        resumed_from,
        initial_residual: initial.unwrap_or([0.0; NV]),
        history,
        final_drop: drop,
        wall_time: start.elapsed(),
        stop,
        rhs_evaluations: semi.rhs_calls() - calls0,
    })
}

/// An operator's error with the iteration in front of its reason.
fn at_iteration(iteration: u64, e: DgError) -> DgError {
    match e {
        DgError::InvalidState { time, element, node, x, state, reason } => {
            DgError::InvalidState { time, element, node, x, state, reason: format!("iteration {iteration}: {reason}") }
        }
        other => other,
    }
}

/// The checkpoint label, which carries $R^0$ and the scales $s_k$ (shortest
/// round-trip formatting), so that a resumed run measures its drop exactly
/// as the uninterrupted one.
fn references_label<const NV: usize>(r0: &[f64; NV], scale: &[f64; NV]) -> String {
    let join = |v: &[f64; NV]| v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" ");
    format!("steady state; R0 = {}; scale = {}", join(r0), join(scale))
}

/// The scheme, Courant number and step kind of `params`, as the checkpoint label records them.
fn stepping_label(params: &SteadyParams) -> String {
    let steps = if params.local_time_stepping { "local" } else { "global" };
    format!("{} cfl {:e} {steps}", params.scheme.name, params.cfl)
}

fn references_from_label<const NV: usize>(label: &str) -> Option<([f64; NV], [f64; NV])> {
    let field = |key: &str| -> Option<[f64; NV]> {
        let rest = label.split(key).nth(1)?;
        let values: Vec<f64> =
            rest.split(';').next()?.split_whitespace().map(|v| v.parse().ok()).collect::<Option<_>>()?;
        values.try_into().ok()
    };
    Some((field("R0 = ")?, field("scale = ")?))
}

/// $w_i J_i$: the collocation quadrature weight of every node.
fn quadrature_weights<const D: usize, const NV: usize, H: SpatialOperator<D, NV>>(
    semi: &Semidiscretization<D, NV, H>,
) -> Vec<f64> {
    let space = semi.space();
    let n = space.ops.n();
    let w = &space.ops.weights;
    let nn = space.nodes_per_element();
    space
        .geometry
        .jacobian
        .iter()
        .enumerate()
        .map(|(g, j)| {
            let mut i = g % nn;
            let mut wt = 1.0;
            for _ in 0..D {
                wt *= w[i % n];
                i /= n;
            }
            wt * j
        })
        .collect()
}

/// $\big(\sum_k (R_k/s_k)^2\big)^{1/2}$.
fn scaled<const NV: usize>(r: &[f64; NV], scale: &[f64; NV]) -> f64 {
    (0..NV).map(|k| (r[k] / scale[k]).powi(2)).sum::<f64>().sqrt()
}

/// $R_k = (\sum_i W_i\,du_{ik}^2 / |\Omega|)^{1/2}$.
fn residual<const NV: usize>(du: &[[f64; NV]], weights: &[f64], volume: f64) -> [f64; NV] {
    let mut r = [0.0; NV];
    for (d, w) in du.iter().zip(weights) {
        for c in 0..NV {
            r[c] += w * d[c] * d[c];
        }
    }
    r.map(|v| (v / volume).sqrt())
}

fn progress_bar(params: &SteadyParams) -> Option<indicatif::ProgressBar> {
    params.progress.then(|| {
        let b = indicatif::ProgressBar::new(params.max_iterations);
        let style = indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
        b.set_style(style);
        b
    })
}

fn checkpoint_error(path: &std::path::Path, e: crate::io::checkpoint::CheckpointError) -> DgError {
    DgError::InvalidParameter { field: "checkpoint", reason: format!("{}: {e}", path.display()) }
}
