//! Material-model tests: reference values of the cards, Hugoniots, strength paths, enum dispatch.
//!
//! One test binary per group (each module was its own binary before #17),
//! so the suite links a few binaries instead of two dozen.

mod models;
