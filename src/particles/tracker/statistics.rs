//! Impact statistics: histograms along each surface and outcome fractions.

use super::surfaces::Surface;
use super::{ImpactRecord, Outcome, TrackerError};
use serde::{Deserialize, Serialize};

/// Impacts along one surface, binned along its first axis $\mathbf e_1$.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallHistogram {
    /// Surface index.
    pub wall: usize,
    /// Surface tag.
    pub tag: String,
    /// Bin width (m).
    pub bin_width: f64,
    /// Hits per bin.
    pub counts: Vec<u64>,
    /// Mean normal impact velocity per bin (m/s; 0 in empty bins).
    pub mean_normal_velocity: Vec<f64>,
    /// Mean tangential impact velocity along $\mathbf e_1$ per bin (m/s; 0 in empty bins).
    pub mean_tangential_velocity: Vec<f64>,
}

impl WallHistogram {
    /// CSV with columns `bin_start_m,bin_end_m,count,mean_normal_velocity,mean_tangential_velocity`.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("bin_start_m,bin_end_m,count,mean_normal_velocity,mean_tangential_velocity\n");
        for (k, c) in self.counts.iter().enumerate() {
            s.push_str(&format!(
                "{},{},{c},{},{}\n",
                k as f64 * self.bin_width,
                (k + 1) as f64 * self.bin_width,
                self.mean_normal_velocity[k],
                self.mean_tangential_velocity[k]
            ));
        }
        s
    }
}

/// Histograms of impacts along every surface, `bin_width` (m) wide, over
/// `[0, extent]` of the first surface axis (the study uses 75 bins of 0.1 mm
/// on the substrate face). Impacts outside the range land in the end bins.
/// An error for a bin width that is not positive and finite, or more than
/// 10^7 bins on a surface.
pub fn histograms<const D: usize, S: Surface<D>>(
    surfaces: &[S],
    impacts: &[ImpactRecord],
    bin_width: f64,
) -> Result<Vec<WallHistogram>, TrackerError> {
    let bad = |reason: String| TrackerError::InvalidParameter { field: "bin_width", reason };
    if !(bin_width > 0.0 && bin_width.is_finite()) {
        return Err(bad(format!("{bin_width} m must be positive and finite")));
    }
    if let Some(s) = surfaces.iter().find(|s| !(s.extent() / bin_width <= 1e7)) {
        return Err(bad(format!("{bin_width} m gives more than 1e7 bins on `{}` ({} m)", s.tag(), s.extent())));
    }
    Ok(surfaces
        .iter()
        .enumerate()
        .map(|(w, surface)| {
            let nb = (surface.extent() / bin_width).ceil().max(1.0) as usize;
            let mut counts = vec![0u64; nb];
            let mut vn = vec![0.0; nb];
            let mut vt = vec![0.0; nb];
            for r in impacts.iter().filter(|r| r.wall == w) {
                let k = ((r.position / bin_width).floor().max(0.0) as usize).min(nb - 1);
                counts[k] += 1;
                vn[k] += r.normal_velocity;
                vt[k] += r.tangential_velocity;
            }
            for k in 0..nb {
                if counts[k] > 0 {
                    vn[k] /= counts[k] as f64;
                    vt[k] /= counts[k] as f64;
                }
            }
            WallHistogram {
                wall: w,
                tag: surface.tag().into(),
                bin_width,
                counts,
                mean_normal_velocity: vn,
                mean_tangential_velocity: vt,
            }
        })
        .collect())
}

/// Fractions of outcomes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutcomeFractions {
    /// Fraction hitting each surface.
    pub hit: Vec<f64>,
    /// Fraction leaving the domain box.
    pub left_domain: f64,
    /// Fraction leaving the flow field.
    pub left_field: f64,
    /// Fraction still flying at the time limit.
    pub trapped: f64,
    /// Fraction whose integration failed.
    pub failed: f64,
}

/// Fractions of outcomes over `n_surfaces` surfaces (the `hit` list grows if
/// an outcome names a surface beyond `n_surfaces`). The fractions sum to 1
/// (all are 0 for an empty list).
pub fn outcome_fractions(outcomes: &[Outcome], n_surfaces: usize) -> OutcomeFractions {
    let n = outcomes.len().max(1) as f64;
    let mut f =
        OutcomeFractions { hit: vec![0.0; n_surfaces], left_domain: 0.0, left_field: 0.0, trapped: 0.0, failed: 0.0 };
    for o in outcomes {
        match o {
            Outcome::Hit { wall } => {
                if *wall >= f.hit.len() {
                    f.hit.resize(wall + 1, 0.0);
                }
                f.hit[*wall] += 1.0 / n
            }
            Outcome::LeftDomain => f.left_domain += 1.0 / n,
            Outcome::LeftField { .. } => f.left_field += 1.0 / n,
            Outcome::Trapped => f.trapped += 1.0 / n,
            Outcome::Failed(_) => f.failed += 1.0 / n,
        }
    }
    f
}
