//! The right-hand side $d\mathbf u/dt$: face fluxes, then one pass over the
//! elements (volume term, surface lifting, $1/J$, source). No allocation.

use super::volume::{Dynamic, Fixed, LineLength};
use super::{BoundaryValue, Dg, DgError, Parallelism, VolumeIntegral};
use crate::equations::ConservationLaw;
use crate::riemann::NumericalFlux;
use rayon::prelude::*;

impl<const D: usize, const NV: usize, L, F, V> Dg<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    /// Evaluates $d\mathbf u/dt$ at time `t` into `du` (same layout as `u`).
    ///
    /// Returns [`DgError::SizeMismatch`] if `u` or `du` is not of this
    /// discretisation, and [`DgError::InvalidState`] naming time, element,
    /// node and state if a state is inadmissible for the equation or the
    /// result is not finite. The error is deterministic, the same in serial
    /// and parallel mode: the first inadmissible node in element order, else
    /// the first element whose right-hand side is not finite.
    pub fn rhs(&mut self, u: &[[f64; NV]], t: f64, du: &mut [[f64; NV]]) -> Result<(), DgError> {
        self.check_len("u", u.len())?;
        self.check_len("du", du.len())?;
        self.rhs_calls += 1;
        let mut face_flux = std::mem::take(&mut self.face_flux);
        let mut result = self.evaluate(u, t, &mut face_flux, du);
        if result.is_err() {
            // Rare path: name the culprit deterministically, not the first thread's find.
            result = self.first_failure(u, t, &face_flux, du);
        }
        self.face_flux = face_flux;
        result
    }

    /// The first inadmissible node in element order, else the first element
    /// (in order) whose right-hand side is not finite.
    fn first_failure(
        &self,
        u: &[[f64; NV]],
        t: f64,
        face_flux: &[[f64; NV]],
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let nn = self.tensor.len();
        for (g, ug) in u.iter().enumerate() {
            if let Err(err) = self.law.check_state(ug) {
                return Err(self.state_error(t, g / nn, g % nn, ug, err.reason.to_string()));
            }
        }
        let n = Dynamic(self.ops.n());
        du.chunks_mut(nn).enumerate().try_for_each(|(e, out)| self.element(n, u, face_flux, t, e, out))
    }

    /// Face fluxes into `face_flux`, then every element into `du`, with the
    /// element kernel compiled for the degree (1–5) so its line loops unroll.
    fn evaluate(
        &self,
        u: &[[f64; NV]],
        t: f64,
        face_flux: &mut [[f64; NV]],
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let fl = self.tensor.face_len();
        let face_job = |(i, out): (usize, &mut [[f64; NV]])| self.face_fluxes(u, t, i, out);
        match self.parallelism {
            Parallelism::Serial => face_flux.chunks_mut(fl).enumerate().for_each(face_job),
            Parallelism::Rayon => face_flux.par_chunks_mut(fl).enumerate().for_each(face_job),
        }
        match self.ops.n() {
            2 => self.elements(Fixed::<2>, u, face_flux, t, du),
            3 => self.elements(Fixed::<3>, u, face_flux, t, du),
            4 => self.elements(Fixed::<4>, u, face_flux, t, du),
            5 => self.elements(Fixed::<5>, u, face_flux, t, du),
            6 => self.elements(Fixed::<6>, u, face_flux, t, du),
            n => self.elements(Dynamic(n), u, face_flux, t, du),
        }
    }

    /// Every element into `du`.
    fn elements<N: LineLength>(
        &self,
        n: N,
        u: &[[f64; NV]],
        face_flux: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let nn = self.tensor.len();
        let elem_job = |(e, out): (usize, &mut [[f64; NV]])| self.element(n, u, face_flux, t, e, out);
        match self.parallelism {
            Parallelism::Serial => du.chunks_mut(nn).enumerate().try_for_each(elem_job),
            Parallelism::Rayon => du.par_chunks_mut(nn).enumerate().try_for_each(elem_job),
        }
    }

    /// Numerical fluxes (scaled by the surface Jacobian) at the nodes of
    /// interior face `i`, or of boundary face `i - n_interior`.
    #[inline]
    fn face_fluxes(&self, u: &[[f64; NV]], t: f64, i: usize, out: &mut [[f64; NV]]) {
        let fl = out.len();
        let g = &self.geometry;
        if i < self.n_interior {
            let (left, right) = (&self.face_nodes[2 * i * fl..], &self.face_nodes[(2 * i + 1) * fl..]);
            for k in 0..fl {
                let (ul, ur) = (&u[left[k] as usize], &u[right[k] as usize]);
                let q = i * fl + k;
                let f = self.surface_flux.flux(&self.law, ul, ur, &g.interior_normal[q]);
                let s = g.interior_scale[q];
                out[k] = f.map(|v| v * s);
            }
        } else {
            let b = i - self.n_interior;
            let bc = &self.bcs[self.boundary_tag[b] as usize];
            for k in 0..fl {
                let q = b * fl + k;
                let ui = &u[self.boundary_nodes[q] as usize];
                let n = &g.boundary_normal[q];
                let f = match bc.value(ui, &g.boundary_x[q], n, t) {
                    BoundaryValue::Exterior(ue) => self.surface_flux.flux(&self.law, ui, &ue, n),
                    BoundaryValue::Flux(f) => f,
                };
                let s = g.boundary_scale[q];
                out[k] = f.map(|v| v * s);
            }
        }
    }

    /// The complete right-hand side of element `e`.
    #[inline(always)]
    fn element<N: LineLength>(
        &self,
        n: N,
        u: &[[f64; NV]],
        face_flux: &[[f64; NV]],
        t: f64,
        e: usize,
        out: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let nn = n.get().pow(D as u32);
        let fl = nn / n.get();
        let base = e * nn;
        let ue = &u[base..base + nn];
        for (i, ui) in ue.iter().enumerate() {
            if let Err(err) = self.law.check_state(ui) {
                return Err(self.state_error(t, e, i, ui, err.reason.to_string()));
            }
        }
        out.iter_mut().for_each(|v| *v = [0.0; NV]);
        let metric = &self.geometry.metric[base..base + nn];
        self.volume.element(&self.law, &self.ops, n, ue, metric, out);
        let lift = self.ops.inv_w_boundary;
        for f in 0..2 * D {
            let slot = e * 2 * D + f;
            let sign = self.gather_sign[slot] * lift;
            let local = &self.local_face_nodes[f * fl..(f + 1) * fl];
            for k in 0..fl {
                let g = &face_flux[self.gather[slot * fl + k] as usize];
                let o = &mut out[local[k] as usize];
                for c in 0..NV {
                    o[c] += sign * g[c];
                }
            }
        }
        for (i, o) in out.iter_mut().enumerate() {
            let ij = -self.inv_jacobian[base + i];
            for v in o.iter_mut() {
                *v *= ij;
            }
        }
        if let Some(src) = &self.source {
            for (i, o) in out.iter_mut().enumerate() {
                let s = src.source(&ue[i], &self.geometry.x[base + i], t);
                for k in 0..NV {
                    o[k] += s[k];
                }
            }
        }
        // One branch-free pass, then a search only on failure.
        if !out.iter().flatten().fold(true, |ok, v| ok & v.is_finite())
            && let Some(i) = out.iter().position(|o| o.iter().any(|v| !v.is_finite()))
        {
            return Err(self.state_error(t, e, i, &ue[i], "non-finite right-hand side".into()));
        }
        Ok(())
    }

    pub(super) fn state_error(&self, t: f64, e: usize, i: usize, u: &[f64; NV], reason: String) -> DgError {
        DgError::InvalidState {
            time: t,
            element: e,
            node: i,
            x: self.geometry.x[e * self.tensor.len() + i].to_vec(),
            state: u.to_vec(),
            reason,
        }
    }
}
