//! The particle tracker (issue #6, item 4) against exact solutions.

use kinspray::ode::AbmParams;
use kinspray::particles::flow_field::{GasState, StagnationFlow, UniformFlow};
use kinspray::particles::tracker::{
    DragModel, Outcome, ParticleProps, ParticleStart, TrackerParams, Wall, at_gas_state, histograms, inject_on_segment,
    outcome_fractions, track,
};

fn gas(u: [f64; 2]) -> GasState<2> {
    // Air at 300 K and 1 atm (mu from Sutherland, 1.846e-5 Pa s).
    GasState { density: 1.177, velocity: u, pressure: 101_325.0, temperature: 300.0, viscosity: 1.846e-5 }
}

fn start(x: [f64; 2], v: [f64; 2]) -> ParticleStart<2> {
    ParticleStart { position: x, velocity: v, temperature: 300.0 }
}

fn params<const D: usize>(t_max: f64, lower: [f64; D], upper: [f64; D]) -> TrackerParams<D> {
    TrackerParams {
        drag: DragModel::Stokes,
        thermal: None,
        trajectories: None,
        integrator: AbmParams::adaptive(1e-12, 1e-10),
        t_max,
        domain_lower: lower,
        domain_upper: upper,
        max_travel: f64::INFINITY,
    }
}

/// Stokes relaxation in uniform flow: v = U(1 - e^{-t/tau}), x = U(t - tau(1 - e^{-t/tau}));
/// the hit on the wall x = X happens where x(t) = X with velocity v(t).
/// Uniform flow U = 10 m/s onto the wall x = 0.05 m, a 20 µm particle of
/// 2500 kg/m³: (field, particle, tau, walls, U, wall position).
fn stokes_wall_case() -> (UniformFlow<2>, ParticleProps, f64, Vec<Wall>, f64, f64) {
    let u = 10.0;
    let field = UniformFlow { state: gas([u, 0.0]), gamma: 1.4, r_gas: 287.05 };
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let tau = p.density * p.diameter * p.diameter / (18.0 * 1.846e-5);
    let x_wall = 0.05;
    // Wall x = X from (X, 1) down to (X, -1): tangent (0, -1), normal (+1, 0)... fluid on the left
    // of a->b must face the particle (x < X): from (X, -1) up to (X, 1) gives normal (-1, 0).
    let walls = vec![Wall { a: [x_wall, -1.0], b: [x_wall, 1.0], tag: "target".into() }];
    (field, p, tau, walls, u, x_wall)
}

#[test]
fn stokes_relaxation_hits_the_wall_as_the_exact_solution_does() {
    let (field, p, tau, walls, u, x_wall) = stokes_wall_case();
    let r = track(&field, &walls, p, &[start([0.0, 0.0], [0.0, 0.0])], params(1.0, [-1.0, -1.0], [1.0, 1.0])).unwrap();
    assert_eq!(r.outcomes[0], Outcome::Hit { wall: 0 });
    let hit = &r.impacts[0];
    let t = hit.time;
    let x_exact = u * (t - tau * (1.0 - (-t / tau).exp()));
    let v_exact = u * (1.0 - (-t / tau).exp());
    assert!((x_exact - x_wall).abs() < 1e-8, "x(t_hit) = {x_exact} vs {x_wall}");
    assert!((hit.normal_velocity - v_exact).abs() < 1e-6 * v_exact, "{} vs {v_exact}", hit.normal_velocity);
    assert!(hit.tangential_velocity.abs() < 1e-12 && hit.angle_deg.abs() < 1e-9);
}

/// Plane stagnation flow u = (a x, -a y) with Stokes drag: the normal motion
/// tau y'' + y' + a y = 0 reaches the wall y = 0 only if it oscillates,
/// St = a tau > 1/4 (e.g. Fernandez de la Mora & Riesco-Chueca, J. Fluid
/// Mech. 195 (1988) 1).
#[test]
fn stagnation_flow_impacts_only_above_the_critical_stokes_number() {
    let strain = 100.0;
    let field = StagnationFlow { base: gas([0.0, 0.0]), strain_rate: strain, gamma: 1.4, r_gas: 287.05 };
    let walls = vec![Wall { a: [-100.0, 0.0], b: [100.0, 0.0], tag: "plate".into() }];
    for (st, should_hit) in [(0.15, false), (0.22, false), (0.28, true), (0.5, true)] {
        let tau = st / strain;
        let d = (18.0 * 1.846e-5 * tau / 2500.0f64).sqrt();
        let p = ParticleProps { diameter: d, density: 2500.0 };
        let starts = at_gas_state(&field, &[[0.01, 0.01], [-0.02, 0.01]]).unwrap();
        // 40 relaxation times of the flow: below St = 1/4 the particle creeps towards y = 0 without reaching it.
        let r = track(&field, &walls, p, &starts, params(40.0 / strain, [-100.0, -1.0], [100.0, 1.0])).unwrap();
        for o in &r.outcomes {
            assert_eq!(matches!(o, Outcome::Hit { .. }), should_hit, "St = {st}: {o:?}");
        }
    }
}

