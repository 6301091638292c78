//! Adaptive step-size control for embedded Runge–Kutta pairs.
//!
//! The local error estimate $\mathbf e = h\sum_i (b_i - \hat b_i)\mathbf k_i$ is
//! measured in the weighted RMS norm
//! $\|\mathbf e\| = \big(\tfrac1n \sum_j (e_j / (a_{\text{tol}} + r_{\text{tol}}\max(|y_j|, |y^{\text{new}}_j|)))^2\big)^{1/2}$;
//! a step is accepted when $\|\mathbf e\| \le 1$. The PI controller
//! (Gustafsson 1991; Hairer & Wanner, *Solving ODEs II*, §IV.2, eq. 2.43c)
//! proposes
//! $h_{\text{new}} = h \cdot \text{safety}\cdot \|\mathbf e_n\|^{-\beta_1}\|\mathbf e_{n-1}\|^{\beta_2}$,
//! $\beta_1 = 0.7/q$, $\beta_2 = 0.4/q$, $q = \min(p, \hat p) + 1$, limited to
//! $[\text{fac}_{\min}, \text{fac}_{\max}]$ (no growth right after a rejection).
//! The first step follows Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4.

use crate::ode::{ExplicitRungeKutta, IntegrationStats, OdeError, OdeSystem, StageHook, check_interval};
use serde::{Deserialize, Serialize};

/// Tolerances and limits of adaptive integration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveParams {
    /// Absolute tolerance.
    pub atol: f64,
    /// Relative tolerance.
    pub rtol: f64,
    /// First step (s); `None` chooses it automatically.
    pub initial_step: Option<f64>,
    /// Largest step (s).
    pub max_step: f64,
    /// Smallest step (s) before failing.
    pub min_step: f64,
    /// Most steps (accepted and rejected) before failing.
    pub max_steps: u64,
    /// The controller.
    pub controller: PiController,
}

impl Default for AdaptiveParams {
    fn default() -> Self {
        Self {
            atol: 1e-8,
            rtol: 1e-8,
            initial_step: None,
            max_step: f64::INFINITY,
            min_step: 0.0,
            max_steps: 10_000_000,
            controller: PiController::default(),
        }
    }
}

/// PI step-size controller coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PiController {
    /// Proportional exponent numerator ($\beta_1 q$), 0.7 by default.
    pub beta1: f64,
    /// Integral exponent numerator ($\beta_2 q$), 0.4 by default.
    pub beta2: f64,
    /// Safety factor, 0.9.
    pub safety: f64,
    /// Smallest step-size ratio, 0.2.
    pub fac_min: f64,
    /// Largest step-size ratio, 5.
    pub fac_max: f64,
}

impl Default for PiController {
    fn default() -> Self {
        Self { beta1: 0.7, beta2: 0.4, safety: 0.9, fac_min: 0.2, fac_max: 5.0 }
    }
}

impl PiController {
    /// Step-size ratio for error `err` after previous accepted error `err_prev`.
    pub fn factor(&self, err: f64, err_prev: f64, q: f64) -> f64 {
        let err = err.max(1e-10);
        let f = self.safety * err.powf(-self.beta1 / q) * err_prev.max(1e-4).powf(self.beta2 / q);
        f.clamp(self.fac_min, self.fac_max)
    }
}

fn weighted_rms(e: impl Iterator<Item = (f64, f64, f64)>, atol: f64, rtol: f64) -> f64 {
    let mut n = 0usize;
    let mut s = 0.0;
    for (err, y0, y1) in e {
        let sc = atol + rtol * y0.abs().max(y1.abs());
        s += (err / sc).powi(2);
        n += 1;
    }
    (s / n.max(1) as f64).sqrt()
}

