//! The hydrocode run: set-up, the time step, totals and statistics.

use super::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, HydroError, HydroGrid, HydroParams, HydroStats, MaterialCells,
    Phase, StepLimit, Totals, pad,
};
use std::time::Instant;

/// Work arrays of a step (allocated once).
#[derive(Clone, Debug)]
pub(super) struct Work<const D: usize> {
    /// Cell pressure $\sum_k f_k p_k$ at the start of the step (Pa).
    pub pressure: Vec<f64>,
    /// Cell pressure after the predictor half step (Pa).
    pub half_pressure: Vec<f64>,
    /// Per material: pressure at the start of the step, then after the predictor.
    pub material_pressure: Vec<Vec<f64>>,
    /// Per material: pressure after the predictor.
    pub material_half_pressure: Vec<Vec<f64>>,
    /// Artificial viscosity (Pa).
    pub viscosity: Vec<f64>,
    /// Largest sound speed of the cell's materials (m/s).
    pub sound_speed: Vec<f64>,
    /// Volume rate at the start of the step (m³/s).
    pub rate: Vec<f64>,
    /// Face volume fluxes per direction (m³ over the step, or m³/s for the rate).
    pub face_flux: [Vec<f64>; D],
    /// Node velocities at the half step.
    pub half_velocity: Vec<[f64; D]>,
    /// Node masses.
    pub node_mass: Vec<f64>,
    /// Per material, per face of the current sweep: volume, mass, energy fluxes.
    pub material_flux: Vec<[Vec<f64>; 3]>,
    /// Per material with strength, per face: fluxes of the 8 strength fields.
    pub strength_flux: Vec<Vec<[f64; 9]>>,
    /// Total mass flux per face of the current sweep.
    pub mass_flux: Vec<f64>,
    /// Mass, momentum and kinetic-energy fluxes through the dual face above each node.
    pub dual_flux: Vec<(f64, [f64; D], f64)>,
    /// Node masses before a sweep.
    pub node_mass_pre: Vec<f64>,
    /// Kinetic-energy deficit per node.
    pub node_deficit: Vec<f64>,
    /// The cell volumes of the fixed grid.
    pub eulerian_volume: Vec<f64>,
    /// Material volumes before the current sweep (per material).
    pub volume_pre: Vec<Vec<f64>>,
    /// Per-material scratch of one face.
    pub scratch: Vec<f64>,
    /// Cell masses (all materials).
    pub cell_mass: Vec<f64>,
    /// Per cell, the mass fluxes through its low and high faces of the current sweep.
    pub cell_flux_sum: Vec<(f64, f64)>,
    /// Per node scratch (the dual flux below the bottom nodes).
    pub node_scratch: Vec<f64>,
    /// Cell volumes before the current sweep (all materials).
    pub volume_total: Vec<f64>,
    /// The material of a cell holding only one before the current sweep.
    pub only_material: Vec<Option<usize>>,
    /// Cell deviatoric stress of the forces (predicted half a step ahead; Voigt, Pa); empty without strength.
    pub deviator: Vec<[f64; 6]>,
    /// The mixed-cell strength normaliser $N$ per cell; empty without strength.
    pub strength_norm: Vec<f64>,
    /// Per material with strength: the deviator predicted half a step ahead.
    pub half_stress: Vec<Vec<[f64; 6]>>,
    /// The materials' share of each cell's volume change per unit fraction (1 without void).
    pub material_share: Vec<f64>,
}

/// An Eulerian multi-material hydrodynamics run on a fixed grid.
///
/// ```
/// use kinspray::gas::IdealGas;
/// use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, Phase};
/// use kinspray::materials::{IdealGasEos, Material};
///
/// let gas = Phase::material(Material::fluid(IdealGasEos { gas: IdealGas::new(1.4, 287.0)?, rho_ref: 1.0 }));
/// let grid = HydroGrid::<1>::new([0.0], [1.0], [100], Geometry::Planar)?;
/// let mut sod = Hydro::new(grid, vec![gas], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())?;
/// // Sod: (rho, p) = (1, 1) | (0.125, 0.1), e = p / ((gamma - 1) rho).
/// sod.fill(|x, cell| cell[0] = if x[0] < 0.5 { CellFill::full(1.0, 2.5) } else { CellFill::full(0.125, 2.0) })?;
/// sod.run_to(0.2)?;
/// let t = sod.totals();
/// assert!((t.energy() - sod.initial_totals().energy()).abs() < 1e-12 * t.energy());
/// # Ok::<(), kinspray::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Hydro<const D: usize> {
    pub(super) grid: HydroGrid<D>,
    pub(super) phases: Vec<Phase>,
    pub(super) boundaries: BoxBoundaries<D>,
    pub(super) params: HydroParams,
    pub(super) time: f64,
    pub(super) dt_prev: Option<f64>,
    pub(super) velocity: Vec<[f64; D]>,
    pub(super) materials: Vec<MaterialCells>,
    pub(super) work: Work<D>,
    pub(super) stats: HydroStats,
    pub(super) initial: Option<Totals>,
    pub(super) tracers: Vec<super::Tracer<D>>,
    /// Per material: the tensile (spall) limit (Pa), if set.
    pub(super) tensile_limits: Vec<Option<f64>>,
}

