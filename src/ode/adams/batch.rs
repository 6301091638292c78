//! Batched Adams integration of many independent small systems (millions of
//! particles), in structure-of-arrays storage: times, steps, states,
//! histories each in one flat array. Every system has its own step size and
//! history; systems run in parallel (rayon), and since no value crosses
//! systems the results are bitwise independent of the number of threads.

use super::method::{Method, View, Workspace, integrate_view};
use super::params::{AbmOutcome, AbmParams, AbmStats, HIST_LEN};
use crate::ode::{EventFunction, OdeError, OdeSystem};
use rayon::prelude::*;

/// A family of independent systems of equal size, indexed by system number.
pub trait BatchSystem: Sync {
    /// Size of each system.
    fn dim(&self) -> usize;
    /// $\mathbf f_i(t, \mathbf y)$ of system `i`; an error (a message, the
    /// batch adds the time) fails that system alone.
    fn rhs(&self, i: usize, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String>;
    /// Number of event functions per system (0 by default).
    fn n_events(&self) -> usize {
        0
    }
    /// Event functions of system `i` (accepted events stop the system).
    fn events(&self, _i: usize, _t: f64, _y: &[f64], _g: &mut [f64]) {}
    /// Direction of event `k` (see [`EventFunction::direction`]).
    fn event_direction(&self, _k: usize) -> i8 {
        0
    }
    /// Whether a located crossing of event `k` of system `i` counts (see [`EventFunction::accept`]).
    fn accept_event(&self, _i: usize, _k: usize, _t: f64, _y: &[f64]) -> bool {
        true
    }
    /// The largest step of system `i` from `(t, y)` (see [`OdeSystem::max_step`]; default none).
    fn max_step(&self, _i: usize, _t: f64, _y: &[f64]) -> f64 {
        f64::INFINITY
    }
}

/// How one system of a batch ended.
#[derive(Clone, Debug, PartialEq)]
pub enum BatchOutcome {
    /// Not integrated yet.
    Pending,
    /// Reached the end time.
    Reached,
    /// Stopped at event `index` at time `t`.
    Event {
        /// Event function.
        index: usize,
        /// Time (s).
        t: f64,
    },
    /// Failed (the message names time and cause).
    Failed(String),
}

struct One<'a, B> {
    sys: &'a B,
    i: usize,
}

/// A failed right-hand side of one system of a batch.
#[derive(Debug, thiserror::Error)]
#[error("system {system} at t = {time:e} s: {message}")]
pub(super) struct BatchRhsError {
    pub(super) system: usize,
    pub(super) time: f64,
    pub(super) message: String,
}

impl<B: BatchSystem> OdeSystem for One<'_, B> {
    type Error = BatchRhsError;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
        self.sys.rhs(self.i, t, y, dy).map_err(|message| BatchRhsError { system: self.i, time: t, message })
    }
    fn max_step(&self, t: f64, y: &[f64]) -> f64 {
        self.sys.max_step(self.i, t, y)
    }
}

impl<B: BatchSystem> EventFunction for One<'_, B> {
    fn len(&self) -> usize {
        self.sys.n_events()
    }
    fn eval(&self, t: f64, y: &[f64], g: &mut [f64]) {
        self.sys.events(self.i, t, y, g);
    }
    fn direction(&self, k: usize) -> i8 {
        self.sys.event_direction(k)
    }
    fn accept(&self, k: usize, t: f64, y: &[f64]) -> bool {
        self.sys.accept_event(self.i, k, t, y)
    }
}

/// Structure-of-arrays state of a batch of systems.
pub struct AdamsBatch {
    method: Method,
    n: usize,
    /// Time of each system (s).
    pub t: Vec<f64>,
    /// State of each system, `n` values each.
    pub y: Vec<f64>,
    h: Vec<f64>,
    y_prev: Vec<f64>,
    hist_t: Vec<f64>,
    hist_f: Vec<f64>,
    count: Vec<u32>,
    last_startup: Vec<bool>,
    stiff_run: Vec<u32>,
    /// Outcome of each system.
    pub outcome: Vec<BatchOutcome>,
}

impl AdamsBatch {
    /// A batch of systems of size `n` with initial times `t0` and states `y0`
    /// (`n` values per system).
    pub fn new(n: usize, params: AbmParams, t0: Vec<f64>, y0: Vec<f64>) -> Result<Self, OdeError> {
        let m = t0.len();
        if y0.len() != m * n {
            return Err(OdeError::InvalidParameter {
                field: "y0",
                reason: format!("{} values for {m} systems of size {n}", y0.len()),
            });
        }
        Ok(Self {
            method: Method::new(params)?,
            n,
            t: t0,
            y: y0,
            h: vec![0.0; m],
            y_prev: vec![0.0; m * n],
            hist_t: vec![0.0; m * HIST_LEN],
            hist_f: vec![0.0; m * HIST_LEN * n],
            count: vec![0; m],
            last_startup: vec![true; m],
            stiff_run: vec![0; m],
            outcome: vec![BatchOutcome::Pending; m],
        })
    }

    /// Number of systems.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Integrates every system to `t_end` (or its first event); returns the
    /// summed counters. Systems run in parallel on the current rayon pool.
    /// Systems that reached an earlier end time continue from it (with their
    /// history), so a run can be split into segments; stopped and failed
    /// systems stay as they are.
    ///
    /// An error (and nothing integrated) if `sys` has another size than the batch.
    pub fn integrate<B: BatchSystem>(&mut self, sys: &B, t_end: f64) -> Result<AbmStats, OdeError> {
        crate::ode::check_size(self.n, sys.dim())?;
        let (n, method, ne) = (self.n, self.method, sys.n_events());
        let chunks = self
            .t
            .par_iter_mut()
            .zip(self.h.par_iter_mut())
            .zip(self.y.par_chunks_mut(n))
            .zip(self.y_prev.par_chunks_mut(n))
            .zip(self.hist_t.par_chunks_mut(HIST_LEN))
            .zip(self.hist_f.par_chunks_mut(HIST_LEN * n))
            .zip(self.count.par_iter_mut())
            .zip(self.last_startup.par_iter_mut())
            .zip(self.stiff_run.par_iter_mut())
            .zip(self.outcome.par_iter_mut())
            .enumerate();
        Ok(chunks
            .fold(
                || (Workspace::new(n, ne), AbmStats::default()),
                |(mut ws, mut stats),
                 (i, (((((((((t, h), y), y_prev), hist_t), hist_f), count), last), run), outcome))| {
                    if matches!(outcome, BatchOutcome::Pending | BatchOutcome::Reached) {
                        let mut v = View { t, h, y, y_prev, hist_t, hist_f, count, last_startup: last, stiff_run: run };
                        let mut one = One { sys, i };
                        let mut ev = One { sys, i };
                        let events: Option<&mut dyn EventFunction> = if ne > 0 { Some(&mut ev) } else { None };
                        *outcome =
                            match integrate_view(&method, &mut one, &mut v, &mut ws, &mut stats, t_end, events, None) {
                                Ok(AbmOutcome::Reached) => BatchOutcome::Reached,
                                Ok(AbmOutcome::Event(hit)) => BatchOutcome::Event { index: hit.index, t: hit.t },
                                Err(e) => BatchOutcome::Failed(e.to_string()),
                            };
                    }
                    (ws, stats)
                },
            )
            .map(|(_, s)| s)
            .reduce(AbmStats::default, |mut a, b| {
                a.add(&b);
                a
            }))
    }
}
