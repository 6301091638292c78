//! The discontinuous Galerkin spectral element method (DGSEM) on
//! tensor-product elements with Gauss–Lobatto–Legendre collocation.
//!
//! On each element, mapped from $[-1,1]^D$ with Jacobian $J$ and scaled
//! contravariant vectors $J\mathbf a^d$ (see [`crate::mesh::geometry`]), the
//! semidiscretisation of $\partial_t\mathbf u + \nabla\cdot\mathbf F = \mathbf s$ reads
//! $$\frac{d\mathbf u_i}{dt} = -\frac{1}{J_i}\Big[\sum_{d} V^d_i +
//! \sum_{\text{faces}} \frac{\mathbf G^{\text{out}}_i}{w_0}\Big] + \mathbf s_i,$$
//! where $\mathbf G^{\text{out}} = \mathbf F^*(\mathbf u^-, \mathbf u^+,
//! \hat{\mathbf n})\,|J\mathbf a^d|$ is the outward numerical flux at a face node
//! (zero at interior nodes, LGL quadrature putting the surface integral on
//! the face nodes) and $V^d_i$ the volume term along direction $d$:
//!
//! * weak form: $V^d_i = \sum_m \hat D_{im} \tilde{\mathbf F}^d_m$ with
//!   $\hat D_{im} = -D_{mi} w_m / w_i$ and $\tilde{\mathbf F}^d = \mathbf F\,J\mathbf a^d$;
//! * flux differencing (split form): $V^d_i = \sum_m D^{\text{split}}_{im}
//!   \mathbf F^\#(\mathbf u_i, \mathbf u_m, \overline{J\mathbf a^d}_{im})$ with
//!   $D^{\text{split}} = 2D - \operatorname{diag}(B)/w$, which reduces to the
//!   weak form for the central volume flux and gives entropy-conservative or
//!   kinetic-energy-preserving schemes for the matching two-point fluxes.
//!
//! References: D. A. Kopriva, *Implementing Spectral Methods for Partial
//! Differential Equations* (2009), ch. 8; G. J. Gassner, *A skew-symmetric
//! discontinuous Galerkin spectral element discretization and its relation to
//! SBP-SAT finite difference methods*, SIAM J. Sci. Comput. 35 (2013) A1233;
//! T. Fisher, M. Carpenter, *High-order entropy stable finite difference
//! schemes for nonlinear conservation laws*, J. Comput. Phys. 252 (2013) 518.

//!
//! The code follows the split of Trixi.jl: a [`DgSpace`] (mesh, reference
//! operators, geometry, connectivity; no equation), [`SpatialOperator`]s on
//! it ([`HyperbolicOperator`]: law, fluxes, volume integral, boundary
//! conditions, source), and a [`Semidiscretization`] that sums operators,
//! applies stage limiters and is an [`crate::ode::OdeSystem`]. [`Dg`] is the
//! hyperbolic semidiscretization. Error norms, point sampling, VTK output and
//! fingerprints take the space and a solution.

mod analysis;
mod boundary;
pub mod boundary_conditions;
pub mod diagnostics;
mod hyperbolic;
pub mod kernel;
mod operator;
mod operators;
#[cfg(feature = "vtk")]
mod output;
mod parabolic;
mod sampler;
mod semidiscretization;
pub mod shock_capturing;
mod space;
pub mod steady;
mod traces;
mod volume;

pub use analysis::ErrorNorms;
pub use boundary::{
    BoundaryCondition, BoundaryConditions, BoundaryValue, Dirichlet, Extrapolation, Partitioned, Source,
};
pub use hyperbolic::HyperbolicOperator;
pub use operator::{Accumulate, SpatialOperator, StageLimiter};
pub use operators::{DgOperators, NodeSet};
pub use parabolic::{LDG_BOUNDARY_PENALTY, LDG_STEP_FACTOR, ParabolicOperator, ViscousScheme, viscous_step_factor};
pub use sampler::{Location, Sampler};
pub use semidiscretization::{Dg, Semidiscretization};
pub use space::{AFFINE_METRIC_TOLERANCE, DgParams, DgSpace};
pub use volume::{ElementContext, FluxDifferencing, PrePassFrequency, VolumeIntegral, WeakForm};

use serde::{Deserialize, Serialize};

/// How the operators on a space are evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[non_exhaustive]
pub enum Parallelism {
    /// One thread.
    Serial,
    /// Elements and faces in parallel on the current rayon pool.
    #[default]
    Rayon,
}

impl std::fmt::Display for Parallelism {
    /// `serial`, `rayon`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Parallelism::Serial => "serial",
            Parallelism::Rayon => "rayon",
        })
    }
}

use thiserror::Error;

/// Largest polynomial degree supported (line buffers live on the stack).
pub const MAX_DEGREE: usize = 15;

/// Errors of the DG solver.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum DgError {
    /// A configuration value is out of range.
    #[error("invalid DG setting `{field}`: {reason}")]
    InvalidParameter {
        /// The setting.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A mesh boundary tag has no boundary condition.
    #[error("boundary tag `{tag}` has no boundary condition (conditions given for: {given:?})")]
    MissingBoundaryCondition {
        /// The tag.
        tag: String,
        /// Tags that have one.
        given: Vec<String>,
    },
    /// A boundary condition names a tag that the mesh does not have.
    #[error("boundary condition for `{tag}`, but the mesh has no such tag (tags: {available:?})")]
    UnknownBoundaryTag {
        /// The tag named.
        tag: String,
        /// Tags of the mesh.
        available: Vec<String>,
    },
    /// A state is inadmissible or a right-hand side is not finite.
    #[error("at t = {time:e} s, element {element}, node {node} (x = {x:?}): {reason}; state {state:?}")]
    InvalidState {
        /// Simulation time (s).
        time: f64,
        /// Element index.
        element: usize,
        /// Node index in the element.
        node: usize,
        /// Node coordinates (m).
        x: Vec<f64>,
        /// The conservative state.
        state: Vec<f64>,
        /// What is wrong.
        reason: String,
    },
    /// A slice handed to the solver has the wrong length for its mesh and degree.
    #[error("`{what}` has {got} entries, the solver needs {expected} (another mesh or degree?)")]
    SizeMismatch {
        /// Which argument.
        what: &'static str,
        /// The length the solver needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The mesh geometry is invalid at this degree.
    #[error(transparent)]
    Mesh(#[from] crate::mesh::MeshError),
    /// The reference operators could not be built.
    #[error(transparent)]
    Basis(#[from] crate::basis::BasisError),
    /// The quadrature rule of the reference operators could not be built.
    #[error(transparent)]
    Quadrature(#[from] crate::quadrature::QuadratureError),
}
