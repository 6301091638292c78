//! The fixed Cartesian grid of the hydrocode: cells, nodes, geometry.
//!
//! Cells are boxes $h_0\times\dots\times h_{D-1}$; nodes are their corners.
//! Everything the Lagrangian step and the remap need from the geometry is a
//! **face node weight** $w$: for a face normal to direction $d$, the volume
//! swept per unit time when its nodes move with velocities $u_p$ is
//! $\sum_p w_p\,u_{p,d}$ (the face's bilinear velocity integrated over it).
//! The corner vectors of the compatible scheme are the same weights,
//! $\partial V_z/\partial x_{p,d} = \pm w_p$ (+ on the cell's high face in $d$),
//! so the Lagrangian volume change and the remap's face volume fluxes agree
//! exactly.
//!
//! * **Planar** (any $D$): $w = A_f/2^{D-1}$ with $A_f = \prod_{e\ne d} h_e$,
//!   $V = \prod_d h_d$.
//! * **Axisymmetric** ($D = 2$, coordinate 0 is the radius $r \ge 0$,
//!   coordinate 1 the axis $z$; volumes and areas per radian): $V = \bar r\,h_r h_z$
//!   with $\bar r$ the cell-centre radius (exactly $\int r\,dr\,dz$); on an
//!   $r$-face at radius $r_f$, $w = r_f h_z/2$ per node; on a $z$-face spanning
//!   $[r_0, r_1]$, $w = h_r(2r_0 + r_1)/6$ at the node at $r_0$ and
//!   $h_r(r_0 + 2r_1)/6$ at $r_1$ ($\int r\,\phi_p\,dr$ for the linear hat
//!   $\phi_p$). This is the control-volume ("true volume") form of Caramana &
//!   Whalen (JCP 141 (1998) 174): it conserves axial momentum and total energy.

use super::HydroError;

/// The geometry of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Geometry {
    /// Planar (Cartesian) in every dimension.
    Planar,
    /// Axisymmetric $r$–$z$ (2-D only): coordinate 0 is the radius ($\ge 0$), 1 the axis.
    Axisymmetric,
}

/// A fixed Cartesian grid of `cells[d]` boxes per direction on `[lower, upper]`.
#[derive(Clone, PartialEq)]
pub struct HydroGrid<const D: usize> {
    lower: [f64; D],
    upper: [f64; D],
    cells: [usize; D],
    h: [f64; D],
    geometry: Geometry,
    cell_stride: [usize; D],
    node_stride: [usize; D],
    /// Multi-indices of the cells and nodes (the hot loops look them up instead of dividing).
    cell_table: Vec<[usize; D]>,
    node_table: Vec<[usize; D]>,
    /// Face node weights per direction, indexed `(i_0 + 1) 2^D + bits` (i_0 = -1 ..= n_0).
    weights: Vec<Vec<f64>>,
    /// Multi-indices of the faces normal to each direction.
    face_table: Vec<Vec<[usize; D]>>,
}

impl<const D: usize> std::fmt::Debug for HydroGrid<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HydroGrid")
            .field("lower", &self.lower)
            .field("upper", &self.upper)
            .field("cells", &self.cells)
            .field("geometry", &self.geometry)
            .finish()
    }
}

