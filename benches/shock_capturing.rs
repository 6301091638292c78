//! Cost of shock capturing per right-hand side (issue #14): 2-D Euler,
//! N = 3, 64² periodic elements (65 536 nodes), HLLC surface flux, 1 and
//! all threads. Baseline: the plain weak form. Subcell blending with the
//! weak form as its high-order part, (a) with the Hennemann–Gassner indicator
//! on smooth data (no element flagged: the cost of the indicator alone) and
//! (b) with a fixed α = 0.5 in every element (both volume terms everywhere);
//! the same for the split form (Ranocha); the weak form with the
//! artificial viscosity added, (c) the Persson–Peraire sensor on smooth data
//! (no viscosity: the sensor alone) and (d) a fixed viscosity everywhere (the
//! sensor pass, the vertex maximum and the second-order term, BR1), (e)
//! Hartmann's residual viscosity on the same smooth data with the default
//! floor (small but on everywhere) and (f) with a floor of 1e-4 (off: the
//! residual pass alone); and the Zhang–Shu limiter per call
//! on admissible data (the mean and bounds pass) and on data it must limit
//! (one negative-pressure node per element), each including a 2 MB copy of
//! the state to undo the limiting.
//!
//! Per time step (`…-step-of-5`): `begin_step` and the 5 right-hand sides
//! of a Carpenter–Kennedy step, per right-hand side, for the weak form and
//! for the blending with its factors once per step
//! ([`PrePassFrequency::EveryStep`]).
//!
//! Targets (issue #14): blending ≤ 1.1 × the plain weak form when no element
//! is flagged and ≤ 1.5 × when every element is. Results: `docs/performance.md`.
//!
//! `cargo bench --bench shock_capturing`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinspray::dg::shock_capturing::{
    ArtificialViscosity, Density, DensityTimesPressure, FixedBlending, FixedViscosity, HartmannResidual,
    HennemannGassner, PerssonPeraire, SubcellBlending, ViscositySensor, ZhangShuLimiter,
};
use kinspray::dg::{
    BoundaryConditions, Dg, DgParams, DgSpace, FluxDifferencing, Parallelism, PrePassFrequency, StageLimiter,
    ViscousScheme, VolumeIntegral, WeakForm,
};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::{Hllc, Ranocha, Rusanov};
use std::hint::black_box;
use std::time::Duration;

fn smooth(law: &Euler<2>, x: &[f64; 2]) -> [f64; 4] {
    law.conservative(&Primitive {
        density: 1.2 + 0.1 * x[0].sin(),
        velocity: [100.0 * (x[0] + 0.3).cos(), 100.0 * (x[1] + 0.3).cos()],
        pressure: 1e5 * (1.0 + 0.1 * x[1].cos()),
    })
}

fn bench_rhs<V: VolumeIntegral<2, 4, Euler<2>>>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    mesh: &UnstructuredMesh<2>,
    volume: V,
    params: DgParams,
) {
    bench_step_rhs(g, id, mesh, volume, params, None);
}

/// With `stages` = `None`, one right-hand side per iteration; with
/// `Some(s)`, one time step's: `begin_step` and then `s` right-hand sides
/// (the Carpenter–Kennedy scheme has 5), the throughput counted per
/// right-hand side, so the rows compare per evaluation.
fn bench_step_rhs<V: VolumeIntegral<2, 4, Euler<2>>>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    mesh: &UnstructuredMesh<2>,
    volume: V,
    params: DgParams,
    stages: Option<usize>,
) {
    let law = Euler::<2>::new(IdealGas::AIR);
    let mut dg = Dg::new(mesh, law, Hllc::default(), volume, BoundaryConditions::new(), params).expect("dg");
    let u = dg.project(|x| smooth(&law, x));
    let mut du = vec![[0.0; 4]; u.len()];
    g.throughput(Throughput::Elements((dg.n_nodes() * stages.unwrap_or(1)) as u64));
    g.bench_function(id, |b| {
        b.iter(|| {
            if let Some(s) = stages {
                dg.begin_step(black_box(&u), 0.0, s).expect("begin step");
                for _ in 0..s {
                    dg.rhs(black_box(&u), 0.0, &mut du).expect("rhs");
                }
            } else {
                dg.rhs(black_box(&u), 0.0, &mut du).expect("rhs");
            }
        })
    });
}

