//! The Adams–Bashforth–Moulton integrator for one system.

use super::method::{DenseView, Method, View, Workspace, dense_output, integrate_view};
use super::params::{AbmOutcome, AbmParams, AbmStats, HIST};
use crate::ode::events::{EventFunction, EventHit};
use crate::ode::{OdeError, OdeSystem};

/// The Adams–Bashforth–Moulton integrator for one system of size `n`.
pub struct AdamsBashforthMoulton {
    method: Method,
    n: usize,
    t: f64,
    h: f64,
    y_prev: Vec<f64>,
    hist_t: Vec<f64>,
    hist_f: Vec<f64>,
    count: u32,
    last_startup: bool,
    stiff_run: u32,
    ws: Workspace,
    stats: AbmStats,
    /// Events with [`EventAction::Continue`](crate::ode::EventAction::Continue) recorded so far.
    pub recorded_events: Vec<EventHit>,
}

impl AdamsBashforthMoulton {
    /// An integrator for systems of size `n`.
    pub fn new(n: usize, params: AbmParams) -> Result<Self, OdeError> {
        Ok(Self {
            method: Method::new(params)?,
            n,
            t: 0.0,
            h: 0.0,
            y_prev: vec![0.0; n],
            hist_t: vec![0.0; HIST],
            hist_f: vec![0.0; HIST * n],
            count: 0,
            last_startup: true,
            stiff_run: 0,
            ws: Workspace::new(n, 0),
            stats: AbmStats::default(),
            recorded_events: Vec::new(),
        })
    }

    /// The settings.
    pub fn params(&self) -> &AbmParams {
        &self.method.p
    }

    /// The real stability interval of the method (PECE etc. as configured).
    pub fn stability_interval(&self) -> f64 {
        self.method.stability
    }

    /// Counters since construction.
    pub fn stats(&self) -> AbmStats {
        self.stats
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current (or next proposed) step size (s).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// Forgets the history: the next step starts afresh (use after a
    /// discontinuity of the right-hand side or a change of the state).
    pub fn restart(&mut self) {
        if self.count > 0 {
            self.stats.restarts += 1;
        }
        self.count = 0;
    }

    /// Integrates `y` from `t0` to `t_end`. If the integrator was used before
    /// and `t0` equals its current time, the history is kept (continuation);
    /// otherwise it starts afresh.
    pub fn integrate<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t0: f64,
        y: &mut [f64],
        t_end: f64,
        events: Option<&mut dyn EventFunction>,
    ) -> Result<AbmOutcome, OdeError> {
        crate::ode::check_size(self.n, y.len())?;
        if sys.limits() {
            // A limited state would not match the history the multistep formula extrapolates.
            return Err(OdeError::InvalidParameter {
                field: "system",
                reason: "the system has stage limiters, which the Adams integrator does not apply; use a Runge-Kutta integrator".into(),
            });
        }
        if t0 != self.t {
            self.t = t0;
            self.count = 0;
        }
        let n_events = events.as_ref().map_or(0, |e| e.len());
        if self.ws.g_old.len() != n_events {
            self.ws = Workspace::new(self.n, n_events);
        }
        let mut v = View {
            t: &mut self.t,
            h: &mut self.h,
            y,
            y_prev: &mut self.y_prev,
            hist_t: &mut self.hist_t,
            hist_f: &mut self.hist_f,
            count: &mut self.count,
            last_startup: &mut self.last_startup,
            stiff_run: &mut self.stiff_run,
        };
        integrate_view(
            &self.method,
            sys,
            &mut v,
            &mut self.ws,
            &mut self.stats,
            t_end,
            events,
            Some(&mut self.recorded_events),
        )
    }

    /// Dense output at `t` within the last accepted step, given the current state `y_now`.
    pub fn dense(&self, t: f64, y_now: &[f64], out: &mut [f64]) {
        let v = DenseView {
            y: y_now,
            y_prev: &self.y_prev,
            hist_t: &self.hist_t,
            hist_f: &self.hist_f,
            count: self.count,
            last_startup: self.last_startup,
        };
        dense_output(&self.method, &v, t, out);
    }
}
