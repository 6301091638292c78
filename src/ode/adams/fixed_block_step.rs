//! One call of [`AdamsFixedBatch::integrate`](super::AdamsFixedBatch::integrate)
//! on one block of systems: the start, the grid steps (Runge–Kutta start-up,
//! then Adams with constant weights), the off-grid end step, and per lane the
//! failures, the stiffness guard and the events (see the module documentation
//! of the fixed-step batch).

use super::BatchOutcome;
use super::block_kernels::{LaneStep, Ring, all_finite, combine, correct, predict, rk4_combine};
use super::coefficients::{adams_bashforth, adams_moulton, to_f64};
use super::fixed_batch::{AdamsFixedBatch, BlockSystem, LaneFailures};
use super::method::{Method, lagrange_integrals};
use super::params::{AbmStats, MAX_ORDER, StiffnessPolicy};
use crate::ode::OdeError;
use crate::ode::events::{crosses, direction_ok, illinois};

/// One block's slices of the batch's arrays.
pub(super) struct Block<'a> {
    pub(super) first: usize,
    pub(super) len: usize,
    pub(super) y: &'a mut [f64],
    pub(super) hist: &'a mut [f64],
    pub(super) active: &'a mut [bool],
    pub(super) stiff_run: &'a mut [u32],
    pub(super) g_old: &'a mut [f64],
    pub(super) outcome: &'a mut [BatchOutcome],
    pub(super) t_pub: &'a mut [f64],
    pub(super) y_pub: &'a mut [f64],
}

impl Block<'_> {
    /// Lane `j` fails at time `t` at its last kept state (the block's `y`).
    fn fail(&mut self, n: usize, j: usize, t: f64, message: String) {
        let len = self.len;
        self.active[j] = false;
        self.outcome[j] = BatchOutcome::Failed(message);
        self.t_pub[j] = t;
        for c in 0..n {
            self.y_pub[j * n + c] = self.y[c * len + j];
        }
    }

    /// Stops lane `j` at time `t` with state `state(c)` and `outcome`.
    fn stop(&mut self, n: usize, j: usize, t: f64, state: impl Fn(usize) -> f64, outcome: BatchOutcome) {
        self.active[j] = false;
        self.outcome[j] = outcome;
        self.t_pub[j] = t;
        for c in 0..n {
            self.y_pub[j * n + c] = state(c);
        }
    }
}

/// Scratch buffers of one thread, each one block of values.
pub(super) struct Scratch {
    yp: Vec<f64>,
    yc: Vec<f64>,
    yin: Vec<f64>,
    fp: Vec<f64>,
    f_new: Vec<f64>,
    stages: [Vec<f64>; 3],
    acc: [Vec<f64>; 2],
    failures: Vec<(usize, f64, String)>,
    was_active: Vec<bool>,
    lane: LaneStep,
    dense: Vec<f64>,
    g_new: Vec<f64>,
    g_tmp: Vec<f64>,
    theta: Vec<f64>,
}

impl Scratch {
    pub(super) fn new(n: usize, lanes: usize, ne: usize) -> Self {
        let v = || vec![0.0; n * lanes];
        Self {
            yp: v(),
            yc: v(),
            yin: v(),
            fp: v(),
            f_new: v(),
            stages: [v(), v(), v()],
            acc: [vec![0.0; lanes], vec![0.0; lanes]],
            failures: Vec::new(),
            was_active: vec![false; lanes],
            lane: LaneStep::new(n),
            dense: vec![0.0; n],
            g_new: vec![0.0; ne],
            g_tmp: vec![0.0; ne],
            theta: vec![f64::INFINITY; ne],
        }
    }
}

/// What one call of [`AdamsFixedBatch::integrate`] does, shared by its blocks.
pub(super) struct Call {
    method: Method,
    n: usize,
    k: usize,
    ne: usize,
    h: f64,
    t0: f64,
    /// Grid steps before the call.
    s0: u64,
    pub(super) full: u64,
    /// Whether `full` was cut to the step budget (the running systems then fail).
    over_budget: bool,
    theta: f64,
    t_end: f64,
    head: usize,
    filled: usize,
    /// `h β_j`, `h α_j` of the grid steps.
    hb: [f64; MAX_ORDER],
    ha: [f64; MAX_ORDER],
    /// Dense output at `θ` of a grid step, `y_n + Σ_r w_r F_r` with the
    /// rows of [`LaneStep`] (h-scaled weights of the polynomial).
    dense_w: [f64; MAX_ORDER],
    /// Cubic Hermite coefficients at `θ` (h00, h10, h01, h11).
    hermite: [f64; 4],
}

