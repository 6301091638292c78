//! Particle physics: drag and heat-transfer laws, the gas flow fields
//! particles fly through, and the Lagrangian tracker with wall impacts,
//! statistics and sampled trajectories.
//!
//! Drag enters the equation of motion through the Stokes correction factor
//! $f = C_D\,Re/24$: $\mathbf F = 3\pi\mu d\,f\,(\mathbf u - \mathbf v)$, which stays
//! finite when the relative velocity vanishes although $C_D \to \infty$.

pub mod drag;
pub mod flow_field;
pub mod heat;
pub mod tracker;
