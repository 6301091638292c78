//! Explicit Runge–Kutta methods: Butcher tableaux with named constructors
//! ([`ButcherTableau`]), the fixed-step driver ([`ExplicitRungeKutta`]), the
//! adaptive driver for embedded pairs with a PI controller
//! ([`AdaptiveParams`], [`PiController`]) and Williamson 2N-storage schemes
//! ([`LowStorageRk`]).

mod adaptive;
mod explicit;
mod fused;
mod low_storage;
mod tableau;

pub use adaptive::{AdaptiveParams, PiController};
pub use explicit::ExplicitRungeKutta;
pub use low_storage::LowStorageRk;
pub use tableau::ButcherTableau;
