//! The Lagrangian step: artificial viscosity, the time step, the predictor
//! half step for the pressure, node accelerations and the compatible energy
//! update (see the module docs of [`super`]).

use super::solver::face_count;
use super::{BoxBoundaries, BoxBoundary, Hydro, HydroError, HydroGrid, StepLimit, pad};

/// Linear index of the face with multi-index `j` normal to `d`.
pub(super) fn face_index<const D: usize>(grid: &HydroGrid<D>, d: usize, j: [usize; D]) -> usize {
    let cells = grid.cells();
    let mut f = 0;
    let mut stride = 1;
    for e in 0..D {
        f += j[e] * stride;
        stride *= cells[e] + usize::from(e == d);
    }
    f
}

/// Imposes the boundary conditions on node velocities.
pub(super) fn apply_velocity_conditions<const D: usize>(
    grid: &HydroGrid<D>,
    boundaries: &BoxBoundaries<D>,
    u: &mut [[f64; D]],
) {
    for p in 0..u.len() {
        apply_node_conditions(grid, boundaries, p, &mut u[p]);
    }
}

/// Imposes the boundary conditions on the velocity `u` of node `p`.
pub(super) fn apply_node_conditions<const D: usize>(
    grid: &HydroGrid<D>,
    boundaries: &BoxBoundaries<D>,
    p: usize,
    u: &mut [f64; D],
) {
    let cells = grid.cells();
    let n = grid.node_multi(p);
    for d in 0..D {
        for side in 0..2 {
            let on = if side == 0 { n[d] == 0 } else { n[d] == cells[d] };
            if !on {
                continue;
            }
            match boundaries.faces[d][side] {
                BoxBoundary::Reflecting => u[d] = 0.0,
                BoxBoundary::FixedVelocity(v) => *u = v,
                BoxBoundary::Transmitting | BoxBoundary::Absorbing => {}
            }
        }
    }
}

/// Per component, whether no boundary condition of node `n` imposes it
/// (a reflecting face its normal component, a fixed-velocity face all).
fn free_components<const D: usize>(grid: &HydroGrid<D>, boundaries: &BoxBoundaries<D>, n: [usize; D]) -> [bool; D] {
    let cells = grid.cells();
    let mut free = [true; D];
    for d in 0..D {
        for side in 0..2 {
            let on = if side == 0 { n[d] == 0 } else { n[d] == cells[d] };
            match boundaries.faces[d][side] {
                BoxBoundary::Reflecting if on => free[d] = false,
                BoxBoundary::FixedVelocity(_) if on => free = [false; D],
                _ => {}
            }
        }
    }
    free
}

impl<const D: usize> Hydro<D> {
    /// Face volume fluxes `factor · Σ w u_d` for every face from the node velocities `u`.
    pub(super) fn face_fluxes(&mut self, use_half: bool, factor: f64) {
        let grid = &self.grid;
        let u = if use_half { &self.work.half_velocity } else { &self.velocity };
        for d in 0..D {
            let flux = &mut self.work.face_flux[d];
            for f in 0..face_count(grid, d) {
                let j = grid.face_multi(d, f);
                let cell: [isize; D] = j.map(|x| x as isize);
                let mut sum = 0.0;
                for t in 0..(1usize << D) {
                    if (t >> d) & 1 == 1 {
                        continue;
                    }
                    let node = std::array::from_fn(|e| j[e] + ((t >> e) & 1));
                    sum += grid.face_node_weight(cell, d, t) * u[grid.node_index(node)][d];
                }
                flux[f] = factor * sum;
            }
        }
    }

    /// Net outward face flux of cell `c` (the volume change for the fluxes in `face_flux`).
    pub(super) fn net_flux(&self, c: usize) -> f64 {
        let i = self.grid.cell_multi(c);
        let mut s = 0.0;
        for d in 0..D {
            let lo = face_index(&self.grid, d, i);
            let mut hi_j = i;
            hi_j[d] += 1;
            let hi = face_index(&self.grid, d, hi_j);
            s += self.work.face_flux[d][hi] - self.work.face_flux[d][lo];
        }
        s
    }

