//! The gradient passes of the second-order operator: gradient variables at
//! the nodes, their common values at the face nodes, and the lifted gradient
//! $\mathbf q$ element by element (see [`super`] for the formulas).

use super::{ParabolicOperator, ViscousScheme};
use crate::dg::kernel::{KernelJob, LineLength, VectorJob, dispatch, vectorised};
use crate::dg::{DgError, DgSpace, Parallelism};
use crate::equations::DiffusiveLaw;
use rayon::prelude::*;

/// Runs `job` on every `chunk`-sized piece of `data` (in parallel if asked);
/// after a parallel failure it runs serially again so that the error is the
/// first in order, the same in both modes (every job overwrites its piece).
pub(crate) fn for_each_chunk<T: Send, J>(p: Parallelism, data: &mut [T], chunk: usize, job: J) -> Result<(), DgError>
where
    J: Fn(usize, &mut [T]) -> Result<(), DgError> + Sync + Send,
{
    let r = match p {
        Parallelism::Serial => return data.chunks_mut(chunk).enumerate().try_for_each(|(i, c)| job(i, c)),
        Parallelism::Rayon => data.par_chunks_mut(chunk).enumerate().try_for_each(|(i, c)| job(i, c)),
    };
    if r.is_err() { data.chunks_mut(chunk).enumerate().try_for_each(|(i, c)| job(i, c)) } else { r }
}

/// $\mathbf w$ at the nodes, $\mathbf w^*$ at the face nodes and
/// $\mathbf q$ at the nodes, for the solution `u` at time `t`.
pub(super) fn lift<const D: usize, const NV: usize, L: DiffusiveLaw<D, NV>>(
    op: &mut ParabolicOperator<D, NV, L>,
    space: &DgSpace<D>,
    u: &[[f64; NV]],
    t: f64,
) -> Result<(), DgError> {
    let ParabolicOperator { law, scheme, bcs, w, face_w, boundary_state, left_is_side0, grad, .. } = op;
    let (law, scheme, bcs, left_is_side0) = (&*law, *scheme, &*bcs, &*left_is_side0);
    let nn = space.nodes_per_element();
    let p = space.effective_parallelism();
    for_each_chunk(p, w, nn, |e, we| {
        for (i, wi) in we.iter_mut().enumerate() {
            let ui = &u[e * nn + i];
            if let Err(err) = law.check_state(ui) {
                return Err(space.state_error(t, e, i, ui, err.reason.to_string()));
            }
            *wi = law.gradient_variables(ui);
        }
        Ok(())
    })?;
    let fl = space.nodes_per_face();
    let n_int = space.n_interior;
    let g = &space.geometry;
    let w = &*w;
    let (interior_w, boundary_w) = face_w.split_at_mut(n_int * fl);
    for_each_chunk(p, interior_w, fl, |i, out| {
        let (left, right) = (&space.face_nodes[2 * i * fl..], &space.face_nodes[(2 * i + 1) * fl..]);
        for k in 0..fl {
            let (wl, wr) = (&w[left[k] as usize], &w[right[k] as usize]);
            out[k] = match scheme {
                ViscousScheme::Br1 => std::array::from_fn(|c| 0.5 * (wl[c] + wr[c])),
                ViscousScheme::Ldg => {
                    if left_is_side0[i] {
                        *wl
                    } else {
                        *wr
                    }
                }
            };
        }
        Ok(())
    })?;
    // The boundary states once per right-hand side: the divergence pass reuses them.
    for_each_chunk(p, boundary_state, fl, |b, out| {
        let bc = &bcs[space.boundary_tag[b] as usize];
        for (k, ub) in out.iter_mut().enumerate() {
            let q = b * fl + k;
            let node = space.boundary_nodes[q] as usize;
            *ub = bc.gradient_state(&u[node], &g.boundary_x[q], &g.boundary_normal[q], t);
            if let Err(err) = law.check_state(ub) {
                let reason = format!("boundary gradient state {ub:?}: {}", err.reason);
                return Err(space.state_error(t, node / nn, node % nn, &u[node], reason));
            }
        }
        Ok(())
    })?;
    boundary_w.iter_mut().zip(boundary_state.iter()).for_each(|(wb, ub)| *wb = law.gradient_variables(ub));
    let face_w = &*face_w;
    dispatch(space.ops.n(), Gradient { space, w, face_w, grad })
}

