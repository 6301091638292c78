//! The DG right-hand side (issue #2, item 7) and the fixed-step Adams batch
//! (issue #12) allocate nothing in their loops after setup.
//! A counting global allocator (this test binary only) counts every
//! allocation made while the right-hand side runs.
//!
//! Serial evaluation must allocate nothing at all on the calling thread
//! (rayon's workers are not counted then: idle ones left from a parallel
//! check may allocate on their own). With rayon, the scheduler
//! itself may allocate now and then (queue blocks, grown work-stealing
//! deques; seen as 2 allocations in 5 evaluations on a loaded machine), so
//! the parallel check asks for fewer allocations than evaluations: a kernel
//! that allocated once per call, per element or per face would fail it.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, Dirichlet, FluxDifferencing, NodeSet, Parallelism, WeakForm};
use kinspray::equations::{Burgers, LinearAdvection};
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::{BurgersEntropyConservative, Rusanov, Upwind};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static ENABLED: AtomicBool = AtomicBool::new(false);

thread_local! {
    static MEASURED: Cell<bool> = const { Cell::new(false) };
}

/// Whether rayon's workers count (the parallel checks only).
static WORKERS: AtomicBool = AtomicBool::new(false);

/// Only the measuring thread and, for a parallel check, rayon's workers
/// count: the test harness's own threads allocate at will (seen on a loaded
/// machine), and so may idle workers left from an earlier parallel check
/// (seen as one allocation during a serial check on a loaded machine).
fn counted() -> bool {
    ENABLED.load(Ordering::Relaxed)
        && (MEASURED.with(Cell::get) || (WORKERS.load(Ordering::Relaxed) && rayon::current_thread_index().is_some()))
}

#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counted() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        if counted() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One test at a time: the counter and rayon's pool are shared by the tests
/// of this binary, so another test's set-up would count as allocations.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn lock() -> std::sync::MutexGuard<'static, ()> {
    ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner())
}

fn count(par: Parallelism, f: impl FnOnce()) -> usize {
    MEASURED.with(|m| m.set(true));
    WORKERS.store(par != Parallelism::Serial, Ordering::SeqCst);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    ENABLED.store(true, Ordering::SeqCst);
    f();
    ENABLED.store(false, Ordering::SeqCst);
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

#[test]
fn rhs_does_not_allocate() {
    let _one = lock();
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1.0, 4, false).build().unwrap();
    mesh.perturb(0.2, 3).unwrap();
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let params = DgParams { degree: 3, parallelism: par, ..Default::default() };
        let bcs =
            BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(|x: &[f64; 3], t: f64| [x[0] + t]));
        let mut a = Dg::new(&mesh, LinearAdvection::new([1.0, 0.3, 0.2]), Upwind, WeakForm, bcs, params).unwrap();
        let u = a.project(|x| [1.0 + x[0] * x[1]]);
        let mut du = vec![[0.0]; u.len()];
        a.rhs(&u, 0.0, &mut du).unwrap(); // warm-up (thread pool start-up)
        const CALLS: usize = 40;
        let allowed = |n: usize| match par {
            Parallelism::Serial => n == 0,
            _ => n < CALLS,
        };
        let n = count(par, || {
            for k in 0..CALLS {
                a.rhs(&u, k as f64, &mut du).unwrap();
            }
        });
        assert!(allowed(n), "{par:?}: weak form allocated {n} times in {CALLS} RHS evaluations");
        // Gauss-Legendre nodes: the trace pass and the line lifting as well.
        let bcs =
            BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(|x: &[f64; 3], t: f64| [x[0] + t]));
        let gl = DgParams { nodes: NodeSet::GaussLegendre, ..params };
        let mut g = Dg::new(&mesh, LinearAdvection::new([1.0, 0.3, 0.2]), Upwind, WeakForm, bcs, gl).unwrap();
        g.rhs(&u, 0.0, &mut du).unwrap();
        let n = count(par, || {
            for k in 0..CALLS {
                g.rhs(&u, k as f64, &mut du).unwrap();
            }
        });
        assert!(allowed(n), "{par:?}: Gauss-Legendre weak form allocated {n} times in {CALLS} RHS evaluations");
        let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(|_: &[f64; 3], _| [1.0]));
        let mut s =
            Dg::new(&mesh, Burgers::<3>::new(), Rusanov, FluxDifferencing(BurgersEntropyConservative), bcs, params)
                .unwrap()
                .with_source(|u: &[f64; 1], _x: &[f64; 3], _t: f64| [-0.1 * u[0]]);
        s.rhs(&u, 0.0, &mut du).unwrap();
        let n = count(par, || {
            for _ in 0..CALLS {
                s.rhs(&u, 0.0, &mut du).unwrap();
            }
        });
        assert!(allowed(n), "{par:?}: split form allocated {n} times in {CALLS} RHS evaluations");
    }
}

