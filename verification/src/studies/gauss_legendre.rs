//! The `gauss-legendre` study: the DGSEM on Gauss–Legendre nodes (issue
//! #12), verified like the Gauss–Lobatto scheme: advection orders in 1-D,
//! 2-D and 3-D on Cartesian, perturbed and Gmsh meshes, and the isentropic
//! vortex on Cartesian and perturbed meshes (free-stream preservation is in
//! the `free-stream` study, which runs both node sets).

use super::{bounded, cells, euler_job, perturbed, scalar_job, vortex_levels};
use crate::drivers::{EulerCase, EulerForm, MeshSpec, ScalarCase};
use crate::study::{Job, Study, Tier, data};

/// The `gauss-legendre` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct GaussLegendre;

impl Study for GaussLegendre {
    fn name(&self) -> &'static str {
        "gauss-legendre"
    }
    fn description(&self) -> &'static str {
        "DGSEM on Gauss-Legendre nodes: advection 1-D/2-D/3-D, Cartesian, perturbed and Gmsh; Euler vortex, Cartesian and perturbed"
    }
    fn intro(&self) -> &'static str {
        INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        jobs(tier.is_quick())
    }
}

fn jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    let a = ScalarCase::AdvectionGaussLegendre;
    let vortex = |p: usize, mesh: MeshSpec| euler_job::<2, 4>(EulerCase::Vortex, EulerForm::WeakGaussLegendre, p, mesh);
    if quick {
        jobs.push(("2-D N=3".into(), scalar_job::<2>(a, 3, MeshSpec::Cartesian(cells(3, 128, true)), None)));
        let mesh = MeshSpec::Perturbed { cells: 4, levels: 4, amplitude: 0.2, seed: 2026 };
        jobs.push(("perturbed N=2".into(), scalar_job::<2>(a, 2, mesh, Some(3))));
        jobs.push(("vortex p=2 cartesian".into(), vortex(2, bounded(16, 3))));
        return jobs;
    }
    for p in 1..=5 {
        jobs.push((format!("1-D N={p}"), scalar_job::<1>(a, p, MeshSpec::Cartesian(cells(p, 128, false)), None)));
    }
    for p in 1..=5 {
        jobs.push((format!("2-D N={p}"), scalar_job::<2>(a, p, MeshSpec::Cartesian(cells(p, 128, false)), None)));
    }
    for p in 1..=3 {
        let c = if p == 1 { vec![8, 16, 32, 64] } else { vec![4, 8, 16, 32] };
        jobs.push((format!("3-D N={p}"), scalar_job::<3>(a, p, MeshSpec::Cartesian(c), None)));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 } + usize::from(p > 2);
        let mesh = MeshSpec::Perturbed { cells: 4, levels, amplitude: 0.2, seed: 2026 };
        jobs.push((format!("perturbed N={p}"), scalar_job::<2>(a, p, mesh, Some(3))));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 };
        let mesh = MeshSpec::Gmsh { path: data("square_h0.5.msh"), levels };
        jobs.push((format!("gmsh N={p}"), scalar_job::<2>(a, p, mesh, None)));
    }
    for p in 1..=5 {
        for pert in [false, true] {
            let levels = vortex_levels(p, pert);
            let (c, n) = (levels[0], levels.len());
            let mesh = if pert { perturbed(c, n) } else { bounded(c, n) };
            let name = if pert { "perturbed" } else { "cartesian" };
            jobs.push((format!("vortex p={p} {name}"), vortex(p, mesh)));
        }
    }
    jobs
}

const INTRO: &str = "The DGSEM on Gauss–Legendre (GL) nodes (`DgParams::nodes = NodeSet::GaussLegendre`): \
face states interpolated from the volume nodes along the lines normal to each face, surface fluxes lifted \
onto those lines with ℓ_j(±1)/w_j, face normals the interpolants of the volume metric terms (Kopriva 2009, \
ch. 5 and 8; FLEXI's Gauss nodes). The cases, meshes, time integration and required orders are those of \
the `advection` and `euler-vortex` studies on Gauss–Lobatto nodes, so the tables compare one to one: \
design order N + 1 (margin 0.2 in L1/L2; L∞ N + 1 − 0.5, and N − 0.2 on perturbed meshes; on Gmsh meshes \
L2 N + 1/2 and L∞ N as there). The GL quadrature is exact to degree 2N + 1 rather than 2N − 1; the errors \
at the same degree and mesh are accordingly smaller (Gassner & Kopriva, SIAM J. Sci. Comput. 33 (2011) 2560).";