/// The element pass of the gradient as a job for [`dispatch`].
struct Gradient<'a, const D: usize, const NV: usize> {
    space: &'a DgSpace<D>,
    w: &'a [[f64; NV]],
    face_w: &'a [[f64; NV]],
    grad: &'a mut [[[f64; NV]; D]],
}

impl<const D: usize, const NV: usize> KernelJob for Gradient<'_, D, NV> {
    type Output = Result<(), DgError>;
    #[inline]
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        let Gradient { space, w, face_w, grad } = self;
        let nn = space.nodes_per_element();
        let job =
            |(e, out): (usize, &mut [[[f64; NV]; D]])| vectorised(GradientElement { space, n, e, w, face_w, out });
        match space.effective_parallelism() {
            Parallelism::Serial => grad.chunks_mut(nn).enumerate().for_each(job),
            Parallelism::Rayon => grad.par_chunks_mut(nn).enumerate().for_each(job),
        }
        Ok(())
    }
}

/// One element's lifted gradient as a job for [`vectorised`].
struct GradientElement<'a, const D: usize, const NV: usize, N> {
    space: &'a DgSpace<D>,
    n: N,
    e: usize,
    w: &'a [[f64; NV]],
    face_w: &'a [[f64; NV]],
    out: &'a mut [[[f64; NV]; D]],
}

impl<const D: usize, const NV: usize, N: LineLength> VectorJob for GradientElement<'_, D, NV, N> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        element(self.space, self.n, self.e, self.w, self.face_w, self.out)
    }
}

/// $\mathbf q$ at the nodes of element `e`.
#[inline(always)]
fn element<const D: usize, const NV: usize, N: LineLength>(
    space: &DgSpace<D>,
    n: N,
    e: usize,
    w: &[[f64; NV]],
    face_w: &[[f64; NV]],
    out: &mut [[[f64; NV]; D]],
) {
    let n = n.get();
    let nn = n.pow(D as u32);
    let fl = nn / n;
    let base = e * nn;
    let (we, metric, out) = (&w[base..base + nn], &space.geometry.metric[base..base + nn], &mut out[..nn]);
    let dw = &space.ops.d_weak[..n * n];
    out.iter_mut().for_each(|o| *o = [[0.0; NV]; D]);
    let mut stride = 1;
    for d in 0..D {
        for m in 0..nn {
            let md = (m / stride) % n;
            let line = m - md * stride;
            let a = &metric[m][d];
            let wm = &we[m];
            for j in 0..n {
                let c = dw[j * n + md];
                let o = &mut out[line + j * stride];
                for k in 0..D {
                    let ck = c * a[k];
                    for v in 0..NV {
                        o[k][v] += ck * wm[v];
                    }
                }
            }
        }
        stride *= n;
    }
    let g = &space.geometry;
    let n_int = space.n_interior * fl;
    let lift = space.ops.inv_w_boundary;
    for f in 0..2 * D {
        let slot = e * 2 * D + f;
        let sign = space.gather_sign[slot] * lift;
        let local = &space.local_face_nodes[f * fl..(f + 1) * fl];
        for k in 0..fl {
            let q = space.gather[slot * fl + k] as usize;
            let (normal, s) = if q < n_int {
                (&g.interior_normal[q], g.interior_scale[q])
            } else {
                (&g.boundary_normal[q - n_int], g.boundary_scale[q - n_int])
            };
            let ws = &face_w[q];
            let o = &mut out[local[k] as usize];
            for kk in 0..D {
                let c = sign * s * normal[kk];
                for v in 0..NV {
                    o[kk][v] += c * ws[v];
                }
            }
        }
    }
    for (i, o) in out.iter_mut().enumerate() {
        let ij = space.inv_jacobian[base + i];
        o.iter_mut().flatten().for_each(|v| *v *= ij);
    }
}
