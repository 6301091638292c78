//! One driver shape for the one-step integrators: [`TimeIntegrator::advance`]
//! with a fixed step or a Courant-number step.
//!
//! * [`TimeStep::Fixed`]: $\lceil (t_1 - t_0)/\Delta t\rceil$ equal steps of at
//!   most $\Delta t$ (the integrators' `integrate`, bit for bit).
//! * [`TimeStep::Courant`]: before every step, $h = c\cdot$
//!   [`OdeSystem::stable_step`]$(t, \mathbf y)$, the last step shortened to end
//!   at $t_1$ — what a DG run uses, the CFL limit following the solution. A
//!   system without a finite stable step is an error here (use a fixed step).
//! * [`TimeStep::CourantRetry`]: the same, and a step whose stages or
//!   result the system refuses is redone from its start at half the size
//!   (positivity-limited runs).
//!
//! Both check the state's size, the growth limit and finiteness as the
//! integrators' own drivers do, call the system's stage limiter, and return
//! the counters of the call as [`IntegrationStats`]. The Adams integrators
//! do not implement the trait: their step comes from their error control or
//! their fixed-step history (a step that follows a CFL estimate would
//! restart the history every step); their [`super::AbmStats`] convert to the
//! common counters with `From`.

use super::{
    ExplicitRungeKutta, IntegrationStats, LowStorageRk, OdeError, OdeSystem, check_bounded, check_size, growth_bound,
    stats_since,
};

/// How a driver chooses its steps.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TimeStep {
    /// Equal steps of at most this size (s).
    Fixed(f64),
    /// This Courant number times the system's stable step, every step.
    Courant(f64),
    /// [`TimeStep::Courant`], and a step that fails — the right-hand side
    /// fails at a later stage (whatever its error), the stage limiter fails,
    /// or the result is not finite — is redone from its start at half the
    /// size, at most `halvings` times in a row (at most
    /// [`MAX_STEP_HALVINGS`]), each redo counted in
    /// [`IntegrationStats::rejected`] (the failed attempts' evaluations are
    /// in `rhs_evaluations`); the next step starts again from the Courant
    /// estimate. Not redone: a right-hand side that fails at the step's
    /// start, growth past the limit, a failing stable-step estimate, bad
    /// settings. When the halvings run out, the state is the last accepted
    /// one and the error is the last attempt's. What positivity-limited DG runs need: the
    /// Zhang–Shu condition is on the element means of each stage, which a
    /// step sized on its start state can violate where a strong wave
    /// arrives (or an artificial viscosity switches on) within the step.
    CourantRetry {
        /// Courant number.
        courant: f64,
        /// Largest number of halvings of one step.
        halvings: u32,
    },
}

/// Largest [`TimeStep::CourantRetry`] halvings (a step of 2⁻⁶⁰ of its estimate is round-off).
pub const MAX_STEP_HALVINGS: u32 = 60;

/// Whether a step from `t` that failed with `e` may be redone smaller: the
/// system refused a stage or the result, not a setting, and not the step's
/// start (a right-hand side that fails at `t` fails at any step size).
fn retryable(e: &OdeError, t: f64) -> bool {
    match e {
        OdeError::Rhs { time, .. } => *time != t,
        OdeError::Limiter { .. } | OdeError::NonFinite { .. } => true,
        _ => false,
    }
}

/// A one-step integrator driven by [`TimeStep`].
pub trait TimeIntegrator {
    /// Order of accuracy.
    fn order(&self) -> usize;

    /// Advances `y` from `t0` to `t1`; the counters of this call.
    fn advance<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        step: TimeStep,
    ) -> Result<IntegrationStats, OdeError>;
}

