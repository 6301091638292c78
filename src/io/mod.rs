//! Output for visualisation and restart.
//!
//! | module | writes |
//! |---|---|
//! | `vtk` (feature `vtk`) | VTK XML unstructured grids (`.vtu`) and ParaView time series (`.pvd`) |
//! | [`checkpoint`] | verified binary checkpoints of a run's state, written atomically |
//!
//! A run that checkpoints and resumes (a DG discretisation is an
//! [`OdeSystem`](crate::ode::OdeSystem), so the integrators advance it):
//!
//! ```
//! use kinspray::dg::{BoundaryConditions, Dg, DgParams, WeakForm};
//! use kinspray::equations::{Euler, Primitive};
//! use kinspray::gas::IdealGas;
//! use kinspray::io::checkpoint::Checkpoint;
//! use kinspray::mesh::CartesianMesh;
//! use kinspray::ode::LowStorageRk;
//! use kinspray::riemann::Hllc;
//!
//! let law = Euler::<2>::new(IdealGas::AIR);
//! let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 4, true).build()?;
//! let mut dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), DgParams::default())?;
//! let path = std::env::temp_dir().join("kinspray-doc-example.ckpt");
//! // Start from the checkpoint if there is one for this discretisation, else from the initial state.
//! let (mut t, mut step, u) = match Checkpoint::read(&path) {
//!     Ok(c) if c.expect(dg.fingerprint(), 4, dg.n_nodes() * 4).is_ok() => (c.time, c.step, c.state::<4>()?),
//!     _ => (0.0, 0, dg.project(|x| law.conservative(&Primitive {
//!         density: 1.2 + 0.1 * (6.0 * x[0]).sin(), velocity: [50.0, 0.0], pressure: 1e5 }))),
//! };
//! let mut y = u.as_flattened().to_vec();
//! let dt = dg.max_dt(&u, 0.0, 0.5)?;
//! let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
//! for _ in 0..10 {
//!     rk.step(&mut dg, t, &mut y, dt, None)?;
//!     (t, step) = (t + dt, step + 1);
//! }
//! let (u, _) = y.as_chunks::<4>();
//! Checkpoint::of_state("doc example", t, step, dg.fingerprint(), u).write(&path)?;
//! // With the `vtk` feature: dg.write_vtu(Path::new("out.vtu"), u, &[])?;
//! # std::fs::remove_file(&path)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod checkpoint;
#[cfg(feature = "vtk")]
pub mod vtk;
