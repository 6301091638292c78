//! The shapes the next solvers build on: operators summed on one space, the
//! volume pre-pass with its per-element cache, stage limiters, the viscous
//! boundary prescription, the diffusive step limit and the Courant driver.

use kinspray::dg::kernel::LineLength;
use kinspray::dg::{
    Accumulate, BoundaryCondition, BoundaryConditions, BoundaryValue, Dg, DgError, DgOperators, DgParams, DgSpace,
    Dirichlet, ElementContext, Extrapolation, HyperbolicOperator, Parallelism, Semidiscretization, SpatialOperator,
    VolumeIntegral, WeakForm,
};
use kinspray::equations::{ConservationLaw, LinearAdvection};
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::ode::{ButcherTableau, ExplicitRungeKutta, LowStorageRk, OdeError, OdeSystem, TimeIntegrator, TimeStep};
use kinspray::riemann::Upwind;

fn square(n: usize, periodic: bool) -> UnstructuredMesh<2> {
    CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [n, n], [periodic; 2]).build().unwrap()
}

fn advection(space: &DgSpace<2>, a: [f64; 2]) -> HyperbolicOperator<2, 1, LinearAdvection<2>, Upwind, WeakForm> {
    HyperbolicOperator::new(space, LinearAdvection::new(a), Upwind, WeakForm, BoundaryConditions::new()).unwrap()
}

fn initial(x: &[f64; 2]) -> [f64; 1] {
    let tau = 2.0 * std::f64::consts::PI;
    [1.0 + 0.5 * (tau * x[0]).sin() * (tau * x[1]).cos()]
}

/// Upwind advection is linear in the velocity for velocities of one direction,
/// so the operators for a and 2a, summed (the second one added), equal the
/// operator for 3a to round-off; the summed step limit is the smaller one.
#[test]
fn added_operators_sum() {
    let params = DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() };
    let mesh = square(4, true);
    let a = [1.0, 0.5];
    let space = DgSpace::new(&mesh, params).unwrap();
    let (one, two) = (advection(&space, a), advection(&space, [2.0, 1.0]));
    let mut sum = Semidiscretization::from_operator(space.clone(), one).with_operator(two);
    let mut three = Semidiscretization::from_operator(space.clone(), advection(&space, [3.0, 1.5]));
    let u = space.project(initial);
    let (mut du_sum, mut du_three) = (vec![[0.0]; u.len()], vec![[0.0]; u.len()]);
    sum.rhs(&u, 0.0, &mut du_sum).unwrap();
    three.rhs(&u, 0.0, &mut du_three).unwrap();
    let scale = du_three.iter().fold(0.0f64, |m, v| m.max(v[0].abs()));
    let worst = du_sum.iter().zip(&du_three).fold(0.0f64, |m, (p, q)| m.max((p[0] - q[0]).abs()));
    assert!(scale > 1.0 && worst < 1e-13 * scale, "sum differs by {worst:e} (scale {scale:e})");
    // The single operator for `a` has twice the step of the one for 2a.
    let single = Semidiscretization::from_operator(space.clone(), advection(&space, a));
    let (dt_sum, dt_a) = (sum.max_dt(&u, 0.0, 0.5).unwrap(), single.max_dt(&u, 0.0, 0.5).unwrap());
    assert!((dt_sum - 0.5 * dt_a).abs() < 1e-15 * dt_a, "{dt_sum} vs {dt_a}");
    assert_eq!(sum.rhs_calls(), 1);
}

/// A volume integral with a pre-pass: each element caches its mean and the
/// largest mean among itself and its neighbours, and the kernel checks that it
/// sees its own element and values. The right-hand side equals the weak form's
/// bit for bit; the cache is readable afterwards; a pre-pass error stops it.
#[derive(Clone, Copy)]
struct SmoothedMean {
    fail: bool,
}

impl VolumeIntegral<2, 1, LinearAdvection<2>> for SmoothedMean {
    fn cache_len(&self) -> usize {
        2
    }

