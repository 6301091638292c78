//! Subcell finite-volume blending (Hennemann et al. 2021): per element, the
//! volume term
//! $$V_i = (1 - \alpha_e)\,V^{\text{DG}}_i + \alpha_e\,V^{\text{FV}}_i,$$
//! with $V^{\text{DG}}$ any high-order [`VolumeIntegral`] (weak or split
//! form) and $V^{\text{FV}}$ a first-order finite volume on the LGL
//! subcells: along direction $d$, subcell $i$ spans the weight $w_i$ of the
//! reference line, and
//! $$V^{\text{FV}}_i = \frac{\hat{\mathbf F}_{i+1/2} - \hat{\mathbf F}_{i-1/2}}{w_i},\qquad
//! \hat{\mathbf F}_{k-1/2} = \mathbf F^*(\mathbf u_{k-1}, \mathbf u_k, \hat{\mathbf n}_k)\,|\mathbf n_k|,$$
//! for the interior subcell interfaces $k = 1..N$, with
//! $\hat{\mathbf F}_{-1/2} = \hat{\mathbf F}_{N+1/2} = 0$ (the element faces
//! keep the DG surface term, lifted with $1/w_0$, which is the FV flux
//! through the outer subcell faces). The subcell normals are the cumulative
//! sums
//! $$\mathbf n_k = J\mathbf a^d_0 + \sum_{i<k} w_i \sum_m D_{im}\,J\mathbf a^d_m,$$
//! which end at $J\mathbf a^d_N$ and, with the discrete metric identities,
//! make the subcell scheme free-stream preserving on curved and perturbed
//! meshes (Hennemann et al. 2021, eqs. (14), (B.53); Trixi.jl's
//! `calc_normalvectors_subcell_fv!`). On an affine element they are the
//! constant $J\mathbf a^d$.
//!
//! Properties (tested): conservative for any $\alpha$ (both volume terms
//! telescope, the element mean changes only through the face fluxes);
//! $\alpha = 0$ is the high-order scheme bit for bit; $\alpha = 1$ is the
//! first-order scheme on the subcell grid; free stream on perturbed meshes.
//! The element mean update does not depend on $\alpha$, so with the
//! [`super::ZhangShuLimiter`] the blended scheme keeps the positivity of
//! the element means that the limiter needs (see [`super`]).
//!
//! With the [`crate::riemann::Rusanov`] subcell flux on an affine element
//! (constant metric terms: every Cartesian element) the finite volume runs
//! in nodal parts, fused with the weak form when that is the high-order
//! part (the private `subcell_rusanov` kernels: the same scheme up to
//! round-off, one flux per node instead of two per subcell interface).
//! Other fluxes, curved elements and degrees above 5 take the
//! per-interface loop below.

use super::BlendingIndicator;
use super::subcell_rusanov::{FUSED_MAX_LINE, rusanov_subcell_affine, rusanov_subcell_curved};
use crate::dg::kernel::{KernelJob, LineLength, dispatch, for_each_line};
use crate::dg::{DgError, DgOperators, DgSpace, ElementContext, Parallelism, PrePassFrequency, VolumeIntegral};
use crate::equations::ConservationLaw;
use crate::riemann::NumericalFlux;
use rayon::prelude::*;

/// Values the blending keeps per element: $\alpha$ as used, then $\alpha$ before smoothing.
pub const BLENDING_CACHE_LEN: usize = 2;

/// The high-order volume integral `V` blended with a subcell finite volume
/// of surface flux `F`, by the factor of the indicator `B` (see the module
/// documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SubcellBlending<V, F, B> {
    high: V,
    fv_flux: F,
    indicator: B,
    frequency: PrePassFrequency,
}

impl<V, F, B> SubcellBlending<V, F, B> {
    /// Blends `high` (which must have no pre-pass of its own: the weak form
    /// or flux differencing) with the subcell finite volume of `fv_flux`,
    /// by `indicator`'s factor.
    pub fn new(high: V, fv_flux: F, indicator: B) -> Self {
        Self { high, fv_flux, indicator, frequency: PrePassFrequency::EveryStage }
    }

    /// The blending factors evaluated before every stage (the default,
    /// [`PrePassFrequency::EveryStage`]) or once per time step
    /// ([`PrePassFrequency::EveryStep`]: at the step's start state, kept
    /// for its stages; the indicator's cost divided by the stages, at the
    /// price of factors that lag the stage states). The frequency is
    /// [`VolumeIntegral::pre_pass_frequency`].
    pub fn with_pre_pass_frequency(mut self, frequency: PrePassFrequency) -> Self {
        self.frequency = frequency;
        self
    }

