//! The measures of an impact at one instant (definitions in the module docs of
//! [`super`]).

use super::{PARTICLE, SUBSTRATE};
use crate::hydro::{Geometry, Hydro, HydroError, Phase};

/// Fraction at which a material counts as present for the contact.
const CONTACT_FRACTION: f64 = 0.05;
/// Damage below which particle material counts as intact.
const INTACT_DAMAGE: f64 = 1.0 - 1e-9;

/// The measures of an impact at one time.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ImpactSample {
    /// Time (s).
    pub time: f64,
    /// Particle mean velocity towards the substrate (m/s).
    pub normal_velocity: f64,
    /// Particle mean velocity along the surface (m/s; 0 in r–z).
    pub tangential_velocity: f64,
    /// Contact area (m²).
    pub contact_area: f64,
    /// Contact radius $\sqrt{A/\pi}$ (m).
    pub contact_radius: f64,
    /// Depth of the substrate's top below the original surface (m).
    pub crater_depth: f64,
    /// Largest interface temperature rise now (K).
    pub interface_temperature_rise: f64,
    /// Particle mass with damage below 1 over the particle mass.
    pub intact_fraction: f64,
    /// Splat diameter (m).
    pub splat_diameter: f64,
    /// Splat height (m).
    pub splat_height: f64,
    /// Particle mass in the grid over the initial particle mass.
    pub particle_mass_left: f64,
}

/// Precomputed columns and layers of the grid, reused at every sample.
pub(super) struct Measurer {
    /// Cells per layer (the stride of z).
    columns: usize,
    layers: usize,
    /// Cross-section of each column over the whole plane (m²).
    column_area: Vec<f64>,
    hz: f64,
    z_lo: f64,
    contact: Vec<bool>,
    /// $T_k(\rho_{0k}, 0)$ of particle and substrate, where the EOS has a temperature.
    reference_temperature: [Option<f64>; 2],
    initial_mass: f64,
}

impl Measurer {
    pub(super) fn new<const D: usize>(h: &Hydro<D>) -> Result<Self, HydroError> {
        let grid = h.grid();
        let cells = grid.cells();
        let columns: usize = cells[..D - 1].iter().product();
        let layers = cells[D - 1];
        let sp = grid.spacing();
        let lo = grid.lower();
        let column_area = (0..columns)
            .map(|c| match grid.geometry() {
                Geometry::Axisymmetric => {
                    let r0 = lo[0] + c as f64 * sp[0];
                    std::f64::consts::PI * ((r0 + sp[0]).powi(2) - r0 * r0)
                }
                // The half space: twice its cross-section.
                Geometry::Planar => 2.0 * sp[..D - 1].iter().product::<f64>(),
            })
            .collect();
        let mut reference_temperature = [None; 2];
        for (slot, k) in [PARTICLE, SUBSTRATE].into_iter().enumerate() {
            if let Phase::Material(m) = &h.phases()[k] {
                use crate::materials::EquationOfState;
                reference_temperature[slot] = m
                    .eos
                    .temperature(m.eos.reference_density(), 0.0)
                    .map_err(|e| HydroError::Unsupported { what: format!("impact reference temperature: {e}") })?;
            }
        }
        let initial_mass = h.material(PARTICLE).mass.iter().sum();
        Ok(Self {
            columns,
            layers,
            column_area,
            hz: sp[D - 1],
            z_lo: lo[D - 1],
            contact: vec![false; columns],
            reference_temperature,
            initial_mass,
        })
    }

