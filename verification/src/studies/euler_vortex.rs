//! The `euler-vortex` study: the isentropic vortex on Cartesian and perturbed meshes, N = 1–5.

use super::{bounded, euler_job, perturbed, vortex_levels};
use crate::drivers::{EulerCase, EulerForm};
use crate::study::{Job, Study, Tier};

/// The `euler-vortex` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct EulerVortex;

impl Study for EulerVortex {
    fn name(&self) -> &'static str {
        "euler-vortex"
    }
    fn description(&self) -> &'static str {
        "Euler DGSEM, isentropic vortex, N = 1-5, Cartesian and perturbed unstructured meshes"
    }
    fn intro(&self) -> &'static str {
        VORTEX_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        vortex_jobs(tier.is_quick())
    }
}

fn vortex_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    if quick {
        jobs.push((
            "vortex p=2 cartesian".into(),
            euler_job::<2, 4>(EulerCase::Vortex, EulerForm::Weak, 2, bounded(16, 3)),
        ));
        return jobs;
    }
    for p in 1..=5 {
        for pert in [false, true] {
            let levels = vortex_levels(p, pert);
            let (c, n) = (levels[0], levels.len());
            let mesh = if pert { perturbed(c, n) } else { bounded(c, n) };
            let name = if pert { "perturbed" } else { "cartesian" };
            jobs.push((format!("vortex p={p} {name}"), euler_job::<2, 4>(EulerCase::Vortex, EulerForm::Weak, p, mesh)));
        }
    }
    jobs
}

const VORTEX_INTRO: &str = "The isentropic vortex (Shu 1997; the Trixi.jl vortex: ρ∞ = 1, v∞ = (1, 1), p∞ = 25, \
ε = 5, γ = 1.4) on [-5, 5]^2 with exact Dirichlet data to t = 1 (a quarter of the nodes of the periodic [-10, 10]^2 \
setup for the same resolution of the unit vortex core), weak-form DGSEM with the HLLC flux, Carpenter–Kennedy RK4(5) \
at Courant number 0.5 (reduced with h for N + 1 > 4), on Cartesian meshes and on randomly perturbed (15 %) \
unstructured hierarchies. Four levels, except five at N = 3 on Cartesian meshes and at N = 1, 4, 5 on perturbed \
ones, and six at N = 3 on perturbed ones (each hierarchy is the shortest whose finest three levels are \
asymptotic); the least-squares order is fitted over \
the finest three (coarser levels, 1.25 m elements for a 1 m vortex core, are pre-asymptotic). Required: L2 ≥ N + 1 \
− 0.2 for every variable; L∞(ρ) ≥ N + 1 − 0.5 on Cartesian meshes and ≥ N − 0.2 on perturbed ones (the pointwise \
estimate of DG on non-affine meshes, as in the advection study).";
