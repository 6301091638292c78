//! A small dense row-major matrix for reference-element operators.
//!
//! Reference operators have at most a few dozen rows; they are built once and
//! applied by the DG kernels through plain slices, so this type carries only
//! what setup needs (products, transpose, inverse by Gauss–Jordan elimination
//! with partial pivoting).

use super::BasisError;

/// A dense row-major `rows × cols` matrix of `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseMatrix {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl DenseMatrix {
    /// The zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self { rows, cols, data: vec![0.0; rows * cols] }
    }

    /// The identity matrix.
    pub fn identity(n: usize) -> Self {
        Self::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 })
    }

    /// A matrix with entries `f(i, j)`.
    pub fn from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> f64) -> Self {
        let mut data = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                data.push(f(i, j));
            }
        }
        Self { rows, cols, data }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry `(i, j)`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.cols + j]
    }

    /// Mutable entry `(i, j)`.
    #[inline]
    pub fn get_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self.data[i * self.cols + j]
    }

    /// Row-major entries.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// The transpose.
    pub fn transpose(&self) -> Self {
        Self::from_fn(self.cols, self.rows, |i, j| self.get(j, i))
    }

    /// The product `self * rhs`.
    ///
    /// # Panics
    /// If the inner dimensions differ (an internal invariant of the caller).
    pub fn matmul(&self, rhs: &DenseMatrix) -> Self {
        assert_eq!(self.cols, rhs.rows, "matmul: inner dimensions differ");
        Self::from_fn(self.rows, rhs.cols, |i, j| (0..self.cols).map(|k| self.get(i, k) * rhs.get(k, j)).sum())
    }

    /// The product with a vector.
    pub fn matvec(&self, x: &[f64]) -> Vec<f64> {
        (0..self.rows).map(|i| self.row(i).iter().zip(x).map(|(a, b)| a * b).sum()).collect()
    }

    /// Largest absolute entry.
    pub fn max_abs(&self) -> f64 {
        self.data.iter().fold(0.0, |m, &v| m.max(v.abs()))
    }

    /// The inverse, from nalgebra's LU factorisation with full pivoting;
    /// an error if a pivot is below $10^{-14}$ of the largest entry
    /// (singular to working precision).
    pub fn inverse(&self) -> Result<Self, BasisError> {
        let n = self.rows;
        assert_eq!(n, self.cols, "inverse of a non-square matrix");
        if n == 0 {
            return Ok(Self::identity(0));
        }
        let a = nalgebra::DMatrix::<f64>::from_fn(n, n, |i, j| self.get(i, j));
        let lu = a.full_piv_lu();
        let scale = self.max_abs().max(f64::MIN_POSITIVE);
        let u = lu.u();
        for k in 0..n {
            let p = u[(k, k)];
            if !(p.abs() > 1e-14 * scale) {
                return Err(BasisError::Singular { n, column: k, pivot: p });
            }
        }
        let inv = lu.try_inverse().ok_or(BasisError::Singular { n, column: n - 1, pivot: 0.0 })?;
        Ok(Self::from_fn(n, n, |i, j| inv[(i, j)]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_known_matrix() {
        let a = DenseMatrix::from_fn(3, 3, |i, j| [[4.0, 7.0, 2.0], [3.0, 6.0, 1.0], [2.0, 5.0, 3.0]][i][j]);
        let inv = a.inverse().unwrap();
        let id = a.matmul(&inv);
        for i in 0..3 {
            for j in 0..3 {
                assert!((id.get(i, j) - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
        let singular = DenseMatrix::from_fn(2, 2, |i, _| i as f64);
        assert!(singular.inverse().is_err());
        assert_eq!(DenseMatrix::zeros(0, 0).inverse().unwrap().rows(), 0);
    }
}
