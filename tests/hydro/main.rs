//! Hydrocode tests: geometry, PLIC, the Lagrange-plus-remap scheme on the
//! verification problems with exact solutions, conservation, mixed cells,
//! bad input and the extremes.

mod bad_input;
mod blast;
mod common;
mod extremes;
mod flyer;
mod impact;
mod mixed;
mod output;
mod scheme;
mod strength;
