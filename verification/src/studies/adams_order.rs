//! The `adams-order` study: observed orders and stability of the Adams–Bashforth–Moulton methods.

use crate::drivers::{TestProblem, adams_convergence, adams_stepping_stability, adams_steps};
use crate::study::{Extra, ExtraPlot, Job, Study, Tier};
use kinspray::ode::AbmMode;
use kinspray::ode::stability::{AdamsScheme, adams_real_stability_interval};

/// The `adams-order` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct AdamsOrder;

impl Study for AdamsOrder {
    fn name(&self) -> &'static str {
        "adams-order"
    }
    fn description(&self) -> &'static str {
        "Adams-Bashforth-Moulton: observed order of every order and mode, stability intervals and regions"
    }
    fn intro(&self) -> &'static str {
        ADAMS_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        adams_jobs(tier.is_quick())
    }
    fn extra(&self, tier: Tier) -> Extra {
        let _ = tier;
        (adams_extra(), vec![], vec![ExtraPlot::AdamsStability])
    }
}

fn adams_jobs(_quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for k in 1..=5 {
        for mode in [AbmMode::Explicit, AbmMode::Pec, AbmMode::Pece, AbmMode::Iterated(2)] {
            for prob in [TestProblem::Kepler(0.3), TestProblem::ProtheroRobinson(-1.0), TestProblem::ExpSin] {
                jobs.push((
                    format!("k={k} {} {}", mode, prob.name()),
                    Box::new(move || {
                        adams_convergence(k, mode, prob, &adams_steps(k, mode, prob))
                            .map(|r| vec![r])
                            .map_err(|e| e.to_string())
                    }),
                ));
            }
        }
    }
    jobs
}

fn adams_extra() -> String {
    let mut s = String::from(
        "## Real stability intervals\n\nLargest $r$ with every root of the step map inside the unit disc for \
         $h\\lambda \\in [-r, 0]$: from the spectral radius of the step matrix, and (in brackets) by stepping the \
         integrator itself on $y' = -xy$, $h = 1$, for 3000 steps. Published: AB 2, 1, 6/11, 3/10, 90/551; AM (order \
         3–5) 6, 3, 90/49 (Hairer & Wanner, *Solving ODEs II*, §V.1); ABM4 PECE ≈ 1.28. AM of order 1 and 2 is \
         A-stable (∞).\n\n| order | AB | AM | PEC | PECE | P(EC)²E |\n|---:|---:|---:|---:|---:|---:|\n",
    );
    for k in 1..=5 {
        let am = adams_real_stability_interval(k, AdamsScheme::Moulton);
        let am = if am >= 19.9 { "∞".to_string() } else { format!("{am:.4}") };
        let cell = |mode: AbmMode| {
            let scheme =
                if mode == AbmMode::Explicit { AdamsScheme::Bashforth } else { AdamsScheme::PredictorCorrector(mode) };
            format!("{:.4} ({:.4})", adams_real_stability_interval(k, scheme), adams_stepping_stability(k, mode))
        };
        s.push_str(&format!(
            "| {k} | {} | {am} | {} | {} | {} |\n",
            cell(AbmMode::Explicit),
            cell(AbmMode::Pec),
            cell(AbmMode::Pece),
            cell(AbmMode::Iterated(2))
        ));
    }
    s.push_str("\n![Stability regions](adams-order-stability-regions.svg)\n");
    s
}

const ADAMS_INTRO: &str = "Fixed-step Adams integration (orders 1–5; AB alone, PEC, PECE, P(EC)²E) of the Kepler \
problem with eccentricity 0.3 over one period, the Prothero–Robinson relaxation $y' = -(y - \\sin t) + \\cos t$ and \
$y' = y\\cos t$; start-up by Dormand–Prince 5(4) steps. Max-norm error at the final time; four step sizes shown, \
least-squares order over the finest three, required ≥ k − 0.1. JSON rows carry `method`, `order`, `mode`.";
