//! Runge–Kutta tests: observed order, stability intervals, adaptive control,
//! the low-storage execution path, hooks and error reporting.

use kinspray::ode::{AdaptiveParams, ButcherTableau, ExplicitRungeKutta, FnSystem, LowStorageRk, OdeError, OdeSystem};
use kinspray_verification::drivers::{RkMethod, TestProblem, rk_stability_interval};

#[test]
fn stability_intervals_match_published_values() {
    // |R(-x)| <= 1 on [0, r]. Forward Euler and any 2-stage order-2 method: 2;
    // s = p = 3: 2.5127; s = p = 4: 2.7853 (Hairer & Wanner, Solving ODEs II,
    // §IV.2, Fig. 2.1); DOPRI5: 3.3066 (ibid., Fig. 2.2 / Table IV.2). BS3 uses
    // three stages for its third-order solution, so its R is that of s = p = 3.
    let published = [
        (RkMethod::ForwardEuler, 2.0),
        (RkMethod::Ssprk22, 2.0),
        (RkMethod::Ssprk33, 2.5127),
        (RkMethod::BogackiShampine32, 2.5127),
        (RkMethod::Rk4, 2.7853),
        (RkMethod::DormandPrince54, 3.3066),
    ];
    for (m, r) in published {
        let (poly, stepping) = rk_stability_interval(m);
        assert!((poly - r).abs() < 1e-4, "{}: {poly} vs {r}", m.name());
        assert!((stepping - poly).abs() < 1e-6, "{}: stepping {stepping} vs polynomial {poly}", m.name());
    }
    // No verified published value at hand: the stability polynomial and the
    // method's own execution path must agree (independent computations).
    for (m, approx) in [(RkMethod::Ssprk104, 13.917), (RkMethod::CarpenterKennedy45, 4.6568)] {
        let (poly, stepping) = rk_stability_interval(m);
        assert!((stepping - poly).abs() < 1e-6, "{}: {stepping} vs {poly}", m.name());
        assert!((poly - approx).abs() < 1e-3, "{}: {poly}", m.name());
    }
}

#[test]
fn low_storage_path_equals_its_tableau() {
    let prob = TestProblem::Kepler(0.3);
    let mut y_ls = prob.exact(0.0);
    let mut y_bt = y_ls.clone();
    let mut sys = FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy));
    let mut ls = LowStorageRk::carpenter_kennedy_rk45(4);
    ls.integrate(&mut sys, &mut y_ls, 0.0, 1.0, 0.05, None).unwrap();
    let mut bt = ExplicitRungeKutta::new(ls.to_tableau(), 4);
    bt.integrate(&mut sys, &mut y_bt, 0.0, 1.0, 0.05, None).unwrap();
    for (a, b) in y_ls.iter().zip(&y_bt) {
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");
    }
    assert!(ls.to_tableau().order_condition_residual(&ls.to_tableau().b, 4) < 1e-12);
    assert_eq!(ls.stats().rhs_evaluations, 5 * 20);
}

#[test]
fn adaptive_dormand_prince_counts_are_pinned_and_error_tracks_tolerance() {
    // Kepler e = 0.5 over one period, atol = rtol = 1e-8, PI controller
    // (0.7, 0.4), safety 0.9: a regression pin of the controller's behaviour.
    let prob = TestProblem::Kepler(0.5);
    let (t0, t1) = prob.interval();
    let mut y = prob.exact(t0);
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), 4);
    let params = AdaptiveParams { atol: 1e-8, rtol: 1e-8, ..Default::default() };
    let stats = rk
        .integrate_adaptive(
            &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)),
            &mut y,
            t0,
            t1,
            &params,
            None,
        )
        .unwrap();
    let err = y.iter().zip(prob.exact(t1)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(err < 1e-6 && err > 1e-10, "global error {err:e}");
    assert_eq!((stats.steps, stats.rejected, stats.rhs_evaluations), PINNED_DP54, "{stats:?}");
    // Tighter tolerance: fewer rejections per step is not guaranteed, but more steps and a smaller error are.
    let mut y2 = prob.exact(t0);
    let tight = AdaptiveParams { atol: 1e-11, rtol: 1e-11, ..Default::default() };
    let s2 = rk
        .integrate_adaptive(
            &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)),
            &mut y2,
            t0,
            t1,
            &tight,
            None,
        )
        .unwrap();
    let err2 = y2.iter().zip(prob.exact(t1)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(s2.steps > stats.steps && err2 < err / 100.0, "{s2:?} {err2:e}");
}

/// 1 (f at t0) + 1 (starting-step probe) + 6 per step (FSAL reuses the 7th stage).
const PINNED_DP54: (u64, u64, u64) = (86, 0, 518);