    /// The high-order volume integral.
    pub fn high_order(&self) -> &V {
        &self.high
    }

    /// The subcell finite-volume flux.
    pub fn fv_flux(&self) -> &F {
        &self.fv_flux
    }

    /// The indicator.
    pub fn indicator(&self) -> &B {
        &self.indicator
    }

    /// The factor $\alpha$ of every element from a pre-pass cache (the
    /// operator's [`crate::dg::HyperbolicOperator::volume_cache`]), as one
    /// value per node for output ([`crate::io::vtk::PointField`]); an error
    /// if `cache` is not of `space`.
    pub fn alpha_per_node<const D: usize>(space: &DgSpace<D>, cache: &[f64]) -> Result<Vec<f64>, DgError> {
        if cache.len() != space.n_elements() * BLENDING_CACHE_LEN {
            return Err(DgError::SizeMismatch {
                what: "volume cache",
                expected: space.n_elements() * BLENDING_CACHE_LEN,
                got: cache.len(),
            });
        }
        let nn = space.nodes_per_element();
        Ok(cache.chunks(BLENDING_CACHE_LEN).flat_map(|c| std::iter::repeat_n(c[0], nn)).collect())
    }
}

impl<const D: usize, const NV: usize, L, V, F, B> VolumeIntegral<D, NV, L> for SubcellBlending<V, F, B>
where
    L: ConservationLaw<D, NV>,
    V: VolumeIntegral<D, NV, L>,
    F: NumericalFlux<D, NV, L>,
    B: BlendingIndicator<D, NV, L>,
{
    /// $\alpha$ as used, $\alpha$ before smoothing.
    fn cache_len(&self) -> usize {
        BLENDING_CACHE_LEN
    }

    fn pre_pass_frequency(&self) -> PrePassFrequency {
        self.frequency
    }

    /// $\alpha$ of every element, then the neighbour smoothing. Errors: a
    /// high-order part with a pre-pass of its own, an invalid indicator
    /// variable, a non-finite indicator value (time, element, node, state).
    fn prepare(&self, law: &L, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cache: &mut [f64]) -> Result<(), DgError> {
        if self.high.cache_len() > 0 {
            return Err(DgError::InvalidParameter {
                field: "volume integral",
                reason: "the high-order part of a subcell blending must not have a pre-pass of its own".into(),
            });
        }
        self.indicator.validate()?;
        let nn = space.nodes_per_element();
        space.check_len("u", u.len())?;
        // The element loop compiled for the line length (degrees 1-5), so the modal transform unrolls.
        let r = dispatch(space.operators().n(), Indicate { indicator: &self.indicator, law, space, u, cache });
        if let Err((e, i, reason)) = r {
            return Err(space.state_error(t, e, i, &u[e * nn + i], reason));
        }
        if self.indicator.smoothing() {
            for e in 0..space.n_elements() {
                let mut a = cache[e * BLENDING_CACHE_LEN + 1];
                for f in 0..2 * D {
                    if let Some(nb) = space.neighbour(e, f) {
                        a = a.max(0.5 * cache[nb * BLENDING_CACHE_LEN + 1]);
                    }
                }
                cache[e * BLENDING_CACHE_LEN] = a;
            }
        }
        Ok(())
    }

    #[inline(always)]
    fn element<N: LineLength>(
        &self,
        law: &L,
        op: &DgOperators,
        n: N,
        ctx: ElementContext<'_>,
        u: &[[f64; NV]],
        metric: &[[[f64; D]; D]],
        out: &mut [[f64; NV]],
    ) {
        // No pre-pass value (a context built by hand): the high-order scheme.
        let alpha = ctx.cache().first().copied().unwrap_or(0.0);
        // A Rusanov subcell flux on an affine element: nodal parts, fused with the weak form.
        if alpha > 0.0 && F::RUSANOV_FORM && ctx.is_affine() && n.get() <= FUSED_MAX_LINE {
            let fused = if alpha < 1.0 { self.high.nodal_flux_matrix(op) } else { None };
            if fused.is_none() && alpha < 1.0 {
                self.high.element(law, op, n, ctx.part(&[], 1.0 - alpha), u, metric, out);
            }
            let high = fused.map(|d| (d, ctx.weight() * (1.0 - alpha)));
            rusanov_subcell_affine(law, op, n, high, ctx.weight() * alpha, u, metric, out);
            return;
        }
        if alpha < 1.0 {
            self.high.element(law, op, n, ctx.part(&[], 1.0 - alpha), u, metric, out);
        }
        // A Rusanov subcell flux on a curved element: nodal fluxes and wave speeds, once per node.
        if alpha > 0.0
            && !(F::RUSANOV_FORM
                && n.get() <= FUSED_MAX_LINE
                && rusanov_subcell_curved(law, op, n, ctx.weight() * alpha, u, metric, out))
        {
            subcell_finite_volume(law, &self.fv_flux, op, n, ctx.weight() * alpha, u, metric, out);
        }
    }
}

