//! Polynomial bases on the reference element $[-1, 1]^D$.
//!
//! * [`LagrangeBasis`]: nodal Lagrange polynomials on any distinct nodes with
//!   barycentric weights (Berrut & Trefethen 2004): evaluation, interpolation
//!   matrices and the collocation differentiation matrix $D_{ij} = \ell_j'(x_i)$.
//! * [`vandermonde`]: orthonormal Legendre modes and the nodal ↔ modal
//!   transforms.
//! * [`TensorIndex`]: the lexicographic numbering of tensor-product nodes in
//!   $D = 1, 2, 3$ (first index fastest).
//! * [`DenseMatrix`]: the small row-major matrices these operators are stored in.
//!
//! References: J.-P. Berrut, L. N. Trefethen, *Barycentric Lagrange
//! interpolation*, SIAM Review 46 (2004) 501–517; D. A. Kopriva (2009),
//! *Implementing Spectral Methods for PDEs*, ch. 3.

mod dense;
mod lagrange;
mod tensor;
pub mod vandermonde;

pub use dense::DenseMatrix;
pub use lagrange::LagrangeBasis;
pub use tensor::TensorIndex;

use thiserror::Error;

/// Errors building quadrature rules and bases.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum BasisError {
    /// A quadrature rule could not be built.
    #[error(transparent)]
    Quadrature(#[from] crate::quadrature::QuadratureError),
    /// Two interpolation nodes coincide.
    #[error("interpolation nodes {i} and {j} coincide (x = {x})")]
    RepeatedNode {
        /// First index.
        i: usize,
        /// Second index.
        j: usize,
        /// The repeated coordinate.
        x: f64,
    },
    /// A matrix that must be inverted is singular.
    #[error("matrix of size {n} is singular (pivot {pivot:e} at elimination step {column})")]
    Singular {
        /// Size of the matrix.
        n: usize,
        /// Elimination step (pivot index) where the pivot was too small.
        column: usize,
        /// The pivot found.
        pivot: f64,
    },
}
