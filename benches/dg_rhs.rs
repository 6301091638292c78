//! DG right-hand-side cost for linear advection, as PID: wall time × threads /
//! (nodes × RHS evaluations). Criterion reports throughput in nodes per second
//! per RHS evaluation ("elements/s" below), so PID = threads / throughput.
//!
//! `cargo bench --bench dg_rhs` (add `-- 2d` or `-- 3d` to filter).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, Parallelism, WeakForm};
use kinspray::equations::LinearAdvection;
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::Upwind;
use std::hint::black_box;
use std::time::Duration;

fn bench_dim<const D: usize>(c: &mut Criterion, target_nodes: usize) {
    let mut group = c.benchmark_group(format!("advection_rhs_{D}d"));
    group.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    for p in 1..=5usize {
        let per_elem = (p + 1).pow(D as u32);
        let cells = ((target_nodes / per_elem) as f64).powf(1.0 / D as f64).round().max(2.0) as usize;
        let mesh = CartesianMesh::<D>::cube(-1.0, 1.0, cells, true).build().expect("mesh");
        let velocity: [f64; D] = std::array::from_fn(|d| [1.0, 0.5, 0.25][d]);
        for (label, par) in [("1 thread", Parallelism::Serial), ("all threads", Parallelism::Rayon)] {
            let params = DgParams { degree: p, parallelism: par, ..Default::default() };
            let mut dg =
                Dg::new(&mesh, LinearAdvection::new(velocity), Upwind, WeakForm, BoundaryConditions::new(), params)
                    .expect("dg");
            let u = dg.project(|x| [x.iter().map(|v| v.sin()).sum::<f64>()]);
            let mut du = vec![[0.0]; u.len()];
            group.throughput(Throughput::Elements(dg.n_nodes() as u64));
            group.bench_function(BenchmarkId::new(label, format!("N={p}")), |b| {
                b.iter(|| dg.rhs(black_box(&u), 0.0, &mut du).expect("rhs"))
            });
        }
    }
    group.finish();
}

fn benches(c: &mut Criterion) {
    bench_dim::<2>(c, 1 << 17);
    bench_dim::<3>(c, 1 << 17);
}

criterion_group!(dg_rhs, benches);
criterion_main!(dg_rhs);
