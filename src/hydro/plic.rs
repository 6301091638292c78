//! Piecewise-linear interface calculation (PLIC): Youngs' normals, the plane
//! constant from a volume fraction, and the material volume in a flux slab.
//!
//! In a cell mapped to the unit box $[0, 1]^D$, a material of volume fraction
//! $f$ occupies $\{\xi : n\cdot\xi \le \alpha\}$ with $n = -\nabla f$ (the
//! normal points out of the material).
//!
//! * **Normal** (Youngs 1982, in Morton & Baines (eds.), *Numerical Methods
//!   for Fluid Dynamics*, 273–285): central differences of $f$ over the
//!   $3^D$ stencil, weighted 1–2(–4) across the other directions (the weights
//!   are the product of 2 for a centred and 1 for an offset neighbour), in
//!   cell-normalised coordinates (so the grid spacing cancels).
//! * **Volume under a plane** in a box $[0, a_1]\times\dots\times[0, a_D]$ for
//!   $m_i = |n_i| > 0$ (after reflecting the directions with $n_i < 0$), by
//!   inclusion–exclusion over the box's vertices $v$:
//!   $$V(\alpha) = \frac{1}{D!\,\prod_i m_i}\sum_{v\in\{0,1\}^D} (-1)^{|v|}\,\max\big(0,\ \alpha - \textstyle\sum_i v_i m_i a_i\big)^D,$$
//!   the closed form behind Scardovelli & Zaleski (JCP 164 (2000) 228) for any
//!   $D$. Components with $m_i a_i$ below $10^{-7}$ of the largest are dropped
//!   (the plane is parallel to that axis; the factor $a_i$ remains), which
//!   keeps the cancellation error in the sum below about $10^{-9}$.
//! * **Plane constant**: $V(\alpha) = f$ is solved by Newton's method
//!   safeguarded by bisection on $[0, \sum m_i]$ ($V$ is monotone, its
//!   derivative is the cut area).

/// Components of the normal below this fraction of the largest are treated as zero.
const DROP: f64 = 1e-7;

/// Youngs' normal in cell-normalised coordinates from `f(offset)`, the
/// volume fraction of the neighbour at `offset` ∈ {−1, 0, 1}^D, normalised
/// to unit 1-norm; `None` when the stencil has no gradient beyond round-off.
pub fn youngs_normal<const D: usize>(f: impl Fn([isize; D]) -> f64) -> Option<[f64; D]> {
    let mut n = [0.0; D];
    let mut scale = 0.0;
    let count = 3usize.pow(D as u32);
    for k in 0..count {
        let mut off = [0isize; D];
        let mut r = k;
        for d in 0..D {
            off[d] = (r % 3) as isize - 1;
            r /= 3;
        }
        let v = f(off);
        for d in 0..D {
            if off[d] == 0 {
                continue;
            }
            let mut w = 1.0;
            for e in 0..D {
                if e != d && off[e] == 0 {
                    w *= 2.0;
                }
            }
            n[d] -= w * off[d] as f64 * v;
            scale += w * v.abs();
        }
    }
    let norm: f64 = n.iter().map(|x| x.abs()).sum();
    // A flat stencil (no gradient beyond round-off) has no normal.
    if norm > 1e-12 * scale && norm.is_finite() { Some(n.map(|x| x / norm)) } else { None }
}

/// Volume of `{x : m·x <= alpha}` in the box `[0, a]` for `m_i >= 0`.
pub fn volume_below_plane<const D: usize>(m: [f64; D], alpha: f64, a: [f64; D]) -> f64 {
    let box_volume: f64 = a.iter().product();
    if box_volume <= 0.0 {
        return 0.0;
    }
    let scale = (0..D).map(|i| m[i] * a[i]).fold(0.0, f64::max);
    if scale <= 0.0 {
        // No plane: everything or nothing below.
        return if alpha >= 0.0 { box_volume } else { 0.0 };
    }
    // The active directions (the others only contribute their length).
    let mut mm = [0.0; D];
    let mut aa = [0.0; D];
    let mut k = 0;
    let mut passive = 1.0;
    for i in 0..D {
        if m[i] * a[i] > DROP * scale {
            mm[k] = m[i];
            aa[k] = a[i];
            k += 1;
        } else {
            passive *= a[i];
        }
    }
    let total: f64 = (0..k).map(|i| mm[i] * aa[i]).sum();
    if alpha <= 0.0 {
        return 0.0;
    }
    if alpha >= total {
        return box_volume;
    }
    // Use the complement for alpha above half the range: fewer terms and less cancellation.
    let (al, flip) = if alpha > 0.5 * total { (total - alpha, true) } else { (alpha, false) };
    let mut sum = 0.0;
    for v in 0..(1usize << k) {
        let mut s = al;
        for i in 0..k {
            if (v >> i) & 1 == 1 {
                s -= mm[i] * aa[i];
            }
        }
        if s > 0.0 {
            let sign = if v.count_ones() % 2 == 0 { 1.0 } else { -1.0 };
            sum += sign * s.powi(k as i32);
        }
    }
    let mut fact = 1.0;
    let mut prod = 1.0;
    for i in 0..k {
        fact *= (i + 1) as f64;
        prod *= mm[i];
    }
    let active_box: f64 = (0..k).map(|i| aa[i]).product();
    let below = (sum / (fact * prod)).clamp(0.0, active_box);
    passive * if flip { active_box - below } else { below }
}