impl<const D: usize> Hydro<D> {
    /// A run on `grid` with the materials `phases` (their order is the
    /// interface-reconstruction priority: earlier materials are cut first),
    /// boundary conditions and parameters. Every cell starts empty (void if
    /// listed); set the state with [`Hydro::fill`]. An axisymmetric grid
    /// needs a reflecting axis (`faces[0][0]`) when it starts at r = 0.
    pub fn new(
        grid: HydroGrid<D>,
        phases: Vec<Phase>,
        boundaries: BoxBoundaries<D>,
        params: HydroParams,
    ) -> Result<Self, HydroError> {
        params.validate()?;
        boundaries.validate()?;
        if phases.is_empty() {
            return Err(HydroError::SizeMismatch { what: "materials", expected: 1, got: 0 });
        }
        for (k, ph) in phases.iter().enumerate() {
            if let Phase::Material(m) = ph {
                m.validate().map_err(|source| HydroError::Material {
                    time: 0.0,
                    cell: [0; 3],
                    material: k,
                    name: ph.name().into(),
                    source: Box::new(source),
                })?;
            }
        }
        super::strength::check_phases(&phases)?;
        if grid.geometry() == Geometry::Axisymmetric
            && grid.lower()[0] == 0.0
            && boundaries.faces[0][0] != BoxBoundary::Reflecting
        {
            return Err(HydroError::invalid("axis boundary", 0.0, "Reflecting on the axis r = 0"));
        }
        let nc = grid.num_cells();
        let nn = grid.num_nodes();
        let nm = phases.len();
        let strong = phases.iter().any(Phase::has_strength);
        let faces: [Vec<f64>; D] = std::array::from_fn(|d| vec![0.0; face_count(&grid, d)]);
        let max_faces = (0..D).map(|d| face_count(&grid, d)).max().unwrap_or(0);
        let eulerian_volume = grid.cell_multis().map(|i| grid.cell_volume(i.map(|x| x as isize))).collect();
        let work = Work {
            pressure: vec![0.0; nc],
            half_pressure: vec![0.0; nc],
            material_pressure: vec![vec![0.0; nc]; nm],
            material_half_pressure: vec![vec![0.0; nc]; nm],
            viscosity: vec![0.0; nc],
            sound_speed: vec![0.0; nc],
            rate: vec![0.0; nc],
            face_flux: faces,
            half_velocity: vec![[0.0; D]; nn],
            node_mass: vec![0.0; nn],
            material_flux: (0..nm).map(|_| std::array::from_fn(|_| vec![0.0; max_faces])).collect(),
            strength_flux: phases
                .iter()
                .map(|p| if p.has_strength() { vec![[0.0; 9]; max_faces] } else { Vec::new() })
                .collect(),
            mass_flux: vec![0.0; max_faces],
            dual_flux: vec![(0.0, [0.0; D], 0.0); nn],
            node_mass_pre: vec![0.0; nn],
            node_deficit: vec![0.0; nn],
            eulerian_volume,
            volume_pre: vec![vec![0.0; nc]; nm],
            scratch: vec![0.0; nm],
            cell_mass: vec![0.0; nc],
            cell_flux_sum: vec![(0.0, 0.0); nc],
            node_scratch: vec![0.0; nn],
            volume_total: vec![0.0; nc],
            only_material: vec![None; nc],
            deviator: if strong { vec![[0.0; 6]; nc] } else { Vec::new() },
            strength_norm: if strong { vec![0.0; nc] } else { Vec::new() },
            material_share: vec![1.0; nc],
            half_stress: phases
                .iter()
                .map(|p| if p.has_strength() { vec![[0.0; 6]; nc] } else { Vec::new() })
                .collect(),
        };
        Ok(Self {
            grid,
            phases,
            boundaries,
            params,
            time: 0.0,
            dt_prev: None,
            velocity: vec![[0.0; D]; nn],
            materials: (0..nm).map(|_| MaterialCells::zeros(nc)).collect(),
            work,
            stats: HydroStats { mass_outflow: vec![0.0; nm], ..Default::default() },
            initial: None,
            tracers: Vec::new(),
            tensile_limits: vec![None; nm],
        })
    }

