//! Settings, counters and outcomes of Adams integration.

use crate::ode::events::EventHit;
use serde::{Deserialize, Serialize};

/// Highest order supported.
pub const MAX_ORDER: usize = 5;
pub(crate) const HIST: usize = MAX_ORDER + 1;
/// History length per system (entries of times and of f).
pub(crate) const HIST_LEN: usize = HIST;

/// Predictor–corrector mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[non_exhaustive]
pub enum AbmMode {
    /// Adams–Bashforth alone (predict, evaluate); fixed steps only, since
    /// Milne's error estimate needs the corrector.
    Explicit,
    /// Predict, evaluate, correct: one evaluation per step.
    Pec,
    /// Predict, evaluate, correct, evaluate: two evaluations per step.
    Pece,
    /// P(EC)^m E: the corrector iterated `m` ≥ 1 times, then a final evaluation.
    Iterated(u8),
}

impl AbmMode {
    /// Corrector applications per step: 0 for Adams–Bashforth alone, 1 for
    /// PEC and PECE, $m$ for P(EC)^m E.
    pub fn corrections(self) -> usize {
        match self {
            AbmMode::Explicit => 0,
            AbmMode::Pec | AbmMode::Pece => 1,
            AbmMode::Iterated(m) => m as usize,
        }
    }
}

impl std::fmt::Display for AbmMode {
    /// `AB`, `PEC`, `PECE`, `P(EC)^mE`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AbmMode::Explicit => f.write_str("AB"),
            AbmMode::Pec => f.write_str("PEC"),
            AbmMode::Pece => f.write_str("PECE"),
            AbmMode::Iterated(m) => write!(f, "P(EC)^{m}E"),
        }
    }
}

/// Fixed or adaptive steps.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum StepControl {
    /// Constant step `h` (s), the last one shortened to hit the end time.
    Fixed {
        /// Step (s).
        h: f64,
    },
    /// Error-controlled steps (weighted RMS norm, as for the Runge–Kutta pairs).
    Adaptive {
        /// Absolute tolerance.
        atol: f64,
        /// Relative tolerance.
        rtol: f64,
        /// First step (s), or automatic.
        initial_step: Option<f64>,
        /// Largest step (s).
        max_step: f64,
        /// Smallest step (s).
        min_step: f64,
    },
}

impl StepControl {
    /// Error-controlled steps with tolerances `atol`, `rtol`, an automatic first
    /// step and no step limits.
    pub const fn adaptive(atol: f64, rtol: f64) -> Self {
        StepControl::Adaptive { atol, rtol, initial_step: None, max_step: f64::INFINITY, min_step: 0.0 }
    }
}

/// What to do when the step is limited by stability rather than accuracy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum StiffnessPolicy {
    /// Do not estimate.
    Ignore,
    /// Count stability-limited steps in [`AbmStats::stiff_steps`].
    Detect,
    /// Return [`OdeError::Stiff`](crate::ode::OdeError::Stiff).
    Fail,
}

impl std::fmt::Display for StiffnessPolicy {
    /// `ignore`, `detect`, `fail`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StiffnessPolicy::Ignore => "ignore",
            StiffnessPolicy::Detect => "detect",
            StiffnessPolicy::Fail => "fail",
        })
    }
}

/// Settings of the Adams integrator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AbmParams {
    /// Order $k$, 1 to [`MAX_ORDER`].
    pub order: usize,
    /// Predictor–corrector mode.
    pub mode: AbmMode,
    /// Step control.
    pub control: StepControl,
    /// Most step attempts.
    pub max_steps: u64,
    /// Stiffness guard.
    pub stiffness: StiffnessPolicy,
    /// Time tolerance of event location (s).
    pub event_tol: f64,
}

impl AbmParams {
    /// The default method (ABM4 PECE, stiffness detection) with adaptive steps
    /// at tolerances `atol`, `rtol`.
    pub fn adaptive(atol: f64, rtol: f64) -> Self {
        Self { control: StepControl::adaptive(atol, rtol), ..Default::default() }
    }
}

impl Default for AbmParams {
    fn default() -> Self {
        Self {
            order: 4,
            mode: AbmMode::Pece,
            control: StepControl::adaptive(1e-8, 1e-8),
            max_steps: 10_000_000,
            stiffness: StiffnessPolicy::Detect,
            event_tol: 1e-12,
        }
    }
}

/// Counters of Adams integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AbmStats {
    /// Accepted steps (start-up included).
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Accepted Dormand–Prince start-up steps.
    pub startup_steps: u64,
    /// Steps flagged as stability-limited.
    pub stiff_steps: u64,
    /// Restarts (after events or on request).
    pub restarts: u64,
}

impl AbmStats {
    pub(crate) fn add(&mut self, o: &AbmStats) {
        self.steps += o.steps;
        self.rejected += o.rejected;
        self.rhs_evaluations += o.rhs_evaluations;
        self.startup_steps += o.startup_steps;
        self.stiff_steps += o.stiff_steps;
        self.restarts += o.restarts;
    }
}

/// How an integration ended.
#[derive(Clone, Debug, PartialEq)]
pub enum AbmOutcome {
    /// The end time was reached.
    Reached,
    /// An event with [`EventAction::Stop`](crate::ode::EventAction::Stop) fired.
    Event(EventHit),
}
