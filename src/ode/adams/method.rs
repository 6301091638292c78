//! The Adams–Bashforth–Moulton step: start-up, predictor–corrector attempts
//! with Milne's error estimate and step control, dense output, and the
//! driver with event location shared by the single and the batched integrator.

use super::coefficients::{adams_bashforth_error_constant, adams_moulton_error_constant, to_f64};
use super::params::{AbmMode, AbmOutcome, AbmParams, AbmStats, HIST, MAX_ORDER, StepControl, StiffnessPolicy};
use crate::ode::events::{EventAction, EventFunction, EventHit, crosses, direction_ok, illinois};
use crate::ode::stability::AdamsScheme;
use crate::ode::{ButcherTableau, OdeError, OdeSystem};

/// Derived constants of a parameter set.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Method {
    pub p: AbmParams,
    pub milne: f64,
    pub stability: f64,
}

impl Method {
    pub fn new(p: AbmParams) -> Result<Self, OdeError> {
        if !(1..=MAX_ORDER).contains(&p.order) {
            return Err(OdeError::InvalidParameter {
                field: "order",
                reason: format!("{} outside 1..={MAX_ORDER}", p.order),
            });
        }
        if let AbmMode::Iterated(0) = p.mode {
            return Err(OdeError::InvalidParameter { field: "mode", reason: "P(EC)^m E needs m >= 1".into() });
        }
        if p.mode == AbmMode::Explicit && matches!(p.control, StepControl::Adaptive { .. }) {
            return Err(OdeError::InvalidParameter {
                field: "mode",
                reason: "Adams-Bashforth alone has no error estimate: use fixed steps".into(),
            });
        }
        match p.control {
            StepControl::Fixed { h } if !(h > 0.0 && h.is_finite()) => {
                return Err(OdeError::InvalidParameter { field: "h", reason: format!("{h} is not a positive step") });
            }
            StepControl::Adaptive { atol, rtol, .. } if !(atol >= 0.0 && rtol >= 0.0 && atol + rtol > 0.0) => {
                return Err(OdeError::InvalidParameter {
                    field: "atol/rtol",
                    reason: "non-negative, not both zero".into(),
                });
            }
            StepControl::Adaptive { initial_step: Some(h0), .. } if !(h0 > 0.0 && h0.is_finite()) => {
                return Err(OdeError::InvalidParameter {
                    field: "initial_step",
                    reason: format!("{h0} is not a positive, finite step"),
                });
            }
            StepControl::Adaptive { min_step, max_step, .. }
                if !(min_step >= 0.0 && min_step.is_finite() && max_step > min_step) =>
            {
                return Err(OdeError::InvalidParameter {
                    field: "min_step/max_step",
                    reason: format!("[{min_step}, {max_step}] must satisfy 0 <= min_step < max_step"),
                });
            }
            _ => {}
        }
        if !(p.event_tol > 0.0 && p.event_tol.is_finite()) {
            return Err(OdeError::InvalidParameter {
                field: "event_tol",
                reason: format!("{} s must be positive and finite", p.event_tol),
            });
        }
        if p.max_steps == 0 {
            return Err(OdeError::InvalidParameter { field: "max_steps", reason: "must be at least 1".into() });
        }
        let (cab, cam) =
            (to_f64(adams_bashforth_error_constant(p.order)), to_f64(adams_moulton_error_constant(p.order)));
        let scheme = match p.mode {
            AbmMode::Explicit => AdamsScheme::Bashforth,
            mode => AdamsScheme::PredictorCorrector(mode),
        };
        let stability = cached_stability(p.order, scheme);
        Ok(Self { p, milne: cam.abs() / (cab - cam).abs(), stability })
    }

    pub(crate) fn corrections(&self) -> usize {
        match self.p.mode {
            AbmMode::Explicit => 0,
            AbmMode::Pec | AbmMode::Pece => 1,
            AbmMode::Iterated(m) => m as usize,
        }
    }

    pub(crate) fn final_evaluation(&self) -> bool {
        !matches!(self.p.mode, AbmMode::Pec)
    }
}

