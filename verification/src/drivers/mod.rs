//! Study drivers shared by the test suite (fast subsets) and the
//! `kinspray-verify` binary (full studies): one code path, so a reported
//! order is the order that the tests assert. The reference problems they
//! run are in the library ([`kinspray::verify::cases`]).

mod adams_order;
mod dg_scalar;
mod double_mach;
mod euler_smooth;
mod forward_step;
pub mod hydro;
pub mod impact;
mod navier_stokes;
mod nozzle;
mod ns_exact;
mod pyfr_vortex;
mod rk_order;
mod sedov;
mod shock_capturing;
mod shock_tubes;
mod shu_osher;
mod underexpanded_jet;
mod work_precision;

pub use adams_order::{adams_convergence, adams_stepping_stability, adams_steps, fixed};
pub use dg_scalar::{MeshSpec, ScalarCase, free_stream_residual, scalar_convergence};
pub use double_mach::{
    DOUBLE_MACH_END, DOUBLE_MACH_PROBE, DoubleMachRun, SampledField, incident_shock, run_double_mach,
};
pub use euler_smooth::{
    EulerCase, EulerForm, EulerRk, EulerWorkPoint, VortexFlux, euler_convergence, euler_free_stream_residual,
    fastest_per_error, vortex_work_point,
};
pub use forward_step::{FORWARD_STEP_END, FORWARD_STEP_PROBE, ForwardStepRun, forward_step_mesh, run_forward_step};
pub use navier_stokes::{NsForm, NsMmsCase, ViscosityKind, ns_mms_convergence};
pub use nozzle::{
    BACK_PRESSURE_RATIO, CURVATURE, NozzleCase, NozzleRun, PulseOutlet, THROAT, TOTAL_PRESSURE, TOTAL_TEMPERATURE,
    area_mach, choked_mass_flux, nozzle_mesh, outlet_reflection, planar_discharge_coefficient, run_nozzle, wall_height,
};
pub use ns_exact::{
    CHANNEL_HEIGHT, CHANNEL_VELOCITY, ExactFlow, becker, becker_errors, becker_gas, becker_viscosity_ratio,
    channel_errors, couette, ns_exact_convergence, poiseuille,
};
pub use pyfr_vortex::{
    PYFR_VORTEX_MACH, PYFR_VORTEX_PERIOD, PYFR_VORTEX_RADIUS, PYFR_VORTEX_STRENGTH, PyfrVortexRun, pyfr_vortex_run,
    pyfr_vortex_state,
};
pub use rk_order::{RkMethod, default_steps, rk_convergence, rk_stability_interval};
pub use sedov::{SEDOV_ENERGY, SEDOV_RADIUS, SedovRun, run_sedov, run_sedov_with};
pub use shock_capturing::{
    CaptureScheme, CapturedTubeRun, ViscosityModel, capture_courant, extreme_cases, hartmann_from_state,
    run_captured_tube,
};
pub use shock_tubes::{
    KNOWN_FAILURES, ShockTubeRun, ShockTubeStudy, TubeFlux, run_shock_tube, shock_tube_required_order, shock_tube_study,
};
pub use shu_osher::{SHU_OSHER_REFERENCE_DOFS, ShuOsherReference, ShuOsherRun, run_shu_osher, shu_osher_reference};
pub use underexpanded_jet::{
    ASHKENAS_SHERMAN, JetCase, JetRun, SLIT_WIDTH, first_centreline_shock, graded_coordinates, jet_mesh, run_jet,
};
pub use work_precision::{WorkPoint, cheapest_per_error, ode_work_precision};

// The reference problems, re-exported for the drivers' callers.
pub use kinspray::verify::cases::{
    DragRelaxation, IsentropicVortex, MmsWalls, NavierStokesMms, PeriodicEulerMms, ShockTube, SupersonicMms,
    TestProblem, shock_tube_cases,
};
