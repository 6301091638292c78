//! Volume integrals: the weak form and flux differencing, element by element.
//!
//! Both take the number of nodes per direction as a
//! [`LineLength`](super::kernel::LineLength): the operator passes
//! [`Fixed`](super::kernel::Fixed) for degrees 1–5, so every line loop has a
//! compile-time trip count and unrolls.
//!
//! A volume integral may keep values per element that it computes in a
//! pre-pass over the whole solution before any element kernel runs
//! ([`VolumeIntegral::prepare`]): a shock indicator and its blending factor,
//! smoothed across neighbours ([`DgSpace::neighbour`]), read back by the
//! kernel through [`ElementContext::cache`] and available for output after
//! the right-hand side ([`super::HyperbolicOperator::volume_cache`]).

use super::kernel::LineLength;
use super::{DgError, DgOperators, DgSpace, MAX_DEGREE};
use crate::equations::ConservationLaw;
use crate::riemann::VolumeFlux;

/// What an element kernel knows besides its states and metric terms.
#[derive(Clone, Copy, Debug)]
pub struct ElementContext<'a> {
    element: usize,
    cache: &'a [f64],
    weight: f64,
    affine: bool,
}

impl<'a> ElementContext<'a> {
    pub(crate) fn new(element: usize, cache: &'a [f64], affine: bool) -> Self {
        Self { element, cache, weight: 1.0, affine }
    }

    /// The same element with another pre-pass slice and the weight
    /// multiplied by `factor` (how a blended volume integral calls its parts).
    #[inline(always)]
    pub fn part(&self, cache: &'a [f64], factor: f64) -> Self {
        Self { element: self.element, cache, weight: self.weight * factor, affine: self.affine }
    }

    /// Whether the element's metric terms are one constant
    /// ([`DgSpace::is_affine`]), so a kernel may take its affine path.
    #[inline(always)]
    pub fn is_affine(&self) -> bool {
        self.affine
    }

    /// The factor the kernel multiplies its volume term by (1 unless the
    /// kernel is one part of a blend, e.g. $1 - \alpha$ for the high-order
    /// part of [`crate::dg::shock_capturing::SubcellBlending`]).
    #[inline(always)]
    pub fn weight(&self) -> f64 {
        self.weight
    }

    /// The element index.
    #[inline(always)]
    pub fn element(&self) -> usize {
        self.element
    }

    /// This element's values of the pre-pass ([`VolumeIntegral::cache_len`]
    /// of them; empty without a pre-pass).
    #[inline(always)]
    pub fn cache(&self) -> &'a [f64] {
        self.cache
    }
}

/// How often a volume integral's pre-pass ([`VolumeIntegral::prepare`]) runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum PrePassFrequency {
    /// Before every right-hand side (every Runge–Kutta stage). The default.
    #[default]
    EveryStage,
    /// Once per time step, at its start state, and kept for the step's own
    /// right-hand sides (FLEXI offers this for its shock indicator). It
    /// takes effect only where the time integrator announces its steps
    /// ([`crate::ode::OdeSystem::begin_step`], which says how many
    /// right-hand sides follow: the Runge–Kutta integrators and the
    /// steady-state driver); every other evaluation (another integrator, a
    /// diagnostic `rhs` call, a right-hand side after the step's own) runs
    /// the pre-pass, as [`Self::EveryStage`].
    EveryStep,
}

