//! The particle tracker in 3-D, particle heating, sampled trajectories and
//! input validation (issue #6, items 4–6), against exact solutions.

use kinspray::gas::mean_free_path;
use kinspray::ode::AbmParams;
use kinspray::particles::drag::DragInput;
use kinspray::particles::flow_field::{AxisymmetricStagnationFlow, GasState, UniformFlow};
use kinspray::particles::tracker::{
    DragModel, HeatModel, Outcome, ParticleProps, ParticleStart, Plane, Polygon, Surface3d, ThermalModel, TrackerError,
    TrackerParams, TrajectorySampling, Wall, at_gas_state, histograms, track, trajectories_csv,
};

const MU: f64 = 1.846e-5;

fn gas<const D: usize>(u: [f64; D]) -> GasState<D> {
    // Air at 300 K and 1 atm (mu from Sutherland, 1.846e-5 Pa s).
    GasState { density: 1.177, velocity: u, pressure: 101_325.0, temperature: 300.0, viscosity: MU }
}

fn params<const D: usize>(t_max: f64, half: f64) -> TrackerParams<D> {
    TrackerParams {
        drag: DragModel::Stokes,
        thermal: None,
        integrator: AbmParams::adaptive(1e-12, 1e-10),
        t_max,
        domain_lower: [-half; D],
        domain_upper: [half; D],
        max_travel: f64::INFINITY,
        trajectories: None,
    }
}

fn at_rest(x: [f64; 3]) -> ParticleStart<3> {
    ParticleStart { position: x, velocity: [0.0; 3], temperature: 300.0 }
}

/// Stokes relaxation along a skew direction onto a triangle in a skew plane:
/// the particle moves on the line x = s(t) e, s = U(t - tau(1 - e^{-t/tau})).
#[test]
fn stokes_relaxation_hits_a_skew_polygon_where_the_exact_solution_does() {
    let u = 8.0;
    let dir = [1.0 / 3f64.sqrt(); 3];
    let field = UniformFlow { state: gas(dir.map(|c| u * c)), gamma: 1.4, r_gas: 287.05 };
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let tau = p.density * p.diameter * p.diameter / (18.0 * MU);
    // Triangle in the plane x + y + z = 3 s_w / sqrt(3) (distance s_w along dir), wound so its
    // normal faces the origin (the fluid side).
    let s_w = 0.04;
    let c = s_w / 3f64.sqrt();
    let tri = Polygon::new(vec![[3.0 * c, 0.0, 0.0], [0.0, 0.0, 3.0 * c], [0.0, 3.0 * c, 0.0]], "tri").unwrap();
    let surfaces = vec![Surface3d::Polygon(tri)];
    let r = track(&field, &surfaces, p, &[at_rest([0.0; 3])], params(1.0, 1.0)).unwrap();
    assert_eq!(r.outcomes[0], Outcome::Hit { wall: 0 });
    let hit = &r.impacts[0];
    let t = hit.time;
    let s = u * (t - tau * (1.0 - (-t / tau).exp()));
    let v = u * (1.0 - (-t / tau).exp());
    assert!((s - s_w).abs() < 1e-8, "s(t_hit) = {s} vs {s_w}");
    assert!((hit.normal_velocity - v).abs() < 1e-6 * v, "{} vs {v}", hit.normal_velocity);
    assert!(hit.tangential_velocity.hypot(hit.tangential_velocity2) < 1e-9 && hit.angle_deg < 1e-7);
    assert!(hit.point.iter().all(|x| (x - c).abs() < 1e-8), "centroid {:?}", hit.point);
}

/// Particles aimed beside a square pass it and leave the domain; those aimed
/// at it hit, with positions along both axes.
#[test]
fn a_polygon_is_missed_outside_its_edges() {
    let field = UniformFlow { state: gas([0.0, 0.0, -4.0]), gamma: 1.4, r_gas: 287.05 };
    // Square [0, 1]^2 at z = 0, counter-clockwise seen from +z: fluid above.
    let sq = Polygon::new(vec![[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]], "square").unwrap();
    let surfaces = vec![Surface3d::Polygon(sq)];
    let points = [[0.25, 0.5, 0.1], [0.75, 0.9, 0.1], [1.2, 0.5, 0.1], [0.5, -0.1, 0.1]];
    let starts = at_gas_state(&field, &points).unwrap();
    let p = ParticleProps { diameter: 5e-6, density: 2500.0 };
    let r = track(&field, &surfaces, p, &starts, params(1.0, 2.0)).unwrap();
    assert_eq!(r.outcomes[..2], [Outcome::Hit { wall: 0 }, Outcome::Hit { wall: 0 }]);
    assert_eq!(r.outcomes[2..], [Outcome::LeftDomain, Outcome::LeftDomain]);
    assert!((r.impacts[1].position - 0.75).abs() < 1e-12 && (r.impacts[1].position2 - 0.9).abs() < 1e-12);
    assert!((r.impacts[1].normal_velocity - 4.0).abs() < 1e-9);
    let h = &histograms(&surfaces, &r.impacts, 0.5).unwrap()[0];
    assert_eq!(h.counts, vec![1, 1]);
}

