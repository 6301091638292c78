//! Error types shared across the crate.
//!
//! Each module has its own error enum carrying the context that a user needs to
//! find the problem (time, element, node, state); this module collects them in
//! [`enum@Error`] for callers that handle all of them alike.

use thiserror::Error;

/// Any error of the kinspray library.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// A mesh could not be built or read.
    #[error(transparent)]
    Mesh(#[from] crate::mesh::MeshError),
    /// The DG solver met an invalid configuration or state.
    #[error(transparent)]
    Dg(#[from] crate::dg::DgError),
    /// A time integrator failed.
    #[error(transparent)]
    Ode(#[from] crate::ode::OdeError),
    /// A quadrature rule or basis was asked for an unsupported size.
    #[error(transparent)]
    Basis(#[from] crate::basis::BasisError),
    /// A quadrature rule.
    #[error(transparent)]
    Quadrature(#[from] crate::quadrature::QuadratureError),
    /// A gas law or relation was given an invalid parameter or state.
    #[error(transparent)]
    Gas(#[from] crate::gas::GasError),
    /// The hydrocode met an invalid parameter or state.
    #[error(transparent)]
    Hydro(#[from] crate::hydro::HydroError),
    /// A material model was given an invalid parameter or state.
    #[error(transparent)]
    Material(#[from] crate::materials::MaterialError),
    /// A drag or heat-transfer law was given an input outside its range.
    #[error(transparent)]
    Law(#[from] crate::particles::drag::LawError),
    /// A particle-tracking run was set up wrongly.
    #[error(transparent)]
    Tracker(#[from] crate::particles::tracker::TrackerError),
    /// A polygon surface is degenerate.
    #[error(transparent)]
    Polygon(#[from] crate::particles::tracker::PolygonError),
    /// The exact Riemann solver was given an invalid state.
    #[error(transparent)]
    Riemann(#[from] crate::riemann::RiemannError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] crate::io::checkpoint::CheckpointError),
    /// VTK output failed (feature `vtk`).
    #[cfg(feature = "vtk")]
    #[error(transparent)]
    Vtk(#[from] crate::io::vtk::VtkError),
}

/// `Result` with the crate's [`enum@Error`].
pub type Result<T, E = Error> = core::result::Result<T, E>;
