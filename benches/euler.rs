//! Euler throughput: numerical-flux evaluations per second for every solver
//! (2-D and 3-D), and the Euler DG right-hand side as PID (wall time ×
//! threads / (nodes × RHS evaluations); criterion's throughput is nodes per
//! second per RHS, so PID = threads / throughput) for N = 1–5, weak form
//! (HLLC, and Rusanov as in Trixi.jl's benchmarks) and split form (Ranocha
//! volume flux, HLLC surface), one thread and all threads.
//!
//! Inside time steps (`rk_step_2d`, issue #12): N = 3 on 64² (65 536 nodes),
//! weak form with Rusanov, the bare right-hand side against one classical
//! RK4 step (4 right-hand sides) and one Carpenter–Kennedy step (5), so the
//! throughput of each row is nodes × right-hand sides per second.
//!
//! `cargo bench --bench euler` (add `-- flux`, `-- rhs_2d`, `-- rhs_3d` or `-- rk_step` to filter).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, FluxDifferencing, Parallelism, VolumeIntegral, WeakForm};
use kinspray::equations::{ConservationLaw, Euler, Primitive, WaveSpeedEstimate};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::ode::{ButcherTableau, ExplicitRungeKutta, LowStorageRk, OdeSystem};
use kinspray::riemann::{
    Central, ExactGodunov, Hll, Hllc, Hlle, LocalLaxFriedrichs, NumericalFlux, Ranocha, Roe, Rusanov, VolumeFlux,
};
use std::hint::black_box;
use std::time::Duration;

/// 1024 pairs of subsonic-to-supersonic SI states along varied unit normals.
fn pairs<const D: usize, const NV: usize>(law: &Euler<D>) -> Vec<([f64; NV], [f64; NV], [f64; D])> {
    (0..1024)
        .map(|i| {
            let s = i as f64;
            let w = |k: f64| Primitive {
                density: 1.2 * (1.0 + 0.5 * (0.37 * s + k).sin()),
                velocity: std::array::from_fn(|d| 300.0 * (0.11 * s + d as f64 + k).cos()),
                pressure: 1e5 * (1.0 + 0.5 * (0.23 * s + 2.0 * k).cos()),
            };
            let n: [f64; D] = std::array::from_fn(|d| (0.7 * s + d as f64).sin() + 0.1);
            let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
            (law.conservative(&w(0.0)), law.conservative(&w(1.0)), n.map(|x| x / len))
        })
        .collect()
}

fn flux_dim<const D: usize, const NV: usize>(c: &mut Criterion)
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let data = pairs::<D, NV>(&law);
    let mut g = c.benchmark_group(format!("flux_{D}d"));
    g.sample_size(20).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(data.len() as u64));
    macro_rules! one {
        ($name:expr, $f:expr) => {{
            let f = $f;
            g.bench_function($name, |b| {
                b.iter(|| {
                    let mut acc = 0.0;
                    for (l, r, n) in &data {
                        // Every component, so none of the flux is dead code.
                        acc += f.flux(&law, black_box(l), black_box(r), n).iter().sum::<f64>();
                    }
                    acc
                })
            });
        }};
    }
    one!("central", Central);
    one!("rusanov", Rusanov);
    one!("llf-einfeldt", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Einfeldt });
    one!("llf-guermond-popov", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::GuermondPopov });
    one!("hll-davis", Hll { speeds: WaveSpeedEstimate::Davis });
    one!("hlle", Hlle);
    one!("hllc", Hllc::default());
    one!("roe", Roe::default());
    one!("godunov-exact", ExactGodunov);
    g.bench_function("ranocha-two-point", |b| {
        b.iter(|| {
            data.iter()
                .map(|(l, r, n)| Ranocha.two_point(&law, black_box(l), black_box(r), n).iter().sum::<f64>())
                .sum::<f64>()
        })
    });
    g.finish();
}

fn bench_rhs<const D: usize, const NV: usize, F, V>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    mesh: &UnstructuredMesh<D>,
    (surface, volume): (F, V),
    params: DgParams,
) where
    Euler<D>: ConservationLaw<D, NV>,
    F: NumericalFlux<D, NV, Euler<D>>,
    V: VolumeIntegral<D, NV, Euler<D>>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let mut dg = Dg::new(mesh, law, surface, volume, BoundaryConditions::new(), params).expect("dg");
    let u = dg.project(|x| {
        law.conservative(&Primitive {
            density: 1.2 + 0.1 * x[0].sin(),
            velocity: std::array::from_fn(|d| 100.0 * (x[d] + 0.3).cos()),
            pressure: 1e5 * (1.0 + 0.1 * x[D - 1].cos()),
        })
    });
    let mut du = vec![[0.0; NV]; u.len()];
    g.throughput(Throughput::Elements(dg.n_nodes() as u64));
    g.bench_function(id, |b| b.iter(|| dg.rhs(black_box(&u), 0.0, &mut du).expect("rhs")));
}