/// The real stability interval, computed once per (order, scheme) and process
/// (the spectral-radius scan costs milliseconds; constructing an integrator
/// must not).
fn cached_stability(order: usize, scheme: AdamsScheme) -> f64 {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static CACHE: OnceLock<Mutex<HashMap<(usize, AdamsScheme), f64>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(&v) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&(order, scheme)) {
        return v;
    }
    let v = crate::ode::stability::adams_real_stability_interval(order, scheme);
    cache.lock().unwrap_or_else(|e| e.into_inner()).insert((order, scheme), v);
    v
}

/// Per-system state, as slices into the integrator's (or a batch's) arrays.
pub(crate) struct View<'a> {
    pub t: &'a mut f64,
    pub h: &'a mut f64,
    pub y: &'a mut [f64],
    pub y_prev: &'a mut [f64],
    /// Times of the history, newest first ([`HIST`] entries).
    pub hist_t: &'a mut [f64],
    /// $f$ of the history, newest first (`HIST * n`).
    pub hist_f: &'a mut [f64],
    /// Valid history entries; 0 means "not started".
    pub count: &'a mut u32,
    /// Whether the last step was a start-up step (dense output kind).
    pub last_startup: &'a mut bool,
    pub stiff_run: &'a mut u32,
}

/// Scratch buffers of one thread.
pub(crate) struct Workspace {
    pub(crate) yp: Vec<f64>,
    pub(crate) yc: Vec<f64>,
    pub(crate) fp: Vec<f64>,
    pub(crate) tmp: Vec<f64>,
    pub(crate) stages: Vec<Vec<f64>>,
    pub(crate) g_old: Vec<f64>,
    pub(crate) g_new: Vec<f64>,
    pub(crate) g_tmp: Vec<f64>,
    /// Located crossing of each event in the current step (θ ∈ [0, 1]; infinite: none).
    pub(crate) theta: Vec<f64>,
    pub(crate) dense: Vec<f64>,
    pub(crate) dp: ButcherTableau,
}

impl Workspace {
    pub fn new(n: usize, n_events: usize) -> Self {
        let dp = ButcherTableau::dormand_prince54();
        Self {
            yp: vec![0.0; n],
            yc: vec![0.0; n],
            fp: vec![0.0; n],
            tmp: vec![0.0; n],
            stages: vec![vec![0.0; n]; dp.stages()],
            g_old: vec![0.0; n_events],
            g_new: vec![0.0; n_events],
            g_tmp: vec![0.0; n_events],
            theta: vec![f64::INFINITY; n_events],
            dense: vec![0.0; n],
            dp,
        }
    }
}

/// Three-point Gauss–Legendre rule on [-1, 1] (exact to degree 5; A&S 25.4.30).
const GL3_X: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
const GL3_W: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];

/// `out[j] = ∫_lo^hi ℓ_j(s) ds` for the Lagrange basis on `nodes` (≤ 6 nodes).
pub(crate) fn lagrange_integrals(nodes: &[f64], lo: f64, hi: f64, out: &mut [f64]) {
    let (m, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    for (j, o) in out.iter_mut().enumerate().take(nodes.len()) {
        let mut acc = 0.0;
        for q in 0..3 {
            let s = m + r * GL3_X[q];
            let mut l = 1.0;
            for (i, &xi) in nodes.iter().enumerate() {
                if i != j {
                    l *= (s - xi) / (nodes[j] - xi);
                }
            }
            acc += GL3_W[q] * l;
        }
        *o = r * acc;
    }
}

fn weighted_rms(e: &[f64], y0: &[f64], y1: &[f64], atol: f64, rtol: f64) -> f64 {
    let s: f64 = (0..e.len()).map(|i| (e[i] / (atol + rtol * y0[i].abs().max(y1[i].abs()))).powi(2)).sum();
    (s / e.len().max(1) as f64).sqrt()
}

fn norm2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt()
}

fn shift_history(v: &mut View<'_>, n: usize, t_new: f64, f_new: &[f64]) {
    v.hist_t.copy_within(0..HIST - 1, 1);
    v.hist_f.copy_within(0..(HIST - 1) * n, n);
    v.hist_t[0] = t_new;
    v.hist_f[..n].copy_from_slice(f_new);
    *v.count = (*v.count + 1).min(HIST as u32);
}

