//! The hyperbolic operator $-\nabla\cdot\mathbf F(\mathbf u) + \mathbf s$ on a
//! DG space: face fluxes, then one pass over the elements (volume term,
//! surface lifting, $1/J$, source). No allocation in the right-hand side.
//!
//! The right-hand side at node $i$ of an element is (see [`super`])
//! $$\frac{d\mathbf u_i}{dt} = -\frac{1}{J_i}\Big[\sum_{d} V^d_i +
//! \sum_{\text{faces}} \frac{\mathbf G^{\text{out}}_i}{w_0}\Big] + \mathbf s_i.$$
//! Every face flux is evaluated once (interior faces, then boundary faces,
//! each in parallel) into a face-node buffer, and each element gathers its
//! faces' values through the space's tables. A volume integral with a
//! pre-pass ([`VolumeIntegral::prepare`]) runs it before both passes.
//!
//! On Gauss–Legendre nodes ([`super::NodeSet::GaussLegendre`]) a first
//! pass interpolates every element's face traces (checked admissible, an
//! error naming the element, the face node's nearest volume node and the
//! interpolated state otherwise), the face fluxes read those, and the
//! surface term of face node $k$ is lifted onto the whole line through it
//! with $\ell_j(\pm 1)/w_j$ instead of $1/w_0$ at the face node
//! (see `traces.rs`). Only volume integrals that say so
//! ([`VolumeIntegral::supports_gauss_legendre`]: the weak form) are accepted there.

use super::kernel::{KernelJob, LineLength, VectorJob, dispatch, vectorised};
use super::space::check_cfl;
use super::{
    Accumulate, BoundaryCondition, BoundaryConditions, BoundaryValue, DgError, DgSpace, ElementContext, Parallelism,
    Source, SpatialOperator, VolumeIntegral,
};
use crate::equations::ConservationLaw;
use crate::riemann::NumericalFlux;
use rayon::prelude::*;
use std::sync::Arc;

/// The hyperbolic operator of a conservation law `L` with surface flux `F`
/// and volume integral `V`, boundary conditions by tag and an optional source.
pub struct HyperbolicOperator<const D: usize, const NV: usize, L, F, V> {
    law: L,
    surface_flux: F,
    volume: V,
    bcs: Vec<Arc<dyn BoundaryCondition<D, NV>>>,
    source: Option<Box<dyn Source<D, NV>>>,
    /// Face-node fluxes of one right-hand side (interior faces, then boundary faces).
    face_flux: Vec<[f64; NV]>,
    /// Gauss–Legendre spaces: every element's interpolated face states
    /// (empty on Gauss–Lobatto spaces, which read face states at nodes).
    traces: Vec<[f64; NV]>,
    /// The volume integral's per-element pre-pass values.
    volume_cache: Vec<f64>,
    /// The result of an added (not first) evaluation, before it is added.
    scratch: Vec<[f64; NV]>,
    /// The shape of the space it was built on: nodes, elements, degree,
    /// interior and boundary faces, boundary tags, interpolated faces.
    shape: [usize; 7],
    /// Evaluations left that keep the pre-pass of the step's start
    /// ([`SpatialOperator::begin_step`] with [`super::PrePassFrequency::EveryStep`]).
    kept_for: usize,
}

