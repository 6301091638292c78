//! The subcell finite volume of [`super::SubcellBlending`] with a Rusanov
//! flux, from nodal parts: fused with the weak form on affine elements,
//! with nodal fluxes and wave speeds on curved ones.
//!
//! On an element whose scaled contravariant vectors $J\mathbf a^d$ are the
//! same at every node (an affine map: every Cartesian element, every
//! straight-sided parallelogram or parallelepiped), the subcell normals
//! $\mathbf n_k$ of [`super::SubcellBlending`] are that constant vector, so
//! a subcell interface flux of Rusanov form
//! $$\hat{\mathbf F}_{k-1/2} = \tfrac12\big(\tilde{\mathbf F}^d_{k-1} + \tilde{\mathbf F}^d_k\big) -
//! \tfrac12\max(\lambda^d_{k-1}, \lambda^d_k)\,(\mathbf u_k - \mathbf u_{k-1}),\qquad
//! \tilde{\mathbf F}^d_m = \mathbf F(\mathbf u_m)\,J\mathbf a^d,\quad
//! \lambda^d_m = \lambda_{\max}(\mathbf u_m, J\mathbf a^d),$$
//! is made of values of single nodes: the contravariant flux the weak form
//! already evaluates, and one wave speed per node and direction (from the
//! law's [`ConservationLaw::wave_speed_parts`], one division and one root
//! per Euler node, where the law splits it). Its
//! central part is linear in the nodal fluxes, $V^{\text{FV,c}}_i = \sum_m
//! B_{im}\tilde{\mathbf F}^d_m$ with the bidiagonal-difference matrix
//! $$B_{i,i+1} = \frac{1}{2w_i}\ (i < N),\quad B_{i,i-1} = -\frac{1}{2w_i}\ (i > 0),\quad
//! B_{ii} = \frac{[i < N] - [i > 0]}{2w_i},$$
//! so the blended volume term is one pass over the nodal fluxes with the
//! matrix $(1-\alpha)\hat D + \alpha B$ ($\hat D$ the weak-form derivative)
//! plus the dissipation $-\tfrac12\alpha\lambda(\mathbf u_k - \mathbf
//! u_{k-1})$ on the subcell interfaces. The generic path evaluates two
//! physical fluxes, two wave speeds and a subcell normal per interface
//! instead (24 interfaces per element in 2-D at $N = 3$, against 16 nodes).
//!
//! It is the same scheme as the generic path up to round-off: the
//! difference is the order of the floating-point operations and, where the
//! metric terms of the nodes differ by round-off (a Cartesian mesh's
//! metric is computed by differentiating the map), which node's value
//! stands for the constant. Tested against the generic path on affine
//! elements in 1-D, 2-D and 3-D at degrees 1–5.
//!
//! On a curved element the subcell normals vary, so the central part is
//! not a matrix on the contravariant fluxes; [`rusanov_subcell_curved`]
//! still evaluates each node's Cartesian flux $\mathbf F(\mathbf u_m)$ and
//! wave-speed parts $(\mathbf v_m, c_m)$ once, and per interface only the
//! products with $\mathbf n_k$:
//! $\hat{\mathbf F}_{k-1/2} = \tfrac12(\mathbf F_{k-1} + \mathbf F_k)\mathbf n_k -
//! \tfrac12\max_{m = k-1, k}(|\mathbf v_m\cdot\mathbf n_k| + c_m|\mathbf n_k|)\,(\mathbf u_k - \mathbf u_{k-1})$.
//! Laws without wave-speed parts, other fluxes and degrees above 5 take
//! the per-interface path of [`super::SubcellBlending`].
//!
//! The split of the Rusanov flux (Rusanov 1961, see [`crate::riemann::Rusanov`])
//! into a central and a dissipative part is the textbook one; the fusion
//! with the weak form is this library's.

use super::subcell_blending::for_each_subcell_interface;
use crate::dg::DgOperators;
use crate::dg::kernel::{LineLength, for_each_line};
use crate::dg::volume::scatter_nodal_fluxes;
use crate::equations::ConservationLaw;

/// The largest line length (degree 5) of the fused kernel; above it the
/// generic path runs (its matrices live on the stack).
pub(crate) const FUSED_MAX_LINE: usize = 6;

