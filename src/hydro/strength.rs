//! Deviatoric strength in the Lagrangian step.
//!
//! The Cauchy stress of a cell is $\sigma = -(p + q)\,I + s$, with $s$ the
//! cell deviator of [`super::MixedCellStrength`]. The pressure acts through
//! the corner vectors $S_{zp} = \partial V_z/\partial x_p$ as without
//! strength. The deviator acts through the work rate of the cell,
//! $\dot W_z = V_z\,s_z : L_z$, with the cell's velocity gradient
//! $$L_{z,ij} = \frac{1}{A_z}\sum_p u_{p,i}\,A_{zp,j},\qquad
//!   L_{z,\theta\theta} = \frac{\bar u_{r}}{r_z}\ \text{(r–z only)},$$
//! $A_{zp}$ the in-plane corner vectors of the cell's cross-section
//! (area $A_z$; $V_z = r_z A_z$ per radian in r–z, $V_z = A_z$ in planar
//! geometry), $\bar u_r$ the mean radial corner velocity. The node force
//! is $-\partial\dot W/\partial u_p$:
//! $$F^{\rm dev}_{p,i} = -\sum_z\Big(r_z\sum_j s_{z,ij}A_{zp,j} +
//!   \delta_{ir}\,\frac{A_z\,s_{z,\theta\theta}}{2^D}\Big)$$
//! ($r_z = 1$ and no hoop term in planar geometry), which sums over a node's
//! cells to $\int \nabla\cdot s\,dV$ including the axisymmetric
//! $(s_{rr} - s_{\theta\theta})/r$. The work it does on the nodes,
//! $\Delta t\sum_z V_z s_z : L_z$ at the half-step velocities, is what the
//! cells' internal energy gains: material $k$ gains
//! $\Delta t\,V_z f_k\, s_k : L_z / N$, so total energy stays conserved to
//! round-off with strength as without.
//!
//! The deviator that enters the forces is each material's advanced half a
//! step under the start-of-step gradient (a predictor, as for the pressure);
//! each material's deviator, plastic strain and damage are then advanced
//! over the step by [`crate::materials::update_material_point`] under the
//! half-step gradient (objective Jaumann rate, radial return, damage): no
//! constitutive law is written here. In r–z the components are ordered
//! (r, z, θ) in place of (x, y, z). The point update's density and energy
//! are not used (the hydrocode's own compatible update is); the temperature
//! it sees comes from the equation of state.

use super::closure::PASSIVE;
use super::{Geometry, Hydro, HydroError, MixedCellStrength, Phase};
use crate::materials::{
    AnyStrength, EquationOfState, MAX_STRAIN_INCREMENT, MaterialError, MaterialPoint, update_material_point,
};

/// Temperature (K) passed to a strength model when the material's equation
/// of state defines none (the JH-2 polynomial). Only temperature-independent
/// models (JH-2, elastic–perfectly plastic) are accepted on such an EOS
/// ([`check_phases`]), so the value never enters a flow stress; it is the
/// usual laboratory reference temperature (20 °C).
const NO_EOS_TEMPERATURE: f64 = 293.15;

/// Voigt index of the component $(i, j)$, order (xx, yy, zz, yz, xz, xy).
pub(super) const fn voigt(i: usize, j: usize) -> usize {
    if i == j { i } else { 6 - i - j }
}

/// Refuses what strength does not support: a material with strength but no
/// thermal properties, a temperature-dependent model on an EOS without
/// temperature.
pub(super) fn check_phases(phases: &[Phase]) -> Result<(), HydroError> {
    for (k, ph) in phases.iter().enumerate() {
        let Phase::Material(m) = ph else { continue };
        if !ph.has_strength() {
            continue;
        }
        let name = ph.name();
        if m.thermal.is_none() {
            return Err(HydroError::Unsupported {
                what: format!(
                    "material {k} ({name}) has strength but no thermal properties (c_p, Taylor–Quinney factor), which the material-point update needs"
                ),
            });
        }
        let eos_has_temperature = !matches!(m.eos.temperature(m.eos.reference_density(), 0.0), Ok(None));
        if matches!(m.strength, AnyStrength::JohnsonCook(_)) && !eos_has_temperature {
            return Err(HydroError::Unsupported {
                what: format!(
                    "material {k} ({name}): Johnson–Cook depends on temperature, and its equation of state ({}) defines none",
                    m.eos.name()
                ),
            });
        }
    }
    Ok(())
}

impl<const D: usize> Hydro<D> {
    /// Whether any material has strength (the deviator arrays exist).
    pub(super) fn has_strength(&self) -> bool {
        !self.work.deviator.is_empty()
    }

    /// The corner vector $S_{zp}$ of cell `i` at its corner `bits` (bit $e$:
    /// the node on the high side in direction $e$).
    #[inline]
    pub(super) fn corner_vector(&self, i: [isize; D], bits: usize) -> [f64; D] {
        std::array::from_fn(|d| {
            let w = self.grid.face_node_weight(i, d, bits);
            if (bits >> d) & 1 == 1 { w } else { -w }
        })
    }

