//! Time integration of $\dot{\mathbf y} = \mathbf f(t, \mathbf y)$.
//!
//! * [`ButcherTableau`]: explicit Runge–Kutta methods by tableau, with named
//!   constructors citing their sources (forward Euler, SSPRK(2,2),
//!   SSPRK(3,3), classic RK4, SSPRK(10,4), Bogacki–Shampine 3(2),
//!   Dormand–Prince 5(4)); [`ExplicitRungeKutta`] runs any of them with fixed
//!   steps, and embedded pairs adaptively with a PI controller
//!   ([`AdaptiveParams`]).
//! * [`LowStorageRk`]: Williamson 2N-storage schemes (Carpenter–Kennedy
//!   RK4(5)) executed with two registers, as a DG solver with millions of
//!   unknowns needs.
//! * [`AdamsBashforthMoulton`]: Adams predictor–corrector of orders 1–5 (PEC,
//!   PECE, P(EC)^m E, or Adams–Bashforth alone), fixed or variable step with
//!   Milne's error estimate, dense output, events, a stiffness guard;
//!   [`AdamsBatch`] integrates millions of independent systems in parallel.
//! * [`ExponentialRk2`]: exponential integration of stiff linear relaxation.
//! * [`stability`]: stability polynomials and real-axis stability intervals.
//!
//! The Runge–Kutta integrators take a *stage hook*, called on each stage
//! state and on the result of each step, and then call the system's own
//! fallible limiter ([`OdeSystem::limit`]; a DG semidiscretization's stage
//! limiters plug in there); they return [`IntegrationStats`]. The one-step
//! integrators share one driver shape, [`TimeIntegrator::advance`] with a
//! fixed or a Courant-number step ([`TimeStep`]).

mod adams;
mod driver;
pub mod events;
mod exponential;
mod runge_kutta;
pub mod stability;

pub use adams::{
    AbmMode, AbmOutcome, AbmParams, AbmStats, AdamsBashforthMoulton, AdamsBatch, AdamsFixedBatch, BatchOutcome,
    BatchSystem, BlockSystem, DEFAULT_BLOCK_SIZE, EACH_SYSTEM_MAX_DIM, EachSystem, LaneFailures, MAX_ORDER, Rational,
    StepControl, StiffnessPolicy, adams_bashforth, adams_bashforth_error_constant, adams_moulton,
    adams_moulton_error_constant,
};
pub use driver::{MAX_STEP_HALVINGS, TimeIntegrator, TimeStep};
pub use events::{EventAction, EventFunction, EventHit};
pub use exponential::{ExponentialRk2, RelaxationSystem, phi12};
pub use runge_kutta::{AdaptiveParams, ButcherTableau, ExplicitRungeKutta, LowStorageRk, PiController};

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A system of ordinary differential equations $\dot{\mathbf y} = \mathbf f(t, \mathbf y)$.
pub trait OdeSystem {
    /// The error the right-hand side may return.
    type Error: std::error::Error + Send + Sync + 'static;
    /// Evaluates $\mathbf f(t, \mathbf y)$ into `dy`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error>;
    /// The largest step (s) the system allows from `(t, y)` (default: no
    /// limit). The adaptive Adams integrator caps its steps by it, so that a
    /// system can keep steps from jumping over features that a region of
    /// exactly zero error estimate would let them skip (the particle tracker
    /// limits the distance travelled per step). A limit that is not positive
    /// (zero, negative, NaN) is an error of the integration.
    fn max_step(&self, _t: f64, _y: &[f64]) -> f64 {
        f64::INFINITY
    }

