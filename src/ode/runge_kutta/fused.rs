//! The stage updates of the Runge–Kutta drivers as single passes over the
//! state: $\mathbf o = \mathbf b + \sum_j w_j \mathbf k_j$ with the terms
//! added left to right (as the one-term-per-pass form did, so results are
//! bitwise those of that form), in groups of up to four terms per pass, and
//! on large states in parallel chunks on the current rayon pool (each value
//! is computed by the same arithmetic whatever the chunking, so results do
//! not depend on the thread count).

use rayon::prelude::*;

/// States from this many values up are updated in parallel chunks (when the
/// system asks for it, [`OdeSystem::parallel`](crate::ode::OdeSystem::parallel),
/// and the pool has more than one thread): below it, the pass takes a few
/// microseconds and splitting costs more than it saves.
pub(crate) const PARALLEL_MIN_LEN: usize = 1 << 15;

/// Values per parallel chunk (a multiple of 8, 64 KiB of `f64`).
const CHUNK: usize = 1 << 13;

/// Most terms per pass.
const GROUP: usize = 4;

/// `out = base + Σ_j w_j k_j` (`base`: `out` itself when `None`) over the
/// vectors `k` with weights `w` (zero weights skipped), summed left to
/// right; in parallel chunks when `parallel`, the pool has more than one
/// thread and the state has at least [`PARALLEL_MIN_LEN`] values.
pub(crate) fn linear_combination(out: &mut [f64], base: Option<&[f64]>, w: &[f64], k: &[Vec<f64>], parallel: bool) {
    if parallel && out.len() >= PARALLEL_MIN_LEN && rayon::current_num_threads() > 1 {
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, o)| {
            let r = c * CHUNK..c * CHUNK + o.len();
            serial(o, base.map(|b| &b[r.clone()]), w, k, r.start);
        });
    } else {
        serial(out, base, w, k, 0);
    }
}

/// The pass on `out`, which starts at `offset` of the full state.
fn serial(out: &mut [f64], base: Option<&[f64]>, w: &[f64], k: &[Vec<f64>], offset: usize) {
    let n = out.len();
    if let Some(b) = base {
        out.copy_from_slice(b);
    }
    let mut group: [(f64, &[f64]); GROUP] = [(0.0, &[]); GROUP];
    let mut g = 0;
    for (&wj, kj) in w.iter().zip(k) {
        if wj == 0.0 {
            continue;
        }
        group[g] = (wj, &kj[offset..offset + n]);
        g += 1;
        if g == GROUP {
            add::<GROUP>(out, &group);
            g = 0;
        }
    }
    match g {
        1 => add::<1>(out, &group[..1]),
        2 => add::<2>(out, &group[..2]),
        3 => add::<3>(out, &group[..3]),
        _ => {}
    }
}

/// `out += w_0 k_0 + … + w_{K-1} k_{K-1}`, left to right, in one pass.
fn add<const K: usize>(out: &mut [f64], terms: &[(f64, &[f64])]) {
    let n = out.len();
    let w: [f64; K] = std::array::from_fn(|j| terms[j].0);
    let k: [&[f64]; K] = std::array::from_fn(|j| &terms[j].1[..n]);
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = *o;
        for j in 0..K {
            s += w[j] * k[j][i];
        }
        *o = s;
    }
}

/// The low-storage register update of stage `i`:
/// `acc = a acc + h f` (`acc = h f` on the first stage), `y += b acc`.
/// In parallel chunks under the conditions of [`linear_combination`].
pub(crate) fn low_storage_update(
    acc: &mut [f64],
    y: &mut [f64],
    f: &[f64],
    (a, b, h): (f64, f64, f64),
    first: bool,
    parallel: bool,
) {
    let pass = |acc: &mut [f64], y: &mut [f64], f: &[f64]| {
        for ((r, yv), fv) in acc.iter_mut().zip(y.iter_mut()).zip(f) {
            *r = if first { h * fv } else { a * *r + h * fv };
            *yv += b * *r;
        }
    };
    if parallel && y.len() >= PARALLEL_MIN_LEN && rayon::current_num_threads() > 1 {
        acc.par_chunks_mut(CHUNK).zip(y.par_chunks_mut(CHUNK)).zip(f.par_chunks(CHUNK)).for_each(|((a, y), f)| {
            pass(a, y, f);
        });
    } else {
        pass(acc, y, f);
    }
}