/// How the volume term of an element is computed.
pub trait VolumeIntegral<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// Values kept per element by the pre-pass (default 0: no pre-pass).
    fn cache_len(&self) -> usize {
        0
    }

    /// The pre-pass, once per right-hand side before the element kernels:
    /// fills `cache[e * cache_len()..(e + 1) * cache_len()]` for every
    /// element `e` from the solution `u` at time `t` (it may read neighbours
    /// and its own values, e.g. to smooth an indicator). Called only when
    /// [`cache_len`](Self::cache_len) is positive; the default does nothing.
    /// An error stops the right-hand side.
    fn prepare(
        &self,
        _law: &L,
        _space: &DgSpace<D>,
        _u: &[[f64; NV]],
        _t: f64,
        _cache: &mut [f64],
    ) -> Result<(), DgError> {
        Ok(())
    }

    /// How often the pre-pass runs (default [`PrePassFrequency::EveryStage`]).
    fn pre_pass_frequency(&self) -> PrePassFrequency {
        PrePassFrequency::EveryStage
    }

    /// Whether the volume term is right on Gauss–Legendre nodes, where the
    /// faces are interpolated ([`super::NodeSet::GaussLegendre`]). Default
    /// `false` (the operator then refuses such a space); the weak form says
    /// `true`. Flux differencing does not: its summation-by-parts form
    /// $2D - \operatorname{diag}(B)/w$ holds only on nodes that contain the
    /// faces.
    fn supports_gauss_legendre(&self) -> bool {
        false
    }

    /// The matrix $\hat D$ (row-major, $(N+1)^2$) if the volume term is
    /// $V^d_i = \sum_m \hat D_{im}\tilde{\mathbf F}^d_m$ of the nodal
    /// contravariant fluxes along every direction (the weak form), so a
    /// blend can fuse its pass over the nodal fluxes with this one. Default
    /// `None`.
    fn nodal_flux_matrix<'a>(&self, _op: &'a DgOperators) -> Option<&'a [f64]> {
        None
    }

    /// Adds the volume term $\sum_d V^d_i$ of one element, times
    /// [`ElementContext::weight`], to `out[i]`, for
    /// its states `u` and metric terms `metric[i][d]` $= J\mathbf a^d$ at node `i`
    /// (tensor ordering, `n.get()` nodes per direction); `ctx` gives the
    /// element index and its pre-pass values.
    #[allow(clippy::too_many_arguments)]
    fn element<N: LineLength>(
        &self,
        law: &L,
        op: &DgOperators,
        n: N,
        ctx: ElementContext<'_>,
        u: &[[f64; NV]],
        metric: &[[[f64; D]; D]],
        out: &mut [[f64; NV]],
    );
}

/// The standard weak-form volume integral, $\sum_m \hat D_{im} \tilde{\mathbf F}^d_m$
/// with $\tilde{\mathbf F}^d = \mathbf F\,J\mathbf a^d$.
///
/// Evaluated line by line along direction 0: the contravariant fluxes of
/// the line's nodes (one call of [`ConservationLaw::flux_contravariant`]
/// per node, so the pressure of an Euler state is computed once, not once
/// per direction) go to a line buffer on the stack, then to every node
/// they reach along each direction.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WeakForm;

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> VolumeIntegral<D, NV, L> for WeakForm {
    fn supports_gauss_legendre(&self) -> bool {
        true
    }

    #[inline(always)]
    fn nodal_flux_matrix<'a>(&self, op: &'a DgOperators) -> Option<&'a [f64]> {
        Some(&op.d_weak)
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
        let k = n.get();
        scatter_nodal_fluxes(law, n, &op.d_weak[..k * k], ctx.weight(), u, metric, out);
    }
}

