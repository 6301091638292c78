//! Particle tests: drag laws, the tracker in 2-D and 3-D, DG solutions as flow fields.
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod drag_laws;
mod tracker;
mod tracker_3d;
mod tracker_dg_field;
