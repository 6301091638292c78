//! Hydrocode cell updates per second (criterion throughput: cells × steps,
//! "elements/s"): a single-material blast in 2-D (128²) and 3-D (32³), and
//! three materials with interfaces (a disc and a square carried through a
//! background) in 2-D with Youngs' and with ELVIRA's normals, each from a
//! warmed-up state.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use kinspray::gas::IdealGas;
use kinspray::hydro::{
    BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, InterfaceReconstruction, Phase,
};
use kinspray::materials::{IdealGasEos, Material};
use std::time::Duration;

const STEPS: usize = 5;

fn gas() -> Phase {
    Phase::material(Material::fluid(IdealGasEos { gas: IdealGas::new(1.4, 287.0).expect("gas"), rho_ref: 1.0 }))
}

fn blast<const D: usize>(n: usize) -> Hydro<D> {
    let grid = HydroGrid::<D>::new([0.0; D], [1.0; D], [n; D], Geometry::Planar).expect("grid");
    let mut h = Hydro::new(grid, vec![gas()], BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())
        .expect("run");
    h.fill(|x, c| {
        let r2: f64 = x.iter().map(|v| (v - 0.5) * (v - 0.5)).sum();
        c[0] = CellFill::full(1.0, if r2 < 0.01 { 25.0 } else { 2.5 });
    })
    .expect("fill");
    for _ in 0..20 {
        h.step(1.0).expect("warm-up");
    }
    h
}

fn three_materials(n: usize, interface: InterfaceReconstruction) -> Hydro<2> {
    let grid = HydroGrid::<2>::new([0.0; 2], [1.0; 2], [n; 2], Geometry::Planar).expect("grid");
    let mut h = Hydro::new(
        grid,
        vec![gas(), gas(), gas()],
        BoxBoundaries::all(BoxBoundary::Transmitting),
        HydroParams { interface, ..Default::default() },
    )
    .expect("run");
    h.fill_sampled(4, |x| {
        let disc = ((x[0] - 0.35).powi(2) + (x[1] - 0.35).powi(2)).sqrt() < 0.2;
        let square = (x[0] - 0.7).abs() < 0.15 && (x[1] - 0.65).abs() < 0.15;
        if disc {
            (0, 10.0, 0.25)
        } else if square {
            (1, 3.0, 2.5 / 3.0)
        } else {
            (2, 1.0, 2.5)
        }
    })
    .expect("fill");
    h.set_velocity(|_| [0.3, 0.2]).expect("velocity");
    for _ in 0..5 {
        h.step(10.0).expect("warm-up");
    }
    h
}

fn bench_case<const D: usize>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    h: Hydro<D>,
) {
    g.throughput(Throughput::Elements((h.grid().num_cells() * STEPS) as u64));
    g.bench_function(name, |b| {
        b.iter_batched(
            || h.clone(),
            |mut run| {
                for _ in 0..STEPS {
                    run.step(10.0).expect("step");
                }
                run
            },
            BatchSize::LargeInput,
        )
    });
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("hydro_cell_updates");
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    bench_case(&mut g, "2-D single material 128^2", blast::<2>(128));
    bench_case(&mut g, "2-D three materials 128^2", three_materials(128, InterfaceReconstruction::Youngs));
    bench_case(&mut g, "2-D three materials 128^2 ELVIRA", three_materials(128, InterfaceReconstruction::Elvira));
    bench_case(&mut g, "3-D single material 32^3", blast::<3>(32));
    g.finish();
}

criterion_group!(hydro_benches, benches);
criterion_main!(hydro_benches);
