//! Reference-element operators of the DGSEM on Gauss–Lobatto–Legendre (LGL)
//! or Gauss–Legendre (GL) nodes.
//!
//! On LGL nodes the faces are nodes: a face trace is a nodal value and the
//! surface integral lifts onto the face node alone, with $1/w_0$. On GL
//! nodes (all inside the element) a face trace is the interpolant
//! $\mathbf u(\pm 1) = \sum_j \ell_j(\pm 1)\,\mathbf u_j$ along the line
//! normal to the face, and the surface term lifts onto the whole line,
//! $\ell_j(\pm 1)/w_j$ at node $j$ (Kopriva 2009, §5.4 and Alg. 92;
//! FLEXI's `ProlongToFace` and `SurfInt`). The weak-form derivative
//! $\hat D_{im} = -D_{mi}w_m/w_i$ is the same formula on both; GL
//! quadrature is exact to degree $2N+1$ instead of $2N-1$, which makes the
//! scheme about as accurate as LGL of one degree higher per element
//! (Gassner & Kopriva, SIAM J. Sci. Comput. 33 (2011) 2560).

use super::{DgError, MAX_DEGREE};
use crate::basis::{DenseMatrix, LagrangeBasis};
use crate::quadrature::{gauss_legendre, gauss_lobatto};
use serde::{Deserialize, Serialize};

/// The collocation nodes of a DG space (FLEXI's `NodeType`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum NodeSet {
    /// Gauss–Lobatto–Legendre: $N + 1$ nodes including $\pm 1$ (exact
    /// quadrature to degree $2N - 1$). Every volume integral, the viscous
    /// operator, shock capturing and the positivity limiter work on it.
    #[default]
    GaussLobatto,
    /// Gauss–Legendre: $N + 1$ interior nodes (exact to degree $2N + 1$),
    /// face traces interpolated. The weak form only: flux differencing
    /// (which needs the diagonal-boundary SBP property of LGL), the viscous
    /// operator, artificial viscosity, subcell blending and the Zhang–Shu
    /// limiter refuse such a space with an error, and so do the flow-field
    /// diagnostics ([`crate::dg::diagnostics::FlowFields`], which lift
    /// gradients with the viscous operator).
    GaussLegendre,
}

impl std::fmt::Display for NodeSet {
    /// `gauss-lobatto`, `gauss-legendre`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            NodeSet::GaussLobatto => "gauss-lobatto",
            NodeSet::GaussLegendre => "gauss-legendre",
        })
    }
}

/// One-dimensional operators for polynomial degree $N$ on $N + 1$ nodes of a [`NodeSet`].
#[derive(Clone, Debug)]
pub struct DgOperators {
    /// Polynomial degree.
    pub(crate) degree: usize,
    /// The node set.
    pub(crate) node_set: NodeSet,
    /// The nodes, ascending.
    pub(crate) nodes: Vec<f64>,
    /// Their quadrature weights.
    pub(crate) weights: Vec<f64>,
    /// $\ell_j(-1)$ and $\ell_j(+1)$: interpolation of a line's nodal values
    /// to the face on side 0 and side 1 (unit vectors on LGL nodes).
    pub(crate) face_interpolation: [Vec<f64>; 2],
    /// $\ell_j(\mp 1)/w_j$: the lifting of a face value onto the line's
    /// nodes, side 0 and side 1.
    pub(crate) face_lift: [Vec<f64>; 2],
    /// Lagrange basis on the nodes.
    pub(crate) basis: LagrangeBasis,
    /// Differentiation matrix $D_{ij} = \ell_j'(x_i)$.
    pub d: DenseMatrix,
    /// Weak-form derivative $\hat D_{im} = -D_{mi} w_m / w_i$, row-major.
    pub d_weak: Vec<f64>,
    /// Split-form derivative $2D - \operatorname{diag}(B)/w$, row-major
    /// (meaningful on Gauss–Lobatto nodes only; computed by the same
    /// formula on Gauss–Legendre nodes, where no such SBP form exists).
    pub d_split: Vec<f64>,
    /// $1 / w_0$ (= $1 / w_N$), the LGL surface lifting factor.
    pub inv_w_boundary: f64,
    /// Nodal-to-modal transform $V^{-1}$ onto the orthonormal Legendre
    /// modes ([`crate::basis::vandermonde`]), row-major: mode $k$ of nodal
    /// values $f$ is $\sum_m V^{-1}_{km} f_m$.
    pub(crate) to_modal: Vec<f64>,
}