/// Starts (or restarts) at the current `(t, y)`: evaluates $f$ and picks the first step.
fn start<S: OdeSystem>(
    m: &Method,
    sys: &mut S,
    v: &mut View<'_>,
    ws: &mut Workspace,
    stats: &mut AbmStats,
    span: f64,
) -> Result<(), OdeError> {
    let n = v.y.len();
    let t = *v.t;
    sys.rhs(t, v.y, &mut ws.fp).map_err(|e| OdeError::rhs(t, e))?;
    stats.rhs_evaluations += 1;
    *v.count = 0;
    shift_history(v, n, t, &ws.fp);
    *v.stiff_run = 0;
    *v.h = match m.p.control {
        StepControl::Fixed { h } => h,
        StepControl::Adaptive { atol, rtol, initial_step, max_step, .. } => match initial_step {
            Some(h0) => h0.min(max_step),
            None => {
                // Hairer-Norsett-Wanner I, §II.4, for order k.
                let sc = |i: usize| atol + rtol * v.y[i].abs();
                let d0 = ((0..n).map(|i| (v.y[i] / sc(i)).powi(2)).sum::<f64>() / n as f64).sqrt();
                let d1 = ((0..n).map(|i| (ws.fp[i] / sc(i)).powi(2)).sum::<f64>() / n as f64).sqrt();
                let h0 =
                    if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 }.min(span.abs().max(f64::MIN_POSITIVE));
                for i in 0..n {
                    ws.tmp[i] = v.y[i] + h0 * ws.fp[i];
                }
                sys.rhs(t + h0, &ws.tmp, &mut ws.yc).map_err(|e| OdeError::rhs(t + h0, e))?;
                stats.rhs_evaluations += 1;
                let d2 = ((0..n).map(|i| ((ws.yc[i] - ws.fp[i]) / sc(i)).powi(2)).sum::<f64>() / n as f64).sqrt() / h0;
                let k = m.p.order as f64;
                let h1 =
                    if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(1.0 / (k + 1.0)) };
                (100.0 * h0).min(h1).min(max_step)
            }
        },
    };
    Ok(())
}

