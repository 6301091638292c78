//! The DG solver where the parts meet (issue #11): slices of the wrong size
//! are errors (they were panics), the time step validates its Courant number
//! and states, and a failure names the inadmissible node in serial and
//! parallel mode alike.

use kinspray::dg::{BoundaryConditions, Dg, DgError, DgParams, Parallelism, WeakForm};
use kinspray::equations::{Euler, LinearAdvection, Primitive};
use kinspray::gas::IdealGas;
use kinspray::io::checkpoint::Checkpoint;
use kinspray::mesh::CartesianMesh;
use kinspray::ode::{LowStorageRk, OdeSystem};
use kinspray::riemann::{Hllc, Upwind};

type EulerDg = Dg<2, 4, Euler<2>, Hllc, WeakForm>;

fn euler(cells: usize, parallelism: Parallelism) -> (EulerDg, Vec<[f64; 4]>) {
    let law = Euler::<2>::new(IdealGas::AIR);
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, cells, true).build().unwrap();
    let dg = Dg::new(
        &mesh,
        law,
        Hllc::default(),
        WeakForm,
        BoundaryConditions::new(),
        DgParams { degree: 2, parallelism, ..Default::default() },
    )
    .unwrap();
    let u = dg.project(|x| {
        law.conservative(&Primitive { density: 1.2 + 0.1 * x[0], velocity: [30.0, -20.0], pressure: 1e5 })
    });
    (dg, u)
}

#[test]
fn wrong_sizes_are_errors_not_panics() {
    let (mut dg, u) = euler(3, Parallelism::Rayon);
    let (other, u_other) = euler(4, Parallelism::Rayon);
    let mut du = vec![[0.0; 4]; u.len()];
    // A checkpoint of another mesh, read without its fingerprint check, panicked in rhs.
    let cp = Checkpoint {
        label: "other".into(),
        time: 0.0,
        step: 0,
        fingerprint: other.fingerprint(),
        components: 4,
        values: u_other.as_flattened().to_vec(),
    };
    let foreign = cp.state::<4>().unwrap();
    let err = dg.rhs(&foreign, 0.0, &mut du).unwrap_err();
    assert!(
        matches!(err, DgError::SizeMismatch { what: "u", got, expected } if got == u_other.len() && expected == u.len())
    );
    assert!(matches!(dg.rhs(&u, 0.0, &mut du[1..]), Err(DgError::SizeMismatch { what: "du", .. })));
    assert!(dg.max_dt(&foreign, 0.0, 0.5).is_err());
    assert!(dg.space().errors(&foreign, 0.0, |_, _| [0.0; 4]).is_err());
    assert!(dg.space().integral(&foreign).is_err());
    // As an ODE system: a flat state that is not whole nodes.
    let y = vec![1.0; u.len() * 4 + 1];
    let mut dy = vec![0.0; y.len()];
    assert!(matches!(OdeSystem::rhs(&mut dg, 0.0, &y, &mut dy), Err(DgError::SizeMismatch { .. })));
    let sampler = kinspray::dg::Sampler::new(dg.space());
    assert!(sampler.sample(&foreign, &[0.5, 0.5]).is_err());
    assert!(sampler.sample(&u, &[0.5, 0.5]).unwrap().is_some());
    let outside = kinspray::dg::Location { element: 0, reference: [2.0, 0.0] };
    assert!(sampler.evaluate(&u, &outside).is_err(), "extrapolation");
    let nowhere = kinspray::dg::Location { element: 1000, reference: [0.0, 0.0] };
    assert!(sampler.evaluate(&u, &nowhere).is_err());
}

#[test]
fn max_dt_validates_its_courant_number_and_states() {
    let (dg, mut u) = euler(3, Parallelism::Rayon);
    // CFL 0, -0.5, NaN, inf gave 0, negative, NaN, inf.
    for cfl in [0.0, -0.5, f64::NAN, f64::INFINITY] {
        assert!(matches!(dg.max_dt(&u, 0.0, cfl), Err(DgError::InvalidParameter { field: "cfl", .. })), "{cfl}");
    }
    assert!(dg.max_dt(&u, 0.0, 0.5).unwrap() > 0.0);
    // Every node inadmissible gave inf.
    for s in u.iter_mut() {
        s[3] = -1.0;
    }
    assert!(matches!(dg.max_dt(&u, 0.5, 0.5), Err(DgError::InvalidState { element: 0, node: 0, time: 0.5, .. })));
    // Zero wave speed: no limit, documented as infinity.
    let mesh = CartesianMesh::<1>::new([0.0], [1.0], [4], [true]).build().unwrap();
    let still =
        Dg::new(&mesh, LinearAdvection::new([0.0]), Upwind, WeakForm, BoundaryConditions::new(), Default::default())
            .unwrap();
    assert_eq!(still.max_dt(&still.project(|_| [1.0]), 0.0, 0.5).unwrap(), f64::INFINITY);
}

/// One element with a negative pressure: serial and parallel mode both name
/// it, with the state check's reason (the parallel mode used to name an
/// admissible neighbour with "non-finite right-hand side").
#[test]
fn dg_failures_name_the_inadmissible_node_in_every_mode() {
    for parallelism in [Parallelism::Serial, Parallelism::Rayon] {
        let (mut dg, mut u) = euler(6, parallelism);
        let nn = u.len() / 36;
        let bad = 21 * nn + 4;
        u[bad][3] = 0.1; // total energy far below the kinetic energy: p < 0
        let mut du = vec![[0.0; 4]; u.len()];
        for _ in 0..20 {
            let err = dg.rhs(&u, 0.125, &mut du).unwrap_err();
            let DgError::InvalidState { element, node, reason, time, .. } = &err else { panic!("{err}") };
            assert_eq!((*element, *node, *time), (21, 4, 0.125), "{parallelism:?}: {err}");
            assert!(reason.contains("pressure"), "{parallelism:?}: {err}");
        }
        // Through an integrator, the time is named once.
        let mut y = u.as_flattened().to_vec();
        let err = LowStorageRk::carpenter_kennedy_rk45(y.len())
            .integrate(&mut dg, &mut y, 0.0, 1e-6, 1e-7, None)
            .unwrap_err();
        assert_eq!(err.to_string().matches("t = ").count(), 1, "{err}");
    }
}