    /// Volume rates (m³/s) of every cell from the current node velocities.
    pub(super) fn volume_rates(&mut self) {
        self.face_fluxes(false, 1.0);
        for c in 0..self.grid.num_cells() {
            self.work.rate[c] = self.net_flux(c);
        }
    }

    /// The scalar artificial viscosity from the volume rates.
    pub(super) fn viscosity(&mut self) {
        let l = self.grid.spacing().iter().copied().fold(f64::INFINITY, f64::min);
        let (cq, cl) = (self.params.quadratic_viscosity, self.params.linear_viscosity);
        for c in 0..self.grid.num_cells() {
            let v = self.work.eulerian_volume[c];
            let div = self.work.rate[c] / v;
            let rho: f64 = self.materials.iter().map(|m| m.mass[c]).sum::<f64>() / v;
            self.work.viscosity[c] = if div < 0.0 {
                rho * (cq * cq * l * l * div * div + cl * self.work.sound_speed[c] * l * (-div))
            } else {
                0.0
            };
        }
    }

    /// The stable step and what limits it, capped at `t_end`.
    pub(super) fn stable_step(&self, t_end: f64) -> (f64, StepLimit, [usize; D]) {
        let h = self.grid.spacing();
        let h_min = h.iter().copied().fold(f64::INFINITY, f64::min);
        let mut best = (f64::INFINITY, StepLimit::SoundSpeed, [0usize; D]);
        let mut offer = |dt: f64, limit: StepLimit, cell: [usize; D]| {
            if dt < best.0 {
                best = (dt, limit, cell);
            }
        };
        for c in 0..self.grid.num_cells() {
            let v = self.work.eulerian_volume[c];
            let rho: f64 = self.materials.iter().map(|m| m.mass[c]).sum::<f64>() / v;
            if rho > 0.0 {
                let s = (self.work.sound_speed[c].powi(2) + 2.0 * self.work.viscosity[c] / rho).sqrt();
                if s > 0.0 {
                    offer(self.params.cfl * h_min / s, StepLimit::SoundSpeed, self.grid.cell_multi(c));
                }
            }
            if self.work.rate[c] < 0.0 {
                offer(
                    self.params.volume_change * v / -self.work.rate[c],
                    StepLimit::VolumeChange,
                    self.grid.cell_multi(c),
                );
            }
        }
        let cells = self.grid.cells();
        for (p, u) in self.velocity.iter().enumerate() {
            for d in 0..D {
                if u[d] != 0.0 {
                    let n = self.grid.node_multi(p);
                    let cell = std::array::from_fn(|e| n[e].min(cells[e] - 1));
                    offer(self.params.advection_cfl * h[d] / u[d].abs(), StepLimit::Advection, cell);
                }
            }
        }
        let cell = best.2;
        let mut cap = |dt: f64, limit: StepLimit| {
            if dt < best.0 {
                best = (dt, limit, cell);
            }
        };
        if let Some(prev) = self.dt_prev {
            cap(self.params.growth * prev, StepLimit::Growth);
        } else if let Some(dt0) = self.params.initial_dt {
            cap(dt0, StepLimit::EndTime);
        }
        cap(t_end - self.time, StepLimit::EndTime);
        best
    }

    /// Volume fraction of void in cell `c` (0 without void).
    pub(super) fn void_fraction(&self, c: usize, total: f64) -> f64 {
        let mut v = 0.0;
        for (k, ph) in self.phases.iter().enumerate() {
            if ph.is_void() {
                v += self.materials[k].volume[c];
            }
        }
        if total > 0.0 { v / total } else { 0.0 }
    }

    /// The viscosity acting on the materials: $q/(1 - f_\mathrm{void})$, so that
    /// $\sum_{k\ne\mathrm{void}} (p_k + \tilde q) f_k = p + q$.
    fn material_viscosity(&self, c: usize, total: f64) -> f64 {
        let fv = self.void_fraction(c, total);
        if fv < 1.0 { self.work.viscosity[c] / (1.0 - fv) } else { 0.0 }
    }

