//! One-dimensional quadrature rules on the reference interval $[-1, 1]$ and
//! their tensor products.
//!
//! * [`gauss_legendre`]: $n$ points, exact for polynomials of degree $2n-1$.
//! * [`gauss_lobatto`]: $n \ge 2$ points including both end points, exact for
//!   degree $2n-3$; the collocation nodes of the DGSEM.
//!
//! Nodes are computed by Newton's method on the Legendre three-term
//! recurrence (Kopriva 2009, Algorithms 23–25), symmetrised, and accurate to a
//! few ulps for at least $n \le 64$ (tested to $10^{-15}$ against the
//! exactness of the rule up to $n = 32$).
//!
//! Reference: D. A. Kopriva, *Implementing Spectral Methods for Partial
//! Differential Equations*, Springer (2009), §1.11.

mod gauss_legendre;
mod gauss_lobatto;

pub use gauss_legendre::gauss_legendre;
pub use gauss_lobatto::gauss_lobatto;

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Errors of the quadrature rules.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum QuadratureError {
    /// A rule was asked for fewer points than it has.
    #[error("{rule} rule needs at least {min} points, asked for {n}")]
    TooFewPoints {
        /// Name of the rule.
        rule: &'static str,
        /// Points asked for.
        n: usize,
        /// Smallest valid number.
        min: usize,
    },
}

/// The family of a quadrature rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum QuadratureKind {
    /// Gauss–Legendre (interior points only).
    GaussLegendre,
    /// Gauss–Lobatto–Legendre (end points included).
    GaussLobatto,
}

/// A one-dimensional quadrature rule on $[-1, 1]$, nodes in ascending order.
#[derive(Clone, Debug, PartialEq)]
pub struct QuadratureRule {
    /// Which family the rule belongs to.
    pub kind: QuadratureKind,
    /// Nodes in ascending order.
    pub nodes: Vec<f64>,
    /// Weights, summing to 2.
    pub weights: Vec<f64>,
}

impl QuadratureRule {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the rule has no points (never true for constructed rules).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Highest polynomial degree integrated exactly.
    pub fn exact_degree(&self) -> usize {
        let n = self.len();
        match self.kind {
            QuadratureKind::GaussLegendre => 2 * n - 1,
            QuadratureKind::GaussLobatto => 2 * n - 3,
        }
    }

    /// $\int_{-1}^{1} f \approx \sum_i w_i f(x_i)$.
    pub fn integrate(&self, f: impl Fn(f64) -> f64) -> f64 {
        self.nodes.iter().zip(&self.weights).map(|(&x, &w)| w * f(x)).sum()
    }

    /// The rule mapped to the interval $[a, b]$.
    pub fn mapped(&self, a: f64, b: f64) -> QuadratureRule {
        let (m, r) = (0.5 * (a + b), 0.5 * (b - a));
        QuadratureRule {
            kind: self.kind,
            nodes: self.nodes.iter().map(|&x| m + r * x).collect(),
            weights: self.weights.iter().map(|&w| r * w).collect(),
        }
    }
}

