//! Mixed-cell thermodynamics: the pressures and sound speeds of the cell
//! materials, pressure-equilibrium relaxation, and the cleanup of tiny
//! volume fractions.

use super::{Hydro, HydroError, MixedCellClosure, pad};

/// Materials below this volume fraction do not enter the cell's sound speed (the time step).
const SOUND_SPEED_FRACTION: f64 = 1e-6;

/// Materials below this volume fraction take no part in the pressure
/// relaxation (passive; `../shared/reference/hydro-methods.md` §3).
pub(super) const PASSIVE: f64 = 1e-6;

impl<const D: usize> Hydro<D> {
    /// Whether material `k` is a trace in cell `c`: below [`PASSIVE`] of
    /// the cell's volume and of its mass. A trace has no strength, does not
    /// fracture or set the time step, and where its EOS fails on a finite
    /// state (a trace left in void by the remap can drift outside any EOS's
    /// domain) it has zero pressure, counted in
    /// [`super::HydroStats::trace_failures`]. A non-finite state is an error
    /// even in a trace.
    pub(super) fn is_trace(&self, k: usize, c: usize) -> bool {
        let m = &self.materials[k];
        let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
        let mass: f64 = self.materials.iter().map(|m| m.mass[c]).sum();
        m.volume[c] < PASSIVE * total
            && m.mass[c] <= PASSIVE * mass
            && (m.mass[c] / m.volume[c]).is_finite()
            && m.energy[c].is_finite()
    }

    /// A material model's error in cell `c`, material `k`, at the current time.
    pub(super) fn material_error(&self, c: usize, k: usize, source: crate::materials::MaterialError) -> HydroError {
        self.material_error_at(self.time, c, k, source)
    }

    /// A material model's error in cell `c`, material `k`, at `time`.
    pub(super) fn material_error_at(
        &self,
        time: f64,
        c: usize,
        k: usize,
        source: crate::materials::MaterialError,
    ) -> HydroError {
        HydroError::Material {
            time,
            cell: pad(self.grid.cell_multi(c)),
            material: k,
            name: self.phases[k].name().into(),
            source: Box::new(source),
        }
    }

    /// Relaxes (if asked) and evaluates every cell: material pressures, the
    /// cell pressure $\sum_k f_k p_k$ and the largest sound speed.
    pub(super) fn evaluate(&mut self) -> Result<(), HydroError> {
        self.insert_void()?;
        if let MixedCellClosure::PressureEquilibrium { tolerance, max_iterations } = self.params.closure {
            for c in 0..self.grid.num_cells() {
                self.relax(c, tolerance, max_iterations)?;
            }
        }
        for c in 0..self.grid.num_cells() {
            let total: f64 = self.materials.iter().map(|m| m.volume[c]).sum();
            let (mut p_cell, mut c_max) = (0.0, 0.0f64);
            for k in 0..self.phases.len() {
                let m = &self.materials[k];
                self.work.material_pressure[k][c] = 0.0;
                if m.volume[c] <= 0.0 || m.mass[c] <= 0.0 || self.phases[k].is_void() {
                    continue;
                }
                let rho = m.mass[c] / m.volume[c];
                let e = m.energy[c];
                let (p, cs) = match self.phases[k].pressure_and_sound_speed(rho, e) {
                    Ok(v) => v,
                    Err(_) if self.is_trace(k, c) => {
                        self.stats.trace_failures += 1;
                        (0.0, 0.0)
                    }
                    Err(s) => return Err(self.material_error(c, k, s)),
                };
                // Plus the JH-2 bulking pressure (zero for other models).
                let p = p + m.bulking[c];
                self.work.material_pressure[k][c] = p;
                p_cell += m.volume[c] / total * p;
                // With strength, the longitudinal elastic wave: c_L^2 = c^2 + 4G/(3 rho).
                let g = self.phases[k].shear_modulus();
                let cs = if g > 0.0 { (cs * cs + 4.0 * g / (3.0 * rho)).sqrt() } else { cs };
                // Slivers (below 1e-6 of the cell) do not set the time step.
                if m.volume[c] >= SOUND_SPEED_FRACTION * total {
                    c_max = c_max.max(cs);
                }
            }
            self.work.pressure[c] = p_cell;
            self.work.sound_speed[c] = c_max;
        }
        self.strength_normalisers();
        Ok(())
    }

