//! VTK XML output that ParaView (and any VTK reader) opens: nodal fields on
//! tensor-product elements as an unstructured grid (`.vtu`), and time series
//! as a ParaView collection (`.pvd`).
//!
//! Each element of degree $N \ge 1$ is written as its $N^D$ linear sub-cells
//! between neighbouring Gauss–Lobatto nodes (VTK `Line`, `Quad`,
//! `Hexahedron`), ordered so that every sub-cell has the orientation of the
//! element (positive area or volume on a valid mesh). Nodes on shared faces
//! are not merged: each element keeps its own nodes, as the DG solution is
//! discontinuous there. [`write_vtu`] writes a point set with one node per
//! element (`n = 1`) as `Vertex` cells; `Dg::write_vtu` writes a degree-0
//! solution instead as one cell per element on the element's vertices (from
//! [`crate::mesh::MeshGeometry::corners`]), each corner carrying the element's
//! value. A cell array `element` gives each sub-cell's element index.
//!
//! Written through the [`vtkio`](https://docs.rs/vtkio) crate (binary
//! base64-encoded arrays, little-endian); VTK file formats: Kitware, *The VTK
//! User's Guide*, 11th ed., ch. 19 "VTK File Formats".

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use thiserror::Error;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataArray, DataSet, UnstructuredGridPiece, Version,
    VertexNumbers, Vtk,
};

/// Errors of the VTK writers.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum VtkError {
    /// An argument is inconsistent (wrong length, empty name, ...).
    #[error("invalid VTK output `{field}`: {reason}")]
    Invalid {
        /// The argument.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The file could not be written.
    #[error("writing {path}: {reason}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        reason: String,
    },
}

/// A field given at every node: `values[node * components + c]`.
#[derive(Clone, Copy, Debug)]
pub struct PointField<'a> {
    /// Array name, as ParaView shows it.
    pub name: &'a str,
    /// Components per node (1 for a scalar, 3 for a vector).
    pub components: usize,
    /// The values, node-major.
    pub values: &'a [f64],
}

fn invalid(field: &'static str, reason: String) -> VtkError {
    VtkError::Invalid { field, reason }
}

/// Writes nodal fields on tensor-product elements to the `.vtu` file `path`.
///
/// `x` holds the node coordinates element by element, `n` nodes per direction
/// in tensor order ($i = i_0 + n i_1 + n^2 i_2$), so `x.len()` is a multiple
/// of $n^D$. Every field has `x.len() * components` values.
pub fn write_vtu<const D: usize>(path: &Path, x: &[[f64; D]], n: usize, fields: &[PointField]) -> Result<(), VtkError> {
    if path.extension().and_then(|e| e.to_str()) != Some("vtu") {
        return Err(invalid("path", format!("{} does not end in .vtu", path.display())));
    }
    let (cells, types, element) = sub_cells::<D>(x.len(), n)?;
    let mut names: Vec<&str> = Vec::new();
    let mut point = Vec::with_capacity(fields.len());
    for f in fields {
        if f.name.is_empty() || names.contains(&f.name) {
            return Err(invalid("fields", format!("field names must be non-empty and distinct; got {:?}", f.name)));
        }
        if f.components == 0 || f.values.len() != x.len() * f.components {
            return Err(invalid(
                "fields",
                format!(
                    "`{}` has {} values for {} nodes × {} components",
                    f.name,
                    f.values.len(),
                    x.len(),
                    f.components
                ),
            ));
        }
        names.push(f.name);
        point.push(Attribute::DataArray(DataArray::scalars(f.name, f.components as u32).with_data(f.values.to_vec())));
    }
    let points: Vec<f64> =
        x.iter().flat_map(|p| std::array::from_fn::<f64, 3, _>(|c| if c < D { p[c] } else { 0.0 })).collect();
    let n_cells = types.len();
    let offsets: Vec<u64> = (1..=n_cells as u64).map(|k| k * (cells.len() / n_cells.max(1)) as u64).collect();
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: points.into(),
            cells: Cells { cell_verts: VertexNumbers::XML { connectivity: cells, offsets }, types },
            data: Attributes {
                point,
                cell: vec![Attribute::DataArray(DataArray::scalars("element", 1).with_data(element))],
            },
        }),
    };
    vtk.export(path).map_err(|e| VtkError::Write { path: path.to_path_buf(), reason: e.to_string() })
}

/// Connectivity, cell types and element index of sub-cells.
type SubCells = (Vec<u64>, Vec<CellType>, Vec<u32>);

