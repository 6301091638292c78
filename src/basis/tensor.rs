//! Lexicographic numbering of tensor-product nodes.
//!
//! A node of the reference element $[-1,1]^D$ with one-dimensional indices
//! $(i_0, \dots, i_{D-1})$, each in $0..n$, has the linear index
//! $i_0 + n\, i_1 + n^2 i_2$ (first index fastest).

/// Index arithmetic for `n` nodes per direction in `D` dimensions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TensorIndex<const D: usize> {
    n: usize,
}

impl<const D: usize> TensorIndex<D> {
    const DIM_OK: () = assert!(D >= 1 && D <= 3, "dimension must be 1, 2 or 3");

    /// `n` nodes per direction.
    pub const fn new(n: usize) -> Self {
        let () = Self::DIM_OK;
        Self { n }
    }

    /// Nodes per direction.
    #[inline]
    pub const fn n(&self) -> usize {
        self.n
    }

    /// Total number of nodes, $n^D$.
    #[inline]
    pub const fn len(&self) -> usize {
        self.n.pow(D as u32)
    }

    /// Whether there are no nodes.
    #[inline]
    pub const fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Stride of direction `d`, $n^d$.
    #[inline]
    pub const fn stride(&self, d: usize) -> usize {
        self.n.pow(d as u32)
    }

    /// Applies the one-dimensional $n \times n$ matrix `m` along every
    /// direction to one element's values, `components` per node
    /// (node-major, `len() * components` of them), in place: the tensor
    /// interpolation from one node set to another of the same size.
    pub(crate) fn apply_along_lines(&self, m: &crate::basis::DenseMatrix, values: &mut [f64], components: usize) {
        let n = self.n;
        let mut line = vec![0.0; n * components];
        for d in 0..D {
            let stride = self.stride(d);
            for start in (0..self.len()).filter(|i| (i / stride).is_multiple_of(n)) {
                for i in 0..n {
                    for c in 0..components {
                        line[i * components + c] =
                            (0..n).map(|j| m.get(i, j) * values[(start + j * stride) * components + c]).sum();
                    }
                }
                for i in 0..n {
                    let at = (start + i * stride) * components;
                    values[at..at + components].copy_from_slice(&line[i * components..(i + 1) * components]);
                }
            }
        }
    }

    /// Linear index of a multi-index.
    #[inline]
    pub fn linear(&self, idx: [usize; D]) -> usize {
        let mut l = 0;
        for d in (0..D).rev() {
            l = l * self.n + idx[d];
        }
        l
    }

    /// Multi-index of a linear index.
    #[inline]
    pub fn multi(&self, mut l: usize) -> [usize; D] {
        let mut idx = [0; D];
        for v in idx.iter_mut() {
            *v = l % self.n;
            l /= self.n;
        }
        idx
    }

    /// Number of nodes on one face, $n^{D-1}$.
    #[inline]
    pub const fn face_len(&self) -> usize {
        self.n.pow(D as u32 - 1)
    }

    /// The tangential directions of a face normal to direction `d`, ascending.
    pub fn tangential(d: usize) -> impl Iterator<Item = usize> {
        (0..D).filter(move |&k| k != d)
    }

    /// Volume index of face node `k` on the face normal to `d` at side `side`
    /// (0: $\xi_d = -1$, 1: $\xi_d = +1$). Face nodes are numbered
    /// lexicographically in the tangential directions (ascending).
    #[inline]
    pub fn face_to_volume(&self, d: usize, side: usize, mut k: usize) -> usize {
        let mut idx = [0; D];
        for t in 0..D {
            if t == d {
                idx[t] = side * (self.n - 1);
            } else {
                idx[t] = k % self.n;
                k /= self.n;
            }
        }
        self.linear(idx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_faces() {
        let t = TensorIndex::<3>::new(4);
        for l in 0..t.len() {
            assert_eq!(t.linear(t.multi(l)), l);
        }
        assert_eq!(t.face_to_volume(0, 1, 0), 3);
        assert_eq!(t.face_to_volume(2, 1, 5), t.linear([1, 1, 3]));
        assert_eq!(t.face_to_volume(1, 0, 6), t.linear([2, 0, 1]));
        assert_eq!(TensorIndex::<1>::new(5).face_len(), 1);
    }
}