    /// Called by the Runge–Kutta integrators (and [`crate::dg::steady`])
    /// at the start of every step (every attempt of an adaptive one) with
    /// the step's start time and state, and the number of right-hand sides
    /// the step will evaluate next (its stages, less one where the first is
    /// reused). A discretisation may evaluate per-step data there and keep
    /// it for exactly those evaluations, e.g. a shock indicator once per
    /// step ([`crate::dg::PrePassFrequency::EveryStep`]); any other
    /// evaluation is then unaffected. An error stops the integration
    /// (reported as a failed right-hand side at `t`). Default: nothing.
    fn begin_step(&mut self, _t: f64, _y: &[f64], _evaluations: usize) -> Result<(), Self::Error> {
        Ok(())
    }

    /// Limits a state in place (a positivity limiter): the Runge–Kutta
    /// integrators call it on every stage state after the first (the first is
    /// the previous step's result, already limited) and on every step
    /// result, after the stage hook; the Adams integrators refuse a system
    /// that [`limits`](Self::limits). An error stops the integration.
    /// Default: nothing.
    fn limit(&mut self, _t: f64, _y: &mut [f64]) -> Result<(), Self::Error> {
        Ok(())
    }

    /// Whether [`limit`](Self::limit) may change a state (default `false`);
    /// an adaptive first-same-as-last method then evaluates its first stage
    /// afresh instead of reusing the last.
    fn limits(&self) -> bool {
        false
    }

    /// The largest stable explicit step from `(t, y)` at unit Courant
    /// number (default: no limit). The Courant-number drivers
    /// ([`TimeStep::Courant`]) scale it; a discretisation of a PDE returns
    /// its CFL estimate (for DG, [`crate::dg::Semidiscretization::max_dt`] at
    /// cfl = 1).
    fn stable_step(&self, _t: f64, _y: &[f64]) -> Result<f64, Self::Error> {
        Ok(f64::INFINITY)
    }
    /// Whether the integrators may update this system's state in parallel
    /// chunks on the current rayon pool (default false): a large system whose
    /// right-hand side is itself parallel says so, and the Runge–Kutta
    /// drivers' stage updates then use both memory channels. The updates are
    /// elementwise, so results do not depend on it.
    fn parallel(&self) -> bool {
        false
    }
}

/// An [`OdeSystem`] from a closure that cannot fail.
pub struct FnSystem<F>(pub F);

impl<F: FnMut(f64, &[f64], &mut [f64])> OdeSystem for FnSystem<F> {
    type Error = std::convert::Infallible;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
        (self.0)(t, y, dy);
        Ok(())
    }
}

/// A stage hook: called with the time and state of every stage and step result.
pub type StageHook<'a> = &'a mut dyn FnMut(f64, &mut [f64]);

/// Errors of the time integrators.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum OdeError {
    /// The right-hand side failed. The message names the time unless the
    /// system's error already does (`DgError`, the batch integrator's), so
    /// it is never said twice.
    #[error("right-hand side failed{}: {source}", time_unless_named(*time, source.as_ref()))]
    Rhs {
        /// Time of the failing evaluation (s).
        time: f64,
        /// The system's error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// The system's stage limiter ([`OdeSystem::limit`]) failed.
    #[error("stage limiter failed{}: {source}", time_unless_named(*time, source.as_ref()))]
    Limiter {
        /// Time of the limited state (s).
        time: f64,
        /// The system's error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// The state became non-finite.
    #[error("non-finite state at t = {time:e} s: component {index} = {value}")]
    NonFinite {
        /// Time (s).
        time: f64,
        /// First non-finite component.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The adaptive step size fell below the smallest allowed.
    #[error("step size {step:e} s at t = {time:e} s is below the minimum {min:e} s")]
    StepSizeTooSmall {
        /// Time (s).
        time: f64,
        /// Proposed step (s).
        step: f64,
        /// Smallest allowed step (s).
        min: f64,
    },
    /// The step budget was exhausted.
    #[error("{steps} steps taken and t = {time:e} s has not reached the end")]
    TooManySteps {
        /// Time reached (s).
        time: f64,
        /// Steps taken.
        steps: u64,
    },
    /// The step is limited by stability, not accuracy (stiff problem).
    #[error(
        "stiff at t = {time:e} s: h = {step:e} s, h|lambda| = {h_lambda:.3} exceeds 80% of the stability limit {limit:.3}; state {state:?}"
    )]
    Stiff {
        /// Time (s).
        time: f64,
        /// Step (s).
        step: f64,
        /// Estimated $h|\lambda|$.
        h_lambda: f64,
        /// The method's real stability interval.
        limit: f64,
        /// State at that time.
        state: Vec<f64>,
    },
    /// The state grew past the integrator's growth limit: an unstable run
    /// (typically a step above the stability limit), stopped before overflow.
    #[error(
        "diverging at t = {time:e} s: max |y| = {norm:e} exceeds {limit:e} (the growth limit times the initial max |y| = {initial:e}); is the step above the stability limit?"
    )]
    Diverged {
        /// Time (s).
        time: f64,
        /// $\max_i |y_i|$ now.
        norm: f64,
        /// $\max_i |y_i|$ at the start of the integration.
        initial: f64,
        /// The bound that was exceeded.
        limit: f64,
    },
    /// A parameter is invalid.
    #[error("invalid integrator setting `{field}`: {reason}")]
    InvalidParameter {
        /// The setting.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
}

