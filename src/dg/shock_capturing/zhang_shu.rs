//! The positivity-preserving limiter of Zhang & Shu (2010) for the Euler
//! equations, as a Runge–Kutta stage limiter, and a bounds monitor.
//!
//! Per element, with the mean $\bar{\mathbf u} = \sum_i w_i J_i \mathbf u_i /
//! \sum_i w_i J_i$ over the LGL nodes (tensor weights $w_i$, Jacobian $J_i$)
//! and floors $\epsilon_\rho = \epsilon\,\bar\rho$, $\epsilon_p =
//! \epsilon\,p(\bar{\mathbf u})$ (relative, so the limiter is the same in
//! any units; $\epsilon = 10^{-10}$ by default where Zhang & Shu use the
//! absolute $\min(10^{-13}, \bar\rho, \bar p)$ of a nondimensional code):
//!
//! 1. density: $\theta_1 = \min\big(1, (\bar\rho - \epsilon_\rho)/(\bar\rho - \min_i\rho_i)\big)$,
//!    $\rho_i \leftarrow \bar\rho + \theta_1(\rho_i - \bar\rho)$;
//! 2. pressure: for every node with $p(\mathbf u_i) < \epsilon_p$, $t_i \in
//!    [0, 1)$ solves $p(\bar{\mathbf u} + t(\mathbf u_i - \bar{\mathbf u})) =
//!    \epsilon_p$ (a quadratic for $\rho p/(\gamma - 1) = \rho E - |\mathbf
//!    m|^2/2$, smallest root in $[0, 1]$; where round-off leaves no root the
//!    bound $t_i = (\bar p - \epsilon_p)/(\bar p - p_i)$, valid because $p$
//!    is concave in $\mathbf u$, is taken); $\theta_2 = \min_i t_i$ and
//!    $\mathbf u_i \leftarrow \bar{\mathbf u} + \theta_2(\mathbf u_i - \bar{\mathbf u})$.
//!
//! Near vacuum $p$ is so steep along the segment that one rounding of
//! $\theta_2$ can move a node's pressure below the floor; $\theta_2$ is then
//! shrunk (by factors $1 - 2^{-k}$, at most 40 times, then 0: the mean) until
//! every node, as evaluated, clears it. So every node leaves with
//! $\rho_i \ge \epsilon_\rho$ (to one rounding) and $p_i \ge \epsilon_p$ exactly.
//!
//! Both steps keep the element mean, so the limiter conserves mass,
//! momentum and energy; it changes nothing in an element whose nodes are
//! above the floors. It needs an admissible mean, which the DG update provides
//! (Zhang & Shu 2010, §3, for the LGL quadrature; here in the
//! Courant units of [`crate::dg::HyperbolicOperator`]) when each stage is a
//! forward-Euler step of Courant number at most
//! [`ZhangShuLimiter::courant_number`] $= (N+1)\hat w_1 = 1/N$
//! ($\hat w_1 = 1/(N(N+1))$ the first LGL weight on $[0, 1]$) for the
//! local Lax–Friedrichs (Rusanov) flux, whose dissipation speed
//! $\max(|v_L| + c_L, |v_R| + c_R)$ is the nodal speed `max_dt` uses: the
//! mean update splits into first-order three-point LLF updates of step
//! $\Delta t/\hat w_1$, positive at Courant number 1. For HLL-type fluxes
//! (HLL, HLLE, HLLC) the three-point argument needs the two Riemann fans not
//! to interact, Courant number 1/2 in the flux's bounding speeds
//! (Einfeldt's may exceed the nodal $|v| + c$): use
//! [`ZhangShuLimiter::courant_number_hll`] $= 1/(2N)$, with a margin. The
//! time integrator must be strong-stability preserving (a convex
//! combination of such steps: SSP RK2/3, SSP RK(10,4) at its SSP
//! coefficient), and the bound holds for the wave speeds of every stage
//! state, while a step is sized from the state at its start: leave a margin. The means do not depend on the volume term, so
//! the same holds with [`super::SubcellBlending`]. An element whose mean is
//! inadmissible cannot be repaired: the limiter returns
//! [`DgError::InvalidState`] with time, element and mean state (Trixi.jl
//! flattens such an element silently; we do not).
//!
//! Reference: X. Zhang, C.-W. Shu, *On positivity-preserving high order
//! discontinuous Galerkin schemes for compressible Euler equations on
//! rectangular meshes*, J. Comput. Phys. 229 (2010) 8918–8934, §2–3.