impl<const D: usize> HydroGrid<D> {
    /// A grid on the box `[lower, upper]` with `cells[d] >= 1` cells per
    /// direction. Axisymmetric geometry needs `D = 2` and `lower[0] >= 0`.
    pub fn new(lower: [f64; D], upper: [f64; D], cells: [usize; D], geometry: Geometry) -> Result<Self, HydroError> {
        if !(1..=3).contains(&D) {
            return Err(HydroError::invalid("D", D as f64, "1, 2 or 3"));
        }
        for d in 0..D {
            if !lower[d].is_finite() || !upper[d].is_finite() || !(upper[d] > lower[d]) {
                return Err(HydroError::invalid(
                    "upper - lower",
                    upper[d] - lower[d],
                    "> 0 and finite in every direction",
                ));
            }
            if cells[d] == 0 {
                return Err(HydroError::invalid("cells", 0.0, ">= 1 in every direction"));
            }
        }
        if geometry == Geometry::Axisymmetric {
            if D != 2 {
                return Err(HydroError::invalid("D", D as f64, "2 for axisymmetric geometry"));
            }
            if !(lower[0] >= 0.0) {
                return Err(HydroError::invalid("lower radius", lower[0], ">= 0 (axisymmetric: coordinate 0 is r)"));
            }
        }
        let h = std::array::from_fn(|d| (upper[d] - lower[d]) / cells[d] as f64);
        let mut cell_stride = [1; D];
        let mut node_stride = [1; D];
        for d in 1..D {
            cell_stride[d] = cell_stride[d - 1] * cells[d - 1];
            node_stride[d] = node_stride[d - 1] * (cells[d - 1] + 1);
        }
        let mut grid = Self {
            lower,
            upper,
            cells,
            h,
            geometry,
            cell_stride,
            node_stride,
            cell_table: Vec::new(),
            node_table: Vec::new(),
            weights: Vec::new(),
            face_table: Vec::new(),
        };
        let nodes: [usize; D] = std::array::from_fn(|d| cells[d] + 1);
        grid.cell_table =
            (0..grid.num_cells()).map(|c| std::array::from_fn(|d| (c / cell_stride[d]) % cells[d])).collect();
        grid.node_table =
            (0..grid.num_nodes()).map(|p| std::array::from_fn(|d| (p / node_stride[d]) % nodes[d])).collect();
        grid.weights = (0..D)
            .map(|d| {
                let mut w = Vec::with_capacity((cells[0] + 2) << D);
                for i0 in -1..=cells[0] as isize {
                    for bits in 0..(1usize << D) {
                        let mut i = [0isize; D];
                        i[0] = i0;
                        w.push(grid.compute_weight(i, d, bits));
                    }
                }
                w
            })
            .collect();
        grid.face_table = (0..D)
            .map(|d| {
                let dims: [usize; D] = std::array::from_fn(|e| cells[e] + usize::from(e == d));
                let count: usize = dims.iter().product();
                (0..count)
                    .map(|f| {
                        let mut r = f;
                        std::array::from_fn(|e| {
                            let j = r % dims[e];
                            r /= dims[e];
                            j
                        })
                    })
                    .collect()
            })
            .collect();
        Ok(grid)
    }

    /// Multi-index of face `f` normal to `d` (`j_d` in `0..=n_d`, cell indices elsewhere).
    #[inline]
    pub fn face_multi(&self, d: usize, f: usize) -> [usize; D] {
        self.face_table[d][f]
    }

    /// Number of faces normal to `d`.
    pub fn num_faces(&self, d: usize) -> usize {
        self.face_table[d].len()
    }

