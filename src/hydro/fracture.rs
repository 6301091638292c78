//! Fracture: void inserted where a material is pulled beyond its tensile
//! limit (the PFRAC idea of CTH; `../shared/reference/hydro-methods.md` §3,
//! `../shared/reference/physics-models.md` §5.4).
//!
//! A material $k$ with strength in a run that lists a [`super::Phase::Void`]
//! has the threshold
//! $p_{\min,k} = \max(-\sigma_{\mathrm{frac},k},\ p_{\min}(D_k))$: the tensile
//! limit set with [`Hydro::set_tensile_limit`] (a card value with its source,
//! e.g. pyKO's `pfrac` 1.9 GPa for copper) and the strength model's own limit
//! ([`crate::materials::StrengthModel::min_pressure`]: JH-2's $-T(1 - D)$,
//! Johnson–Cook's 0 once fully damaged). Where $p_k < p_{\min,k}$ after a
//! step, the material is moved to its relief density $\rho_k^*$,
//! $p(\rho_k^*, e_k) = 0$, at its specific energy (so mass and energy are
//! unchanged), and the volume $V_k - m_k/\rho_k^*$ it gives up becomes void;
//! a fully damaged material also loses its deviator. The void closes again
//! under compression by the void-first rule of the Lagrangian step
//! (recompaction).

use super::{Hydro, HydroError, Phase};
use crate::materials::{EquationOfState, StrengthModel};

impl<const D: usize> Hydro<D> {
    /// Sets the tensile (spall) limit $\sigma_{\mathrm{frac}} \ge 0$ (Pa) of
    /// material `k`, which must have strength, in a run that lists a void
    /// (where the inserted void goes); anything else is an error naming it.
    pub fn set_tensile_limit(&mut self, k: usize, limit: f64) -> Result<(), HydroError> {
        if k >= self.phases.len() {
            return Err(HydroError::SizeMismatch { what: "material index", expected: self.phases.len(), got: k });
        }
        if !(limit >= 0.0 && limit.is_finite()) {
            return Err(HydroError::invalid("tensile limit (Pa)", limit, ">= 0 and finite"));
        }
        if !self.phases[k].has_strength() {
            return Err(HydroError::Unsupported {
                what: format!(
                    "material {k} ({}): a tensile limit needs a material with strength (the void-first closure recompacts its void)",
                    self.phases[k].name()
                ),
            });
        }
        if self.void_index().is_none() {
            return Err(HydroError::Unsupported {
                what: "a tensile limit needs a Phase::Void in the material list (where the inserted void goes)".into(),
            });
        }
        self.tensile_limits[k] = Some(limit);
        Ok(())
    }

    /// The tensile limits set per material (Pa).
    pub fn tensile_limits(&self) -> &[Option<f64>] {
        &self.tensile_limits
    }

    /// The first void of the material list.
    fn void_index(&self) -> Option<usize> {
        self.phases.iter().position(Phase::is_void)
    }

    /// Inserts void where a material is beyond its tensile threshold (see the module docs).
    pub(super) fn insert_void(&mut self) -> Result<(), HydroError> {
        let Some(void) = self.void_index() else { return Ok(()) };
        for k in 0..self.phases.len() {
            let Phase::Material(model) = &self.phases[k] else { continue };
            if !self.phases[k].has_strength() {
                continue;
            }
            let set = self.tensile_limits[k].map_or(f64::NEG_INFINITY, |l| -l);
            for c in 0..self.grid.num_cells() {
                let m = &self.materials[k];
                let (v, mass) = (m.volume[c], m.mass[c]);
                let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
                // Slivers below the passive fraction do not fracture.
                if v <= 0.0 || mass <= 0.0 || v < super::closure::PASSIVE * total {
                    continue;
                }
                let threshold = set.max(model.strength.min_pressure(m.damage[c]));
                if threshold == f64::NEG_INFINITY {
                    continue;
                }
                let (rho, e) = (mass / v, m.energy[c]);
                let error = |source| self.material_error(c, k, source);
                let bulking = m.bulking[c];
                if model.eos.pressure(rho, e).map_err(error)? + bulking >= threshold {
                    continue;
                }
                // Relief density: p(rho*, e) + bulking = 0 above rho (the pressure rises with density).
                let p = |r: f64| model.eos.pressure(r, e).map(|p| p + bulking).map_err(error);
                let (mut lo, mut hi) = (rho, rho * 1.01);
                while p(hi)? < 0.0 {
                    (lo, hi) = (hi, hi * 1.1);
                }
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if p(mid)? < 0.0 {
                        lo = mid
                    } else {
                        hi = mid
                    }
                    if hi - lo <= 1e-13 * hi {
                        break;
                    }
                }
                let opened = v - mass / hi;
                let m = &mut self.materials[k];
                m.volume[c] -= opened;
                if m.damage[c] >= 1.0 {
                    m.stress[c] = [0.0; 6];
                }
                self.materials[void].volume[c] += opened;
                self.stats.void_insertions += 1;
            }
        }
        Ok(())
    }
}
