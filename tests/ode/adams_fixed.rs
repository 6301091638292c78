//! The fixed-step, block-wise Adams batch (issue #12, item 4): observed order
//! of every order and mode on three resolutions, a pinned reference error,
//! agreement with the variable-coefficient batch, off-grid end times, bitwise
//! independence of block size, thread count and how a run is split, events,
//! failures, the stiffness guard at stiff relaxation, and bad input.

use kinspray::ode::{
    AbmMode, AbmParams, AdamsBatch, AdamsFixedBatch, BatchOutcome, BatchSystem, BlockSystem, EachSystem, LaneFailures,
    OdeError, StepControl, StiffnessPolicy,
};
use proptest::prelude::*;

/// Fixed steps, stiffness guard off.
use kinspray_verification::drivers::fixed as params;

/// Harmonic oscillators $x'' = -\omega_i^2 x$, $\omega_i = 1 + 0.1 i$, in
/// block form; exact $x = \cos \omega t$, $v = -\omega \sin \omega t$.
struct Harmonic;
impl BlockSystem for Harmonic {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, first: usize, _t: f64, y: &[f64], dy: &mut [f64], _f: &mut LaneFailures<'_>) {
        let len = y.len() / 2;
        let (x, v) = y.split_at(len);
        let (dx, dv) = dy.split_at_mut(len);
        for j in 0..len {
            let w = 1.0 + 0.1 * (first + j) as f64;
            dx[j] = v[j];
            dv[j] = -w * w * x[j];
        }
    }
}

fn harmonic_start(m: usize) -> Vec<f64> {
    (0..m).flat_map(|_| [1.0, 0.0]).collect()
}

fn harmonic_error(b: &AdamsFixedBatch) -> f64 {
    let mut e = 0.0f64;
    for i in 0..b.len() {
        let (w, t) = (1.0 + 0.1 * i as f64, b.t()[i]);
        e = e.max((b.y()[2 * i] - (w * t).cos()).abs()).max((b.y()[2 * i + 1] + w * (w * t).sin()).abs());
    }
    e
}

fn run_harmonic(order: usize, mode: AbmMode, steps: usize, t_end: f64) -> f64 {
    let h = 2.0 / steps as f64;
    let mut b = AdamsFixedBatch::new(2, params(order, mode, h), 0.0, harmonic_start(10)).unwrap();
    b.integrate(&Harmonic, t_end).unwrap();
    assert!(b.outcome().iter().all(|o| *o == BatchOutcome::Reached));
    harmonic_error(&b)
}

/// Least-squares slope of log(error) against log(steps), negated.
fn observed_order(steps: &[usize], errs: &[f64]) -> f64 {
    let x: Vec<f64> = steps.iter().map(|&s| (s as f64).ln()).collect();
    let y: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
    let (mx, my) = (x.iter().sum::<f64>() / x.len() as f64, y.iter().sum::<f64>() / y.len() as f64);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    -sxy / sxx
}

/// Every order 1–5 in PECE, and orders 2 and 4 in PEC, P(EC)^2 E and
/// Adams–Bashforth alone, have their theoretical order $k$ within 0.2 on
/// three resolutions (80–320 steps; the end time on the grid, then off it).
/// Order 5 is
/// fitted on 160–640 steps: its error still falls as 4.7 between 80 and 160
/// steps (the start-up's fourth-order Runge–Kutta steps have local error
/// $O(h^5)$ with a large $h^6$ term; the variable-step batch with its
/// Dormand–Prince start-up shows 5.1 there).
#[test]
fn every_order_and_mode_has_its_observed_order() {
    let mut cases: Vec<(usize, AbmMode)> = (1..=5).map(|k| (k, AbmMode::Pece)).collect();
    for k in [2, 4] {
        cases.extend([(k, AbmMode::Pec), (k, AbmMode::Iterated(2)), (k, AbmMode::Explicit)]);
    }
    for (k, mode) in cases {
        let steps: &[usize] = if k == 5 { &[160, 320, 640] } else { &[80, 160, 320] };
        for t_end in [2.0, 2.0 + 0.37 * 2.0 / 640.0] {
            let errs: Vec<f64> = steps.iter().map(|&s| run_harmonic(k, mode, s, t_end)).collect();
            let p = observed_order(steps, &errs);
            assert!((p - k as f64).abs() < 0.2, "order {k} {mode}, t_end {t_end}: observed {p:.3}, errors {errs:?}");
        }
    }
}

