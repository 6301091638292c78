//! Time integrators where the parts meet (issue #11): states of another size
//! and non-positive steps are errors (the first panicked, the second
//! integrated backwards), and an unstable run stops long before overflow.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, WeakForm};
use kinspray::equations::LinearAdvection;
use kinspray::mesh::CartesianMesh;
use kinspray::ode::{
    AbmParams, AdamsBashforthMoulton, AdamsBatch, BatchSystem, ButcherTableau, ExplicitRungeKutta, ExponentialRk2,
    FnSystem, LowStorageRk, OdeError, RelaxationSystem, StepControl,
};
use kinspray::riemann::Upwind;

struct Decay;
impl RelaxationSystem for Decay {
    type Error = std::convert::Infallible;
    fn split(&mut self, _t: f64, _y: &[f64], rates: &mut [f64], rest: &mut [f64]) -> Result<(), Self::Error> {
        rates.fill(1.0);
        rest.fill(0.0);
        Ok(())
    }
}

struct Pair;
impl BatchSystem for Pair {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[0] = y[1];
        dy[1] = -y[0];
        Ok(())
    }
}

#[test]
fn integrators_check_sizes_and_steps() {
    let mut sys = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy.copy_from_slice(y));
    let size = |e: OdeError| matches!(e, OdeError::InvalidParameter { field: "y", .. });
    let step = |e: OdeError| matches!(e, OdeError::InvalidParameter { field: "h", .. });
    // An integrator sized for another system panicked in copy_from_slice.
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 3);
    assert!(size(rk.step(&mut sys, 0.0, &mut [1.0; 5], 0.1, None).unwrap_err()));
    assert!(size(rk.integrate(&mut sys, &mut [1.0; 5], 0.0, 1.0, 0.1, None).unwrap_err()));
    let mut dp = ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), 3);
    assert!(size(dp.integrate_adaptive(&mut sys, &mut [1.0; 2], 0.0, 1.0, &Default::default(), None).unwrap_err()));
    let mut ls = LowStorageRk::carpenter_kennedy_rk45(3);
    assert!(size(ls.step(&mut sys, 0.0, &mut [1.0; 2], 0.1, None).unwrap_err()));
    let mut etd = ExponentialRk2::new(3);
    assert!(size(etd.step(&mut Decay, 0.0, &mut [1.0; 4], 0.1).unwrap_err()));
    let mut abm = AdamsBashforthMoulton::new(3, AbmParams::default()).unwrap();
    assert!(size(abm.integrate(&mut sys, 0.0, &mut [1.0; 2], 1.0, None).unwrap_err()));
    let mut batch = AdamsBatch::new(3, AbmParams::default(), vec![0.0], vec![1.0; 3]).unwrap();
    assert!(size(batch.integrate(&Pair, 1.0).unwrap_err()));
    // step(h < 0) integrated backwards silently.
    let mut y = [1.0; 3];
    for h in [-0.1, 0.0, f64::NAN, f64::INFINITY] {
        assert!(step(rk.step(&mut sys, 0.0, &mut y, h, None).unwrap_err()), "{h}");
        assert!(step(ls.step(&mut sys, 0.0, &mut y, h, None).unwrap_err()), "{h}");
        assert!(step(etd.step(&mut Decay, 0.0, &mut y, h).unwrap_err()), "{h}");
    }
    assert_eq!(y, [1.0; 3], "nothing integrated");
    let bad_h0 = kinspray::ode::AdaptiveParams { initial_step: Some(-1e-3), ..Default::default() };
    assert!(dp.integrate_adaptive(&mut sys, &mut [1.0; 3], 0.0, 1.0, &bad_h0, None).is_err());
}