/// Adds, on one affine element with at most [`FUSED_MAX_LINE`] nodes per
/// direction, `fv_weight` times the Rusanov subcell finite volume and, if
/// `high` is `Some((d_weak, weight))`, `weight` times the weak-form volume
/// term with the derivative matrix `d_weak` (row-major, `n × n`) to `out`
/// (see the module documentation).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rusanov_subcell_affine<const D: usize, const NV: usize, L, N>(
    law: &L,
    op: &DgOperators,
    n: N,
    high: Option<(&[f64], f64)>,
    fv_weight: f64,
    u: &[[f64; NV]],
    metric: &[[[f64; D]; D]],
    out: &mut [[f64; NV]],
) where
    L: ConservationLaw<D, NV>,
    N: LineLength,
{
    let len = n;
    let n = n.get();
    debug_assert!(n <= FUSED_MAX_LINE);
    let nn = n.pow(D as u32);
    let (u, metric, out) = (&u[..nn], &metric[..nn], &mut out[..nn]);
    let w = &op.weights[..n];
    // The nodal-flux matrix (1 - α) D̂ + α B, weights included.
    let mut c = [0.0; FUSED_MAX_LINE * FUSED_MAX_LINE];
    if let Some((dw, a)) = high {
        for (ci, di) in c.iter_mut().zip(&dw[..n * n]) {
            *ci = a * di;
        }
    }
    for i in 0..n {
        let h = 0.5 * fv_weight / w[i];
        if i + 1 < n {
            c[i * n + i] += h;
            c[i * n + i + 1] += h;
        }
        if i > 0 {
            c[i * n + i] -= h;
            c[i * n + i - 1] -= h;
        }
    }
    // Nodal fluxes scattered along the lines through each node (as the weak form).
    scatter_nodal_fluxes(law, len, &c[..n * n], 1.0, u, metric, out);
    with_speeds::<D, _>(nn, |lambda| {
        // The largest wave speed of each node along each J a^d: one evaluation per node if the law splits it.
        let norms: [f64; D] = std::array::from_fn(|d| metric[0][d].iter().map(|v| v * v).sum::<f64>().sqrt());
        for m in 0..nn {
            lambda[m] = match law.wave_speed_parts(&u[m]) {
                Some((v, c)) => std::array::from_fn(|d| {
                    let vn: f64 = (0..D).map(|x| v[x] * metric[m][d][x]).sum();
                    vn.abs() + c * norms[d]
                }),
                None => std::array::from_fn(|d| law.max_wave_speed(&u[m], &metric[m][d])),
            };
        }
        // The dissipation on the interior subcell interfaces, line by line.
        for_each_line::<D>(n, |d, start, s| {
            for k in 1..n {
                let (l, r) = (start + (k - 1) * s, start + k * s);
                let lam = 0.5 * fv_weight * lambda[l][d].max(lambda[r][d]);
                let (a, b) = (lam / w[k - 1], lam / w[k]);
                let (ul, ur) = (u[l], u[r]);
                for v in 0..NV {
                    let jump = ur[v] - ul[v];
                    out[l][v] -= a * jump;
                    out[r][v] += b * jump;
                }
            }
        });
    });
}

/// Adds `weight` times the Rusanov subcell finite volume of one curved
/// element with at most [`FUSED_MAX_LINE`] nodes per direction to `out`,
/// from nodal parts: the Cartesian flux and the wave-speed parts of each
/// node once, then per subcell interface (normal $\mathbf n_k$ as in the
/// per-interface path) $\tfrac12(\mathbf F_{k-1} + \mathbf F_k)\mathbf n_k -
/// \tfrac12\max(|\mathbf v_{k-1}\cdot\mathbf n_k| + c_{k-1}|\mathbf n_k|, \ldots)
/// (\mathbf u_k - \mathbf u_{k-1})$. Returns false, having added nothing,
/// when the law does not split its wave speed
/// ([`ConservationLaw::wave_speed_parts`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rusanov_subcell_curved<const D: usize, const NV: usize, L, N>(
    law: &L,
    op: &DgOperators,
    n: N,
    weight: f64,
    u: &[[f64; NV]],
    metric: &[[[f64; D]; D]],
    out: &mut [[f64; NV]],
) -> bool
where
    L: ConservationLaw<D, NV>,
    N: LineLength,
{
    let len_n = n;
    let n = n.get();
    debug_assert!(n <= FUSED_MAX_LINE);
    let nn = n.pow(D as u32);
    if law.wave_speed_parts(&u[0]).is_none() {
        return false;
    }
    let (u, metric, out) = (&u[..nn], &metric[..nn], &mut out[..nn]);
    let w = &op.weights[..n];
    let identity: [[f64; D]; D] = std::array::from_fn(|d| std::array::from_fn(|x| if x == d { 1.0 } else { 0.0 }));
    with_nodal_parts::<D, NV, _>(nn, |flux, parts| {
        for m in 0..nn {
            flux[m] = law.flux_contravariant(&u[m], &identity);
            // Every node of a state the law splits splits (the law's own rule); a non-finite state gives NaN parts.
            parts[m] = law.wave_speed_parts(&u[m]).unwrap_or(([f64::NAN; D], f64::NAN));
        }
        for_each_subcell_interface(op, len_n, metric, |l, r, k, normal, len| {
            let speed = |(v, c): &([f64; D], f64)| (0..D).map(|x| v[x] * normal[x]).sum::<f64>().abs() + c * len;
            let lambda = speed(&parts[l]).max(speed(&parts[r]));
            let (a, b) = (weight / w[k - 1], weight / w[k]);
            for c in 0..NV {
                let central: f64 = (0..D).map(|x| (flux[l][x][c] + flux[r][x][c]) * normal[x]).sum();
                let f = 0.5 * (central - lambda * (u[r][c] - u[l][c]));
                out[l][c] += a * f;
                out[r][c] -= b * f;
            }
        });
    });
    true
}

