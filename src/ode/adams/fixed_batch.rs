//! Fixed-step Adams integration of many independent systems on one time
//! grid, a block of systems at a time.
//!
//! With equal steps $h$ the Adams weights are constants: the predictor is
//! $\mathbf y^{p} = \mathbf y_n + h \sum_{j=0}^{k-1} \beta_j \mathbf f_{n-j}$
//! and the corrector
//! $\mathbf y_{n+1} = \mathbf y_n + h\big(\alpha_0 \mathbf f(t_{n+1}, \mathbf y^{*}) +
//! \sum_{j=1}^{k-1} \alpha_j \mathbf f_{n+1-j}\big)$, with the classical
//! tables $\beta$, $\alpha$ ([`adams_bashforth`](super::adams_bashforth),
//! [`adams_moulton`](super::adams_moulton); Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, §III.1). Nothing per step depends on the system, so the
//! systems are stored component-major in blocks (`y[c * len + j]`: component
//! `c` of the block's system `j`) and every operation of a step runs over the
//! lanes of a block: the predictor and corrector are a few multiply–adds per
//! value that the compiler vectorises, and a [`BlockSystem`] evaluates the
//! right-hand side of a whole block in one call. Each block runs through all
//! the steps of a call while its data (state, $k$ history rows, scratch) stay
//! in cache, so the run is bound by arithmetic, not by memory bandwidth.
//!
//! **Start-up**: the first $k - 1$ steps are classical fourth-order
//! Runge–Kutta steps of the same $h$ (three new stages each, plus $f$ at the
//! new point for the history); their local error $O(h^5)$ keeps the global
//! order $k \le 5$ of the Adams steps. A PECE run of $N$ grid steps costs
//! $1 + 2N + 2(k-1)$ evaluations (plus 2 for an end step off the grid, 4
//! during start-up).
//!
//! **End times off the grid**: the state lives on the grid
//! $t_0 + n h$. [`AdamsFixedBatch::integrate`] advances it to the last grid
//! point at or before `t_end` and, if `t_end` lies between grid points at
//! $t_n + \theta h$, takes the next grid step without keeping it and reports
//! its dense output at $\theta$ (the Adams step's interpolating polynomial,
//! order $k$; cubic Hermite during start-up); events count up to $\theta$.
//! The next call continues on the grid and takes that step again, so a run
//! split into calls at any times stops and ends bitwise where one call would
//! (the right-hand side is evaluated up to one step past `t_end`).
//!
//! **Per system**: events (located as in [`AdamsBatch`](super::AdamsBatch),
//! from the corrector's interpolating polynomial, after start-up steps from
//! cubic Hermite interpolation), failures (a failed right-hand
//! side, a non-finite state, the step budget, and with
//! [`StiffnessPolicy::Fail`](super::StiffnessPolicy::Fail) a stability-limited step) stop that system
//! alone, at its last good state. Its lane stays in the block's arithmetic
//! (its history zeroed, so its values stay at that state): a
//! [`BlockSystem`] still sees it, and [`LaneFailures::is_active`] tells. Since no value
//! crosses systems and the arithmetic of a lane does not depend on its block,
//! results are bitwise independent of the block size and of the thread count.
//!
//! The variable-step, error-controlled integrator is [`AdamsBatch`](super::AdamsBatch);
//! this path is for runs on equal steps, where it gives the same order at a
//! fraction of the cost.

use super::fixed_block_step::{Block, Call, Scratch};
use super::method::Method;
use super::params::{AbmParams, AbmStats, StepControl};
use super::{BatchOutcome, BatchSystem};
use crate::ode::OdeError;
use rayon::prelude::*;