/// ABM4 PECE on the oscillators, 80 steps over [0, 2]: the error, pinned
/// (relative 1e-6, round-off differences only); a change is a numerical change.
#[test]
fn abm4_pece_reference_error_is_pinned() {
    const PINNED: f64 = 8.771986099720408e-7;
    let e = run_harmonic(4, AbmMode::Pece, 80, 2.0);
    assert!((e - PINNED).abs() <= 1e-6 * PINNED, "error {e:e}, pinned {PINNED:e}");
}

/// A scalar (one system per call) version of [`Harmonic`], for the
/// variable-coefficient batch and the per-system adapter.
struct HarmonicEach;
impl BatchSystem for HarmonicEach {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, i: usize, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let w = 1.0 + 0.1 * i as f64;
        dy[0] = y[1];
        dy[1] = -w * w * y[0];
        Ok(())
    }
}

/// With equal steps the constant weights are the variable-coefficient
/// integrator's, so the two batches differ only by their start-up (Runge–Kutta
/// 4 here, Dormand–Prince 5 there): by less than a tenth of the error.
#[test]
fn agrees_with_the_variable_coefficient_batch() {
    for k in [2, 3, 4] {
        let h = 2.0 / 160.0;
        let mut fixed = AdamsFixedBatch::new(2, params(k, AbmMode::Pece, h), 0.0, harmonic_start(10)).unwrap();
        fixed.integrate(&Harmonic, 2.0).unwrap();
        let mut var = AdamsBatch::new(2, params(k, AbmMode::Pece, h), vec![0.0; 10], harmonic_start(10)).unwrap();
        var.integrate(&HarmonicEach, 2.0).unwrap();
        let diff = fixed.y().iter().zip(&var.y).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let err = harmonic_error(&fixed);
        assert!(diff < 0.1 * err, "order {k}: batches differ by {diff:e}, error {err:e}");
    }
}

/// The per-system adapter runs the same arithmetic lane by lane: bitwise
/// the block system's results.
#[test]
fn the_per_system_adapter_gives_the_block_results() {
    let p = params(4, AbmMode::Pece, 0.01);
    let mut a = AdamsFixedBatch::new(2, p, 0.0, harmonic_start(300)).unwrap();
    let mut b = AdamsFixedBatch::new(2, p, 0.0, harmonic_start(300)).unwrap();
    let sa = a.integrate(&Harmonic, 1.234).unwrap();
    let sb = b.integrate(&EachSystem::new(&HarmonicEach).unwrap(), 1.234).unwrap();
    assert!(a.y().iter().zip(b.y()).all(|(x, y)| x.to_bits() == y.to_bits()));
    assert_eq!(sa, sb);
    // 123 grid steps (3 start-up), one off-grid step of 0.4 h: 1 + 2 N + 2 (k - 1) + 2 evaluations.
    assert_eq!(sa.steps, 300 * 124);
    assert_eq!(sa.startup_steps, 300 * 3);
    assert_eq!(sa.rhs_evaluations, 300 * (1 + 3 * 4 + 120 * 2 + 2));
}

fn run_split(block: usize, threads: usize, splits: &[f64], t_end: f64) -> (Vec<f64>, Vec<f64>, Vec<BatchOutcome>) {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let m = 37;
        let y0: Vec<f64> = (0..m).flat_map(|i| [1.0 + 0.01 * i as f64, 0.0]).collect();
        let mut b =
            AdamsFixedBatch::new(2, params(4, AbmMode::Pece, 0.01), 0.0, y0).unwrap().with_block_size(block).unwrap();
        for &t in splits {
            b.integrate(&Harmonic, t).unwrap();
        }
        b.integrate(&Harmonic, t_end).unwrap();
        (b.t().to_vec(), b.y().to_vec(), b.outcome().to_vec())
    })
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Blocks of any size, one or two threads, and a run split at any times
    /// (on or off the grid) end bitwise where one call with 128-system blocks
    /// on one thread ends, on the grid and off it.
    #[test]
    fn results_do_not_depend_on_blocks_threads_or_splits(
        block in 1usize..80,
        threads in 1usize..=2,
        a in 0.0f64..0.5,
        b in 0.5f64..1.0,
        off in prop::bool::ANY,
    ) {
        let t_end = if off { 1.0 + 0.0037 } else { 1.0 };
        let reference = run_split(128, 1, &[], t_end);
        let split = run_split(block, threads, &[a, b], t_end);
        prop_assert_eq!(bits(&reference.0), bits(&split.0));
        prop_assert_eq!(bits(&reference.1), bits(&split.1));
        prop_assert_eq!(reference.2, split.2);
    }
}

