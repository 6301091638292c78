//! Geometric factors of mapped tensor-product elements.
//!
//! With the element map $\mathbf x(\boldsymbol\xi)$ interpolated at the
//! solution nodes, the covariant vectors are $\mathbf a_j = \partial_{\xi_j}
//! \mathbf x$, the Jacobian $J = \det[\mathbf a_1 \cdots \mathbf a_D]$ and the
//! scaled contravariant vectors $J\mathbf a^i$ satisfy the metric identities
//! $\sum_i \partial_{\xi_i} (J a^i_n) = 0$. They are computed so the identities
//! also hold for the *discrete* derivative $D$ (Kopriva 2006):
//!
//! * 2-D: $J\mathbf a^1 = (y_\eta, -x_\eta)$, $J\mathbf a^2 = (-y_\xi, x_\xi)$;
//! * 3-D, conservative curl form:
//!   $(J a^i)_n = D_k\big(X_l\, D_j X_m\big) - D_j\big(X_l\, D_k X_m\big)$
//!   with $(i, j, k)$ and $(n, m, l)$ cyclic;
//!
//! because discrete derivatives in different directions commute. Face normals
//! are $\pm J\mathbf a^d$ at the face nodes, which depend only on the face's own
//! geometry, so both sides of a conforming face agree. On nodes without the
//! end points (Gauss–Legendre) the face points are the tensor nodes of the
//! face at $\xi_d = \pm 1$, and $J\mathbf a^d$ and $\mathbf x$ there are the
//! interpolants of the volume values along the line normal to the face,
//! $\sum_j \ell_j(\pm 1)\,(J\mathbf a^d)_j$: the traces the weak form's
//! summation by parts needs for free-stream preservation. The volume metric
//! terms there are the Gauss–Lobatto ones of the same degree, interpolated:
//! one divergence-free polynomial whose normal component on a face depends
//! on the face's geometry only, so both sides of a face agree (also in 3-D
//! at $N = 1$, where the curl form on the nodes themselves would not);
//! coordinates interpolate exactly where the element map has degree
//! $\le N$, as every multilinear element at $N \ge 1$.
//!
//! Reference: D. A. Kopriva, *Metric identities and the discontinuous spectral
//! element method on curvilinear meshes*, J. Sci. Comput. 26 (2006) 301–327.

use super::{MeshError, UnstructuredMesh};
use crate::basis::{DenseMatrix, LagrangeBasis, TensorIndex};

/// Determinant of a small square matrix given as rows (nalgebra's closed
/// forms for $D \le 3$).
pub fn determinant<const D: usize>(a: &[[f64; D]; D]) -> f64 {
    match D {
        1 => a[0][0],
        2 => nalgebra::Matrix2::from_fn(|i, j| a[i][j]).determinant(),
        3 => nalgebra::Matrix3::from_fn(|i, j| a[i][j]).determinant(),
        _ => nalgebra::DMatrix::from_fn(D, D, |i, j| a[i][j]).determinant(),
    }
}

/// Node coordinates, Jacobians, metric terms and face normals of every
/// element at the tensor nodes of one degree.
#[derive(Clone, Debug)]
pub struct MeshGeometry<const D: usize> {
    /// Nodes per direction.
    pub(crate) n: usize,
    /// The reference nodes of one direction.
    pub(crate) nodes: Vec<f64>,
    /// Physical node coordinates, element-major.
    pub(crate) x: Vec<[f64; D]>,
    /// Jacobian $J$ per node.
    pub(crate) jacobian: Vec<f64>,
    /// Scaled contravariant vectors: `metric[node][i]` is $J\mathbf a^i$.
    pub(crate) metric: Vec<[[f64; D]; D]>,
    /// Unit normal out of side 0 at each interior-face node (face-major, side-0 ordering).
    pub(crate) interior_normal: Vec<[f64; D]>,
    /// Surface Jacobian $|J\mathbf a^d|$ at each interior-face node.
    pub(crate) interior_scale: Vec<f64>,
    /// Outward unit normal at each boundary-face node.
    pub(crate) boundary_normal: Vec<[f64; D]>,
    /// Surface Jacobian at each boundary-face node.
    pub(crate) boundary_scale: Vec<f64>,
    /// Coordinates of each boundary-face node.
    pub(crate) boundary_x: Vec<[f64; D]>,
    /// Degree 0 only: the $2^D$ vertices of each element in tensor order
    /// (element-major), for output of the cells and for point location
    /// (`dg::Sampler`); empty at degree ≥ 1, where the nodes include the corners.
    pub(crate) corners: Vec<[f64; D]>,
}