/// Linear advection at 10 x the CFL limit grew to 1e304 before the first
/// error; now the growth limit stops it, and a genuine growth passes.
#[test]
fn an_unstable_run_stops_before_overflow() {
    let mesh = CartesianMesh::<1>::new([0.0], [1.0], [16], [true]).build().unwrap();
    let params = DgParams { degree: 3, ..Default::default() };
    let mut dg =
        Dg::new(&mesh, LinearAdvection::new([1.0]), Upwind, WeakForm, BoundaryConditions::new(), params).unwrap();
    let u0 = dg.project(|x| [(2.0 * std::f64::consts::PI * x[0]).sin()]);
    let dt = 10.0 * dg.max_dt(&u0, 0.0, 1.0).unwrap();
    let mut y = u0.as_flattened().to_vec();
    let err = LowStorageRk::carpenter_kennedy_rk45(y.len())
        .integrate(&mut dg, &mut y, 0.0, 1000.0 * dt, dt, None)
        .unwrap_err();
    let OdeError::Diverged { norm, initial, .. } = err else { panic!("{err}") };
    assert!(norm > 1e10 * initial && norm < 1e30, "{norm:e}");
    assert!(err.to_string().contains("stability limit"), "{err}");
    // The same bound lets dy/dt = y grow by e^20 = 4.9e8.
    let mut grow = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy.copy_from_slice(y));
    let mut y = [1.0];
    ExplicitRungeKutta::new(ButcherTableau::rk4(), 1).integrate(&mut grow, &mut y, 0.0, 20.0, 0.01, None).unwrap();
    assert!((y[0] / 20f64.exp() - 1.0).abs() < 1e-6);
    // And can be turned off.
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 1);
    for bad in [0.5, 1.0, f64::NAN, f64::INFINITY, -10.0] {
        assert!(
            matches!(rk.set_growth_limit(Some(bad)), Err(OdeError::InvalidParameter { field: "growth_limit", .. })),
            "{bad}"
        );
    }
    rk.set_growth_limit(Some(10.0)).unwrap();
    assert!(matches!(rk.integrate(&mut grow, &mut [1.0], 0.0, 20.0, 0.01, None), Err(OdeError::Diverged { .. })));
    rk.set_growth_limit(None).unwrap();
    assert!(rk.integrate(&mut grow, &mut [1.0], 0.0, 20.0, 0.01, None).is_ok());
}

/// A system whose solution is exactly linear has a zero error estimate, so
/// adaptive steps grow without bound; `OdeSystem::max_step` caps them.
#[test]
fn the_system_step_limit_caps_adaptive_steps() {
    struct Drift {
        cap: f64,
    }
    impl kinspray::ode::OdeSystem for Drift {
        type Error = std::convert::Infallible;
        fn rhs(&mut self, _t: f64, _y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
            dy[0] = 1.0;
            Ok(())
        }
        fn max_step(&self, _t: f64, _y: &[f64]) -> f64 {
            self.cap
        }
    }
    let run = |cap: f64| {
        let mut abm = AdamsBashforthMoulton::new(1, AbmParams::adaptive(1e-8, 1e-8)).unwrap();
        let mut y = [0.0];
        abm.integrate(&mut Drift { cap }, 0.0, &mut y, 10.0, None).unwrap();
        assert!((y[0] - 10.0).abs() < 1e-12);
        abm.stats().steps
    };
    let (free, capped) = (run(f64::INFINITY), run(0.1));
    for cap in [0.0, -0.1, f64::NAN] {
        let mut abm = AdamsBashforthMoulton::new(1, AbmParams::adaptive(1e-8, 1e-8)).unwrap();
        let err = abm.integrate(&mut Drift { cap }, 0.0, &mut [0.0], 10.0, None).unwrap_err();
        assert!(matches!(err, OdeError::InvalidParameter { field: "max_step", .. }), "{cap}: {err}");
    }
    assert!(free < 30, "{free} steps without a cap");
    assert!(capped >= 100, "{capped} steps with the cap 0.1 over [0, 10]");
    // A nonsensical step range is refused.
    let bad = AbmParams {
        control: StepControl::Adaptive { atol: 1e-8, rtol: 1e-8, initial_step: None, max_step: -1.0, min_step: 0.0 },
        ..Default::default()
    };
    assert!(AdamsBashforthMoulton::new(1, bad).is_err());
    assert!(AdamsBashforthMoulton::new(1, AbmParams { event_tol: f64::NAN, ..Default::default() }).is_err());
}

/// Three crossings in one step: event 2 at t = 0.5 − 3e-12, event 1 at
/// 0.5 − 1e-13, event 0 at 0.5 (tolerance 1e-12). Event 2 is earliest by more
/// than twice the tolerance, so it wins; without it, events 0 and 1 are
/// simultaneous and the lower index, 0, wins although 1 is located first.
#[test]
fn simultaneous_events_go_to_the_lowest_index() {
    struct Three {
        with_early: bool,
    }
    impl kinspray::ode::EventFunction for Three {
        fn len(&self) -> usize {
            3
        }
        fn eval(&self, _t: f64, y: &[f64], g: &mut [f64]) {
            g[0] = 0.5 - y[0];
            g[1] = 0.5 - 1e-13 - y[0];
            g[2] = if self.with_early { 0.5 - 3e-12 - y[0] } else { 1.0 };
        }
    }
    for (with_early, winner) in [(true, 2), (false, 0)] {
        let mut abm = AdamsBashforthMoulton::new(1, AbmParams::default()).unwrap();
        let mut y = [0.0];
        let mut sys = FnSystem(|_t, _y: &[f64], dy: &mut [f64]| dy[0] = 1.0);
        let out = abm.integrate(&mut sys, 0.0, &mut y, 1.0, Some(&mut Three { with_early })).unwrap();
        let kinspray::ode::AbmOutcome::Event(hit) = out else { panic!("{out:?}") };
        assert_eq!(hit.index, winner, "with_early = {with_early}: {hit:?}");
    }
}