impl DgOperators {
    /// Operators for degree `degree` (0 to [`MAX_DEGREE`]). Degree 0 is the
    /// first-order finite-volume (Godunov-type) scheme: one node at the
    /// element centre with weight 2, no volume term, and both faces lifted
    /// with $1/w_0 = 1/2$, so $\dot u = -(F^*_{R} - F^*_{L})/h$ in 1-D.
    pub fn new(degree: usize) -> Result<Self, DgError> {
        Self::with_nodes(degree, NodeSet::GaussLobatto)
    }

    /// Operators for degree `degree` on the node set `node_set`. At degree
    /// 0 both sets are the single Gauss point (the finite-volume scheme).
    pub fn with_nodes(degree: usize, node_set: NodeSet) -> Result<Self, DgError> {
        if degree > MAX_DEGREE {
            return Err(DgError::InvalidParameter {
                field: "degree",
                reason: format!("{degree} is outside 0..={MAX_DEGREE}"),
            });
        }
        let n = degree + 1;
        let rule = match node_set {
            _ if degree == 0 => gauss_legendre(1)?,
            NodeSet::GaussLobatto => gauss_lobatto(n)?,
            NodeSet::GaussLegendre => gauss_legendre(n)?,
        };
        let basis = LagrangeBasis::new(&rule.nodes)?;
        let d = basis.differentiation_matrix();
        let w = &rule.weights;
        let mut d_weak = vec![0.0; n * n];
        let mut d_split = vec![0.0; n * n];
        for i in 0..n {
            for m in 0..n {
                d_weak[i * n + m] = -d.get(m, i) * w[m] / w[i];
                d_split[i * n + m] = 2.0 * d.get(i, m);
            }
        }
        d_split[0] += 1.0 / w[0];
        d_split[n * n - 1] -= 1.0 / w[n - 1];
        let to_modal = crate::basis::vandermonde::modal_transform(&rule.nodes)?.as_slice().to_vec();
        // Degree 0: the single basis function is 1, so the centre value is
        // the trace on both faces and lifts with 1/w = 1/2.
        let face_interpolation = [basis.eval(-1.0), basis.eval(1.0)];
        let face_lift = face_interpolation.clone().map(|l| l.iter().zip(w).map(|(l, w)| l / w).collect());
        Ok(Self {
            to_modal,
            degree,
            node_set,
            face_interpolation,
            face_lift,
            inv_w_boundary: 1.0 / w[0],
            nodes: rule.nodes,
            weights: rule.weights,
            basis,
            d,
            d_weak,
            d_split,
        })
    }

    /// The node set.
    pub fn node_set(&self) -> NodeSet {
        self.node_set
    }

    /// Whether the element's faces carry nodes (LGL, or degree 0), so a
    /// face trace is a nodal value and lifting touches the face node only.
    pub fn faces_are_nodes(&self) -> bool {
        self.node_set == NodeSet::GaussLobatto || self.degree == 0
    }

    /// $[\ell_j(-1), \ell_j(+1)]$ for every node $j$: the interpolation of a
    /// line's nodal values to its face on side 0 and on side 1.
    pub fn face_interpolation(&self) -> [&[f64]; 2] {
        [&self.face_interpolation[0], &self.face_interpolation[1]]
    }

    /// $[\ell_j(-1)/w_j, \ell_j(+1)/w_j]$: the surface lifting onto node $j$
    /// from the face on side 0 and on side 1.
    pub fn face_lift(&self) -> [&[f64]; 2] {
        [&self.face_lift[0], &self.face_lift[1]]
    }

    /// Nodes per direction.
    pub fn n(&self) -> usize {
        self.degree + 1
    }

    /// Polynomial degree.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The nodes (ascending; the centre at degree 0).
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The quadrature weights of the nodes.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The Lagrange basis on the nodes.
    pub fn basis(&self) -> &LagrangeBasis {
        &self.basis
    }

    /// The differentiation matrix $D_{ij} = \ell_j'(x_i)$.
    pub fn d(&self) -> &DenseMatrix {
        &self.d
    }

    /// The weak-form derivative $\hat D_{im} = -D_{mi} w_m / w_i$, row-major.
    pub fn d_weak(&self) -> &[f64] {
        &self.d_weak
    }

