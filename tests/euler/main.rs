//! Euler tests: numerical fluxes, their properties, and the exact Riemann solver.
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod exact_riemann;
mod flux_properties;
mod fluxes;