#[test]
fn stage_hook_sees_every_stage_and_can_limit() {
    let mut calls = 0;
    let mut hook = |_t: f64, y: &mut [f64]| {
        calls += 1;
        y[0] = y[0].max(0.0); // a positivity limiter
    };
    let mut y = [1.0];
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), 1);
    // y' = -10: unlimited, y would go negative within the interval.
    rk.integrate(
        &mut FnSystem(|_t, _y: &[f64], dy: &mut [f64]| dy[0] = -10.0),
        &mut y,
        0.0,
        1.0,
        0.05,
        Some(&mut hook),
    )
    .unwrap();
    assert_eq!(y[0], 0.0);
    assert_eq!(calls, 20 * 3, "2 inner stages + 1 step result per step");
}

#[derive(Debug, thiserror::Error)]
#[error("boom at {0}")]
struct Boom(f64);

struct Failing;
impl OdeSystem for Failing {
    type Error = Boom;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Boom> {
        if t > 0.5 {
            return Err(Boom(t));
        }
        dy[0] = y[0];
        Ok(())
    }
}

#[test]
fn failures_are_errors_with_time_not_panics() {
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::rk4(), 1);
    let err = rk.integrate(&mut Failing, &mut [1.0], 0.0, 1.0, 0.1, None).unwrap_err();
    assert!(matches!(err, OdeError::Rhs { time, .. } if time > 0.5 && time < 0.7), "{err}");
    let err = rk.integrate(&mut Failing, &mut [1.0], 0.0, 1.0, -0.1, None).unwrap_err();
    assert!(matches!(err, OdeError::InvalidParameter { field: "dt", .. }));
    // Blow-up to infinity is reported as a non-finite state.
    let mut sys = FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy[0] = y[0] * y[0] * 1e300);
    let err = rk.integrate(&mut sys, &mut [1.0], 0.0, 1.0, 0.5, None).unwrap_err();
    assert!(matches!(err, OdeError::NonFinite { .. }), "{err}");
    // Adaptive without an embedded pair is refused.
    let err = rk.integrate_adaptive(&mut sys, &mut [1.0], 0.0, 1.0, &AdaptiveParams::default(), None).unwrap_err();
    assert!(matches!(err, OdeError::InvalidParameter { field: "tableau", .. }));
}

/// y' = −y whose stage limiter refuses a negative state: an SSP RK3 stage
/// y(1 − h) is negative for h > 1, so a Courant number of 1.5 (on a stable
/// step of 1) fails and 0.75 does not.
struct RefusesNegative;

impl OdeSystem for RefusesNegative {
    type Error = std::io::Error;
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), std::io::Error> {
        dy[0] = -y[0];
        Ok(())
    }
    fn limit(&mut self, t: f64, y: &mut [f64]) -> Result<(), std::io::Error> {
        if y[0] < 0.0 { Err(std::io::Error::other(format!("negative state {} at t = {t}", y[0]))) } else { Ok(()) }
    }
    fn limits(&self) -> bool {
        true
    }
    fn stable_step(&self, _t: f64, _y: &[f64]) -> Result<f64, std::io::Error> {
        Ok(1.0)
    }
}

