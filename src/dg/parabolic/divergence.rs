//! The divergence passes of the second-order operator: the common normal
//! viscous flux at every face node, then
//! $J\dot{\mathbf u} = \sum_d \hat D\,(\mathbf F^v J\mathbf a^d) + $ lifted
//! face fluxes, element by element, into the operator's accumulator (see
//! [`super`] for the formulas).

use super::gradient::for_each_chunk;
use super::{LDG_BOUNDARY_PENALTY, ParabolicOperator, ViscousScheme};
use crate::dg::kernel::{KernelJob, LineLength, VectorJob, dispatch, vectorised};
use crate::dg::{DgError, DgSpace};
use crate::equations::{DiffusiveLaw, normal_viscous_flux};

/// The face fluxes and the element divergences of `u` at time `t`, from the
/// gradient the gradient passes left in the operator.
pub(super) fn apply<const D: usize, const NV: usize, L: DiffusiveLaw<D, NV>>(
    op: &mut ParabolicOperator<D, NV, L>,
    space: &DgSpace<D>,
    u: &[[f64; NV]],
    t: f64,
) -> Result<(), DgError> {
    let ParabolicOperator {
        law,
        scheme,
        bcs,
        left_is_side0,
        grad,
        flux,
        boundary_state,
        face_flux,
        acc,
        node_scale,
        w,
        face_w,
        ..
    } = op;
    let (law, scheme, bcs, left_is_side0, grad, boundary_state, node_scale) =
        (&*law, *scheme, &*bcs, &*left_is_side0, &*grad, &*boundary_state, &node_scale[..]);
    let (w, face_w) = (&w[..], &face_w[..]);
    // The node factor (artificial viscosity), 1 where there is none.
    let scale = |node: usize| node_scale.get(node).copied().unwrap_or(1.0);
    let nn = space.nodes_per_element();
    let fl = space.nodes_per_face();
    let n_int = space.n_interior;
    let g = &space.geometry;
    // The viscous flux once per node: the faces and the volume term share it.
    for_each_chunk(space.effective_parallelism(), flux, nn, |e, out| {
        for (i, f) in out.iter_mut().enumerate() {
            let node = e * nn + i;
            *f = law
                .viscous_flux(&u[node], &grad[node])
                .map_err(|err| space.state_error(t, e, i, &u[node], err.reason.to_string()))?;
            if !node_scale.is_empty() {
                let s = node_scale[node];
                f.iter_mut().flatten().for_each(|v| *v *= s);
            }
        }
        Ok(())
    })?;
    let flux = &*flux;
    let stored = |node: usize, n: &[f64; D]| normal_viscous_flux(&flux[node], n);
    let flux_at = |node: usize, ub: &[f64; NV], q: &[[f64; NV]; D], n: &[f64; D]| -> Result<[f64; NV], DgError> {
        law.viscous_flux(ub, q)
            .map(|f| normal_viscous_flux(&f, n).map(|v| v * scale(node)))
            .map_err(|err| space.state_error(t, node / nn, node % nn, &u[node], err.reason.to_string()))
    };
    for_each_chunk(space.effective_parallelism(), face_flux, fl, |i, out| {
        if i < n_int {
            let (left, right) = (&space.face_nodes[2 * i * fl..], &space.face_nodes[(2 * i + 1) * fl..]);
            for k in 0..fl {
                let (l, r) = (left[k] as usize, right[k] as usize);
                let q = i * fl + k;
                let n = &g.interior_normal[q];
                let f = match scheme {
                    ViscousScheme::Br1 => {
                        let (fl_, fr) = (stored(l, n), stored(r, n));
                        std::array::from_fn(|c| 0.5 * (fl_[c] + fr[c]))
                    }
                    ViscousScheme::Ldg => stored(if left_is_side0[i] { r } else { l }, n),
                };
                let s = g.interior_scale[q];
                out[k] = f.map(|v| v * s);
            }
        } else {
            let b = i - n_int;
            let bc = &bcs[space.boundary_tag[b] as usize];
            for k in 0..fl {
                let q = b * fl + k;
                let node = space.boundary_nodes[q] as usize;
                let (x, n, s) = (&g.boundary_x[q], &g.boundary_normal[q], g.boundary_scale[q]);
                let computed = match scheme {
                    ViscousScheme::Br1 => flux_at(node, &boundary_state[q], &grad[node], n)?,
                    ViscousScheme::Ldg => {
                        // q⁻ + C₁₁ (w_b − w⁻) ⊗ n with C₁₁ = η/h_n, h_n = 2J/s the element's
                        // thickness along the normal at this node.
                        let c11 = LDG_BOUNDARY_PENALTY * 0.5 * s * space.inv_jacobian[node];
                        let (wi, wb) = (&w[node], &face_w[n_int * fl + q]);
                        let mut penalised = grad[node];
                        for (pd, nd) in penalised.iter_mut().zip(n) {
                            for v in 0..NV {
                                pd[v] += c11 * (wb[v] - wi[v]) * nd;
                            }
                        }
                        flux_at(node, &boundary_state[q], &penalised, n)?
                    }
                };
                let f = bc.viscous_flux(&u[node], &computed, x, n, t);
                out[k] = f.map(|v| v * s);
            }
        }
        Ok(())
    })?;
    let face_flux = &*face_flux;
    dispatch(space.ops.n(), Divergence { space, flux, face_flux, acc })
}