fn rhs_dim<const D: usize, const NV: usize>(c: &mut Criterion, target_nodes: usize)
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let mut g = c.benchmark_group(format!("rhs_{D}d"));
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    for p in 1..=5usize {
        let per_elem = (p + 1).pow(D as u32);
        let cells = ((target_nodes / per_elem) as f64).powf(1.0 / D as f64).round().max(2.0) as usize;
        let mesh = CartesianMesh::<D>::cube(-1.0, 1.0, cells, true).build().expect("mesh");
        for (label, par) in [("1 thread", Parallelism::Serial), ("all threads", Parallelism::Rayon)] {
            let params = DgParams { degree: p, parallelism: par, ..Default::default() };
            let id = |form: &str| BenchmarkId::new(format!("{form}/{label}"), format!("N={p}"));
            bench_rhs::<D, NV, _, _>(&mut g, id("weak"), &mesh, (Hllc::default(), WeakForm), params);
            // Trixi.jl's benchmark setting: weak form with the local Lax-Friedrichs (Rusanov) surface flux.
            bench_rhs::<D, NV, _, _>(&mut g, id("weak-rusanov"), &mesh, (Rusanov, WeakForm), params);
            bench_rhs::<D, NV, _, _>(&mut g, id("split"), &mesh, (Hllc::default(), FluxDifferencing(Ranocha)), params);
        }
    }
    g.finish();
}

/// The smooth state of the `rk_step_2d` group.
fn pyfr_like(law: &Euler<2>, x: &[f64; 2]) -> [f64; 4] {
    law.conservative(&Primitive {
        density: 1.2 + 0.1 * x[0].sin(),
        velocity: [100.0 * (x[0] + 0.3).cos(), 100.0 * (x[1] + 0.3).cos()],
        pressure: 1e5 * (1.0 + 0.1 * x[1].cos()),
    })
}

/// The right-hand side inside Runge–Kutta steps against the bare one (issue #12, item 2).
fn rk_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk_step_2d");
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    let mesh = CartesianMesh::<2>::cube(-1.0, 1.0, 64, true).build().expect("mesh");
    let law = Euler::<2>::new(IdealGas::AIR);
    for (label, par, threads) in [("1 thread", Parallelism::Serial, 1), ("2 threads", Parallelism::Rayon, 2)] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        let params = DgParams { degree: 3, parallelism: par, ..Default::default() };
        let mut dg: Dg<2, 4, Euler<2>, Rusanov, WeakForm> =
            Dg::new(&mesh, law, Rusanov, WeakForm, BoundaryConditions::new(), params).expect("dg");
        let u = dg.project(|x| pyfr_like(&law, x));
        let mut y = u.as_flattened().to_vec();
        let mut dy = vec![0.0; y.len()];
        let nodes = dg.n_nodes() as u64;
        let (mut rk4, mut ck) =
            (ExplicitRungeKutta::new(ButcherTableau::rk4(), y.len()), LowStorageRk::carpenter_kennedy_rk45(y.len()));
        g.throughput(Throughput::Elements(nodes));
        g.bench_function(format!("bare rhs/{label}"), |b| {
            b.iter(|| pool.install(|| OdeSystem::rhs(&mut dg, 0.0, black_box(&y), &mut dy).expect("rhs")))
        });
        // Steps of 1 ns: the state barely moves, so every iteration costs the same.
        g.throughput(Throughput::Elements(4 * nodes));
        g.bench_function(format!("rk4 step/{label}"), |b| {
            b.iter(|| pool.install(|| rk4.step(&mut dg, 0.0, &mut y, 1e-9, None).expect("step")))
        });
        g.throughput(Throughput::Elements(5 * nodes));
        g.bench_function(format!("ck45 step/{label}"), |b| {
            b.iter(|| pool.install(|| ck.step(&mut dg, 0.0, &mut y, 1e-9, None).expect("step")))
        });
        // The same on Gauss-Legendre nodes: the trace pass and the line lifting on top.
        let gl = DgParams { nodes: kinspray::dg::NodeSet::GaussLegendre, ..params };
        let mut dg: Dg<2, 4, Euler<2>, Rusanov, WeakForm> =
            Dg::new(&mesh, law, Rusanov, WeakForm, BoundaryConditions::new(), gl).expect("dg");
        let y = dg.project(|x| pyfr_like(&law, x)).as_flattened().to_vec();
        g.throughput(Throughput::Elements(nodes));
        g.bench_function(format!("gauss-legendre bare rhs/{label}"), |b| {
            b.iter(|| pool.install(|| OdeSystem::rhs(&mut dg, 0.0, black_box(&y), &mut dy).expect("rhs")))
        });
        g.throughput(Throughput::Elements(5 * nodes));
        let mut y = y;
        g.bench_function(format!("gauss-legendre ck45 step/{label}"), |b| {
            b.iter(|| pool.install(|| ck.step(&mut dg, 0.0, &mut y, 1e-9, None).expect("step")))
        });
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    flux_dim::<2, 4>(c);
    flux_dim::<3, 5>(c);
    rhs_dim::<2, 4>(c, 1 << 16);
    rhs_dim::<3, 5>(c, 1 << 16);
}

criterion_group!(euler_benches, benches, rk_step);
criterion_main!(euler_benches);
