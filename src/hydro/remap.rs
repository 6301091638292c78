//! The remap: directionally split sweeps of the cell quantities (with PLIC
//! material fluxes in mixed cells) and of the node momentum on the dual grid,
//! with the kinetic-energy fix (see the module docs of [`super`]).

use super::elvira::elvira_normal;
use super::lagrange::{apply_node_conditions, face_index};
use super::plic::{Plane, youngs_normal};
use super::solver::face_count;
use super::{Hydro, HydroError, InterfaceReconstruction, pad};

/// A material counts as present in a neighbour for the limited reconstruction above this fraction.
const PRESENT: f64 = 1e-3;

/// CloverLeaf's limited increment (`advec_cell`, `advec_mom`) for Courant
/// number `sigma`: zero at extrema, otherwise
/// $(1-\sigma)\,\mathrm{sgn}(\Delta_\mathrm{dn})\min(|\Delta_\mathrm{up}|, |\Delta_\mathrm{dn}|, [(1+\sigma)|\Delta_\mathrm{up}| + (2-\sigma)|\Delta_\mathrm{dn}|]/6)$.
pub(super) fn limited(sigma: f64, up: f64, donor: f64, down: f64) -> f64 {
    let du = donor - up;
    let dd = down - donor;
    if du * dd > 0.0 {
        let m = du.abs().min(dd.abs()).min(((1.0 + sigma) * du.abs() + (2.0 - sigma) * dd.abs()) / 6.0);
        (1.0 - sigma) * dd.signum() * m
    } else {
        0.0
    }
}

impl<const D: usize> Hydro<D> {
    /// Sweeps in every direction, the order alternating between steps.
    pub(super) fn remap(&mut self) -> Result<(), HydroError> {
        let forward = self.stats.steps.is_multiple_of(2);
        for s in 0..D {
            let d = if forward { s } else { D - 1 - s };
            self.sweep_cells(d)?;
            self.sweep_nodes(d);
        }
        // Back to the fixed grid's volumes: the sweeps leave round-off only.
        for c in 0..self.grid.num_cells() {
            let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
            let v = self.work.eulerian_volume[c];
            if !((total / v - 1.0).abs() < 1e-6) {
                return Err(HydroError::InvalidState {
                    time: self.time,
                    cell: pad(self.grid.cell_multi(c)),
                    material: 0,
                    what: format!("remapped volumes sum to {total:e}, the cell holds {v:e}"),
                    volume: total,
                    mass: self.materials.iter().map(|m| m.mass[c]).sum(),
                    energy: 0.0,
                });
            }
            let scale = v / total;
            for m in &mut self.materials {
                m.volume[c] *= scale;
            }
        }
        Ok(())
    }

    /// The volume fraction of the materials `0..=level` (cumulative) in cell `c`
    /// before the sweep, with the cell index clamped into the grid.
    fn cumulative_fraction(&self, c: usize, level: usize) -> f64 {
        let pre = &self.work.volume_pre;
        let total = self.work.volume_total[c];
        if total <= 0.0 {
            return 0.0;
        }
        pre[..=level].iter().map(|v| v[c]).sum::<f64>() / total
    }

    /// The neighbour of cell `i` at `offset`, clamped into the grid.
    fn clamped_cell(&self, i: [usize; D], offset: [isize; D]) -> usize {
        let cells = self.grid.cells();
        let mut c = 0;
        for d in 0..D {
            let j = (i[d] as isize + offset[d]).clamp(0, cells[d] as isize - 1) as usize;
            c += j * self.grid.cell_stride(d);
        }
        c
    }

