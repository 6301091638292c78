//! VTK output of a DG solution (feature `vtk`).

use super::DgSpace;
use crate::io::vtk::{PointField, VtkError, write_vtu};
use std::path::Path;

impl<const D: usize> DgSpace<D> {
    /// Writes the solution `u` to the `.vtu` file `path`: one scalar array per
    /// variable, named by `names` (for a conservation law,
    /// [`crate::equations::ConservationLaw::variable_names`]), plus
    /// the `extra` fields (derived quantities such as pressure or Mach number),
    /// on every element's linear sub-cells (see [`crate::io::vtk`]). At degree 0
    /// each element is one cell (line, quad or hexahedron on its vertices)
    /// carrying its value at every corner, so ParaView shows the cells. On
    /// Gauss–Legendre nodes every field is interpolated to the element's
    /// Gauss–Lobatto points first, so the sub-cells reach the faces.
    pub fn write_vtu<const NV: usize>(
        &self,
        path: &Path,
        names: &[&str],
        u: &[[f64; NV]],
        extra: &[PointField],
    ) -> Result<(), VtkError> {
        if u.len() != self.n_nodes() {
            return Err(VtkError::Invalid {
                field: "u",
                reason: format!("{} states for {} nodes", u.len(), self.n_nodes()),
            });
        }
        if names.len() != NV {
            return Err(VtkError::Invalid {
                field: "names",
                reason: format!("{} names for {NV} variables", names.len()),
            });
        }
        let columns: Vec<Vec<f64>> = (0..NV).map(|k| u.iter().map(|s| s[k]).collect()).collect();
        let mut fields: Vec<PointField> =
            names.iter().zip(&columns).map(|(name, values)| PointField { name, components: 1, values }).collect();
        fields.extend_from_slice(extra);
        // Fields of `nodes` values of their components each, or an error naming the first that is not.
        let sized = |fields: &[PointField], nodes: usize| match fields
            .iter()
            .find(|f| f.values.len() != nodes * f.components)
        {
            Some(f) => Err(VtkError::Invalid {
                field: "extra",
                reason: format!(
                    "`{}` has {} values for {nodes} nodes of {} components",
                    f.name,
                    f.values.len(),
                    f.components
                ),
            }),
            None => Ok(()),
        };
        if self.ops.n() == 1 {
            // Degree 0: every value repeated at the element's 2^D corners.
            sized(&fields, self.n_elements)?;
            let m = 1 << D;
            let spread: Vec<Vec<f64>> = fields
                .iter()
                .map(|f| {
                    (0..self.n_elements)
                        .flat_map(|e| (0..m).flat_map(move |_| (0..f.components).map(move |c| (e, c))))
                        .map(|(e, c)| f.values[e * f.components + c])
                        .collect()
                })
                .collect();
            let cells: Vec<PointField> = fields
                .iter()
                .zip(&spread)
                .map(|(f, values)| PointField { name: f.name, components: f.components, values })
                .collect();
            return write_vtu(path, &self.geometry.corners, 2, &cells);
        }
        if self.traced {
            // Gauss-Legendre: the sub-cells on the Gauss-Lobatto points of
            // each element, so the elements tile the domain without gaps.
            sized(&fields, self.n_nodes())?;
            let closed: Vec<Vec<f64>> = fields.iter().map(|f| self.on_closed_points(f.values, f.components)).collect();
            let fields: Vec<PointField> = fields
                .iter()
                .zip(&closed)
                .map(|(f, values)| PointField { name: f.name, components: f.components, values })
                .collect();
            return write_vtu(path, &self.closed_point_coordinates(), self.ops.n(), &fields);
        }
        write_vtu(path, self.node_coordinates(), self.ops.n(), &fields)
    }
}
