//! Adams–Bashforth–Moulton predictor–corrector integration.
//!
//! Order $k$ (1 to [`MAX_ORDER`]): the predictor is Adams–Bashforth of order
//! $k$ on the last $k$ accepted points, the corrector Adams–Moulton of order
//! $k$ on the new point and the last $k - 1$. The coefficients are the
//! integrals of the Lagrange polynomials through the *actual* past times
//! (variable-coefficient Adams, mathematically the divided-difference form of
//! Shampine & Gordon 1975), so a step-size change needs no restart; with equal
//! steps they are the classical tables ([`adams_bashforth`](super::adams_bashforth)).
//!
//! Modes: PEC (one evaluation per step, the history holds $f$ at the predicted
//! point), PECE (two), P(EC)$^m$E (corrector iterated $m$ times). The local
//! error of the corrector is estimated by Milne's device,
//! $\mathrm{LTE} \approx \frac{|C^{AM}_{k+1}|}{|C^{AB}_{k+1} - C^{AM}_{k+1}|}\,
//! (\mathbf y^{c} - \mathbf y^{p})$, which drives the step size with ratio
//! limits $[1/2, 2]$ (zero-stability of variable-step Adams). The first $k - 1$
//! steps are Dormand–Prince 5(4) steps (order ≥ $k$, error-controlled in
//! adaptive mode). Dense output on the last step integrates the corrector's
//! interpolating polynomial (order $k$); after start-up steps it is cubic
//! Hermite. After an event or an explicit [`AdamsBashforthMoulton::restart`]
//! the method starts afresh, as needed after a discontinuity of $\mathbf f$.
//!
//! **Stiffness guard**: with two evaluations per step, $\rho \approx
//! \|\mathbf f^c - \mathbf f^p\| / \|\mathbf y^c - \mathbf y^p\|$ estimates the
//! dominant eigenvalue; when $h\rho$ exceeds 80 % of the method's real stability
//! interval for 15 accepted steps in a row (the heuristic of Hairer & Wanner's
//! DOPRI5, *Solving ODEs I*, §IV.2), the step is *stability-limited*. [`StiffnessPolicy::Fail`]
//! then returns [`OdeError::Stiff`] with time and state; the remedy for drag
//! relaxation is the exponential integrator [`super::ExponentialRk2`].
//!
//! References: E. Hairer, S. P. Nørsett, G. Wanner, *Solving ODEs I*, §III.1,
//! §III.5, §III.7; L. F. Shampine, M. K. Gordon, *Computer Solution of ODEs*
//! (1975); L. F. Shampine, *Stiffness and nonstiff differential equation
//! solvers II*, Appl. Numer. Math. 1 (1985) 51–66.

use super::adams_coefficients::{adams_bashforth_error_constant, adams_moulton_error_constant, to_f64};
use super::events::{EventAction, EventFunction, EventHit, crosses, direction_ok, illinois};
use super::stability::AdamsScheme;
use super::{ButcherTableau, OdeError, OdeSystem};
use serde::{Deserialize, Serialize};

/// Highest order supported.
pub const MAX_ORDER: usize = 5;
const HIST: usize = MAX_ORDER + 1;
/// History length per system (entries of times and of f).
pub(crate) const HIST_LEN: usize = HIST;

/// Predictor–corrector mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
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
pub enum StiffnessPolicy {
    /// Do not estimate.
    Ignore,
    /// Count stability-limited steps in [`AbmStats::stiff_steps`].
    Detect,
    /// Return [`OdeError::Stiff`].
    Fail,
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
    /// An event with [`EventAction::Stop`] fired.
    Event(EventHit),
}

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
            _ => {}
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

    fn corrections(&self) -> usize {
        match self.p.mode {
            AbmMode::Explicit => 0,
            AbmMode::Pec | AbmMode::Pece => 1,
            AbmMode::Iterated(m) => m as usize,
        }
    }

    fn final_evaluation(&self) -> bool {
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
    let v = super::stability::adams_real_stability_interval(order, scheme);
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
    yp: Vec<f64>,
    yc: Vec<f64>,
    fp: Vec<f64>,
    tmp: Vec<f64>,
    stages: Vec<Vec<f64>>,
    g_old: Vec<f64>,
    g_new: Vec<f64>,
    g_tmp: Vec<f64>,
    dense: Vec<f64>,
    dp: ButcherTableau,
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
            dense: vec![0.0; n],
            dp,
        }
    }
}

/// Three-point Gauss–Legendre rule on [-1, 1] (exact to degree 5; A&S 25.4.30).
const GL3_X: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
const GL3_W: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];

/// `out[j] = ∫_lo^hi ℓ_j(s) ds` for the Lagrange basis on `nodes` (≤ 6 nodes).
fn lagrange_integrals(nodes: &[f64], lo: f64, hi: f64, out: &mut [f64]) {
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
    super::check_finite(t + h, &ws.yc)?;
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
struct DenseView<'a> {
    y: &'a [f64],
    y_prev: &'a [f64],
    hist_t: &'a [f64],
    hist_f: &'a [f64],
    count: u32,
    last_startup: bool,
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

/// Dense output at `t` within the last accepted step into `out`.
fn dense_output(m: &Method, v: &DenseView<'_>, t: f64, out: &mut [f64]) {
    let n = v.y.len();
    let (t0, t1) = (v.hist_t[1], v.hist_t[0]);
    let h = t1 - t0;
    let theta = if h != 0.0 { (t - t0) / h } else { 1.0 };
    let k = m.p.order;
    if v.last_startup || (v.count as usize) < k + 1 {
        // Cubic Hermite on (y_prev, f_prev, y, f).
        let (f0, f1) = (&v.hist_f[n..2 * n], &v.hist_f[..n]);
        let th = theta;
        let (h00, h10, h01, h11) = (
            2.0 * th.powi(3) - 3.0 * th * th + 1.0,
            th.powi(3) - 2.0 * th * th + th,
            -2.0 * th.powi(3) + 3.0 * th * th,
            th.powi(3) - th * th,
        );
        for c in 0..n {
            out[c] = h00 * v.y_prev[c] + h10 * h * f0[c] + h01 * v.y[c] + h11 * h * f1[c];
        }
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
        let mut first: Option<(f64, usize)> = None;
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
                // Crossings within twice the location tolerance of an earlier-indexed one are
                // simultaneous with it (each is located to `tol`); the lowest index wins.
                if ev.accept(i, t_root, &ws.dense) && first.is_none_or(|(th, _)| theta < th - 2.0 * tol) {
                    first = Some((theta, i));
                }
            }
        }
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
    /// Events with [`EventAction::Continue`] recorded so far.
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
        super::check_size(self.n, y.len())?;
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
