//! Point location and evaluation of a DG solution at arbitrary points.
//!
//! An element maps the reference cube to physical space through the
//! interpolant of its node coordinates (isoparametric),
//! $\mathbf x(\boldsymbol\xi) = \sum_i \mathbf x_i\,\ell_i(\boldsymbol\xi)$ with
//! tensor-product Lagrange polynomials on the nodes (LGL or GL). To evaluate the
//! solution at a point $\mathbf x^*$:
//!
//! 1. candidate elements come from a uniform background grid over the node
//!    bounding boxes (each grid cell lists the elements whose box overlaps it;
//!    on GL nodes the box of the coordinates interpolated to the LGL points,
//!    which reach the faces);
//! 2. for each candidate whose box contains $\mathbf x^*$, Newton's method on
//!    $\mathbf x(\boldsymbol\xi) = \mathbf x^*$ from the element centre,
//!    $\boldsymbol\xi \leftarrow \boldsymbol\xi - J^{-1}(\mathbf x(\boldsymbol\xi) - \mathbf x^*)$ with
//!    $J_{cd} = \partial x_c/\partial\xi_d$ from the exact derivatives
//!    $\ell_j'(\xi) = \sum_m D_{mj}\ell_m(\xi)$, converged when
//!    $|\Delta\boldsymbol\xi|_\infty \le 10^{-13}$ (quadratic convergence: a few steps);
//! 3. the point is in the element if $|\xi_d| \le 1 + 10^{-10}$; the solution is
//!    the interpolant $\mathbf u(\boldsymbol\xi) = \sum_i \mathbf u_i\,\ell_i(\boldsymbol\xi)$,
//!    which is how the DGSEM represents it (Kopriva 2009, ch. 5).
//!
//! At degree 0 the single node (the element centre) cannot describe the
//! element, so the map is the multilinear one of its $2^D$ vertices
//! ([`MeshGeometry::corners`](crate::mesh::MeshGeometry::corners); nodes
//! $\pm 1$ in each direction) and the solution is the element's constant.
//!
//! The bounding boxes contain straight-sided elements exactly; they are
//! enlarged by $10^{-9}$ of the domain size so points on faces are found.
//! Lookups allocate nothing. Points are located in the mesh's physical
//! coordinates: a periodic mesh is not wrapped (map a point into the box first).
//! A point on a face shared by two elements is found in one of them; the DG
//! solution is discontinuous there, so the value is that element's trace.

use super::{DgError, DgSpace, MAX_DEGREE};
use crate::basis::{DenseMatrix, LagrangeBasis};

/// Where a point lies: the element and its reference coordinates in $[-1, 1]^D$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location<const D: usize> {
    /// Element index.
    pub element: usize,
    /// Reference coordinates.
    pub reference: [f64; D],
}

/// Locates points in the elements of a DG discretisation and evaluates
/// nodal fields there (see the module documentation).
#[derive(Clone, Debug)]
pub struct Sampler<const D: usize> {
    /// The solution's basis (one direction).
    field: LagrangeBasis,
    /// Nodes of a nodal field: `u.len()` must be this.
    n_nodes: usize,
    /// The element map's basis (one direction): the solution's, or at degree 0
    /// the linear one on $\pm 1$.
    map: LagrangeBasis,
    /// Differentiation matrix of `map`, $D_{mj} = \ell_j'(\xi_m)$.
    dmat: DenseMatrix,
    /// The map's node coordinates, element-major.
    x: Vec<[f64; D]>,
    boxes: Vec<[[f64; D]; 2]>,
    lower: [f64; D],
    cell: [f64; D],
    dims: [usize; D],
    /// Compressed bucket lists: grid cell `c` holds `items[starts[c]..starts[c + 1]]`.
    starts: Vec<usize>,
    items: Vec<u32>,
}