/// Area of the cut `{m·x = alpha}` in the box, per unit of `alpha` (dV/dα).
fn cut_rate<const D: usize>(m: [f64; D], alpha: f64, a: [f64; D]) -> f64 {
    let eps = 1e-7 * (0..D).map(|i| m[i] * a[i]).sum::<f64>().max(f64::MIN_POSITIVE);
    (volume_below_plane(m, alpha + eps, a) - volume_below_plane(m, alpha - eps, a)) / (2.0 * eps)
}

/// The plane constant α with `volume_below_plane(m, α, [1; D]) = f` for a
/// normal with `m_i >= 0`, `f` in [0, 1].
pub fn plane_constant<const D: usize>(m: [f64; D], f: f64) -> f64 {
    let one = [1.0; D];
    let total: f64 = m.iter().sum();
    if f <= 0.0 {
        return 0.0;
    }
    if f >= 1.0 {
        return total;
    }
    let (mut lo, mut hi) = (0.0, total);
    // Start from the linear guess.
    let mut alpha = f * total;
    for _ in 0..100 {
        let v = volume_below_plane(m, alpha, one) - f;
        if v.abs() <= 1e-14 {
            break;
        }
        if v > 0.0 {
            hi = alpha;
        } else {
            lo = alpha;
        }
        let slope = cut_rate(m, alpha, one);
        let newton = if slope > 0.0 { alpha - v / slope } else { f64::NAN };
        alpha = if newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if hi - lo <= 1e-15 * total {
            break;
        }
    }
    alpha
}

/// A material's plane in the unit cell: outward normal `n` (any signs) and
/// constant α, `{ξ : n·ξ <= α}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane<const D: usize> {
    /// The normal (cell-normalised coordinates).
    pub n: [f64; D],
    /// The constant.
    pub alpha: f64,
}

impl<const D: usize> Plane<D> {
    /// The plane with normal `n` that cuts volume fraction `f` off the unit cell.
    pub fn from_fraction(n: [f64; D], f: f64) -> Self {
        let m = n.map(f64::abs);
        let shift: f64 = (0..D).filter(|&i| n[i] < 0.0).map(|i| n[i]).sum();
        // Reflected frame: sum |n_i| xi'_i <= alpha - shift.
        Self { n, alpha: plane_constant(m, f) + shift }
    }

