//! Material-point updates per second per model (criterion throughput in
//! updates per second, "elements/s"): Johnson–Cook copper and JH-2 alumina
//! under combined compression and shear at 1e6 /s, yielding every step.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kinspray::materials::cards;
use kinspray::materials::{MaterialPoint, update_material_point};
use std::hint::black_box;
use std::time::Duration;

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("material_point_update");
    g.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    let n = 10_000u64;
    g.throughput(Throughput::Elements(n));
    let rate = 1e6;
    let grad = [[-rate, 0.5 * rate, 0.0], [0.0, 0.2 * rate, 0.0], [0.0, 0.0, 0.1 * rate]];
    let dt = 1e-4 / rate;
    let cu = cards::ofhc_copper();
    g.bench_function("Johnson-Cook (OFHC Cu, with damage)", |b| {
        b.iter(|| {
            let mut pt = MaterialPoint::<f64>::at_rest(cu.eos.rho0, 298.0).expect("valid point");
            for _ in 0..n {
                update_material_point(&cu.eos, &cu.strength, &cu.thermal, &grad, dt, &mut pt).expect("update");
            }
            black_box(pt)
        })
    });
    let al = cards::alumina_ad995();
    g.bench_function("JH-2 (alumina AD-995, with bulking)", |b| {
        b.iter(|| {
            let mut pt = MaterialPoint::<f64>::at_rest(al.eos.rho0, 300.0).expect("valid point");
            for _ in 0..n {
                update_material_point(&al.eos, &al.strength, &al.thermal, &grad, dt, &mut pt).expect("update");
            }
            black_box(pt)
        })
    });
    g.finish();
}

criterion_group!(materials, benches);
criterion_main!(materials);