    /// Material volume fluxes (magnitudes) out of `donor` through its face on
    /// side `high` of direction `d`, for total volume `flux`, into `out`.
    fn material_volume_fluxes(&self, donor: usize, d: usize, high: bool, flux: f64, ghost: bool, out: &mut [f64]) {
        let nm = self.phases.len();
        let pre = &self.work.volume_pre;
        let total = self.work.volume_total[donor];
        out.iter_mut().for_each(|x| *x = 0.0);
        if let Some(k) = self.work.only_material[donor] {
            out[k] = flux;
            return;
        }
        if ghost {
            for k in 0..nm {
                out[k] = flux * pre[k][donor] / total;
            }
            return;
        }
        let s = (flux / total).min(1.0);
        let mut lo = [0.0; D];
        let mut hi = [1.0; D];
        if high {
            lo[d] = 1.0 - s;
        } else {
            hi[d] = s;
        }
        let i = self.grid.cell_multi(donor);
        let mut below = 0.0;
        let mut last = None;
        for k in 0..nm {
            if pre[k][donor] <= 0.0 {
                continue;
            }
            last = Some(k);
            let cum = self.cumulative_fraction(donor, k);
            let cut = if cum >= 1.0 - 1e-12 {
                s
            } else {
                let f = |o| self.cumulative_fraction(self.clamped_cell(i, o), k);
                let normal = match self.params.interface {
                    InterfaceReconstruction::Youngs => youngs_normal::<D>(f),
                    InterfaceReconstruction::Elvira => elvira_normal::<D>(f),
                };
                match normal {
                    Some(n) => Plane::from_fraction(n, cum).volume_in(lo, hi),
                    None => s * cum,
                }
            };
            let cut = cut.clamp(below, s);
            out[k] = ((cut - below) * total).min(pre[k][donor]);
            below = cut;
        }
        // The last present material takes what is left, so the fluxes add up to `flux`.
        if let Some(l) = last {
            let others: f64 = (0..nm).filter(|&k| k != l).map(|k| out[k]).sum();
            out[l] = (flux - others).clamp(0.0, pre[l][donor]);
            let sum: f64 = out.iter().sum();
            if (sum - flux).abs() > 1e-12 * flux {
                // Clamping left a gap: fill it from the materials with room, in order.
                let mut gap = flux - sum;
                for k in 0..nm {
                    let room = if gap > 0.0 { pre[k][donor] - out[k] } else { out[k] };
                    let take = gap.abs().min(room.max(0.0));
                    out[k] += take * gap.signum();
                    gap -= take * gap.signum();
                }
            }
        }
    }