    /// Pressure-equilibrium relaxation of cell `c` among its non-void materials
    /// of volume fraction at least [`PASSIVE`].
    fn relax(&mut self, c: usize, tolerance: f64, max_iterations: usize) -> Result<(), HydroError> {
        const MAX: usize = 8;
        let nm = self.phases.len();
        let v_cell = self.work.eulerian_volume[c];
        let takes_part = |h: &Self, k: usize| {
            let m = &h.materials[k];
            !h.phases[k].is_void() && m.volume[c] >= PASSIVE * v_cell && m.mass[c] > 0.0
        };
        let active: usize = (0..nm).filter(|&k| takes_part(self, k)).count();
        if active < 2 {
            return Ok(());
        }
        if nm > MAX {
            return Err(HydroError::SizeMismatch {
                what: "materials in a pressure-equilibrium cell (at most)",
                expected: MAX,
                got: nm,
            });
        }
        let mut p = [0.0; MAX];
        let mut b = [0.0; MAX];
        let mut spread = f64::INFINITY;
        for _ in 0..max_iterations {
            let (mut num, mut den, mut b_min, mut b_max) = (0.0, 0.0, f64::INFINITY, 0.0f64);
            for k in 0..nm {
                if !takes_part(self, k) {
                    b[k] = 0.0;
                    continue;
                }
                let m = &self.materials[k];
                let rho = m.mass[c] / m.volume[c];
                let (pk, cs) = self.phases[k]
                    .pressure_and_sound_speed(rho, m.energy[c])
                    .map_err(|s| self.material_error(c, k, s))?;
                p[k] = pk + m.bulking[c];
                b[k] = rho * cs * cs;
                b_min = b_min.min(b[k]);
                b_max = b_max.max(b[k]);
                num += m.volume[c] * p[k] / b[k];
                den += m.volume[c] / b[k];
            }
            let p_bar = num / den;
            spread = (0..nm).filter(|&k| b[k] > 0.0).map(|k| (p[k] - p_bar).abs()).fold(0.0, f64::max);
            // The floor 64 eps B_max is the round-off of the stiffest material's pressure.
            if spread <= tolerance * (p_bar.abs() + 1e-6 * b_min) + 64.0 * f64::EPSILON * b_max {
                return Ok(());
            }
            // Volume changes, clamped to half the volume; the softest material
            // (largest V/B) takes minus the sum of the others, so they add up to
            // zero even where its own change is below its volume's round-off.
            let mut dv = [0.0; MAX];
            let mut soft = 0;
            let mut others = 0.0;
            for k in 0..nm {
                if b[k] > 0.0 {
                    let v = self.materials[k].volume[c];
                    dv[k] = (v * (p[k] - p_bar) / b[k]).clamp(-0.5 * v, 0.5 * v);
                    if b[soft] == 0.0 || v / b[k] > self.materials[soft].volume[c] / b[soft] {
                        soft = k;
                    }
                }
            }
            for k in 0..nm {
                if b[k] > 0.0 && k != soft {
                    others += dv[k];
                }
            }
            let v_soft = self.materials[soft].volume[c];
            let scale = if others.abs() > 0.5 * v_soft { 0.5 * v_soft / others.abs() } else { 1.0 };
            for k in 0..nm {
                if b[k] > 0.0 && k != soft {
                    dv[k] *= scale;
                }
            }
            dv[soft] = -others * scale;
            for k in 0..nm {
                if b[k] > 0.0 {
                    let m = &mut self.materials[k];
                    m.energy[c] -= p_bar * dv[k] / m.mass[c];
                    m.volume[c] += dv[k];
                }
            }
        }
        Err(HydroError::Equilibrium {
            time: self.time,
            cell: pad(self.grid.cell_multi(c)),
            iterations: max_iterations,
            spread,
        })
    }

