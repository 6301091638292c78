//! Convergence studies shared by the test suite (fast subsets) and the
//! `kinspray-verify` binary (full studies): one code path, so a reported
//! order is the order that the tests assert.

mod adams_order;
mod dg_scalar;
mod euler_smooth;
mod rk_order;
mod shock_tubes;
mod work_precision;

pub use adams_order::{adams_convergence, adams_stepping_stability, adams_steps, fixed};
pub use dg_scalar::{MeshSpec, ScalarCase, free_stream_residual, scalar_convergence};
pub use euler_smooth::{
    EulerCase, EulerForm, EulerRk, EulerWorkPoint, IsentropicVortex, PeriodicEulerMms, SupersonicMms, VortexFlux,
    euler_convergence, euler_free_stream_residual, fastest_per_error, vortex_work_point,
};
pub use rk_order::{RkMethod, TestProblem, default_steps, rk_convergence, rk_stability_interval};
pub use shock_tubes::{
    KNOWN_FAILURES, ShockTube, ShockTubeRun, ShockTubeStudy, TubeFlux, run_shock_tube, shock_tube_cases,
    shock_tube_required_order, shock_tube_study,
};
pub use work_precision::{DragRelaxation, WorkPoint, cheapest_per_error, ode_work_precision};