/// Adds $\sum_d \sum_m s\,C_{im}\tilde{\mathbf F}^d_m$ (along each direction
/// $d$, $m$ running over the line through $i$) of one element to `out`, for
/// the row-major $n \times n$ matrix `c` and the scale `s`. The weak form
/// with $C = \hat D$; the fused subcell blend with $(1-\alpha)\hat D + \alpha B$.
///
/// Line by line along direction 0 (contiguous nodes): the contravariant
/// fluxes of the line's $n$ nodes (one call of
/// [`ConservationLaw::flux_contravariant`] each) go to a line buffer; the
/// direction-0 term of each node of the line is a dot product accumulated
/// in registers, and the term of direction $d \ge 1$ adds
/// $s\,C_{i m_d}$ times the whole buffer to the parallel line at index $i$
/// along $d$ (the buffer's line sits at index $m_d$; a contiguous update). No store waits on the one before
/// it, as a node-by-node scatter along direction 0 does.
#[inline(always)]
pub(crate) fn scatter_nodal_fluxes<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, N: LineLength>(
    law: &L,
    n: N,
    c: &[f64],
    scale: f64,
    u: &[[f64; NV]],
    metric: &[[[f64; D]; D]],
    out: &mut [[f64; NV]],
) {
    let n = n.get();
    let nn = n.pow(D as u32);
    let (u, metric, out, c) = (&u[..nn], &metric[..nn], &mut out[..nn], &c[..n * n]);
    let mut g = [[[0.0; NV]; D]; MAX_DEGREE + 1];
    let g = &mut g[..n];
    // Explicit loops rather than closures: a closure that is not inlined
    // would see `n` as a run-time value and lose the unrolling.
    for line in 0..nn / n {
        let start = line * n;
        for (m, gm) in g.iter_mut().enumerate() {
            *gm = law.flux_contravariant(&u[start + m], &metric[start + m]);
        }
        for i in 0..n {
            let mut acc = [0.0; NV];
            for (m, gm) in g.iter().enumerate() {
                let w = c[i * n + m];
                for k in 0..NV {
                    acc[k] += w * gm[0][k];
                }
            }
            let o = &mut out[start + i];
            for k in 0..NV {
                o[k] += scale * acc[k];
            }
        }
        let (mut stride, mut rest) = (n, line);
        for d in 1..D {
            let md = rest % n;
            rest /= n;
            let base = start - md * stride;
            for i in 0..n {
                let w = scale * c[i * n + md];
                let o = &mut out[base + i * stride..base + i * stride + n];
                for (om, gm) in o.iter_mut().zip(g.iter()) {
                    for k in 0..NV {
                        om[k] += w * gm[d][k];
                    }
                }
            }
            stride *= n;
        }
    }
}

/// The flux-differencing volume integral with a symmetric two-point flux,
/// $V^d_i = \sum_m D^{\text{split}}_{im}\,\mathbf F^\#(\mathbf u_i, \mathbf u_m,
/// \overline{J\mathbf a^d}_{im})$, line by line (each pair once, by symmetry).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FluxDifferencing<V>(pub V);

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, V: VolumeFlux<D, NV, L>> VolumeIntegral<D, NV, L>
    for FluxDifferencing<V>
{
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
        let n = n.get();
        let nn = n.pow(D as u32);
        let weight = ctx.weight();
        let ds = &op.d_split[..n * n];
        let mut states = [[0.0; NV]; MAX_DEGREE + 1];
        let mut line_metric = [[0.0; D]; MAX_DEGREE + 1];
        let mut line_out = [[0.0; NV]; MAX_DEGREE + 1];
        let mut s = 1;
        for d in 0..D {
            for o in 0..nn / (s * n) {
                for inner in 0..s {
                    let start = o * s * n + inner;
                    for m in 0..n {
                        states[m] = u[start + m * s];
                        line_metric[m] = metric[start + m * s][d];
                        line_out[m] = [0.0; NV];
                    }
                    for i in 0..n {
                        // Diagonal: F#(u_i, u_i) = F(u_i) (consistency).
                        let f = law.flux(&states[i], &line_metric[i]);
                        let dii = ds[i * n + i];
                        for k in 0..NV {
                            line_out[i][k] += dii * f[k];
                        }
                        for m in i + 1..n {
                            let avg: [f64; D] = std::array::from_fn(|c| 0.5 * (line_metric[i][c] + line_metric[m][c]));
                            let f = self.0.two_point(law, &states[i], &states[m], &avg);
                            let (a, b) = (ds[i * n + m], ds[m * n + i]);
                            for k in 0..NV {
                                line_out[i][k] += a * f[k];
                                line_out[m][k] += b * f[k];
                            }
                        }
                    }
                    for m in 0..n {
                        let o = &mut out[start + m * s];
                        for k in 0..NV {
                            o[k] += weight * line_out[m][k];
                        }
                    }
                }
            }
            s *= n;
        }
    }
}