/// The element pass of the divergence as a job for [`dispatch`].
struct Divergence<'a, const D: usize, const NV: usize> {
    space: &'a DgSpace<D>,
    flux: &'a [[[f64; NV]; D]],
    face_flux: &'a [[f64; NV]],
    acc: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize> KernelJob for Divergence<'_, D, NV> {
    type Output = Result<(), DgError>;
    #[inline]
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        let Divergence { space, flux, face_flux, acc } = self;
        let nn = space.nodes_per_element();
        for_each_chunk(space.effective_parallelism(), acc, nn, |e, out| {
            vectorised(DivergenceElement { space, n, e, flux, face_flux, out });
            Ok(())
        })
    }
}

/// One element's divergence as a job for [`vectorised`].
struct DivergenceElement<'a, const D: usize, const NV: usize, N> {
    space: &'a DgSpace<D>,
    n: N,
    e: usize,
    flux: &'a [[[f64; NV]; D]],
    face_flux: &'a [[f64; NV]],
    out: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize, N: LineLength> VectorJob for DivergenceElement<'_, D, NV, N> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        element(self.space, self.n, self.e, self.flux, self.face_flux, self.out)
    }
}

/// $J\dot{\mathbf u}$ of element `e` into `out` from the nodal viscous fluxes.
#[inline(always)]
fn element<const D: usize, const NV: usize, N: LineLength>(
    space: &DgSpace<D>,
    n: N,
    e: usize,
    flux: &[[[f64; NV]; D]],
    face_flux: &[[f64; NV]],
    out: &mut [[f64; NV]],
) {
    let n = n.get();
    let nn = n.pow(D as u32);
    let fl = nn / n;
    let base = e * nn;
    let (fe, metric, out) = (&flux[base..base + nn], &space.geometry.metric[base..base + nn], &mut out[..nn]);
    let dw = &space.ops.d_weak[..n * n];
    out.iter_mut().for_each(|o| *o = [0.0; NV]);
    for m in 0..nn {
        let f = &fe[m];
        let mut stride = 1;
        for d in 0..D {
            let ft = normal_viscous_flux(f, &metric[m][d]);
            let md = (m / stride) % n;
            let line = m - md * stride;
            for j in 0..n {
                let c = dw[j * n + md];
                let o = &mut out[line + j * stride];
                for v in 0..NV {
                    o[v] += c * ft[v];
                }
            }
            stride *= n;
        }
    }
    let lift = space.ops.inv_w_boundary;
    for f in 0..2 * D {
        let slot = e * 2 * D + f;
        let sign = space.gather_sign[slot] * lift;
        let local = &space.local_face_nodes[f * fl..(f + 1) * fl];
        for k in 0..fl {
            let gf = &face_flux[space.gather[slot * fl + k] as usize];
            let o = &mut out[local[k] as usize];
            for v in 0..NV {
                o[v] += sign * gf[v];
            }
        }
    }
}
