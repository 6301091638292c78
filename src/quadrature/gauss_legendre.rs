//! Gauss–Legendre quadrature: nodes are the roots of $P_n$, weights
//! $w_i = 2 / \big((1 - x_i^2)\, P_n'(x_i)^2\big)$ (Abramowitz & Stegun 25.4.29).

use super::{QuadratureError, QuadratureKind, QuadratureRule, legendre_and_derivative};

/// The $n$-point Gauss–Legendre rule on $[-1, 1]$ (exact for degree $2n - 1$).
pub fn gauss_legendre(n: usize) -> Result<QuadratureRule, QuadratureError> {
    if n == 0 {
        return Err(QuadratureError::TooFewPoints { rule: "Gauss-Legendre", n, min: 1 });
    }
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        // Initial guess (Kopriva 2009, Alg. 23): Chebyshev–Gauss nodes, descending.
        let mut x = -(std::f64::consts::PI * (2 * i + 1) as f64 / (2 * n) as f64).cos();
        for _ in 0..100 {
            let (p, d) = legendre_and_derivative(n, x);
            let dx = p / d;
            x -= dx;
            if dx.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        let (_, d) = legendre_and_derivative(n, x);
        let w = 2.0 / ((1.0 - x * x) * d * d);
        nodes[i] = x;
        nodes[n - 1 - i] = -x;
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    if n % 2 == 1 {
        nodes[n / 2] = 0.0;
    }
    Ok(QuadratureRule { kind: QuadratureKind::GaussLegendre, nodes, weights })
}
