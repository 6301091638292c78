//! The `euler-mms` study: manufactured solutions of the Euler equations in 1-D, 2-D and 3-D and a supersonic SI case.

use super::{bounded, doubling, euler_job, perturbed};
use crate::drivers::{EulerCase, EulerForm, MeshSpec};
use crate::study::{Job, Study, Tier};

/// The `euler-mms` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct EulerMms;

impl Study for EulerMms {
    fn name(&self) -> &'static str {
        "euler-mms"
    }
    fn description(&self) -> &'static str {
        "Euler DGSEM, manufactured solutions in 1-D/2-D/3-D (weak and split form) and a supersonic SI case"
    }
    fn intro(&self) -> &'static str {
        MMS_INTRO
    }
    fn jobs(&self, tier: Tier) -> Vec<(String, Job)> {
        mms_jobs(tier.is_quick())
    }
}

fn mms_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    let degrees = |full: usize, q: &[usize]| -> Vec<usize> { if quick { q.to_vec() } else { (1..=full).collect() } };
    for p in degrees(5, &[2]) {
        // N = 5 reaches round-off (3e-14) at 128 cells: stop at 64.
        let c = match p {
            1 | 2 => 32,
            5 => 8,
            _ => 16,
        };
        let m = MeshSpec::Cartesian(doubling(c, 4));
        jobs.push((format!("1-D p={p}"), euler_job::<1, 3>(EulerCase::PeriodicMms, EulerForm::Weak, p, m)));
    }
    for p in degrees(4, &[1, 2]) {
        let c = if p == 2 { 4 } else { 8 };
        for form in [EulerForm::Weak, EulerForm::SplitRanocha] {
            let m = MeshSpec::Cartesian(doubling(c, 4));
            jobs.push((format!("2-D p={p} {form:?}"), euler_job::<2, 4>(EulerCase::PeriodicMms, form, p, m)));
        }
    }
    // 3-D at N = 2, 3. N = 1 is not asymptotic below 64^3 elements (pairwise
    // orders 1.53, 1.84 on 8, 16, 32), which this machine cannot afford in the report.
    for p in if quick { 2..=2 } else { 2..=3 } {
        let m = if p == 2 { MeshSpec::Cartesian(doubling(4, 3)) } else { MeshSpec::Cartesian(doubling(2, 4)) };
        jobs.push((format!("3-D p={p}"), euler_job::<3, 5>(EulerCase::PeriodicMms, EulerForm::SplitRanocha, p, m)));
    }
    for p in degrees(5, &[3]) {
        // N = 1 on perturbed hierarchies needs four refinements of the perturbed mesh
        // before the element distortion stops dominating (pairwise 1.04, 1.30, 1.76 on 8..64).
        let (c, n) = match p {
            1 => (8, 5),
            2..=4 => (4, 4),
            _ => (2, 4),
        };
        jobs.push((
            format!("supersonic p={p} cartesian"),
            euler_job::<2, 4>(EulerCase::SupersonicMms, EulerForm::Weak, p, bounded(c, n)),
        ));
        if !quick {
            jobs.push((
                format!("supersonic p={p} perturbed"),
                euler_job::<2, 4>(EulerCase::SupersonicMms, EulerForm::Weak, p, perturbed(c, n)),
            ));
        }
    }
    jobs
}

const MMS_INTRO: &str = "Manufactured solutions of the Euler equations with sources by forward-mode AD through \
the Euler flux: the periodic solution ρ = ρv_d = 2 + 0.1 sin(π(Σx − t)), ρE = ρ² (Trixi.jl's, in 1-D, 2-D and 3-D; \
weak form and Ranocha's entropy-conservative split form, HLLC surface flux; 3-D at N = 2, 3, since N = 1 is not \
asymptotic below 64^3 elements), and a dimensional supersonic (Mach ≈ 3) \
solution in the form of Roy et al. 2004 with their supersonic magnitudes (ρ = 1 kg/m³, v = 800 m/s, p = 1e5 Pa) on \
[-1, 1]^2 m with Dirichlet data, on Cartesian and perturbed meshes. Finest three levels fitted; required L2 ≥ N + 1 − \
0.2; L∞(ρ) ≥ N + 1 − 0.5 on Cartesian meshes, ≥ N − 0.2 on perturbed ones.";