/// $\ell_j(-1)$ and $\ell_j(+1)$ for every node $j$, the interpolation of a
/// line of nodal values to its ends; `None` where the ends are nodes (the
/// values there are read directly) or for a single node.
fn end_interpolation(nodes: &[f64]) -> Result<Option<[Vec<f64>; 2]>, MeshError> {
    let n = nodes.len();
    if n == 1 || (nodes[0] == -1.0 && nodes[n - 1] == 1.0) {
        return Ok(None);
    }
    let basis =
        LagrangeBasis::new(nodes).map_err(|e| MeshError::InvalidParameter { field: "nodes", reason: e.to_string() })?;
    Ok(Some([basis.eval(-1.0), basis.eval(1.0)]))
}

/// `out = D_dir applied to f` on one element's nodal values.
fn derivative<const D: usize>(t: &TensorIndex<D>, dm: &DenseMatrix, dir: usize, f: &[f64], out: &mut [f64]) {
    let n = t.n();
    let s = t.stride(dir);
    for l in 0..t.len() {
        let i = t.multi(l)[dir];
        let base = l - i * s;
        out[l] = (0..n).map(|m| dm.get(i, m) * f[base + m * s]).sum();
    }
}

impl<const D: usize> MeshGeometry<D> {
    /// Nodes per direction.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Physical node coordinates, element-major.
    pub fn x(&self) -> &[[f64; D]] {
        &self.x
    }

    /// Jacobian $J$ per node.
    pub fn jacobian(&self) -> &[f64] {
        &self.jacobian
    }

    /// Scaled contravariant vectors: `metric()[node][i]` is $J\mathbf a^i$.
    pub fn metric(&self) -> &[[[f64; D]; D]] {
        &self.metric
    }

    /// Unit normal out of side 0 at each interior-face node (face-major, side-0 ordering).
    pub fn interior_normal(&self) -> &[[f64; D]] {
        &self.interior_normal
    }

    /// Surface Jacobian $|J\mathbf a^d|$ at each interior-face node.
    pub fn interior_scale(&self) -> &[f64] {
        &self.interior_scale
    }

    /// Outward unit normal at each boundary-face node.
    pub fn boundary_normal(&self) -> &[[f64; D]] {
        &self.boundary_normal
    }

    /// Surface Jacobian at each boundary-face node.
    pub fn boundary_scale(&self) -> &[f64] {
        &self.boundary_scale
    }

    /// Coordinates of each boundary-face node.
    pub fn boundary_x(&self) -> &[[f64; D]] {
        &self.boundary_x
    }

    /// Degree 0 only: the $2^D$ vertices of each element in tensor order (element-major); empty at degree ≥ 1, where the nodes include the corners.
    pub fn corners(&self) -> &[[f64; D]] {
        &self.corners
    }