/// Runs `f` on zeroed stack buffers of `len` nodal Cartesian fluxes and
/// wave-speed parts (at most [`FUSED_MAX_LINE`]³ nodes), from the smallest
/// of three size classes.
#[inline(always)]
fn with_nodal_parts<const D: usize, const NV: usize, R>(
    len: usize,
    f: impl FnOnce(&mut [[[f64; NV]; D]], &mut [([f64; D], f64)]) -> R,
) -> R {
    const MAX: usize = FUSED_MAX_LINE * FUSED_MAX_LINE * FUSED_MAX_LINE;
    let zero = ([0.0; D], 0.0);
    if len <= 16 {
        f(&mut [[[0.0; NV]; D]; 16][..len], &mut [zero; 16][..len])
    } else if len <= 64 {
        f(&mut [[[0.0; NV]; D]; 64][..len], &mut [zero; 64][..len])
    } else {
        f(&mut [[[0.0; NV]; D]; MAX][..len], &mut [zero; MAX][..len])
    }
}

/// Runs `f` on a zeroed stack buffer of `len` wave-speed rows (at most
/// [`FUSED_MAX_LINE`]³), from the smallest of three size classes, so that
/// a 2-D element does not clear the 3-D buffer.
#[inline(always)]
fn with_speeds<const D: usize, R>(len: usize, f: impl FnOnce(&mut [[f64; D]]) -> R) -> R {
    const MAX: usize = FUSED_MAX_LINE * FUSED_MAX_LINE * FUSED_MAX_LINE;
    if len <= 16 {
        f(&mut [[0.0; D]; 16][..len])
    } else if len <= 64 {
        f(&mut [[0.0; D]; 64][..len])
    } else {
        f(&mut [[0.0; D]; MAX][..len])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dg::ElementContext;
    use crate::dg::kernel::Dynamic;
    use crate::dg::shock_capturing::subcell_blending::subcell_finite_volume;
    use crate::dg::space::metric_is_constant;
    use crate::dg::{VolumeIntegral, WeakForm};
    use crate::equations::{Euler, Primitive};
    use crate::gas::IdealGas;
    use crate::riemann::Rusanov;
    use proptest::prelude::*;

    /// An Euler state at node `i` of a smooth but non-trivial field (SI magnitudes).
    fn state<const D: usize, const NV: usize>(law: &Euler<D>, i: usize, seed: f64) -> [f64; NV] {
        let s = (1.7 * i as f64 + seed).sin();
        let velocity = std::array::from_fn(|d| 300.0 * (0.9 * i as f64 + seed * (d + 1) as f64).cos());
        law.conservative(&Primitive {
            density: 1.0 + 0.6 * s,
            velocity,
            pressure: 1e5 * (1.0 + 0.5 * (2.3 * i as f64).cos()),
        })
    }

    /// The fused kernel against the generic weak form plus generic subcell
    /// finite volume on one affine element with metric `ja` at every node.
    fn compare<const D: usize, const NV: usize>(degree: usize, alpha: f64, ja: [[f64; D]; D], seed: f64) {
        let law = Euler::<D>::new(IdealGas::AIR);
        let op = DgOperators::new(degree).unwrap();
        let n = op.n();
        let nn = n.pow(D as u32);
        let u: Vec<[f64; NV]> = (0..nn).map(|i| state(&law, i, seed)).collect();
        let metric = vec![ja; nn];
        assert!(metric_is_constant(&metric));
        let mut fused = vec![[0.0; NV]; nn];
        let high = (alpha < 1.0).then(|| (op.d_weak(), 1.0 - alpha));
        rusanov_subcell_affine(&law, &op, Dynamic(n), high, alpha, &u, &metric, &mut fused);
        let mut generic = vec![[0.0; NV]; nn];
        let ctx = ElementContext::new(0, &[], true).part(&[], 1.0 - alpha);
        VolumeIntegral::<D, NV, Euler<D>>::element(&WeakForm, &law, &op, Dynamic(n), ctx, &u, &metric, &mut generic);
        subcell_finite_volume(&law, &Rusanov, &op, Dynamic(n), alpha, &u, &metric, &mut generic);
        // Scale: the largest nodal flux over the smallest weight.
        let scale = u
            .iter()
            .map(|ui| law.flux_contravariant(ui, &ja).iter().flatten().fold(0.0f64, |a, v| a.max(v.abs())))
            .fold(0.0, f64::max)
            / op.weights().iter().fold(f64::INFINITY, |a, &w| a.min(w));
        assert_close(&fused, &generic, 1e-13 * scale, &format!("D={D} N={degree} α={alpha}"));
    }

    /// Every entry of `a` within `tol` of `b`'s.
    fn assert_close<const NV: usize>(a: &[[f64; NV]], b: &[[f64; NV]], tol: f64, what: &str) {
        assert_eq!(a.len(), b.len(), "{what}");
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            for k in 0..NV {
                assert!((x[k] - y[k]).abs() <= tol, "{what} node {i} var {k}: {} against {}", x[k], y[k]);
            }
        }
    }

    /// The curved kernel against the per-interface finite volume on one
    /// element whose metric terms vary from node to node.
    fn compare_curved<const D: usize, const NV: usize>(degree: usize, weight: f64, ja: [[f64; D]; D], seed: f64) {
        let law = Euler::<D>::new(IdealGas::AIR);
        let op = DgOperators::new(degree).unwrap();
        let n = op.n();
        let nn = n.pow(D as u32);
        let u: Vec<[f64; NV]> = (0..nn).map(|i| state(&law, i, seed)).collect();
        let metric: Vec<[[f64; D]; D]> = (0..nn)
            .map(|i| {
                std::array::from_fn(|d| {
                    std::array::from_fn(|x| ja[d][x] * (1.0 + 0.2 * (0.7 * (i + d + x) as f64 + seed).sin()))
                })
            })
            .collect();
        assert!(!metric_is_constant(&metric));
        let mut nodal = vec![[0.0; NV]; nn];
        assert!(rusanov_subcell_curved(&law, &op, Dynamic(n), weight, &u, &metric, &mut nodal));
        let mut generic = vec![[0.0; NV]; nn];
        subcell_finite_volume(&law, &Rusanov, &op, Dynamic(n), weight, &u, &metric, &mut generic);
        let scale = generic.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        assert_close(&nodal, &generic, 1e-12 * scale, &format!("D={D} N={degree}"));
    }

    /// A law without wave-speed parts is left to the per-interface path.
    #[test]
    fn the_curved_kernel_declines_a_law_without_parts() {
        use crate::equations::Burgers;
        let op = DgOperators::new(2).unwrap();
        let u = vec![[1.0]; 9];
        let metric = vec![[[1.0, 0.0], [0.0, 1.0]]; 9];
        let mut out = vec![[0.0]; 9];
        assert!(!rusanov_subcell_curved(&Burgers::<2>::new(), &op, Dynamic(3), 1.0, &u, &metric, &mut out));
        assert!(out.iter().all(|o| o[0] == 0.0));
    }

    #[test]
    fn a_perturbed_metric_is_not_constant() {
        let mut metric = vec![[[2.0, 0.5], [-0.1, 1.5]]; 9];
        assert!(metric_is_constant(&metric));
        metric[4][1][0] += 1e-9;
        assert!(!metric_is_constant(&metric));
        metric[4][1][0] = f64::NAN;
        assert!(!metric_is_constant(&metric));
        assert!(!metric_is_constant::<2>(&[]));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        /// Fused and generic paths agree to round-off on affine elements
        /// (sheared, rotated, stretched) in 1-D, 2-D and 3-D at degrees 1-5,
        /// for every α in (0, 1], including α = 1 (no weak form); so do the
        /// curved kernel and the per-interface finite volume on elements
        /// whose metric varies.
        #[test]
        fn fused_kernel_is_the_generic_blend(
            degree in 1usize..=5,
            alpha in prop_oneof![Just(1.0), 1e-3f64..1.0],
            a in 0.5f64..3.0, b in -0.8f64..0.8, c in -0.8f64..0.8, e in 0.5f64..3.0,
            seed in -3.0f64..3.0,
        ) {
            compare::<1, 3>(degree, alpha, [[a]], seed);
            compare::<2, 4>(degree, alpha, [[a, b], [c, e]], seed);
            compare::<3, 5>(degree, alpha, [[a, b, 0.1], [c, e, -0.2], [0.3, b, a + e]], seed);
            compare_curved::<1, 3>(degree, alpha, [[a]], seed);
            compare_curved::<2, 4>(degree, alpha, [[a, b], [c, e]], seed);
            compare_curved::<3, 5>(degree, alpha, [[a, b, 0.1], [c, e, -0.2], [0.3, b, a + e]], seed);
        }
    }
}