fn run_falling(block: usize, splits: &[f64], t_end: f64) -> (Vec<f64>, Vec<f64>, Vec<BatchOutcome>) {
    // Drop times 0.0045 s to 0.45 s: hits during start-up, on the grid and in end steps.
    let y0: Vec<f64> = (0..23).flat_map(|i| [1e-4 + 0.045 * i as f64, 0.0]).collect();
    let mut b =
        AdamsFixedBatch::new(2, params(4, AbmMode::Pece, 0.01), 0.0, y0).unwrap().with_block_size(block).unwrap();
    for &t in splits {
        b.integrate(&Falling, t).unwrap();
    }
    b.integrate(&Falling, t_end).unwrap();
    (b.t().to_vec(), b.y().to_vec(), b.outcome().to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// With events, splits anywhere (during start-up too) stop every system
    /// bitwise where one call stops it.
    #[test]
    fn events_do_not_depend_on_blocks_or_splits(
        block in 1usize..30,
        a in 0.0f64..0.05,
        b in 0.05f64..0.5,
    ) {
        let reference = run_falling(128, &[], 0.5);
        let split = run_falling(block, &[a, b], 0.5);
        prop_assert_eq!(bits(&reference.0), bits(&split.0));
        prop_assert_eq!(bits(&reference.1), bits(&split.1));
        prop_assert_eq!(reference.2, split.2);
    }
}

/// Free fall from heights $x_{0,i}$ onto the floor $x = 0$ (downwards only):
/// Adams of order ≥ 2 is exact on the quadratic, so the located time is
/// $\sqrt{2 x_0 / g}$ to the event tolerance, during start-up, on the grid and
/// in an off-grid end step alike; systems that do not reach the floor run on.
struct Falling;
/// Standard gravity (CGPM 1901), m/s².
const G: f64 = 9.80665;
impl BlockSystem for Falling {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _first: usize, _t: f64, y: &[f64], dy: &mut [f64], _f: &mut LaneFailures<'_>) {
        let len = y.len() / 2;
        dy[..len].copy_from_slice(&y[len..]);
        dy[len..].fill(-G);
    }
    fn n_events(&self) -> usize {
        1
    }
    fn events(&self, _i: usize, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0];
    }
    fn event_direction(&self, _k: usize) -> i8 {
        -1
    }
}

#[test]
fn events_stop_systems_at_the_located_time() {
    // Drop times 0.0045 s (start-up), 0.06-0.45 s (grid), 0.4517 s (in the end step), 1.4 s (not reached).
    let heights = [1e-4, 0.02, 0.3, 1.0, 0.5 * G * 0.4517 * 0.4517, 10.0];
    let y0: Vec<f64> = heights.iter().flat_map(|&x| [x, 0.0]).collect();
    let mut p = params(4, AbmMode::Pece, 0.01);
    p.event_tol = 1e-12;
    let mut b = AdamsFixedBatch::new(2, p, 0.0, y0).unwrap().with_block_size(4).unwrap();
    b.integrate(&Falling, 0.4523).unwrap();
    for (i, &x0) in heights.iter().enumerate() {
        let t_hit = (2.0 * x0 / G).sqrt();
        if t_hit < 0.4523 {
            let BatchOutcome::Event { index: 0, t } = b.outcome()[i] else { panic!("{i}: {:?}", b.outcome()[i]) };
            assert!((t - t_hit).abs() < 1e-10, "system {i}: event at {t}, exact {t_hit}");
            assert_eq!(b.t()[i], t);
            assert!(b.y()[2 * i].abs() < 1e-9 && (b.y()[2 * i + 1] + G * t_hit).abs() < 1e-8, "{:?}", b.y());
        } else {
            assert_eq!(b.outcome()[i], BatchOutcome::Reached);
            assert!((b.y()[2 * i] - (x0 - 0.5 * G * 0.4523f64.powi(2))).abs() < 1e-11);
        }
    }
}

