//! VTK output (feature `vtk`) and checkpoints of a hydrocode run.
//!
//! **VTK**: every cell is one line/quad/hexahedron on its corners, cell
//! quantities repeated at its corners (so ParaView shows them cell by cell)
//! and the node velocity at each corner: per material `fraction <name>` and
//! `density <name>` (and, with strength, `equivalent stress <name>` (von
//! Mises, Pa), `plastic strain <name>` and `damage <name>`), then `density`, `pressure`, `temperature` (mass-weighted
//! over the materials whose EOS defines one, 0 where none does) and
//! `velocity`. Materials are numbered in the names when two share one.
//!
//! **Checkpoints** ([`crate::io::checkpoint`]): the time, the last step, the
//! step count (it sets the sweep order), the node velocities, every
//! material's fields and the run's outflow and energy-fix accounts; a run
//! resumed from one continues bit for bit. The fingerprint covers the grid,
//! the materials' names and the parameters.

use super::Hydro;
use crate::io::checkpoint::{Checkpoint, FNV_OFFSET, fnv1a};
use std::path::Path;

/// Values per cell and material in a checkpoint: volume, mass, energy, 6 stresses, plastic strain, damage.
const PER_MATERIAL: usize = 12;

impl<const D: usize> Hydro<D> {
    /// Fingerprint of the discretisation: grid, geometry, materials, tensile limits and parameters.
    pub fn fingerprint(&self) -> u64 {
        let mut h = FNV_OFFSET;
        for v in self.grid.cells() {
            h = fnv1a(h, &(v as u64).to_le_bytes());
        }
        for x in self.grid.lower().iter().chain(self.grid.upper().iter()) {
            h = fnv1a(h, &x.to_le_bytes());
        }
        h = fnv1a(h, format!("{:?}", self.grid.geometry()).as_bytes());
        for p in &self.phases {
            h = fnv1a(h, p.name().as_bytes());
        }
        for l in &self.tensile_limits {
            h = fnv1a(h, &l.unwrap_or(-1.0).to_le_bytes());
        }
        fnv1a(h, serde_json::to_string(&self.params).unwrap_or_default().as_bytes())
    }

    /// The state as a checkpoint labelled `label`.
    pub fn checkpoint(&self, label: &str) -> Checkpoint {
        let mut v = vec![self.time, self.dt_prev.unwrap_or(-1.0), self.stats.steps as f64];
        v.extend(self.velocity.iter().flatten());
        for m in &self.materials {
            for c in 0..self.grid.num_cells() {
                v.extend([m.volume[c], m.mass[c], m.energy[c]]);
                v.extend(m.stress[c]);
                v.extend([m.plastic_strain[c], m.damage[c], m.bulking[c]]);
            }
        }
        v.extend(&self.stats.mass_outflow);
        v.extend([
            self.stats.energy_fix_withheld,
            self.stats.cleanups as f64,
            self.stats.void_closure_energy,
            self.stats.absorbed_energy,
            self.stats.trace_failures as f64,
        ]);
        Checkpoint {
            label: label.into(),
            time: self.time,
            step: self.stats.steps,
            fingerprint: self.fingerprint(),
            components: 1,
            values: v,
        }
    }

    fn checkpoint_len(&self) -> usize {
        let nm = self.phases.len();
        3 + D * self.grid.num_nodes() + nm * PER_MATERIAL * self.grid.num_cells() + nm + 5
    }

    /// Writes a checkpoint to `path` (atomically).
    pub fn write_checkpoint(&self, path: &Path, label: &str) -> Result<(), crate::Error> {
        Ok(self.checkpoint(label).write(path)?)
    }

