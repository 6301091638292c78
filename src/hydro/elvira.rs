//! ELVIRA interface normals: the PLIC normal that reproduces lines (2-D) and
//! planes (3-D) exactly.
//!
//! Pilliod & Puckett, *Second-order accurate volume-of-fluid algorithms for
//! tracking material interfaces*, J. Comput. Phys. 199 (2004) 465–502, §3:
//! an interface reconstruction is second-order accurate when it reproduces
//! lines exactly; Youngs' normal does not (its error at a line depends on
//! the angle, not on the cell size) and is first order.
//!
//! **Candidates.** For each direction $d$ across which the material's
//! column sums change, the column heights
//! $H(\mathbf t) = \sum_{o_d\in\{-1,0,1\}} f(\mathbf t + o_d\mathbf e_d)$ at the
//! tangential offsets $\mathbf t$ give the interface slope along each other
//! direction $e$ by a backward, a central or a forward difference,
//! $m_e \in \{H_0 - H_{-1},\ (H_1 - H_{-1})/2,\ H_1 - H_0\}$ (offsets along $e$,
//! zero along the others); with $\sigma = \operatorname{sgn}(\sum_{o_d=-1} f - \sum_{o_d=1} f)$
//! ($+1$ when the material lies on the low side) the candidate normal is
//! $\mathbf n = \sigma\,\mathbf e_d - \sum_{e\ne d} m_e\,\mathbf e_e$, pointing
//! out of the material as in [`super::plic`]. That is 6 candidates in 2-D
//! (Pilliod & Puckett's set) and 27 in 3-D (the same construction with both
//! tangential slopes; the paper's 3-D remark).
//!
//! **Choice.** Each candidate's plane is placed in the centre cell at its
//! volume fraction, extended over the $3^D$ block, and the candidate whose
//! plane's fractions in the block differ least from the data (sum of squared
//! differences) is taken; Youngs' normal is one more candidate, so the fit is
//! never worse than Youngs' (by construction). A line through the centre
//! cell is reproduced exactly (its backward or forward heights stay inside
//! the block along its steeper direction); in 3-D a plane through the centre
//! cell is, when its slopes along the tangential directions of its steepest
//! one are at most 1/2 (unit tests and proptests). Steeper diagonal planes
//! can saturate the columns, and the best
//! fit of the candidates is taken.

use super::plic::{Plane, youngs_normal};

/// Entries of the largest stencil here ($3^3$: D ≤ 3).
const MAX_STENCIL: usize = 27;

/// Offset of stencil entry `k` (base-3 digits, −1..=1 per direction).
fn offset<const D: usize>(k: usize) -> [isize; D] {
    let mut r = k;
    std::array::from_fn(|_| {
        let o = (r % 3) as isize - 1;
        r /= 3;
        o
    })
}

/// Stencil entry of `offset`.
fn entry<const D: usize>(o: [isize; D]) -> usize {
    (0..D).rev().fold(0, |acc, d| acc * 3 + (o[d] + 1) as usize)
}