    fn cell_volume_sum(&self, c: usize) -> f64 {
        self.materials.iter().map(|m| m.volume[c]).sum()
    }

    fn state_error(&self, c: usize, k: usize, what: &str) -> HydroError {
        let m = &self.materials[k];
        HydroError::InvalidState {
            time: self.time,
            cell: pad(self.grid.cell_multi(c)),
            material: k,
            what: what.into(),
            volume: m.volume[c],
            mass: m.mass[c],
            energy: m.energy[c],
        }
    }

    /// The share $m$ of a cell's volume change that its materials take, per
    /// unit of their fraction: $\Delta V_k = m f_k \Delta V$ for every material
    /// (not void), void taking the rest. Without void, and in cells without
    /// a material with strength, $m = 1$ (equal strain, void included).
    /// In a cell holding void and a material with strength the void goes first (it closes before the materials are
    /// compressed, and it opens when the cell expands): with the step's
    /// estimated change $\Delta V = \dot V\Delta t$ at the start velocities and
    /// the void volume $V_v$, the materials' part is
    /// $\phi = \max(0, (\Delta V + V_v)/\Delta V)$ in compression beyond the
    /// void and 0 otherwise, and $m = \phi/(1 - f_v)$. The node forces scale
    /// the cell's load (pressure, viscosity, deviator) by the same $m$, so the
    /// work still balances and a cell holding void pushes only once its void
    /// has closed (a solid's free surface neither pulls on the material
    /// behind it nor is stretched by the void's nodes; without this, metal
    /// slivers in surface cells took the cell's strain, yielded and went
    /// unstable in the Taylor anvil). Fluids keep equal strain, the #15
    /// behaviour (void-first there changes the copper-into-void extreme so
    /// that equal strain stretches the copper at its trailing edge in gas).
    fn material_share(&self, c: usize, total: f64, dv: f64) -> f64 {
        if !self.has_strength() || self.work.strength_norm[c] <= 0.0 {
            return 1.0;
        }
        let fv = self.void_fraction(c, total);
        // A trace of void (below the passive fraction) does not switch the cell.
        if fv < super::closure::PASSIVE {
            return 1.0;
        }
        if fv >= 1.0 {
            return 0.0;
        }
        let void = fv * total;
        let phi = if dv < 0.0 && -dv > void { (dv + void) / dv } else { 0.0 };
        phi / (1.0 - fv)
    }

    /// Predictor: pressures after half a step of compression at the start velocities.
    pub(super) fn predict(&mut self, dt: f64) -> Result<(), HydroError> {
        for c in 0..self.grid.num_cells() {
            let total = self.cell_volume_sum(c);
            let share = self.material_share(c, total, dt * self.work.rate[c]);
            self.work.material_share[c] = share;
            let dv = 0.5 * dt * self.work.rate[c] * share;
            let q = self.material_viscosity(c, total);
            let mut p_cell = 0.0;
            for k in 0..self.phases.len() {
                let m = &self.materials[k];
                let (vk, mk) = (m.volume[c], m.mass[c]);
                self.work.material_half_pressure[k][c] = 0.0;
                if vk <= 0.0 || self.phases[k].is_void() || mk <= 0.0 {
                    continue;
                }
                let f = vk / total;
                let dvk = f * dv;
                let v_half = vk + dvk;
                if !(v_half > 0.0) {
                    return Err(self.state_error(c, k, "volume not positive after the predictor half step"));
                }
                let e_half = m.energy[c] - (self.work.material_pressure[k][c] + q) * dvk / mk;
                let p = match self.phases[k].pressure(mk / v_half, e_half) {
                    Ok(p) => p + m.bulking[c],
                    Err(_) if self.is_trace(k, c) => {
                        self.stats.trace_failures += 1;
                        0.0
                    }
                    Err(source) => return Err(self.material_error_at(self.time + 0.5 * dt, c, k, source)),
                };
                self.work.material_half_pressure[k][c] = p;
                p_cell += f * p;
            }
            self.work.half_pressure[c] = p_cell;
        }
        self.predict_strength(dt)
    }