/// One step attempt from `(t, y)`; returns whether it was accepted.
fn attempt<S: OdeSystem>(
    m: &Method,
    sys: &mut S,
    v: &mut View<'_>,
    ws: &mut Workspace,
    stats: &mut AbmStats,
    t_end: f64,
) -> Result<bool, OdeError> {
    let n = v.y.len();
    let k = m.p.order;
    let t = *v.t;
    let dir = (t_end - t).signum();
    let mut h = *v.h * dir;
    if matches!(m.p.control, StepControl::Adaptive { .. }) {
        let cap = sys.max_step(t, v.y);
        if !(cap > 0.0) {
            return Err(OdeError::InvalidParameter {
                field: "max_step",
                reason: format!("the system's step limit {cap:e} s at t = {t:e} s is not positive"),
            });
        }
        if h.abs() > cap {
            h = cap * dir;
        }
    }
    // Hit t_end exactly, and never leave a sliver below 1e-3 h for the next step.
    let clipped = (t + h - t_end) * dir > -1e-3 * h.abs();
    if clipped {
        h = t_end - t;
    }
    let adaptive = match m.p.control {
        StepControl::Fixed { .. } => None,
        StepControl::Adaptive { atol, rtol, min_step, max_step, .. } => Some((atol, rtol, min_step, max_step)),
    };
    if let Some((_, _, min_step, _)) = adaptive
        && (h.abs() < min_step || h.abs() <= t.abs() * f64::EPSILON)
    {
        return Err(OdeError::StepSizeTooSmall { time: t, step: h.abs(), min: min_step });
    }
    let mut stiff_dy = 0.0;
    let (err, f_last_is_fp) = if (*v.count as usize) < k {
        // Start-up: one Dormand-Prince 5(4) step; its seventh stage is f at the new point.
        let dp = &ws.dp;
        ws.stages[0].copy_from_slice(&v.hist_f[..n]);
        for i in 1..dp.stages() {
            for c in 0..n {
                ws.tmp[c] = v.y[c] + h * (0..i).map(|j| dp.a(i, j) * ws.stages[j][c]).sum::<f64>();
            }
            let ti = t + dp.c[i] * h;
            let (tmp, stage) = (&ws.tmp, &mut ws.stages[i]);
            sys.rhs(ti, tmp, stage).map_err(|e| OdeError::rhs(ti, e))?;
            stats.rhs_evaluations += 1;
        }
        let bh = dp.b_embedded.as_ref().expect("DP5 is embedded");
        for c in 0..n {
            ws.yc[c] = v.y[c] + h * (0..dp.stages()).map(|j| dp.b[j] * ws.stages[j][c]).sum::<f64>();
            ws.tmp[c] = h * (0..dp.stages()).map(|j| (dp.b[j] - bh[j]) * ws.stages[j][c]).sum::<f64>();
        }
        let last = dp.stages() - 1;
        ws.fp.copy_from_slice(&ws.stages[last]);
        let err = adaptive.map(|(a, r, _, _)| weighted_rms(&ws.tmp, v.y, &ws.yc, a, r));
        (err.map(|e| (e, 5.0)), true)
    } else {
        // Predictor: Adams-Bashforth on t_n .. t_{n-k+1}.
        let mut nodes = [0.0; HIST];
        let mut w = [0.0; HIST];
        for j in 0..k {
            nodes[j] = (v.hist_t[j] - t) / h;
        }
        lagrange_integrals(&nodes[..k], 0.0, 1.0, &mut w);
        for c in 0..n {
            ws.yp[c] = v.y[c] + h * (0..k).map(|j| w[j] * v.hist_f[j * n + c]).sum::<f64>();
        }
        // Corrector: Adams-Moulton on t_{n+1}, t_n .. t_{n-k+2}.
        let mut cn = [0.0; HIST];
        let mut cw = [0.0; HIST];
        cn[0] = 1.0;
        cn[1..k].copy_from_slice(&nodes[..k - 1]);
        lagrange_integrals(&cn[..k], 0.0, 1.0, &mut cw);
        ws.yc.copy_from_slice(&ws.yp);
        for _ in 0..m.corrections() {
            let t1 = t + h;
            sys.rhs(t1, &ws.yc, &mut ws.fp).map_err(|e| OdeError::rhs(t1, e))?;
            stats.rhs_evaluations += 1;
            for c in 0..n {
                let hist: f64 = (1..k).map(|j| cw[j] * v.hist_f[(j - 1) * n + c]).sum();
                ws.tmp[c] = v.y[c] + h * (cw[0] * ws.fp[c] + hist);
            }
            std::mem::swap(&mut ws.yc, &mut ws.tmp);
        }
        // ws.tmp holds the last corrector input y_in (y^p after one correction):
        // its distance to y^c feeds the stiffness estimate.
        stiff_dy = norm2(&ws.yc, &ws.tmp);
        for c in 0..n {
            ws.tmp[c] = m.milne * (ws.yc[c] - ws.yp[c]);
        }
        let err = adaptive.map(|(a, r, _, _)| weighted_rms(&ws.tmp, v.y, &ws.yc, a, r));
        (err.map(|e| (e, (k + 1) as f64)), !m.final_evaluation())
    };
    if let Some((e, _)) = err
        && !(e <= 1.0)
    {
        stats.rejected += 1;
        let q = if (*v.count as usize) < k { 5.0 } else { (k + 1) as f64 };
        let fac = if e.is_finite() { (0.9 * e.powf(-1.0 / q)).clamp(0.2, 0.9) } else { 0.25 };
        *v.h = h.abs() * fac;
        return Ok(false);
    }
    let startup = (*v.count as usize) < k;
    // Final evaluation (PECE, P(EC)^m E) or reuse the last one (PEC, start-up).
    if !f_last_is_fp {
        let t1 = t + h;
        ws.dense.copy_from_slice(&ws.fp); // f(y_in), kept for the stiffness estimate
        sys.rhs(t1, &ws.yc, &mut ws.fp).map_err(|e| OdeError::rhs(t1, e))?;
        stats.rhs_evaluations += 1;
    }
    crate::ode::check_finite(t + h, &ws.yc)?;
    // Stiffness: h * |lambda| against the stability interval.
    if !startup && m.p.stiffness != StiffnessPolicy::Ignore && m.final_evaluation() {
        let rho = if stiff_dy > 0.0 { norm2(&ws.fp, &ws.dense) / stiff_dy } else { 0.0 };
        // Hairer's DOPRI5 heuristic transferred: h|lambda| near the stability
        // limit for 15 accepted steps in a row means the step is held by stability.
        if rho * h.abs() > 0.8 * m.stability {
            *v.stiff_run += 1;
        } else {
            *v.stiff_run = 0;
        }
        if *v.stiff_run >= 15 {
            stats.stiff_steps += 1;
            if m.p.stiffness == StiffnessPolicy::Fail {
                return Err(OdeError::Stiff {
                    time: t,
                    step: h.abs(),
                    h_lambda: rho * h.abs(),
                    limit: m.stability,
                    state: v.y.to_vec(),
                });
            }
        }
    }
    v.y_prev.copy_from_slice(v.y);
    v.y.copy_from_slice(&ws.yc);
    shift_history(v, n, t + h, &ws.fp);
    *v.t = if clipped { t_end } else { t + h };
    *v.last_startup = startup;
    stats.steps += 1;
    if startup {
        stats.startup_steps += 1;
    }
    if let (Some((e, q)), Some((_, _, _, max_step))) = (err, adaptive) {
        let fac = (0.9 * e.max(1e-10).powf(-1.0 / q)).clamp(0.5, 2.0);
        if !clipped {
            *v.h = (h.abs() * fac).min(max_step);
        }
    }
    Ok(true)
}