/// Oscillators whose right-hand side fails for system 3 after 0.5 s and
/// turns non-finite for system 5 after 0.7 s.
struct Faulty;
impl BlockSystem for Faulty {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, first: usize, t: f64, y: &[f64], dy: &mut [f64], f: &mut LaneFailures<'_>) {
        Harmonic.rhs(first, t, y, dy, f);
        let len = y.len() / 2;
        for j in 0..len {
            match first + j {
                3 if t > 0.5 => f.fail(j, || format!("no gas state at x = {}", y[j])),
                5 if t > 0.7 => dy[len + j] = f64::NAN,
                _ => {}
            }
        }
    }
}

#[test]
fn a_failure_stops_that_system_alone() {
    let p = params(4, AbmMode::Pece, 0.01);
    let mut good = AdamsFixedBatch::new(2, p, 0.0, harmonic_start(8)).unwrap().with_block_size(4).unwrap();
    good.integrate(&Harmonic, 1.0).unwrap();
    let mut bad = AdamsFixedBatch::new(2, p, 0.0, harmonic_start(8)).unwrap().with_block_size(4).unwrap();
    bad.integrate(&Faulty, 1.0).unwrap();
    for i in 0..8 {
        match i {
            3 => {
                let BatchOutcome::Failed(msg) = &bad.outcome()[3] else { panic!("{:?}", bad.outcome()[3]) };
                assert!(msg.contains("system 3") && msg.contains("no gas state") && msg.contains("t = 5"), "{msg}");
                // Stopped at the start of the failing step, with its state there.
                let t = bad.t()[3];
                assert!(t > 0.49 && t <= 0.5 + 1e-12, "{t}");
                let w: f64 = 1.3;
                assert!((bad.y()[6] - (w * t).cos()).abs() < 1e-6);
            }
            5 => {
                let BatchOutcome::Failed(msg) = &bad.outcome()[5] else { panic!("{:?}", bad.outcome()[5]) };
                assert!(msg.contains("system 5") && msg.contains("non-finite"), "{msg}");
                let t = bad.t()[5];
                assert!(t > 0.69 && t <= 0.7 + 1e-12, "{t}");
                assert!(bad.y()[10..12].iter().all(|v| v.is_finite()));
            }
            _ => {
                assert_eq!(bad.outcome()[i], BatchOutcome::Reached);
                assert_eq!(bits(&bad.y()[2 * i..2 * i + 2]), bits(&good.y()[2 * i..2 * i + 2]), "system {i}");
            }
        }
    }
}

/// Stiff relaxation $y' = -\lambda_i (y - 1)$ (a particle relaxing to the gas
/// velocity with $\tau = 1/\lambda$) at $h\lambda$ = 0.5, 1.2 (stable, but
/// held by stability: more than 80 % of ABM4 PECE's interval 1.28) and 10
/// (unstable).
struct Relaxation;
impl BlockSystem for Relaxation {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, first: usize, _t: f64, y: &[f64], dy: &mut [f64], _f: &mut LaneFailures<'_>) {
        for (j, (d, v)) in dy.iter_mut().zip(y).enumerate() {
            let lambda = [0.5e6, 1.2e6, 1e7][first + j];
            *d = -lambda * (v - 1.0);
        }
    }
}

#[test]
fn the_stiffness_guard_flags_and_stops_stiff_relaxation() {
    let run = |policy: StiffnessPolicy| {
        let mut p = params(4, AbmMode::Pece, 1e-6);
        p.stiffness = policy;
        let mut b = AdamsFixedBatch::new(1, p, 0.0, vec![0.0; 3]).unwrap();
        let stats = b.integrate(&Relaxation, 2e-4).unwrap();
        (b, stats)
    };
    let (b, stats) = run(StiffnessPolicy::Detect);
    // h lambda = 1.2 converges slowly (amplification close to 1), but converges.
    assert!((b.y()[0] - 1.0).abs() < 1e-12 && (b.y()[1] - 1.0).abs() < 1e-4, "{:?}", b.y());
    assert!(stats.stiff_steps > 150, "{stats:?}");
    let (b, _) = run(StiffnessPolicy::Fail);
    assert_eq!(b.outcome()[0], BatchOutcome::Reached);
    for i in [1, 2] {
        let BatchOutcome::Failed(msg) = &b.outcome()[i] else { panic!("{i}: {:?}", b.outcome()[i]) };
        assert!(msg.contains(&format!("system {i}")) && msg.contains("stab"), "{msg}");
        // After 15 stability-limited steps past start-up, not at the end.
        assert!(b.t()[i] < 2e-5, "{}", b.t()[i]);
    }
    // Ignored, the unstable system overflows: a named non-finite failure, not a panic or a NaN result.
    let (b, _) = run(StiffnessPolicy::Ignore);
    let BatchOutcome::Failed(msg) = &b.outcome()[2] else { panic!("{:?}", b.outcome()[2]) };
    assert!(msg.contains("system 2") && msg.contains("non-finite"), "{msg}");
    assert!(b.y()[2].is_finite());
}