/// The weak form with the artificial viscosity of `sensor` added.
fn bench_av<S: ViscositySensor<2, 4, Euler<2>> + 'static>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    mesh: &UnstructuredMesh<2>,
    sensor: S,
    params: DgParams,
) {
    let law = Euler::<2>::new(IdealGas::AIR);
    let dg = Dg::new(mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), params).expect("dg");
    let av =
        ArtificialViscosity::new(dg.space(), law, sensor, ViscousScheme::Br1, BoundaryConditions::new()).expect("av");
    let mut dg = dg.with_operator(av);
    let u = dg.project(|x| smooth(&law, x));
    let mut du = vec![[0.0; 4]; u.len()];
    g.throughput(Throughput::Elements(dg.n_nodes() as u64));
    g.bench_function(id, |b| b.iter(|| dg.rhs(black_box(&u), 0.0, &mut du).expect("rhs")));
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("shock_capturing_2d");
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    let mesh = CartesianMesh::<2>::cube(-1.0, 1.0, 64, true).build().expect("mesh");
    let mut perturbed = mesh.clone();
    perturbed.perturb(0.2, 7).expect("perturb");
    let hg = || HennemannGassner::new(DensityTimesPressure);
    let half = || FixedBlending::new(0.5).expect("alpha");
    for (label, par) in [("1 thread", Parallelism::Serial), ("all threads", Parallelism::Rayon)] {
        let params = DgParams { degree: 3, parallelism: par, ..Default::default() };
        let id = |name: &str| BenchmarkId::new(name, label);
        bench_rhs(&mut g, id("weak"), &mesh, WeakForm, params);
        bench_rhs(
            &mut g,
            id("weak+blend-none-flagged"),
            &mesh,
            SubcellBlending::new(WeakForm, Hllc::default(), hg()),
            params,
        );
        bench_step_rhs(&mut g, id("weak-step-of-5"), &mesh, WeakForm, params, Some(5));
        bench_step_rhs(
            &mut g,
            id("weak+blend-none-flagged-per-step-step-of-5"),
            &mesh,
            SubcellBlending::new(WeakForm, Hllc::default(), hg()).with_pre_pass_frequency(PrePassFrequency::EveryStep),
            params,
            Some(5),
        );
        bench_rhs(
            &mut g,
            id("weak+blend-all-flagged"),
            &mesh,
            SubcellBlending::new(WeakForm, Hllc::default(), half()),
            params,
        );
        // The subcell flux's share: the same with the cheaper Rusanov flux on the subcell faces.
        let fv = SubcellBlending::new(WeakForm, Rusanov, half());
        bench_rhs(&mut g, id("weak+blend-all-flagged-rusanov-fv"), &mesh, fv, params);
        bench_av(&mut g, id("weak+av-none"), &mesh, PerssonPeraire::new(Density), params);
        bench_av(&mut g, id("weak+av-all"), &mesh, FixedViscosity::new(1e-3).expect("viscosity"), params);
        // Hartmann's residual viscosity on the same smooth data: with the default floor it is on (small)
        // everywhere, so the second-order term runs; with a floor of 1e-4 it is off (the sensor alone).
        let c = (1.4f64 * 1e5 / 1.2).sqrt() + 140.0;
        let hr = HartmannResidual::new(2.0, [1.2, 1.2 * c, 1.2 * c, 1.2 * c * c]).expect("hartmann");
        bench_av(&mut g, id("weak+av-hr"), &mesh, hr.clone(), params);
        bench_av(&mut g, id("weak+av-hr-floor"), &mesh, hr.with_floor(1e-4).expect("floor"), params);
        let split = FluxDifferencing(Ranocha);
        bench_rhs(&mut g, id("split"), &mesh, split, params);
        bench_rhs(
            &mut g,
            id("split+blend-none-flagged"),
            &mesh,
            SubcellBlending::new(split, Hllc::default(), hg()),
            params,
        );
        bench_rhs(
            &mut g,
            id("split+blend-all-flagged"),
            &mesh,
            SubcellBlending::new(split, Hllc::default(), half()),
            params,
        );
        let fv = SubcellBlending::new(split, Rusanov, half());
        bench_rhs(&mut g, id("split+blend-all-flagged-rusanov-fv"), &mesh, fv, params);
        // The generic subcell path (curved elements): the same blend on a perturbed mesh, against its weak form.
        bench_rhs(&mut g, id("weak-perturbed"), &perturbed, WeakForm, params);
        let fv = SubcellBlending::new(WeakForm, Rusanov, half());
        bench_rhs(&mut g, id("weak+blend-all-flagged-rusanov-fv-perturbed"), &perturbed, fv, params);
        // A bare 2 MB state copy, the part of the limiter rows below that is not the limiter.
        g.bench_function(id("state-copy"), |b| {
            let (src, mut dst) = (vec![[1.0f64; 4]; 65536], vec![[0.0f64; 4]; 65536]);
            b.iter(|| dst.copy_from_slice(black_box(&src)))
        });
        // The limiter per call: admissible data (mean and bounds only) and data with a negative-pressure node per element.
        let law = Euler::<2>::new(IdealGas::AIR);
        let space = DgSpace::new(&mesh, params).expect("space");
        let u0 = space.project(|x| smooth(&law, x));
        let mut bad = u0.clone();
        for e in bad.chunks_mut(16) {
            // Energy below the kinetic energy: p < 0 at that node, the mean stays admissible.
            e[5][3] = 0.2 * (e[5][1].powi(2) + e[5][2].powi(2)) / e[5][0];
        }
        g.throughput(Throughput::Elements(u0.len() as u64));
        for (name, data, entropy) in [
            ("zhang-shu-admissible", &u0, true),
            ("zhang-shu-admissible-no-entropy", &u0, false),
            ("zhang-shu-limiting", &bad, true),
        ] {
            let mut limiter = ZhangShuLimiter::new(law).with_entropy_bounds(entropy);
            let mut u = data.clone();
            g.bench_function(id(name), |b| {
                b.iter(|| {
                    u.copy_from_slice(data);
                    limiter.limit(&space, black_box(&mut u), 0.0).expect("limit")
                })
            });
        }
    }
    g.finish();
}

criterion_group!(shock_capturing_benches, benches);
criterion_main!(shock_capturing_benches);
