//! Particle tracking throughput through the analytic aerosol-deposition nozzle
//! and model jet: field evaluations per second (exact and tabulated) and
//! particle-steps per second for 2^12 alumina particles of 1 µm (Loth drag,
//! Keyes viscosity, ABM4 PECE at tolerance 1e-6) on one and two threads.
//! Criterion's throughput is in evaluations or particle-steps ("elements/s").
//! Field evaluations also through an Euler DG solution (`EulerDgField`: point
//! location and the DG interpolant).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, Extrapolation, WeakForm};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::{IdealGas, Keyes};
use kinspray::mesh::CartesianMesh;
use kinspray::ode::AbmParams;
use kinspray::particles::flow_field::{EulerDgField, FlowField, NozzleJet};
use kinspray::particles::tracker::{
    DragModel, ParticleProps, TrackerParams, Wall, at_gas_state, inject_on_segment, track,
};
use kinspray::riemann::Hllc;
use std::hint::black_box;
use std::time::Duration;

fn params() -> TrackerParams<2> {
    TrackerParams {
        drag: DragModel::Loth,
        thermal: None,
        integrator: AbmParams::adaptive(1e-6, 1e-6),
        t_max: 1e-3,
        domain_lower: [-5e-3, -10e-3],
        domain_upper: [12e-3, 10e-3],
        max_travel: f64::INFINITY,
        trajectories: None,
    }
}

/// Sums every field of every state, so no part of an evaluation is dead code.
fn sum_states(field: &impl FlowField<2>, points: &[[f64; 2]]) -> f64 {
    points
        .iter()
        .filter_map(|p| field.state(black_box(p), 0.0))
        .map(|s| s.density + s.velocity[0] + s.velocity[1] + s.pressure + s.temperature + s.viscosity)
        .sum()
}

fn benches(c: &mut Criterion) {
    let exact = NozzleJet::aerosol_deposition(Keyes::AIR);
    let table = exact.tabulate(2048).expect("valid nozzle");
    let points: Vec<[f64; 2]> = (0..1000).map(|i| [-4.8e-3 + 14e-3 * i as f64 / 1000.0, 1e-5]).collect();
    let mut g = c.benchmark_group("nozzle_field");
    g.sample_size(20).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    g.throughput(Throughput::Elements(points.len() as u64));
    g.bench_function("exact", |b| b.iter(|| sum_states(&exact, &points)));
    g.bench_function("tabulated", |b| b.iter(|| sum_states(&table, &points)));
    // The same points in an Euler DG solution on the nozzle-and-jet box (N = 3, 68 x 80
    // elements, Cartesian or perturbed): point location plus the DG interpolant.
    for perturbed in [false, true] {
        let mut mesh =
            CartesianMesh::<2>::new([-5e-3, -10e-3], [12e-3, 10e-3], [68, 80], [false, false]).build().expect("mesh");
        if perturbed {
            mesh.perturb(0.2, 1).expect("perturb");
        }
        let law = Euler::<2>::new(IdealGas::AIR);
        let bcs = BoundaryConditions::<2, 4>::new().with_all(mesh.boundary_tags(), || Extrapolation);
        let dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, bcs, DgParams { degree: 3, ..Default::default() })
            .expect("dg");
        let u = dg.project(|x| {
            let s = (300.0 * x[0]).sin() * (200.0 * x[1]).cos();
            law.conservative(&Primitive {
                density: 0.5 + 0.1 * s,
                velocity: [400.0 * (1.0 + s), 50.0 * s],
                pressure: 3e4,
            })
        });
        let field = EulerDgField::new(dg.space(), *dg.law(), &u, Keyes::AIR).expect("solution of dg");
        let name = if perturbed { "dg N=3 perturbed" } else { "dg N=3 cartesian" };
        g.bench_function(name, |b| b.iter(|| sum_states(&field, &points)));
    }
    g.finish();

    let walls = vec![Wall { a: [10e-3, -3.75e-3], b: [10e-3, 3.75e-3], tag: "substrate".into() }];
    let particle = ParticleProps { diameter: 1e-6, density: 3950.0 };
    let pts = inject_on_segment([-4.8e-3, 0.0], [-4.8e-3, 2.4e-3], 1 << 12, 10, 2021);
    let starts = at_gas_state(&exact, &pts).expect("inside the nozzle");
    let mut g = c.benchmark_group("track_nozzle_2^12");
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(5));
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        let steps = track(&exact, &walls, particle, &starts, params()).expect("track").stats.steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_function(format!("exact/{threads} threads"), |b| {
            b.iter(|| pool.install(|| track(&exact, &walls, particle, &starts, params()).expect("track")))
        });
        let steps = track(&table, &walls, particle, &starts, params()).expect("track").stats.steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_function(format!("tabulated/{threads} threads"), |b| {
            b.iter(|| pool.install(|| track(&table, &walls, particle, &starts, params()).expect("track")))
        });
    }
    g.finish();
}

criterion_group!(particle_benches, benches);
criterion_main!(particle_benches);
