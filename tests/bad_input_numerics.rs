//! DG, time integration, meshes and files where the parts meet (issue #11):
//! wrong sizes are errors (they were panics), time steps are validated, an
//! unstable run stops long before overflow, DG failures name the real
//! culprit in serial and parallel mode alike, tangled and truncated Gmsh
//! files say what is wrong, and a non-finite state is never checkpointed.

use kinspray::dg::{BoundaryConditions, Dg, DgError, DgParams, Parallelism, WeakForm};
use kinspray::equations::{Euler, LinearAdvection, Primitive};
use kinspray::gas::IdealGas;
use kinspray::io::checkpoint::Checkpoint;
use kinspray::mesh::{CartesianMesh, read_gmsh_bytes};
use kinspray::ode::{
    AbmParams, AdamsBashforthMoulton, AdamsBatch, BatchSystem, ButcherTableau, ExplicitRungeKutta, ExponentialRk2,
    FnSystem, LowStorageRk, OdeError, OdeSystem, RelaxationSystem,
};
use kinspray::riemann::{Hllc, Upwind};

type EulerDg = Dg<2, 4, Euler<2>, Hllc, WeakForm>;

fn euler(cells: usize, parallelism: Parallelism) -> (EulerDg, Vec<[f64; 4]>) {
    let law = Euler::<2>::new(IdealGas::AIR);
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, cells, true).build().unwrap();
    let dg =
        Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), DgParams { degree: 2, parallelism })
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
    assert!(dg.errors(&foreign, 0.0, |_, _| [0.0; 4]).is_err());
    assert!(dg.integral(&foreign).is_err());
    // As an ODE system: a flat state that is not whole nodes.
    let y = vec![1.0; u.len() * 4 + 1];
    let mut dy = vec![0.0; y.len()];
    assert!(matches!(OdeSystem::rhs(&mut dg, 0.0, &y, &mut dy), Err(DgError::SizeMismatch { .. })));
    let sampler = kinspray::dg::Sampler::new(&dg);
    assert!(sampler.sample(&foreign, &[0.5, 0.5]).is_err());
    assert!(sampler.sample(&u, &[0.5, 0.5]).unwrap().is_some());
}

struct Decay;
impl RelaxationSystem for Decay {
    type Error = std::convert::Infallible;
    fn split(&mut self, _t: f64, _y: &[f64], rates: &mut [f64], rest: &mut [f64]) -> Result<(), Self::Error> {
        rates.fill(1.0);
        rest.fill(0.0);
        Ok(())
    }
}

struct Pair;
impl BatchSystem for Pair {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[0] = y[1];
        dy[1] = -y[0];
        Ok(())
    }
}

#[test]
fn integrators_check_sizes_and_steps() {
    let mut sys = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy.copy_from_slice(y));
    let size = |e: OdeError| matches!(e, OdeError::InvalidParameter { field: "y", .. });
    let step = |e: OdeError| matches!(e, OdeError::InvalidParameter { field: "h", .. });
    // An integrator sized for another system panicked in copy_from_slice.
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 3);
    assert!(size(rk.step(&mut sys, 0.0, &mut [1.0; 5], 0.1, None).unwrap_err()));
    assert!(size(rk.integrate(&mut sys, &mut [1.0; 5], 0.0, 1.0, 0.1, None).unwrap_err()));
    let mut dp = ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), 3);
    assert!(size(dp.integrate_adaptive(&mut sys, &mut [1.0; 2], 0.0, 1.0, &Default::default(), None).unwrap_err()));
    let mut ls = LowStorageRk::carpenter_kennedy_rk45(3);
    assert!(size(ls.step(&mut sys, 0.0, &mut [1.0; 2], 0.1, None).unwrap_err()));
    let mut etd = ExponentialRk2::new(3);
    assert!(size(etd.step(&mut Decay, 0.0, &mut [1.0; 4], 0.1).unwrap_err()));
    let mut abm = AdamsBashforthMoulton::new(3, AbmParams::default()).unwrap();
    assert!(size(abm.integrate(&mut sys, 0.0, &mut [1.0; 2], 1.0, None).unwrap_err()));
    let mut batch = AdamsBatch::new(3, AbmParams::default(), vec![0.0], vec![1.0; 3]).unwrap();
    assert!(size(batch.integrate(&Pair, 1.0).unwrap_err()));
    // step(h < 0) integrated backwards silently.
    let mut y = [1.0; 3];
    for h in [-0.1, 0.0, f64::NAN, f64::INFINITY] {
        assert!(step(rk.step(&mut sys, 0.0, &mut y, h, None).unwrap_err()), "{h}");
        assert!(step(ls.step(&mut sys, 0.0, &mut y, h, None).unwrap_err()), "{h}");
        assert!(step(etd.step(&mut Decay, 0.0, &mut y, h).unwrap_err()), "{h}");
    }
    assert_eq!(y, [1.0; 3], "nothing integrated");
    let bad_h0 = kinspray::ode::AdaptiveParams { initial_step: Some(-1e-3), ..Default::default() };
    assert!(dp.integrate_adaptive(&mut sys, &mut [1.0; 3], 0.0, 1.0, &bad_h0, None).is_err());
}