/// Axisymmetric stagnation flow against the plane z = 0: on the axis,
/// tau z'' + z' + 2 a z = 0 oscillates (reaches the wall) only for St = a tau > 1/8.
#[test]
fn axisymmetric_stagnation_flow_impacts_only_above_st_one_eighth() {
    let strain = 100.0;
    let field = AxisymmetricStagnationFlow { base: gas([0.0; 3]), strain_rate: strain, gamma: 1.4, r_gas: 287.05 };
    let plane = Plane::new([0.0; 3], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], 1.0, "plate").unwrap();
    let surfaces = vec![Surface3d::Plane(plane)];
    for (st, should_hit) in [(0.08, false), (0.11, false), (0.14, true), (0.3, true)] {
        let tau = st / strain;
        let d = (18.0 * MU * tau / 2500.0f64).sqrt();
        let starts = at_gas_state(&field, &[[0.0, 0.0, 0.01], [1e-3, -2e-3, 0.01]]).unwrap();
        let p = ParticleProps { diameter: d, density: 2500.0 };
        // Five flow times: a sub-critical particle's exact height (>= 3e-9 m at St = 0.11) stays far
        // above the absolute tolerance (1e-12 m), so a numerical crossing at round-off cannot count;
        // the super-critical ones cross within 2.5 flow times.
        let r = track(&field, &surfaces, p, &starts, params(5.0 / strain, 100.0)).unwrap();
        for o in &r.outcomes {
            assert_eq!(matches!(o, Outcome::Hit { .. }), should_hit, "St = {st}: {o:?} {:?}", r.impacts);
        }
    }
}

/// A particle at the gas velocity has Re = 0, so Nu is constant (2 for Ranz–Marshall) and
/// T_p = T + (T_p0 - T) exp(-t/tau_T), tau_T = rho_p c_p d^2 / (6 Nu k),
/// k = mu gamma R / ((gamma - 1) Pr); it reaches the wall x = X at t = X/U.
#[test]
fn particle_temperature_relaxes_exponentially_at_nusselt_two() {
    let (u, x_wall) = (5.0, 0.02);
    let field = UniformFlow { state: gas([u, 0.0]), gamma: 1.4, r_gas: 287.05 };
    let p = ParticleProps { diameter: 40e-6, density: 3950.0 };
    let th = ThermalModel { law: HeatModel::RanzMarshall, prandtl: 0.71, specific_heat: 775.0 };
    let k = MU * 1.4 * 287.05 / (0.4 * 0.71);
    // Re = M = 0; the Knudsen number enters Carlson-Hoglund's rarefaction term.
    let kn = mean_free_path(MU, 101_325.0, 287.05, 300.0).unwrap() / p.diameter;
    let still = DragInput { re: 0.0, mach: 0.0, kn, gamma: 1.4, wall_temperature_ratio: 1.0 };
    let walls = vec![Wall { a: [x_wall, -1.0], b: [x_wall, 1.0], tag: "target".into() }];
    let start = ParticleStart { position: [0.0, 0.0], velocity: [u, 0.0], temperature: 900.0 };
    for law in [HeatModel::RanzMarshall, HeatModel::CarlsonHoglund] {
        let mut prm = params::<2>(1.0, 1.0);
        prm.thermal = Some(ThermalModel { law, ..th });
        let r = track(&field, &walls, p, &[start], prm).unwrap();
        let hit = &r.impacts[0];
        assert!((hit.time - x_wall / u).abs() < 1e-12);
        let nu = law.nusselt(&still, 0.71).unwrap();
        if law == HeatModel::RanzMarshall {
            assert_eq!(nu, 2.0);
        }
        let tau_t = p.density * th.specific_heat * p.diameter.powi(2) / (6.0 * nu * k);
        let exact = 300.0 + 600.0 * (-hit.time / tau_t).exp();
        let got = hit.temperature.unwrap();
        assert!((got - exact).abs() < 1e-7 * exact, "{law:?}: {got} vs {exact}");
    }
    // Without a thermal model the temperature is not tracked.
    let r = track(&field, &walls, p, &[start], params(1.0, 1.0)).unwrap();
    assert_eq!(r.impacts[0].temperature, None);
}

