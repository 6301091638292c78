//! Adams–Bashforth and Adams–Moulton coefficients from their defining
//! integrals, in exact rational arithmetic.
//!
//! The order-$p$ Adams–Bashforth method interpolates $f$ at $t_n, \dots,
//! t_{n-p+1}$; with $s = (t - t_n)/h$ its weights are
//! $$\beta_j = \int_0^1 \ell_j(s)\,ds,\qquad \ell_j(s) = \prod_{i \ne j} \frac{s + i}{i - j},\quad j = 0..p-1,$$
//! for $f_{n-j}$. The order-$p$ Adams–Moulton method interpolates at
//! $t_{n+1}, \dots, t_{n-p+2}$ (nodes $s = 1, 0, \dots, -(p-2)$), weights for
//! $f_{n+1-j}$. The local error constants are
//! $C^{AB}_{p+1} = \frac{1}{p!}\int_0^1 \prod_{i=0}^{p-1}(s + i)\,ds$ and
//! $C^{AM}_{p+1} = \frac{1}{p!}\int_0^1 \prod_{i=-1}^{p-2}(s + i)\,ds$
//! (Hairer, Nørsett & Wanner, *Solving ODEs I*, §III.1, Tables 1.1 and 1.2).

use num_rational::Ratio;

/// A rational number with 128-bit parts (ample for orders up to 12).
pub type Rational = Ratio<i128>;

/// A polynomial with rational coefficients, ascending powers.
type Poly = Vec<Rational>;

fn mul_linear(p: &Poly, a: Rational) -> Poly {
    // p(s) * (s + a)
    let mut out = vec![Rational::from_integer(0); p.len() + 1];
    for (k, &c) in p.iter().enumerate() {
        out[k] += c * a;
        out[k + 1] += c;
    }
    out
}

fn integrate(p: &Poly, lo: Rational, hi: Rational) -> Rational {
    let mut acc = Rational::from_integer(0);
    for (k, &c) in p.iter().enumerate() {
        let e = (k + 1) as u32;
        let den = Rational::from_integer((k + 1) as i128);
        acc += c * (pow(hi, e) - pow(lo, e)) / den;
    }
    acc
}

fn pow(x: Rational, e: u32) -> Rational {
    (0..e).fold(Rational::from_integer(1), |a, _| a * x)
}

/// Weights $\int_0^1 \ell_j$ of the Lagrange basis on integer nodes `nodes`.
fn lagrange_weights(nodes: &[i128]) -> Vec<Rational> {
    (0..nodes.len())
        .map(|j| {
            let mut p: Poly = vec![Rational::from_integer(1)];
            let mut den = Rational::from_integer(1);
            for (i, &xi) in nodes.iter().enumerate() {
                if i != j {
                    p = mul_linear(&p, Rational::from_integer(-xi));
                    den *= Rational::from_integer(nodes[j] - xi);
                }
            }
            integrate(&p, Rational::from_integer(0), Rational::from_integer(1)) / den
        })
        .collect()
}

/// Adams–Bashforth weights of order `p` (1 ≤ p ≤ 12) for $f_n, f_{n-1}, \dots$.
pub fn adams_bashforth(p: usize) -> Vec<Rational> {
    assert!((1..=12).contains(&p), "Adams-Bashforth order {p} outside 1..=12");
    lagrange_weights(&(0..p as i128).map(|i| -i).collect::<Vec<_>>())
}

/// Adams–Moulton weights of order `p` (1 ≤ p ≤ 12) for $f_{n+1}, f_n, \dots$.
/// Order 1 is backward Euler, order 2 the trapezoidal rule.
pub fn adams_moulton(p: usize) -> Vec<Rational> {
    assert!((1..=12).contains(&p), "Adams-Moulton order {p} outside 1..=12");
    lagrange_weights(&(0..p as i128).map(|i| 1 - i).collect::<Vec<_>>())
}

fn factorial(p: usize) -> Rational {
    Rational::from_integer((1..=p as i128).product())
}

/// Local error constant $C^{AB}_{p+1}$.
pub fn adams_bashforth_error_constant(p: usize) -> Rational {
    let poly = (0..p as i128).fold(vec![Rational::from_integer(1)], |q, i| mul_linear(&q, Rational::from_integer(i)));
    integrate(&poly, Rational::from_integer(0), Rational::from_integer(1)) / factorial(p)
}

/// Local error constant $C^{AM}_{p+1}$.
pub fn adams_moulton_error_constant(p: usize) -> Rational {
    let poly =
        (-1..p as i128 - 1).fold(vec![Rational::from_integer(1)], |q, i| mul_linear(&q, Rational::from_integer(i)));
    integrate(&poly, Rational::from_integer(0), Rational::from_integer(1)) / factorial(p)
}

/// A rational as `f64`.
pub fn to_f64(r: Rational) -> f64 {
    *r.numer() as f64 / *r.denom() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d)
    }

    #[test]
    fn published_tables() {
        // Hairer-Norsett-Wanner I, Tables III.1.1 and III.1.2.
        assert_eq!(adams_bashforth(1), vec![r(1, 1)]);
        assert_eq!(adams_bashforth(2), vec![r(3, 2), r(-1, 2)]);
        assert_eq!(adams_bashforth(3), vec![r(23, 12), r(-16, 12), r(5, 12)]);
        assert_eq!(adams_bashforth(4), vec![r(55, 24), r(-59, 24), r(37, 24), r(-9, 24)]);
        assert_eq!(adams_bashforth(5), vec![r(1901, 720), r(-2774, 720), r(2616, 720), r(-1274, 720), r(251, 720)]);
        assert_eq!(adams_moulton(1), vec![r(1, 1)]);
        assert_eq!(adams_moulton(2), vec![r(1, 2), r(1, 2)]);
        assert_eq!(adams_moulton(3), vec![r(5, 12), r(8, 12), r(-1, 12)]);
        assert_eq!(adams_moulton(4), vec![r(9, 24), r(19, 24), r(-5, 24), r(1, 24)]);
        assert_eq!(adams_moulton(5), vec![r(251, 720), r(646, 720), r(-264, 720), r(106, 720), r(-19, 720)]);
        // Error constants: AB4 251/720, AM4 -19/720, AB2 5/12, AM2 -1/12.
        assert_eq!(adams_bashforth_error_constant(4), r(251, 720));
        assert_eq!(adams_moulton_error_constant(4), r(-19, 720));
        assert_eq!(adams_bashforth_error_constant(2), r(5, 12));
        assert_eq!(adams_moulton_error_constant(2), r(-1, 12));
        for p in 1..=12 {
            let s: Rational = adams_bashforth(p).iter().sum();
            assert_eq!(s, r(1, 1), "AB{p} weights sum to 1");
            let s: Rational = adams_moulton(p).iter().sum();
            assert_eq!(s, r(1, 1), "AM{p} weights sum to 1");
        }
    }
}