use crate::dg::{DgError, DgSpace, Parallelism, StageLimiter};
use crate::equations::Euler;
use rayon::prelude::*;
use std::sync::{Arc, Mutex};

/// Bounds of the solution seen by a [`ZhangShuLimiter`] after limiting.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bounds {
    /// Smallest nodal density (kg/m³).
    pub min_density: f64,
    /// Smallest nodal pressure (Pa).
    pub min_pressure: f64,
    /// Smallest nodal $p\rho^{-\gamma}$ (the specific entropy's argument,
    /// Pa m^{3γ}/kg^γ): the minimum entropy principle (Tadmor 1986) says it
    /// should not fall below its initial minimum.
    pub min_entropy: f64,
    /// Elements the limiter changed (summed over calls).
    pub limited_elements: u64,
    /// Limiter calls (stage states and step results).
    pub calls: u64,
}

impl Bounds {
    /// Nothing seen yet.
    pub const EMPTY: Bounds = Bounds {
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        min_entropy: f64::INFINITY,
        limited_elements: 0,
        calls: 0,
    };

    fn merge(self, o: Bounds) -> Bounds {
        Bounds {
            min_density: self.min_density.min(o.min_density),
            min_pressure: self.min_pressure.min(o.min_pressure),
            min_entropy: self.min_entropy.min(o.min_entropy),
            limited_elements: self.limited_elements + o.limited_elements,
            calls: self.calls + o.calls,
        }
    }
}

/// A shared handle on the bounds a limiter records (clone it before the
/// limiter moves into the semidiscretization; read it during or after the run).
#[derive(Clone, Debug)]
pub struct BoundsMonitor(Arc<Mutex<Bounds>>);

impl Default for BoundsMonitor {
    fn default() -> Self {
        Self(Arc::new(Mutex::new(Bounds::EMPTY)))
    }
}

impl BoundsMonitor {
    /// The bounds since the last [`reset`](Self::reset).
    pub fn bounds(&self) -> Bounds {
        *self.0.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Forgets what was seen (e.g. at the start of each step, for per-step bounds).
    pub fn reset(&self) {
        *self.0.lock().unwrap_or_else(|e| e.into_inner()) = Bounds::EMPTY;
    }

    fn record(&self, b: Bounds) {
        let mut g = self.0.lock().unwrap_or_else(|e| e.into_inner());
        *g = g.merge(b);
    }
}

/// The Zhang–Shu limiter for [`Euler`] (see the module documentation).
#[derive(Clone, Debug)]
pub struct ZhangShuLimiter<const D: usize> {
    law: Euler<D>,
    relative_floor: f64,
    monitor: BoundsMonitor,
    entropy_bounds: bool,
}

impl<const D: usize> ZhangShuLimiter<D> {
    /// The limiter for `law` with the relative floor $\epsilon = 10^{-10}$.
    pub fn new(law: Euler<D>) -> Self {
        Self { law, relative_floor: 1e-10, monitor: BoundsMonitor::default(), entropy_bounds: true }
    }

    /// Whether the bounds include the minimum of $p\rho^{-\gamma}$ (default
    /// on). It costs one `powf` per node, about as much as the rest of the
    /// limiter on admissible data (`benches/shock_capturing.rs`); off, the
    /// bound reads `f64::INFINITY`.
    pub fn with_entropy_bounds(mut self, on: bool) -> Self {
        self.entropy_bounds = on;
        self
    }

    /// Sets the relative floor $\epsilon \in (0, 1)$.
    pub fn with_relative_floor(mut self, floor: f64) -> Result<Self, DgError> {
        if !(floor > 0.0 && floor < 1.0) {
            return Err(DgError::InvalidParameter {
                field: "relative_floor",
                reason: format!("{floor} is outside (0, 1)"),
            });
        }
        self.relative_floor = floor;
        Ok(self)
    }

    /// The relative floor.
    pub fn relative_floor(&self) -> f64 {
        self.relative_floor
    }

    /// A handle on the bounds this limiter records.
    pub fn monitor(&self) -> BoundsMonitor {
        self.monitor.clone()
    }

    /// The largest Courant number (in the units of
    /// [`crate::dg::SpatialOperator::max_dt`]) at which each forward-Euler
    /// stage keeps the element means admissible: $(N+1)\hat w_1 = 1/N$ for
    /// $N \ge 1$ ($\hat w_1 = 1/(N(N+1))$, Zhang & Shu 2010), 1 at $N = 0$,
    /// for the local Lax–Friedrichs (Rusanov) flux, positive at Courant
    /// number 1 in the nodal speeds $|v| + c$ (see the module documentation).
    pub fn courant_number(degree: usize) -> f64 {
        if degree == 0 { 1.0 } else { 1.0 / degree as f64 }
    }