impl<const D: usize, const NV: usize, L, F, V> HyperbolicOperator<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    /// The operator on `space`. Every boundary tag of the space's mesh needs
    /// a condition in `bcs`, and every condition must name one of its tags;
    /// on a space that interpolates its faces (Gauss–Legendre nodes) the
    /// volume integral must support it
    /// ([`VolumeIntegral::supports_gauss_legendre`]).
    pub fn new(
        space: &DgSpace<D>,
        law: L,
        surface_flux: F,
        volume: V,
        bcs: BoundaryConditions<D, NV>,
    ) -> Result<Self, DgError> {
        if !volume.supports_gauss_legendre() {
            space.require_face_nodes("this volume integral (flux differencing or shock capturing)")?;
        }
        let bcs = bcs.resolve(space.boundary_tags())?;
        let fl = space.nodes_per_face();
        let face_flux = vec![[0.0; NV]; (space.n_interior_faces() + space.n_boundary_faces()) * fl];
        let volume_cache = vec![0.0; space.n_elements() * volume.cache_len()];
        Ok(Self {
            law,
            surface_flux,
            volume,
            bcs,
            source: None,
            face_flux,
            traces: vec![[0.0; NV]; if space.interpolates_faces() { space.n_traces() } else { 0 }],
            volume_cache,
            scratch: Vec::new(),
            shape: space.shape(),
            kept_for: 0,
        })
    }

    /// Adds a source term $\mathbf s(\mathbf u, \mathbf x, t)$.
    pub fn with_source(mut self, source: impl Source<D, NV> + 'static) -> Self {
        self.source = Some(Box::new(source));
        self
    }

    /// The conservation law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The volume integral.
    pub fn volume_integral(&self) -> &V {
        &self.volume
    }

    /// The volume integral's pre-pass values of the last right-hand side,
    /// [`VolumeIntegral::cache_len`] per element (for output, e.g. a shock
    /// indicator as a cell field); empty without a pre-pass.
    pub fn volume_cache(&self) -> &[f64] {
        &self.volume_cache
    }

    /// The Courant limit over the nodes `range` (see [`SpatialOperator::max_dt`]).
    fn courant_dt(
        &self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        cfl: f64,
        range: std::ops::Range<usize>,
    ) -> Result<f64, DgError> {
        let nn = space.tensor.len();
        let mut worst: f64 = 0.0;
        for i in range {
            let ui = &u[i];
            if let Err(err) = self.law.check_state(ui) {
                return Err(space.state_error(t, i / nn, i % nn, ui, err.reason.to_string()));
            }
            let mut s = 0.0;
            for d in 0..D {
                s += self.law.max_wave_speed(ui, &space.geometry.metric[i][d]);
            }
            let rate = s * space.inv_jacobian[i];
            if !rate.is_finite() {
                return Err(space.state_error(t, i / nn, i % nn, ui, format!("non-finite wave speed ({s:e})")));
            }
            worst = worst.max(rate);
        }
        Ok(if worst > 0.0 { cfl * 2.0 / (space.ops.n() as f64 * worst) } else { f64::INFINITY })
    }

    /// The space must have the shape of the one the operator was built on
    /// (its tables index the operator's buffers and boundary conditions).
    fn check_space(&self, space: &DgSpace<D>) -> Result<(), DgError> {
        if space.shape() == self.shape {
            Ok(())
        } else {
            Err(DgError::SizeMismatch { what: "space", expected: self.shape[0], got: space.n_nodes() })
        }
    }

    /// $d\mathbf u/dt$ of this operator alone into `du` (overwritten).
    fn evaluate_into(
        &mut self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        if self.kept_for > 0 {
            self.kept_for -= 1;
        } else {
            self.pre_pass(space, u, t)?;
        }
        let mut face_flux = std::mem::take(&mut self.face_flux);
        let mut traces = std::mem::take(&mut self.traces);
        let mut result = self.evaluate(space, u, t, &mut traces, &mut face_flux, du);
        if result.is_err() {
            // Rare path: name the culprit deterministically, not the first thread's find.
            result = self.first_failure(space, u, t, &mut traces, &face_flux, du);
        }
        self.face_flux = face_flux;
        self.traces = traces;
        result
    }

    /// The volume integral's pre-pass into the cache (if it has one).
    fn pre_pass(&mut self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64) -> Result<(), DgError> {
        if self.volume.cache_len() == 0 {
            return Ok(());
        }
        let mut cache = std::mem::take(&mut self.volume_cache);
        let r = self.volume.prepare(&self.law, space, u, t, &mut cache);
        self.volume_cache = cache;
        if r.is_err() {
            // An inadmissible state is the more useful message, if there is one.
            first_inadmissible(&self.law, space, u, t)?;
        }
        r
    }

    /// The first inadmissible node in element order, else the first
    /// inadmissible face trace (Gauss–Legendre), else the first element
    /// (in order) whose right-hand side is not finite.
    fn first_failure(
        &self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        traces: &mut [[f64; NV]],
        face_flux: &[[f64; NV]],
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        first_inadmissible(&self.law, space, u, t)?;
        let n = super::kernel::Dynamic(space.ops.n());
        let nn = space.tensor.len();
        if space.interpolates_faces() {
            let per = 2 * D * space.tensor.face_len();
            traces.chunks_mut(per).enumerate().try_for_each(|(e, out)| self.element_traces(space, n, u, t, e, out))?;
        }
        du.chunks_mut(nn).enumerate().try_for_each(|(e, out)| self.element(space, n, u, face_flux, t, e, out))
    }

    /// Face fluxes into `face_flux`, then every element into `du`, with the
    /// element kernel compiled for the degree (1–5) so its line loops unroll.
    fn evaluate(
        &self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        traces: &mut [[f64; NV]],
        face_flux: &mut [[f64; NV]],
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let fl = space.tensor.face_len();
        let face_states: &[[f64; NV]] = if space.interpolates_faces() {
            dispatch(space.ops.n(), Traces { op: self, space, u, t, traces: &mut *traces })?;
            traces
        } else {
            u
        };
        let face_job =
            |(i, out): (usize, &mut [[f64; NV]])| vectorised(FaceFluxes { op: self, space, u: face_states, t, i, out });
        match space.effective_parallelism() {
            Parallelism::Serial => face_flux.chunks_mut(fl).enumerate().for_each(face_job),
            Parallelism::Rayon => face_flux.par_chunks_mut(fl).enumerate().for_each(face_job),
        }
        dispatch(space.ops.n(), Elements { op: self, space, u, face_flux, t, du })
    }

    /// Every element into `du`.
    fn elements<N: LineLength>(
        &self,
        space: &DgSpace<D>,
        n: N,
        u: &[[f64; NV]],
        face_flux: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let nn = space.tensor.len();
        let elem_job = |(e, out): (usize, &mut [[f64; NV]])| {
            vectorised(ElementJob { op: self, space, n, u, face_flux: Some(face_flux), t, e, out })
        };
        match space.effective_parallelism() {
            Parallelism::Serial => du.chunks_mut(nn).enumerate().try_for_each(elem_job),
            Parallelism::Rayon => du.par_chunks_mut(nn).enumerate().try_for_each(elem_job),
        }
    }

    /// Every element's face traces into `traces` (Gauss–Legendre spaces).
    fn traces<N: LineLength>(
        &self,
        space: &DgSpace<D>,
        n: N,
        u: &[[f64; NV]],
        t: f64,
        traces: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let per = 2 * D * space.tensor.face_len();
        let job = |(e, out): (usize, &mut [[f64; NV]])| {
            vectorised(ElementJob { op: self, space, n, u, face_flux: None, t, e, out })
        };
        match space.effective_parallelism() {
            Parallelism::Serial => traces.chunks_mut(per).enumerate().try_for_each(job),
            Parallelism::Rayon => traces.par_chunks_mut(per).enumerate().try_for_each(job),
        }
    }

    /// The face traces of element `e`, each checked admissible: an error
    /// names the element, the volume node where the face node's line meets
    /// the face's side of the element, and the interpolated state.
    #[inline(always)]
    fn element_traces<N: LineLength>(
        &self,
        space: &DgSpace<D>,
        n: N,
        u: &[[f64; NV]],
        t: f64,
        e: usize,
        out: &mut [[f64; NV]],
    ) -> Result<(), DgError> {
        let nn = space.tensor.len();
        super::traces::element_traces(space, n, &u[e * nn..(e + 1) * nn], out);
        let fl = space.tensor.face_len();
        for (q, ut) in out.iter().enumerate() {
            if let Err(err) = self.law.check_state(ut) {
                let (f, k) = (q / fl, q % fl);
                let node = space.local_face_nodes[f * fl + k] as usize;
                let reason = format!("state interpolated to face {f}, face node {k}: {}", err.reason);
                return Err(space.state_error(t, e, node, ut, reason));
            }
        }
        Ok(())
    }

    /// Numerical fluxes (scaled by the surface Jacobian) at the nodes of
    /// interior face `i`, or of boundary face `i - n_interior`, with the
    /// face states read from `u` through the space's face tables (the
    /// solution, or the traces on Gauss–Legendre spaces).
    #[inline(always)]
    fn face_fluxes(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, i: usize, out: &mut [[f64; NV]]) {
        let fl = out.len();
        let g = &space.geometry;
        if i < space.n_interior {
            let (left, right) = (&space.face_nodes[2 * i * fl..], &space.face_nodes[(2 * i + 1) * fl..]);
            for k in 0..fl {
                let (ul, ur) = (&u[left[k] as usize], &u[right[k] as usize]);
                let q = i * fl + k;
                let f = self.surface_flux.flux(&self.law, ul, ur, &g.interior_normal[q]);
                let s = g.interior_scale[q];
                out[k] = f.map(|v| v * s);
            }
        } else {
            let b = i - space.n_interior;
            let bc = &self.bcs[space.boundary_tag[b] as usize];
            for k in 0..fl {
                let q = b * fl + k;
                let ui = &u[space.boundary_nodes[q] as usize];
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
    #[allow(clippy::too_many_arguments)]
    fn element<N: LineLength>(
        &self,
        space: &DgSpace<D>,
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
                return Err(space.state_error(t, e, i, ui, err.reason.to_string()));
            }
        }
        out.iter_mut().for_each(|v| *v = [0.0; NV]);
        let metric = &space.geometry.metric[base..base + nn];
        let cl = self.volume.cache_len();
        let ctx = ElementContext::new(e, &self.volume_cache[e * cl..(e + 1) * cl], space.affine[e]);
        self.volume.element(&self.law, &space.ops, n, ctx, ue, metric, out);
        if space.interpolates_faces() {
            super::traces::lift_faces(space, n, e, face_flux, out);
        } else {
            // The face node alone, with 1/w_0.
            let lift = space.ops.inv_w_boundary;
            for f in 0..2 * D {
                let slot = e * 2 * D + f;
                let sign = space.gather_sign[slot] * lift;
                let local = &space.local_face_nodes[f * fl..(f + 1) * fl];
                for k in 0..fl {
                    let g = &face_flux[space.gather[slot * fl + k] as usize];
                    let o = &mut out[local[k] as usize];
                    for c in 0..NV {
                        o[c] += sign * g[c];
                    }
                }
            }
        }
        for (i, o) in out.iter_mut().enumerate() {
            let ij = -space.inv_jacobian[base + i];
            for v in o.iter_mut() {
                *v *= ij;
            }
        }
        if let Some(src) = &self.source {
            for (i, o) in out.iter_mut().enumerate() {
                let s = src.source(&ue[i], &space.geometry.x[base + i], t);
                for k in 0..NV {
                    o[k] += s[k];
                }
            }
        }
        space.check_finite_element(t, e, ue, out, "non-finite right-hand side")
    }
}