    fn prepare(
        &self,
        _law: &LinearAdvection<2>,
        space: &DgSpace<2>,
        u: &[[f64; 1]],
        t: f64,
        cache: &mut [f64],
    ) -> Result<(), DgError> {
        if self.fail {
            return Err(space.state_error(t, 3, 0, &u[3 * space.nodes_per_element()], "indicator failed".into()));
        }
        let nn = space.nodes_per_element();
        for e in 0..space.n_elements() {
            cache[2 * e] = u[e * nn..(e + 1) * nn].iter().map(|v| v[0]).sum::<f64>() / nn as f64;
        }
        for e in 0..space.n_elements() {
            let mut m = cache[2 * e];
            for f in 0..4 {
                if let Some(k) = space.neighbour(e, f) {
                    m = m.max(cache[2 * k]);
                }
            }
            cache[2 * e + 1] = m;
        }
        Ok(())
    }

    fn element<N: LineLength>(
        &self,
        law: &LinearAdvection<2>,
        op: &DgOperators,
        n: N,
        ctx: ElementContext<'_>,
        u: &[[f64; 1]],
        metric: &[[[f64; 2]; 2]],
        out: &mut [[f64; 1]],
    ) {
        let mean = u.iter().map(|v| v[0]).sum::<f64>() / u.len() as f64;
        assert_eq!(ctx.cache().len(), 2);
        assert!((ctx.cache()[0] - mean).abs() < 1e-14, "element {} sees another element's cache", ctx.element());
        assert!(ctx.cache()[1] >= ctx.cache()[0]);
        WeakForm.element(law, op, n, ctx, u, metric, out);
    }
}

#[test]
fn volume_pre_pass_caches_per_element_values_with_neighbours() {
    let mesh = square(5, false);
    let law = LinearAdvection::new([1.0, 0.5]);
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let params = DgParams { degree: 2, parallelism: par, ..Default::default() };
        let bcs =
            || BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(|x: &[f64; 2], _| initial(x)));
        let mut plain = Dg::new(&mesh, law, Upwind, WeakForm, bcs(), params).unwrap();
        let mut cached = Dg::new(&mesh, law, Upwind, SmoothedMean { fail: false }, bcs(), params).unwrap();
        let u = plain.project(initial);
        let (mut a, mut b) = (vec![[0.0]; u.len()], vec![[0.0]; u.len()]);
        plain.rhs(&u, 0.0, &mut a).unwrap();
        cached.rhs(&u, 0.0, &mut b).unwrap();
        assert_eq!(a, b, "the pre-pass changed the right-hand side");
        let cache = cached.first_operator().volume_cache();
        assert_eq!(cache.len(), 2 * 25);
        // Corner element 0 has two neighbours (+x: 1, +y: 5), an interior one four.
        let space = cached.space();
        assert_eq!((0..4).filter_map(|f| space.neighbour(0, f)).collect::<Vec<_>>(), vec![1, 5]);
        assert_eq!((0..4).filter_map(|f| space.neighbour(12, f)).count(), 4);
        let expect = [0, 1, 5].iter().map(|&k| cache[2 * k]).fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(cache[1], expect);
        let mut failing = Dg::new(&mesh, law, Upwind, SmoothedMean { fail: true }, bcs(), params).unwrap();
        let e = failing.rhs(&u, 0.5, &mut b).unwrap_err();
        assert!(matches!(e, DgError::InvalidState { element: 3, time: 0.5, .. }), "{e}");
    }
    // Periodic: every element has all four neighbours.
    let space = DgSpace::new(&square(3, true), DgParams::default()).unwrap();
    assert!((0..9).all(|e| (0..4).all(|f| space.neighbour(e, f).is_some())));
}