    /// Continues from the checkpoint at `path`, written by a run with the
    /// same grid, materials and parameters (fingerprint and size are
    /// checked). The reference totals stay those of this run's last fill, so
    /// fill the run as the original was filled before resuming.
    pub fn resume(&mut self, path: &Path) -> Result<(), crate::Error> {
        let cp = Checkpoint::read(path)?;
        cp.expect(self.fingerprint(), 1, self.checkpoint_len())?;
        let v = &cp.values;
        let mut at = 3;
        for u in self.velocity.iter_mut() {
            u.copy_from_slice(&v[at..at + D]);
            at += D;
        }
        let nc = self.grid.num_cells();
        for m in &mut self.materials {
            for c in 0..nc {
                let s = &v[at..at + PER_MATERIAL];
                m.volume[c] = s[0];
                m.mass[c] = s[1];
                m.energy[c] = s[2];
                m.stress[c].copy_from_slice(&s[3..9]);
                m.plastic_strain[c] = s[9];
                m.damage[c] = s[10];
                m.bulking[c] = s[11];
                at += PER_MATERIAL;
            }
        }
        let nm = self.phases.len();
        self.stats.mass_outflow.copy_from_slice(&v[at..at + nm]);
        self.stats.energy_fix_withheld = v[at + nm];
        self.stats.cleanups = v[at + nm + 1] as u64;
        self.stats.void_closure_energy = v[at + nm + 2];
        self.stats.absorbed_energy = v[at + nm + 3];
        self.stats.trace_failures = v[at + nm + 4] as u64;
        self.time = v[0];
        self.dt_prev = (v[1] > 0.0).then_some(v[1]);
        self.stats.steps = v[2] as u64;
        self.evaluate()?;
        Ok(())
    }

    /// Writes the fields to the `.vtu` file `path` (see the module docs).
    #[cfg(feature = "vtk")]
    pub fn write_vtu(&self, path: &Path) -> Result<(), crate::Error> {
        use crate::io::vtk::{PointField, write_vtu};
        let corners = 1usize << D;
        let nc = self.grid.num_cells();
        let mut x = Vec::with_capacity(nc * corners);
        let mut corner_nodes = Vec::with_capacity(nc * corners);
        for c in 0..nc {
            let i = self.grid.cell_multi(c);
            for b in 0..corners {
                let n = std::array::from_fn(|e| i[e] + ((b >> e) & 1));
                x.push(self.grid.node_position(n));
                corner_nodes.push(self.grid.node_index(n));
            }
        }
        let spread = |f: &dyn Fn(usize) -> f64| -> Vec<f64> {
            (0..nc).flat_map(|c| std::iter::repeat_n(f(c), corners)).collect()
        };
        let mut names = Vec::new();
        let mut columns = Vec::new();
        for (k, p) in self.phases.iter().enumerate() {
            let dup = self.phases.iter().filter(|q| q.name() == p.name()).count() > 1;
            let name = if dup { format!("{} {k}", p.name()) } else { p.name().to_string() };
            names.push(format!("fraction {name}"));
            columns.push(spread(&|c| self.volume_fraction(k, c)));
            names.push(format!("density {name}"));
            columns.push(spread(&|c| self.materials[k].density(c)));
            if p.has_strength() {
                let m = &self.materials[k];
                names.push(format!("equivalent stress {name}"));
                columns.push(spread(&|c| {
                    let s = &m.stress[c];
                    let ss = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
                    (1.5 * ss).sqrt()
                }));
                names.push(format!("plastic strain {name}"));
                columns.push(spread(&|c| m.plastic_strain[c]));
                names.push(format!("damage {name}"));
                columns.push(spread(&|c| m.damage[c]));
                names.push(format!("bulking pressure {name}"));
                columns.push(spread(&|c| m.bulking[c]));
            }
        }
        names.push("density".into());
        columns.push(spread(&|c| self.density(c)));
        names.push("pressure".into());
        columns.push(spread(&|c| self.work.pressure[c]));
        let mut temperature = Vec::with_capacity(nc);
        for c in 0..nc {
            temperature.push(self.temperature(c)?.unwrap_or(0.0));
        }
        names.push("temperature".into());
        columns.push(spread(&|c| temperature[c]));
        let velocity: Vec<f64> = corner_nodes.iter().flat_map(|&p| self.velocity[p]).collect();
        let mut fields: Vec<PointField> =
            names.iter().zip(&columns).map(|(name, values)| PointField { name, components: 1, values }).collect();
        fields.push(PointField { name: "velocity", components: D, values: &velocity });
        write_vtu(path, &x, 2, &fields)?;
        Ok(())
    }
}