/// The element pass as a job for [`dispatch`].
struct Elements<'a, const D: usize, const NV: usize, L, F, V> {
    op: &'a HyperbolicOperator<D, NV, L, F, V>,
    space: &'a DgSpace<D>,
    u: &'a [[f64; NV]],
    face_flux: &'a [[f64; NV]],
    t: f64,
    du: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize, L, F, V> KernelJob for Elements<'_, D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    type Output = Result<(), DgError>;
    #[inline]
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        self.op.elements(self.space, n, self.u, self.face_flux, self.t, self.du)
    }
}

/// The trace pass as a job for [`dispatch`].
struct Traces<'a, const D: usize, const NV: usize, L, F, V> {
    op: &'a HyperbolicOperator<D, NV, L, F, V>,
    space: &'a DgSpace<D>,
    u: &'a [[f64; NV]],
    t: f64,
    traces: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize, L, F, V> KernelJob for Traces<'_, D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    type Output = Result<(), DgError>;
    #[inline]
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        self.op.traces(self.space, n, self.u, self.t, self.traces)
    }
}

/// One element's work as a job for [`vectorised`]: its right-hand side
/// (given the face fluxes) or its face traces.
struct ElementJob<'a, const D: usize, const NV: usize, L, F, V, N> {
    op: &'a HyperbolicOperator<D, NV, L, F, V>,
    space: &'a DgSpace<D>,
    n: N,
    u: &'a [[f64; NV]],
    /// `Some(face fluxes)`: the right-hand side; `None`: the traces.
    face_flux: Option<&'a [[f64; NV]]>,
    t: f64,
    e: usize,
    out: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize, L, F, V, N> VectorJob for ElementJob<'_, D, NV, L, F, V, N>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
    N: LineLength,
{
    type Output = Result<(), DgError>;
    #[inline(always)]
    fn run(self) -> Self::Output {
        let Self { op, space, n, u, face_flux, t, e, out } = self;
        match face_flux {
            Some(face_flux) => op.element(space, n, u, face_flux, t, e, out),
            None => op.element_traces(space, n, u, t, e, out),
        }
    }
}