/// " at t = … s", or nothing where `source`'s message names that time already.
fn time_unless_named(time: f64, source: &(dyn std::error::Error + Send + Sync)) -> String {
    let t = format!("t = {time:e}");
    if source.to_string().contains(&t) { String::new() } else { format!(" at {t} s") }
}

impl OdeError {
    pub(crate) fn rhs<E: std::error::Error + Send + Sync + 'static>(time: f64, e: E) -> Self {
        OdeError::Rhs { time, source: Box::new(e) }
    }

    pub(crate) fn limiter<E: std::error::Error + Send + Sync + 'static>(time: f64, e: E) -> Self {
        OdeError::Limiter { time, source: Box::new(e) }
    }
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct IntegrationStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps (adaptive control, or redone by [`TimeStep::CourantRetry`]).
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// The default growth limit of the fixed-step and adaptive Runge–Kutta and
/// exponential drivers: an integration stops with [`OdeError::Diverged`] once
/// $\max_i|y_i|$ exceeds this factor times its initial value. $10^{10}$ lets a
/// genuine exponential growth over some 23 e-folds pass and stops an unstable
/// run (whose error grows by a fixed factor per step) hundreds of orders of
/// magnitude before overflow. Each integrator's `set_growth_limit` changes it
/// (`None` turns the check off). The bound is relative to the initial state:
/// a zero initial state has no bound, and a run that legitimately grows by
/// more than 10^10 from a small start (a transient from rest) must raise or
/// disable it. The Adams integrators have no growth check (their error
/// control, or the caller's fixed step, decides).
pub const DEFAULT_GROWTH_LIMIT: f64 = 1e10;

/// The bound $g\max_i|y_{0,i}|$ for growth factor `g` (infinite without a
/// factor or for a zero initial state).
pub(crate) fn growth_bound(y0: &[f64], factor: Option<f64>) -> (f64, f64) {
    let initial = y0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    match factor {
        Some(g) if initial > 0.0 && initial.is_finite() => (initial, g * initial),
        _ => (initial, f64::INFINITY),
    }
}

/// Finite check and growth check in one pass: `bound` is `(initial, limit)`.
pub(crate) fn check_bounded(time: f64, y: &[f64], bound: (f64, f64)) -> Result<(), OdeError> {
    // Fast path, a comparison per value that vectorises (a running maximum
    // does not): every |y_i| finite and within the limit. NaN fails it.
    let within = bound.1.min(f64::MAX);
    if y.iter().fold(true, |ok, v| ok & (v.abs() <= within)) {
        return Ok(());
    }
    let (ok, norm) = y.iter().fold((true, 0.0f64), |(ok, m), v| (ok & v.is_finite(), m.max(v.abs())));
    if !ok && let Some(index) = y.iter().position(|v| !v.is_finite()) {
        return Err(OdeError::NonFinite { time, index, value: y[index] });
    }
    if norm > bound.1 {
        return Err(OdeError::Diverged { time, norm, initial: bound.0, limit: bound.1 });
    }
    Ok(())
}

