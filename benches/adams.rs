//! Adams–Bashforth–Moulton throughput: integration steps per second for one
//! system and for a batch of 2^20 independent systems (particle drag
//! relaxation), on one thread and on all threads; and the particle ODE of
//! issue #12's peer comparison (dx/dt = v, dv/dt = (u(x) - v)/tau,
//! u = 100 (1 + 0.5 sin(2 pi x / 0.01)) m/s, tau = 1e-5 s, 100 steps of
//! 1e-6 s) on the fixed-step block batch, the per-system adapter and the
//! variable-coefficient batch. Criterion's throughput is in steps per second
//! ("elements/s"; particle-steps for the batches).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kinspray::ode::{
    AbmParams, AdamsBashforthMoulton, AdamsBatch, AdamsFixedBatch, BatchSystem, BlockSystem, EachSystem, FnSystem,
    LaneFailures, StepControl, StiffnessPolicy,
};
use std::hint::black_box;
use std::time::Duration;

fn fixed(h: f64) -> AbmParams {
    AbmParams { control: StepControl::Fixed { h }, stiffness: StiffnessPolicy::Ignore, ..Default::default() }
}

/// Stokes drag in a sinusoidal 1-D gas flow (SI), one particle per system.
struct Drag;
impl BatchSystem for Drag {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let tau = 2e-6 * (1.0 + (i % 7) as f64 * 0.1);
        let u = 300.0 * (1.0 + 0.5 * (6283.185307179586 * y[0]).sin());
        dy[0] = y[1];
        dy[1] = (u - y[1]) / tau;
        Ok(())
    }
}

/// Relaxation time of the peer case (s).
const TAU: f64 = 1e-5;
/// Wavenumber of the peer case's gas velocity, 2 pi / 0.01 m (1/m).
const WAVENUMBER: f64 = 2.0 * std::f64::consts::PI / 0.01;

/// The peer case's particle ODE, a block of particles per call; `sine:
/// false` replaces sin(k x) by k x, to show the integrator's own cost.
struct PeerParticles {
    sine: bool,
}
impl BlockSystem for PeerParticles {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _first: usize, _t: f64, y: &[f64], dy: &mut [f64], _f: &mut LaneFailures<'_>) {
        let len = y.len() / 2;
        let (x, v) = y.split_at(len);
        let (dx, dv) = dy.split_at_mut(len);
        dx.copy_from_slice(v);
        let inv_tau = 1.0 / TAU;
        if self.sine {
            for j in 0..len {
                dv[j] = (100.0 * (1.0 + 0.5 * (WAVENUMBER * x[j]).sin()) - v[j]) * inv_tau;
            }
        } else {
            for j in 0..len {
                dv[j] = (100.0 * (1.0 + 0.5 * (WAVENUMBER * x[j])) - v[j]) * inv_tau;
            }
        }
    }
}

/// The same, one particle per call.
struct PeerParticle;
impl BatchSystem for PeerParticle {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[0] = y[1];
        dy[1] = (100.0 * (1.0 + 0.5 * (WAVENUMBER * y[0]).sin()) - y[1]) * (1.0 / TAU);
        Ok(())
    }
}

fn peer_case(c: &mut Criterion) {
    let mut g = c.benchmark_group("abm4_pece_peer_particles");
    g.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(3));
    let (steps, h) = (100usize, 1e-6);
    let p = fixed(h);
    let start = |m: usize| -> Vec<f64> { (0..m).flat_map(|i| [0.01 * i as f64 / m as f64, 0.0]).collect() };
    let m = 1usize << 20;
    g.throughput(Throughput::Elements((m * steps) as u64));
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        for (name, sine) in [("sin", true), ("linear u (integrator cost)", false)] {
            g.bench_function(format!("fixed block 2^20 x 100, {name}, {threads} thread(s)"), |b| {
                b.iter(|| {
                    let mut batch = AdamsFixedBatch::new(2, p, 0.0, start(m)).expect("batch");
                    pool.install(|| {
                        black_box(batch.integrate(&PeerParticles { sine }, steps as f64 * h).expect("size"))
                    })
                })
            });
        }
        g.bench_function(format!("fixed per-system adapter 2^20 x 100, {threads} thread(s)"), |b| {
            let each = EachSystem::new(&PeerParticle).expect("2 components");
            b.iter(|| {
                let mut batch = AdamsFixedBatch::new(2, p, 0.0, start(m)).expect("batch");
                pool.install(|| black_box(batch.integrate(&each, steps as f64 * h).expect("size")))
            })
        });
    }
    // The variable-coefficient batch is 6-7 x slower: 2^16 particles keep the bench short.
    let m = 1usize << 16;
    g.throughput(Throughput::Elements((m * steps) as u64));
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool");
    g.bench_function("AdamsBatch (variable coefficients) 2^16 x 100, 1 thread", |b| {
        b.iter(|| {
            let mut batch = AdamsBatch::new(2, p, vec![0.0; m], start(m)).expect("batch");
            pool.install(|| black_box(batch.integrate(&PeerParticle, steps as f64 * h).expect("size")))
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("abm4_pece");
    g.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(3));
    // One system: 10 000 fixed steps of the drag problem.
    let steps = 10_000u64;
    let h = 2e-5 / steps as f64;
    g.throughput(Throughput::Elements(steps));
    g.bench_function("one system", |b| {
        b.iter(|| {
            let mut y = [0.0, 0.0];
            let mut abm = AdamsBashforthMoulton::new(2, fixed(h)).expect("params");
            abm.integrate(
                &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| Drag.rhs(0, t, y, dy).expect("finite")),
                0.0,
                &mut y,
                2e-5,
                None,
            )
            .expect("integration");
            black_box(y)
        })
    });
    // 2^20 systems, 40 fixed steps each.
    let m = 1usize << 20;
    let steps_each = 40u64;
    g.throughput(Throughput::Elements(m as u64 * steps_each));
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        g.bench_function(format!("batch 2^20, {threads} thread(s)"), |b| {
            b.iter(|| {
                pool.install(|| {
                    let mut batch = AdamsBatch::new(2, fixed(2e-5 / steps_each as f64), vec![0.0; m], vec![0.0; 2 * m])
                        .expect("batch");
                    black_box(batch.integrate(&Drag, 2e-5).expect("same size"))
                })
            })
        });
    }
    g.finish();
}

criterion_group!(adams, benches, peer_case);
criterion_main!(adams);