    /// The same for HLL-type fluxes (HLL, HLLE, HLLC), positive at Courant
    /// number 1/2 in their bounding speeds: $1/(2N)$, 1/2 at $N = 0$. The
    /// bounding speeds (Einfeldt's) may exceed the nodal speeds of `max_dt`;
    /// leave a margin.
    pub fn courant_number_hll(degree: usize) -> f64 {
        0.5 * Self::courant_number(degree)
    }
}

/// The mean over element `e` of the states `ue`: $\sum_i w_i J_i \mathbf u_i / \sum_i w_i J_i$.
pub(crate) fn element_mean<const D: usize, const NV: usize>(
    space: &DgSpace<D>,
    e: usize,
    ue: &[[f64; NV]],
) -> [f64; NV] {
    let n = space.ops.n();
    let w = &space.ops.weights;
    let nn = ue.len();
    let base = e * nn;
    let mut sum = [0.0; NV];
    let mut vol = 0.0;
    super::for_each_tensor_node::<D>(n, |i, idx| {
        let wi = (0..D).fold(1.0, |a, d| a * w[idx[d]]);
        let wj = wi / space.inv_jacobian[base + i];
        vol += wj;
        for k in 0..NV {
            sum[k] += wj * ue[i][k];
        }
    });
    sum.map(|s| s / vol)
}

/// The smallest $t \in [0, 1]$ with $p(\bar{\mathbf u} + t\,\Delta) = \epsilon_p$,
/// for a node with $p(\bar{\mathbf u} + \Delta) < \epsilon_p \le p(\bar{\mathbf u})$.
fn pressure_root<const D: usize, const NV: usize>(
    law: &Euler<D>,
    mean: &[f64; NV],
    node: &[f64; NV],
    floor: f64,
) -> f64 {
    let g1 = law.gamma() - 1.0;
    let delta: [f64; NV] = std::array::from_fn(|k| node[k] - mean[k]);
    let (mut mm, mut md, mut dd) = (0.0, 0.0, 0.0);
    for k in 1..=D {
        mm += mean[k] * mean[k];
        md += mean[k] * delta[k];
        dd += delta[k] * delta[k];
    }
    let e = D + 1;
    // g(t) = ρ(t)E(t) - |m(t)|²/2 - ε ρ(t)/(γ-1) = a t² + b t + c, g(0) > 0 > g(1).
    let a = delta[0] * delta[e] - 0.5 * dd;
    let b = mean[0] * delta[e] + delta[0] * mean[e] - md - floor * delta[0] / g1;
    let c = mean[0] * mean[e] - 0.5 * mm - floor * mean[0] / g1;
    let in_range = |t: f64| (0.0..=1.0).contains(&t).then_some(t);
    let root = if a.abs() <= 1e-14 * (b.abs() + c.abs()) {
        in_range(-c / b)
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            None
        } else {
            // Stable roots: q = -(b + sign(b)√disc)/2, t = q/a, c/q.
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            let (t1, t2) = (q / a, c / q);
            match (in_range(t1), in_range(t2)) {
                (Some(x), Some(y)) => Some(x.min(y)),
                (x, y) => x.or(y),
            }
        }
    };
    root.unwrap_or_else(|| {
        // Concavity of p: p(ū + tΔ) ≥ (1 - t) p̄ + t p_node.
        let (pm, pn) = (law.pressure(mean), law.pressure(node));
        ((pm - floor) / (pm - pn)).clamp(0.0, 1.0)
    })
}

/// $\bar{\mathbf u} + \theta(\mathbf u - \bar{\mathbf u})$.
#[inline]
fn blend<const NV: usize>(mean: &[f64; NV], u: &[f64; NV], theta: f64) -> [f64; NV] {
    std::array::from_fn(|k| mean[k] + theta * (u[k] - mean[k]))
}

