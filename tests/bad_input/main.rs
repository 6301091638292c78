//! Bad input gets a clear error: every public constructor and model entry, by module.
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod common;
mod dg;
mod io;
mod materials;
mod ode;
mod particles;
