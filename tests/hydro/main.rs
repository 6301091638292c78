//! Hydrocode tests: geometry, PLIC, the Lagrange-plus-remap scheme on the
//! verification problems with exact solutions, conservation, mixed cells,
//! bad input and the extremes.

mod blast;
mod common;
mod flyer;
mod mixed;
mod scheme;
