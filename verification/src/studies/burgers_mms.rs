//! The `burgers-mms` study: DGSEM for Burgers' equation with a manufactured solution, weak and split form.

use super::{cells, scalar_job};
use crate::drivers::{MeshSpec, ScalarCase};
use crate::study::{Job, Study, Tier};

/// The `burgers-mms` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct BurgersMms;

impl Study for BurgersMms {
    fn name(&self) -> &'static str {
        "burgers-mms"
    }
    fn description(&self) -> &'static str {
        "DGSEM, Burgers' equation, manufactured solution with AD sources, weak and entropy-conservative split form"
    }
    fn intro(&self) -> &'static str {
        BURGERS_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        burgers_jobs(tier.is_quick())
    }
}

fn burgers_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for case in [ScalarCase::BurgersWeak, ScalarCase::BurgersSplit] {
        for p in 1..=4 {
            // The AD source costs three dual-number evaluations per node and
            // stage: the 2-D series keep the quick levels in the full study.
            jobs.push((
                format!("{} 1-D N={p}", case.name()),
                scalar_job::<1>(case, p, MeshSpec::Cartesian(cells(p, 128, quick)), None),
            ));
            jobs.push((
                format!("{} 2-D N={p}", case.name()),
                scalar_job::<2>(case, p, MeshSpec::Cartesian(cells(p, 128, true)), None),
            ));
        }
    }
    jobs
}

const BURGERS_INTRO: &str = "Burgers' equation $\\partial_t u + \\sum_d \\partial_{x_d}(u^2/2) = s$ with the manufactured \
solution $u = 2 + \\tfrac12\\prod_d\\sin(\\pi x_d - t)$ on periodic $[-1,1]^D$ to $t = 0.5$ s. The source $s$ is \
computed by forward-mode automatic differentiation (num-dual) of the exact solution through the equation's own flux. \
Rusanov surface flux; weak form, and the flux-differencing form with Tadmor's entropy-conservative two-point flux.";