/// A limiter runs on every stage state and step result (SSPRK(3,3): two stage
/// states and one result per step), through the integrator; its error stops
/// the integration and names the time. Without limiters nothing changes.
#[test]
fn stage_limiters_run_after_every_stage_and_can_fail() {
    let mesh = square(4, true);
    let params = DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() };
    let law = LinearAdvection::new([1.0, 0.5]);
    let calls = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let seen = calls.clone();
    let floor = 0.9;
    let mut dg = Dg::new(&mesh, law, Upwind, WeakForm, BoundaryConditions::new(), params).unwrap().with_limiter(
        move |space: &DgSpace<2>, u: &mut [[f64; 1]], _t: f64| {
            assert_eq!(u.len(), space.n_nodes());
            seen.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            u.iter_mut().for_each(|v| v[0] = v[0].max(floor));
            Ok(())
        },
    );
    let mut plain = Dg::new(&mesh, law, Upwind, WeakForm, BoundaryConditions::new(), params).unwrap();
    assert!(dg.limits() && !plain.limits());
    let u0 = dg.project(initial);
    let dt = dg.max_dt(&u0, 0.0, 0.5).unwrap();
    let (mut y, mut z) = (u0.as_flattened().to_vec(), u0.as_flattened().to_vec());
    let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), y.len());
    let stats = rk.integrate(&mut dg, &mut y, 0.0, 4.0 * dt, dt, None).unwrap();
    assert_eq!(stats.steps, 4);
    assert_eq!(calls.load(std::sync::atomic::Ordering::Relaxed), 4 * 3);
    assert!(y.iter().all(|&v| v >= floor), "the limiter did not act on the result");
    rk.integrate(&mut plain, &mut z, 0.0, 4.0 * dt, dt, None).unwrap();
    assert!(z.iter().any(|&v| v < floor), "the unlimited solution should undershoot the floor");
    // A failing limiter is an error of the integration at the stage's time.
    let mut failing = Dg::new(&mesh, law, Upwind, WeakForm, BoundaryConditions::new(), params).unwrap().with_limiter(
        |space: &DgSpace<2>, u: &mut [[f64; 1]], t: f64| Err(space.state_error(t, 2, 1, &u[0], "cannot limit".into())),
    );
    let mut y = u0.as_flattened().to_vec();
    let mut ls = LowStorageRk::carpenter_kennedy_rk45(y.len());
    let e = ls.integrate(&mut failing, &mut y, 0.0, dt, dt, None).unwrap_err();
    assert!(matches!(e, OdeError::Limiter { .. }), "{e}");
    assert!(e.to_string().contains("cannot limit") && e.to_string().contains("element 2"), "{e}");
    // The Adams integrators do not apply limiters, so they refuse a limited system.
    let mut abm = kinspray::ode::AdamsBashforthMoulton::new(y.len(), kinspray::ode::AbmParams::default()).unwrap();
    let e = abm.integrate(&mut dg, 0.0, &mut y, dt, None).unwrap_err();
    assert!(matches!(e, OdeError::InvalidParameter { field: "system", .. }), "{e}");
}

/// The default viscous prescription: a Dirichlet condition's state, the
/// interior state for extrapolation and for a flux condition, the computed
/// viscous flux unchanged. An override (adiabatic-wall style) is honoured.
#[test]
fn viscous_boundary_prescription_defaults_to_the_exterior_state() {
    let (inner, x, n) = ([2.0, 3.0], [0.1, 0.2], [1.0, 0.0]);
    let dirichlet = Dirichlet(|x: &[f64; 2], t: f64| [x[0] + t, 7.0]);
    assert_eq!(BoundaryCondition::<2, 2>::gradient_state(&dirichlet, &inner, &x, &n, 0.5), [0.6, 7.0]);
    assert_eq!(BoundaryCondition::<2, 2>::viscous_flux(&dirichlet, &inner, &[4.0, 5.0], &x, &n, 0.5), [4.0, 5.0]);
    assert_eq!(BoundaryCondition::<2, 2>::gradient_state(&Extrapolation, &inner, &x, &n, 0.5), inner);
    struct Wall;
    impl BoundaryCondition<2, 2> for Wall {
        fn value(&self, _: &[f64; 2], _: &[f64; 2], _: &[f64; 2], _: f64) -> BoundaryValue<2> {
            BoundaryValue::Flux([0.0, 1.0])
        }
    }
    assert_eq!(Wall.gradient_state(&inner, &x, &n, 0.0), inner);
    struct Adiabatic;
    impl BoundaryCondition<2, 2> for Adiabatic {
        fn value(&self, u: &[f64; 2], _: &[f64; 2], _: &[f64; 2], _: f64) -> BoundaryValue<2> {
            BoundaryValue::Exterior(*u)
        }
        fn viscous_flux(&self, _: &[f64; 2], f: &[f64; 2], _: &[f64; 2], _: &[f64; 2], _: f64) -> [f64; 2] {
            [f[0], 0.0]
        }
    }
    assert_eq!(Adiabatic.viscous_flux(&inner, &[4.0, 5.0], &x, &n, 0.0), [4.0, 0.0]);
}

