//! Observed order and stability of the Adams–Bashforth–Moulton integrator.

use kinspray::ode::stability::{AdamsScheme, adams_real_stability_interval};
use kinspray::ode::{AbmMode, AbmParams, AdamsBashforthMoulton, FnSystem, OdeError, StepControl, StiffnessPolicy};
use kinspray::verify::ConvergenceResult;
use kinspray::verify::cases::TestProblem;

/// Fixed-step parameters.
pub fn fixed(order: usize, mode: AbmMode, h: f64) -> AbmParams {
    AbmParams {
        order,
        mode,
        control: StepControl::Fixed { h },
        stiffness: StiffnessPolicy::Ignore,
        ..Default::default()
    }
}

/// Step counts in the asymptotic range of order `k` on `problem`, above round-off.
pub fn adams_steps(k: usize, mode: AbmMode, problem: TestProblem) -> Vec<usize> {
    let base = match (k, problem) {
        (1, TestProblem::Kepler(_)) => 20000,
        (1, _) => 1000,
        (2, TestProblem::Kepler(_)) => 2000,
        (2, _) => 200,
        (3 | 4, TestProblem::Kepler(_)) => 800,
        (_, TestProblem::Kepler(_)) => 400,
        (5, _) => 25,
        _ => 100,
    };
    // Adams-Bashforth alone has the largest error constants.
    let orbit = matches!(problem, TestProblem::Kepler(_));
    let base = if mode == AbmMode::Explicit && k >= 3 && orbit { base * 2 } else { base };
    (0..4).map(|i| base << i).collect()
}

/// Max-norm error at the final time for each number of fixed steps.
pub fn adams_convergence(
    order: usize,
    mode: AbmMode,
    problem: TestProblem,
    steps: &[usize],
) -> Result<ConvergenceResult, OdeError> {
    let (t0, t1) = problem.interval();
    let exact = problem.exact(t1);
    let mut h = Vec::new();
    let mut err = Vec::new();
    for &n in steps {
        let dt = (t1 - t0) / n as f64;
        let mut y = problem.exact(t0);
        let mut abm = AdamsBashforthMoulton::new(y.len(), fixed(order, mode, dt))?;
        abm.integrate(&mut FnSystem(|t, y: &[f64], dy: &mut [f64]| problem.rhs(t, y, dy)), t0, &mut y, t1, None)?;
        h.push(dt);
        err.push(y.iter().zip(&exact).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())));
    }
    let p = order as f64;
    let name = if mode == AbmMode::Explicit { format!("AB{order}") } else { format!("ABM{order} {mode}") };
    Ok(ConvergenceResult::new(
        "adams-order",
        &format!("{name} / {}", problem.name()),
        0,
        order,
        "-",
        "max",
        h,
        steps.to_vec(),
        err,
        p,
        p - 0.1,
    )
    // Four levels shown, the finest three fitted (the coarsest is often pre-asymptotic).
    .with_fit_from(1)
    .with_tag("method", if mode == AbmMode::Explicit { "AB" } else { "ABM" })
    .with_tag("order", order)
    .with_tag("mode", mode.to_string())
    .with_tag("problem", problem.name()))
}

/// Real stability interval by stepping the actual integrator: the largest
/// $x$ for which $y' = -x y$ with $h = 1$ does not grow, judged over 3000
/// steps by comparing the largest $|y|$ of the last 500 steps with that of
/// steps 1000–1500 (a parasitic mode grows from round-off, so a single end
/// value would misjudge); bisection to $10^{-4}$ relative.
pub fn adams_stepping_stability(order: usize, mode: AbmMode) -> f64 {
    let grows = |x: f64| -> bool {
        let mut y = [1.0];
        let Ok(mut abm) = AdamsBashforthMoulton::new(1, fixed(order, mode, 1.0)) else { return true };
        let mut sys = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy[0] = -x * y[0]);
        let (mut early, mut late) = (0.0f64, 0.0f64);
        for step in 1..=3000 {
            if abm.integrate(&mut sys, (step - 1) as f64, &mut y, step as f64, None).is_err() || !y[0].is_finite() {
                return true;
            }
            let a = y[0].abs();
            if (1000..1500).contains(&step) {
                early = early.max(a);
            } else if step > 2500 {
                late = late.max(a);
            }
        }
        late > early && late > 0.0
    };
    let scheme = if mode == AbmMode::Explicit { AdamsScheme::Bashforth } else { AdamsScheme::PredictorCorrector(mode) };
    let guess = adams_real_stability_interval(order, scheme);
    let (mut lo, mut hi) = (0.5 * guess, 1.5 * guess);
    if grows(lo) || !grows(hi) {
        return f64::NAN;
    }
    while hi - lo > 1e-4 * guess {
        let mid = 0.5 * (lo + hi);
        if grows(mid) { hi = mid } else { lo = mid }
    }
    0.5 * (lo + hi)
}