    /// Node accelerations from the half-step pressures plus viscosity; sets
    /// the new velocities and the half-step velocities.
    pub(super) fn accelerate(&mut self, dt: f64) {
        let cells = self.grid.cells();
        let corners = 1usize << D;
        let strong = self.has_strength();
        for p in 0..self.grid.num_nodes() {
            let n = self.grid.node_multi(p);
            let mut force = [0.0; D];
            let mut mass = 0.0;
            'corners: for b in 0..corners {
                let mut ghost_index = [0isize; D];
                let mut c = 0;
                for d in 0..D {
                    let i = n[d] as isize - 1 + ((b >> d) & 1) as isize;
                    ghost_index[d] = i;
                    let side = if i < 0 {
                        0
                    } else if i >= cells[d] as isize {
                        1
                    } else {
                        c += i as usize * self.grid.cell_stride(d);
                        continue;
                    };
                    if !self.boundaries.transmits(d, side) {
                        continue 'corners;
                    }
                    c += i.clamp(0, cells[d] as isize - 1) as usize * self.grid.cell_stride(d);
                }
                let load = self.work.material_share[c] * (self.work.half_pressure[c] + self.work.viscosity[c]);
                let corner = !b & (corners - 1);
                let s = self.corner_vector(ghost_index, corner);
                for d in 0..D {
                    force[d] += load * s[d];
                }
                if strong {
                    // The deviator (a ghost carries its clamped cell's).
                    let f = self.deviatoric_corner_force(ghost_index, corner, &self.work.deviator[c]);
                    for d in 0..D {
                        force[d] += f[d];
                    }
                }
                mass += self.materials.iter().map(|m| m.mass[c]).sum::<f64>() / corners as f64;
            }
            self.work.node_mass[p] = mass;
            let damping = self.absorbing_damping(n);
            // Only nodes on an absorbing face have a dashpot (and a tally).
            let free = if damping.iter().any(|&a| a > 0.0) {
                free_components(&self.grid, &self.boundaries, n)
            } else {
                [true; D]
            };
            let old = self.velocity[p];
            let u = &mut self.work.half_velocity[p];
            *u = old;
            if mass > 0.0 {
                for d in 0..D {
                    // Implicit in the dashpot: m (u' - u) = dt (F - a u').
                    u[d] = (mass * old[d] + dt * force[d]) / (mass + dt * damping[d]);
                    // Components a wall or piston imposes afterwards do no dashpot work.
                    if free[d] {
                        self.stats.absorbed_energy += dt * damping[d] * u[d] * 0.5 * (old[d] + u[d]);
                    }
                }
            }
        }
        // half_velocity holds u^{n+1} here.
        apply_velocity_conditions(&self.grid, &self.boundaries, &mut self.work.half_velocity);
        for p in 0..self.grid.num_nodes() {
            let new = self.work.half_velocity[p];
            let old = self.velocity[p];
            self.velocity[p] = new;
            self.work.half_velocity[p] = std::array::from_fn(|d| 0.5 * (old[d] + new[d]));
        }
    }

    /// Per component, the dashpot coefficient $\sum A Z$ (kg/s) of the
    /// absorbing faces node `n` lies on ([`BoxBoundary::Absorbing`]): $Z_n$
    /// on the face's normal component, $Z_t$ on the others, from the
    /// adjacent interior cells weighted by their share of the face.
    fn absorbing_damping(&self, n: [usize; D]) -> [f64; D] {
        let mut a = [0.0; D];
        let cells = self.grid.cells();
        for d in 0..D {
            for side in 0..2 {
                let on = if side == 0 { n[d] == 0 } else { n[d] == cells[d] };
                if !on || !self.boundaries.absorbs(d, side) {
                    continue;
                }
                // The cells touching the node on this face, as `accelerate`
                // counts them: interior cells, and the ghosts beyond a
                // transmitting face along the face (a copy of the edge cell;
                // without them the corner nodes of the face had the ghost's
                // load and mass but half the dashpot, and sent back a third
                // of a shear wave).
                'cells: for b in 0..(1usize << D) {
                    let mut i = [0isize; D];
                    let mut c = 0;
                    for e in 0..D {
                        i[e] = n[e] as isize - 1 + ((b >> e) & 1) as isize;
                        if i[e] < 0 || i[e] >= cells[e] as isize {
                            let side_e = usize::from(i[e] >= 0);
                            if e == d || !self.boundaries.transmits(e, side_e) {
                                continue 'cells;
                            }
                        }
                        c += i[e].clamp(0, cells[e] as isize - 1) as usize * self.grid.cell_stride(e);
                    }
                    let corner = !b & ((1usize << D) - 1);
                    let w = self.grid.face_node_weight(i, d, corner);
                    let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
                    if !(total > 0.0) {
                        continue;
                    }
                    let rho = self.materials.iter().map(|m| m.mass[c]).sum::<f64>() / total;
                    let g: f64 = (0..self.phases.len())
                        .map(|k| self.materials[k].volume[c] / total * self.phases[k].shear_modulus())
                        .sum();
                    let (zn, zt) = (rho * self.work.sound_speed[c], (rho * g).sqrt());
                    for e in 0..D {
                        a[e] += w * if e == d { zn } else { zt };
                    }
                }
            }
        }
        a
    }

    /// The compatible energy update and the Lagrangian volumes; leaves the
    /// step's face volume fluxes in `face_flux` for the remap.
    pub(super) fn advance_energy(&mut self, dt: f64) -> Result<(), HydroError> {
        self.advance_strength(dt)?;
        self.face_fluxes(true, dt);
        for c in 0..self.grid.num_cells() {
            let total = self.cell_volume_sum(c);
            let dv = self.net_flux(c);
            let q = self.material_viscosity(c, total);
            let share = self.work.material_share[c];
            // Void takes what the materials do not (all of dv without materials).
            let void_volume: f64 =
                (0..self.phases.len()).filter(|&k| self.phases[k].is_void()).map(|k| self.materials[k].volume[c]).sum();
            let mut void_change = dv * (1.0 - share * (1.0 - void_volume / total));
            // Closing faster than foretold: the void closes, the materials take the rest.
            let excess = if void_volume > 0.0 { (-(void_volume + void_change)).max(0.0) } else { 0.0 };
            let material_volume = total - void_volume;
            if excess > 0.0 {
                if !(material_volume > 0.0) {
                    return Err(self.state_error(c, 0, "a void-only cell compressed beyond its volume"));
                }
                void_change = -void_volume;
            }
            for k in 0..self.phases.len() {
                let vk = self.materials[k].volume[c];
                if vk <= 0.0 {
                    continue;
                }
                let void = self.phases[k].is_void();
                // (No excess, no extra: a trace of material below the rounding of
                // the void volume leaves `material_volume` zero.)
                let extra = if void || excess == 0.0 { 0.0 } else { -excess * vk / material_volume };
                let dvk = if void { vk / void_volume * void_change } else { share * vk / total * dv + extra };
                let mk = self.materials[k].mass[c];
                if !void && mk > 0.0 {
                    let load = self.work.material_half_pressure[k][c] + q;
                    self.materials[k].energy[c] -= load * dvk / mk;
                    self.stats.void_closure_energy -= load * extra;
                }
                self.materials[k].volume[c] = if void { (vk + dvk).max(0.0) } else { vk + dvk };
                if !(void || vk + dvk > 0.0) || !self.materials[k].energy[c].is_finite() {
                    return Err(self.state_error(
                        c,
                        k,
                        "volume not positive or energy not finite after the Lagrangian step",
                    ));
                }
            }
        }
        Ok(())
    }
}