    /// Sets every cell's materials: `f(centre, fills)` writes one
    /// [`CellFill`] per material (all start at zero). The fractions must be
    /// in [0, 1] and sum to 1 (within 1e-9; they are rescaled to 1 exactly),
    /// densities positive and energies finite where a material (not void) is
    /// present. Resets the time, the statistics and the reference totals.
    pub fn fill(&mut self, mut f: impl FnMut([f64; D], &mut [CellFill])) -> Result<(), HydroError> {
        let nm = self.phases.len();
        let mut fills = vec![CellFill::default(); nm];
        for c in 0..self.grid.num_cells() {
            let i = self.grid.cell_multi(c);
            fills.iter_mut().for_each(|x| *x = CellFill::default());
            f(self.grid.cell_centre(i.map(|x| x as isize)), &mut fills);
            self.set_cell(c, &fills)?;
        }
        self.reset()
    }

    /// Sets the cells by sampling `samples^D` points per cell: `f(x)` gives
    /// the material index and its (density, energy) at point `x`; the
    /// fraction of a material is the share of its points, its density and
    /// energy the mass-weighted means of its points. For shapes (a disc, a
    /// sphere) resolved below the cell size.
    pub fn fill_sampled(
        &mut self,
        samples: usize,
        mut f: impl FnMut([f64; D]) -> (usize, f64, f64),
    ) -> Result<(), HydroError> {
        if samples == 0 {
            return Err(HydroError::invalid("samples", 0.0, ">= 1"));
        }
        let nm = self.phases.len();
        let h = self.grid.spacing();
        let total = samples.pow(D as u32);
        let mut acc = vec![(0usize, 0.0f64, 0.0f64); nm];
        let mut fills = vec![CellFill::default(); nm];
        for c in 0..self.grid.num_cells() {
            let i = self.grid.cell_multi(c);
            let centre = self.grid.cell_centre(i.map(|x| x as isize));
            acc.iter_mut().for_each(|a| *a = (0, 0.0, 0.0));
            for s in 0..total {
                let mut r = s;
                let x: [f64; D] = std::array::from_fn(|d| {
                    let k = r % samples;
                    r /= samples;
                    centre[d] + h[d] * ((k as f64 + 0.5) / samples as f64 - 0.5)
                });
                let (k, rho, e) = f(x);
                if k >= nm {
                    return Err(HydroError::SizeMismatch { what: "material index", expected: nm, got: k });
                }
                acc[k].0 += 1;
                acc[k].1 += rho;
                acc[k].2 += rho * e;
            }
            for k in 0..nm {
                let (n, rho_sum, rho_e) = acc[k];
                fills[k] = if n == 0 {
                    CellFill::default()
                } else {
                    CellFill {
                        fraction: n as f64 / total as f64,
                        density: rho_sum / n as f64,
                        energy: if rho_sum > 0.0 { rho_e / rho_sum } else { 0.0 },
                    }
                };
            }
            self.set_cell(c, &fills)?;
        }
        self.reset()
    }