/// The part of a system's state that dense output reads.
pub(crate) struct DenseView<'a> {
    pub(crate) y: &'a [f64],
    pub(crate) y_prev: &'a [f64],
    pub(crate) hist_t: &'a [f64],
    pub(crate) hist_f: &'a [f64],
    pub(crate) count: u32,
    pub(crate) last_startup: bool,
}

impl<'a> View<'a> {
    fn dense_view(&self) -> DenseView<'_> {
        DenseView {
            y: self.y,
            y_prev: self.y_prev,
            hist_t: self.hist_t,
            hist_f: self.hist_f,
            count: *self.count,
            last_startup: *self.last_startup,
        }
    }
}

/// The cubic Hermite interpolant at fraction `theta` of a step of length `h`
/// from `(y0, f0)` to `(y1, f1)`, into `out`.
pub(crate) fn hermite(theta: f64, h: f64, (y0, f0): (&[f64], &[f64]), (y1, f1): (&[f64], &[f64]), out: &mut [f64]) {
    let th = theta;
    let (h00, h10, h01, h11) = (
        2.0 * th.powi(3) - 3.0 * th * th + 1.0,
        th.powi(3) - 2.0 * th * th + th,
        -2.0 * th.powi(3) + 3.0 * th * th,
        th.powi(3) - th * th,
    );
    for (c, o) in out.iter_mut().enumerate() {
        *o = h00 * y0[c] + h10 * h * f0[c] + h01 * y1[c] + h11 * h * f1[c];
    }
}

/// Dense output at `t` within the last accepted step into `out`.
pub(crate) fn dense_output(m: &Method, v: &DenseView<'_>, t: f64, out: &mut [f64]) {
    let n = v.y.len();
    let (t0, t1) = (v.hist_t[1], v.hist_t[0]);
    let h = t1 - t0;
    let theta = if h != 0.0 { (t - t0) / h } else { 1.0 };
    let k = m.p.order;
    if v.last_startup || (v.count as usize) < k + 1 {
        // Cubic Hermite on (y_prev, f_prev, y, f).
        hermite(theta, h, (v.y_prev, &v.hist_f[n..2 * n]), (v.y, &v.hist_f[..n]), out);
    } else {
        // Integral of the corrector polynomial through t_{n+1}, t_n, ..., t_{n-k+2}.
        let mut nodes = [0.0; HIST];
        let mut w = [0.0; HIST];
        for j in 0..k {
            nodes[j] = (v.hist_t[j] - t0) / h;
        }
        lagrange_integrals(&nodes[..k], 0.0, theta, &mut w);
        for c in 0..n {
            out[c] = v.y_prev[c] + h * (0..k).map(|j| w[j] * v.hist_f[j * n + c]).sum::<f64>();
        }
    }
}

