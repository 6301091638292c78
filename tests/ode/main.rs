//! Time-integration tests: Runge–Kutta and Adams–Bashforth–Moulton (stability intervals, adaptive pins, hooks, dense output, events, stiffness, batches).
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod adams;
mod adams_fixed;
mod runge_kutta;