    /// One sweep of the cell quantities in direction `d`.
    fn sweep_cells(&mut self, d: usize) -> Result<(), HydroError> {
        let nm = self.phases.len();
        let nc = self.grid.num_cells();
        for k in 0..nm {
            let (pre, vol) = (&mut self.work.volume_pre[k], &self.materials[k].volume);
            pre.copy_from_slice(vol);
        }
        for c in 0..nc {
            let mut total = 0.0;
            let mut only = None;
            let mut count = 0;
            for k in 0..nm {
                let v = self.work.volume_pre[k][c];
                total += v;
                if v > 0.0 {
                    count += 1;
                    only = Some(k);
                }
            }
            self.work.volume_total[c] = total;
            self.work.only_material[c] = if count == 1 { only } else { None };
        }
        let cells = self.grid.cells();
        let stride = self.grid.cell_stride(d);
        let nf = face_count(&self.grid, d);
        let mut vol = std::mem::take(&mut self.work.scratch);
        for f in 0..nf {
            let flux = self.work.face_flux[d][f];
            let j = self.grid.face_multi(d, f);
            for k in 0..nm {
                for q in 0..3 {
                    self.work.material_flux[k][q][f] = 0.0;
                }
                if let Some(sf) = self.work.strength_flux[k].get_mut(f) {
                    *sf = [0.0; 9];
                }
            }
            self.work.mass_flux[f] = 0.0;
            if flux == 0.0 {
                continue;
            }
            let low = (j[d] > 0).then(|| self.grid.cell_index(j) - stride);
            let high = (j[d] < cells[d]).then(|| self.grid.cell_index(j));
            let (donor, acceptor, ghost) = match (flux > 0.0, low, high) {
                (true, Some(l), h) => (l, h, false),
                (true, None, Some(h)) => (h, Some(h), true),
                (false, l, Some(h)) => (h, l, false),
                (false, Some(l), None) => (l, Some(l), true),
                _ => unreachable!("a face has a cell on at least one side"),
            };
            self.material_volume_fluxes(donor, d, flux > 0.0, flux.abs(), ghost, &mut vol);
            // The cell upwind of the donor (clamped).
            let di = self.grid.cell_multi(donor);
            let up = {
                let step = if flux > 0.0 { -1 } else { 1 };
                let mut o = [0isize; D];
                o[d] = step;
                self.clamped_cell(di, o)
            };
            let sign = flux.signum();
            let mut total_mass = 0.0;
            for k in 0..nm {
                let vk = vol[k];
                if vk <= 0.0 || self.phases[k].is_void() {
                    self.work.material_flux[k][0][f] = sign * vk;
                    continue;
                }
                let m = &self.materials[k];
                let pre = &self.work.volume_pre[k];
                let (vd, md) = (pre[donor], m.mass[donor]);
                let rho_d = md / vd;
                let e_d = m.energy[donor];
                let mut rho_face = rho_d;
                let mut e_face = e_d;
                let totals = &self.work.volume_total;
                let neighbours_hold = |c: usize| totals[c] > 0.0 && pre[c] >= PRESENT * totals[c];
                let second = self.params.second_order
                    && !ghost
                    && acceptor.is_some_and(|a| a != donor && neighbours_hold(a))
                    && neighbours_hold(donor)
                    && up != donor
                    && neighbours_hold(up);
                if second {
                    let a = acceptor.unwrap_or(donor);
                    let rho = |c: usize| m.mass[c] / pre[c];
                    rho_face += limited((vk / vd).min(1.0), rho(up), rho_d, rho(a));
                    let fm = vk * rho_face;
                    e_face += limited((fm / md).min(1.0), m.energy[up], e_d, m.energy[a]);
                }
                let fm = (vk * rho_face).min(md);
                self.work.material_flux[k][0][f] = sign * vk;
                self.work.material_flux[k][1][f] = sign * fm;
                self.work.material_flux[k][2][f] = sign * fm * e_face;
                if !self.work.strength_flux[k].is_empty() {
                    let mut s9 = [0.0; 9];
                    s9[..6].copy_from_slice(&m.stress[donor]);
                    s9[6] = m.plastic_strain[donor];
                    s9[7] = m.damage[donor];
                    s9[8] = m.bulking[donor];
                    self.work.strength_flux[k][f] = s9.map(|x| sign * fm * x);
                }
                total_mass += sign * fm;
            }
            self.work.mass_flux[f] = total_mass;
            if low.is_none() || high.is_none() {
                let out = if high.is_none() { 1.0 } else { -1.0 };
                for k in 0..nm {
                    self.stats.mass_outflow[k] += out * self.work.material_flux[k][1][f];
                }
            }
        }
        self.work.scratch = vol;
        // Cell updates.
        for c in 0..nc {
            let i = self.grid.cell_multi(c);
            let lo = face_index(&self.grid, d, i);
            let mut hj = i;
            hj[d] += 1;
            let hi = face_index(&self.grid, d, hj);
            let cell_mass: f64 = self.materials.iter().map(|m| m.mass[c]).sum();
            for k in 0..nm {
                let fl = &self.work.material_flux[k];
                let m = &mut self.materials[k];
                let v = m.volume[c] + fl[0][lo] - fl[0][hi];
                let mass = m.mass[c] + fl[1][lo] - fl[1][hi];
                let energy = m.mass[c] * m.energy[c] + fl[2][lo] - fl[2][hi];
                let v_scale = self.work.eulerian_volume[c];
                if v < -1e-12 * v_scale || mass < -1e-12 * cell_mass.max(f64::MIN_POSITIVE) || !energy.is_finite() {
                    return Err(HydroError::InvalidState {
                        time: self.time,
                        cell: pad(i),
                        material: k,
                        what: format!("remap in direction {d} left a negative volume or mass"),
                        volume: v,
                        mass,
                        energy,
                    });
                }
                let (v, mass) = (v.max(0.0), mass.max(0.0));
                if !self.work.strength_flux[k].is_empty() && mass > 0.0 {
                    let sf = &self.work.strength_flux[k];
                    let old = m.mass[c];
                    let mut s9 = [0.0; 9];
                    s9[..6].copy_from_slice(&m.stress[c]);
                    s9[6] = m.plastic_strain[c];
                    s9[7] = m.damage[c];
                    s9[8] = m.bulking[c];
                    let new: [f64; 9] = std::array::from_fn(|q| (old * s9[q] + sf[lo][q] - sf[hi][q]) / mass);
                    m.stress[c].copy_from_slice(&new[..6]);
                    m.plastic_strain[c] = new[6];
                    m.damage[c] = new[7].clamp(0.0, 1.0);
                    m.bulking[c] = new[8];
                }
                m.volume[c] = v;
                m.mass[c] = mass;
                m.energy[c] = if mass > 0.0 { energy / mass } else { 0.0 };
            }
        }
        Ok(())
    }

