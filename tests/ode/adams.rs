//! Adams–Bashforth–Moulton tests (issue #4): orders of every order and mode,
//! stability intervals, adaptive step pins, dense output, events, stiffness,
//! batches and thread-count independence.

use kinspray::ode::stability::{AdamsScheme, adams_real_stability_interval};
use kinspray::ode::{
    AbmMode, AbmOutcome, AbmParams, AdamsBashforthMoulton, AdamsBatch, BatchOutcome, BatchSystem, EventAction,
    EventFunction, ExponentialRk2, FnSystem, OdeError, RelaxationSystem, StepControl, StiffnessPolicy,
};
use kinspray_verification::drivers::{TestProblem, adams_stepping_stability};

#[test]
fn stability_intervals_match_published_values() {
    // Hairer & Wanner, Solving ODEs II, §V.1, Table 1.1 (AB: 2, 1, 6/11, 3/10,
    // 90/551; AM order 3..5: 6, 3, 90/49) and the ABM4 PECE value ≈ 1.28
    // (issue #4; Hairer-Norsett-Wanner I, §III.7, Fig. 7.3).
    let cases = [
        (AdamsScheme::Bashforth, 1, 2.0),
        (AdamsScheme::Bashforth, 2, 1.0),
        (AdamsScheme::Bashforth, 3, 6.0 / 11.0),
        (AdamsScheme::Bashforth, 4, 0.3),
        (AdamsScheme::Bashforth, 5, 90.0 / 551.0),
        (AdamsScheme::Moulton, 3, 6.0),
        (AdamsScheme::Moulton, 4, 3.0),
        (AdamsScheme::Moulton, 5, 90.0 / 49.0),
        (AdamsScheme::PredictorCorrector(AbmMode::Pece), 4, 1.28),
    ];
    for (scheme, k, published) in cases {
        let r = adams_real_stability_interval(k, scheme);
        assert!((r - published).abs() < 0.005 * published, "{scheme:?} k={k}: {r} vs {published}");
    }
    // Independently: step the integrator itself on y' = -x y with h = 1.
    for k in [2, 4] {
        for mode in [AbmMode::Explicit, AbmMode::Pece, AbmMode::Pec] {
            let scheme =
                if mode == AbmMode::Explicit { AdamsScheme::Bashforth } else { AdamsScheme::PredictorCorrector(mode) };
            let (matrix, stepping) = (adams_real_stability_interval(k, scheme), adams_stepping_stability(k, mode));
            assert!((matrix - stepping).abs() < 0.01 * matrix, "k={k} {mode:?}: matrix {matrix}, stepping {stepping}");
        }
    }
}

fn kepler_adaptive(tol: f64) -> (AbmParams, TestProblem) {
    let p = AbmParams { order: 4, mode: AbmMode::Pece, control: StepControl::adaptive(tol, tol), ..Default::default() };
    (p, TestProblem::Kepler(0.5))
}

/// Adams controls the error per step of the propagated solution (as
/// Shampine & Gordon's DE/STEP), so the global error is about steps × tol ×
/// the problem's error growth; what a user can rely on is tolerance
/// proportionality: err ∝ tol^(k/(k+1)).
#[test]
fn adaptive_abm4_counts_are_pinned_and_error_tracks_tolerance() {
    let mut errs = vec![];
    for (tol, pinned) in [(1e-6, PIN_6), (1e-9, PIN_9)] {
        let (p, prob) = kepler_adaptive(tol);
        let (t0, t1) = prob.interval();
        let mut y = prob.exact(t0);
        let mut abm = AdamsBashforthMoulton::new(4, p).unwrap();
        let out = abm
            .integrate(&mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)), t0, &mut y, t1, None)
            .unwrap();
        assert_eq!(out, AbmOutcome::Reached);
        let err = y.iter().zip(prob.exact(t1)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        errs.push(err);
        let s = abm.stats();
        assert_eq!((s.steps, s.rejected, s.rhs_evaluations, s.startup_steps), pinned, "{s:?}");
    }
    let slope = (errs[1] / errs[0]).ln() / (1e-3f64).ln();
    assert!((0.7..=1.0).contains(&slope), "tolerance proportionality {slope}: {errs:?}");
    // On the smooth scalar problem the global error stays within 50 tol.
    let prob = TestProblem::ExpSin;
    for tol in [1e-6, 1e-9] {
        let mut y = prob.exact(0.0);
        let mut abm = AdamsBashforthMoulton::new(1, kepler_adaptive(tol).0).unwrap();
        abm.integrate(&mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)), 0.0, &mut y, 2.0, None)
            .unwrap();
        assert!((y[0] - prob.exact(2.0)[0]).abs() < 50.0 * tol);
    }
}