#[test]
fn a_segment_is_missed_beyond_its_ends_and_statistics_add_up() {
    // Particles moving down in uniform flow onto a plate covering x in [0, 1].
    let field = UniformFlow { state: gas([0.0, -5.0]), gamma: 1.4, r_gas: 287.05 };
    let walls = vec![Wall { a: [0.0, 0.0], b: [1.0, 0.0], tag: "plate".into() }];
    let points = inject_on_segment([-0.5, 0.2], [1.5, 0.2], 200, 10, 42);
    assert_eq!(points, inject_on_segment([-0.5, 0.2], [1.5, 0.2], 200, 10, 42), "seeded");
    assert!(
        (points[9][0] - 1.5).abs() < 1e-15 && (points[0][0] + 0.5).abs() < 1e-15,
        "first ten evenly spaced, ends included"
    );
    let starts = at_gas_state(&field, &points).unwrap();
    let p = ParticleProps { diameter: 5e-6, density: 2500.0 };
    let r = track(&field, &walls, p, &starts, params(1.0, [-2.0, -0.5], [2.0, 1.0])).unwrap();
    for (pt, o) in points.iter().zip(&r.outcomes) {
        let on_plate = (0.0..=1.0).contains(&pt[0]);
        assert_eq!(matches!(o, Outcome::Hit { .. }), on_plate, "start {pt:?}: {o:?}");
        if !on_plate {
            assert_eq!(*o, Outcome::LeftDomain);
        }
    }
    let h = &histograms(&walls, &r.impacts, 0.1).unwrap()[0];
    assert_eq!(h.counts.len(), 10);
    assert_eq!(h.counts.iter().sum::<u64>() as usize, r.impacts.len());
    assert!(h.mean_normal_velocity.iter().zip(&h.counts).all(|(v, c)| *c == 0 || (v - 5.0).abs() < 1e-9));
    let f = outcome_fractions(&r.outcomes, 1);
    assert!(
        (f.hit[0] + f.left_domain + f.trapped + f.failed - 1.0).abs() < 1e-12 && f.trapped == 0.0 && f.failed == 0.0
    );
    assert!(h.to_csv().lines().count() == 11);
}

#[test]
fn results_are_bitwise_independent_of_the_thread_count() {
    let strain = 100.0;
    let field = StagnationFlow { base: gas([0.0, 0.0]), strain_rate: strain, gamma: 1.4, r_gas: 287.05 };
    let walls = vec![Wall { a: [-100.0, 0.0], b: [100.0, 0.0], tag: "plate".into() }];
    let p = ParticleProps { diameter: 30e-6, density: 2500.0 }; // St = a tau = 0.68 > 1/4: they hit
    let starts = at_gas_state(&field, &inject_on_segment([-0.05, 0.02], [0.05, 0.02], 500, 10, 7)).unwrap();
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| track(&field, &walls, p, &starts, params(1.0, [-100.0, -1.0], [100.0, 1.0])).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.outcomes, b.outcomes);
    assert_eq!(a.impacts.len(), b.impacts.len());
    for (x, y) in a.impacts.iter().zip(&b.impacts) {
        assert_eq!(
            (x.position.to_bits(), x.normal_velocity.to_bits(), x.time.to_bits()),
            (y.position.to_bits(), y.normal_velocity.to_bits(), y.time.to_bits())
        );
    }
    assert!(!a.impacts.is_empty());
}