/// Sampled trajectories follow the exact Stokes relaxation and end at the impact.
#[test]
fn sampled_trajectories_follow_the_exact_solution() {
    let u = 10.0;
    let field = UniformFlow { state: gas([u, 0.0]), gamma: 1.4, r_gas: 287.05 };
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let tau = p.density * p.diameter * p.diameter / (18.0 * MU);
    let walls = vec![Wall { a: [0.05, -1.0], b: [0.05, 1.0], tag: "target".into() }];
    let starts: Vec<_> = (0..10)
        .map(|i| ParticleStart { position: [0.0, 0.01 * i as f64], velocity: [0.0; 2], temperature: 300.0 })
        .collect();
    let mut prm = params::<2>(1.0, 1.0);
    prm.trajectories = Some(TrajectorySampling { every: 4, interval: tau / 2.0 });
    let r = track(&field, &walls, p, &starts, prm).unwrap();
    assert_eq!(r.trajectories.iter().map(|t| t.particle).collect::<Vec<_>>(), vec![0, 4, 8]);
    for tr in &r.trajectories {
        assert!(tr.times.len() > 5);
        for (j, t) in tr.times.iter().enumerate() {
            let e = (-t / tau).exp();
            let (x, v) = (u * (t - tau * (1.0 - e)), u * (1.0 - e));
            let s = &tr.states[4 * j..4 * j + 4];
            assert!((s[0] - x).abs() < 1e-8 && (s[2] - v).abs() < 1e-6 * u, "t = {t}: {s:?} vs {x}, {v}");
        }
        let last = *tr.times.last().unwrap();
        let hit = r.impacts.iter().find(|h| h.particle == tr.particle).unwrap();
        assert!((last - hit.time).abs() < 1e-9 * hit.time, "ends at the impact");
    }
    let csv = trajectories_csv(4, &r.trajectories);
    assert!(csv.starts_with("particle,t,x0,x1,v0,v1\n"));
    assert_eq!(csv.lines().count(), 1 + r.trajectories.iter().map(|t| t.times.len()).sum::<usize>());
}

#[test]
fn invalid_input_is_an_error_naming_the_field() {
    let field = UniformFlow { state: gas([1.0, 0.0]), gamma: 1.4, r_gas: 287.05 };
    let walls: Vec<Wall> = vec![];
    let s = [ParticleStart { position: [0.0; 2], velocity: [0.0; 2], temperature: 300.0 }];
    let good = ParticleProps { diameter: 1e-6, density: 3950.0 };
    let field_of = |e: TrackerError| match e {
        TrackerError::InvalidParameter { field, .. } => field,
        other => panic!("{other}"),
    };
    let bad = ParticleProps { diameter: -1e-6, ..good };
    assert_eq!(field_of(track(&field, &walls, bad, &s, params(1.0, 1.0)).unwrap_err()), "particle.diameter");
    assert_eq!(field_of(track(&field, &walls, good, &s, params(f64::NAN, 1.0)).unwrap_err()), "t_max");
    let mut prm = params::<2>(1.0, 1.0);
    prm.domain_upper = [1.0, -2.0];
    assert_eq!(field_of(track(&field, &walls, good, &s, prm).unwrap_err()), "domain_upper");
    let mut prm = params::<2>(1.0, 1.0);
    prm.thermal = Some(ThermalModel { law: HeatModel::RanzMarshall, prandtl: 0.71, specific_heat: 0.0 });
    assert_eq!(field_of(track(&field, &walls, good, &s, prm).unwrap_err()), "thermal.specific_heat");
    let mut prm = params::<2>(1.0, 1.0);
    prm.trajectories = Some(TrajectorySampling { every: 0, interval: 1.0 });
    assert_eq!(field_of(track(&field, &walls, good, &s, prm).unwrap_err()), "trajectories.every");
    // A start point outside the field names the particle.
    let stag = AxisymmetricStagnationFlow { base: gas([0.0; 3]), strain_rate: 1.0, gamma: 1.4, r_gas: 287.05 };
    let e = at_gas_state(&stag, &[[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]).unwrap_err();
    assert!(matches!(e, TrackerError::OutsideField { index: 1, .. }), "{e}");
}