/// One face's numerical fluxes as a job for [`vectorised`].
struct FaceFluxes<'a, const D: usize, const NV: usize, L, F, V> {
    op: &'a HyperbolicOperator<D, NV, L, F, V>,
    space: &'a DgSpace<D>,
    u: &'a [[f64; NV]],
    t: f64,
    i: usize,
    out: &'a mut [[f64; NV]],
}

impl<const D: usize, const NV: usize, L, F, V> VectorJob for FaceFluxes<'_, D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.op.face_fluxes(self.space, self.u, self.t, self.i, self.out)
    }
}

/// The first node (in element order) whose state `law` rejects.
fn first_inadmissible<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>(
    law: &L,
    space: &DgSpace<D>,
    u: &[[f64; NV]],
    t: f64,
) -> Result<(), DgError> {
    let nn = space.tensor.len();
    for (g, ug) in u.iter().enumerate() {
        if let Err(err) = law.check_state(ug) {
            return Err(space.state_error(t, g / nn, g % nn, ug, err.reason.to_string()));
        }
    }
    Ok(())
}

impl<const D: usize, const NV: usize, L, F, V> SpatialOperator<D, NV> for HyperbolicOperator<D, NV, L, F, V>
where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    V: VolumeIntegral<D, NV, L>,
{
    /// Returns [`DgError::InvalidState`] naming time, element, node and state
    /// if a state is inadmissible for the equation or the result is not
    /// finite. The error is deterministic, the same in serial and parallel
    /// mode: the first inadmissible node in element order, else (on
    /// Gauss–Legendre nodes) the first inadmissible interpolated face state,
    /// else the first element whose right-hand side is not finite.
    fn apply(
        &mut self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
        mode: Accumulate,
    ) -> Result<(), DgError> {
        self.check_space(space)?;
        space.check_len("u", u.len())?;
        space.check_len("du", du.len())?;
        match mode {
            Accumulate::Overwrite => self.evaluate_into(space, u, t, du),
            Accumulate::Add => {
                let mut scratch = std::mem::take(&mut self.scratch);
                scratch.resize(du.len(), [0.0; NV]);
                let r = self.evaluate_into(space, u, t, &mut scratch);
                if r.is_ok() {
                    for (d, s) in du.iter_mut().zip(&scratch) {
                        for k in 0..NV {
                            d[k] += s[k];
                        }
                    }
                }
                self.scratch = scratch;
                r
            }
        }
    }

    /// The start of a step: a volume integral with
    /// [`super::PrePassFrequency::EveryStep`] runs its pre-pass on `u` now
    /// and keeps it for the next `evaluations` [`apply`](SpatialOperator::apply)
    /// calls (the step's own); with [`super::PrePassFrequency::EveryStage`]
    /// nothing happens. A failed pre-pass keeps nothing.
    fn begin_step(&mut self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, evaluations: usize) -> Result<(), DgError> {
        self.check_space(space)?;
        space.check_len("u", u.len())?;
        self.kept_for = 0;
        if self.volume.pre_pass_frequency() == super::PrePassFrequency::EveryStep && self.volume.cache_len() > 0 {
            self.pre_pass(space, u, t)?;
            self.kept_for = evaluations;
        }
        Ok(())
    }

    /// $\Delta t = \text{cfl}\cdot 2 / \big((N+1)\max_i \sum_d \lambda(\mathbf u_i, J\mathbf a^d_i)/J_i\big)$.
    ///
    /// Errors: `cfl` not positive and finite, an inadmissible state (the
    /// first in element order, named with `t`) or a non-finite wave speed.
    /// Where every wave speed is zero (e.g. advection at zero velocity) no
    /// step is limited and the result is `f64::INFINITY`.
    fn max_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64) -> Result<f64, DgError> {
        check_cfl(cfl)?;
        space.check_len("u", u.len())?;
        self.courant_dt(space, u, t, cfl, 0..u.len())
    }

    /// The same limit with the maximum over each element's nodes.
    fn element_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64, dt: &mut [f64]) -> Result<(), DgError> {
        check_cfl(cfl)?;
        space.check_len("u", u.len())?;
        space.check_elements("dt", dt.len())?;
        let nn = space.nodes_per_element();
        for (e, d) in dt.iter_mut().enumerate() {
            *d = self.courant_dt(space, u, t, cfl, e * nn..(e + 1) * nn)?;
        }
        Ok(())
    }

    /// The boundary numerical fluxes $\mathbf F^*\cdot\mathbf n\,s$ of the last evaluation.
    fn add_boundary_flux(&self, space: &DgSpace<D>, out: &mut [[f64; NV]]) -> Result<(), DgError> {
        space.check_boundary_len(out.len())?;
        let start = space.n_interior * space.nodes_per_face();
        for (o, f) in out.iter_mut().zip(&self.face_flux[start..]) {
            for k in 0..NV {
                o[k] += f[k];
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::HyperbolicOperator;
    use crate::dg::kernel::{set_wide_registers, wide_registers};
    use crate::dg::{
        BoundaryConditions, Dg, DgParams, FluxDifferencing, NodeSet, Parallelism, Semidiscretization, SpatialOperator,
        WeakForm,
    };
    use crate::equations::{ConservationLaw, Euler, Primitive};
    use crate::gas::IdealGas;
    use crate::mesh::CartesianMesh;
    use crate::riemann::{Hllc, Ranocha, Rusanov};

    fn state<const D: usize, const NV: usize>(law: &Euler<D>, x: &[f64; D]) -> [f64; NV]
    where
        Euler<D>: ConservationLaw<D, NV>,
    {
        let s: f64 = x.iter().enumerate().map(|(d, v)| (6.0 * v + d as f64).sin()).sum();
        law.conservative(&Primitive {
            density: 1.2 + 0.3 * s / D as f64,
            velocity: std::array::from_fn(|d| 250.0 * (4.0 * x[d] + 0.5).cos()),
            pressure: 1e5 * (1.0 + 0.2 * s / D as f64),
        })
    }

    /// The switch is global: each test that flips it holds this lock, so two
    /// such tests running in parallel cannot change each other's path.
    static SWITCH: std::sync::Mutex<()> = std::sync::Mutex::new(());

    /// The right-hand side of `semi` at t = 0 at the projection of `init`.
    fn rhs_at<const D: usize, const NV: usize, H: SpatialOperator<D, NV>>(
        mut semi: Semidiscretization<D, NV, H>,
        init: impl Fn(&[f64; D]) -> [f64; NV],
    ) -> Vec<[f64; NV]> {
        let u = semi.project(init);
        let mut du = vec![[0.0; NV]; u.len()];
        semi.rhs(&u, 0.0, &mut du).unwrap();
        du
    }

    /// `rhs()` built and evaluated on the AVX2/FMA path and on the as-built
    /// path, compared bitwise (on a processor without AVX2 both runs take the
    /// as-built path and the comparison says nothing more than determinism).
    fn assert_paths_agree<const NV: usize>(case: &str, rhs: impl Fn() -> Vec<[f64; NV]>) {
        let on = |wide: bool| {
            set_wide_registers(wide);
            let du = rhs();
            set_wide_registers(true);
            du
        };
        let (wide, narrow) = (on(true), on(false));
        assert_eq!(wide.len(), narrow.len(), "{case}");
        for (i, (a, b)) in wide.iter().zip(&narrow).enumerate() {
            for k in 0..NV {
                assert_eq!(a[k].to_bits(), b[k].to_bits(), "{case}, node {i}, variable {k}");
            }
        }
    }

    /// The Euler right-hand side through `vectorised`, weak and split form,
    /// both node sets, periodic perturbed meshes.
    #[test]
    fn the_wide_register_path_is_bitwise_the_as_built_one() {
        fn both<const D: usize, const NV: usize>(degree: usize, nodes: NodeSet, split: bool)
        where
            Euler<D>: ConservationLaw<D, NV>,
        {
            let mut mesh = CartesianMesh::<D>::cube(0.0, 1.0, 3, true).build().unwrap();
            mesh.perturb(0.2, 5).unwrap();
            let law = Euler::<D>::new(IdealGas::AIR);
            let params = DgParams { degree, parallelism: Parallelism::Serial, nodes };
            let init = |x: &[f64; D]| state(&law, x);
            assert_paths_agree(&format!("D = {D}, N = {degree}, {nodes:?}, split {split}"), || {
                let bcs = BoundaryConditions::new();
                if split {
                    let vol = FluxDifferencing(Ranocha);
                    rhs_at(Dg::new(&mesh, law, Hllc::default(), vol, bcs, params).unwrap(), init)
                } else {
                    rhs_at(Dg::new(&mesh, law, Rusanov, WeakForm, bcs, params).unwrap(), init)
                }
            });
        }
        let _switch = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
        println!("wide registers available: {}", wide_registers());
        for degree in [1, 3, 7] {
            both::<2, 4>(degree, NodeSet::GaussLobatto, false);
            both::<2, 4>(degree, NodeSet::GaussLegendre, false);
            both::<2, 4>(degree, NodeSet::GaussLobatto, true);
        }
        both::<3, 5>(2, NodeSet::GaussLobatto, false);
        both::<3, 5>(2, NodeSet::GaussLegendre, false);
        both::<3, 5>(3, NodeSet::GaussLobatto, true);
    }

    /// The same with boundary faces (slip walls on a box, not periodic), plain
    /// and with subcell finite-volume blending (a fixed factor under the split
    /// form, the indicator's factor under the weak form): the boundary
    /// conditions and the blending run inside the vectorised passes.
    #[test]
    fn the_wide_register_path_is_bitwise_the_as_built_one_on_walls_with_blending() {
        use crate::dg::boundary_conditions::SlipWall;
        use crate::dg::shock_capturing::{DensityTimesPressure, FixedBlending, HennemannGassner, SubcellBlending};
        fn both<const D: usize, const NV: usize>(degree: usize, nodes: NodeSet)
        where
            Euler<D>: ConservationLaw<D, NV>,
        {
            let mut mesh = CartesianMesh::<D>::cube(0.0, 1.0, 3, false).build().unwrap();
            mesh.perturb(0.2, 7).unwrap();
            let law = Euler::<D>::new(IdealGas::AIR);
            let params = DgParams { degree, parallelism: Parallelism::Serial, nodes };
            let bcs = || BoundaryConditions::new().with_all(mesh.boundary_tags(), || SlipWall::new(law));
            // A jump in density and pressure across x = 0.45 so the indicator blends.
            let jump = |x: &[f64; D]| {
                let mut u: [f64; NV] = state(&law, x);
                if x[0] > 0.45 {
                    u.iter_mut().for_each(|v| *v *= 0.2);
                }
                u
            };
            // Subcell blending is a Gauss–Lobatto scheme (Gauss–Legendre refuses it).
            let volumes = if nodes == NodeSet::GaussLobatto { 0..3 } else { 0..1 };
            for volume in volumes {
                let case = format!("D = {D}, N = {degree}, {nodes:?}, walls, volume term {volume}");
                assert_paths_agree(&case, || match volume {
                    0 => rhs_at(Dg::new(&mesh, law, Hllc::default(), WeakForm, bcs(), params).unwrap(), jump),
                    1 => {
                        let fixed = FixedBlending::new(0.4).unwrap();
                        let vol = SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, fixed);
                        rhs_at(Dg::new(&mesh, law, Rusanov, vol, bcs(), params).unwrap(), jump)
                    }
                    _ => {
                        let indicator = HennemannGassner::new(DensityTimesPressure);
                        let vol = SubcellBlending::new(WeakForm, Hllc::default(), indicator);
                        rhs_at(Dg::new(&mesh, law, Hllc::default(), vol, bcs(), params).unwrap(), jump)
                    }
                });
            }
        }
        let _switch = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
        for degree in [2, 5] {
            both::<2, 4>(degree, NodeSet::GaussLobatto);
        }
        both::<2, 4>(3, NodeSet::GaussLegendre);
        both::<3, 5>(2, NodeSet::GaussLobatto);
    }

    /// The same for Navier–Stokes (the viscous operator's gradient and
    /// divergence element passes run through `vectorised` too), BR1 and LDG.
    #[test]
    fn the_wide_register_path_is_bitwise_the_as_built_one_for_navier_stokes() {
        use crate::dg::{DgSpace, ParabolicOperator, ViscousScheme};
        use crate::equations::NavierStokes;
        use crate::gas::Sutherland;
        fn both<const D: usize, const NV: usize>(degree: usize, scheme: ViscousScheme)
        where
            Euler<D>: ConservationLaw<D, NV>,
            NavierStokes<D, Sutherland>: crate::equations::DiffusiveLaw<D, NV>,
        {
            let mut mesh = CartesianMesh::<D>::cube(0.0, 1e-3, 3, true).build().unwrap();
            mesh.perturb(0.2, 3).unwrap();
            let ns = NavierStokes::<D, _>::new(IdealGas::AIR, 0.72, Sutherland::AIR).unwrap();
            let euler = *ns.euler();
            let params = DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() };
            let space = DgSpace::new(&mesh, params).unwrap();
            assert_paths_agree(&format!("D = {D}, N = {degree}, {scheme}"), || {
                let hyp = HyperbolicOperator::new(&space, euler, Rusanov, WeakForm, BoundaryConditions::new()).unwrap();
                let visc = ParabolicOperator::new(&space, ns, scheme, BoundaryConditions::new()).unwrap();
                let semi = Semidiscretization::from_operator(space.clone(), hyp).with_operator(visc);
                rhs_at(semi, |x| state(&euler, &x.map(|v| v * 1e3)))
            });
        }
        let _switch = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
        for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
            both::<2, 4>(3, scheme);
            both::<2, 4>(6, scheme);
            both::<3, 5>(2, scheme);
        }
    }
}
