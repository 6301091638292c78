//! Navier–Stokes right-hand side as PID (wall time × threads / (nodes × RHS
//! evaluations)) for N = 1–5 in 2-D and 3-D, one thread and all threads:
//! the Euler weak form (HLLC) alone and with the BR1 and LDG viscous
//! operators (Sutherland viscosity), on the same periodic mesh and state, so
//! the viscous cost is the difference. Criterion's throughput is nodes per
//! second per RHS, so PID = threads / throughput.
//!
//! `cargo bench --bench navier_stokes` (add `-- ns_2d` or `-- ns_3d` to filter).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinspray::dg::{
    BoundaryConditions, DgParams, DgSpace, HyperbolicOperator, ParabolicOperator, Parallelism, Semidiscretization,
    ViscousScheme, WeakForm,
};
use kinspray::equations::{ConservationLaw, Euler, NavierStokes, Primitive};
use kinspray::gas::{IdealGas, Sutherland};
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::{Hllc, NumericalFlux};
use std::hint::black_box;
use std::time::Duration;

fn ns_dim<const D: usize, const NV: usize>(c: &mut Criterion, target_nodes: usize)
where
    Euler<D>: ConservationLaw<D, NV>,
    Hllc: NumericalFlux<D, NV, Euler<D>>,
{
    let mut g = c.benchmark_group(format!("ns_{D}d"));
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    let ns = NavierStokes::<D, _>::new(IdealGas::AIR, 0.72, Sutherland::AIR).expect("law");
    let euler = *ns.euler();
    for p in 1..=5usize {
        let per_elem = (p + 1).pow(D as u32);
        let cells = ((target_nodes / per_elem) as f64).powf(1.0 / D as f64).round().max(2.0) as usize;
        let mesh = CartesianMesh::<D>::cube(-1e-3, 1e-3, cells, true).build().expect("mesh");
        for (label, par) in [("1 thread", Parallelism::Serial), ("all threads", Parallelism::Rayon)] {
            let space =
                DgSpace::new(&mesh, DgParams { degree: p, parallelism: par, ..Default::default() }).expect("space");
            let u = space.project(|x| {
                euler.conservative(&Primitive {
                    density: 1.2 + 0.1 * (x[0] * 3e3).sin(),
                    velocity: std::array::from_fn(|d| 100.0 * (x[d] * 3e3 + 0.3).cos()),
                    pressure: 1e5 * (1.0 + 0.1 * (x[D - 1] * 3e3).cos()),
                })
            });
            let mut du = vec![[0.0; NV]; u.len()];
            g.throughput(Throughput::Elements(space.n_nodes() as u64));
            let id = |form: &str| BenchmarkId::new(format!("{form}/{label}"), format!("N={p}"));
            let hyp = || {
                HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, BoundaryConditions::new())
                    .expect("hyperbolic")
            };
            let mut euler_only = Semidiscretization::from_operator(space.clone(), hyp());
            g.bench_function(id("euler-weak"), |b| {
                b.iter(|| euler_only.rhs(black_box(&u), 0.0, &mut du).expect("rhs"))
            });
            for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
                let visc = ParabolicOperator::new(&space, ns, scheme, BoundaryConditions::new()).expect("viscous");
                let mut semi = Semidiscretization::from_operator(space.clone(), hyp()).with_operator(visc);
                g.bench_function(id(&format!("ns-{scheme}")), |b| {
                    b.iter(|| semi.rhs(black_box(&u), 0.0, &mut du).expect("rhs"))
                });
            }
        }
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    ns_dim::<2, 4>(c, 1 << 16);
    ns_dim::<3, 5>(c, 1 << 16);
}

criterion_group!(ns_benches, benches);
criterion_main!(ns_benches);