    /// Geometry at the tensor product of `nodes` (ascending, in $[-1, 1]$),
    /// with `dmat` their differentiation matrix; face data at the nodes
    /// $\pm 1$ or interpolated there (module documentation).
    pub fn new(mesh: &UnstructuredMesh<D>, nodes: &[f64], dmat: &DenseMatrix) -> Result<Self, MeshError> {
        let t = TensorIndex::<D>::new(nodes.len());
        let (nn, ne) = (t.len(), mesh.n_elements());
        let mut x = vec![[0.0; D]; ne * nn];
        let mut jacobian = vec![0.0; ne * nn];
        let mut metric = vec![[[0.0; D]; D]; ne * nn];
        let mut coord = vec![vec![0.0; nn]; D];
        let mut dx = vec![vec![vec![0.0; nn]; D]; D]; // dx[j][n] = D_j X_n
        let mut tmp = vec![0.0; nn];
        let mut tmp2 = vec![0.0; nn];
        let mut linear = None;
        if nodes.len() == 1 {
            // Degree 0 (finite volume): the element-averaged metric of the linear
            // (degree-1) geometry, at the element centre; the face vectors are set
            // from the same geometry below.
            let mut d1 = DenseMatrix::zeros(2, 2);
            for i in 0..2 {
                *d1.get_mut(i, 0) = -0.5;
                *d1.get_mut(i, 1) = 0.5;
            }
            let lin = Self::new(mesh, &[-1.0, 1.0], &d1)?;
            let m = 1 << D;
            for e in 0..ne {
                x[e] = mesh.map_point(e, [0.0; D]);
                jacobian[e] = lin.jacobian[e * m..(e + 1) * m].iter().sum::<f64>() / m as f64;
                for i in 0..D {
                    for c in 0..D {
                        metric[e][i][c] =
                            lin.metric[e * m..(e + 1) * m].iter().map(|v| v[i][c]).sum::<f64>() / m as f64;
                    }
                }
            }
            linear = Some(lin);
        }
        for e in (0..ne).filter(|_| nodes.len() > 1) {
            // Metric terms from coordinates relative to the element's centre: they are translation invariant (also discretely, since
            // the D_j commute), and round-off then scales with the element
            // size instead of the distance from the origin.
            let origin = mesh.map_point(e, [0.0; D]);
            for l in 0..nn {
                let idx = t.multi(l);
                let p = mesh.map_point(e, std::array::from_fn(|d| nodes[idx[d]]));
                x[e * nn + l] = p;
                for d in 0..D {
                    coord[d][l] = p[d] - origin[d];
                }
            }
            for j in 0..D {
                for c in 0..D {
                    derivative(&t, dmat, j, &coord[c], &mut dx[j][c]);
                }
            }
            for l in 0..nn {
                let a: [[f64; D]; D] = std::array::from_fn(|j| std::array::from_fn(|c| dx[j][c][l]));
                let jac = determinant(&a);
                if !(jac > 0.0) {
                    let idx = t.multi(l);
                    return Err(MeshError::InvertedElement {
                        element: e,
                        jacobian: jac,
                        at: idx.iter().map(|&i| nodes[i]).collect(),
                    });
                }
                jacobian[e * nn + l] = jac;
            }
            let m = &mut metric[e * nn..(e + 1) * nn];
            match D {
                1 => m.iter_mut().for_each(|v| v[0][0] = 1.0),
                2 => {
                    for l in 0..nn {
                        m[l][0][0] = dx[1][1][l];
                        m[l][0][1] = -dx[1][0][l];
                        m[l][1][0] = -dx[0][1][l];
                        m[l][1][1] = dx[0][0][l];
                    }
                }
                _ => {
                    for i in 0..3 {
                        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                        for nc in 0..3 {
                            let (mc, lc) = ((nc + 1) % 3, (nc + 2) % 3);
                            // D_k (X_l D_j X_m)
                            let prod: Vec<f64> = (0..nn).map(|q| coord[lc][q] * dx[j][mc][q]).collect();
                            derivative(&t, dmat, k, &prod, &mut tmp);
                            let prod: Vec<f64> = (0..nn).map(|q| coord[lc][q] * dx[k][mc][q]).collect();
                            derivative(&t, dmat, j, &prod, &mut tmp2);
                            for q in 0..nn {
                                m[q][i][nc] = tmp[q] - tmp2[q];
                            }
                        }
                    }
                }
            }
        }
        let fl = t.face_len();
        let trace = end_interpolation(nodes)?;
        if trace.is_some() && D > 1 {
            // Nodes without the faces: the metric terms of the same degree on
            // Gauss-Lobatto nodes, interpolated. They form one polynomial of
            // degree N per direction that is divergence free (it vanishes at
            // every Lobatto node), so the identities hold for the derivative
            // on these nodes too; and its normal component on a face depends
            // on the face's geometry only, so both sides of a face agree. The
            // curl form on these nodes directly would not (3-D at N = 1: 3e-3).
            let invalid = |reason: String| MeshError::InvalidParameter { field: "nodes", reason };
            let rule = crate::quadrature::gauss_lobatto(nodes.len()).map_err(|e| invalid(e.to_string()))?;
            let basis = LagrangeBasis::new(&rule.nodes).map_err(|e| invalid(e.to_string()))?;
            let closed = Self::new(mesh, &rule.nodes, &basis.differentiation_matrix())?;
            let m = basis.interpolation_matrix(nodes);
            let mut f: Vec<f64> = Vec::with_capacity(nn * D * D);
            for e in 0..ne {
                f.clear();
                f.extend(closed.metric[e * nn..(e + 1) * nn].iter().flatten().flatten());
                t.apply_along_lines(&m, &mut f, D * D);
                for (l, v) in metric[e * nn..(e + 1) * nn].iter_mut().enumerate() {
                    *v = std::array::from_fn(|i| std::array::from_fn(|c| f[l * D * D + i * D + c]));
                }
            }
        }
        let face_normal = |e: usize, f: usize, k: usize| -> ([f64; D], f64, [f64; D]) {
            let (d, s) = (f / 2, f % 2);
            let node = e * nn + t.face_to_volume(d, s, k);
            let sign = if s == 1 { 1.0 } else { -1.0 };
            let (ja, p) = match &trace {
                None => (metric[node][d], x[node]),
                Some(trace) => {
                    // Along the line through the face node, direction d.
                    let (first, stride) = (e * nn + t.face_to_volume(d, 0, k), t.stride(d));
                    let at = |j: usize| first + j * stride;
                    let l = &trace[s];
                    (
                        std::array::from_fn(|c| (0..nodes.len()).map(|j| l[j] * metric[at(j)][d][c]).sum()),
                        std::array::from_fn(|c| (0..nodes.len()).map(|j| l[j] * x[at(j)][c]).sum()),
                    )
                }
            };
            let v: [f64; D] = std::array::from_fn(|c| sign * ja[c]);
            let len = v.iter().map(|a| a * a).sum::<f64>().sqrt();
            (v.map(|a| a / len), len, p)
        };
        let mut interior_normal = Vec::with_capacity(mesh.interior_faces().len() * fl);
        let mut interior_scale = Vec::with_capacity(mesh.interior_faces().len() * fl);
        for fc in mesh.interior_faces() {
            for k in 0..fl {
                let (nv, len, _) = face_normal(fc.elements[0], fc.local[0], k);
                interior_normal.push(nv);
                interior_scale.push(len);
            }
        }
        let mut boundary_normal = Vec::new();
        let mut boundary_scale = Vec::new();
        let mut boundary_x = Vec::new();
        for bf in mesh.boundary_faces() {
            for k in 0..fl {
                let (nv, len, p) = face_normal(bf.element, bf.local, k);
                boundary_normal.push(nv);
                boundary_scale.push(len);
                // Degree 0: the face node is the element centre; boundary data belong at the face centre.
                boundary_x.push(if nodes.len() == 1 {
                    let (d, side) = (bf.local / 2, bf.local % 2);
                    mesh.map_point(
                        bf.element,
                        std::array::from_fn(|c| if c == d { 2.0 * side as f64 - 1.0 } else { 0.0 }),
                    )
                } else {
                    p
                });
            }
        }
        if let Some(lin) = &linear {
            // Degree 0: each face's vector is the mean of the linear geometry's
            // outward J a^d over the face's 2^(D-1) nodes (exact for straight
            // edges and planar faces). It depends only on the face's vertices,
            // and by the discrete metric identities of the linear geometry and
            // the SBP property of its 2-node rule the vectors of every element
            // sum to zero: the finite-volume scheme preserves a free stream.
            let m = 1 << (D - 1);
            let mean = |normals: &[[f64; D]], scales: &[f64], i: usize| -> ([f64; D], f64) {
                let v: [f64; D] = std::array::from_fn(|c| {
                    (0..m).map(|k| normals[i * m + k][c] * scales[i * m + k]).sum::<f64>() / m as f64
                });
                let len = v.iter().map(|a| a * a).sum::<f64>().sqrt();
                (v.map(|a| a / len), len)
            };
            for i in 0..interior_normal.len() {
                (interior_normal[i], interior_scale[i]) = mean(&lin.interior_normal, &lin.interior_scale, i);
            }
            for i in 0..boundary_normal.len() {
                (boundary_normal[i], boundary_scale[i]) = mean(&lin.boundary_normal, &lin.boundary_scale, i);
            }
        }
        Ok(Self {
            n: nodes.len(),
            nodes: nodes.to_vec(),
            x,
            jacobian,
            metric,
            interior_normal,
            interior_scale,
            boundary_normal,
            boundary_scale,
            boundary_x,
            corners: linear.map(|lin| lin.x).unwrap_or_default(),
        })
    }