#[test]
fn bad_input_is_an_error_naming_the_parameter() {
    let field = |r: Result<AdamsFixedBatch, OdeError>| match r {
        Err(OdeError::InvalidParameter { field, .. }) => field,
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    };
    let p = params(4, AbmMode::Pece, 0.01);
    let adaptive = AbmParams { control: StepControl::adaptive(1e-6, 1e-6), ..p };
    assert_eq!(field(AdamsFixedBatch::new(2, adaptive, 0.0, vec![0.0; 4])), "control");
    assert_eq!(field(AdamsFixedBatch::new(2, params(4, AbmMode::Pece, -1.0), 0.0, vec![0.0; 4])), "h");
    assert_eq!(field(AdamsFixedBatch::new(2, params(6, AbmMode::Pece, 0.1), 0.0, vec![0.0; 4])), "order");
    assert_eq!(field(AdamsFixedBatch::new(0, p, 0.0, vec![])), "n");
    assert_eq!(field(AdamsFixedBatch::new(2, p, f64::NAN, vec![0.0; 4])), "t0");
    assert_eq!(field(AdamsFixedBatch::new(2, p, 0.0, vec![0.0; 5])), "y0");
    assert_eq!(field(AdamsFixedBatch::new(2, p, 0.0, vec![0.0, f64::INFINITY])), "y0");
    assert_eq!(field(AdamsFixedBatch::new(2, p, 0.0, vec![0.0; 4]).unwrap().with_block_size(0)), "lanes");
    let mut b = AdamsFixedBatch::new(2, p, 0.0, harmonic_start(2)).unwrap();
    let err = |r: Result<_, OdeError>| match r {
        Err(OdeError::InvalidParameter { field, .. }) => field,
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted"),
    };
    assert_eq!(err(b.integrate(&Relaxation, 1.0)), "y");
    b.integrate(&Harmonic, 0.5).unwrap();
    assert_eq!(err(b.integrate(&Harmonic, 0.4)), "t_end");
    assert_eq!(err(b.integrate(&Harmonic, f64::NAN)), "t_end");
    assert_eq!(err(b.integrate(&Falling, 0.6)), "n_events");
    struct Wide;
    impl BatchSystem for Wide {
        fn dim(&self) -> usize {
            40
        }
        fn rhs(&self, _i: usize, _t: f64, _y: &[f64], _dy: &mut [f64]) -> Result<(), String> {
            Ok(())
        }
    }
    assert!(matches!(EachSystem::new(&Wide), Err(OdeError::InvalidParameter { field: "dim", .. })));
    struct Empty;
    impl BatchSystem for Empty {
        fn dim(&self) -> usize {
            0
        }
        fn rhs(&self, _i: usize, _t: f64, _y: &[f64], _dy: &mut [f64]) -> Result<(), String> {
            Ok(())
        }
    }
    assert!(matches!(EachSystem::new(&Empty), Err(OdeError::InvalidParameter { field: "dim", .. })));
    // No systems at all: nothing to do, no error.
    let mut none = AdamsFixedBatch::new(2, p, 0.0, vec![]).unwrap().with_block_size(64).unwrap();
    assert!(none.is_empty());
    assert_eq!(none.integrate(&Harmonic, 1.0).unwrap().steps, 0);
    // The step budget: the running systems fail where it ran out, with its message.
    let mut few = AdamsFixedBatch::new(2, AbmParams { max_steps: 10, ..p }, 0.0, harmonic_start(2)).unwrap();
    few.integrate(&Harmonic, 1.0).unwrap();
    for i in 0..2 {
        let BatchOutcome::Failed(msg) = &few.outcome()[i] else { panic!("{:?}", few.outcome()[i]) };
        assert!(msg.contains(&format!("system {i}")) && msg.contains("10 steps"), "{msg}");
        assert!((few.t()[i] - 0.1).abs() < 1e-15);
    }
}
