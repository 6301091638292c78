//! Gauss–Lobatto–Legendre (LGL) quadrature: nodes $\pm 1$ and the roots of
//! $P_N'$ with $N = n - 1$, weights $w_i = 2 / \big(N (N+1) P_N(x_i)^2\big)$
//! (Abramowitz & Stegun 25.4.32). The interior nodes are found by Newton's
//! method on $q = P_{N+1} - P_{N-1}$, which vanishes at the LGL nodes
//! (Kopriva 2009, Alg. 25).

use super::{QuadratureError, QuadratureKind, QuadratureRule, legendre_and_derivative};

/// The $n$-point Gauss–Lobatto–Legendre rule on $[-1, 1]$, $n \ge 2$ (exact for
/// degree $2n - 3$).
pub fn gauss_lobatto(n: usize) -> Result<QuadratureRule, QuadratureError> {
    if n < 2 {
        return Err(QuadratureError::TooFewPoints { rule: "Gauss-Lobatto", n, min: 2 });
    }
    let big_n = n - 1;
    let nf = big_n as f64;
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    nodes[0] = -1.0;
    nodes[big_n] = 1.0;
    weights[0] = 2.0 / (nf * (nf + 1.0));
    weights[big_n] = weights[0];
    for i in 1..n.div_ceil(2) {
        // Initial guess (Kopriva 2009, Alg. 25), descending to ascending.
        let mut x = -(std::f64::consts::PI * (i as f64 + 0.25) / nf
            - 3.0 / (8.0 * nf * std::f64::consts::PI * (i as f64 + 0.25)))
            .cos();
        for _ in 0..100 {
            let (pp, dp) = legendre_and_derivative(big_n + 1, x);
            let (pm, dm) = legendre_and_derivative(big_n - 1, x);
            let dx = (pp - pm) / (dp - dm);
            x -= dx;
            if dx.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        let (p, _) = legendre_and_derivative(big_n, x);
        let w = 2.0 / (nf * (nf + 1.0) * p * p);
        nodes[i] = x;
        nodes[big_n - i] = -x;
        weights[i] = w;
        weights[big_n - i] = w;
    }
    if n % 2 == 1 {
        nodes[n / 2] = 0.0;
    }
    Ok(QuadratureRule { kind: QuadratureKind::GaussLobatto, nodes, weights })
}