impl ExplicitRungeKutta {
    /// Integrates from `t0` to `t1` with error control (embedded pairs only).
    pub fn integrate_adaptive<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        params: &AdaptiveParams,
        mut hook: Option<StageHook<'_>>,
    ) -> Result<IntegrationStats, OdeError> {
        let b_hat = self.tableau.b_embedded.clone().ok_or_else(|| OdeError::InvalidParameter {
            field: "tableau",
            reason: format!("{} has no embedded solution", self.tableau.name),
        })?;
        if !(params.atol > 0.0 || params.rtol > 0.0) || params.atol < 0.0 || params.rtol < 0.0 {
            return Err(OdeError::InvalidParameter {
                field: "atol/rtol",
                reason: "must be non-negative, not both zero".into(),
            });
        }
        check_interval(t0, t1, 1.0)?;
        crate::ode::check_size(self.stage.len(), y.len())?;
        if let Some(h0) = params.initial_step
            && !(h0 > 0.0 && h0.is_finite())
        {
            return Err(OdeError::InvalidParameter {
                field: "initial_step",
                reason: format!("{h0} is not a positive, finite step"),
            });
        }
        if !(params.max_step > params.min_step && params.min_step >= 0.0 && params.min_step.is_finite()) {
            return Err(OdeError::InvalidParameter {
                field: "min_step/max_step",
                reason: format!("[{}, {}] must satisfy 0 <= min_step < max_step", params.min_step, params.max_step),
            });
        }
        let bound = crate::ode::growth_bound(y, self.growth_limit);
        let before = self.stats;
        let n = y.len();
        let b = self.tableau.b.clone();
        let q = (self.tableau.order.min(self.tableau.embedded_order) + 1) as f64;
        let s = self.tableau.stages();
        let mut y_new = vec![0.0; n];
        // f(t0, y0) for the initial step and, with FSAL, the first stage.
        sys.rhs(t0, y, &mut self.k[0]).map_err(|e| OdeError::rhs(t0, e))?;
        self.stats.rhs_evaluations += 1;
        let mut h = match params.initial_step {
            Some(h0) => h0,
            None => self.initial_step(sys, t0, y, params, t1 - t0)?,
        }
        .min(params.max_step);
        let mut t = t0;
        let mut err_prev = 1.0;
        let mut rejected_last = false;
        let mut attempts = 0u64;
        while t < t1 {
            attempts += 1;
            if attempts > params.max_steps {
                return Err(OdeError::TooManySteps { time: t, steps: attempts - 1 });
            }
            if h < params.min_step || h <= (t.abs() * f64::EPSILON).max(f64::MIN_POSITIVE) {
                return Err(OdeError::StepSizeTooSmall { time: t, step: h, min: params.min_step });
            }
            let last = t + h >= t1 - 1e-14 * t1.abs().max(1.0);
            let hh = if last { t1 - t } else { h };
            self.stages(sys, t, y, hh, true, &mut hook)?;
            self.combine(&mut y_new, Some(y), hh, &b, sys.parallel());
            let err = weighted_rms(
                (0..n).map(|j| {
                    let e: f64 = (0..s).map(|i| (b[i] - b_hat[i]) * self.k[i][j]).sum::<f64>() * hh;
                    (e, y[j], y_new[j])
                }),
                params.atol,
                params.rtol,
            );
            if err.is_finite() && err <= 1.0 {
                if let Some(f) = hook.as_mut() {
                    f(t + hh, &mut y_new);
                }
                sys.limit(t + hh, &mut y_new).map_err(|e| OdeError::limiter(t + hh, e))?;
                crate::ode::check_bounded(t + hh, &y_new, bound)?;
                y.copy_from_slice(&y_new);
                t = if last { t1 } else { t + hh };
                self.stats.steps += 1;
                // Next first stage: FSAL reuses the last stage, else evaluate.
                if self.tableau.fsal && hook.is_none() && !sys.limits() {
                    self.k.swap(0, s - 1);
                } else if t < t1 {
                    sys.rhs(t, y, &mut self.k[0]).map_err(|e| OdeError::rhs(t, e))?;
                    self.stats.rhs_evaluations += 1;
                }
                let mut fac = params.controller.factor(err, err_prev, q);
                if rejected_last {
                    fac = fac.min(1.0);
                }
                h = (hh * fac).min(params.max_step);
                err_prev = err;
                rejected_last = false;
            } else {
                self.stats.rejected += 1;
                let fac = if err.is_finite() { params.controller.factor(err, err_prev, q).min(1.0) } else { 0.25 };
                h = hh * fac;
                rejected_last = true;
            }
        }
        Ok(IntegrationStats {
            steps: self.stats.steps - before.steps,
            rejected: self.stats.rejected - before.rejected,
            rhs_evaluations: self.stats.rhs_evaluations - before.rhs_evaluations,
        })
    }

    /// Starting step (Hairer, Nørsett & Wanner I, §II.4, "Starting step size").
    /// Expects $f(t_0, y_0)$ in `k[0]`; uses `stage` and `k[1]` as scratch.
    fn initial_step<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t0: f64,
        y0: &[f64],
        p: &AdaptiveParams,
        span: f64,
    ) -> Result<f64, OdeError> {
        let order = self.tableau.order as f64;
        let sc = |j: usize| p.atol + p.rtol * y0[j].abs();
        let n = y0.len().max(1) as f64;
        let d0 = (y0.iter().enumerate().map(|(j, v)| (v / sc(j)).powi(2)).sum::<f64>() / n).sqrt();
        let d1 = (self.k[0].iter().enumerate().map(|(j, v)| (v / sc(j)).powi(2)).sum::<f64>() / n).sqrt();
        let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 }.min(span);
        for (j, st) in self.stage.iter_mut().enumerate() {
            *st = y0[j] + h0 * self.k[0][j];
        }
        let (stage, k1) = (&self.stage, &mut self.k[1]);
        sys.rhs(t0 + h0, stage, k1).map_err(|e| OdeError::rhs(t0 + h0, e))?;
        self.stats.rhs_evaluations += 1;
        let d2 = ((0..y0.len()).map(|j| ((self.k[1][j] - self.k[0][j]) / sc(j)).powi(2)).sum::<f64>() / n).sqrt() / h0;
        let h1 =
            if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(1.0 / (order + 1.0)) };
        Ok((100.0 * h0).min(h1).min(span))
    }
}
