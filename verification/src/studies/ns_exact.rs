//! The `ns-exact` study: exact viscous flows (Couette with viscous heating,
//! plane Poiseuille, Becker's viscous shock), BR1 and LDG, at the degrees
//! where the exact flow is not in the space (see
//! [`crate::drivers::ns_exact_convergence`]).

use crate::drivers::{ExactFlow, ns_exact_convergence};
use crate::study::{Job, Study, Tier};
use kinspray::dg::ViscousScheme;

/// The `ns-exact` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct NsExact;

impl Study for NsExact {
    fn name(&self) -> &'static str {
        "ns-exact"
    }
    fn description(&self) -> &'static str {
        "exact viscous flows: Couette with viscous heating, plane Poiseuille (discrete steady states), Becker's viscous shock"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        jobs(tier.is_quick())
    }
}

fn job(flow: ExactFlow, degree: usize, scheme: ViscousScheme, cells: Vec<usize>) -> Job {
    Box::new(move || ns_exact_convergence(flow, degree, scheme, &cells).map_err(|e| e.to_string()))
}

fn jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        // Couette's temperature is quadratic: in the space from N = 2.
        jobs.push((format!("couette N=1 {scheme}"), job(ExactFlow::Couette, 1, scheme, vec![4, 8, 16])));
        // Poiseuille's temperature is quartic: in the space from N = 4. The
        // quick tier runs LDG at N = 1, the case whose steady iteration
        // stalled before LDG had its boundary penalty (about 1 s).
        let poiseuille: &[usize] = match (quick, scheme) {
            (true, ViscousScheme::Br1) => &[2],
            (true, _) => &[1],
            (false, _) => &[1, 2, 3],
        };
        for &p in poiseuille {
            // N = 3 on 2 elements is pre-asymptotic; from 12 across the error
            // meets the steady tolerance (a residual drop of 1e-10).
            let cells = if p == 3 { vec![2, 4, 8] } else { vec![4, 8, 16] };
            jobs.push((format!("poiseuille N={p} {scheme}"), job(ExactFlow::Poiseuille, p, scheme, cells)));
        }
        if quick && scheme == ViscousScheme::Ldg {
            continue;
        }
        let becker: &[usize] = if quick { &[3] } else { &[1, 2, 3, 4] };
        for &p in becker {
            // The coarsest asymptotic levels (N = 3: 8 elements is pre-asymptotic, pairwise 3.25).
            let cells = match p {
                3 => vec![16, 32, 64],
                _ => vec![32, 64, 128],
            };
            jobs.push((format!("becker N={p} {scheme}"), job(ExactFlow::Becker, p, scheme, cells)));
        }
    }
    jobs
}

const INTRO: &str = "Exact solutions of the compressible Navier–Stokes equations with their own boundary \
conditions. Couette flow with viscous heating between an isothermal wall at rest and an adiabatic wall moving at \
U = 50 m/s, and plane Poiseuille flow driven by a body force between isothermal walls (H = 0.1 mm, p = 1000 Pa, \
T0 = 300 K, μ = 1.8e-5 Pa s, Pr = 0.72, air), each marched from rest to its discrete steady state (local steps, \
SSP-RK3, residual drop 1e-10) and compared with the exact profile; two periodic elements along the channel, the \
resolution is the number across. Where the exact flow is in the space (Couette from N = 2, Poiseuille from N = 4) the \
discrete steady state is exact to round-off (asserted in `tests/dg/navier_stokes.rs`), so the study runs the degrees \
below. Becker's viscous shock (γ = 5/3, Pr = 3/4, M = √3) travels on [−2, 2] to t = 0.5 with Dirichlet data from the \
profile (HLLC, weak form, Carpenter–Kennedy RK4(5)). The y-momentum of the channel flows is zero and not a series. \
Required: L2 ≥ N + 1 − 0.2, L∞(ρ) ≥ N + 1 − 0.5 over the three resolutions; BR1 at odd N converges at order N for \
diffusion (measured in `tests/dg/parabolic.rs`), so its requirement for the channel flows is N − 0.2 (L∞ N − 0.5); \
Becker's shock keeps N + 1. LDG takes a \
boundary penalty C11 = 1/h_n (`dg::LDG_BOUNDARY_PENALTY`): without it LDG lost about half an order where the exact \
flow meets Dirichlet data (Couette's momentum and energy at N = 1: 1.50 and 1.45, now 1.94 and 1.93) and its steady \
iteration did not converge for Poiseuille flow between two isothermal walls (the residual stalled at a drop of 1e-3 \
for N = 1–3 after 2e6 iterations; it now converges in under a minute). Known failures, reported and not hidden: \
LDG's Becker shock at N = 4 converges at 4.73–4.79 (its Dirichlet data are far from the shock: the penalty changes \
its errors by about 0.1 %, not its order; the pairwise orders rise, 4.68 → 4.79), and LDG's Poiseuille flow at N = 3 at 3.69 in momentum \
(pairwise 3.49 → 3.89: 2 elements across are pre-asymptotic, and from 12 across the error meets the steady \
tolerance). Slow convergence: Becker's shock at N = 2 converges at 2.6–2.8 in L2(ρ) and L2(ρE) with both \
schemes on 32 → 128 elements (N = 1, 3, 4 reach N + 1 with BR1). Run further (2026-12-25, `becker_errors`), \
the pairwise orders keep rising to 1024 elements: with BR1 L2(ρ) 2.64, 2.71, 2.76, 2.80, 2.84, \
L2(ρu) 2.78, 2.88, 2.94, 2.97, 2.98 and L2(ρE) 2.69, 2.78, 2.83, 2.87, 2.89 from 32 → 64 to 512 → 1024 (LDG alike: 2.50 → 2.86, 2.79 → 2.98, 2.60 → 2.90): pre-asymptotic, it seems, rather than an order lost, but the slow \
rise (about 0.05 per doubling, slowing: ρu 2.97 → 2.98) is not explained.";