    /// The measures of `h` now.
    pub(super) fn sample<const D: usize>(&mut self, h: &Hydro<D>) -> Result<ImpactSample, HydroError> {
        let f = |k: usize, c: usize| h.volume_fraction(k, c);
        let particle = h.material(PARTICLE);
        // Mean velocity and intact mass.
        let (mut mass, mut intact, mut mu) = (0.0, 0.0, [0.0; D]);
        for c in 0..h.grid().num_cells() {
            let m = particle.mass[c];
            if m <= 0.0 {
                continue;
            }
            mass += m;
            if particle.damage[c] < INTACT_DAMAGE {
                intact += m;
            }
            let u = h.cell_velocity(c);
            for d in 0..D {
                mu[d] += m * u[d];
            }
        }
        let mean = mu.map(|x| if mass > 0.0 { x / mass } else { 0.0 });
        // Contact columns and the interface temperature.
        self.contact.iter_mut().for_each(|x| *x = false);
        let mut rise: f64 = 0.0;
        for j in 0..self.layers {
            for col in 0..self.columns {
                let c = j * self.columns + col;
                if f(PARTICLE, c) < CONTACT_FRACTION {
                    continue;
                }
                let here = f(SUBSTRATE, c) >= CONTACT_FRACTION;
                let below = j > 0 && f(SUBSTRATE, c - self.columns) >= CONTACT_FRACTION;
                if !(here || below) {
                    continue;
                }
                self.contact[col] = true;
                rise = rise.max(self.temperature_rise(h, c)?);
                if j > 0 {
                    rise = rise.max(self.temperature_rise(h, c - self.columns)?);
                }
            }
        }
        let contact_area: f64 = (0..self.columns).filter(|&i| self.contact[i]).map(|i| self.column_area[i]).sum();
        // Crater depth: the substrate's top per column.
        let mut crater: f64 = 0.0;
        for col in 0..self.columns {
            let top = (0..self.layers).rev().find(|&j| f(SUBSTRATE, j * self.columns + col) >= 0.5);
            if let Some(j) = top {
                let above = if j + 1 < self.layers { f(SUBSTRATE, (j + 1) * self.columns + col) } else { 0.0 };
                let z = self.z_lo + (j as f64 + f(SUBSTRATE, j * self.columns + col) + above) * self.hz;
                crater = crater.max(-z);
            }
        }
        // Splat: the widest layer and the thickest column.
        let mut widest: f64 = 0.0;
        for j in 0..self.layers {
            let a: f64 = (0..self.columns).map(|col| f(PARTICLE, j * self.columns + col) * self.column_area[col]).sum();
            widest = widest.max(a);
        }
        let mut thickest: f64 = 0.0;
        for col in 0..self.columns {
            let t: f64 = (0..self.layers).map(|j| f(PARTICLE, j * self.columns + col)).sum();
            thickest = thickest.max(t * self.hz);
        }
        let pi = std::f64::consts::PI;
        Ok(ImpactSample {
            time: h.time(),
            normal_velocity: -mean[D - 1],
            tangential_velocity: if D == 3 { mean[0] } else { 0.0 },
            contact_area,
            contact_radius: (contact_area / pi).sqrt(),
            crater_depth: crater,
            interface_temperature_rise: rise,
            intact_fraction: if mass > 0.0 { intact / mass } else { 0.0 },
            splat_diameter: 2.0 * (widest / pi).sqrt(),
            splat_height: thickest,
            particle_mass_left: if self.initial_mass > 0.0 { mass / self.initial_mass } else { 0.0 },
        })
    }

    /// The largest temperature rise of particle and substrate in cell `c`.
    fn temperature_rise<const D: usize>(&self, h: &Hydro<D>, c: usize) -> Result<f64, HydroError> {
        let mut rise: f64 = 0.0;
        for (slot, k) in [PARTICLE, SUBSTRATE].into_iter().enumerate() {
            let m = h.material(k);
            if h.volume_fraction(k, c) < CONTACT_FRACTION || m.mass[c] <= 0.0 {
                continue;
            }
            let Phase::Material(model) = &h.phases()[k] else { continue };
            let t = h.phases()[k].temperature(m.density(c), m.energy[c]).map_err(|e| h.material_error(c, k, e))?;
            let dt = match (t, self.reference_temperature[slot]) {
                (Some(t), Some(t0)) => t - t0,
                _ => model.thermal.map_or(0.0, |th| m.energy[c] / th.cp),
            };
            rise = rise.max(dt);
        }
        Ok(rise)
    }
}