    /// Moves materials below the minimum volume fraction to the face
    /// neighbour holding most of them (mass and energy move; the kinetic
    /// energy the node masses gain or lose is taken from the moved internal
    /// energy, so the total is conserved); the volume goes to the cell's
    /// other materials in proportion. In the target, the void gives up the
    /// volume the moved mass needs at the target's density, as far as it
    /// can (without it, repeated cleanups into a sliver compressed it without
    /// bound: a copper sliver reached 120 times its density at an impact's
    /// free surface).
    pub(super) fn cleanup(&mut self) {
        let f_min = self.params.min_fraction;
        if f_min <= 0.0 {
            return;
        }
        let nm = self.phases.len();
        let cells = self.grid.cells();
        let corners = 1usize << D;
        for c in 0..self.grid.num_cells() {
            let v = self.work.eulerian_volume[c];
            for k in 0..nm {
                let vk = self.materials[k].volume[c];
                if vk <= 0.0 || vk >= f_min * v {
                    continue;
                }
                let rest: f64 = (0..nm).filter(|&j| j != k).map(|j| self.materials[j].volume[c]).sum();
                if rest <= 0.0 {
                    continue;
                }
                let i = self.grid.cell_multi(c);
                let mut target = None;
                let mut best = f_min;
                for d in 0..D {
                    for s in [-1isize, 1] {
                        let j = i[d] as isize + s;
                        if j < 0 || j >= cells[d] as isize {
                            continue;
                        }
                        let nb = (c as isize + s * self.grid.cell_stride(d) as isize) as usize;
                        let f = self.materials[k].volume[nb] / self.work.eulerian_volume[nb];
                        if f >= best {
                            best = f;
                            target = Some(nb);
                        }
                    }
                }
                let Some(nb) = target else { continue };
                let (dm, e) = (self.materials[k].mass[c], self.materials[k].energy[c]);
                if dm > 0.0 {
                    let ke = |cell: usize, u: &[[f64; D]]| {
                        let ii = self.grid.cell_multi(cell);
                        (0..corners)
                            .map(|b| {
                                let p = self.grid.node_index(std::array::from_fn(|e| ii[e] + ((b >> e) & 1)));
                                0.5 * u[p].iter().map(|x| x * x).sum::<f64>()
                            })
                            .sum::<f64>()
                    };
                    let dke = dm / corners as f64 * (ke(nb, &self.velocity) - ke(c, &self.velocity));
                    // The target keeps its density where its void can give
                    // the volume (otherwise the mass compresses the target).
                    let needed = dm / self.materials[k].density(nb).max(f64::MIN_POSITIVE);
                    let mut taken = 0.0;
                    for j in 0..nm {
                        if j != k && self.phases[j].is_void() {
                            let give = (needed - taken).min(self.materials[j].volume[nb]).max(0.0);
                            self.materials[j].volume[nb] -= give;
                            taken += give;
                        }
                    }
                    let m = &mut self.materials[k];
                    let e_total = m.mass[nb] * m.energy[nb] + dm * e - dke;
                    m.mass[nb] += dm;
                    m.volume[nb] += taken;
                    m.energy[nb] = e_total / m.mass[nb];
                }
                let m = &mut self.materials[k];
                m.volume[c] = 0.0;
                m.mass[c] = 0.0;
                m.energy[c] = 0.0;
                for j in 0..nm {
                    if j != k {
                        let vj = self.materials[j].volume[c];
                        self.materials[j].volume[c] = vj + vk * vj / rest;
                    }
                }
                self.stats.cleanups += 1;
            }
        }
    }
}
