//! # kinspray
//!
//! Verification-first numerical methods for kinetic spray processes (aerosol
//! deposition, cold spray): the gas flow out of a nozzle, the flight of
//! particles through it and their impact on a substrate.
//!
//! The modules roughly follow the data flow (`docs/architecture.md` lists
//! where an import still runs upwards):
//!
//! | module | holds |
//! |---|---|
//! | [`real`], [`error`] | the [`Real`] scalar trait (f64, f32, dual numbers), the umbrella [`Error`] |
//! | [`quadrature`], [`basis`] | Gauss–Legendre / Gauss–Lobatto rules, Lagrange and Legendre bases, tensor indexing |
//! | [`mesh`] | Cartesian and unstructured quad/hex meshes, Gmsh MSH 4.1 input, refinement, perturbation, geometric factors |
//! | [`gas`] | ideal-gas thermodynamics (isentropic and normal-shock relations), viscosity laws (constant, Sutherland, Keyes, power law), mean free path, particle Kn/Re/M, conductivity |
//! | [`equations`] | conservation laws: linear advection, Burgers, compressible Euler (1-D/2-D/3-D) with wave-speed estimates |
//! | [`riemann`] | numerical fluxes (central, Rusanov, upwind, LLF, HLL, HLLE, HLLC, Roe, exact Godunov, entropy-conservative) and the exact Riemann solver |
//! | [`dg`] | DGSEM of degree 0–15: weak and flux-differencing volume terms, boundary conditions, sources, CFL step, error norms, sampling of solutions anywhere ([`dg::Sampler`]), VTK output, fingerprints |
//! | [`ode`] | explicit Runge–Kutta (tableaux, low-storage, embedded pairs), Adams–Bashforth–Moulton, exponential ETD2, batches, events, stability intervals |
//! | [`materials`] | equations of state, Johnson–Cook and JH-2 strength and damage, the material-point update, flyer-plate Hugoniots, cards |
//! | [`particles`] | drag laws (Stokes, Schiller–Naumann, Cunningham, Epstein, Henderson, Loth), heat transfer, flow fields (analytic, nozzle and jet, Euler DG solutions), the Lagrangian tracker (walls, impacts, statistics, trajectories) |
//! | [`verify`] | manufactured solutions with AD sources, exact solutions, convergence fits, the study drivers |
//! | [`io`] | verified atomic checkpoints, VTK XML output for ParaView (feature `vtk`) |
//!
//! Every public constructor and model entry checks its input: a non-finite,
//! negative or out-of-range value is an error naming the parameter and its
//! allowed range, and slices handed between parts are checked for size.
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
pub mod hydro;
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
