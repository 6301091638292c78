//! # kinspray
//!
//! Verification-first numerical methods for kinetic spray processes (aerosol
//! deposition, cold spray): the gas flow out of a nozzle, the flight of
//! particles through it and their impact on a substrate.
//!
//! The modules follow the data flow (each imports only those above it):
//!
//! | module | holds |
//! |---|---|
//! | [`real`], [`error`] | the [`Real`] scalar trait (f64, f32, dual numbers), error types |
//! | [`quadrature`], [`basis`] | Gauss–Legendre / Gauss–Lobatto rules, Lagrange and Legendre bases, tensor indexing |
//! | [`mesh`] | Cartesian and unstructured quad/hex meshes, Gmsh input, geometric factors |
//! | [`gas`] | viscosity laws (constant, Sutherland, Keyes, power law), mean free path, particle Kn/Re/M |
//! | [`equations`] | conservation laws: linear advection, Burgers |
//! | [`riemann`] | numerical fluxes |
//! | [`dg`] | the DGSEM semidiscretisation, boundary conditions, analysis |
//! | [`ode`] | explicit Runge–Kutta, Adams–Bashforth–Moulton, exponential ETD2, batches, events, stability |
//! | [`materials`] | equations of state, Johnson–Cook and JH-2 strength and damage, material-point update, cards |
//! | [`particles`] | drag laws (Stokes, Schiller–Naumann, Cunningham, Epstein, Henderson, Loth), heat transfer |
//! | [`verify`] | manufactured solutions with AD sources, convergence studies |
//! | [`io`] | VTK XML output for ParaView (feature `vtk`) |
//!
//! All quantities are SI. See `docs/architecture.md` and `docs/theory/` in the
//! repository for the equations and references behind every method.
//!
//! ```
//! use kinspray::dg::{BoundaryConditions, Dg, DgParams, WeakForm};
//! use kinspray::equations::LinearAdvection;
//! use kinspray::mesh::CartesianMesh;
//! use kinspray::riemann::Upwind;
//!
//! let mesh = CartesianMesh::<2>::cube(-1.0, 1.0, 16, true).build()?;
//! let mut dg = Dg::new(&mesh, LinearAdvection::new([1.0, 0.5]), Upwind, WeakForm,
//!                      BoundaryConditions::new(), DgParams { degree: 3, ..Default::default() })?;
//! let u = dg.project(|x| [x[0].sin()]);
//! let mut du = vec![[0.0]; u.len()];
//! dg.rhs(&u, 0.0, &mut du)?;             // du/dt, no allocation
//! let dt = dg.max_dt(&u, 0.0, 0.8)?;     // CFL step for explicit Runge-Kutta
//! assert!(dt > 0.0 && du.iter().all(|v| v[0].is_finite()));
//! # Ok::<(), kinspray::Error>(())
//! ```

pub mod basis;
pub mod dg;
pub mod equations;
pub mod error;
pub mod gas;
pub mod io;
pub mod materials;
pub mod mesh;
pub mod ode;
pub mod particles;
pub mod quadrature;
pub mod real;
pub mod riemann;
pub mod verify;

pub use error::{Error, Result};
pub use real::Real;