    fn set_cell(&mut self, c: usize, fills: &[CellFill]) -> Result<(), HydroError> {
        let i = pad(self.grid.cell_multi(c));
        let bad = |k: usize, what: &str, f: &CellFill| HydroError::InvalidState {
            time: 0.0,
            cell: i,
            material: k,
            what: what.into(),
            volume: f.fraction,
            mass: f.density,
            energy: f.energy,
        };
        let sum: f64 = fills.iter().map(|f| f.fraction).sum();
        if !((sum - 1.0).abs() <= 1e-9) {
            return Err(bad(0, &format!("volume fractions sum to {sum}, not 1"), &fills[0]));
        }
        let v = self.work.eulerian_volume[c];
        for (k, f) in fills.iter().enumerate() {
            if !(f.fraction >= 0.0 && f.fraction <= 1.0) {
                return Err(bad(k, "volume fraction outside [0, 1]", f));
            }
            let m = &mut self.materials[k];
            let void = self.phases[k].is_void();
            if f.fraction > 0.0 && !void && !(f.density > 0.0 && f.density.is_finite() && f.energy.is_finite()) {
                return Err(bad(k, "density must be > 0 and finite, energy finite", f));
            }
            m.volume[c] = v * f.fraction / sum;
            m.mass[c] = if void { 0.0 } else { m.volume[c] * f.density };
            m.energy[c] = if void || f.fraction == 0.0 { 0.0 } else { f.energy };
            m.stress[c] = [0.0; 6];
            m.plastic_strain[c] = 0.0;
            m.damage[c] = 0.0;
            m.bulking[c] = 0.0;
        }
        Ok(())
    }

    /// Sets the node velocities from `f(node position)` (m/s); the boundary
    /// conditions are applied on top.
    pub fn set_velocity(&mut self, mut f: impl FnMut([f64; D]) -> [f64; D]) -> Result<(), HydroError> {
        for p in 0..self.grid.num_nodes() {
            let u = f(self.grid.node_position(self.grid.node_multi(p)));
            if u.iter().any(|x| !x.is_finite()) {
                return Err(HydroError::invalid("initial velocity", f64::NAN, "finite"));
            }
            self.velocity[p] = u;
        }
        super::lagrange::apply_velocity_conditions(&self.grid, &self.boundaries, &mut self.velocity);
        self.reset()
    }

    fn reset(&mut self) -> Result<(), HydroError> {
        self.time = 0.0;
        self.dt_prev = None;
        self.stats = HydroStats { mass_outflow: vec![0.0; self.phases.len()], ..Default::default() };
        self.evaluate()?;
        self.initial = Some(self.totals());
        Ok(())
    }

    /// One step, not beyond `t_end`; returns the step taken (s).
    pub fn step(&mut self, t_end: f64) -> Result<f64, HydroError> {
        if !t_end.is_finite() || t_end <= self.time {
            return Err(HydroError::invalid("t_end", t_end, "finite and after the current time"));
        }
        let start = Instant::now();
        self.volume_rates();
        let (dt, limit, cell) = self.stable_step(t_end);
        if !(dt >= self.params.min_dt && dt > 0.0) {
            return Err(HydroError::StepCollapsed {
                time: self.time,
                dt,
                min: self.params.min_dt,
                limit,
                cell: pad(cell),
            });
        }
        self.viscosity();
        self.predict(dt)?;
        self.accelerate(dt);
        self.advance_energy(dt)?;
        self.remap()?;
        self.cleanup();
        self.time = if limit == StepLimit::EndTime && (t_end - self.time - dt).abs() <= 1e-12 * t_end.abs() {
            t_end
        } else {
            self.time + dt
        };
        self.dt_prev = Some(dt);
        self.evaluate()?;
        self.advance_tracers(dt);
        self.stats.record(dt, limit, self.grid.num_cells());
        self.stats.wall_seconds += start.elapsed().as_secs_f64();
        Ok(dt)
    }

    /// Steps until `t_end`.
    pub fn run_to(&mut self, t_end: f64) -> Result<(), HydroError> {
        check_end_time(t_end)?;
        while self.time < t_end {
            self.step(t_end)?;
        }
        Ok(())
    }

    /// Steps until `t_end` with a progress bar on standard error.
    pub fn run_to_with_progress(&mut self, t_end: f64) -> Result<(), HydroError> {
        check_end_time(t_end)?;
        let bar = indicatif::ProgressBar::new(1000);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {percent:>3}% t = {msg} [{elapsed_precise} < {eta_precise}]",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        let t0 = self.time;
        while self.time < t_end {
            self.step(t_end)?;
            bar.set_position((1000.0 * (self.time - t0) / (t_end - t0)) as u64);
            bar.set_message(format!("{:.4e} s", self.time));
        }
        bar.finish();
        Ok(())
    }

