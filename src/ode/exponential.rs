//! Exponential integration of stiff linear relaxation (the remedy for drag
//! relaxation times far below the step).
//!
//! A [`RelaxationSystem`] writes its right-hand side as
//! $\mathbf f(t, \mathbf y) = -\mathbf k(t, \mathbf y) \odot \mathbf y + \mathbf N(t, \mathbf y)$
//! with non-negative relaxation rates $k_i$ (for a particle,
//! $\dot{\mathbf v} = (\mathbf u - \mathbf v)/\tau$ gives $k = 1/\tau$,
//! $N = \mathbf u/\tau$). With $c = -\mathbf k(t_n, \mathbf y_n)$ frozen over the
//! step and $N^\sharp(t, \mathbf y) = \mathbf f(t, \mathbf y) - c \odot \mathbf y$,
//! the Cox–Matthews ETD2RK scheme is
//! $$\mathbf a = e^{ch}\mathbf y_n + h\varphi_1(ch) N^\sharp_n,\qquad
//! \mathbf y_{n+1} = \mathbf a + h\varphi_2(ch)\big(N^\sharp(t_{n+1}, \mathbf a) - N^\sharp_n\big),$$
//! $\varphi_1(z) = (e^z - 1)/z$, $\varphi_2(z) = (e^z - 1 - z)/z^2$ (series
//! for small $|z|$). It is second order, exact for constant-coefficient
//! relaxation towards a linearly moving target, and stable for any $h k$:
//! a relaxation time $10^{-6}$ of the step neither blows up nor forces small
//! steps. Adaptive steps use $\|\mathbf y_{n+1} - \mathbf a\|$ (the
//! exponential-Euler defect) as error estimate.
//!
//! Reference: S. M. Cox, P. C. Matthews, *Exponential time differencing for
//! stiff systems*, J. Comput. Phys. 176 (2002) 430–455, eq. (22).

use super::{IntegrationStats, OdeError};

/// A system split into diagonal relaxation and the rest.
pub trait RelaxationSystem {
    /// The error the right-hand side may return.
    type Error: std::error::Error + Send + Sync + 'static;
    /// Writes the rates $k_i \ge 0$ (1/s) and $N_i$ so that $f = -k \odot y + N$.
    fn split(&mut self, t: f64, y: &[f64], rates: &mut [f64], rest: &mut [f64]) -> Result<(), Self::Error>;
}

/// $(\varphi_1(z), \varphi_2(z))$, accurate for all $z \le 0$.
pub fn phi12(z: f64) -> (f64, f64) {
    if z.abs() < 1e-3 {
        (1.0 + z / 2.0 + z * z / 6.0 + z * z * z / 24.0, 0.5 + z / 6.0 + z * z / 24.0 + z * z * z / 120.0)
    } else {
        let e = z.exp_m1();
        (e / z, (e - z) / (z * z))
    }
}

/// The ETD2RK integrator with its registers.
#[derive(Clone, Debug)]
pub struct ExponentialRk2 {
    rates: Vec<f64>,
    rest0: Vec<f64>,
    rates_a: Vec<f64>,
    rest_a: Vec<f64>,
    a: Vec<f64>,
    stats: IntegrationStats,
    growth_limit: Option<f64>,
}

impl ExponentialRk2 {
    /// An integrator for systems of size `n`.
    pub fn new(n: usize) -> Self {
        Self {
            rates: vec![0.0; n],
            rest0: vec![0.0; n],
            rates_a: vec![0.0; n],
            rest_a: vec![0.0; n],
            a: vec![0.0; n],
            stats: IntegrationStats::default(),
            growth_limit: Some(super::DEFAULT_GROWTH_LIMIT),
        }
    }

    /// The growth limit of [`ExponentialRk2::integrate`] (default
    /// [`super::DEFAULT_GROWTH_LIMIT`]; `None`: no growth check).
    pub fn set_growth_limit(&mut self, factor: Option<f64>) -> Result<(), OdeError> {
        self.growth_limit = super::check_growth_factor(factor)?;
        Ok(())
    }

    /// Counters since construction.
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// One step of size `h` > 0; returns the exponential-Euler defect
    /// $\max_i |y_{n+1} - a|_i$; an error for a state of another size, a
    /// non-positive step or a non-finite result.
    pub fn step<S: RelaxationSystem>(&mut self, sys: &mut S, t: f64, y: &mut [f64], h: f64) -> Result<f64, OdeError> {
        self.step_bounded(sys, t, y, h, (0.0, f64::INFINITY))
    }

    fn step_bounded<S: RelaxationSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64],
        h: f64,
        bound: (f64, f64),
    ) -> Result<f64, OdeError> {
        super::check_size(self.a.len(), y.len())?;
        super::check_step(t, h)?;
        sys.split(t, y, &mut self.rates, &mut self.rest0).map_err(|e| OdeError::rhs(t, e))?;
        for i in 0..y.len() {
            let (p1, _) = phi12(-self.rates[i] * h);
            self.a[i] = (-self.rates[i] * h).exp() * y[i] + h * p1 * self.rest0[i];
        }
        let t1 = t + h;
        sys.split(t1, &self.a, &mut self.rates_a, &mut self.rest_a).map_err(|e| OdeError::rhs(t1, e))?;
        self.stats.rhs_evaluations += 2;
        let mut defect: f64 = 0.0;
        for i in 0..y.len() {
            // N#(a) = f(a) - c a = -k_a a + N_a + k_n a.
            let n_a = self.rest_a[i] + (self.rates[i] - self.rates_a[i]) * self.a[i];
            let (_, p2) = phi12(-self.rates[i] * h);
            let y1 = self.a[i] + h * p2 * (n_a - self.rest0[i]);
            defect = defect.max((y1 - self.a[i]).abs());
            y[i] = y1;
        }
        self.stats.steps += 1;
        super::check_bounded(t1, y, bound)?;
        Ok(defect)
    }

    /// Integrates from `t0` to `t1` with equal steps of at most `dt`.
    pub fn integrate<S: RelaxationSystem>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        dt: f64,
    ) -> Result<IntegrationStats, OdeError> {
        let before = self.stats;
        let (n, growth) = (self.a.len(), self.growth_limit);
        super::equal_steps(y, n, growth, (t0, t1, dt), |y, t, h, bound| {
            self.step_bounded(sys, t, y, h, bound).map(|_| ())
        })?;
        Ok(super::stats_since(self.stats, before))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_functions_are_smooth_across_the_series_switch() {
        for z in [-1e-3 * 0.999, -1e-3 * 1.001, -0.5, -1e6] {
            let (p1, p2) = phi12(z);
            let e = z.exp();
            if z < -1e-2 {
                assert!((p1 - (e - 1.0) / z).abs() < 1e-15 && (p2 - (e - 1.0 - z) / (z * z)).abs() < 1e-15);
            }
            assert!(p1 > 0.0 && p1 <= 1.0 && p2 > 0.0 && p2 <= 0.5);
        }
        let (a, b) = (phi12(-0.999e-3), phi12(-1.001e-3));
        assert!((a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6);
    }
}
