//! The `advection` study: DGSEM for linear advection on Cartesian, perturbed, Gmsh and smoothly distorted meshes.

use super::{cells, scalar_job};
use crate::drivers::{MeshSpec, ScalarCase};
use crate::study::{Job, Study, Tier, data};

/// The `advection` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Advection;

impl Study for Advection {
    fn name(&self) -> &'static str {
        "advection"
    }
    fn description(&self) -> &'static str {
        "DGSEM, linear advection, upwind flux: 1-D/2-D/3-D Cartesian, perturbed and Gmsh hierarchies"
    }
    fn intro(&self) -> &'static str {
        ADVECTION_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        advection_jobs(tier.is_quick())
    }
}

fn advection_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    let a = ScalarCase::Advection;
    for p in 1..=5 {
        jobs.push((format!("1-D N={p}"), scalar_job::<1>(a, p, MeshSpec::Cartesian(cells(p, 128, quick)), None)));
    }
    for p in 1..=5 {
        jobs.push((format!("2-D N={p}"), scalar_job::<2>(a, p, MeshSpec::Cartesian(cells(p, 128, quick)), None)));
    }
    for p in 1..=3 {
        // 3-D: the quick levels, plus one finer level in the full study.
        let c = if quick {
            cells(p, 64, true)
        } else if p == 1 {
            vec![8, 16, 32, 64]
        } else {
            vec![4, 8, 16, 32]
        };
        jobs.push((format!("3-D N={p}"), scalar_job::<3>(a, p, MeshSpec::Cartesian(c), None)));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 } + usize::from(!quick && p > 2);
        let mesh = MeshSpec::Perturbed { cells: 4, levels, amplitude: 0.2, seed: 2026 };
        jobs.push((format!("perturbed N={p}"), scalar_job::<2>(a, p, mesh, Some(3))));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 };
        let mesh = MeshSpec::Gmsh { path: data("square_h0.5.msh"), levels };
        jobs.push((format!("gmsh N={p}"), scalar_job::<2>(a, p, mesh, None)));
    }
    if !quick {
        for p in 1..=4 {
            let mesh = MeshSpec::SmoothlyDistorted { cells: cells(p, 64, false), amplitude: 0.1 };
            jobs.push((format!("smooth N={p}"), scalar_job::<2>(a, p, mesh, Some(3))));
        }
    }
    jobs
}

const ADVECTION_INTRO: &str = "Linear advection $\\partial_t u + \\nabla\\cdot(\\mathbf a u) = 0$ with \
$\\mathbf a = (1, 0.5, 0.25)$ m/s of $u = 1 + \\tfrac12\\prod_d \\sin(\\pi(x_d - a_d t))$ on $[-1,1]^D$ to $t = 0.5$ s; \
DGSEM on LGL nodes, weak form, upwind surface flux, Carpenter–Kennedy RK4(5) at CFL 0.8 (time step reduced as \
$(h/h_0)^{(N+1)/4-1}$ for $N > 3$ so the time error converges at the spatial order). Errors with over-integration \
($2(N+1)$ Gauss points per direction). Cartesian meshes are periodic; the others carry the exact solution as \
Dirichlet data (upwind: inflow only). *perturbed+refined*: a 4×4 mesh with interior vertices moved randomly by 20 % \
of the edge length, then refined uniformly; *gmsh+refined*: the committed `tests/data/square_h0.5.msh` (Gmsh 4.8, \
Frontal-Delaunay + Blossom recombination, all quads) refined uniformly; *smooth-distorted*: vertices moved by \
$x_d + 0.1\\prod_k \\sin(\\pi x_k)$. Orders are least-squares fits over the levels marked fitted.\n\n\
On the Gmsh hierarchy L1 converges at the design order, L2 near $N + 3/4$ and L∞ near $N$: the error concentrates \
along faces nearly parallel to the characteristics (the hot spot moves with $\\mathbf a$), which refinement keeps. \
This is the sharp estimate of upwind DG on general meshes, $N + 1/2$ in L2 (Johnson & Pitkäranta 1986; Peterson 1991); \
$N + 1$ needs faces bounded away from the flow direction (Richter 1988), as in the Cartesian-derived hierarchies.";