/// Integrates one system to `t_end`, handling events; the shared driver of
/// [`AdamsBashforthMoulton`] and the batch.
pub(crate) fn integrate_view<S: OdeSystem>(
    m: &Method,
    sys: &mut S,
    v: &mut View<'_>,
    ws: &mut Workspace,
    stats: &mut AbmStats,
    t_end: f64,
    mut events: Option<&mut dyn EventFunction>,
    mut record: Option<&mut Vec<EventHit>>,
) -> Result<AbmOutcome, OdeError> {
    if !t_end.is_finite() || !v.t.is_finite() {
        return Err(OdeError::InvalidParameter {
            field: "t_end",
            reason: format!("{} to {t_end} is not an interval", v.t),
        });
    }
    if *v.count == 0 {
        start(m, sys, v, ws, stats, t_end - *v.t)?;
    }
    if let Some(ev) = events.as_deref_mut() {
        ev.eval(*v.t, v.y, &mut ws.g_old);
    }
    let mut attempts = 0u64;
    while (*v.t - t_end).abs() > 0.0 && (t_end - *v.t) * (*v.h).signum() != 0.0 {
        if (t_end - *v.t).abs() <= 1e-14 * t_end.abs().max(1.0) {
            *v.t = t_end;
            break;
        }
        attempts += 1;
        if attempts > m.p.max_steps {
            return Err(OdeError::TooManySteps { time: *v.t, steps: attempts - 1 });
        }
        if !attempt(m, sys, v, ws, stats, t_end)? {
            continue;
        }
        let Some(ev) = events.as_deref_mut() else { continue };
        ev.eval(*v.t, v.y, &mut ws.g_new);
        let (t0, t1) = (v.hist_t[1], v.hist_t[0]);
        let tol = m.p.event_tol / (t1 - t0).abs().max(f64::MIN_POSITIVE);
        ws.theta.fill(f64::INFINITY);
        for i in 0..ev.len() {
            if crosses(ws.g_old[i], ws.g_new[i]) && direction_ok(ev.direction(i), ws.g_old[i], ws.g_new[i]) {
                let (g0, g1) = (ws.g_old[i], ws.g_new[i]);
                let theta = {
                    let dense = &mut ws.dense;
                    let g = &mut ws.g_tmp;
                    let ev_ref = &*ev;
                    let vr = v.dense_view();
                    illinois(
                        |th| {
                            let tt = t0 + th * (t1 - t0);
                            dense_output(m, &vr, tt, dense);
                            ev_ref.eval(tt, dense, g);
                            g[i]
                        },
                        g0,
                        g1,
                        tol,
                    )
                };
                let t_root = t0 + theta * (t1 - t0);
                dense_output(m, &v.dense_view(), t_root, &mut ws.dense);
                if ev.accept(i, t_root, &ws.dense) {
                    ws.theta[i] = theta;
                }
            }
        }
        // The earliest crossing, and every crossing within twice the location tolerance
        // of it (each is located to `tol`) is simultaneous with it: the lowest index wins.
        let earliest = ws.theta.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let first = earliest
            .is_finite()
            .then(|| ws.theta.iter().position(|&th| th <= earliest + 2.0 * tol))
            .flatten()
            .map(|i| (ws.theta[i], i));
        if let Some((theta, i)) = first {
            let te = t0 + theta * (t1 - t0);
            dense_output(m, &v.dense_view(), te, &mut ws.dense);
            let hit = EventHit { index: i, t: te, y: ws.dense.clone() };
            match ev.action(i) {
                EventAction::Stop => {
                    v.y.copy_from_slice(&ws.dense);
                    *v.t = te;
                    *v.count = 0;
                    stats.restarts += 1;
                    return Ok(AbmOutcome::Event(hit));
                }
                EventAction::Continue => {
                    if let Some(r) = record.as_deref_mut() {
                        r.push(hit);
                    }
                }
            }
        }
        std::mem::swap(&mut ws.g_old, &mut ws.g_new);
    }
    Ok(AbmOutcome::Reached)
}
