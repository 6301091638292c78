//! Error norms with over-integration and conserved totals.
//!
//! Errors are integrated on the tensor Gauss–Legendre rule with $2(N+1)$
//! points per direction, on which the solution is interpolated and the
//! element map re-evaluated exactly (straight-sided elements), so the
//! quadrature error stays far below the discretisation error:
//! $\|e\|_{L^1} = \int |e|$, $\|e\|_{L^2} = (\int e^2)^{1/2}$ (not normalised
//! by the domain volume), $\|e\|_{L^\infty}$ = the largest $|e|$ over the
//! quadrature points and the solution nodes.

use super::{DgError, DgSpace};
use crate::basis::{DenseMatrix, TensorIndex};
use crate::quadrature::gauss_legendre;
use serde::{Deserialize, Serialize};

/// Error norms per variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ErrorNorms {
    /// $L^1$ norm per variable.
    pub l1: Vec<f64>,
    /// $L^2$ norm per variable.
    pub l2: Vec<f64>,
    /// $L^\infty$ norm per variable.
    pub linf: Vec<f64>,
}

impl<const D: usize> DgSpace<D> {
    /// The error of `u` against `exact(x, t)`; an error if `u` is not of this
    /// space.
    pub fn errors<const NV: usize>(
        &self,
        u: &[[f64; NV]],
        t: f64,
        exact: impl Fn(&[f64; D], f64) -> [f64; NV],
    ) -> Result<ErrorNorms, DgError> {
        self.check_len("u", u.len())?;
        let n = self.ops.n();
        let rule = gauss_legendre(2 * n).expect("2n >= 2 points");
        let nq = rule.len();
        let interp = self.ops.basis.interpolation_matrix(&rule.nodes);
        let dinterp = self.ops.basis.derivative_matrix_at(&rule.nodes);
        let tq = TensorIndex::<D>::new(nq);
        let nn = self.tensor.len();
        let mut l1 = [0.0; NV];
        let mut l2 = [0.0; NV];
        let mut linf = [0.0f64; NV];
        // Tensor weights of interpolation from nodes to quadrature points.
        let mut w_interp = vec![0.0; tq.len() * nn];
        for q in 0..tq.len() {
            let qi = tq.multi(q);
            for i in 0..nn {
                let ii = self.tensor.multi(i);
                w_interp[q * nn + i] = (0..D).map(|d| interp.get(qi[d], ii[d])).product();
            }
        }
        let mesh_x = &self.geometry.x;
        for e in 0..self.n_elements {
            let ue = &u[e * nn..(e + 1) * nn];
            for (i, ui) in ue.iter().enumerate() {
                let ex = exact(&mesh_x[e * nn + i], t);
                for k in 0..NV {
                    linf[k] = linf[k].max((ui[k] - ex[k]).abs());
                }
            }
            for q in 0..tq.len() {
                let wq = &w_interp[q * nn..(q + 1) * nn];
                let mut val = [0.0; NV];
                let mut x = [0.0; D];
                for i in 0..nn {
                    for k in 0..NV {
                        val[k] += wq[i] * ue[i][k];
                    }
                    for d in 0..D {
                        x[d] += wq[i] * mesh_x[e * nn + i][d];
                    }
                }
                let qi = tq.multi(q);
                // Degree 0: one node, so the coordinates carry no derivative; use the
                // element's (averaged) Jacobian, and the error is a midpoint rule per cell.
                let jac =
                    if n == 1 { self.geometry.jacobian[e] } else { self.quadrature_jacobian(e, &interp, &dinterp, qi) };
                let w: f64 = (0..D).map(|d| rule.weights[qi[d]]).product::<f64>() * jac;
                let ex = exact(&x, t);
                for k in 0..NV {
                    let err = (val[k] - ex[k]).abs();
                    l1[k] += w * err;
                    l2[k] += w * err * err;
                    linf[k] = linf[k].max(err);
                }
            }
        }
        Ok(ErrorNorms { l1: l1.to_vec(), l2: l2.iter().map(|v| v.sqrt()).collect(), linf: linf.to_vec() })
    }

    /// Jacobian at a quadrature point from the derivative of the interpolated
    /// node coordinates (exact for multilinear maps).
    fn quadrature_jacobian(&self, e: usize, interp: &DenseMatrix, dinterp: &DenseMatrix, qi: [usize; D]) -> f64 {
        let nn = self.tensor.len();
        let mut a = [[0.0; D]; D];
        for i in 0..nn {
            let ii = self.tensor.multi(i);
            let x = self.geometry.x[e * nn + i];
            for j in 0..D {
                let w: f64 =
                    (0..D).map(|d| if d == j { dinterp.get(qi[d], ii[d]) } else { interp.get(qi[d], ii[d]) }).product();
                for c in 0..D {
                    a[j][c] += w * x[c];
                }
            }
        }
        crate::mesh::geometry::determinant(&a)
    }

    /// The discrete integral $\sum_e \sum_i w_i J_i \mathbf u_i$ of every
    /// variable: the totals that the scheme conserves exactly with periodic
    /// or flux-balanced boundaries. An error if `u` is not of this space.
    pub fn integral<const NV: usize>(&self, u: &[[f64; NV]]) -> Result<[f64; NV], DgError> {
        self.check_len("u", u.len())?;
        let nn = self.tensor.len();
        let wt: Vec<f64> =
            (0..nn).map(|i| self.tensor.multi(i).iter().map(|&k| self.ops.weights[k]).product()).collect();
        let mut tot = [0.0; NV];
        for (g, ui) in u.iter().enumerate() {
            let w = wt[g % nn] * self.geometry.jacobian[g];
            for k in 0..NV {
                tot[k] += w * ui[k];
            }
        }
        Ok(tot)
    }
}