/// (accepted, rejected, RHS evaluations, start-up steps): a regression pin.
const PIN_6: (u64, u64, u64, u64) = (83, 7, 187, 3);
const PIN_9: (u64, u64, u64, u64) = (336, 5, 691, 3);

#[test]
fn dense_output_has_the_method_order() {
    // Error of the dense output at the middle of the last step, k = 4, fixed steps.
    let prob = TestProblem::Kepler(0.3);
    let mut errs = vec![];
    let hs = [0.01, 0.005, 0.0025];
    for &h in &hs {
        let mut y = prob.exact(0.0);
        let mut abm =
            AdamsBashforthMoulton::new(4, kinspray_verification::drivers::fixed(4, AbmMode::Pece, h)).unwrap();
        abm.integrate(&mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)), 0.0, &mut y, 1.0, None)
            .unwrap();
        let mut out = vec![0.0; 4];
        let tm = 1.0 - 0.5 * h;
        abm.dense(tm, &y, &mut out);
        errs.push(out.iter().zip(prob.exact(tm)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())));
    }
    let order = kinspray::verify::least_squares_order(&hs, &errs);
    assert!(order > 3.8, "dense output order {order}: {errs:?}");
}

/// A ball thrown upwards, y'' = -g: the event y = 0 at t = 2 v0 / g.
struct Ground;
impl EventFunction for Ground {
    fn len(&self) -> usize {
        2
    }
    fn eval(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0]; // height
        g[1] = y[1]; // vertical velocity: apex (continue)
    }
    fn action(&self, i: usize) -> EventAction {
        if i == 0 { EventAction::Stop } else { EventAction::Continue }
    }
}

#[test]
fn events_are_located_to_tolerance() {
    let (g, v0): (f64, f64) = (9.80665, 12.0); // standard gravity (CGPM 1901), m/s^2
    let mut y = [0.0, v0];
    let (p, _) = kepler_adaptive(1e-8);
    let mut abm = AdamsBashforthMoulton::new(2, p).unwrap();
    // Start slightly above ground so the start is not itself a crossing.
    y[0] = 1e-9;
    let t_hit = (v0 + (v0 * v0 + 2.0 * g * 1e-9).sqrt()) / g;
    let out = abm
        .integrate(
            &mut FnSystem(|_t, y: &[f64], dy: &mut [f64]| {
                dy[0] = y[1];
                dy[1] = -g;
            }),
            0.0,
            &mut y,
            10.0,
            Some(&mut Ground),
        )
        .unwrap();
    match out {
        AbmOutcome::Event(hit) => {
            assert_eq!(hit.index, 0);
            assert!((hit.t - t_hit).abs() < 1e-9, "{} vs {t_hit}", hit.t);
            assert!(hit.y[0].abs() < 1e-8 && (hit.y[1] + v0).abs() < 1e-8, "{:?}", hit.y);
        }
        other => panic!("expected the ground event, got {other:?}"),
    }
    assert_eq!(abm.recorded_events.len(), 1, "the apex is recorded");
    assert!((abm.recorded_events[0].t - v0 / g).abs() < 1e-9);
}