/// How a step is taken.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// Classical Runge–Kutta (start-up).
    RungeKutta,
    /// Adams on the grid.
    Grid,
}

impl Call {
    pub(super) fn new(b: &AdamsFixedBatch, ne: usize, full: u64, over_budget: bool, theta: f64, t_end: f64) -> Self {
        let k = b.method.p.order;
        let (mut hb, mut ha) = ([0.0; MAX_ORDER], [0.0; MAX_ORDER]);
        for (j, w) in adams_bashforth(k).into_iter().enumerate() {
            hb[j] = b.h * to_f64(w);
        }
        for (j, w) in adams_moulton(k).into_iter().enumerate() {
            ha[j] = b.h * to_f64(w);
        }
        // Off the grid: the dense output of the step that overshoots t_end, at θ.
        let mut dense_w = [0.0; MAX_ORDER];
        if theta > 0.0 {
            let first = if b.method.corrections() == 0 { 0.0 } else { 1.0 };
            let nodes: [f64; MAX_ORDER] = std::array::from_fn(|r| first - r as f64);
            lagrange_integrals(&nodes[..k], 0.0, theta, &mut dense_w);
            for w in &mut dense_w {
                *w *= b.h;
            }
        }
        let th = theta;
        let hermite = [
            2.0 * th.powi(3) - 3.0 * th * th + 1.0,
            th.powi(3) - 2.0 * th * th + th,
            -2.0 * th.powi(3) + 3.0 * th * th,
            th.powi(3) - th * th,
        ];
        Self {
            method: b.method,
            n: b.n,
            k,
            ne,
            h: b.h,
            t0: b.t0,
            s0: b.steps,
            full,
            over_budget,
            theta,
            t_end,
            head: b.head,
            filled: b.filled,
            hb,
            ha,
            dense_w,
            hermite,
        }
    }

    fn grid_time(&self, step: u64) -> f64 {
        self.t0 + step as f64 * self.h
    }

    /// Every step of the call on one block.
    pub(super) fn run<S: BlockSystem>(&self, sys: &S, b: &mut Block<'_>, ws: &mut Scratch, stats: &mut AbmStats) {
        let (n, len, k) = (self.n, b.len, self.k);
        let row = n * len;
        let (mut head, mut filled) = (self.head, self.filled);
        if filled == 0 {
            // Start: f at (t0, y0) into the first slot, the events' initial values.
            let t = self.t0;
            ws.failures.clear();
            head = (head + 1) % k;
            let slot = &mut b.hist[head * row..(head + 1) * row];
            sys.rhs(b.first, t, b.y, slot, &mut LaneFailures { active: b.active, time: t, list: &mut ws.failures });
            stats.rhs_evaluations += active_count(b.active);
            self.fail_lanes(b, ws, t);
            filled = 1;
            for j in 0..len {
                if b.active[j] && self.ne > 0 {
                    gather(&mut ws.dense, b.y, len, j);
                    sys.events(b.first + j, t, &ws.dense, &mut b.g_old[j * self.ne..(j + 1) * self.ne]);
                }
            }
        }
        for s in 0..self.full {
            if !b.active.iter().any(|&a| a) {
                return;
            }
            let step = self.s0 + s;
            let t = self.grid_time(step);
            let kind = if filled < k { Kind::RungeKutta } else { Kind::Grid };
            ws.was_active[..len].copy_from_slice(b.active);
            self.step(sys, b, ws, stats, t, self.h, kind, head, true);
            // Keep the step: y for running lanes, f for all.
            let new = (head + 1) % k;
            b.hist[new * row..(new + 1) * row].copy_from_slice(&ws.f_new[..row]);
            if b.active.iter().all(|&a| a) {
                b.y.copy_from_slice(&ws.yc[..row]);
            } else {
                for c in 0..n {
                    for j in 0..len {
                        if b.active[j] {
                            b.y[c * len + j] = ws.yc[c * len + j];
                        }
                    }
                }
                // A lane stopped in this step: its history rows to zero, so that
                // the block's arithmetic keeps it at its frozen state (finite,
                // whatever stopped it) and never reads a NaN it produced.
                for j in (0..len).filter(|&j| ws.was_active[j] && !b.active[j]) {
                    for slot in 0..k {
                        for c in 0..n {
                            b.hist[slot * row + c * len + j] = 0.0;
                        }
                    }
                }
            }
            head = new;
            filled = (filled + 1).min(k);
        }
        let t_last = self.grid_time(self.s0 + self.full);
        if self.over_budget {
            // The step budget ran out before t_end: the running systems fail there.
            for j in 0..len {
                if b.active[j] {
                    let e = OdeError::TooManySteps { time: t_last, steps: self.full };
                    let message = format!("system {}: {e}", b.first + j);
                    b.fail(n, j, t_last, message);
                }
            }
            return;
        }
        if self.theta > 0.0 && b.active.iter().any(|&a| a) {
            // Between grid points: the next grid step, not kept, and its dense
            // output at θ (so a split run stops and ends bitwise where one
            // call would: the same step, the same interpolant).
            let kind = if filled < k { Kind::RungeKutta } else { Kind::Grid };
            self.step(sys, b, ws, stats, t_last, self.h, kind, head, false);
            self.dense_at_theta(b, ws, kind, head);
            for j in 0..len {
                if b.active[j] {
                    b.t_pub[j] = self.t_end;
                    for c in 0..n {
                        b.y_pub[j * n + c] = ws.yp[c * len + j];
                    }
                }
            }
        } else {
            for j in 0..len {
                if b.active[j] {
                    b.t_pub[j] = self.t_end;
                    for c in 0..n {
                        b.y_pub[j * n + c] = b.y[c * len + j];
                    }
                }
            }
        }
        for j in 0..len {
            if b.active[j] {
                b.outcome[j] = BatchOutcome::Reached;
            }
        }
    }