    /// The mixed-cell strength normalisers $N$ of [`MixedCellStrength`]
    /// (zero in cells without a material with strength).
    pub(super) fn strength_normalisers(&mut self) {
        if !self.has_strength() {
            return;
        }
        for c in 0..self.grid.num_cells() {
            let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
            let fraction = |keep: &dyn Fn(usize) -> bool| -> f64 {
                (0..self.phases.len()).filter(|&k| keep(k)).map(|k| self.materials[k].volume[c]).sum::<f64>() / total
            };
            let with_strength = fraction(&|k| self.strong_in(k, c));
            let void = fraction(&|k| self.phases[k].is_void());
            // Void counts in neither normaliser: where void is present the
            // void-first share of the Lagrangian step scales the whole load.
            self.work.strength_norm[c] = match self.params.strength {
                _ if with_strength < PASSIVE => 0.0,
                MixedCellStrength::VolumeWeighted => 1.0,
                MixedCellStrength::StrengthNormalised => with_strength / (1.0 - void),
            };
        }
    }

    /// The in-plane corner vector $A_{zp}$ of corner `bits` ($\partial A_z/\partial x_p$
    /// of the cell's cross-section area; the planar corner vector).
    #[inline]
    fn planar_corner_vector(&self, bits: usize) -> [f64; D] {
        let h = self.grid.spacing();
        std::array::from_fn(|d| {
            let w = (0..D).filter(|&e| e != d).map(|e| h[e]).product::<f64>() / (1usize << (D - 1)) as f64;
            if (bits >> d) & 1 == 1 { w } else { -w }
        })
    }

    /// The radius $r_z$ of cell `i`'s centre in r–z (1 in planar geometry):
    /// the cell volume per radian is $r_z A_z$.
    #[inline]
    fn radius_factor(&self, i: [isize; D]) -> f64 {
        match self.grid.geometry() {
            Geometry::Planar => 1.0,
            Geometry::Axisymmetric => self.grid.cell_centre(i)[0].abs(),
        }
    }

    /// The deviatoric force on the node at corner `bits` of cell `i` with
    /// deviator `s`: $-\partial\dot W/\partial u_p$ of the work rate
    /// $\dot W = V\,s : L$ with [`Self::velocity_gradient`]'s $L$, i.e.
    /// $-r_z\sum_j s_{ij} A_{zp,j}$ plus, in r–z, $-s_{\theta\theta}A_z/2^D$ on
    /// the radial component.
    #[inline]
    pub(super) fn deviatoric_corner_force(&self, i: [isize; D], bits: usize, s: &[f64; 6]) -> [f64; D] {
        let a = self.planar_corner_vector(bits);
        let r = self.radius_factor(i);
        let mut f: [f64; D] = std::array::from_fn(|d| -r * (0..D).map(|j| s[voigt(d, j)] * a[j]).sum::<f64>());
        if self.grid.geometry() == Geometry::Axisymmetric {
            let area: f64 = self.grid.spacing().iter().product();
            f[0] -= s[2] * area / (1usize << D) as f64;
        }
        f
    }

    /// The velocity gradient $L_{ij} = \partial_j u_i$ of cell `c` from the
    /// start-of-step (`half` false) or half-step node velocities: the
    /// in-plane part $A_z^{-1}\sum_p u_{p,i} A_{zp,j}$ and, in r–z (index 0
    /// the radius, 1 the axis, 2 the azimuth), the hoop rate
    /// $L_{\theta\theta} = \bar u_r / r_z$ with $\bar u_r$ the mean of the
    /// corner velocities.
    fn velocity_gradient(&self, c: usize, half: bool) -> [[f64; 3]; 3] {
        let u = if half { &self.work.half_velocity } else { &self.velocity };
        let i = self.grid.cell_multi(c);
        let corners = 1usize << D;
        let area: f64 = self.grid.spacing().iter().product();
        let mut l = [[0.0; 3]; 3];
        let mut radial = 0.0;
        for b in 0..corners {
            let p = self.grid.node_index(std::array::from_fn(|e| i[e] + ((b >> e) & 1)));
            let a = self.planar_corner_vector(b);
            for x in 0..D {
                for j in 0..D {
                    l[x][j] += u[p][x] * a[j] / area;
                }
            }
            radial += u[p][0] / corners as f64;
        }
        if self.grid.geometry() == Geometry::Axisymmetric {
            l[2][2] = radial / self.radius_factor(i.map(|x| x as isize));
        }
        l
    }

