//! The arithmetic of one step of a block of systems in component-major
//! storage (`a[c * len + j]` is component `c` of the block's system `j`):
//! Runge–Kutta start-up, Adams predictor and corrector with given weights,
//! and the dense output of one lane. Every loop runs over the lanes of one
//! component row, so the compiler vectorises it; nothing here allocates.

use super::params::MAX_ORDER;

/// Where a step reads its history: the ring of the last `k` values of $f$,
/// slot `s` at `hist[s * n * len ..]`, the newest in slot `head`.
#[derive(Clone, Copy)]
pub(crate) struct Ring<'a> {
    pub hist: &'a [f64],
    pub head: usize,
    pub k: usize,
    pub row: usize,
}

impl<'a> Ring<'a> {
    /// $f_{n-j}$ ($j = 0$ the newest) of the whole block.
    pub fn back(&self, j: usize) -> &'a [f64] {
        let s = (self.head + self.k - j) % self.k;
        &self.hist[s * self.row..(s + 1) * self.row]
    }
}

/// `out = y + Σ_j w_j a_j` over the block in one pass (the sum taken left to
/// right, so the result does not depend on how the terms are grouped into
/// passes), `w` already scaled by the step; at most [`MAX_ORDER`] + 1 terms.
pub(crate) fn combine(out: &mut [f64], y: &[f64], terms: &[(f64, &[f64])]) {
    fn pass<const K: usize>(out: &mut [f64], y: &[f64], terms: &[(f64, &[f64])]) {
        let w: [f64; K] = std::array::from_fn(|j| terms[j].0);
        let a: [&[f64]; K] = std::array::from_fn(|j| &terms[j].1[..out.len()]);
        let y = &y[..out.len()];
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = y[i];
            for j in 0..K {
                s += w[j] * a[j][i];
            }
            *o = s;
        }
    }
    match terms.len() {
        0 => out.copy_from_slice(y),
        1 => pass::<1>(out, y, terms),
        2 => pass::<2>(out, y, terms),
        3 => pass::<3>(out, y, terms),
        4 => pass::<4>(out, y, terms),
        5 => pass::<5>(out, y, terms),
        6 => pass::<6>(out, y, terms),
        n => unreachable!("{n} terms: Adams of order at most {MAX_ORDER}"),
    }
}

/// The predictor $y + h \sum_j \beta_j f_{n-j}$ into `out` (`hb[j] = h β_j`).
pub(crate) fn predict(out: &mut [f64], y: &[f64], ring: Ring<'_>, hb: &[f64]) {
    let mut terms: [(f64, &[f64]); MAX_ORDER] = [(0.0, &[]); MAX_ORDER];
    for (j, &w) in hb.iter().enumerate() {
        terms[j] = (w, ring.back(j));
    }
    combine(out, y, &terms[..hb.len()]);
}

/// The corrector $y + h(\alpha_0 f^{*} + \sum_{j \ge 1} \alpha_j f_{n+1-j})$
/// into `out`, with $f^{*}$ = `f_new` (`ha[j] = h α_j`).
pub(crate) fn correct(out: &mut [f64], y: &[f64], f_new: &[f64], ring: Ring<'_>, ha: &[f64]) {
    let mut terms: [(f64, &[f64]); MAX_ORDER] = [(0.0, &[]); MAX_ORDER];
    terms[0] = (ha[0], f_new);
    for j in 1..ha.len() {
        terms[j] = (ha[j], ring.back(j - 1));
    }
    combine(out, y, &terms[..ha.len()]);
}

/// Whether every value is finite, in one vectorisable pass ($0 \cdot v$ is
/// NaN exactly for infinite and NaN $v$).
pub(crate) fn all_finite(a: &[f64]) -> bool {
    let mut acc = [0.0f64; 4];
    let mut chunks = a.chunks_exact(4);
    for c in &mut chunks {
        for i in 0..4 {
            acc[i] += 0.0 * c[i];
        }
    }
    let rest: f64 = chunks.remainder().iter().map(|v| 0.0 * v).sum();
    acc.iter().sum::<f64>() + rest == 0.0
}