/// The Navier–Stokes right-hand side (hyperbolic plus BR1 and LDG viscous
/// operators, no-slip walls) on a perturbed 3-D mesh allocates nothing
/// (serial) or less than once per call (rayon).
#[test]
fn navier_stokes_rhs_does_not_allocate() {
    let _one = lock();
    use kinspray::dg::boundary_conditions::NoSlipWall;
    use kinspray::dg::{DgSpace, HyperbolicOperator, ParabolicOperator, Semidiscretization, ViscousScheme};
    use kinspray::equations::{Euler, NavierStokes, Primitive};
    use kinspray::gas::{IdealGas, Sutherland};
    use kinspray::riemann::Hllc;
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1e-3, 3, false).build().unwrap();
    mesh.perturb(0.2, 5).unwrap();
    let ns = NavierStokes::<3, _>::new(IdealGas::AIR, 0.72, Sutherland::AIR).unwrap();
    let euler: Euler<3> = *ns.euler();
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
            let space = DgSpace::new(&mesh, DgParams { degree: 3, parallelism: par, ..Default::default() }).unwrap();
            let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || NoSlipWall::adiabatic(euler));
            let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs.clone()).unwrap();
            let visc = ParabolicOperator::new(&space, ns, scheme, bcs).unwrap();
            let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(visc);
            let u = semi.project(|x| {
                let v = [10.0 * (x[1] * 3e3).sin(), 5.0, -2.0];
                euler.conservative(&Primitive { density: 1.2 + 100.0 * x[0], velocity: v, pressure: 1e5 })
            });
            let mut du = vec![[0.0; 5]; u.len()];
            semi.rhs(&u, 0.0, &mut du).unwrap();
            const CALLS: usize = 20;
            let n = count(par, || {
                for _ in 0..CALLS {
                    semi.rhs(&u, 0.0, &mut du).unwrap();
                }
            });
            let ok = if par == Parallelism::Serial { n == 0 } else { n < CALLS };
            assert!(ok, "{par:?} {scheme}: allocated {n} times in {CALLS} RHS evaluations");
        }
    }
}

