//! Work–precision of the ODE integrators on particle-drag relaxation.
//!
//! A particle in a steady, non-uniform 1-D gas flow $u(x) = U (1 + \tfrac12 \sin(2\pi x / L))$
//! with Stokes drag: $\dot x = v$, $\dot v = (u(x) - v)/\tau$, $x(0) = 0$,
//! $v(0) = 0$, integrated over $T$. The reference solution is Dormand–Prince
//! 5(4) at tolerance $10^{-14}$. Each method runs at a sweep of step sizes or
//! tolerances; the report lists error, right-hand-side evaluations and wall
//! time, the speed/accuracy trade a user chooses from.

use kinspray::ode::{
    AbmMode, AbmParams, AdamsBashforthMoulton, AdaptiveParams, ButcherTableau, ExplicitRungeKutta, ExponentialRk2,
    FnSystem, StepControl, StiffnessPolicy,
};
use kinspray::verify::cases::DragRelaxation;
use serde::Serialize;
use std::time::Instant;

/// One point of a work–precision curve.
#[derive(Clone, Debug, Serialize)]
pub struct WorkPoint {
    /// Method.
    pub method: String,
    /// Step (s) or tolerance.
    pub setting: f64,
    /// Relative error of the final velocity.
    pub error: f64,
    /// Right-hand-side evaluations (an ETD2 step counts its two splits).
    pub rhs_evaluations: u64,
    /// Wall time of the integration (s), best of three.
    pub wall_time: f64,
}

/// Best wall time of three runs; `None` if the run failed (an unstable step
/// size blows up and is reported as such, not as a point).
fn best_of_three(mut f: impl FnMut() -> Option<(f64, u64)>) -> Option<(f64, u64, f64)> {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let t = Instant::now();
        out = f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    let (e, n) = out?;
    e.is_finite().then_some((e, n, best))
}

/// Runs every method over its sweep.
pub fn ode_work_precision(prob: DragRelaxation) -> Vec<WorkPoint> {
    let reference = prob.reference();
    let err = |y: &[f64]| ((y[1] - reference[1]) / reference[1]).abs();
    let mut pts = Vec::new();
    let rhs = move |_t: f64, y: &[f64], dy: &mut [f64]| prob.rhs(y, dy);
    // From h = 4 tau (stiff for the explicit methods) down to h = tau / 500.
    let steps: Vec<usize> = (0..12).map(|k| 5usize << k).collect();
    let mut push = |method: &str, setting: f64, r: Option<(f64, u64, f64)>| {
        if let Some((error, rhs_evaluations, wall_time)) = r {
            pts.push(WorkPoint { method: method.into(), setting, error, rhs_evaluations, wall_time });
        }
    };
    for &n in &steps {
        let h = prob.t_end / n as f64;
        let r = best_of_three(|| {
            let mut y = [0.0, 0.0];
            let params = AbmParams {
                control: StepControl::Fixed { h },
                stiffness: StiffnessPolicy::Ignore,
                ..Default::default()
            };
            let mut abm = AdamsBashforthMoulton::new(2, params).ok()?;
            abm.integrate(&mut FnSystem(rhs), 0.0, &mut y, prob.t_end, None).ok()?;
            Some((err(&y), abm.stats().rhs_evaluations))
        });
        push("ABM4 PECE fixed", h, r);
        let r = best_of_three(|| {
            let mut y = [0.0, 0.0];
            let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 2);
            let s = rk.integrate(&mut FnSystem(rhs), &mut y, 0.0, prob.t_end, h, None).ok()?;
            Some((err(&y), s.rhs_evaluations))
        });
        push("RK4 fixed", h, r);
        let r = best_of_three(|| {
            let mut y = [0.0, 0.0];
            let mut sys = prob;
            let s = ExponentialRk2::new(2).integrate(&mut sys, &mut y, 0.0, prob.t_end, h).ok()?;
            Some((err(&y), s.rhs_evaluations))
        });
        push("ETD2 (stiffness remedy) fixed", h, r);
    }
    for k in 2..=12 {
        let tol = 10f64.powi(-k);
        let r = best_of_three(|| {
            let mut y = [0.0, 0.0];
            let control = StepControl::adaptive(tol, tol);
            let mut abm =
                AdamsBashforthMoulton::new(2, AbmParams { mode: AbmMode::Pece, control, ..Default::default() }).ok()?;
            abm.integrate(&mut FnSystem(rhs), 0.0, &mut y, prob.t_end, None).ok()?;
            Some((err(&y), abm.stats().rhs_evaluations))
        });
        push("ABM4 PECE variable", tol, r);
        let r = best_of_three(|| {
            let mut y = [0.0, 0.0];
            let mut rk = ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), 2);
            let p = AdaptiveParams { atol: tol, rtol: tol, ..Default::default() };
            let s = rk.integrate_adaptive(&mut FnSystem(rhs), &mut y, 0.0, prob.t_end, &p, None).ok()?;
            Some((err(&y), s.rhs_evaluations))
        });
        push("Dormand-Prince 5(4) variable", tol, r);
    }
    pts
}

/// For each target error $10^{-3} \dots 10^{-10}$, the cheapest point (in RHS
/// evaluations) of each method that reaches it.
pub fn cheapest_per_error(points: &[WorkPoint]) -> Vec<(f64, String, Option<&WorkPoint>)> {
    let mut methods: Vec<String> = points.iter().map(|p| p.method.clone()).collect();
    methods.dedup();
    methods.sort();
    methods.dedup();
    let mut out = Vec::new();
    for k in 3..=10 {
        let target = 10f64.powi(-k);
        for m in &methods {
            let best = points.iter().filter(|p| &p.method == m && p.error <= target).min_by_key(|p| p.rhs_evaluations);
            out.push((target, m.clone(), best));
        }
    }
    out
}