    /// The split-form derivative $2D - \operatorname{diag}(B)/w$, row-major
    /// (Gauss–Lobatto nodes; not a summation-by-parts operator on
    /// Gauss–Legendre nodes).
    pub fn d_split(&self) -> &[f64] {
        &self.d_split
    }

    /// $1 / w_0$, the surface lifting factor of LGL nodes (on GL nodes the
    /// lifting is [`Self::face_lift`]).
    pub fn inv_w_boundary(&self) -> f64 {
        self.inv_w_boundary
    }

    /// The nodal-to-modal transform onto orthonormal Legendre modes, row-major.
    pub fn to_modal(&self) -> &[f64] {
        &self.to_modal
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weak_and_split_derivatives_are_exact_on_linears() {
        // For f = x: weak form plus surface term reproduces -f' = -1 ... check
        // D_weak f + (δ_iN f_N - δ_i0 f_0)/w = f'.
        for p in 1..=8 {
            let op = DgOperators::new(p).unwrap();
            let n = op.n();
            for i in 0..n {
                let mut v: f64 = (0..n).map(|m| op.d_weak[i * n + m] * op.nodes[m]).sum();
                if i == n - 1 {
                    v += op.nodes[n - 1] * op.inv_w_boundary;
                }
                if i == 0 {
                    v -= op.nodes[0] * op.inv_w_boundary;
                }
                assert!((v - 1.0).abs() < 1e-12, "p={p} i={i}: {v}");
                // Split-form rows times a constant plus the same surface term give 0.
                let mut s: f64 = (0..n).map(|m| op.d_split[i * n + m]).sum();
                if i == n - 1 {
                    s += op.inv_w_boundary;
                }
                if i == 0 {
                    s -= op.inv_w_boundary;
                }
                assert!(s.abs() < 1e-11, "p={p} i={i}: {s}");
            }
        }
        // Degree 0: no volume term, one centre node lifted with 1/2 from both faces.
        let op = DgOperators::new(0).unwrap();
        assert_eq!(
            (op.n(), op.nodes.clone(), op.d_weak.clone(), op.d_split.clone()),
            (1, vec![0.0], vec![0.0], vec![0.0])
        );
        assert_eq!(op.inv_w_boundary, 0.5);
        assert_eq!((op.face_interpolation()[0], op.face_lift()[1]), (&[1.0][..], &[0.5][..]));
        assert!(DgOperators::new(16).is_err());
        assert!(DgOperators::with_nodes(16, NodeSet::GaussLegendre).is_err());
    }

    #[test]
    fn gauss_legendre_weak_form_plus_lifting_differentiates_exactly() {
        // D_weak f + lift(+1) f(1) - lift(-1) f(-1) = f' for f = x^k, k <= N:
        // the weak form's summation-by-parts with interpolated traces.
        for p in 1..=10 {
            let op = DgOperators::with_nodes(p, NodeSet::GaussLegendre).unwrap();
            assert!(!op.faces_are_nodes());
            let n = op.n();
            for k in 0..=p as i32 {
                let f: Vec<f64> = op.nodes.iter().map(|x| x.powi(k)).collect();
                let trace: [f64; 2] =
                    std::array::from_fn(|s| (0..n).map(|j| op.face_interpolation()[s][j] * f[j]).sum());
                assert!((trace[0] - (-1f64).powi(k)).abs() < 1e-12 && (trace[1] - 1.0).abs() < 1e-12, "p={p} k={k}");
                for i in 0..n {
                    let mut v: f64 = (0..n).map(|m| op.d_weak[i * n + m] * f[m]).sum();
                    v += op.face_lift()[1][i] * trace[1] - op.face_lift()[0][i] * trace[0];
                    let exact = if k == 0 { 0.0 } else { k as f64 * op.nodes[i].powi(k - 1) };
                    assert!((v - exact).abs() < 1e-10 * (1.0 + exact.abs()), "p={p} k={k} i={i}: {v} vs {exact}");
                }
            }
        }
        // LGL: the lifting vectors are 1/w_0 at the face node only.
        let op = DgOperators::new(4).unwrap();
        assert!(op.faces_are_nodes());
        assert_eq!(op.face_lift()[0][0], op.inv_w_boundary);
        assert!(op.face_lift()[0][1..].iter().all(|&v| v == 0.0));
        assert_eq!(op.face_interpolation()[1][4], 1.0);
    }
}