/// Subcell blending (indicator pre-pass, both volume terms) and the
/// Zhang–Shu limiter allocate nothing (serial) or less than once per call (rayon).
#[test]
fn shock_capturing_does_not_allocate() {
    let _one = lock();
    use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending, ZhangShuLimiter};
    use kinspray::dg::{Extrapolation, StageLimiter};
    use kinspray::equations::{Euler, Primitive};
    use kinspray::gas::IdealGas;
    use kinspray::riemann::{Hllc, Ranocha};
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1.0, 3, false).build().unwrap();
    mesh.perturb(0.2, 5).unwrap();
    let law = Euler::<3>::new(IdealGas::AIR);
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let params = DgParams { degree: 3, parallelism: par, ..Default::default() };
        let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
        let vol = SubcellBlending::new(
            FluxDifferencing(Ranocha),
            Hllc::default(),
            HennemannGassner::new(DensityTimesPressure),
        );
        let mut dg = Dg::new(&mesh, law, Hllc::default(), vol, bcs, params).unwrap();
        let mut u = dg.project(|x| {
            let rho = if x[0] < 0.5 { 1.0 } else { 0.125 };
            law.conservative(&Primitive { density: rho, velocity: [10.0, 0.0, 0.0], pressure: 1e5 * rho })
        });
        let mut du = vec![[0.0; 5]; u.len()];
        dg.rhs(&u, 0.0, &mut du).unwrap();
        let flagged = dg.first_operator().volume_cache().chunks(2).filter(|c| c[0] > 0.0).count();
        assert!(flagged > 0, "the jump must be flagged, or the FV path is not measured");
        const CALLS: usize = 20;
        let ok = |n: usize| if par == Parallelism::Serial { n == 0 } else { n < CALLS };
        let n = count(par, || {
            for _ in 0..CALLS {
                dg.rhs(&u, 0.0, &mut du).unwrap();
            }
        });
        assert!(ok(n), "{par:?}: blending allocated {n} times in {CALLS} RHS evaluations");
        // The fused Rusanov path of an affine (Cartesian) mesh, weak form, every element blended.
        {
            use kinspray::dg::WeakForm;
            use kinspray::dg::shock_capturing::FixedBlending;
            use kinspray::riemann::Rusanov;
            let cube = CartesianMesh::<3>::cube(0.0, 1.0, 3, false).build().unwrap();
            let bcs = BoundaryConditions::new().with_all(cube.boundary_tags(), || Extrapolation);
            let vol = SubcellBlending::new(WeakForm, Rusanov, FixedBlending::new(0.5).unwrap());
            let mut fused = Dg::new(&cube, law, Rusanov, vol, bcs, params).unwrap();
            assert!(fused.space().is_affine(0));
            fused.rhs(&u, 0.0, &mut du).unwrap();
            let n = count(par, || {
                for _ in 0..CALLS {
                    fused.rhs(&u, 0.0, &mut du).unwrap();
                }
            });
            assert!(ok(n), "{par:?}: the fused Rusanov blend allocated {n} times in {CALLS} RHS evaluations");
        }
        // Artificial viscosity (sensor, vertex maximum, second-order term) and its step limit,
        // with the modal sensor and with the interface residual (on a state with face jumps).
        {
            use kinspray::dg::shock_capturing::{Density, HartmannResidual, PerssonPeraire};
            let n = viscosity_allocations(dg.space(), &mesh, law, PerssonPeraire::new(Density), &u, CALLS);
            assert!(ok(n), "{par:?}: artificial viscosity allocated {n} times in {CALLS} RHS evaluations");
            let mut jumps = u.clone();
            jumps[..64].iter_mut().for_each(|s| *s = s.map(|v| 1.05 * v));
            let c = 374.0;
            let hartmann = HartmannResidual::new(1.0, [1.0, c, c, c, c * c]).unwrap();
            let n = viscosity_allocations(dg.space(), &mesh, law, hartmann, &jumps, CALLS);
            assert!(ok(n), "{par:?}: Hartmann's viscosity allocated {n} times in {CALLS} RHS evaluations");
        }
        // The limiter on data it must limit (one negative-pressure node per element).
        for e in u.chunks_mut(64) {
            e[21][4] = 0.0;
        }
        let space = dg.space().clone();
        let mut limiter = ZhangShuLimiter::new(law);
        let mut v = u.clone();
        limiter.limit(&space, &mut v, 0.0).unwrap();
        let n = count(par, || {
            for _ in 0..CALLS {
                v.copy_from_slice(&u);
                limiter.limit(&space, &mut v, 0.0).unwrap();
            }
        });
        assert!(ok(n), "{par:?}: the limiter allocated {n} times in {CALLS} calls");
        assert!(limiter.monitor().bounds().limited_elements > 0);
    }
}