/// Particle-drag relaxation v' = (u(t) - v) / tau towards u = sin t, with
/// tau = 1e-6 h: the exponential integrator stays bounded and accurate at the
/// step h; the Adams integrator at that step reports stiffness.
struct Relax {
    tau: f64,
}
impl RelaxationSystem for Relax {
    type Error = std::convert::Infallible;
    fn split(&mut self, t: f64, _y: &[f64], k: &mut [f64], n: &mut [f64]) -> Result<(), Self::Error> {
        k[0] = 1.0 / self.tau;
        n[0] = t.sin() / self.tau;
        Ok(())
    }
}

#[test]
fn stiff_relaxation_is_bounded_and_accurate_with_the_exponential_remedy() {
    let h = 0.01;
    let tau = 1e-6 * h;
    let mut y = [0.0];
    let mut etd = ExponentialRk2::new(1);
    etd.integrate(&mut Relax { tau }, &mut y, 0.0, 2.0, h).unwrap();
    // Exact: v = sin t - tau cos t + O(tau^2) after the initial layer.
    let exact = 2f64.sin() - tau * 2f64.cos();
    assert!((y[0] - exact).abs() < 1e-6, "{} vs {exact}", y[0]);
    // Second order in h on the non-stiff relaxation tau = 1 (exact solution known).
    let sol = |t: f64, tau: f64| (t.sin() - tau * t.cos() + tau * (-t / tau).exp()) / (1.0 + tau * tau);
    let mut errs = vec![];
    for h in [0.1, 0.05, 0.025] {
        let mut y = [0.0];
        ExponentialRk2::new(1).integrate(&mut Relax { tau: 1.0 }, &mut y, 0.0, 2.0, h).unwrap();
        errs.push((y[0] - sol(2.0, 1.0)).abs());
    }
    let order = kinspray::verify::least_squares_order(&[0.1, 0.05, 0.025], &errs);
    assert!((order - 2.0).abs() < 0.15, "ETD2 order {order}: {errs:?}");
    // The Adams integrator on the same stiff problem: the guard reports it.
    let p = AbmParams { stiffness: StiffnessPolicy::Fail, ..kepler_adaptive(1e-6).0 };
    let mut abm = AdamsBashforthMoulton::new(1, p).unwrap();
    let mut y = [0.0];
    let f = |t: f64, y: &[f64], dy: &mut [f64]| dy[0] = (t.sin() - y[0]) / tau;
    match abm.integrate(&mut FnSystem(f), 0.0, &mut y, 2.0, None) {
        Err(OdeError::Stiff { time, state, limit, .. }) => {
            assert!((0.0..2.0).contains(&time) && state.len() == 1 && limit > 1.0);
        }
        other => panic!("expected a stiffness error, got {other:?}"),
    }
}

struct Oscillators;
impl BatchSystem for Oscillators {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let w = 1.0 + i as f64 * 1e-3;
        dy[0] = y[1];
        dy[1] = -w * w * y[0] - 0.1 * y[1] * y[1] * y[1];
        Ok(())
    }
    fn n_events(&self) -> usize {
        1
    }
    fn events(&self, i: usize, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] + 0.5 + 0.2 * (i % 3) as f64; // "walls" at -0.5, -0.7, -0.9
    }
}