/// The sub-cells of `n_nodes / n^D` elements with `n` nodes per direction.
fn sub_cells<const D: usize>(n_nodes: usize, n: usize) -> Result<SubCells, VtkError> {
    if !(1..=3).contains(&D) {
        return Err(invalid("D", format!("dimension {D} is not 1, 2 or 3")));
    }
    if n == 0 {
        return Err(invalid("n", "there must be at least one node per direction".into()));
    }
    let nn = n.pow(D as u32);
    if !n_nodes.is_multiple_of(nn) || n_nodes == 0 {
        return Err(invalid("x", format!("{n_nodes} nodes is not a positive multiple of {n}^{D}")));
    }
    let n_elements = n_nodes / nn;
    if n == 1 {
        return Ok(((0..n_nodes as u64).collect(), vec![CellType::Vertex; n_nodes], (0..n_elements as u32).collect()));
    }
    let m = n - 1;
    let per = m.pow(D as u32);
    let (kind, corners) = match D {
        1 => (CellType::Line, 2),
        2 => (CellType::Quad, 4),
        _ => (CellType::Hexahedron, 8),
    };
    // Corner offsets (i0, i1, i2) of a sub-cell in VTK's order (counter-clockwise
    // base, then the top face above it).
    const ORDER: [[usize; 3]; 8] =
        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];
    let order = &ORDER[..corners];
    let mut conn = Vec::with_capacity(n_elements * per * corners);
    let mut element = Vec::with_capacity(n_elements * per);
    let (m1, m2) = (if D > 1 { m } else { 1 }, if D > 2 { m } else { 1 });
    for e in 0..n_elements {
        for k in 0..m2 {
            for j in 0..m1 {
                for i in 0..m {
                    for o in order {
                        conn.push((e * nn + (i + o[0]) + n * ((j + o[1]) + n * (k + o[2]))) as u64);
                    }
                    element.push(e as u32);
                }
            }
        }
    }
    Ok((conn, vec![kind; n_elements * per], element))
}

/// A ParaView time series (`.pvd`): one `.vtu` file per output time.
///
/// The collection is rewritten after every [`PvdSeries::add`], so a run that
/// is killed leaves a valid series of what it wrote.
#[derive(Clone, Debug)]
pub struct PvdSeries {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl PvdSeries {
    /// A series written to `path` (extension `.pvd`).
    pub fn new(path: impl Into<PathBuf>) -> Result<Self, VtkError> {
        let path = path.into();
        if path.extension().and_then(|e| e.to_str()) != Some("pvd") {
            return Err(invalid("path", format!("{} does not end in .pvd", path.display())));
        }
        Ok(Self { path, entries: Vec::new() })
    }

    /// The output times and files so far.
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// Adds the file `vtu` (written already, in the directory of the
    /// collection or below it) at time `time` (s) and rewrites the collection.
    pub fn add(&mut self, time: f64, vtu: &Path) -> Result<(), VtkError> {
        if !time.is_finite() || self.entries.last().is_some_and(|(t, _)| time < *t) {
            return Err(invalid("time", format!("{time} is not finite or goes back in time")));
        }
        let dir = self.path.parent().unwrap_or(Path::new(""));
        let rel = vtu.strip_prefix(dir).unwrap_or(vtu);
        let name = rel.to_str().ok_or_else(|| invalid("vtu", format!("{} is not valid UTF-8", vtu.display())))?;
        if name.contains(['"', '<', '&']) {
            return Err(invalid("vtu", format!("{name} contains a character XML would need escaped")));
        }
        self.entries.push((time, name.to_string()));
        let mut xml =
            String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n");
        for (t, f) in &self.entries {
            let _ = writeln!(xml, "    <DataSet timestep=\"{t:e}\" part=\"0\" file=\"{f}\"/>");
        }
        xml.push_str("  </Collection>\n</VTKFile>\n");
        std::fs::write(&self.path, xml).map_err(|e| VtkError::Write { path: self.path.clone(), reason: e.to_string() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sub_cells_cover_every_element_in_vtk_order() {
        // One 2-D element with 3 nodes per direction: 4 quads, the first (0, 1, 4, 3).
        let (conn, types, element) = sub_cells::<2>(9, 3).unwrap();
        assert_eq!((types.len(), conn.len(), element), (4, 16, vec![0; 4]));
        assert_eq!(&conn[..4], &[0, 1, 4, 3]);
        // Two 3-D elements with 2 nodes per direction: one hexahedron each, the second offset by 8.
        let (conn, types, element) = sub_cells::<3>(16, 2).unwrap();
        assert_eq!((types, element), (vec![CellType::Hexahedron; 2], vec![0, 1]));
        assert_eq!(&conn[8..], &[8, 9, 11, 10, 12, 13, 15, 14]);
        // Degree 0: vertices.
        assert_eq!(sub_cells::<2>(5, 1).unwrap().1, vec![CellType::Vertex; 5]);
        assert!(sub_cells::<2>(10, 3).is_err());
        assert!(sub_cells::<2>(0, 3).is_err());
        assert!(sub_cells::<1>(4, 0).is_err());
    }
}