    /// Material `k` of cell `c` (with strength, present) advanced by `dt`
    /// under the velocity gradient `l` from the deviator `stress`, by the
    /// material-point update; its deviator, plastic strain and damage.
    fn point_update(
        &self,
        c: usize,
        k: usize,
        l: &[[f64; 3]; 3],
        dt: f64,
        stress: [f64; 6],
    ) -> Result<MaterialPoint<f64>, HydroError> {
        let Phase::Material(model) = &self.phases[k] else { unreachable!("void has no strength") };
        let m = &self.materials[k];
        let (rho, e) = (m.mass[c] / m.volume[c], m.energy[c]);
        let material_error = |source| self.material_error(c, k, source);
        let temperature = model.eos.temperature(rho, e).map_err(material_error)?.unwrap_or(NO_EOS_TEMPERATURE);
        let mut point = MaterialPoint {
            density: rho,
            energy: e,
            temperature,
            stress_dev: stress,
            plastic_strain: m.plastic_strain[c],
            damage: m.damage[c],
            pressure: self.work.material_pressure[k][c],
            bulking: m.bulking[c],
        };
        let thermal = model.thermal.as_ref().expect("checked in Hydro::new");
        // The point update is a small-increment scheme (at most
        // MAX_STRAIN_INCREMENT per call): a steep gradient (a sliver of metal
        // in a cell with gas) is integrated in equal sub-steps of at most
        // half that.
        let l_max = l.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
        let substeps = ((l_max * dt) / (0.5 * MAX_STRAIN_INCREMENT)).ceil().max(1.0);
        if !(substeps <= 1e4) {
            return Err(material_error(MaterialError::InvalidInput {
                material: self.phases[k].name().into(),
                quantity: "strain increment max|L| dt",
                value: l_max * dt,
                range: "at most 500 (1e4 sub-steps of the point update)",
            }));
        }
        for _ in 0..substeps as usize {
            update_material_point(&model.eos, &model.strength, thermal, l, dt / substeps, &mut point)
                .map_err(material_error)?;
        }
        Ok(point)
    }

    /// For a cell with strength: its velocity gradient (start-of-step or
    /// half-step velocities) and the weight $1/(V N)$ that turns a
    /// material's volume into its share $f_k/N$ of the cell deviator.
    fn strong_cell(&self, c: usize, half: bool) -> Option<([[f64; 3]; 3], f64)> {
        let norm = self.work.strength_norm[c];
        if norm <= 0.0 {
            return None;
        }
        let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
        // The materials deform by their share of the cell's motion (void first).
        let share = self.work.material_share[c];
        Some((self.velocity_gradient(c, half).map(|row| row.map(|x| share * x)), 1.0 / (total * norm)))
    }

    /// Whether material `k` takes part in the strength update of cell `c`.
    fn strong_in(&self, k: usize, c: usize) -> bool {
        let m = &self.materials[k];
        self.phases[k].has_strength() && m.volume[c] > 0.0 && m.mass[c] > 0.0 && !self.is_trace(k, c)
    }

    /// Predictor: each material's deviator half a step ahead under the
    /// start-of-step velocity gradient, and the cell deviator of the forces
    /// from them. (With the stress of the step's start instead, the
    /// explicit stress–velocity coupling amplifies: for $\dot u = a s$,
    /// $\dot s = b u$ the step matrix has determinant $1 - ab\Delta t^2/2 > 1$;
    /// with the predicted stress it is 1, as for the pressure.)
    pub(super) fn predict_strength(&mut self, dt: f64) -> Result<(), HydroError> {
        if !self.has_strength() {
            return Ok(());
        }
        for c in 0..self.grid.num_cells() {
            let Some((g, weight)) = self.strong_cell(c, false) else {
                // No material with strength (left by the remap): no deviator.
                self.work.deviator[c] = [0.0; 6];
                continue;
            };
            let mut s = [0.0; 6];
            for k in 0..self.phases.len() {
                if !self.strong_in(k, c) {
                    continue;
                }
                let half = self.point_update(c, k, &g, 0.5 * dt, self.materials[k].stress[c])?.stress_dev;
                self.work.half_stress[k][c] = half;
                let f = self.materials[k].volume[c] * weight;
                for (a, b) in s.iter_mut().zip(&half) {
                    *a += f * b;
                }
            }
            let share = self.work.material_share[c];
            self.work.deviator[c] = s.map(|x| share * x);
        }
        Ok(())
    }

    /// The deviatoric work of the step (the predicted deviators against the
    /// half-step gradient) into each material's energy, then each
    /// material's deviator, plastic strain and damage advanced over the step
    /// under the half-step gradient. Before the Lagrangian volume update, so
    /// the fractions are those of the forces.
    pub(super) fn advance_strength(&mut self, dt: f64) -> Result<(), HydroError> {
        if !self.has_strength() {
            return Ok(());
        }
        for c in 0..self.grid.num_cells() {
            let Some((g, weight)) = self.strong_cell(c, true) else { continue };
            for k in 0..self.phases.len() {
                if !self.strong_in(k, c) {
                    continue;
                }
                let half = self.work.half_stress[k][c];
                // The work rate V s:L (all of L: the hoop rate too in r-z).
                let mut power = 0.0;
                for a in 0..3 {
                    for j in 0..3 {
                        power += half[voigt(a, j)] * g[a][j];
                    }
                }
                power *= self.work.eulerian_volume[c];
                let point = self.point_update(c, k, &g, dt, self.materials[k].stress[c])?;
                let m = &mut self.materials[k];
                m.energy[c] += dt * m.volume[c] * weight * power / m.mass[c];
                m.stress[c] = point.stress_dev;
                m.plastic_strain[c] = point.plastic_strain;
                m.damage[c] = point.damage;
                m.bulking[c] = point.bulking;
            }
        }
        Ok(())
    }
}