/// The classical fourth-order Runge–Kutta combination
/// $y + \frac{h}{6}(k_1 + 2k_2 + 2k_3 + k_4)$ into `out`.
pub(crate) fn rk4_combine(out: &mut [f64], y: &[f64], k: [&[f64]; 4], h: f64) {
    let (a, b) = (h / 6.0, h / 3.0);
    for (i, o) in out.iter_mut().enumerate() {
        *o = y[i] + a * k[0][i] + b * k[1][i] + b * k[2][i] + a * k[3][i];
    }
}

/// The values of one lane a step's dense output needs, gathered from the block.
pub(crate) struct LaneStep {
    pub y0: Vec<f64>,
    pub y1: Vec<f64>,
    /// $f_{n+1}, f_n, \dots, f_{n-k+2}$ ($k$ rows of `n`).
    pub f: Vec<f64>,
    pub k: usize,
    /// Whether the corrector polynomial applies (else cubic Hermite on the
    /// end values: after start-up steps).
    pub polynomial: bool,
    /// Adams–Bashforth alone: the predictor's polynomial through
    /// $f_n, \dots, f_{n-k+1}$ (rows of `f`), which ends at the new state.
    pub explicit: bool,
}

impl LaneStep {
    pub fn new(n: usize) -> Self {
        Self {
            y0: vec![0.0; n],
            y1: vec![0.0; n],
            f: vec![0.0; MAX_ORDER * n],
            k: 1,
            polynomial: false,
            explicit: false,
        }
    }

    /// Gathers lane `j` of a block of `len` lanes.
    #[allow(clippy::too_many_arguments)]
    pub fn gather(
        &mut self,
        j: usize,
        len: usize,
        y0: &[f64],
        y1: &[f64],
        f_new: &[f64],
        ring: Ring<'_>,
        poly: bool,
        explicit: bool,
    ) {
        let n = self.y0.len();
        for c in 0..n {
            self.y0[c] = y0[c * len + j];
            self.y1[c] = y1[c * len + j];
        }
        self.k = ring.k;
        self.polynomial = poly;
        self.explicit = poly && explicit;
        // Rows: f_{n+1}, f_n, ... (corrector), f_n, f_{n-1}, ... (predictor of
        // Adams-Bashforth alone), or f_{n+1}, f_n (Hermite).
        let rows = if poly { ring.k } else { 2 };
        for r in 0..rows {
            let f = match (self.explicit, r) {
                (true, _) => ring.back(r),
                (false, 0) => f_new,
                (false, _) => ring.back(r - 1),
            };
            for c in 0..n {
                self.f[r * n + c] = f[c * len + j];
            }
        }
    }

    /// The state at fraction `theta` of a step of length `h` into `out`:
    /// the integral of the corrector's interpolating polynomial through
    /// $f_{n+1}, \dots, f_{n-k+2}$ (order $k$, as the variable-step
    /// integrator's dense output), or the cubic Hermite interpolant.
    pub fn at(&self, theta: f64, h: f64, out: &mut [f64]) {
        let n = self.y0.len();
        if self.polynomial {
            let mut nodes = [0.0; MAX_ORDER];
            let mut w = [0.0; MAX_ORDER];
            let first = if self.explicit { 0.0 } else { 1.0 };
            for (r, x) in nodes.iter_mut().enumerate().take(self.k) {
                *x = first - r as f64;
            }
            super::method::lagrange_integrals(&nodes[..self.k], 0.0, theta, &mut w);
            for c in 0..n {
                out[c] = self.y0[c] + h * (0..self.k).map(|r| w[r] * self.f[r * n + c]).sum::<f64>();
            }
        } else {
            // f rows: 0 the end point's, 1 the start point's.
            super::method::hermite(theta, h, (&self.y0, &self.f[n..2 * n]), (&self.y1, &self.f[..n]), out);
        }
    }
}