/// A particle in linear shear u = (G y, 0) with Stokes drag, started at the gas
/// velocity with a vertical kick V: exact
/// y = y0 + V tau (1 - e), vy = V e, e = exp(-t/tau),
/// vx = vx0 e + G [(y0 + V tau)(1 - e) - V t e],
/// x = vx0 tau (1 - e) + G [(y0 + V tau)(t - tau (1 - e)) - V (tau^2 - e (tau^2 + tau t))].
/// The tracker's hit on the wall x = X must match at the located time.
#[test]
fn particle_in_linear_shear_follows_the_exact_trajectory() {
    use kinspray::particles::flow_field::LinearShear;
    let shear = 200.0;
    let field = LinearShear { base: gas([0.0, 0.0]), shear_rate: shear, gamma: 1.4, r_gas: 287.05 };
    let p = ParticleProps { diameter: 30e-6, density: 2500.0 };
    let tau = p.density * p.diameter * p.diameter / (18.0 * 1.846e-5);
    let (y0, kick) = (0.01, 1.5);
    let vx0 = shear * y0;
    let x_wall = 0.08;
    let walls = vec![Wall { a: [x_wall, -1.0], b: [x_wall, 1.0], tag: "wall".into() }];
    let r = track(&field, &walls, p, &[start([0.0, y0], [vx0, kick])], params(1.0, [-1.0, -1.0], [1.0, 1.0])).unwrap();
    assert_eq!(r.outcomes[0], Outcome::Hit { wall: 0 });
    let hit = &r.impacts[0];
    let t = hit.time;
    let e = (-t / tau).exp();
    let y = y0 + kick * tau * (1.0 - e);
    let vy = kick * e;
    let vx = vx0 * e + shear * ((y0 + kick * tau) * (1.0 - e) - kick * t * e);
    let x = vx0 * tau * (1.0 - e)
        + shear * ((y0 + kick * tau) * (t - tau * (1.0 - e)) - kick * (tau * tau - e * (tau * tau + tau * t)));
    assert!((x - x_wall).abs() < 1e-8, "x(t_hit) = {x} vs {x_wall}");
    // The wall's tangent is +y: position along it is y + 1, tangential velocity vy.
    assert!((hit.position - (y + 1.0)).abs() < 1e-8, "y: {} vs {}", hit.position - 1.0, y);
    assert!((hit.normal_velocity - vx).abs() < 1e-6 * vx.abs(), "vx {} vs {vx}", hit.normal_velocity);
    assert!((hit.tangential_velocity - vy).abs() < 1e-6 * kick, "vy {} vs {vy}", hit.tangential_velocity);
}

/// With fixed steps the tracker runs on the block-wise fixed-step batch
/// (issue #12): the same wall hit as the exact solution and the adaptive run,
/// and trajectories sampled off the step grid.
#[test]
fn fixed_steps_track_on_the_block_batch_to_the_exact_hit() {
    use kinspray::ode::StepControl;
    use kinspray::particles::tracker::TrajectorySampling;
    let (field, p, tau, walls, u, x_wall) = stokes_wall_case();
    let starts: Vec<_> = (0..5).map(|i| start([0.0, 0.01 * i as f64], [0.0, 0.0])).collect();
    let mut fixed = params(1.0, [-1.0, -1.0], [1.0, 1.0]);
    fixed.integrator = AbmParams { control: StepControl::Fixed { h: 1e-5 }, ..AbmParams::default() };
    fixed.trajectories = Some(TrajectorySampling { every: 2, interval: 3.3e-4 });
    let r = track(&field, &walls, p, &starts, fixed).unwrap();
    let adaptive = track(&field, &walls, p, &starts, params(1.0, [-1.0, -1.0], [1.0, 1.0])).unwrap();
    assert_eq!(r.impacts.len(), 5);
    for (hit, reference) in r.impacts.iter().zip(&adaptive.impacts) {
        let t = hit.time;
        let x_exact = u * (t - tau * (1.0 - (-t / tau).exp()));
        let v_exact = u * (1.0 - (-t / tau).exp());
        assert!((x_exact - x_wall).abs() < 1e-8, "x(t_hit) = {x_exact} vs {x_wall}");
        assert!((hit.normal_velocity - v_exact).abs() < 1e-7 * v_exact, "{} vs {v_exact}", hit.normal_velocity);
        assert!((hit.normal_velocity - reference.normal_velocity).abs() < 1e-7 * v_exact);
    }
    // Trajectories: samples every 3.3e-4 s (off the 1e-5 s grid) up to the hit.
    assert_eq!(r.trajectories.len(), 3);
    let tr = &r.trajectories[0];
    let t_hit = r.impacts[0].time;
    assert_eq!(tr.times.len(), 2 + (t_hit / 3.3e-4) as usize, "{:?}", tr.times);
    for (k, &t) in tr.times.iter().enumerate().skip(1).take(tr.times.len() - 2) {
        assert!((t - k as f64 * 3.3e-4).abs() < 1e-15);
        let x_exact = u * (t - tau * (1.0 - (-t / tau).exp()));
        assert!((tr.states[4 * k] - x_exact).abs() < 1e-9, "sample {k}: {} vs {x_exact}", tr.states[4 * k]);
    }
}