    /// One sweep of the node momentum in direction `d` on the dual grid, and
    /// the kinetic-energy fix. The dual face above node $p$ (towards $p + e_d$)
    /// cuts the cells with $i_d = n_d$; its mass flux is $2^{-D}$ times the sum,
    /// over those cells, of the mass fluxes through their two faces normal to
    /// $d$ (CloverLeaf's `advec_mom` node flux). Outside the grid, the dual
    /// face's flux is that of the boundary face (counted twice), so node masses
    /// stay the corner sums of the cell masses.
    fn sweep_nodes(&mut self, d: usize) {
        let cells = self.grid.cells();
        let nc = self.grid.num_cells();
        let nn = self.grid.num_nodes();
        let corners = 1usize << D;
        let inv = 1.0 / corners as f64;
        let cstride = self.grid.cell_stride(d);
        let nstride = self.grid.node_stride(d);
        // Cell masses and the sums of the mass fluxes through each cell's two faces normal to d.
        for c in 0..nc {
            self.work.cell_mass[c] = self.materials.iter().map(|m| m.mass[c]).sum();
            let lo = face_index(&self.grid, d, self.grid.cell_multi(c));
            let f = &self.work.mass_flux;
            self.work.cell_flux_sum[c] = (f[lo], f[lo + cstride]);
        }
        // Node masses after the sweep, dual fluxes above each node and below the bottom nodes.
        for p in 0..nn {
            let n = self.grid.node_multi(p);
            let (mut m, mut up, mut bottom) = (0.0, 0.0, 0.0);
            'corners: for b in 0..corners {
                let mut c = 0;
                for e in 0..D {
                    let i = n[e] as isize - 1 + ((b >> e) & 1) as isize;
                    if i < 0 || i >= cells[e] as isize {
                        continue 'corners;
                    }
                    c += i as usize * self.grid.cell_stride(e);
                }
                m += self.work.cell_mass[c];
                let (f_lo, f_hi) = self.work.cell_flux_sum[c];
                if (b >> d) & 1 == 1 {
                    // The cell above the node in d: the dual face above cuts it.
                    up += f_lo + f_hi;
                    if n[d] == 0 {
                        bottom += 2.0 * f_lo;
                    }
                } else if n[d] == cells[d] {
                    up += 2.0 * f_hi;
                }
            }
            self.work.node_mass[p] = m * inv;
            self.work.dual_flux[p].0 = up * inv;
            self.work.node_scratch[p] = bottom * inv;
            self.work.half_velocity[p] = self.velocity[p];
        }
        for p in 0..nn {
            let n = self.grid.node_multi(p);
            let down = if n[d] == 0 { self.work.node_scratch[p] } else { self.work.dual_flux[p - nstride].0 };
            self.work.node_mass_pre[p] = self.work.node_mass[p] - down + self.work.dual_flux[p].0;
        }
        // Momentum and kinetic-energy fluxes through the dual face above each node.
        let second_order = self.params.second_order;
        for p in 0..nn {
            let g = self.work.dual_flux[p].0;
            if g == 0.0 {
                self.work.dual_flux[p].1 = [0.0; D];
                self.work.dual_flux[p].2 = 0.0;
                continue;
            }
            let nd = self.grid.node_multi(p)[d];
            let (donor, up, acc) = if nd == cells[d] {
                (p, p, p)
            } else if g > 0.0 {
                (p, if nd > 0 { p - nstride } else { p }, p + nstride)
            } else {
                (p + nstride, if nd + 1 < cells[d] { p + 2 * nstride } else { p + nstride }, p)
            };
            let u = &self.work.half_velocity;
            let m_pre = self.work.node_mass_pre[donor];
            let sigma = if m_pre > 0.0 { (g.abs() / m_pre).min(1.0) } else { 1.0 };
            let second = second_order && up != donor && acc != donor;
            let face: [f64; D] = std::array::from_fn(|c| {
                let base = u[donor][c];
                if second { base + limited(sigma, u[up][c], base, u[acc][c]) } else { base }
            });
            self.work.dual_flux[p].1 = face.map(|x| g * x);
            self.work.dual_flux[p].2 = 0.5 * g * face.iter().map(|x| x * x).sum::<f64>();
        }
        for p in 0..nn {
            let n = self.grid.node_multi(p);
            let u_pre = self.work.half_velocity[p];
            let (mom_in, ke_in) = if n[d] == 0 {
                // Through the bottom of the grid, with the node's own velocity (zero gradient).
                let g = self.work.node_scratch[p];
                (u_pre.map(|x| g * x), 0.5 * g * u_pre.iter().map(|x| x * x).sum::<f64>())
            } else {
                let (_, mom, ke) = self.work.dual_flux[p - nstride];
                (mom, ke)
            };
            let (_, mom_out, ke_out) = self.work.dual_flux[p];
            let (m_pre, m_post) = (self.work.node_mass_pre[p], self.work.node_mass[p]);
            let ke_pre = 0.5 * m_pre * u_pre.iter().map(|x| x * x).sum::<f64>();
            let u_post: [f64; D] = if m_post > 0.0 {
                std::array::from_fn(|c| (m_pre * u_pre[c] + mom_in[c] - mom_out[c]) / m_post)
            } else {
                [0.0; D]
            };
            self.velocity[p] = u_post;
            // Walls and pistons: the boundary velocity is imposed again, and the
            // kinetic energy that removes joins the deficit (internal energy).
            apply_node_conditions(&self.grid, &self.boundaries, p, &mut self.velocity[p]);
            let ke_post = 0.5 * m_post * self.velocity[p].iter().map(|x| x * x).sum::<f64>();
            self.work.node_deficit[p] = ke_pre + ke_in - ke_out - ke_post;
        }
        if self.params.kinetic_energy_fix {
            self.spread_deficit();
        }
    }

    /// Puts each node's kinetic-energy deficit into its cells' internal energy,
    /// in proportion to the corner masses (the same specific increment for
    /// every material of a cell). Where the deficit is negative and would take
    /// a material below zero specific energy (cold gas), only what keeps it at
    /// zero is applied and the rest is counted in
    /// [`super::HydroStats::energy_fix_withheld`].
    fn spread_deficit(&mut self) {
        let corners = 1usize << D;
        for c in 0..self.grid.num_cells() {
            let i = self.grid.cell_multi(c);
            let mut de = 0.0;
            for b in 0..corners {
                let p = self.grid.node_index(std::array::from_fn(|e| i[e] + ((b >> e) & 1)));
                let m = self.work.node_mass[p];
                if m > 0.0 {
                    de += self.work.node_deficit[p] / (corners as f64 * m);
                }
            }
            if de != 0.0 {
                for (k, m) in self.materials.iter_mut().enumerate() {
                    if m.mass[c] > 0.0 && !self.phases[k].is_void() {
                        // A negative deficit (the limited remap created kinetic energy)
                        // removes at most half of a material's energy: the part withheld is counted.
                        let e = m.energy[c];
                        let applied = if de < 0.0 { de.max(-0.5 * e.max(0.0)) } else { de };
                        self.stats.energy_fix_withheld += m.mass[c] * (de - applied);
                        m.energy[c] = e + applied;
                    }
                }
            }
        }
    }
}
