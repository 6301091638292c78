//! Linear stability of explicit Runge–Kutta methods.
//!
//! Applied to $y' = \lambda y$, an explicit $s$-stage method gives $y_{n+1} =
//! R(h\lambda) y_n$ with the stability polynomial
//! $R(z) = 1 + \sum_{k=1}^{s} \big(\mathbf b^T A^{k-1}\mathbf 1\big) z^k$
//! (Hairer & Wanner, *Solving ODEs II*, §IV.2). The real stability interval
//! is the largest $r$ with $|R(-x)| \le 1$ on $[0, r]$.

use super::ButcherTableau;
use super::adams::{AbmMode, adams_bashforth, adams_moulton, to_f64};

/// Coefficients $\gamma_0..\gamma_s$ of the stability polynomial (ascending powers).
pub fn stability_polynomial(t: &ButcherTableau) -> Vec<f64> {
    let s = t.stages();
    let mut v = vec![1.0; s]; // A^{k-1} 1
    let mut coeffs = vec![1.0];
    for _ in 0..s {
        coeffs.push(t.b.iter().zip(&v).map(|(b, x)| b * x).sum());
        v = (0..s).map(|i| (0..s).map(|j| t.a(i, j) * v[j]).sum()).collect();
    }
    coeffs
}

/// $R(z)$ for real $z$.
pub fn eval_polynomial(coeffs: &[f64], z: f64) -> f64 {
    coeffs.iter().rev().fold(0.0, |acc, &c| acc * z + c)
}

/// The largest $r$ such that $|g(-x)| \le 1$ for $x \in [0, r]$, where `g` is
/// an amplification factor; searched up to `x_max` with step `dx`, then
/// refined by bisection to about $10^{-10}$.
pub fn real_stability_interval(g: impl Fn(f64) -> f64, x_max: f64, dx: f64) -> f64 {
    let unstable = |x: f64| g(-x).abs() > 1.0 + 1e-12;
    let mut x = 0.0;
    while x < x_max {
        let next = x + dx;
        if unstable(next) {
            let (mut lo, mut hi) = (x, next);
            while hi - lo > 1e-11 {
                let mid = 0.5 * (lo + hi);
                if unstable(mid) { hi = mid } else { lo = mid }
            }
            return lo;
        }
        x = next;
    }
    x_max
}

/// The real stability interval of a tableau.
pub fn tableau_real_stability_interval(t: &ButcherTableau) -> f64 {
    let p = stability_polynomial(t);
    let s = t.stages() as f64;
    real_stability_interval(|z| eval_polynomial(&p, z), 2.0 * s * s + 1.0, 1e-4)
}

/// Which Adams scheme a stability computation is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AdamsScheme {
    /// Adams–Bashforth alone (explicit multistep).
    Bashforth,
    /// Adams–Moulton alone (implicit, solved exactly).
    Moulton,
    /// The predictor–corrector pair in a mode.
    PredictorCorrector(AbmMode),
}

/// The linear map of one constant step of an Adams scheme of order `k` applied
/// to $y' = \lambda y$, $z = h\lambda$, on the state $(y_n, z y_n, z y_{n-1},
/// \dots)$ = $(y_n, hf_n, \dots, hf_{n-k+1})$; row-major $(k+1) \times (k+1)$.
pub fn adams_step_matrix(k: usize, scheme: AdamsScheme, z: f64) -> Vec<f64> {
    let dim = k + 1;
    let beta: Vec<f64> = adams_bashforth(k).into_iter().map(to_f64).collect();
    let gamma: Vec<f64> = adams_moulton(k).into_iter().map(to_f64).collect();
    let mut m = vec![0.0; dim * dim];
    for col in 0..dim {
        let mut s = vec![0.0; dim];
        s[col] = 1.0;
        let (y, hist) = (s[0], &s[1..]);
        // Sum over the history part of the corrector: gamma_j hf_{n+1-j}, j >= 1.
        let am_hist: f64 = (1..k).map(|j| gamma[j] * hist[j - 1]).sum();
        let (y_new, hf_new) = match scheme {
            AdamsScheme::Bashforth => {
                let y1 = y + (0..k).map(|j| beta[j] * hist[j]).sum::<f64>();
                (y1, z * y1)
            }
            AdamsScheme::Moulton => {
                let y1 = (y + am_hist) / (1.0 - gamma[0] * z);
                (y1, z * y1)
            }
            AdamsScheme::PredictorCorrector(mode) => {
                let mut yc = y + (0..k).map(|j| beta[j] * hist[j]).sum::<f64>();
                let corrections = match mode {
                    AbmMode::Explicit => 0,
                    AbmMode::Pec | AbmMode::Pece => 1,
                    AbmMode::Iterated(m) => m as usize,
                };
                let mut hf = z * yc;
                for _ in 0..corrections {
                    hf = z * yc;
                    yc = y + gamma[0] * hf + am_hist;
                }
                match mode {
                    AbmMode::Pec => (yc, hf),
                    _ => (yc, z * yc),
                }
            }
        };
        let mut out = vec![0.0; dim];
        out[0] = y_new;
        out[1] = hf_new;
        out[2..dim].copy_from_slice(&hist[..dim - 2]);
        for row in 0..dim {
            m[row * dim + col] = out[row];
        }
    }
    m
}

/// Spectral radius of a small square matrix (row-major), from
/// $\|M^{2^{j}}\|^{2^{-j}}$ with renormalisation (Gelfand's formula), to
/// about $10^{-6}$ relative for the matrices here.
pub fn spectral_radius(m: &[f64], dim: usize) -> f64 {
    let mut a = m.to_vec();
    let mut log_scale = 0.0;
    let squarings = 24;
    for _ in 0..squarings {
        let mut b = vec![0.0; dim * dim];
        for i in 0..dim {
            for k in 0..dim {
                let aik = a[i * dim + k];
                if aik != 0.0 {
                    for j in 0..dim {
                        b[i * dim + j] += aik * a[k * dim + j];
                    }
                }
            }
        }
        let norm = b.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm == 0.0 || !norm.is_finite() {
            return if norm == 0.0 { 0.0 } else { f64::INFINITY };
        }
        log_scale = 2.0 * log_scale + norm.ln();
        a = b.iter().map(|v| v / norm).collect();
    }
    (log_scale / 2f64.powi(squarings)).exp()
}

/// Real stability interval of an Adams scheme of order `k`: the largest $r$
/// with spectral radius $\le 1$ on $z \in [-r, 0]$.
pub fn adams_real_stability_interval(k: usize, scheme: AdamsScheme) -> f64 {
    let dim = k + 1;
    // Gelfand's formula overestimates slightly at defective eigenvalues: allow 1e-6.
    let rho = |z: f64| spectral_radius(&adams_step_matrix(k, scheme, z), dim);
    let g = |z: f64| if rho(z) <= 1.0 + 1e-6 { 1.0 } else { 2.0 };
    real_stability_interval(g, 20.0, 1e-3)
}