/// Legendre polynomial $P_n(x)$ and its derivative, by the three-term recurrence
/// $(k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}$.
pub fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    if n == 0 {
        return (1.0, 0.0);
    }
    let (mut p0, mut p1) = (1.0, x);
    let (mut d0, mut d1) = (0.0, 1.0);
    for k in 1..n {
        let kf = k as f64;
        let p2 = ((2.0 * kf + 1.0) * x * p1 - kf * p0) / (kf + 1.0);
        let d2 = d0 + (2.0 * kf + 1.0) * p1;
        (p0, p1, d0, d1) = (p1, p2, d1, d2);
    }
    (p1, d1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// $\int_{-1}^1 x^k dx$.
    fn monomial_integral(k: usize) -> f64 {
        if k % 2 == 1 { 0.0 } else { 2.0 / (k as f64 + 1.0) }
    }

    /// ln(m!).
    fn ln_factorial(m: usize) -> f64 {
        (1..=m).map(|i| (i as f64).ln()).sum()
    }

    /// Remainder \int f - Q(f) of the n-point rule for f = x^(exact degree + 1).
    fn remainder_for_monomial(kind: QuadratureKind, n: usize) -> f64 {
        let nf = n as f64;
        match kind {
            // R = 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^3) f^(2n), with f^(2n) = (2n)!.
            QuadratureKind::GaussLegendre => ((2.0 * nf + 1.0) * 2f64.ln() + 4.0 * ln_factorial(n)
                - (2.0 * nf + 1.0).ln()
                - 2.0 * ln_factorial(2 * n))
            .exp(),
            // R = -n (n-1)^3 2^(2n-1) ((n-2)!)^4 / ((2n-1) ((2n-2)!)^3) f^(2n-2), f^(2n-2) = (2n-2)!.
            QuadratureKind::GaussLobatto => {
                -(nf.ln() + 3.0 * (nf - 1.0).ln() + (2.0 * nf - 1.0) * 2f64.ln() + 4.0 * ln_factorial(n - 2)
                    - (2.0 * nf - 1.0).ln()
                    - 2.0 * ln_factorial(2 * n - 2))
                .exp()
            }
        }
    }

    #[test]
    fn legendre_values() {
        // P_3(x) = (5x^3 - 3x)/2, P_3' = (15x^2 - 3)/2.
        let (p, d) = legendre_and_derivative(3, 0.3);
        assert!((p - (5.0 * 0.027 - 0.9) / 2.0).abs() < 1e-15);
        assert!((d - (15.0 * 0.09 - 3.0) / 2.0).abs() < 1e-15);
        assert_eq!(legendre_and_derivative(7, 1.0), (1.0, 28.0));
    }

    #[test]
    fn published_small_rules() {
        // Abramowitz & Stegun, Table 25.4: 3-point Gauss: ±sqrt(3/5), weights 5/9, 8/9.
        let g = gauss_legendre(3).unwrap();
        assert!((g.nodes[2] - (0.6f64).sqrt()).abs() < 4e-16);
        assert!((g.weights[0] - 5.0 / 9.0).abs() < 4e-16);
        // 4-point Lobatto: ±1, ±1/sqrt(5); weights 1/6, 5/6 (A&S 25.4.32).
        let l = gauss_lobatto(4).unwrap();
        assert_eq!(l.nodes[0], -1.0);
        assert!((l.nodes[2] - 0.2f64.sqrt()).abs() < 4e-16);
        assert!((l.weights[0] - 1.0 / 6.0).abs() < 4e-16);
        assert!((l.weights[1] - 5.0 / 6.0).abs() < 4e-16);
    }

    #[test]
    fn exactness_up_to_32_points() {
        for n in 2..=32 {
            for rule in [gauss_legendre(n).unwrap(), gauss_lobatto(n).unwrap()] {
                // Legendre moments: \int P_k = 2 δ_k0; monomials lose accuracy at high degree.
                for k in 0..=rule.exact_degree() {
                    let q = rule.integrate(|x| legendre_and_derivative(k, x).0);
                    let exact = if k == 0 { 2.0 } else { 0.0 };
                    assert!((q - exact).abs() < 2e-15, "{:?} n={n} k={k}: {q}", rule.kind);
                }
                // One degree higher, the error equals the published remainder
                // (A&S 25.4.30 for Gauss, 25.4.32 for Lobatto) applied to x^k.
                let k = rule.exact_degree() + 1;
                let q = rule.integrate(|x| x.powi(k as i32));
                let remainder = remainder_for_monomial(rule.kind, n);
                if remainder.abs() > 1e-10 {
                    let err = monomial_integral(k) - q;
                    assert!(
                        (err - remainder).abs() < 1e-15 + 1e-6 * remainder.abs(),
                        "{:?} n={n}: {err} vs {remainder}",
                        rule.kind
                    );
                }
            }
        }
    }

    #[test]
    fn invalid_sizes_are_errors() {
        assert!(gauss_legendre(0).is_err());
        assert!(gauss_lobatto(1).is_err());
    }

    proptest! {
        #[test]
        fn random_polynomials_integrate_exactly(n in 1usize..20, seed in proptest::collection::vec(-1.0f64..1.0, 40)) {
            let rule = gauss_legendre(n).unwrap();
            let deg = rule.exact_degree();
            let c = &seed[..=deg.min(39)];
            let q = rule.integrate(|x| c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck));
            let exact: f64 = c.iter().enumerate().map(|(k, &ck)| ck * monomial_integral(k)).sum();
            prop_assert!((q - exact).abs() < 1e-13);
            if n >= 2 {
                let rule = gauss_lobatto(n).unwrap();
                let c = &seed[..=rule.exact_degree().min(39)];
                let q = rule.integrate(|x| c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck));
                let exact: f64 = c.iter().enumerate().map(|(k, &ck)| ck * monomial_integral(k)).sum();
                prop_assert!((q - exact).abs() < 1e-13);
            }
        }
    }
}
