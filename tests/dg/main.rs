//! DG tests: properties (free stream, conservation, errors), point sampling, the space/operator/semidiscretization hooks, VTK output and checkpoints.
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod artificial_viscosity;
mod checkpoint;
mod diagnostics;
mod gauss_legendre;
mod hartmann_viscosity;
mod navier_stokes;
mod parabolic;
mod properties;
mod sampler;
mod semidiscretization;
mod shock_capturing;
mod vtk_output;
