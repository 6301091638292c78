//! Adams–Bashforth–Moulton predictor–corrector integration.
//!
//! Order $k$ (1 to [`MAX_ORDER`]): the predictor is Adams–Bashforth of order
//! $k$ on the last $k$ accepted points, the corrector Adams–Moulton of order
//! $k$ on the new point and the last $k - 1$. The coefficients are the
//! integrals of the Lagrange polynomials through the *actual* past times
//! (variable-coefficient Adams, mathematically the divided-difference form of
//! Shampine & Gordon 1975), so a step-size change needs no restart; with equal
//! steps they are the classical tables ([`adams_bashforth`](super::adams_bashforth)).
//!
//! Modes: PEC (one evaluation per step, the history holds $f$ at the predicted
//! point), PECE (two), P(EC)$^m$E (corrector iterated $m$ times). The local
//! error of the corrector is estimated by Milne's device,
//! $\mathrm{LTE} \approx \frac{|C^{AM}_{k+1}|}{|C^{AB}_{k+1} - C^{AM}_{k+1}|}\,
//! (\mathbf y^{c} - \mathbf y^{p})$, which drives the step size with ratio
//! limits $[1/2, 2]$ (zero-stability of variable-step Adams). The first $k - 1$
//! steps are Dormand–Prince 5(4) steps (order ≥ $k$, error-controlled in
//! adaptive mode). Dense output on the last step integrates the corrector's
//! interpolating polynomial (order $k$); after start-up steps it is cubic
//! Hermite. After an event or an explicit [`AdamsBashforthMoulton::restart`]
//! the method starts afresh, as needed after a discontinuity of $\mathbf f$.
//!
//! **Stiffness guard**: with two evaluations per step, $\rho \approx
//! \|\mathbf f^c - \mathbf f^p\| / \|\mathbf y^c - \mathbf y^p\|$ estimates the
//! dominant eigenvalue; when $h\rho$ exceeds 80 % of the method's real stability
//! interval for 15 accepted steps in a row (the heuristic of Hairer & Wanner's
//! DOPRI5, *Solving ODEs I*, §IV.2), the step is *stability-limited*. [`StiffnessPolicy::Fail`]
//! then returns [`OdeError::Stiff`] with time and state; the remedy for drag
//! relaxation is the exponential integrator [`super::ExponentialRk2`].
//!
//! References: E. Hairer, S. P. Nørsett, G. Wanner, *Solving ODEs I*, §III.1,
//! §III.5, §III.7; L. F. Shampine, M. K. Gordon, *Computer Solution of ODEs*
//! (1975); L. F. Shampine, *Stiffness and nonstiff differential equation
//! solvers II*, Appl. Numer. Math. 1 (1985) 51–66.

mod batch;
mod block_kernels;
mod coefficients;
mod fixed_batch;
mod fixed_block_step;
mod method;
mod params;
mod single;

pub use batch::{AdamsBatch, BatchOutcome, BatchSystem};
pub(crate) use coefficients::to_f64;
pub use coefficients::{
    Rational, adams_bashforth, adams_bashforth_error_constant, adams_moulton, adams_moulton_error_constant,
};
pub use fixed_batch::{
    AdamsFixedBatch, BlockSystem, DEFAULT_BLOCK_SIZE, EACH_SYSTEM_MAX_DIM, EachSystem, LaneFailures,
};
pub use params::{AbmMode, AbmOutcome, AbmParams, AbmStats, MAX_ORDER, StepControl, StiffnessPolicy};
pub use single::AdamsBashforthMoulton;
