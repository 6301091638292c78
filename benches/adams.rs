//! Adams–Bashforth–Moulton throughput: integration steps per second for one
//! system and for a batch of 2^20 independent systems (particle drag
//! relaxation), on one thread and on all threads. Criterion's throughput is
//! in steps per second ("elements/s").

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kinspray::ode::{
    AbmParams, AdamsBashforthMoulton, AdamsBatch, BatchSystem, FnSystem, StepControl, StiffnessPolicy,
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

criterion_group!(adams, benches);
criterion_main!(adams);
