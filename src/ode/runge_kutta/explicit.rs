//! Explicit Runge–Kutta integration by Butcher tableau, fixed step.

use super::fused::linear_combination;
use crate::ode::{
    ButcherTableau, DEFAULT_GROWTH_LIMIT, IntegrationStats, OdeError, OdeSystem, StageHook, check_bounded,
    check_growth_factor, check_size, check_step, equal_steps, stats_since,
};

/// An explicit Runge–Kutta integrator with its stage storage ($s + 1$
/// registers of the system's size, allocated once).
#[derive(Clone, Debug)]
pub struct ExplicitRungeKutta {
    pub(super) tableau: ButcherTableau,
    pub(super) k: Vec<Vec<f64>>,
    pub(super) stage: Vec<f64>,
    /// The stage weights `h a_ij` or `h b_i` of the pass being made.
    pub(super) weights: Vec<f64>,
    pub(super) stats: IntegrationStats,
    pub(super) growth_limit: Option<f64>,
}

impl ExplicitRungeKutta {
    /// An integrator for systems of size `n`.
    pub fn new(tableau: ButcherTableau, n: usize) -> Self {
        let s = tableau.stages();
        Self {
            tableau,
            k: vec![vec![0.0; n]; s],
            stage: vec![0.0; n],
            weights: vec![0.0; s],
            stats: IntegrationStats::default(),
            growth_limit: Some(DEFAULT_GROWTH_LIMIT),
        }
    }

    /// The growth limit of [`ExplicitRungeKutta::integrate`] and the adaptive
    /// driver (default [`DEFAULT_GROWTH_LIMIT`]; `None`: no growth check).
    pub fn set_growth_limit(&mut self, factor: Option<f64>) -> Result<(), OdeError> {
        self.growth_limit = check_growth_factor(factor)?;
        Ok(())
    }

    /// The method.
    pub fn tableau(&self) -> &ButcherTableau {
        &self.tableau
    }

    /// Counters since construction.
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// Evaluates the stages of one step of size `h` from `(t, y)`; stage 0 is
    /// reused from `k[0]` when `first_stage_known`.
    pub(super) fn stages<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        first_stage_known: bool,
        hook: &mut Option<StageHook<'_>>,
    ) -> Result<(), OdeError> {
        let s = self.tableau.stages();
        let parallel = sys.parallel();
        sys.begin_step(t, y, s - usize::from(first_stage_known)).map_err(|e| OdeError::rhs(t, e))?;
        for i in 0..s {
            if i == 0 && first_stage_known {
                continue;
            }
            let ti = t + self.tableau.c[i] * h;
            // stage = y + Σ_j h a_ij k_j, one pass.
            for j in 0..i {
                self.weights[j] = h * self.tableau.a(i, j);
            }
            linear_combination(&mut self.stage, Some(y), &self.weights[..i], &self.k[..i], parallel);
            if i > 0 {
                if let Some(f) = hook.as_mut() {
                    f(ti, &mut self.stage);
                }
                sys.limit(ti, &mut self.stage).map_err(|e| OdeError::limiter(ti, e))?;
            }
            let (stage, k) = (&self.stage, &mut self.k[i]);
            sys.rhs(ti, stage, k).map_err(|e| OdeError::rhs(ti, e))?;
            self.stats.rhs_evaluations += 1;
        }
        Ok(())
    }

    /// `out = base + h Σ b_i k_i` (`base`: `out` itself when `None`), one pass.
    pub(super) fn combine(&mut self, out: &mut [f64], base: Option<&[f64]>, h: f64, b: &[f64], parallel: bool) {
        for (w, &bi) in self.weights.iter_mut().zip(b) {
            *w = h * bi;
        }
        linear_combination(out, base, &self.weights[..b.len()], &self.k[..b.len()], parallel);
    }

    /// The state size the integrator was built for.
    pub(crate) fn size(&self) -> usize {
        self.stage.len()
    }

    /// The growth factor of the divergence check.
    pub(crate) fn growth_limit(&self) -> Option<f64> {
        self.growth_limit
    }

    /// One step of size `h` > 0 from `(t, y)`, in place; an error for a state
    /// of another size, a non-positive step or a non-finite result.
    pub fn step<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        h: f64,
        hook: Option<StageHook<'_>>,
    ) -> Result<(), OdeError> {
        self.step_bounded(sys, t, y, h, hook, (0.0, f64::INFINITY))
    }

    pub(crate) fn step_bounded<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        h: f64,
        mut hook: Option<StageHook<'_>>,
        bound: (f64, f64),
    ) -> Result<(), OdeError> {
        check_size(self.stage.len(), y.len())?;
        check_step(t, h)?;
        self.stages(sys, t, y, h, false, &mut hook)?;
        let b = std::mem::take(&mut self.tableau.b);
        self.combine(y, None, h, &b, sys.parallel());
        self.tableau.b = b;
        if let Some(f) = hook.as_mut() {
            f(t + h, y);
        }
        sys.limit(t + h, y).map_err(|e| OdeError::limiter(t + h, e))?;
        check_bounded(t + h, y, bound)?;
        self.stats.steps += 1;
        Ok(())
    }

    /// Adds steps redone by the Courant driver to the rejected count.
    pub(crate) fn count_redone(&mut self, n: u64) {
        self.stats.rejected += n;
    }

    /// Integrates from `t0` to `t1` with $\lceil (t_1 - t_0)/\Delta t\rceil$ equal steps of at most `dt`;
    /// stops with [`OdeError::Diverged`] past the growth limit.
    pub fn integrate<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        dt: f64,
        mut hook: Option<StageHook<'_>>,
    ) -> Result<IntegrationStats, OdeError> {
        let before = self.stats;
        let (n, growth) = (self.stage.len(), self.growth_limit);
        equal_steps(y, n, growth, (t0, t1, dt), |y, t, h, bound| {
            self.step_bounded(sys, t, y, h, hook.as_deref_mut().map(|f| f as StageHook<'_>), bound)
        })?;
        Ok(stats_since(self.stats, before))
    }
}