/// On a uniform mesh of spacing h, |∇ξ_d|² = (2/h)² in each of D directions:
/// Δt_v = cfl·4/((2N+1)²·ν·D·4/h²) = cfl·h²/((2N+1)²·D·ν).
#[test]
fn diffusive_step_limit_has_the_stated_form() {
    let mesh = CartesianMesh::<2>::new([0.0, 0.0], [2.0, 1.0], [8, 4], [true; 2]).build().unwrap();
    for degree in [1, 3, 5] {
        let space = DgSpace::new(&mesh, DgParams { degree, ..Default::default() }).unwrap();
        let u = space.project(initial);
        let nu = 1.5e-5;
        let dt = space.diffusive_dt(&u, 0.0, 0.3, |_| nu).unwrap();
        let h: f64 = 0.25;
        let p = (2 * degree + 1) as f64;
        let expect = 0.3 * h * h / (p * p * 2.0 * nu);
        assert!((dt - expect).abs() < 1e-13 * expect, "N={degree}: {dt:e} vs {expect:e}");
        assert_eq!(space.diffusive_dt(&u, 0.0, 0.3, |_| 0.0).unwrap(), f64::INFINITY);
        let e = space.diffusive_dt(&u, 0.25, 0.3, |v| if v[0] > 1.4 { -1.0 } else { nu }).unwrap_err();
        assert!(matches!(e, DgError::InvalidState { time: 0.25, .. }) && e.to_string().contains("diffusivity"), "{e}");
        for cfl in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                space.diffusive_dt(&u, 0.0, cfl, |_| nu),
                Err(DgError::InvalidParameter { field: "cfl", .. })
            ));
        }
        assert!(space.diffusive_dt(&u[1..], 0.0, 0.3, |_| nu).is_err());
    }
}

/// An operator that only limits the step (no term): the semidiscretization's
/// step is the smaller limit, and an operator built for another space is an error.
struct StepOnly(f64);

impl SpatialOperator<2, 1> for StepOnly {
    fn apply(
        &mut self,
        _: &DgSpace<2>,
        _: &[[f64; 1]],
        _: f64,
        du: &mut [[f64; 1]],
        mode: Accumulate,
    ) -> Result<(), DgError> {
        assert_eq!(mode, Accumulate::Add);
        du.iter_mut().for_each(|v| v[0] += 0.0);
        Ok(())
    }
    fn max_dt(&self, _: &DgSpace<2>, _: &[[f64; 1]], _: f64, cfl: f64) -> Result<f64, DgError> {
        Ok(cfl * self.0)
    }
}

#[test]
fn the_step_limit_is_the_smallest_and_spaces_must_match() {
    let mesh = square(4, true);
    let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
    let u = space.project(initial);
    let base = Semidiscretization::from_operator(space.clone(), advection(&space, [1.0, 0.5]));
    let dt = base.max_dt(&u, 0.0, 1.0).unwrap();
    let limited = Semidiscretization::from_operator(space.clone(), advection(&space, [1.0, 0.5]))
        .with_operator(StepOnly(0.25 * dt));
    assert_eq!(limited.max_dt(&u, 0.0, 2.0).unwrap(), 0.5 * dt);
    assert_eq!(limited.stable_step(0.0, u.as_flattened()).unwrap(), 0.25 * dt);
    // An operator of another space is refused, not indexed out of bounds.
    let other = DgSpace::new(&square(3, true), DgParams { degree: 2, ..Default::default() }).unwrap();
    let mut wrong = Semidiscretization::from_operator(space.clone(), advection(&other, [1.0, 0.5]));
    let mut du = vec![[0.0]; u.len()];
    assert!(matches!(wrong.rhs(&u, 0.0, &mut du), Err(DgError::SizeMismatch { what: "space", .. })));
    // Same node count, other faces and tags (bounded instead of periodic): refused too.
    let bounded = DgSpace::new(&square(4, false), DgParams { degree: 2, ..Default::default() }).unwrap();
    assert_eq!(bounded.n_nodes(), space.n_nodes());
    let mut wrong = Semidiscretization::from_operator(bounded, advection(&space, [1.0, 0.5]));
    assert!(matches!(wrong.rhs(&u, 0.0, &mut du), Err(DgError::SizeMismatch { what: "space", .. })));
    // Out-of-range indices are not panics.
    assert_eq!(space.neighbour(space.n_elements(), 0), None);
    assert_eq!(space.neighbour(0, 4), None);
    assert!(matches!(space.state_error(0.0, 99, 99, &[1.0], "x".into()), DgError::InvalidState { .. }));
}