/// A family of independent systems of equal size whose right-hand side is
/// evaluated a block of systems at a time.
pub trait BlockSystem: Sync {
    /// Size of each system.
    fn dim(&self) -> usize;
    /// $\mathbf f$ of systems `first .. first + len` at time `t`, where
    /// `len = y.len() / dim()`: `y[c * len + j]` is component `c` of system
    /// `first + j`, and so is `dy`. A system whose right-hand side fails is
    /// reported through `failures` (the others in the block are still wanted).
    /// Lanes of stopped systems are included, with finite values near their
    /// last state that are never used ([`LaneFailures::is_active`] tells).
    fn rhs(&self, first: usize, t: f64, y: &[f64], dy: &mut [f64], failures: &mut LaneFailures<'_>);
    /// Number of event functions per system (0 by default).
    fn n_events(&self) -> usize {
        0
    }
    /// Event functions of system `i` at state `y` (one system, `dim()` values;
    /// accepted events stop the system).
    fn events(&self, _i: usize, _t: f64, _y: &[f64], _g: &mut [f64]) {}
    /// Direction of event `k` (see [`EventFunction::direction`](crate::ode::EventFunction::direction)).
    fn event_direction(&self, _k: usize) -> i8 {
        0
    }
    /// Whether a located crossing of event `k` of system `i` counts.
    fn accept_event(&self, _i: usize, _k: usize, _t: f64, _y: &[f64]) -> bool {
        true
    }
}

/// Where a [`BlockSystem`] reports the systems of a block whose right-hand
/// side failed.
pub struct LaneFailures<'a> {
    pub(super) active: &'a [bool],
    pub(super) time: f64,
    pub(super) list: &'a mut Vec<(usize, f64, String)>,
}

impl LaneFailures<'_> {
    /// Whether lane `j` of the block is still integrated (a system may skip
    /// the work for the others; their values are not used).
    pub fn is_active(&self, j: usize) -> bool {
        self.active.get(j).copied().unwrap_or(false)
    }

    /// Lane `j` failed with `message` (built only if the lane is still active).
    pub fn fail(&mut self, j: usize, message: impl FnOnce() -> String) {
        if self.is_active(j) && !self.list.iter().any(|e| e.0 == j) {
            self.list.push((j, self.time, message()));
        }
    }
}

/// The largest system [`EachSystem`] adapts (its per-lane buffers live on the stack).
pub const EACH_SYSTEM_MAX_DIM: usize = 32;

/// A [`BatchSystem`] (one system per call) as a [`BlockSystem`]: each lane
/// is gathered, evaluated and scattered, so any batch system runs on the
/// fixed-step path, with its constant weights but without vectorised
/// right-hand sides. The system's step limit ([`BatchSystem::max_step`]) is
/// not used: fixed steps ignore it, as in [`AdamsBatch`](super::AdamsBatch).
pub struct EachSystem<'a, B> {
    system: &'a B,
}

impl<'a, B: BatchSystem> EachSystem<'a, B> {
    /// The adapter; an error if the system has more than
    /// [`EACH_SYSTEM_MAX_DIM`] components.
    pub fn new(system: &'a B) -> Result<Self, OdeError> {
        let n = system.dim();
        if !(1..=EACH_SYSTEM_MAX_DIM).contains(&n) {
            return Err(OdeError::InvalidParameter {
                field: "dim",
                reason: format!("{n} components; the per-system adapter takes 1..={EACH_SYSTEM_MAX_DIM}"),
            });
        }
        Ok(Self { system })
    }
}

impl<B: BatchSystem> BlockSystem for EachSystem<'_, B> {
    fn dim(&self) -> usize {
        self.system.dim()
    }
    fn rhs(&self, first: usize, t: f64, y: &[f64], dy: &mut [f64], failures: &mut LaneFailures<'_>) {
        let n = self.system.dim();
        let len = y.len() / n;
        let (mut a, mut b) = ([0.0; EACH_SYSTEM_MAX_DIM], [0.0; EACH_SYSTEM_MAX_DIM]);
        for j in 0..len {
            if !failures.is_active(j) {
                continue;
            }
            for c in 0..n {
                a[c] = y[c * len + j];
            }
            match self.system.rhs(first + j, t, &a[..n], &mut b[..n]) {
                Ok(()) => {
                    for c in 0..n {
                        dy[c * len + j] = b[c];
                    }
                }
                Err(message) => failures.fail(j, || message),
            }
        }
    }
    fn n_events(&self) -> usize {
        self.system.n_events()
    }
    fn events(&self, i: usize, t: f64, y: &[f64], g: &mut [f64]) {
        self.system.events(i, t, y, g);
    }
    fn event_direction(&self, k: usize) -> i8 {
        self.system.event_direction(k)
    }
    fn accept_event(&self, i: usize, k: usize, t: f64, y: &[f64]) -> bool {
        self.system.accept_event(i, k, t, y)
    }
}