/// ELVIRA's normal (unit 1-norm, pointing out of the material) from
/// `f(offset)`, the volume fraction of the neighbour at `offset` ∈ {−1, 0, 1}^D;
/// `None` when the stencil has no gradient (as [`youngs_normal`]). In 1-D
/// it is Youngs' normal (the sign of the difference); above 3-D (no
/// hydrocode grid has one) it falls back to Youngs' normal too.
pub fn elvira_normal<const D: usize>(f: impl Fn([isize; D]) -> f64) -> Option<[f64; D]> {
    if D == 1 || D > 3 {
        return youngs_normal(f);
    }
    let count = 3usize.pow(D as u32);
    let mut v = [0.0; MAX_STENCIL];
    for (k, x) in v.iter_mut().enumerate().take(count) {
        *x = f(offset::<D>(k));
    }
    let centre = v[entry::<D>([0; D])];
    let mut best: Option<([f64; D], f64)> = None;
    let mut consider = |n: [f64; D]| {
        let norm: f64 = n.iter().map(|x| x.abs()).sum();
        if !(norm > 0.0 && norm.is_finite()) {
            return;
        }
        let n = n.map(|x| x / norm);
        let plane = Plane::from_fraction(n, centre);
        let mut misfit = 0.0;
        for (k, &x) in v.iter().enumerate().take(count) {
            let o = offset::<D>(k).map(|x| x as f64);
            let hi = o.map(|x| x + 1.0);
            misfit += (plane.volume_in(o, hi) - x).powi(2);
        }
        if best.is_none_or(|(_, m)| misfit < m) {
            best = Some((n, misfit));
        }
    };
    for d in 0..D {
        // Column heights along d at each tangential offset (the d digit zero).
        let height = |t: [isize; D]| -> f64 {
            (-1..=1)
                .map(|o| {
                    let mut p = t;
                    p[d] = o;
                    v[entry::<D>(p)]
                })
                .sum()
        };
        let side = |o: isize| -> f64 { (0..count).filter(|&k| offset::<D>(k)[d] == o).map(|k| v[k]).sum() };
        let difference = side(-1) - side(1);
        if difference.abs() <= 1e-12 * count as f64 {
            continue;
        }
        let sigma = difference.signum();
        // The tangential directions and their three slopes.
        let mut slopes = [[0.0; 3]; 3];
        let mut tangential = [0usize; 2];
        let mut nt = 0;
        for e in (0..D).filter(|&e| e != d) {
            let at = |o: isize| {
                let mut t = [0isize; D];
                t[e] = o;
                height(t)
            };
            let (lo, mid, hi) = (at(-1), at(0), at(1));
            slopes[nt] = [mid - lo, 0.5 * (hi - lo), hi - mid];
            tangential[nt] = e;
            nt += 1;
        }
        for combo in 0..3usize.pow(nt as u32) {
            let mut n = [0.0; D];
            n[d] = sigma;
            let mut r = combo;
            for (j, &e) in tangential.iter().enumerate().take(nt) {
                n[e] = -slopes[j][r % 3];
                r /= 3;
            }
            consider(n);
        }
    }
    if let Some(youngs) = youngs_normal(|o| v[entry::<D>(o)]) {
        consider(youngs);
    }
    best.map(|(n, _)| n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Fractions of the half-space `{n·x <= alpha}` (centre-cell coordinates) in the 3^D block.
    fn block<const D: usize>(n: [f64; D], alpha: f64) -> impl Fn([isize; D]) -> f64 {
        move |o| Plane { n, alpha }.volume_in(o.map(|x| x as f64), o.map(|x| x as f64 + 1.0))
    }

    fn unit<const D: usize>(n: [f64; D]) -> [f64; D] {
        let s: f64 = n.iter().map(|x| x.abs()).sum();
        n.map(|x| x / s)
    }

    #[test]
    fn youngs_misses_a_line_that_elvira_reproduces() {
        // y <= 0.25 + 0.6 (x - 0.5): the normal (-0.6, 1), 1-normalised.
        let n = unit([-0.6, 1.0]);
        let alpha = 0.5 * n[0] + 0.25 * n[1];
        let e = elvira_normal::<2>(block(n, alpha)).unwrap();
        let y = youngs_normal::<2>(block(n, alpha)).unwrap();
        assert!((e[0] - n[0]).abs() < 1e-10 && (e[1] - n[1]).abs() < 1e-10, "{e:?} vs {n:?}");
        // Youngs' stencil does not reproduce it (a first-order normal).
        assert!((y[0] - n[0]).abs() > 1e-3, "Youngs {y:?} vs {n:?}");
    }

    proptest! {
        #[test]
        fn lines_through_the_centre_cell_are_reproduced(
            angle in 0.0..std::f64::consts::TAU, f in 0.05..0.95f64
        ) {
            let n = unit([angle.cos(), angle.sin()]);
            let alpha = Plane::from_fraction(n, f).alpha;
            let e = elvira_normal::<2>(block(n, alpha)).unwrap();
            prop_assert!((0..2).all(|i| (e[i] - n[i]).abs() < 1e-8), "{e:?} vs {n:?}");
        }

        #[test]
        fn planes_through_the_centre_cell_are_reproduced(
            d in 0usize..3, up in proptest::bool::ANY, m1 in -0.5..0.5f64, m2 in -0.5..0.5f64,
            zc in 0.05..0.95f64, t1 in 0.0..1.0f64, t2 in 0.0..1.0f64
        ) {
            // Material on one side of x_d = zc + m1 (x_e1 - t1) + m2 (x_e2 - t2): through (t1, t2, zc).
            let (e1, e2) = ((d + 1) % 3, (d + 2) % 3);
            let sigma = if up { -1.0 } else { 1.0 };
            let mut n = [0.0; 3];
            n[d] = sigma;
            n[e1] = -sigma * m1;
            n[e2] = -sigma * m2;
            let n = unit(n);
            let mut x = [0.0; 3];
            x[d] = zc;
            x[e1] = t1;
            x[e2] = t2;
            let alpha: f64 = (0..3).map(|i| n[i] * x[i]).sum();
            let e = elvira_normal::<3>(block(n, alpha)).unwrap();
            prop_assert!((0..3).all(|i| (e[i] - n[i]).abs() < 1e-8), "{e:?} vs {n:?}");
        }

        #[test]
        fn the_fit_is_never_worse_than_youngs(
            a in 0.0..std::f64::consts::TAU, b in 0.0..std::f64::consts::PI, f in 0.01..0.99f64
        ) {
            let n = unit([b.sin() * a.cos(), b.sin() * a.sin(), b.cos()]);
            let alpha = Plane::from_fraction(n, f).alpha;
            let data = block(n, alpha);
            let misfit = |c: [f64; 3]| -> f64 {
                let p = Plane::from_fraction(c, f);
                (0..27).map(|k| {
                    let o = offset::<3>(k).map(|x| x as f64);
                    (p.volume_in(o, o.map(|x| x + 1.0)) - data(offset::<3>(k))).powi(2)
                }).sum()
            };
            let e = elvira_normal::<3>(&data).unwrap();
            let y = youngs_normal::<3>(&data).unwrap();
            prop_assert!(misfit(e) <= misfit(y) + 1e-15, "{} > {}", misfit(e), misfit(y));
        }
    }

    #[test]
    fn a_flat_stencil_has_no_normal() {
        assert!(elvira_normal::<2>(|_| 0.4).is_none());
        assert!(elvira_normal::<3>(|_| 1.0).is_none());
    }
}