    /// Volume (fraction of the unit cell) below the plane inside the sub-box `[lo, hi]` ⊂ [0, 1]^D.
    pub fn volume_in(&self, lo: [f64; D], hi: [f64; D]) -> f64 {
        let mut m = [0.0; D];
        let mut a = [0.0; D];
        let mut alpha = self.alpha;
        for i in 0..D {
            a[i] = hi[i] - lo[i];
            if self.n[i] >= 0.0 {
                m[i] = self.n[i];
                alpha -= self.n[i] * lo[i];
            } else {
                // xi = hi - xi'' with xi'' in [0, a]: n xi = n hi + |n| xi''.
                m[i] = -self.n[i];
                alpha -= self.n[i] * hi[i];
            }
        }
        volume_below_plane(m, alpha, a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn two_dimensional_volumes_match_the_scardovelli_zaleski_closed_form() {
        // SZ00 in 2-D with m1 <= m2, m1 + m2 = 1 on the unit square.
        let sz = |m1: f64, m2: f64, alpha: f64| -> f64 {
            if alpha <= m1 {
                alpha * alpha / (2.0 * m1 * m2)
            } else if alpha <= m2 {
                (alpha - 0.5 * m1) / m2
            } else {
                1.0 - (1.0 - alpha).powi(2) / (2.0 * m1 * m2)
            }
        };
        for &(m1, alpha) in &[(0.2, 0.1), (0.2, 0.5), (0.2, 0.9), (0.5, 0.3), (0.5, 0.7), (0.01, 0.5)] {
            let m2 = 1.0 - m1;
            let v = volume_below_plane([m1, m2], alpha, [1.0, 1.0]);
            assert!((v - sz(m1, m2, alpha)).abs() < 1e-12, "{m1} {alpha}: {v}");
        }
    }

    #[test]
    fn three_dimensional_corner_and_slab_volumes() {
        // A corner tetrahedron: alpha^3 / (6 m1 m2 m3).
        let v = volume_below_plane([1.0, 1.0, 1.0], 0.5, [1.0; 3]);
        assert!((v - 0.125 / 6.0).abs() < 1e-14);
        // A plane parallel to two axes: a slab.
        let v = volume_below_plane([0.0, 0.0, 1.0], 0.3, [1.0; 3]);
        assert!((v - 0.3).abs() < 1e-14);
    }

    proptest! {
        #[test]
        fn the_plane_constant_reproduces_the_fraction(
            nx in -1.0..1.0f64, ny in -1.0..1.0f64, nz in -1.0..1.0f64, f in 0.0..1.0f64
        ) {
            prop_assume!(nx.abs() + ny.abs() + nz.abs() > 1e-3);
            let plane = Plane::from_fraction([nx, ny, nz], f);
            let v = plane.volume_in([0.0; 3], [1.0; 3]);
            prop_assert!((v - f).abs() < 1e-10, "{v} vs {f}");
            // Slabs partition the cell.
            let lo = plane.volume_in([0.0; 3], [0.3, 1.0, 1.0]);
            let hi = plane.volume_in([0.3, 0.0, 0.0], [1.0; 3]);
            prop_assert!((lo + hi - f).abs() < 1e-10);
            prop_assert!((0.0..=0.3 + 1e-15).contains(&lo) && (0.0..=0.7 + 1e-15).contains(&hi));
        }

        #[test]
        fn two_dimensional_fractions_round_trip(nx in -1.0..1.0f64, ny in -1.0..1.0f64, f in 0.0..1.0f64) {
            prop_assume!(nx.abs() + ny.abs() > 1e-3);
            let plane = Plane::from_fraction([nx, ny], f);
            prop_assert!((plane.volume_in([0.0; 2], [1.0; 2]) - f).abs() < 1e-10);
        }
    }

    #[test]
    fn youngs_normal_points_out_of_the_material() {
        // Material on the left (x < 0.5 of the stencil): the normal points to +x.
        let n = youngs_normal::<2>(|o| {
            if o[0] < 0 {
                1.0
            } else if o[0] == 0 {
                0.5
            } else {
                0.0
            }
        })
        .unwrap();
        assert!(n[0] > 0.99 && n[1].abs() < 1e-14);
        assert!(youngs_normal::<3>(|_| 0.4).is_none());
    }
}

#[cfg(test)]
mod sampled {
    use super::*;

    #[test]
    fn slab_volumes_match_point_sampling() {
        let s = 1000;
        for &(nx, ny, f, lo, hi) in &[
            (0.6, 0.8, 0.3, [0.8, 0.0], [1.0, 1.0]),
            (-0.3, 0.7, 0.55, [0.0, 0.0], [0.1, 1.0]),
            (0.9, -0.2, 0.05, [0.0, 0.7], [1.0, 1.0]),
            (0.5, 0.5, 0.5, [0.75, 0.0], [1.0, 1.0]),
        ] {
            let p = Plane::from_fraction([nx, ny], f);
            let mut k = 0usize;
            for a in 0..s {
                for b in 0..s {
                    let x = lo[0] + (hi[0] - lo[0]) * (a as f64 + 0.5) / s as f64;
                    let y = lo[1] + (hi[1] - lo[1]) * (b as f64 + 0.5) / s as f64;
                    if nx * x + ny * y <= p.alpha {
                        k += 1;
                    }
                }
            }
            let sampled = k as f64 / (s * s) as f64 * (hi[0] - lo[0]) * (hi[1] - lo[1]);
            let v = p.volume_in(lo, hi);
            assert!((v - sampled).abs() < 2e-3 * (hi[0] - lo[0]), "{nx} {ny} {f}: {v} vs {sampled}");
        }
    }
}