    /// Lower corner of the box.
    pub fn lower(&self) -> [f64; D] {
        self.lower
    }
    /// Upper corner of the box.
    pub fn upper(&self) -> [f64; D] {
        self.upper
    }
    /// Cells per direction.
    pub fn cells(&self) -> [usize; D] {
        self.cells
    }
    /// Cell sizes.
    pub fn spacing(&self) -> [f64; D] {
        self.h
    }
    /// The geometry.
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }
    /// Number of cells.
    pub fn num_cells(&self) -> usize {
        self.cells.iter().product()
    }
    /// Number of nodes.
    pub fn num_nodes(&self) -> usize {
        self.cells.iter().map(|n| n + 1).product()
    }
    /// Linear index of cell `i`.
    pub fn cell_index(&self, i: [usize; D]) -> usize {
        (0..D).map(|d| i[d] * self.cell_stride[d]).sum()
    }
    /// Multi-index of cell `c`.
    #[inline]
    pub fn cell_multi(&self, c: usize) -> [usize; D] {
        self.cell_table[c]
    }
    /// Linear index of node `i`.
    pub fn node_index(&self, i: [usize; D]) -> usize {
        (0..D).map(|d| i[d] * self.node_stride[d]).sum()
    }
    /// Multi-index of node `p`.
    #[inline]
    pub fn node_multi(&self, p: usize) -> [usize; D] {
        self.node_table[p]
    }
    /// Stride between neighbouring cells in direction `d`.
    pub fn cell_stride(&self, d: usize) -> usize {
        self.cell_stride[d]
    }
    /// Stride between neighbouring nodes in direction `d`.
    pub fn node_stride(&self, d: usize) -> usize {
        self.node_stride[d]
    }
    /// Centre of cell `i` (indices may lie one outside the grid: ghost cells).
    pub fn cell_centre(&self, i: [isize; D]) -> [f64; D] {
        std::array::from_fn(|d| self.lower[d] + (i[d] as f64 + 0.5) * self.h[d])
    }
    /// Position of node `i`.
    pub fn node_position(&self, i: [usize; D]) -> [f64; D] {
        std::array::from_fn(|d| self.lower[d] + i[d] as f64 * self.h[d])
    }
    /// Volume of cell `i` (per radian in axisymmetric geometry).
    pub fn cell_volume(&self, i: [isize; D]) -> f64 {
        let v: f64 = self.h.iter().product();
        match self.geometry {
            Geometry::Planar => v,
            Geometry::Axisymmetric => v * self.cell_centre(i)[0].abs(),
        }
    }

    /// The weight of corner `bits` (bit `e` set: the node on the high side in
    /// direction `e`) of cell `i` on the cell's face normal to `d` that
    /// contains it; see the module docs. Ghost cells (one outside) use their
    /// geometry's formula. Only `i[0]` matters (the radius in r–z).
    #[inline]
    pub(crate) fn face_node_weight(&self, i: [isize; D], d: usize, bits: usize) -> f64 {
        self.weights[d][(((i[0] + 1) as usize) << D) + bits]
    }

    fn compute_weight(&self, i: [isize; D], d: usize, bits: usize) -> f64 {
        match self.geometry {
            Geometry::Planar => {
                let mut a = 1.0;
                for e in 0..D {
                    if e != d {
                        a *= self.h[e];
                    }
                }
                a / (1usize << (D - 1)) as f64
            }
            Geometry::Axisymmetric => {
                let r0 = self.lower[0] + i[0] as f64 * self.h[0];
                let r1 = r0 + self.h[0];
                if d == 0 {
                    let rf = if bits & 1 == 1 { r1 } else { r0 };
                    rf.abs() * self.h[1] / 2.0
                } else if bits & 1 == 0 {
                    self.h[0] * (2.0 * r0 + r1).abs() / 6.0
                } else {
                    self.h[0] * (r0 + 2.0 * r1).abs() / 6.0
                }
            }
        }
    }

    /// The cells' multi-indices in linear order.
    pub fn cell_multis(&self) -> impl Iterator<Item = [usize; D]> + '_ {
        (0..self.num_cells()).map(|c| self.cell_multi(c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_weights_sum_to_the_volume_rate_of_a_uniform_expansion() {
        // u = x (uniform dilatation, div u = D) changes every volume at the rate D V.
        for geometry in [Geometry::Planar, Geometry::Axisymmetric] {
            let g = HydroGrid::<2>::new([0.0, -1.0], [2.0, 1.0], [4, 3], geometry).unwrap();
            for i in g.cell_multis() {
                let ii = [i[0] as isize, i[1] as isize];
                let mut rate = 0.0;
                for bits in 0..4usize {
                    let node = [i[0] + (bits & 1), i[1] + ((bits >> 1) & 1)];
                    let x = g.node_position(node);
                    for d in 0..2 {
                        let sign = if (bits >> d) & 1 == 1 { 1.0 } else { -1.0 };
                        rate += sign * g.face_node_weight(ii, d, bits) * x[d];
                    }
                }
                // Planar: d(h0 h1)/dt = 2 V; axisymmetric: d(r h_r h_z)/dt = 3 V for u = x.
                let expected = if geometry == Geometry::Planar { 2.0 } else { 3.0 } * g.cell_volume(ii);
                assert!((rate - expected).abs() < 1e-13, "{geometry:?} {i:?}: {rate} vs {expected}");
            }
        }
    }

    #[test]
    fn bad_grids_are_refused_with_the_parameter_named() {
        assert!(HydroGrid::<2>::new([0.0, 0.0], [1.0, 0.0], [2, 2], Geometry::Planar).is_err());
        assert!(HydroGrid::<2>::new([0.0, 0.0], [1.0, 1.0], [0, 2], Geometry::Planar).is_err());
        let e = HydroGrid::<2>::new([-1.0, 0.0], [1.0, 1.0], [2, 2], Geometry::Axisymmetric).unwrap_err();
        assert!(e.to_string().contains("radius"), "{e}");
        assert!(HydroGrid::<3>::new([0.0; 3], [1.0; 3], [2; 3], Geometry::Axisymmetric).is_err());
        assert!(HydroGrid::<1>::new([0.0], [f64::NAN], [2], Geometry::Planar).is_err());
    }
}
