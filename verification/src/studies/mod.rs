//! The studies, one file each, and the registry [`all`].

mod adams_order;
mod advection;
mod burgers_mms;
mod drag_laws;
mod euler_mms;
mod euler_vortex;
mod free_stream;
mod gauss_legendre;
mod hydro;
mod impact;
mod materials;
mod nozzle;
mod ns_exact;
mod ns_mms;
mod ode_work_precision;
mod particle_impacts;
mod particles_analytic;
mod peers;
mod rk_order;
mod shock_capturing;
mod shock_capturing_2d;
mod shock_tubes;
mod shock_work_precision;
mod underexpanded_jet;
mod underexpanded_jet_degree;
mod work_precision;

pub use adams_order::AdamsOrder;
pub use advection::Advection;
pub use burgers_mms::BurgersMms;
pub use drag_laws::DragLaws;
pub use euler_mms::EulerMms;
pub use euler_vortex::EulerVortex;
pub use free_stream::FreeStream;
pub use gauss_legendre::GaussLegendre;
pub use hydro::Hydro;
pub use impact::Impact;
pub use materials::Materials;
pub use nozzle::Nozzle;
pub use ns_exact::NsExact;
pub use ns_mms::NsMms;
pub use ode_work_precision::OdeWorkPrecision;
pub use particles_analytic::ParticlesAnalytic;
pub use peers::Peers;
pub use rk_order::RkOrder;
pub use shock_capturing::ShockCapturing;
pub use shock_capturing_2d::{ShockCapturing2d, double_mach_runs};
pub use shock_tubes::ShockTubes;
pub use shock_work_precision::{SEDOV_LEVELS, SOD_LEVELS, ShockWorkPrecision, sedov_settings, sod_settings};
pub use underexpanded_jet::{JET_TIME, UnderexpandedJet, jet_case, jet_runs, log_slope};
pub use underexpanded_jet_degree::{
    DEGREE_STUDY_SLIT_ELEMENT, UnderexpandedJetDegree, jet_degree_case, jet_degree_runs,
};
pub use work_precision::WorkPrecision;

use crate::drivers::{EulerCase, EulerForm, MeshSpec, ScalarCase, euler_convergence, scalar_convergence};
use crate::study::{Job, Study};

/// Every study, in the order of the report's index.
pub fn all() -> Vec<Box<dyn Study>> {
    vec![
        Box::new(Advection),
        Box::new(BurgersMms),
        Box::new(RkOrder),
        Box::new(AdamsOrder),
        Box::new(DragLaws),
        Box::new(ParticlesAnalytic),
        Box::new(Materials),
        Box::new(Hydro),
        Box::new(Impact),
        Box::new(OdeWorkPrecision),
        Box::new(ShockTubes),
        Box::new(ShockCapturing),
        Box::new(ShockCapturing2d),
        Box::new(UnderexpandedJet),
        Box::new(UnderexpandedJetDegree),
        Box::new(ShockWorkPrecision),
        Box::new(EulerVortex),
        Box::new(GaussLegendre),
        Box::new(EulerMms),
        Box::new(FreeStream),
        Box::new(NsMms),
        Box::new(NsExact),
        Box::new(Nozzle),
        Box::new(WorkPrecision),
        Box::new(Peers),
    ]
}

/// The study called `name`.
pub fn find(name: &str) -> Option<Box<dyn Study>> {
    all().into_iter().find(|s| s.name() == name)
}

/// Three (quick) or four (full) levels whose coarsest is asymptotic for degree `p`.
pub(crate) fn cells(p: usize, finest_for_p1: usize, quick: bool) -> Vec<usize> {
    let n = match p {
        1 => finest_for_p1,
        2 => finest_for_p1 / 2,
        _ => finest_for_p1 / 4,
    };
    if quick { vec![n / 4, n / 2, n] } else { vec![n / 4, n / 2, n, 2 * n] }
}

pub(crate) fn scalar_job<const D: usize>(case: ScalarCase, p: usize, mesh: MeshSpec, fit_last: Option<usize>) -> Job {
    Box::new(move || {
        let r = scalar_convergence::<D>(case, p, &mesh).map_err(|e| e.to_string())?;
        Ok(match fit_last {
            Some(k) => r
                .into_iter()
                .map(|x| {
                    let n = x.h.len();
                    x.with_fit_from(n - k)
                })
                .collect(),
            None => r,
        })
    })
}

pub(crate) fn euler_job<const D: usize, const NV: usize>(
    case: EulerCase,
    form: EulerForm,
    p: usize,
    mesh: MeshSpec,
) -> Job
where
    kinspray::equations::Euler<D>: kinspray::equations::ConservationLaw<D, NV>,
    crate::drivers::PeriodicEulerMms: kinspray::verify::ExactSolution<D, NV>,
{
    Box::new(move || euler_convergence::<D, NV>(case, form, p, &mesh).map_err(|e| e.to_string()))
}

pub(crate) fn perturbed(cells: usize, levels: usize) -> MeshSpec {
    MeshSpec::Perturbed { cells, levels, amplitude: 0.15, seed: 3 }
}

pub(crate) fn doubling(c: usize, n: usize) -> Vec<usize> {
    (0..n).map(|k| c << k).collect()
}

/// Vortex levels on [-5, 5]^2 per degree (finest three fitted); perturbed
/// meshes at N >= 3 get a fifth level (still pre-asymptotic at four). The
/// quick subset is N = 2 on [16, 32, 64].
pub(crate) fn vortex_levels(p: usize, perturbed: bool) -> Vec<usize> {
    // The hierarchies are the shortest ones whose finest three levels are asymptotic
    // (pairwise orders within 0.1 of the fit): N = 1 perturbed and N = 3 need one more
    // level than the rest.
    match (p, perturbed) {
        (1, false) => doubling(16, 4),
        (1, true) => doubling(16, 5),
        (3, false) => doubling(8, 5),
        (3, true) => doubling(8, 6),
        (2, _) | (_, false) => doubling(8, 4),
        _ => doubling(8, 5),
    }
}

pub(crate) fn bounded(cells: usize, levels: usize) -> MeshSpec {
    MeshSpec::Perturbed { cells, levels, amplitude: 0.0, seed: 0 }
}

/// The JSON row of `run` with its `study` and `kind`.
pub(crate) fn tagged_row(run: &impl serde::Serialize, study: &str, kind: &str) -> Result<serde_json::Value, String> {
    let mut row = serde_json::to_value(run).map_err(|e| e.to_string())?;
    row["study"] = serde_json::json!(study);
    row["kind"] = serde_json::json!(kind);
    Ok(row)
}