/// Limits one element of a `NV`-variable Euler state (see the module documentation).
fn limit_element_nv<const D: usize, const NV: usize>(
    law: &Euler<D>,
    (relative_floor, entropy): (f64, bool),
    space: &DgSpace<D>,
    e: usize,
    ue: &mut [[f64; NV]],
    t: f64,
) -> Result<Bounds, DgError> {
    let mean = element_mean(space, e, ue);
    let p_mean = law.pressure(&mean);
    if !(mean[0] > 0.0 && p_mean > 0.0 && mean.iter().all(|v| v.is_finite())) {
        return Err(DgError::InvalidState {
            time: t,
            element: e,
            node: 0,
            x: space.geometry.x[e * ue.len()].to_vec(),
            state: mean.to_vec(),
            reason: format!(
                "the element mean (shown) is inadmissible or not finite (density {:e}, pressure {p_mean:e}); the \
                 Zhang-Shu limiter cannot repair it (a finite inadmissible mean: a step above the limiter's \
                 Courant number)",
                mean[0]
            ),
        });
    }
    let (floor_rho, floor_p) = (relative_floor * mean[0], relative_floor * p_mean);
    let mut limited = false;
    let rho_min = ue.iter().map(|u| u[0]).fold(f64::INFINITY, f64::min);
    if !(rho_min >= floor_rho) {
        let theta = if rho_min.is_finite() { ((mean[0] - floor_rho) / (mean[0] - rho_min)).min(1.0) } else { 0.0 };
        for u in ue.iter_mut() {
            u[0] = mean[0] + theta * (u[0] - mean[0]);
        }
        limited = true;
    }
    let mut theta: f64 = 1.0;
    for u in ue.iter() {
        let p = law.pressure(u);
        if !(p >= floor_p) {
            theta = theta.min(if p.is_finite() { pressure_root(law, &mean, u, floor_p) } else { 0.0 });
        }
    }
    if theta < 1.0 {
        // The root is exact, but near vacuum p(ū + tΔ) is so steep in t (|dp/dt| ~ ρ̄E/ρ) that one
        // rounding of θ can move p below the floor, or below zero. Shrink θ until every node, as
        // evaluated, clears the floor (θ = 0, the mean, always does).
        let mut tries = 0;
        while theta > 0.0 && !ue.iter().all(|u| law.pressure(&blend(&mean, u, theta)) >= floor_p) {
            tries += 1;
            theta = if tries < 40 { theta * (1.0 - 2f64.powi(-(40 - tries))) } else { 0.0 };
        }
        for u in ue.iter_mut() {
            *u = blend(&mean, u, theta);
        }
        limited = true;
    }
    let gamma = law.gamma();
    let mut b = Bounds { limited_elements: limited as u64, ..Bounds::EMPTY };
    for u in ue.iter() {
        let p = law.pressure(u);
        b.min_density = b.min_density.min(u[0]);
        b.min_pressure = b.min_pressure.min(p);
        if entropy {
            b.min_entropy = b.min_entropy.min(p * u[0].powf(-gamma));
        }
    }
    Ok(b)
}

impl<const D: usize, const NV: usize> StageLimiter<D, NV> for ZhangShuLimiter<D> {
    /// Limits every element; the error of the first element (in order) whose
    /// mean is inadmissible. Records the bounds after limiting.
    fn limit(&mut self, space: &DgSpace<D>, u: &mut [[f64; NV]], t: f64) -> Result<(), DgError> {
        // On Gauss-Legendre nodes positivity at the nodes does not bound the
        // interpolated face states, which this limiter does not check.
        space.require_face_nodes("the Zhang-Shu limiter")?;
        space.check_len("u", u.len())?;
        // NV = D + 2 is checked at compile time by `Euler::pressure`.
        let nn = space.nodes_per_element();
        let (law, options) = (&self.law, (self.relative_floor, self.entropy_bounds));
        let job = |(e, ue): (usize, &mut [[f64; NV]])| {
            limit_element_nv(law, options, space, e, ue, t).map_err(|err| (e, err))
        };
        // The lowest failing element wins, so the error is the same in serial and parallel runs.
        let pick = |a: Result<Bounds, (usize, DgError)>, b: Result<Bounds, (usize, DgError)>| match (a, b) {
            (Ok(x), Ok(y)) => Ok(x.merge(y)),
            (Err(x), Err(y)) => Err(if x.0 <= y.0 { x } else { y }),
            (Err(x), _) | (_, Err(x)) => Err(x),
        };
        let total = match space.effective_parallelism() {
            Parallelism::Serial => u.chunks_mut(nn).enumerate().map(job).fold(Ok(Bounds::EMPTY), pick),
            Parallelism::Rayon => u.par_chunks_mut(nn).enumerate().map(job).reduce(|| Ok(Bounds::EMPTY), pick),
        };
        match total {
            Ok(b) => {
                self.monitor.record(Bounds { calls: 1, ..b });
                Ok(())
            }
            Err((_, err)) => Err(err),
        }
    }
}
