//! The `rk-order` study: observed orders, stability intervals and adaptive step counts of the Runge–Kutta methods.

use crate::drivers::{RkMethod, TestProblem, default_steps, rk_convergence, rk_stability_interval};
use crate::study::{Extra, Job, Study, Tier};

/// The `rk-order` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct RkOrder;

impl Study for RkOrder {
    fn name(&self) -> &'static str {
        "rk-order"
    }
    fn description(&self) -> &'static str {
        "explicit Runge-Kutta methods: observed order, real stability intervals, adaptive step counts"
    }
    fn intro(&self) -> &'static str {
        RK_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        rk_jobs(tier.is_quick())
    }
    fn extra(&self, tier: Tier) -> Extra {
        let _ = tier;
        (rk_extra(), vec![], vec![])
    }
}

fn rk_jobs(_quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for m in RkMethod::ALL {
        for prob in [TestProblem::ExpSin, TestProblem::Kepler(0.5)] {
            jobs.push((
                format!("{} / {}", m.name(), prob.name()),
                Box::new(move || {
                    rk_convergence(m, prob, &default_steps(m, prob)).map(|r| vec![r]).map_err(|e| e.to_string())
                }),
            ));
        }
    }
    jobs
}

fn rk_extra() -> String {
    use kinspray::ode::{AdaptiveParams, ButcherTableau, ExplicitRungeKutta, FnSystem};
    let mut s = String::from(
        "## Real stability intervals\n\nLargest $r$ with $|R(-x)| \\le 1$ on $[0, r]$, from the stability polynomial and, \
         independently, by stepping $y' = -xy$ with the method's own execution path.\n\n\
         | method | stages | polynomial | stepping | published |\n|---|---:|---:|---:|---|\n",
    );
    for m in RkMethod::ALL {
        let (a, b) = rk_stability_interval(m);
        let published = match m {
            RkMethod::ForwardEuler | RkMethod::Ssprk22 => "2 (exact)",
            RkMethod::Ssprk33 | RkMethod::BogackiShampine32 => "2.5127 (Hairer & Wanner II, §IV.2)",
            RkMethod::Rk4 => "2.7853 (Hairer & Wanner II, §IV.2)",
            RkMethod::DormandPrince54 => "3.3066 (Hairer & Wanner II, §IV.2)",
            _ => "not located; two independent computations agree",
        };
        s.push_str(&format!("| {} | {} | {a:.6} | {b:.6} | {published} |\n", m.name(), m.tableau().stages()));
    }
    s.push_str(
        "\n## Adaptive integration\n\nKepler problem, $e = 0.5$, one period, PI controller (β₁ = 0.7, β₂ = 0.4, safety 0.9), \
         global max-norm error at $t = 2\\pi$.\n\n| method | tol | steps | rejected | RHS evaluations | error |\n|---|---:|---:|---:|---:|---:|\n",
    );
    let prob = TestProblem::Kepler(0.5);
    for t in [ButcherTableau::bogacki_shampine32(), ButcherTableau::dormand_prince54()] {
        for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let (t0, t1) = prob.interval();
            let mut y = prob.exact(t0);
            let name = t.name;
            let mut rk = ExplicitRungeKutta::new(t.clone(), 4);
            let p = AdaptiveParams { atol: tol, rtol: tol, ..Default::default() };
            let st = rk.integrate_adaptive(
                &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)),
                &mut y,
                t0,
                t1,
                &p,
                None,
            );
            match st {
                Ok(st) => {
                    let err = y.iter().zip(prob.exact(t1)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                    s.push_str(&format!(
                        "| {name} | {tol:.0e} | {} | {} | {} | {err:.3e} |\n",
                        st.steps, st.rejected, st.rhs_evaluations
                    ));
                }
                Err(e) => s.push_str(&format!("| {name} | {tol:.0e} | failed: {e} | | | |\n")),
            }
        }
    }
    s
}

const RK_INTRO: &str = "Fixed-step integration of $y' = y\\cos t$ ($y = e^{\\sin t}$, $t \\in [0, 2]$) and the Kepler \
two-body problem with eccentricity 0.5 over one period (exact solution from Kepler's equation). Max-norm error at the \
final time; the Carpenter–Kennedy scheme runs through its 2N-storage path, the others by tableau. Required: \
least-squares order ≥ p − 0.1.";