    /// One step of length `dt` from `(t, y)`: the new state into `ws.yc`, its
    /// $f$ into `ws.f_new`; running lanes that fail, or hit an event, stop.
    /// `kept`: the step is kept (the events' values and the stiffness guard
    /// move on), not the step past an end time between grid points, whose
    /// events count only up to that end.
    #[allow(clippy::too_many_arguments)]
    fn step<S: BlockSystem>(
        &self,
        sys: &S,
        b: &mut Block<'_>,
        ws: &mut Scratch,
        stats: &mut AbmStats,
        t: f64,
        dt: f64,
        kind: Kind,
        head: usize,
        kept: bool,
    ) {
        let (n, len, k) = (self.n, b.len, self.k);
        let row = n * len;
        let (yp, yc, yin, fp, f_new) =
            (&mut ws.yp[..row], &mut ws.yc[..row], &mut ws.yin[..row], &mut ws.fp[..row], &mut ws.f_new[..row]);
        let ring = Ring { hist: b.hist, head, k, row };
        let active = &*b.active;
        ws.failures.clear();
        let failures = &mut ws.failures;
        let mut eval = |tt: f64, y: &[f64], dy: &mut [f64]| {
            sys.rhs(b.first, tt, y, dy, &mut LaneFailures { active, time: tt, list: failures });
        };
        let running = active_count(active);
        stats.steps += running;
        let t1 = t + dt;
        let mut evaluations = 0;
        match kind {
            Kind::RungeKutta => {
                stats.startup_steps += running;
                let f0 = ring.back(0);
                let [k2, k3, k4] = &mut ws.stages;
                let (k2, k3, k4) = (&mut k2[..row], &mut k3[..row], &mut k4[..row]);
                combine(yp, b.y, &[(0.5 * dt, f0)]);
                eval(t + 0.5 * dt, yp, k2);
                combine(yp, b.y, &[(0.5 * dt, k2)]);
                eval(t + 0.5 * dt, yp, k3);
                combine(yp, b.y, &[(dt, k3)]);
                eval(t1, yp, k4);
                rk4_combine(yc, b.y, [f0, k2, k3, k4], dt);
                eval(t1, yc, f_new);
                evaluations += 4;
            }
            Kind::Grid => {
                let (hb, ha) = (&self.hb, &self.ha);
                predict(yp, b.y, ring, &hb[..k]);
                let corrections = self.method.corrections();
                if corrections == 0 {
                    yc.copy_from_slice(yp);
                }
                for m in 0..corrections {
                    // The corrector's input: y^p, then the last corrected state.
                    let input: &[f64] = if m == 0 {
                        yp
                    } else {
                        yin.copy_from_slice(yc);
                        yin
                    };
                    eval(t1, input, fp);
                    evaluations += 1;
                    correct(yc, b.y, fp, ring, &ha[..k]);
                }
                if self.method.final_evaluation() {
                    eval(t1, yc, f_new);
                    evaluations += 1;
                } else {
                    f_new.copy_from_slice(fp);
                }
            }
        }
        stats.rhs_evaluations += evaluations * running;
        self.fail_lanes(b, ws, t);
        self.check_finite(b, ws, t1, t);
        if kind == Kind::Grid
            && kept
            && self.method.p.stiffness != StiffnessPolicy::Ignore
            && self.method.final_evaluation()
            && self.method.corrections() > 0
        {
            self.stiffness(b, ws, stats, t, dt);
        }
        if self.ne > 0 {
            let poly = kind == Kind::Grid;
            let limit = if kept { 1.0 } else { self.theta };
            self.events(sys, b, ws, t, dt, head, poly, limit);
        }
    }