/// Systems per block unless set ([`AdamsFixedBatch::with_block_size`]): a
/// block holds 13 rows of 128 values per component (state, 4 history rows
/// for ABM4, 8 scratch rows), 26 KiB for 2 components, within a 32 KiB
/// level-1 cache; the measured speed is flat from 64 to 512 (`docs/performance.md`).
pub const DEFAULT_BLOCK_SIZE: usize = 128;

/// A batch of independent systems integrated on one grid of equal steps with
/// constant Adams weights (see the module documentation).
pub struct AdamsFixedBatch {
    pub(super) method: Method,
    pub(super) n: usize,
    m: usize,
    lanes: usize,
    pub(super) h: f64,
    pub(super) t0: f64,
    /// Grid steps taken.
    pub(super) steps: u64,
    pub(super) head: usize,
    pub(super) filled: usize,
    last_end: f64,
    n_events: Option<usize>,
    grid_y: Vec<f64>,
    hist: Vec<f64>,
    active: Vec<bool>,
    stiff_run: Vec<u32>,
    g_old: Vec<f64>,
    t: Vec<f64>,
    y: Vec<f64>,
    outcome: Vec<BatchOutcome>,
}

impl AdamsFixedBatch {
    /// A batch of systems of size `n` starting at time `t0` from `y0` (`n`
    /// values per system, one system after the other), with the order, mode,
    /// stiffness policy, step budget and event tolerance of `params`, whose
    /// control must be [`StepControl::Fixed`].
    pub fn new(n: usize, params: AbmParams, t0: f64, y0: Vec<f64>) -> Result<Self, OdeError> {
        let method = Method::new(params)?;
        let StepControl::Fixed { h } = params.control else {
            return Err(OdeError::InvalidParameter {
                field: "control",
                reason: "the fixed-step batch needs StepControl::Fixed; AdamsBatch takes adaptive steps".into(),
            });
        };
        if n == 0 {
            return Err(OdeError::InvalidParameter {
                field: "n",
                reason: "systems need at least one component".into(),
            });
        }
        if !t0.is_finite() {
            return Err(OdeError::InvalidParameter { field: "t0", reason: format!("{t0} is not a finite time") });
        }
        if !y0.len().is_multiple_of(n) {
            return Err(OdeError::InvalidParameter {
                field: "y0",
                reason: format!("{} values are not a whole number of systems of size {n}", y0.len()),
            });
        }
        if let Some(i) = y0.iter().position(|v| !v.is_finite()) {
            return Err(OdeError::InvalidParameter {
                field: "y0",
                reason: format!("value {i} (system {}, component {}) is {}", i / n, i % n, y0[i]),
            });
        }
        let m = y0.len() / n;
        let k = params.order;
        let mut b = Self {
            method,
            n,
            m,
            lanes: DEFAULT_BLOCK_SIZE,
            h,
            t0,
            steps: 0,
            head: 0,
            filled: 0,
            last_end: t0,
            n_events: None,
            grid_y: vec![0.0; m * n],
            hist: vec![0.0; m * n * k],
            active: vec![true; m],
            stiff_run: vec![0; m],
            g_old: Vec::new(),
            t: vec![t0; m],
            y: y0,
            outcome: vec![BatchOutcome::Pending; m],
        };
        b.transpose_in();
        Ok(b)
    }

    /// The same batch with blocks of `lanes` systems (before the first
    /// integration; results do not depend on it, only the speed does).
    pub fn with_block_size(mut self, lanes: usize) -> Result<Self, OdeError> {
        if lanes == 0 {
            return Err(OdeError::InvalidParameter {
                field: "lanes",
                reason: "a block holds at least 1 system".into(),
            });
        }
        if self.filled > 0 {
            return Err(OdeError::InvalidParameter {
                field: "lanes",
                reason: "the block size is set before the first integration".into(),
            });
        }
        // More lanes than systems would only allocate scratch that is never used.
        self.lanes = lanes.min(self.m.max(1));
        self.transpose_in();
        Ok(self)
    }

    fn transpose_in(&mut self) {
        let (n, b) = (self.n, self.lanes);
        for (blk, chunk) in self.grid_y.chunks_mut(n * b).enumerate() {
            let len = chunk.len() / n;
            for j in 0..len {
                for c in 0..n {
                    chunk[c * len + j] = self.y[(blk * b + j) * n + c];
                }
            }
        }
    }