impl<const D: usize> Sampler<D> {
    /// A sampler for the nodes of `dg`.
    pub fn new(dg: &DgSpace<D>) -> Self {
        let ops = dg.operators();
        // At degree 0 the element map is the multilinear one of the vertices.
        let (map, x) = if ops.n() == 1 {
            let linear = LagrangeBasis::new(&[-1.0, 1.0]).expect("two distinct nodes");
            (linear, dg.geometry().corners().to_vec())
        } else {
            (ops.basis.clone(), dg.node_coordinates().to_vec())
        };
        let nn = map.len().pow(D as u32);
        // Bounding boxes of points that reach the faces (on Gauss-Legendre
        // nodes the nodes themselves stop short of them).
        let outline = if dg.interpolates_faces() { dg.closed_point_coordinates() } else { x.clone() };
        let mut lo = [f64::INFINITY; D];
        let mut hi = [f64::NEG_INFINITY; D];
        for p in &outline {
            for c in 0..D {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        let size = (0..D).map(|c| hi[c] - lo[c]).fold(0.0, f64::max);
        let pad = 1e-9 * size.max(f64::MIN_POSITIVE);
        let boxes: Vec<[[f64; D]; 2]> = outline
            .chunks(nn)
            .map(|e| {
                let mut b = [[f64::INFINITY; D], [f64::NEG_INFINITY; D]];
                for p in e {
                    for c in 0..D {
                        b[0][c] = b[0][c].min(p[c] - pad);
                        b[1][c] = b[1][c].max(p[c] + pad);
                    }
                }
                b
            })
            .collect();
        // About one element per grid cell.
        let per_dir = ((boxes.len() as f64).powf(1.0 / D as f64).ceil() as usize).max(1);
        let lower: [f64; D] = std::array::from_fn(|c| lo[c] - pad);
        let cell: [f64; D] =
            std::array::from_fn(|c| ((hi[c] + pad - lower[c]) / per_dir as f64).max(f64::MIN_POSITIVE));
        let dims = [per_dir; D];
        let range = |b: &[[f64; D]; 2], c: usize| -> (usize, usize) {
            let a = ((b[0][c] - lower[c]) / cell[c]).floor().max(0.0) as usize;
            let z = ((b[1][c] - lower[c]) / cell[c]).floor().max(0.0) as usize;
            (a.min(per_dir - 1), z.min(per_dir - 1))
        };
        let n_cells = per_dir.pow(D as u32);
        let mut lists: Vec<Vec<u32>> = vec![Vec::new(); n_cells];
        for (e, b) in boxes.iter().enumerate() {
            let r: [(usize, usize); D] = std::array::from_fn(|c| range(b, c));
            let count: usize = r.iter().map(|(a, z)| z - a + 1).product();
            for k in 0..count {
                // The k-th grid cell of the box's range, direction 0 fastest.
                let (mut rest, mut flat, mut stride) = (k, 0, 1);
                for (a, z) in r {
                    flat += (a + rest % (z - a + 1)) * stride;
                    rest /= z - a + 1;
                    stride *= per_dir;
                }
                lists[flat].push(e as u32);
            }
        }
        let mut starts = Vec::with_capacity(n_cells + 1);
        let mut items = Vec::new();
        starts.push(0);
        for l in &lists {
            items.extend_from_slice(l);
            starts.push(items.len());
        }
        let dmat = map.differentiation_matrix();
        let (field, n_nodes) = (ops.basis.clone(), dg.n_nodes());
        Self { field, n_nodes, map, dmat, x, boxes, lower, cell, dims, starts, items }
    }

    /// The element containing `x` and the reference coordinates there, or
    /// `None` outside the mesh.
    pub fn locate(&self, x: &[f64; D]) -> Option<Location<D>> {
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut flat = 0;
        for c in (0..D).rev() {
            let i = ((x[c] - self.lower[c]) / self.cell[c]).floor();
            if !(i >= 0.0) || i as usize >= self.dims[c] {
                return None;
            }
            flat = flat * self.dims[c] + i as usize;
        }
        self.items[self.starts[flat]..self.starts[flat + 1]].iter().find_map(|&e| {
            let e = e as usize;
            let b = &self.boxes[e];
            if (0..D).any(|c| x[c] < b[0][c] || x[c] > b[1][c]) {
                return None;
            }
            self.invert(e, x).map(|reference| Location { element: e, reference })
        })
    }

    /// The map's Lagrange weights and their derivatives at the reference coordinates.
    fn map_weights(&self, xi: &[f64; D]) -> ([[f64; MAX_DEGREE + 1]; D], [[f64; MAX_DEGREE + 1]; D]) {
        let n = self.map.len();
        let l = lagrange_weights(&self.map, xi);
        let mut dl = [[0.0; MAX_DEGREE + 1]; D];
        for d in 0..D {
            // ℓ_j'(ξ) = Σ_m D_mj ℓ_m(ξ).
            for m in 0..n {
                for j in 0..n {
                    dl[d][j] += self.dmat.get(m, j) * l[d][m];
                }
            }
        }
        (l, dl)
    }

    /// $\sum_i f(i)\,w(i)$ over the $n^D$ tensor nodes of element `e` with the
    /// product weight of direction-wise factors `w[d]`.
    fn contract<const K: usize>(
        n: usize,
        e: usize,
        w: &[&[f64; MAX_DEGREE + 1]; D],
        f: impl Fn(usize) -> [f64; K],
    ) -> [f64; K] {
        let (n1, n2) = (if D > 1 { n } else { 1 }, if D > 2 { n } else { 1 });
        let base = e * n.pow(D as u32);
        let mut acc = [0.0; K];
        for i2 in 0..n2 {
            let w2 = if D > 2 { w[2][i2] } else { 1.0 };
            for i1 in 0..n1 {
                let w12 = if D > 1 { w[1][i1] * w2 } else { w2 };
                if w12 == 0.0 {
                    continue;
                }
                for i0 in 0..n {
                    let weight = w[0][i0] * w12;
                    let v = f(base + i0 + n * (i1 + n * i2));
                    for k in 0..K {
                        acc[k] += weight * v[k];
                    }
                }
            }
        }
        acc
    }

    /// Newton's method for $\mathbf x(\boldsymbol\xi) = \mathbf x^*$ in element `e`.
    fn invert(&self, e: usize, target: &[f64; D]) -> Option<[f64; D]> {
        let mut xi = [0.0; D];
        // The residual cannot fall below the rounding of the coordinates (a few ulps of the
        // largest one): below that, the step is noise, and demanding |step| ≤ 1e-13 fails for
        // small elements far from the origin (seen: h = 0.02 m at x = -5 m, ξ resolution 3e-13).
        let b = &self.boxes[e];
        let scale = (0..D).map(|c| b[0][c].abs().max(b[1][c].abs())).fold(0.0, f64::max);
        let floor = 64.0 * f64::EPSILON * scale;
        let inside = |xi: &[f64; D]| xi.iter().all(|v| v.abs() <= 1.0 + 1e-10);
        for _ in 0..50 {
            let (l, dl) = self.map_weights(&xi);
            let n = self.map.len();
            let pos = Self::contract(n, e, &std::array::from_fn(|d| &l[d]), |i| self.x[i]);
            // Column d of the Jacobian: the coordinates contracted with ℓ' in direction d.
            let jac: [[f64; D]; D] = std::array::from_fn(|d| {
                let w: [&[f64; MAX_DEGREE + 1]; D] = std::array::from_fn(|k| if k == d { &dl[k] } else { &l[k] });
                Self::contract(n, e, &w, |i| self.x[i])
            });
            let r: [f64; D] = std::array::from_fn(|c| pos[c] - target[c]);
            if r.iter().all(|v| v.abs() <= floor) {
                return inside(&xi).then(|| xi.map(|v| v.clamp(-1.0, 1.0)));
            }
            let step = solve(&jac, &r)?;
            let mut big = 0.0f64;
            for d in 0..D {
                xi[d] -= step[d];
                big = big.max(step[d].abs());
                if !(xi[d].abs() <= 4.0) {
                    return None; // diverging: not in this element
                }
            }
            if big <= 1e-13 {
                return inside(&xi).then(|| xi.map(|v| v.clamp(-1.0, 1.0)));
            }
        }
        None
    }

    fn check_len(&self, got: usize) -> Result<(), DgError> {
        let expected = self.n_nodes;
        if got == expected { Ok(()) } else { Err(DgError::SizeMismatch { what: "u", expected, got }) }
    }

    /// The nodal field `u` at a located point; an error if `u` is not a field
    /// on the sampler's nodes (length), `at` names no element of it or its
    /// reference coordinates are outside the element (or not finite).
    pub fn evaluate<const NV: usize>(&self, u: &[[f64; NV]], at: &Location<D>) -> Result<[f64; NV], DgError> {
        self.check_len(u.len())?;
        if at.element >= self.boxes.len() {
            return Err(DgError::InvalidParameter {
                field: "at.element",
                reason: format!("element {} of a mesh of {}", at.element, self.boxes.len()),
            });
        }
        if !at.reference.iter().all(|r| r.abs() <= 1.0 + 1e-10) {
            return Err(DgError::InvalidParameter {
                field: "at.reference",
                reason: format!("{:?} is not in the reference element [-1, 1]^{D}", at.reference),
            });
        }
        let l = lagrange_weights(&self.field, &at.reference);
        Ok(Self::contract(self.field.len(), at.element, &std::array::from_fn(|d| &l[d]), |i| u[i]))
    }

    /// The nodal field `u` at `x`, or `None` outside the mesh; an error if `u`
    /// is not a field on the sampler's nodes.
    pub fn sample<const NV: usize>(&self, u: &[[f64; NV]], x: &[f64; D]) -> Result<Option<[f64; NV]>, DgError> {
        self.check_len(u.len())?;
        let Some(at) = self.locate(x) else { return Ok(None) };
        self.evaluate(u, &at).map(Some)
    }
}

/// The Lagrange weights of `basis` in each direction at `xi`.
fn lagrange_weights<const D: usize>(basis: &LagrangeBasis, xi: &[f64; D]) -> [[f64; MAX_DEGREE + 1]; D] {
    let mut l = [[0.0; MAX_DEGREE + 1]; D];
    for d in 0..D {
        basis.eval_into(xi[d], &mut l[d][..basis.len()]);
    }
    l
}

/// Solves the $D\times D$ system $J s = r$ (`jac[d]` is column `d`) with
/// nalgebra's closed-form fixed-size inverse, or `None` if singular.
fn solve<const D: usize>(jac: &[[f64; D]; D], r: &[f64; D]) -> Option<[f64; D]> {
    use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
    let a = |row: usize, col: usize| jac[col][row];
    let s = match D {
        1 => [r[0] / a(0, 0), 0.0, 0.0],
        2 => {
            let x = Matrix2::from_fn(a).try_inverse()? * Vector2::new(r[0], r[1]);
            [x[0], x[1], 0.0]
        }
        _ => {
            let x = Matrix3::from_fn(a).try_inverse()? * Vector3::from_fn(|i, _| r[i]);
            [x[0], x[1], x[2]]
        }
    };
    let out: [f64; D] = std::array::from_fn(|d| s[d]);
    out.iter().all(|v| v.is_finite()).then_some(out)
}