pub(crate) fn check_finite(time: f64, y: &[f64]) -> Result<(), OdeError> {
    check_bounded(time, y, (0.0, f64::INFINITY))
}

/// A state of the size the integrator was built for.
pub(crate) fn check_size(expected: usize, got: usize) -> Result<(), OdeError> {
    if expected == got {
        Ok(())
    } else {
        Err(OdeError::InvalidParameter {
            field: "y",
            reason: format!("the state has {got} values, the integrator was built for {expected}"),
        })
    }
}

/// A step from a finite time with a positive, finite size.
pub(crate) fn check_step(t: f64, h: f64) -> Result<(), OdeError> {
    if !t.is_finite() {
        return Err(OdeError::InvalidParameter { field: "t", reason: format!("{t} is not a finite time") });
    }
    if !(h > 0.0 && h.is_finite()) {
        return Err(OdeError::InvalidParameter {
            field: "h",
            reason: format!("{h} is not a positive, finite step (integration runs forwards)"),
        });
    }
    Ok(())
}

/// A growth factor for `set_growth_limit`: `None`, or above 1 and finite.
pub(crate) fn check_growth_factor(factor: Option<f64>) -> Result<Option<f64>, OdeError> {
    match factor {
        Some(g) if !(g > 1.0 && g.is_finite()) => Err(OdeError::InvalidParameter {
            field: "growth_limit",
            reason: format!("{g} must exceed 1 and be finite (None: no growth check)"),
        }),
        _ => Ok(factor),
    }
}

/// The fixed-step driver of the Runge–Kutta and exponential integrators:
/// checks that `y` has the integrator's size `n`, then runs
/// `step(y, t, h, bound)` over $[t_0, t_1]$ in $\lceil (t_1 - t_0)/\Delta t\rceil$
/// equal steps of at most `dt` (equal steps keep convergence studies clean),
/// with the growth bound of `growth` on the initial state.
pub(crate) fn equal_steps(
    y: &mut [f64],
    n: usize,
    growth: Option<f64>,
    (t0, t1, dt): (f64, f64, f64),
    mut step: impl FnMut(&mut [f64], f64, f64, (f64, f64)) -> Result<(), OdeError>,
) -> Result<(), OdeError> {
    check_size(n, y.len())?;
    check_interval(t0, t1, dt)?;
    let bound = growth_bound(y, growth);
    let steps = ((t1 - t0) / dt * (1.0 - 1e-12)).ceil().max(1.0) as u64;
    let h = (t1 - t0) / steps as f64;
    for i in 0..steps {
        step(y, t0 + i as f64 * h, h, bound)?;
    }
    Ok(())
}

/// Counters accumulated since `before` (fixed-step integrators).
pub(crate) fn stats_since(now: IntegrationStats, before: IntegrationStats) -> IntegrationStats {
    IntegrationStats {
        steps: now.steps - before.steps,
        rejected: now.rejected - before.rejected,
        rhs_evaluations: now.rhs_evaluations - before.rhs_evaluations,
    }
}

pub(crate) fn check_interval(t0: f64, t1: f64, dt: f64) -> Result<(), OdeError> {
    if !(t1 >= t0) || !t0.is_finite() || !t1.is_finite() {
        return Err(OdeError::InvalidParameter { field: "t_end", reason: format!("[{t0}, {t1}] is not an interval") });
    }
    if !(dt > 0.0) || !dt.is_finite() {
        return Err(OdeError::InvalidParameter { field: "dt", reason: format!("{dt} is not a positive step") });
    }
    Ok(())
}