    /// Number of systems.
    pub fn len(&self) -> usize {
        self.m
    }

    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.m == 0
    }

    /// Time of each system (s): the last end time, or where it stopped.
    pub fn t(&self) -> &[f64] {
        &self.t
    }

    /// State of each system (`n` values each) at its time [`t`](Self::t).
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// How each system ended.
    pub fn outcome(&self) -> &[BatchOutcome] {
        &self.outcome
    }

    /// The time grid's step (s).
    pub fn step(&self) -> f64 {
        self.h
    }

    /// Integrates every running system to `t_end` (or its first event);
    /// returns the summed counters. Blocks run in parallel on the current
    /// rayon pool. Stopped and failed systems stay as they are.
    ///
    /// Errors (and nothing integrated): `sys` of another size or with
    /// another number of events than before, `t_end` not finite or before
    /// the batch's last end time. With more grid steps to `t_end` than
    /// `max_steps`, the call takes `max_steps` steps and the systems still
    /// running fail there with the step budget's message.
    pub fn integrate<S: BlockSystem>(&mut self, sys: &S, t_end: f64) -> Result<AbmStats, OdeError> {
        crate::ode::check_size(self.n, sys.dim())?;
        let ne = sys.n_events();
        if let Some(prev) = self.n_events
            && prev != ne
        {
            return Err(OdeError::InvalidParameter {
                field: "n_events",
                reason: format!("{ne} event functions; the batch was integrated with {prev}"),
            });
        }
        if !(t_end.is_finite() && t_end >= self.last_end) {
            return Err(OdeError::InvalidParameter {
                field: "t_end",
                reason: format!("{t_end} s is not a finite time at or after the batch's time {} s", self.last_end),
            });
        }
        // Grid steps and the off-grid fraction from t0, so that they do not
        // depend on how a run was split into calls.
        let r = ((t_end - self.t0) / self.h).max(0.0);
        // On the grid within 1e-9 of a step, or the round-off of r if larger.
        let snap = 1e-9f64.max(8.0 * f64::EPSILON * r);
        let total = (r + snap).floor().max(self.steps as f64);
        let theta = if r - total < snap { 0.0 } else { r - total };
        let full = (total - self.steps as f64) as u64;
        let budget = self.method.p.max_steps;
        if self.n_events.is_none() {
            self.n_events = Some(ne);
            self.g_old = vec![0.0; self.m * ne];
        }
        let k = self.method.p.order;
        let call = Call::new(self, ne, full.min(budget), full > budget, theta, t_end);
        let (n, b) = (self.n, self.lanes);
        let gw = (ne * b).max(1);
        let mut g_dummy;
        let g_old: &mut [f64] = if ne > 0 {
            &mut self.g_old
        } else {
            g_dummy = vec![0.0; self.m.div_ceil(b)];
            &mut g_dummy
        };
        let blocks = self
            .grid_y
            .par_chunks_mut(n * b)
            .zip(self.hist.par_chunks_mut(n * b * k))
            .zip(self.active.par_chunks_mut(b))
            .zip(self.stiff_run.par_chunks_mut(b))
            .zip(g_old.par_chunks_mut(gw))
            .zip(self.outcome.par_chunks_mut(b))
            .zip(self.t.par_chunks_mut(b))
            .zip(self.y.par_chunks_mut(n * b))
            .enumerate();
        let stats = blocks
            .fold(
                || (Scratch::new(n, b, ne), AbmStats::default()),
                |(mut ws, mut stats), (i, (((((((y, hist), active), stiff_run), g_old), outcome), t_pub), y_pub))| {
                    let len = active.len();
                    let mut blk = Block { first: i * b, len, y, hist, active, stiff_run, g_old, outcome, t_pub, y_pub };
                    call.run(sys, &mut blk, &mut ws, &mut stats);
                    (ws, stats)
                },
            )
            .map(|(_, s)| s)
            .reduce(AbmStats::default, |mut a, b| {
                a.add(&b);
                a
            });
        let pushes = u64::from(self.filled == 0) + call.full;
        self.head = ((self.head as u64 + pushes) % k as u64) as usize;
        self.filled = (self.filled as u64 + pushes).min(k as u64) as usize;
        self.steps += call.full;
        self.last_end = t_end;
        Ok(stats)
    }
}