#[test]
fn batches_are_bitwise_independent_of_the_thread_count() {
    let m = 1000;
    let y0: Vec<f64> = (0..m).flat_map(|i| [1.0 + 1e-3 * i as f64, 0.0]).collect();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut b = AdamsBatch::new(2, kepler_adaptive(1e-8).0, vec![0.0; m], y0.clone()).unwrap();
            let stats = b.integrate(&Oscillators, 20.0).unwrap();
            (b.y.clone(), b.t.clone(), b.outcome.clone(), stats)
        })
    };
    let (y1, t1, o1, s1) = run(1);
    let (y2, t2, o2, s2) = run(2);
    assert!(y1.iter().zip(&y2).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert!(t1.iter().zip(&t2).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert_eq!(o1, o2);
    assert_eq!(s1, s2);
    assert!(o1.iter().all(|o| matches!(o, BatchOutcome::Event { index: 0, .. })), "every oscillator reaches its wall");
    // The same system alone gives the same answer as inside the batch.
    let mut single = AdamsBashforthMoulton::new(2, kepler_adaptive(1e-8).0).unwrap();
    let mut y = y0[14..16].to_vec();
    struct Single;
    impl EventFunction for Single {
        fn len(&self) -> usize {
            1
        }
        fn eval(&self, t: f64, y: &[f64], g: &mut [f64]) {
            Oscillators.events(7, t, y, g)
        }
    }
    single
        .integrate(
            &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| Oscillators.rhs(7, t, y, dy).unwrap()),
            0.0,
            &mut y,
            20.0,
            Some(&mut Single),
        )
        .unwrap();
    assert_eq!(y[0].to_bits(), y1[14].to_bits());
}

#[test]
fn invalid_settings_are_errors() {
    let bad = |p: AbmParams| AdamsBashforthMoulton::new(1, p).is_err();
    assert!(bad(AbmParams { order: 0, ..Default::default() }));
    assert!(bad(AbmParams { order: 6, ..Default::default() }));
    assert!(bad(AbmParams { mode: AbmMode::Iterated(0), ..Default::default() }));
    assert!(bad(AbmParams { mode: AbmMode::Explicit, ..Default::default() }));
    assert!(bad(AbmParams { control: StepControl::Fixed { h: -1.0 }, ..Default::default() }));
}

/// A wall segment {y = 0, 0 <= x <= 1}: a ball thrown across y = 0 at x < 0
/// passes (the crossing is rejected, no restart), one thrown onto the
/// segment stops there; upward crossings never count.
struct Segment;
impl EventFunction for Segment {
    fn len(&self) -> usize {
        1
    }
    fn eval(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[1]; // signed distance to the line y = 0
    }
    fn direction(&self, _i: usize) -> i8 {
        -1
    }
    fn accept(&self, _i: usize, _t: f64, y: &[f64]) -> bool {
        (0.0..=1.0).contains(&y[0])
    }
}

#[test]
fn rejected_and_directional_crossings_are_passed_over() {
    let g = 9.80665; // standard gravity (CGPM 1901), m/s^2
    let ballistic = |_t: f64, y: &[f64], dy: &mut [f64]| {
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = 0.0;
        dy[3] = -g;
    };
    // Starts below the line moving up (an upward crossing: ignored), lands beyond the segment.
    let mut y = [-2.0, -0.5, 0.5, 4.0];
    let mut abm = AdamsBashforthMoulton::new(4, kepler_adaptive(1e-10).0).unwrap();
    let out = abm.integrate(&mut FnSystem(ballistic), 0.0, &mut y, 2.0, Some(&mut Segment)).unwrap();
    assert_eq!(out, AbmOutcome::Reached, "x stays below 0 when it comes down: no hit");
    assert_eq!(abm.stats().restarts, 0);
    // Thrown onto the segment: stops at y = 0 with x in [0, 1].
    let mut y = [0.2, 0.5, 0.6, 1.0];
    let mut abm = AdamsBashforthMoulton::new(4, kepler_adaptive(1e-10).0).unwrap();
    match abm.integrate(&mut FnSystem(ballistic), 0.0, &mut y, 2.0, Some(&mut Segment)).unwrap() {
        AbmOutcome::Event(hit) => {
            // y(t) = 0.5 + t - g t^2 / 2 = 0.
            let t_hit = (1.0 + (1.0 + 2.0 * g * 0.5f64).sqrt()) / g;
            assert!((hit.t - t_hit).abs() < 1e-9 && (hit.y[0] - (0.2 + 0.6 * t_hit)).abs() < 1e-9, "{hit:?}");
        }
        other => panic!("expected a hit, got {other:?}"),
    }
}