/// Per-element indicator values `[α, α]` into the cache, as a [`KernelJob`];
/// the error of the lowest failing element (element, node, reason).
struct Indicate<'a, const D: usize, const NV: usize, L, B> {
    indicator: &'a B,
    law: &'a L,
    space: &'a DgSpace<D>,
    u: &'a [[f64; NV]],
    cache: &'a mut [f64],
}

impl<const D: usize, const NV: usize, L, B> KernelJob for Indicate<'_, D, NV, L, B>
where
    L: ConservationLaw<D, NV>,
    B: BlendingIndicator<D, NV, L>,
{
    type Output = Result<(), (usize, usize, String)>;
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        let (space, u, nn) = (self.space, self.u, self.space.nodes_per_element());
        let ops = space.operators();
        let job = |(e, c): (usize, &mut [f64])| -> Self::Output {
            let ue = &u[e * nn..(e + 1) * nn];
            let a = self.indicator.alpha(self.law, ops, n, ue).map_err(|(i, r)| (e, i, r))?;
            c[0] = a;
            c[1] = a;
            Ok(())
        };
        // The lowest failing element wins, so the error is the same in serial and parallel runs.
        let first = |a: Self::Output, b: Self::Output| match (a, b) {
            (Err(x), Err(y)) => Err(if x.0 <= y.0 { x } else { y }),
            (Err(x), _) | (_, Err(x)) => Err(x),
            _ => Ok(()),
        };
        match space.effective_parallelism() {
            Parallelism::Serial => self.cache.chunks_mut(BLENDING_CACHE_LEN).enumerate().map(job).fold(Ok(()), first),
            Parallelism::Rayon => {
                self.cache.par_chunks_mut(BLENDING_CACHE_LEN).enumerate().map(job).reduce(|| Ok(()), first)
            }
        }
    }
}

/// Adds `weight` times the subcell finite-volume term $V^{\text{FV}}$ (see
/// the module documentation) of one element to `out`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn subcell_finite_volume<const D: usize, const NV: usize, L, F, N>(
    law: &L,
    flux: &F,
    op: &DgOperators,
    n: N,
    weight: f64,
    u: &[[f64; NV]],
    metric: &[[[f64; D]; D]],
    out: &mut [[f64; NV]],
) where
    L: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, L>,
    N: LineLength,
{
    let w = &op.weights[..n.get()];
    for_each_subcell_interface(op, n, metric, |l, r, k, normal, len| {
        let unit: [f64; D] = std::array::from_fn(|x| normal[x] / len);
        let f = flux.flux(law, &u[l], &u[r], &unit);
        let (a, b) = (weight * len / w[k - 1], weight * len / w[k]);
        for c in 0..NV {
            out[l][c] += a * f[c];
            out[r][c] -= b * f[c];
        }
    });
}

/// Calls `f(left, right, k, n_k, |n_k|)` for every interior subcell
/// interface $k = 1..N$ of every line of one element: the nodes on either
/// side (element-local indices) and the subcell normal $\mathbf n_k$ (the
/// cumulative sum of the module documentation) with its length.
#[inline(always)]
pub(super) fn for_each_subcell_interface<const D: usize, N: LineLength>(
    op: &DgOperators,
    n: N,
    metric: &[[[f64; D]; D]],
    mut f: impl FnMut(usize, usize, usize, &[f64; D], f64),
) {
    let n = n.get();
    let (w, dm) = (&op.weights[..n], op.d.as_slice());
    for_each_line::<D>(n, |d, start, s| {
        let mut normal = metric[start][d];
        for k in 1..n {
            let i = k - 1;
            for m in 0..n {
                let c = w[i] * dm[i * n + m];
                let ja = &metric[start + m * s][d];
                for x in 0..D {
                    normal[x] += c * ja[x];
                }
            }
            let len = normal.iter().map(|v| v * v).sum::<f64>().sqrt();
            f(start + i * s, start + k * s, k, &normal, len);
        }
    });
}