    /// Simulation time (s).
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The grid.
    pub fn grid(&self) -> &HydroGrid<D> {
        &self.grid
    }
    /// The materials.
    pub fn phases(&self) -> &[Phase] {
        &self.phases
    }
    /// The parameters.
    pub fn params(&self) -> &HydroParams {
        &self.params
    }
    /// The per-cell fields of material `k`.
    pub fn material(&self, k: usize) -> &MaterialCells {
        &self.materials[k]
    }
    /// Node velocities (m/s).
    pub fn velocity(&self) -> &[[f64; D]] {
        &self.velocity
    }
    /// Cell pressures $\sum_k f_k p_k$ (Pa).
    pub fn pressure(&self) -> &[f64] {
        &self.work.pressure
    }
    /// Volume fraction of material `k` in cell `c`.
    pub fn volume_fraction(&self, k: usize, c: usize) -> f64 {
        self.materials[k].volume[c] / self.work.eulerian_volume[c]
    }
    /// Cell density (all materials' mass over the cell volume).
    pub fn density(&self, c: usize) -> f64 {
        self.materials.iter().map(|m| m.mass[c]).sum::<f64>() / self.work.eulerian_volume[c]
    }
    /// Cell-centred velocity (mean of the cell's nodes).
    pub fn cell_velocity(&self, c: usize) -> [f64; D] {
        let i = self.grid.cell_multi(c);
        let mut u = [0.0; D];
        for bits in 0..(1usize << D) {
            let p = self.grid.node_index(std::array::from_fn(|d| i[d] + ((bits >> d) & 1)));
            for d in 0..D {
                u[d] += self.velocity[p][d] / (1usize << D) as f64;
            }
        }
        u
    }
    /// Mass-weighted temperature of the cell's materials whose EOS defines one (K).
    pub fn temperature(&self, c: usize) -> Result<Option<f64>, HydroError> {
        let (mut mt, mut m) = (0.0, 0.0);
        for (k, ph) in self.phases.iter().enumerate() {
            let mat = &self.materials[k];
            if mat.mass[c] > 0.0 && mat.volume[c] > 0.0 {
                let t = ph
                    .temperature(mat.density(c), mat.energy[c])
                    .map_err(|source| self.material_error(c, k, source))?;
                if let Some(t) = t {
                    mt += mat.mass[c] * t;
                    m += mat.mass[c];
                }
            }
        }
        Ok(if m > 0.0 { Some(mt / m) } else { None })
    }
    /// Statistics of the run so far.
    pub fn stats(&self) -> &HydroStats {
        &self.stats
    }
    /// The totals when the state was last set.
    pub fn initial_totals(&self) -> Totals {
        self.initial.clone().unwrap_or_default()
    }

    /// Node mass from the adjacent cells' corner shares (interior cells only).
    pub(super) fn node_mass_of(&self, p: usize) -> f64 {
        let n = self.grid.node_multi(p);
        let cells = self.grid.cells();
        let mut m = 0.0;
        'corners: for b in 0..(1usize << D) {
            let mut c = 0;
            for d in 0..D {
                let i = n[d] as isize - 1 + ((b >> d) & 1) as isize;
                if i < 0 || i >= cells[d] as isize {
                    continue 'corners;
                }
                c += i as usize * self.grid.cell_stride(d);
            }
            m += self.materials.iter().map(|mat| mat.mass[c]).sum::<f64>();
        }
        m / (1usize << D) as f64
    }

    /// Mass per material, momentum, internal and kinetic energy.
    pub fn totals(&self) -> Totals {
        let mass = self.materials.iter().map(|m| m.mass.iter().sum()).collect();
        let internal_energy =
            self.materials.iter().map(|m| m.mass.iter().zip(&m.energy).map(|(a, b)| a * b).sum::<f64>()).sum();
        let mut momentum = vec![0.0; D];
        let mut kinetic_energy = 0.0;
        for p in 0..self.grid.num_nodes() {
            let mp = self.node_mass_of(p);
            let u = self.velocity[p];
            for d in 0..D {
                momentum[d] += mp * u[d];
            }
            kinetic_energy += 0.5 * mp * u.iter().map(|x| x * x).sum::<f64>();
        }
        Totals { mass, momentum, internal_energy, kinetic_energy }
    }
}

/// A finite end time, or an error naming it.
fn check_end_time(t_end: f64) -> Result<(), HydroError> {
    if t_end.is_finite() { Ok(()) } else { Err(HydroError::invalid("t_end", t_end, "finite")) }
}

/// Number of faces normal to `d`.
pub(super) fn face_count<const D: usize>(grid: &HydroGrid<D>, d: usize) -> usize {
    (0..D).map(|e| grid.cells()[e] + usize::from(e == d)).product()
}