/// Linear advection at 10 x the CFL limit grew to 1e304 before the first
/// error; now the growth limit stops it, and a genuine growth passes.
#[test]
fn an_unstable_run_stops_before_overflow() {
    let mesh = CartesianMesh::<1>::new([0.0], [1.0], [16], [true]).build().unwrap();
    let params = DgParams { degree: 3, ..Default::default() };
    let mut dg =
        Dg::new(&mesh, LinearAdvection::new([1.0]), Upwind, WeakForm, BoundaryConditions::new(), params).unwrap();
    let u0 = dg.project(|x| [(2.0 * std::f64::consts::PI * x[0]).sin()]);
    let dt = 10.0 * dg.max_dt(&u0, 0.0, 1.0).unwrap();
    let mut y = u0.as_flattened().to_vec();
    let err = LowStorageRk::carpenter_kennedy_rk45(y.len())
        .integrate(&mut dg, &mut y, 0.0, 1000.0 * dt, dt, None)
        .unwrap_err();
    let OdeError::Diverged { norm, initial, .. } = err else { panic!("{err}") };
    assert!(norm > 1e10 * initial && norm < 1e30, "{norm:e}");
    assert!(err.to_string().contains("stability limit"), "{err}");
    // The same bound lets dy/dt = y grow by e^20 = 4.9e8.
    let mut grow = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy.copy_from_slice(y));
    let mut y = [1.0];
    ExplicitRungeKutta::new(ButcherTableau::rk4(), 1).integrate(&mut grow, &mut y, 0.0, 20.0, 0.01, None).unwrap();
    assert!((y[0] / 20f64.exp() - 1.0).abs() < 1e-6);
    // And can be turned off.
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 1);
    rk.set_growth_limit(Some(10.0));
    assert!(matches!(rk.integrate(&mut grow, &mut [1.0], 0.0, 20.0, 0.01, None), Err(OdeError::Diverged { .. })));
    rk.set_growth_limit(None);
    assert!(rk.integrate(&mut grow, &mut [1.0], 0.0, 20.0, 0.01, None).is_ok());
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

const TWO_QUADS: &str = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 \"wall\"\n2 2 \"fluid\"\n$EndPhysicalNames\n$Entities\n0 1 1 0\n1 0 0 0 2 1 0 1 1 0\n1 0 0 0 2 1 0 1 2 0\n$EndEntities\n$Nodes\n2 6 1 6\n1 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 1 0 2\n5\n6\n2 0 0\n2 1 0\n$EndNodes\n$Elements\n2 8 1 8\n1 1 1 6\n1 1 2\n2 2 5\n3 5 6\n4 6 3\n5 3 4\n6 4 1\n2 1 3 2\n7 1 2 3 4\n8 2 5 6 3\n$EndElements\n";

#[test]
fn gmsh_errors_say_what_is_wrong() {
    assert!(read_gmsh_bytes::<2>(TWO_QUADS.as_bytes()).is_ok());
    // A bow-tie quad (corners 1 3 2 4) was reported as an untagged boundary face.
    let tangled = TWO_QUADS.replace("7 1 2 3 4", "7 1 3 2 4");
    let err = read_gmsh_bytes::<2>(tangled.as_bytes()).unwrap_err().to_string();
    assert!(err.contains("tangled") && err.contains("Gmsh tag 7") && !err.contains("untagged"), "{err}");
    // A truncated file gave mshio's hex dump or "Unknown error occurred".
    for cut in [60, 200, 320, TWO_QUADS.len() - 20] {
        let err = read_gmsh_bytes::<2>(&TWO_QUADS.as_bytes()[..cut]).unwrap_err().to_string();
        assert!(!err.contains("Hex dump") && !err.contains("Unknown error"), "cut {cut}: {err}");
        assert!(!err.contains('\n'), "one line: {err}");
        assert!(err.contains("MSH") || err.contains("no $"), "cut {cut}: {err}");
    }
}

#[test]
fn a_non_finite_state_is_never_checkpointed() {
    let dir = std::env::temp_dir().join(format!("kinspray-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("nan.ckpt");
    let mut cp = Checkpoint {
        label: "x".into(),
        time: 1.0,
        step: 3,
        fingerprint: 7,
        components: 2,
        values: vec![1.0, f64::NAN],
    };
    let err = cp.write(&path).unwrap_err().to_string();
    assert!(err.contains("node 0, component 1") && err.contains("NaN"), "{err}");
    assert!(!path.exists());
    cp.values = vec![1.0, 2.0, 3.0];
    assert!(cp.write(&path).unwrap_err().to_string().contains("whole nodes"));
    cp.values = vec![1.0, 2.0];
    cp.write(&path).unwrap();
    assert_eq!(Checkpoint::read(&path).unwrap().values, vec![1.0, 2.0]);
}