/// Allocations of `calls` right-hand sides and step limits of the weak form
/// with the artificial viscosity of `sensor` at the state `u` (which must
/// get some viscosity).
fn viscosity_allocations<S>(
    space: &kinspray::dg::DgSpace<3>,
    mesh: &kinspray::mesh::UnstructuredMesh<3>,
    law: kinspray::equations::Euler<3>,
    sensor: S,
    u: &[[f64; 5]],
    calls: usize,
) -> usize
where
    S: kinspray::dg::shock_capturing::ViscositySensor<3, 5, kinspray::equations::Euler<3>> + 'static,
{
    use kinspray::dg::shock_capturing::ArtificialViscosity;
    use kinspray::dg::{Extrapolation, ViscousScheme};
    use kinspray::riemann::Hllc;
    let space = space.clone();
    let par = space.parallelism();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let av = ArtificialViscosity::new(&space, law, sensor, ViscousScheme::Br1, bcs).unwrap();
    let top = av.fields(&space, u, 0.0).unwrap().viscosity.iter().copied().fold(0.0, f64::max);
    assert!(top > 0.0, "the state must get viscosity, or the term is not measured");
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let hyp = kinspray::dg::HyperbolicOperator::new(&space, law, Hllc::default(), WeakForm, bcs).unwrap();
    let mut semi = kinspray::dg::Semidiscretization::from_operator(space, hyp).with_operator(av);
    let mut du = vec![[0.0; 5]; u.len()];
    semi.rhs(u, 0.0, &mut du).unwrap();
    count(par, || {
        for _ in 0..calls {
            semi.rhs(u, 0.0, &mut du).unwrap();
            semi.max_dt(u, 0.0, 1.0).unwrap();
        }
    })
}

/// The fixed-step Adams batch allocates per call (one scratch set per rayon
/// split: about 65 allocations on one thread, 180-230 on two, up to 412 seen
/// on a loaded machine), never per step or per block: 2 000 steps allocate
/// fewer than one allocation per step, and 1250 blocks fewer than one per
/// block.
#[test]
fn fixed_step_adams_batch_allocates_per_call_not_per_step() {
    let _one = lock();
    use kinspray::ode::{AbmParams, AdamsFixedBatch, BlockSystem, LaneFailures, StepControl};
    struct Relax;
    impl BlockSystem for Relax {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _first: usize, _t: f64, y: &[f64], dy: &mut [f64], _f: &mut LaneFailures<'_>) {
            let len = y.len() / 2;
            dy[..len].copy_from_slice(&y[len..]);
            for j in 0..len {
                dy[len + j] = (100.0 * (1.0 + 0.5 * (628.0 * y[j]).sin()) - y[len + j]) * 1e5;
            }
        }
    }
    let p = AbmParams { control: StepControl::Fixed { h: 1e-6 }, ..AbmParams::default() };
    let y0: Vec<f64> = (0..5000).flat_map(|i| [1e-6 * i as f64, 0.0]).collect();
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(if par == Parallelism::Serial { 1 } else { 2 })
            .build()
            .unwrap();
        let mut calls = vec![];
        for (steps, lanes) in [(10u32, 128), (2000, 128), (10, 4)] {
            let mut b = AdamsFixedBatch::new(2, p, 0.0, y0.clone()).unwrap().with_block_size(lanes).unwrap();
            pool.install(|| b.integrate(&Relax, 1e-6).unwrap()); // warm-up: start-up, pool threads
            let n = count(Parallelism::Rayon, || {
                pool.install(|| b.integrate(&Relax, 1e-6 * f64::from(steps)).unwrap());
            });
            calls.push(n);
        }
        // Rayon's splits (one scratch set of ~14 buffers each, at most one per
        // block) vary with the load: the bounds are what an allocation per step
        // or per block would exceed, not the counts seen.
        assert!(calls[1] < 2000, "{par:?}: 10 steps allocated {}, 2000 steps {}", calls[0], calls[1]);
        assert!(calls[2] < 1250, "{par:?}: 1250 blocks allocated {} times", calls[2]);
    }
}