    /// Largest $|\sum_i D_i (J a^i_n)|$ over all nodes and components: the
    /// discrete metric-identity residual (round-off for valid geometry).
    pub fn metric_identity_residual(&self, dmat: &DenseMatrix) -> f64 {
        let t = TensorIndex::<D>::new(self.n);
        let nn = t.len();
        let ne = self.x.len() / nn;
        let mut worst: f64 = 0.0;
        let mut f = vec![0.0; nn];
        let mut df = vec![0.0; nn];
        for e in 0..ne {
            for c in 0..D {
                let mut acc = vec![0.0; nn];
                for i in 0..D {
                    for q in 0..nn {
                        f[q] = self.metric[e * nn + q][i][c];
                    }
                    derivative(&t, dmat, i, &f, &mut df);
                    acc.iter_mut().zip(&df).for_each(|(a, b)| *a += b);
                }
                worst = acc.iter().fold(worst, |w, v| w.max(v.abs()));
            }
        }
        worst
    }

    /// Largest mismatch between the normal and surface Jacobian computed from
    /// side 0 and (negated) from side 1 of every interior face (side 1's
    /// interpolated to the face where the nodes do not contain it).
    pub fn face_normal_mismatch(&self, mesh: &UnstructuredMesh<D>) -> f64 {
        let t = TensorIndex::<D>::new(self.n);
        // The nodes were accepted by `new`, so this cannot fail.
        let trace = end_interpolation(&self.nodes).ok().flatten();
        let (nn, fl) = (t.len(), t.face_len());
        let mut worst: f64 = 0.0;
        for (i, fc) in mesh.interior_faces().iter().enumerate() {
            let (d1, s1) = (fc.local[1] / 2, fc.local[1] % 2);
            let sign = if s1 == 1 { 1.0 } else { -1.0 };
            for k in 0..fl {
                let k1 = fc.orientation.map_node(k, self.n, D - 1);
                let node = fc.elements[1] * nn + t.face_to_volume(d1, s1, k1);
                let v1 = match &trace {
                    None => self.metric[node][d1].map(|a| -sign * a),
                    Some(trace) => {
                        let (first, stride) = (fc.elements[1] * nn + t.face_to_volume(d1, 0, k1), t.stride(d1));
                        std::array::from_fn(|c| {
                            -sign
                                * (0..self.n)
                                    .map(|j| trace[s1][j] * self.metric[first + j * stride][d1][c])
                                    .sum::<f64>()
                        })
                    }
                };
                let s0 = self.interior_scale[i * fl + k];
                for c in 0..D {
                    worst = worst.max((v1[c] - s0 * self.interior_normal[i * fl + k][c]).abs());
                }
            }
        }
        worst
    }
}