/// The Courant driver steps at c·stable_step and ends exactly at t1; on a
/// constant-speed problem it takes ⌈T/h⌉ steps, and the low-storage RK4
/// solution after one period matches the fixed-step run at the same step
/// count to the accuracy of the scheme. Bad Courant numbers and systems
/// without a step limit are errors.
#[test]
fn courant_driver_follows_the_stable_step() {
    let mesh = square(4, true);
    let params = DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() };
    let law = LinearAdvection::new([1.0, 0.0]);
    let mut dg = Dg::new(&mesh, law, Upwind, WeakForm, BoundaryConditions::new(), params).unwrap();
    let u0 = dg.project(initial);
    let h = 0.8 * dg.max_dt(&u0, 0.0, 1.0).unwrap();
    let mut y = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
    let stats = rk.advance(&mut dg, &mut y, 0.0, 1.0, TimeStep::Courant(0.8)).unwrap();
    // h = 0.05 here, so 1/h is 20 up to round-off: the driver's last step takes
    // a remainder within round-off of a full step to the end.
    assert_eq!(stats.steps, ((1.0 / h) * (1.0 - 1e-12)).ceil() as u64);
    assert_eq!(stats.rhs_evaluations, 5 * stats.steps);
    let err = y.iter().zip(u0.as_flattened()).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(err < 2e-2 && err > 1e-6, "one period: max error {err:e}");
    let mut z = u0.as_flattened().to_vec();
    rk.advance(&mut dg, &mut z, 0.0, 1.0, TimeStep::Fixed(h)).unwrap();
    let diff = y.iter().zip(&z).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(diff < 1e-3 * err, "Courant and fixed runs differ by {diff:e} (error {err:e})");
    assert_eq!(TimeIntegrator::order(&rk), 4);
    let mut erk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), y.len());
    assert!(erk.advance(&mut dg, &mut y, 0.0, 0.1, TimeStep::Courant(0.5)).is_ok());
    for c in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            erk.advance(&mut dg, &mut y, 0.0, 0.1, TimeStep::Courant(c)),
            Err(OdeError::InvalidParameter { .. })
        ));
    }
    let mut free = kinspray::ode::FnSystem(|_t: f64, y: &[f64], dy: &mut [f64]| dy.copy_from_slice(y));
    let mut one = [1.0];
    let mut rk1 = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), 1);
    let e = rk1.advance(&mut free, &mut one, 0.0, 1.0, TimeStep::Courant(0.5)).unwrap_err();
    assert!(e.to_string().contains("no step limit"), "{e}");
}

#[test]
fn law_is_reachable_from_the_semidiscretization() {
    let mesh = square(2, true);
    let dg = Dg::new(
        &mesh,
        LinearAdvection::new([1.0, 2.0]),
        Upwind,
        WeakForm,
        BoundaryConditions::new(),
        DgParams::default(),
    )
    .unwrap();
    assert_eq!(dg.law().variable_names(), ["u"]);
    assert_eq!(dg.fingerprint(), dg.space().fingerprint(1));
}

/// `Parallelism::Rayon` on a pool of one thread takes the serial loops
/// (issue #12), with the same right-hand side bit for bit; on a pool of two
/// it stays parallel, and `Serial` stays serial everywhere.
#[test]
fn a_one_thread_pool_runs_the_serial_loops() {
    let mesh = square(6, true);
    let rhs = |parallelism: Parallelism| {
        let params = DgParams { degree: 3, parallelism, ..Default::default() };
        let law = LinearAdvection::new([1.0, 0.5]);
        let mut dg = Dg::new(&mesh, law, Upwind, WeakForm, BoundaryConditions::new(), params).unwrap();
        let u = dg.project(initial);
        let mut du = vec![[0.0]; u.len()];
        dg.rhs(&u, 0.0, &mut du).unwrap();
        (dg.space().effective_parallelism(), du)
    };
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let two = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let (serial_mode, serial) = rhs(Parallelism::Serial);
    assert_eq!(serial_mode, Parallelism::Serial);
    let (mode, du) = one.install(|| rhs(Parallelism::Rayon));
    assert_eq!(mode, Parallelism::Serial);
    assert_eq!(du, serial);
    let (mode, du) = two.install(|| rhs(Parallelism::Rayon));
    assert_eq!(mode, Parallelism::Rayon);
    assert_eq!(du, serial);
    assert_eq!(two.install(|| rhs(Parallelism::Serial)).0, Parallelism::Serial);
}