    /// The state at `t_n + θh` of the step just taken into `ws.yp` (every
    /// lane): the Adams step's interpolating polynomial (as [`LaneStep`]), or
    /// cubic Hermite after a start-up step.
    fn dense_at_theta(&self, b: &Block<'_>, ws: &mut Scratch, kind: Kind, head: usize) {
        let (n, len, k) = (self.n, b.len, self.k);
        let row = n * len;
        let ring = Ring { hist: b.hist, head, k, row };
        let (out, y1, f_new) = (&mut ws.yp[..row], &ws.yc[..row], &ws.f_new[..row]);
        match kind {
            Kind::Grid => {
                let explicit = self.method.corrections() == 0;
                let mut terms: [(f64, &[f64]); MAX_ORDER] = [(0.0, &[]); MAX_ORDER];
                for (r, t) in terms.iter_mut().enumerate().take(k) {
                    let f = match (explicit, r) {
                        (true, _) => ring.back(r),
                        (false, 0) => f_new,
                        (false, _) => ring.back(r - 1),
                    };
                    *t = (self.dense_w[r], f);
                }
                combine(out, b.y, &terms[..k]);
            }
            Kind::RungeKutta => {
                // h00 y0 + h01 y1 + h (h10 f0 + h11 f1), with h00 = 1 - h01.
                let [_, h10, h01, h11] = self.hermite;
                let h = self.h;
                combine(out, b.y, &[(h01, y1), (-h01, &*b.y), (h * h10, ring.back(0)), (h * h11, f_new)]);
            }
        }
    }

    /// Lanes whose right-hand side failed stop at their last good state.
    fn fail_lanes(&self, b: &mut Block<'_>, ws: &mut Scratch, t: f64) {
        let n = self.n;
        for (j, time, message) in ws.failures.drain(..) {
            if !b.active[j] {
                continue;
            }
            let system = b.first + j;
            let e = OdeError::rhs(time, super::batch::BatchRhsError { system, time, message });
            b.fail(n, j, t, e.to_string());
        }
    }

    /// Lanes whose new state is not finite stop at their last good state.
    fn check_finite(&self, b: &mut Block<'_>, ws: &Scratch, t1: f64, t: f64) {
        let (n, len) = (self.n, b.len);
        let row = n * len;
        if all_finite(&ws.yc[..row]) {
            return;
        }
        for j in 0..len {
            if !b.active[j] {
                continue;
            }
            if let Some(c) = (0..n).find(|&c| !ws.yc[c * len + j].is_finite()) {
                let e = OdeError::NonFinite { time: t1, index: c, value: ws.yc[c * len + j] };
                let message = format!("system {}: {e}", b.first + j);
                b.fail(n, j, t, message);
            }
        }
    }