/// The Courant-number loop: `step(sys, y, t, h, bound)` until `t1`; with
/// `halvings`, a failed step is redone from its start at half the size at
/// most that many times in a row. Returns the number of redone steps.
pub(crate) fn courant_steps<S: OdeSystem>(
    sys: &mut S,
    y: &mut [f64],
    (n, growth): (usize, Option<f64>),
    (t0, t1, courant, halvings): (f64, f64, f64, Option<u32>),
    mut step: impl FnMut(&mut S, &mut [f64], f64, f64, (f64, f64)) -> Result<(), OdeError>,
) -> Result<u64, OdeError> {
    check_size(n, y.len())?;
    if !(t1 >= t0) || !t0.is_finite() || !t1.is_finite() {
        return Err(OdeError::InvalidParameter { field: "t_end", reason: format!("[{t0}, {t1}] is not an interval") });
    }
    if !(courant > 0.0 && courant.is_finite()) {
        return Err(OdeError::InvalidParameter {
            field: "courant",
            reason: format!("{courant} must be positive and finite"),
        });
    }
    if let Some(h) = halvings.filter(|&h| h > MAX_STEP_HALVINGS) {
        return Err(OdeError::InvalidParameter {
            field: "halvings",
            reason: format!("{h} is above {MAX_STEP_HALVINGS}"),
        });
    }
    let bound = growth_bound(y, growth);
    check_bounded(t0, y, bound)?;
    // The start of the step, kept only when a failed step may be redone (one allocation per call).
    let mut start = if halvings.is_some() { y.to_vec() } else { Vec::new() };
    let mut redone = 0;
    let mut t = t0;
    while t < t1 {
        let stable = sys.stable_step(t, y).map_err(|e| OdeError::rhs(t, e))?;
        let h = courant * stable;
        if !(h > 0.0) {
            return Err(OdeError::InvalidParameter {
                field: "courant",
                reason: format!("the system's stable step at t = {t:e} s is {stable:e} s, not positive"),
            });
        }
        if !h.is_finite() {
            return Err(OdeError::InvalidParameter {
                field: "courant",
                reason: format!(
                    "the system sets no step limit at t = {t:e} s (stable step {stable:e} s); use a fixed step"
                ),
            });
        }
        // The last step ends at t1 exactly; a step within round-off of the end takes it there.
        let last = t + h >= t1 - 1e-14 * t1.abs().max(1.0);
        let hh = if last { t1 - t } else { h };
        if !last && t + hh <= t {
            return Err(OdeError::StepSizeTooSmall { time: t, step: hh, min: t.abs() * f64::EPSILON });
        }
        let Some(max) = halvings else {
            step(sys, y, t, hh, bound)?;
            t = if last { t1 } else { t + hh };
            continue;
        };
        start.copy_from_slice(y);
        let (mut hh, mut last, mut k) = (hh, last, 0);
        loop {
            match step(sys, y, t, hh, bound) {
                Ok(()) => break,
                Err(e) if k < max && retryable(&e, t) => {
                    y.copy_from_slice(&start);
                    (hh, last, k) = (0.5 * hh, false, k + 1);
                    redone += 1;
                    if t + hh <= t {
                        return Err(OdeError::StepSizeTooSmall { time: t, step: hh, min: t.abs() * f64::EPSILON });
                    }
                }
                // Out of halvings, or not a refused state: the last accepted state, and the last attempt's error.
                Err(e) => {
                    y.copy_from_slice(&start);
                    return Err(e);
                }
            }
        }
        t = if last { t1 } else { t + hh };
    }
    Ok(redone)
}

/// The fixed step is the integrator's own `integrate`; the Courant step runs
/// its `step_bounded` in [`courant_steps`]. Both families share this shape.
macro_rules! one_step_integrator {
    ($ty:ty, |$s:ident| $order:expr) => {
        impl TimeIntegrator for $ty {
            fn order(&self) -> usize {
                let $s = self;
                $order
            }

            fn advance<S: OdeSystem>(
                &mut self,
                sys: &mut S,
                y: &mut [f64],
                t0: f64,
                t1: f64,
                step: TimeStep,
            ) -> Result<IntegrationStats, OdeError> {
                match step {
                    TimeStep::Fixed(dt) => self.integrate(sys, y, t0, t1, dt, None),
                    TimeStep::Courant(c) => self.advance_courant(sys, y, (t0, t1, c, None)),
                    TimeStep::CourantRetry { courant, halvings } => {
                        self.advance_courant(sys, y, (t0, t1, courant, Some(halvings)))
                    }
                }
            }
        }

        impl $ty {
            /// The Courant-number arms of [`TimeIntegrator::advance`].
            fn advance_courant<S: OdeSystem>(
                &mut self,
                sys: &mut S,
                y: &mut [f64],
                (t0, t1, c, halvings): (f64, f64, f64, Option<u32>),
            ) -> Result<IntegrationStats, OdeError> {
                let before = self.stats();
                let size = (self.size(), self.growth_limit());
                let redone = courant_steps(sys, y, size, (t0, t1, c, halvings), |sys, y, t, h, b| {
                    self.step_bounded(sys, t, y, h, None, b)
                })?;
                self.count_redone(redone);
                Ok(stats_since(self.stats(), before))
            }
        }
    };
}

one_step_integrator!(ExplicitRungeKutta, |s| s.tableau().order);
one_step_integrator!(LowStorageRk, |s| s.order);

impl From<super::AbmStats> for IntegrationStats {
    /// The common counters (accepted and rejected steps, right-hand sides)
    /// of an Adams integration.
    fn from(s: super::AbmStats) -> Self {
        IntegrationStats { steps: s.steps, rejected: s.rejected, rhs_evaluations: s.rhs_evaluations }
    }
}
