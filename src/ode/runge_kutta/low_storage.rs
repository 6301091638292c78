//! Williamson 2N-storage Runge–Kutta schemes,
//! $$\Delta\mathbf u \leftarrow A_i \Delta\mathbf u + h\,\mathbf f(t + c_i h, \mathbf u),\qquad
//! \mathbf u \leftarrow \mathbf u + B_i \Delta\mathbf u,\qquad i = 1..s,$$
//! executed as written: the solution, the accumulator $\Delta\mathbf u$ and the
//! right-hand-side output are the only registers, whatever the number of
//! stages (an $s$-stage tableau integrator holds $s + 1$).
//!
//! Reference: J. H. Williamson, *Low-storage Runge–Kutta schemes*, J. Comput.
//! Phys. 35 (1980) 48–56; M. H. Carpenter, C. A. Kennedy, *Fourth-order
//! 2N-storage Runge–Kutta schemes*, NASA TM-109112 (1994).

use super::fused::low_storage_update;
use crate::ode::{
    ButcherTableau, DEFAULT_GROWTH_LIMIT, IntegrationStats, OdeError, OdeSystem, StageHook, check_bounded,
    check_growth_factor, check_size, check_step, equal_steps, stats_since,
};

/// A 2N-storage Runge–Kutta scheme with its registers.
#[derive(Clone, Debug)]
pub struct LowStorageRk {
    /// Short name.
    pub name: &'static str,
    /// Where the coefficients come from.
    pub reference: &'static str,
    /// $A_i$ ($A_1 = 0$).
    pub a: Vec<f64>,
    /// $B_i$.
    pub b: Vec<f64>,
    /// $c_i$.
    pub c: Vec<f64>,
    /// Order.
    pub order: usize,
    acc: Vec<f64>,
    f: Vec<f64>,
    growth_limit: Option<f64>,
    stats: IntegrationStats,
}

impl LowStorageRk {
    /// Carpenter–Kennedy RK4(5): five stages, fourth order, "solution 3" of
    /// NASA TM-109112 (1994), Table 1.
    pub fn carpenter_kennedy_rk45(n: usize) -> Self {
        Self {
            name: "Carpenter-Kennedy 2N RK4(5)",
            reference: "Carpenter & Kennedy, NASA TM-109112 (1994), solution 3",
            a: vec![
                0.0,
                -567301805773.0 / 1357537059087.0,
                -2404267990393.0 / 2016746695238.0,
                -3550918686646.0 / 2091501179385.0,
                -1275806237668.0 / 842570457699.0,
            ],
            b: vec![
                1432997174477.0 / 9575080441755.0,
                5161836677717.0 / 13612068292357.0,
                1720146321549.0 / 2090206949498.0,
                3134564353537.0 / 4481467310338.0,
                2277821191437.0 / 14882151754819.0,
            ],
            c: vec![
                0.0,
                1432997174477.0 / 9575080441755.0,
                2526269341429.0 / 6820363962896.0,
                2006345519317.0 / 3224310063776.0,
                2802321613138.0 / 2924317926251.0,
            ],
            order: 4,
            acc: vec![0.0; n],
            f: vec![0.0; n],
            growth_limit: Some(DEFAULT_GROWTH_LIMIT),
            stats: IntegrationStats::default(),
        }
    }

    /// Counters since construction.
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// The equivalent Butcher tableau (for analysis: order conditions,
    /// stability polynomial). With $\mathbf u_i$ the stage values, $\mathbf u_i
    /// = \mathbf u_0 + h\sum_j a_{ij}\mathbf k_j$ follows by tracking the
    /// coefficients of both registers through the recursion.
    pub fn to_tableau(&self) -> ButcherTableau {
        let s = self.a.len();
        let mut a = vec![0.0; s * s];
        let mut acc = vec![0.0; s]; // Δu as coefficients of k_j
        let mut u = vec![0.0; s]; // u - u0 as coefficients of k_j
        for i in 0..s {
            a[i * s..i * s + s].copy_from_slice(&u);
            for v in acc.iter_mut() {
                *v *= self.a[i];
            }
            acc[i] += 1.0;
            for j in 0..s {
                u[j] += self.b[i] * acc[j];
            }
        }
        ButcherTableau {
            name: self.name,
            reference: self.reference,
            a,
            b: u,
            c: self.c.clone(),
            b_embedded: None,
            order: self.order,
            embedded_order: 0,
            fsal: false,
        }
    }

    /// The growth limit of [`LowStorageRk::integrate`] (default
    /// [`DEFAULT_GROWTH_LIMIT`]; `None`: no growth check).
    pub fn set_growth_limit(&mut self, factor: Option<f64>) -> Result<(), OdeError> {
        self.growth_limit = check_growth_factor(factor)?;
        Ok(())
    }

    /// The state size the integrator was built for.
    pub(crate) fn size(&self) -> usize {
        self.f.len()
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
        check_size(self.f.len(), y.len())?;
        check_step(t, h)?;
        sys.begin_step(t, y, self.a.len()).map_err(|e| OdeError::rhs(t, e))?;
        for i in 0..self.a.len() {
            let ti = t + self.c[i] * h;
            sys.rhs(ti, y, &mut self.f).map_err(|e| OdeError::rhs(ti, e))?;
            self.stats.rhs_evaluations += 1;
            let (ai, bi) = (self.a[i], self.b[i]);
            // A_1 = 0: the first stage starts the register afresh, so a non-finite value left by a failed
            // step (redone by `TimeStep::CourantRetry`) cannot leak in through 0 · NaN.
            low_storage_update(&mut self.acc, y, &self.f, (ai, bi, h), i == 0, sys.parallel());
            let tn = if i + 1 < self.c.len() { t + self.c[i + 1] * h } else { t + h };
            if let Some(f) = hook.as_mut() {
                f(tn, y);
            }
            sys.limit(tn, y).map_err(|e| OdeError::limiter(tn, e))?;
        }
        check_bounded(t + h, y, bound)?;
        self.stats.steps += 1;
        Ok(())
    }

    /// Adds steps redone by the Courant driver to the rejected count.
    pub(crate) fn count_redone(&mut self, n: u64) {
        self.stats.rejected += n;
    }

    /// Integrates from `t0` to `t1` with equal steps of at most `dt`; stops
    /// with [`OdeError::Diverged`] past the growth limit.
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
        let (n, growth) = (self.f.len(), self.growth_limit);
        equal_steps(y, n, growth, (t0, t1, dt), |y, t, h, bound| {
            self.step_bounded(sys, t, y, h, hook.as_deref_mut().map(|f| f as StageHook<'_>), bound)
        })?;
        Ok(stats_since(self.stats, before))
    }
}