    /// The stiffness guard of the variable-step integrator, per lane:
    /// $\rho \approx \|f(y^c) - f(y^{in})\| / \|y^c - y^{in}\|$.
    fn stiffness(&self, b: &mut Block<'_>, ws: &mut Scratch, stats: &mut AbmStats, t: f64, dt: f64) {
        let (n, len) = (self.n, b.len);
        let yin = if self.method.corrections() == 1 { &ws.yp } else { &ws.yin };
        let [dy2, df2] = &mut ws.acc;
        let (dy2, df2) = (&mut dy2[..len], &mut df2[..len]);
        dy2.fill(0.0);
        df2.fill(0.0);
        for c in 0..n {
            let r = c * len..(c + 1) * len;
            for (j, ((a, p), (f, g))) in
                ws.yc[r.clone()].iter().zip(&yin[r.clone()]).zip(ws.f_new[r.clone()].iter().zip(&ws.fp[r])).enumerate()
            {
                dy2[j] += (a - p) * (a - p);
                df2[j] += (f - g) * (f - g);
            }
        }
        let limit = self.method.stability;
        for j in 0..len {
            if !b.active[j] {
                continue;
            }
            let rho = if dy2[j] > 0.0 { (df2[j] / dy2[j]).sqrt() } else { 0.0 };
            if rho * dt > 0.8 * limit {
                b.stiff_run[j] += 1;
            } else {
                b.stiff_run[j] = 0;
            }
            if b.stiff_run[j] >= 15 {
                stats.stiff_steps += 1;
                if self.method.p.stiffness == StiffnessPolicy::Fail {
                    let state: Vec<f64> = (0..n).map(|c| b.y[c * len + j]).collect();
                    let e = OdeError::Stiff { time: t, step: dt, h_lambda: rho * dt, limit, state };
                    let message = format!("system {}: {e}", b.first + j);
                    b.fail(n, j, t, message);
                }
            }
        }
    }

    /// Events of the running lanes over the step; a crossing stops a lane if
    /// it lies at most `limit` (1: a kept step) into the step, and the
    /// events' values move on after a kept step.
    #[allow(clippy::too_many_arguments)]
    fn events<S: BlockSystem>(
        &self,
        sys: &S,
        b: &mut Block<'_>,
        ws: &mut Scratch,
        t: f64,
        dt: f64,
        head: usize,
        poly: bool,
        limit: f64,
    ) {
        let (n, len, ne) = (self.n, b.len, self.ne);
        let t1 = t + dt;
        let tol = self.method.p.event_tol / dt.abs().max(f64::MIN_POSITIVE);
        for j in 0..len {
            if !b.active[j] {
                continue;
            }
            let i = b.first + j;
            gather(&mut ws.dense, &ws.yc, len, j);
            sys.events(i, t1, &ws.dense, &mut ws.g_new);
            let g_old = &mut b.g_old[j * ne..(j + 1) * ne];
            let mut gathered = false;
            ws.theta.fill(f64::INFINITY);
            for e in 0..ne {
                let (g0, g1) = (g_old[e], ws.g_new[e]);
                if !(crosses(g0, g1) && direction_ok(sys.event_direction(e), g0, g1)) {
                    continue;
                }
                if !gathered {
                    let ring = Ring { hist: b.hist, head, k: self.k, row: n * len };
                    let explicit = self.method.corrections() == 0;
                    ws.lane.gather(j, len, b.y, &ws.yc, &ws.f_new, ring, poly, explicit);
                    gathered = true;
                }
                let (lane, dense, g) = (&ws.lane, &mut ws.dense, &mut ws.g_tmp);
                let theta = illinois(
                    |th| {
                        lane.at(th, dt, dense);
                        sys.events(i, t + th * dt, dense, g);
                        g[e]
                    },
                    g0,
                    g1,
                    tol,
                );
                lane.at(theta, dt, dense);
                if sys.accept_event(i, e, t + theta * dt, dense) {
                    ws.theta[e] = theta;
                }
            }
            // The earliest crossing; those within twice the tolerance of it are
            // simultaneous, and the lowest index wins (as in AdamsBatch).
            let earliest = ws.theta.iter().fold(f64::INFINITY, |a, &x| a.min(x));
            if earliest <= limit {
                let e = ws.theta.iter().position(|&th| th <= earliest + 2.0 * tol).unwrap_or(0);
                let theta = ws.theta[e];
                let te = t + theta * dt;
                ws.lane.at(theta, dt, &mut ws.dense);
                let dense = &ws.dense;
                b.stop(n, j, te, |c| dense[c], BatchOutcome::Event { index: e, t: te });
            } else if limit >= 1.0 {
                g_old.copy_from_slice(&ws.g_new);
            }
        }
    }
}

fn active_count(active: &[bool]) -> u64 {
    active.iter().filter(|&&a| a).count() as u64
}

/// Lane `j` of a block of `len` lanes into `out`.
fn gather(out: &mut [f64], block: &[f64], len: usize, j: usize) {
    for (c, o) in out.iter_mut().enumerate() {
        *o = block[c * len + j];
    }
}