/// `TimeStep::CourantRetry` redoes a failed step at half the size and counts
/// it as rejected; each step starts again from the Courant estimate; with no
/// failure it is the plain Courant driver bit for bit; zero halvings fail as
/// the plain driver does; too many halvings is an error naming the field.
#[test]
fn courant_retry_halves_failed_steps() {
    use kinspray::ode::{MAX_STEP_HALVINGS, TimeIntegrator, TimeStep};
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), 1);
    let mut y = [1.0];
    let stats =
        rk.advance(&mut RefusesNegative, &mut y, 0.0, 3.0, TimeStep::CourantRetry { courant: 1.5, halvings: 3 });
    let stats = stats.unwrap();
    // Steps of 1.5 fail and are redone at 0.75 from 0, 0.75 and 1.5; the last, 0.75 long, passes.
    assert_eq!((stats.steps, stats.rejected), (4, 3), "{stats:?}");
    let mut fixed = [1.0];
    rk.advance(&mut RefusesNegative, &mut fixed, 0.0, 3.0, TimeStep::Fixed(0.75)).unwrap();
    assert_eq!(y, fixed);
    assert!(matches!(
        rk.advance(&mut RefusesNegative, &mut [1.0], 0.0, 3.0, TimeStep::Courant(1.5)),
        Err(OdeError::Limiter { .. })
    ));
    assert!(matches!(
        rk.advance(&mut RefusesNegative, &mut [1.0], 0.0, 3.0, TimeStep::CourantRetry { courant: 1.5, halvings: 0 }),
        Err(OdeError::Limiter { .. })
    ));
    let (mut a, mut b) = ([1.0], [1.0]);
    let sa = rk.advance(&mut RefusesNegative, &mut a, 0.0, 3.0, TimeStep::Courant(0.5)).unwrap();
    let sb = rk.advance(&mut RefusesNegative, &mut b, 0.0, 3.0, TimeStep::CourantRetry { courant: 0.5, halvings: 5 });
    assert_eq!((a, sa), (b, sb.unwrap()));
    let too_many = TimeStep::CourantRetry { courant: 0.5, halvings: MAX_STEP_HALVINGS + 1 };
    match rk.advance(&mut RefusesNegative, &mut [1.0], 0.0, 3.0, too_many) {
        Err(OdeError::InvalidParameter { field, .. }) => assert_eq!(field, "halvings"),
        other => panic!("{other:?}"),
    }
    // Growth past the limit is not a state the system refused: no retry.
    struct Grows;
    impl OdeSystem for Grows {
        type Error = std::io::Error;
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), std::io::Error> {
            dy[0] = 10.0 * y[0];
            Ok(())
        }
        fn stable_step(&self, _t: f64, _y: &[f64]) -> Result<f64, std::io::Error> {
            Ok(0.1)
        }
    }
    let mut rk1 = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), 1);
    rk1.set_growth_limit(Some(2.0)).unwrap();
    let r = rk1.advance(&mut Grows, &mut [1.0], 0.0, 1.0, TimeStep::CourantRetry { courant: 0.5, halvings: 5 });
    // R(0.5) = 1.6458 per step of 0.05: past 2 at the second step's end, t = 0.1, not after halvings.
    match r {
        Err(OdeError::Diverged { time, .. }) => assert!((time - 0.1).abs() < 1e-12, "{time}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(rk1.stats().rejected, 0);
}

/// y' = −y whose right-hand side is NaN for a negative state: a step that
/// goes non-finite is redone, also by the low-storage scheme (whose register
/// must not carry the NaN into the redo), counting the redone steps once and
/// every evaluation; the integrator's own counters agree with `advance`'s.
#[test]
fn courant_retry_redoes_non_finite_steps() {
    use kinspray::ode::{TimeIntegrator, TimeStep};
    struct NanBelowZero;
    impl OdeSystem for NanBelowZero {
        type Error = std::io::Error;
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), std::io::Error> {
            dy[0] = if y[0] < 0.0 { f64::NAN } else { -y[0] };
            Ok(())
        }
        fn stable_step(&self, _t: f64, _y: &[f64]) -> Result<f64, std::io::Error> {
            Ok(1.0)
        }
    }
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(1);
    // Far beyond the stability interval (about 4): a plain Courant run turns non-finite.
    assert!(matches!(
        rk.advance(&mut NanBelowZero, &mut [1.0], 0.0, 8.0, TimeStep::Courant(8.0)),
        Err(OdeError::NonFinite { .. })
    ));
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(1);
    let mut y = [1.0];
    let stats = rk.advance(&mut NanBelowZero, &mut y, 0.0, 8.0, TimeStep::CourantRetry { courant: 8.0, halvings: 6 });
    let stats = stats.unwrap();
    assert!(stats.rejected > 0 && y[0].is_finite() && y[0] >= 0.0, "{stats:?}, y = {y:?}");
    assert!((y[0] - (-8.0f64).exp()).abs() < 1e-2, "y = {}", y[0]);
    // Every attempt, accepted or redone, evaluated all five stages (the NaN shows only in the result).
    assert_eq!(stats.rhs_evaluations, 5 * (stats.steps + stats.rejected), "{stats:?}");
    assert_eq!(rk.stats(), stats, "the integrator's counters since construction");
}

/// A large system of decoupled nonlinear oscillators that may ask for
/// parallel stage updates.
struct Many {
    parallel: bool,
}
impl OdeSystem for Many {
    type Error = std::convert::Infallible;
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
        for (i, (d, v)) in dy.chunks_exact_mut(2).zip(y.chunks_exact(2)).enumerate() {
            let w = 1.0 + 1e-5 * i as f64;
            d[0] = v[1];
            d[1] = -w * w * v[0].sin();
        }
        Ok(())
    }
    fn parallel(&self) -> bool {
        self.parallel
    }
}

/// The Runge–Kutta drivers' fused stage updates (issue #12, item 2) run in
/// parallel chunks when the system asks for it on a pool of two threads,
/// and give bitwise what one thread and the serial updates give, for the
/// classical, the adaptive and the low-storage drivers (a state of 2^17 + 6
/// values, above the parallel threshold and with a short last chunk).
#[test]
fn parallel_stage_updates_are_bitwise_the_serial_ones() {
    let n = (1 << 17) + 6;
    let y0: Vec<f64> = (0..n).map(|i| 1e-3 * (i % 1000) as f64).collect();
    let run = |threads: usize, parallel: bool| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut sys = Many { parallel };
            let mut a = y0.clone();
            ExplicitRungeKutta::new(ButcherTableau::rk4(), n)
                .integrate(&mut sys, &mut a, 0.0, 0.5, 0.05, None)
                .unwrap();
            let mut b = y0.clone();
            let params = AdaptiveParams { atol: 1e-8, rtol: 1e-8, ..Default::default() };
            ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), n)
                .integrate_adaptive(&mut sys, &mut b, 0.0, 0.5, &params, None)
                .unwrap();
            let mut c = y0.clone();
            LowStorageRk::carpenter_kennedy_rk45(n).integrate(&mut sys, &mut c, 0.0, 0.5, 0.05, None).unwrap();
            [a, b, c].map(|v| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
        })
    };
    let serial = run(1, false);
    assert_eq!(run(2, true), serial);
    assert_eq!(run(2, false), serial);
}
