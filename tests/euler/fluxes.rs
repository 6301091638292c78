//! Property tests of the Euler equations and every Euler flux (issue #3,
//! items 2, 3 and 5): eigen-decomposition, consistency, conservation,
//! rotational invariance, supersonic upwinding, entropy conservation of
//! Ranocha's flux, the Guermond–Popov bound, and finite, positive first-order
//! updates at extreme states (density ratios 1e-8..1e8, pressure ratios
//! 1e-10..1e10, Mach up to 50) in SI magnitudes.

use kinspray::equations::{ConservationLaw, Euler, Primitive, WaveSpeedEstimate, guermond_popov_max_speed};
use kinspray::gas::IdealGas;
use kinspray::riemann::{
    Central, ExactGodunov, ExactRiemannSolver, Hll, Hllc, Hlle, LocalLaxFriedrichs, NumericalFlux, Ranocha,
    RiemannState, Roe, Rusanov, VolumeFlux,
};
use num_dual::Dual64;
use proptest::prelude::*;

const GAS: IdealGas = IdealGas::AIR;

fn prim<const D: usize, const NV: usize>(e: &Euler<D>, rho: f64, v: [f64; D], p: f64) -> [f64; NV] {
    e.conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

fn close<const NV: usize>(a: &[f64; NV], b: &[f64; NV], tol: f64) -> bool {
    close_at(a, b, tol, 0.0)
}

/// Agreement relative to the largest component or to `scale`, whichever is larger.
fn close_at<const NV: usize>(a: &[f64; NV], b: &[f64; NV], tol: f64, scale: f64) -> bool {
    let scale = a.iter().chain(b).fold(scale, |m, x| m.max(x.abs()));
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * scale.max(f64::MIN_POSITIVE))
}

/// The size of the terms an approximate flux combines, max(|F(u)|, lambda |u|) over both states:
/// its round-off is relative to this, not to the (possibly much smaller) result.
fn term_scale<const D: usize, const NV: usize>(e: &Euler<D>, ul: &[f64; NV], ur: &[f64; NV], n: &[f64; D]) -> f64 {
    let lam = WaveSpeedEstimate::Naive.max_speed(e, ul, ur, n);
    let (fl, fr) = (e.flux(ul, n), e.flux(ur, n));
    fl.iter().chain(&fr).map(|x| x.abs()).chain(ul.iter().chain(ur).map(|x| lam * x.abs())).fold(0.0, f64::max)
}

/// Runs `$body` with `$f` bound to each flux in turn (and `$name` to its name).
macro_rules! for_each_flux {
    (|$name:ident, $f:ident| $body:block) => {{
        macro_rules! one {
            ($n:expr, $flux:expr) => {{
                let $name: &str = $n;
                let $f = $flux;
                $body
            }};
        }
        one!("central", Central);
        one!("rusanov", Rusanov);
        one!("llf-naive", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Naive });
        one!("llf-davis", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Davis });
        one!("llf-einfeldt", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Einfeldt });
        one!("llf-guermond-popov", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::GuermondPopov });
        one!("hll-davis", Hll { speeds: WaveSpeedEstimate::Davis });
        one!("hlle", Hlle);
        one!("hllc", Hllc::default());
        one!("roe", Roe::default());
        one!("godunov", ExactGodunov);
        one!("ranocha", Ranocha);
    }};
}

/// A state from exponents: rho = 1.2 * 10^a, p = 1e5 * 10^b, velocity = Mach * sound speed along `dir`.
fn state<const D: usize, const NV: usize>(e: &Euler<D>, a: f64, b: f64, mach: f64, dir: [f64; D]) -> [f64; NV] {
    let (rho, p) = (1.2 * 10f64.powf(a), 1e5 * 10f64.powf(b));
    let c = (1.4 * p / rho).sqrt();
    prim(e, rho, dir.map(|x| x * mach * c), p)
}

fn unit3(th: f64, ph: f64) -> [f64; 3] {
    [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]
}

#[test]
fn eigenvectors_diagonalise_the_flux_jacobian() {
    // A = dF/du by forward-mode AD; check L R = I and A r_k = lambda_k r_k in 1-D, 2-D and 3-D.
    fn check<const D: usize, const NV: usize>(n: [f64; D], v: [f64; D]) {
        let e = Euler::<D>::new(GAS);
        let u: [f64; NV] = prim(&e, 0.7, v, 3e4);
        let (lam, r, l) = (e.eigenvalues(&u, &n), e.right_eigenvectors(&u, &n), e.left_eigenvectors(&u, &n));
        for i in 0..NV {
            for j in 0..NV {
                let lr: f64 = (0..NV).map(|k| l[i][k] * r[k][j]).sum();
                assert!((lr - f64::from(i == j)).abs() < 1e-10, "D = {D}: (LR)_{i}{j} = {lr}");
            }
        }
        let mut jac = [[0.0; NV]; NV];
        for j in 0..NV {
            let ud: [Dual64; NV] =
                std::array::from_fn(|k| if k == j { Dual64::from(u[k]).derivative() } else { Dual64::from(u[k]) });
            let nd = n.map(Dual64::from);
            let f = e.flux(&ud, &nd);
            for i in 0..NV {
                jac[i][j] = f[i].eps;
            }
        }
        for k in 0..NV {
            for i in 0..NV {
                let ar: f64 = (0..NV).map(|m| jac[i][m] * r[m][k]).sum();
                assert!(
                    (ar - lam[k] * r[i][k]).abs() < 1e-8 * (1.0 + lam[k].abs() * r[i][k].abs()),
                    "D = {D}, wave {k}"
                );
            }
        }
    }
    check::<1, 3>([1.0], [120.0]);
    check::<2, 4>([0.6, 0.8], [120.0, -40.0]);
    check::<3, 5>(unit3(0.7, 2.1), [120.0, -40.0, 75.0]);
    check::<3, 5>([0.0, 0.0, 1.0], [10.0, 20.0, 30.0]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The wave-speed parts (velocity, sound speed) give the largest wave
    /// speed along any vector, of any length, in 1-D, 2-D and 3-D.
    #[test]
    fn wave_speed_parts_give_the_max_wave_speed(
        a in -4.0f64..4.0, b in -5.0f64..5.0, mach in -50.0f64..50.0,
        th in 0.0f64..std::f64::consts::PI, ph in 0.0f64..std::f64::consts::TAU,
        n in prop::array::uniform3(-3.0f64..3.0),
    ) {
        fn check<const D: usize, const NV: usize>(u: [f64; NV], n: [f64; D], e: &Euler<D>) -> Result<(), TestCaseError> {
            let (v, c) = e.wave_speed_parts(&u).expect("Euler splits its wave speed");
            let norm = n.iter().map(|x| x * x).sum::<f64>().sqrt();
            let split = v.iter().zip(&n).map(|(a, b)| a * b).sum::<f64>().abs() + c * norm;
            let direct = e.max_wave_speed(&u, &n);
            prop_assert!((split - direct).abs() <= 1e-13 * direct.abs().max(f64::MIN_POSITIVE), "D = {D}: {split} vs {direct}");
            Ok(())
        }
        let dir = unit3(th, ph);
        let (e1, e2, e3) = (Euler::<1>::new(GAS), Euler::<2>::new(GAS), Euler::<3>::new(GAS));
        check::<1, 3>(state(&e1, a, b, mach, [1.0]), [n[0]], &e1)?;
        check::<2, 4>(state(&e2, a, b, mach, [dir[0], dir[1]]), [n[0], n[1]], &e2)?;
        check::<3, 5>(state(&e3, a, b, mach, dir), n, &e3)?;
    }

    #[test]
    fn consistency_conservation_and_rotational_invariance_2d(
        a in -4.0f64..4.0, b in -5.0f64..5.0, m1 in -50.0f64..50.0, m2 in -50.0f64..50.0,
        c in -4.0f64..4.0, d in -5.0f64..5.0, th in 0.0f64..std::f64::consts::TAU, rot in 0.0f64..std::f64::consts::TAU,
    ) {
        let e = Euler::<2>::new(GAS);
        let ul: [f64; 4] = state(&e, a, b, m1, [th.cos(), th.sin()]);
        let ur: [f64; 4] = state(&e, c, d, m2, [(th + 1.0).cos(), (th + 1.0).sin()]);
        let n = [rot.cos(), rot.sin()];
        let m = [-n[0], -n[1]];
        // Rotation taking e_x to n, applied to momentum.
        let rotate = |u: &[f64; 4], s: f64| [u[0], n[0] * u[1] - s * n[1] * u[2], s * n[1] * u[1] + n[0] * u[2], u[3]];
        for_each_flux!(|name, f| {
            let fx = f.flux(&e, &ul, &ul, &n);
            prop_assert!(close(&fx, &e.flux(&ul, &n), 1e-11), "{name}: consistency {fx:?}");
            let (fa, fb) = (f.flux(&e, &ul, &ur, &n), f.flux(&e, &ur, &ul, &m));
            prop_assert!(fa.iter().all(|x| x.is_finite()), "{name}: not finite {fa:?}");
            let sc = term_scale(&e, &ul, &ur, &n);
            prop_assert!(close_at(&fa, &fb.map(|x| -x), 1e-12, sc), "{name}: conservation {fa:?} vs {fb:?}");
            let local = f.flux(&e, &rotate(&ul, -1.0), &rotate(&ur, -1.0), &[1.0, 0.0]);
            prop_assert!(close_at(&fa, &rotate(&local, 1.0), 1e-12, sc), "{name}: rotation {fa:?} vs {:?}", rotate(&local, 1.0));
        });
    }

    #[test]
    fn consistency_conservation_and_rotational_invariance_3d(
        a in -4.0f64..4.0, b in -5.0f64..5.0, m1 in -50.0f64..50.0, m2 in -50.0f64..50.0,
        c in -4.0f64..4.0, d in -5.0f64..5.0, th in 0.1f64..3.0, ph in 0.0f64..std::f64::consts::TAU, t2 in 0.1f64..3.0, p2 in 0.0f64..std::f64::consts::TAU,
    ) {
        let e = Euler::<3>::new(GAS);
        let ul: [f64; 5] = state(&e, a, b, m1, unit3(th, ph));
        let ur: [f64; 5] = state(&e, c, d, m2, unit3(th + 0.5, ph - 1.0));
        let n = unit3(t2, p2);
        let m = n.map(|x| -x);
        // Orthonormal frame (n, t1, t2): rotating momentum into it and back.
        let t = kinspray::equations::tangents(&n);
        let frame = [n, t[0], t[1]];
        let to_local = |u: &[f64; 5]| {
            let mv: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| frame[i][k] * u[1 + k]).sum());
            [u[0], mv[0], mv[1], mv[2], u[4]]
        };
        let to_global = |u: &[f64; 5]| {
            let mv: [f64; 3] = std::array::from_fn(|k| (0..3).map(|i| frame[i][k] * u[1 + i]).sum());
            [u[0], mv[0], mv[1], mv[2], u[4]]
        };
        for_each_flux!(|name, f| {
            let fx = f.flux(&e, &ul, &ul, &n);
            prop_assert!(close(&fx, &e.flux(&ul, &n), 1e-11), "{name}: consistency");
            let (fa, fb) = (f.flux(&e, &ul, &ur, &n), f.flux(&e, &ur, &ul, &m));
            prop_assert!(fa.iter().all(|x| x.is_finite()), "{name}: not finite {fa:?}");
            let sc = term_scale(&e, &ul, &ur, &n);
            prop_assert!(close_at(&fa, &fb.map(|x| -x), 1e-12, sc), "{name}: conservation");
            let local = f.flux(&e, &to_local(&ul), &to_local(&ur), &[1.0, 0.0, 0.0]);
            prop_assert!(close_at(&fa, &to_global(&local), 1e-12, sc), "{name}: rotation {fa:?} vs {:?}", to_global(&local));
        });
    }

    /// The fused contravariant fluxes of the DG volume term (one pressure for all
    /// directions) agree with the flux along each metric vector, in 2-D and 3-D.
    #[test]
    fn contravariant_fluxes_match_the_flux_along_each_metric_vector(
        a in -4.0f64..4.0, b in -5.0f64..5.0, m1 in 0.0f64..50.0, th in 0.1f64..3.0, ph in 0.0f64..std::f64::consts::TAU,
        g in prop::array::uniform9(-2.0f64..2.0),
    ) {
        let e3 = Euler::<3>::new(GAS);
        let u3: [f64; 5] = state(&e3, a, b, m1, unit3(th, ph));
        let metric3 = [[g[0], g[1], g[2]], [g[3], g[4], g[5]], [g[6], g[7], g[8]]];
        let f3 = e3.flux_contravariant(&u3, &metric3);
        let e2 = Euler::<2>::new(GAS);
        let u2: [f64; 4] = state(&e2, a, b, m1, [th.cos(), th.sin()]);
        let metric2 = [[g[0], g[1]], [g[2], g[3]]];
        let f2 = e2.flux_contravariant(&u2, &metric2);
        for d in 0..3 {
            let scale = e3.flux(&u3, &[1.0, 0.0, 0.0]).iter().chain(&u3).fold(0.0f64, |m, x| m.max(x.abs()));
            prop_assert!(close_at(&f3[d], &e3.flux(&u3, &metric3[d]), 1e-14, scale), "3-D direction {d}");
        }
        for d in 0..2 {
            let scale = e2.flux(&u2, &[1.0, 0.0]).iter().chain(&u2).fold(0.0f64, |m, x| m.max(x.abs()));
            prop_assert!(close_at(&f2[d], &e2.flux(&u2, &metric2[d]), 1e-14, scale), "2-D direction {d}");
        }
    }

    /// Supersonic flow along n (every wave moves right): the upwind solvers return F(u_L).
    #[test]
    fn supersonic_states_are_upwinded(a in -3.0f64..3.0, b in -3.0f64..3.0, m1 in 1.05f64..50.0, m2 in 1.05f64..50.0, dc in -0.3f64..0.3) {
        let e = Euler::<1>::new(GAS);
        let ul: [f64; 3] = state(&e, a, b, m1, [1.0]);
        let ur: [f64; 3] = state(&e, a + dc, b + dc, m2, [1.0]);
        let fl = e.flux(&ul, &[1.0]);
        // Roe-averaged speed is supersonic as well (convex combination argument fails only near M = 1).
        let roe = e.roe_average(&ul, &ur);
        prop_assume!(roe.velocity[0] > roe.sound_speed);
        for (name, f) in [
            ("hll-davis", Hll { speeds: WaveSpeedEstimate::Davis }.flux(&e, &ul, &ur, &[1.0])),
            ("hlle", Hlle.flux(&e, &ul, &ur, &[1.0])),
            ("hllc", Hllc::default().flux(&e, &ul, &ur, &[1.0])),
            ("roe", Roe::default().flux(&e, &ul, &ur, &[1.0])),
            ("godunov", ExactGodunov.flux(&e, &ul, &ur, &[1.0])),
        ] {
            prop_assert!(close(&f, &fl, 1e-10), "{name}: {f:?} vs {fl:?}");
        }
    }

    /// Ranocha's flux conserves entropy: (w_R - w_L) . F = psi_R - psi_L, psi = rho v.n.
    #[test]
    fn ranocha_flux_is_entropy_conservative(
        a in -3.0f64..3.0, b in -3.0f64..3.0, m1 in -5.0f64..5.0, m2 in -5.0f64..5.0, c in -3.0f64..3.0, d in -3.0f64..3.0, th in 0.0f64..std::f64::consts::TAU,
    ) {
        let e = Euler::<2>::new(GAS);
        let ul: [f64; 4] = state(&e, a, b, m1, [1.0, 0.0]);
        let ur: [f64; 4] = state(&e, c, d, m2, [0.0, 1.0]);
        let n = [th.cos(), th.sin()];
        let f = Ranocha.two_point(&e, &ul, &ur, &n);
        let (wl, wr) = (e.entropy_variables(&ul), e.entropy_variables(&ur));
        let lhs: f64 = (0..4).map(|k| (wr[k] - wl[k]) * f[k]).sum();
        let rhs = (ur[1] * n[0] + ur[2] * n[1]) - (ul[1] * n[0] + ul[2] * n[1]);
        let scale: f64 = (0..4).map(|k| (wr[k] * f[k]).abs() + (wl[k] * f[k]).abs()).sum();
        prop_assert!((lhs - rhs).abs() <= 1e-9 * scale, "{lhs} vs {rhs} (scale {scale})");
    }

    /// The Guermond–Popov speed bounds the exact fan (its outermost shock or rarefaction head).
    #[test]
    fn guermond_popov_bounds_the_exact_wave_fan(
        a in -4.0f64..4.0, b in -5.0f64..5.0, m1 in -20.0f64..20.0, m2 in -20.0f64..20.0, c in -4.0f64..4.0, d in -5.0f64..5.0,
        gamma in prop_oneof![Just(1.4), Just(5.0 / 3.0), Just(1.1), Just(2.0)],
    ) {
        let (rl, pl, rr, pr) = (1.2 * 10f64.powf(a), 1e5 * 10f64.powf(b), 1.2 * 10f64.powf(c), 1e5 * 10f64.powf(d));
        let (al, ar) = ((gamma * pl / rl).sqrt(), (gamma * pr / rr).sqrt());
        let (vl, vr) = (m1 * al, m2 * ar);
        let bound = guermond_popov_max_speed(gamma, (rl, vl, pl), (rr, vr, pr));
        let sol = ExactRiemannSolver::new(gamma).solve(RiemannState::new(rl, vl, pl), RiemannState::new(rr, vr, pr));
        prop_assert!(sol.is_ok(), "{sol:?}: {rl:e} {vl:e} {pl:e} | {rr:e} {vr:e} {pr:e}");
        let sol = sol.unwrap();
        // Outermost exact speeds: left wave head and right wave head.
        let (lead_l, lead_r) = match sol.star {
            None => (vl - al, vr + ar),
            Some(st) => {
                let sl = if st.pressure > pl { vl - al * ((gamma + 1.0) / (2.0 * gamma) * st.pressure / pl + (gamma - 1.0) / (2.0 * gamma)).sqrt() } else { vl - al };
                let sr = if st.pressure > pr { vr + ar * ((gamma + 1.0) / (2.0 * gamma) * st.pressure / pr + (gamma - 1.0) / (2.0 * gamma)).sqrt() } else { vr + ar };
                (sl, sr)
            }
        };
        let exact = (-lead_l).max(lead_r).max(0.0);
        prop_assert!(bound >= exact * (1.0 - 1e-12), "gamma {gamma}: bound {bound} < exact {exact}");
    }

    /// A first-order update of three cells with the solver's own wave speeds at CFL 0.5 stays
    /// finite and positive for HLLE, HLLC, Rusanov and LLF with the Guermond–Popov bound.
    #[test]
    fn first_order_update_is_positive_at_extreme_states(
        a in -4.0f64..4.0, b in -5.0f64..5.0, c in -4.0f64..4.0, d in -5.0f64..5.0, g in -4.0f64..4.0, h in -5.0f64..5.0,
        m1 in -50.0f64..50.0, m2 in -50.0f64..50.0, m3 in -50.0f64..50.0,
    ) {
        let e = Euler::<1>::new(GAS);
        let (ul, um, ur): ([f64; 3], [f64; 3], [f64; 3]) = (state(&e, a, b, m1, [1.0]), state(&e, c, d, m2, [1.0]), state(&e, g, h, m3, [1.0]));
        let n = [1.0];
        macro_rules! update {
            ($name:expr, $flux:expr, $speed:expr) => {{
                let (fa, fb) = ($flux.flux(&e, &ul, &um, &n), $flux.flux(&e, &um, &ur, &n));
                let lam: f64 = $speed(&ul, &um).max($speed(&um, &ur));
                let dt_dx = 0.5 / lam;
                let un: [f64; 3] = std::array::from_fn(|k| um[k] - dt_dx * (fb[k] - fa[k]));
                prop_assert!(un.iter().all(|x| x.is_finite()), "{}: {un:?}", $name);
                prop_assert!(un[0] > 0.0 && e.pressure(&un) > 0.0, "{}: rho {} p {}", $name, un[0], e.pressure(&un));
            }};
        }
        let einfeldt = |x: &[f64; 3], y: &[f64; 3]| WaveSpeedEstimate::Einfeldt.max_speed(&e, x, y, &n);
        let naive = |x: &[f64; 3], y: &[f64; 3]| WaveSpeedEstimate::Naive.max_speed(&e, x, y, &n);
        let gp = |x: &[f64; 3], y: &[f64; 3]| WaveSpeedEstimate::GuermondPopov.max_speed(&e, x, y, &n);
        update!("hlle", Hlle, einfeldt);
        update!("hllc", Hllc::default(), einfeldt);
        update!("rusanov", Rusanov, naive);
        update!("llf-guermond-popov", LocalLaxFriedrichs { speeds: WaveSpeedEstimate::GuermondPopov }, gp);
    }
}

#[test]
fn states_are_checked_with_errors_naming_them() {
    let e = Euler::<2>::new(GAS);
    let bad = [1.0, 1e3, 0.0, 1.0]; // kinetic energy exceeds total energy: p < 0
    let err = e.primitive(&bad).unwrap_err();
    assert!(err.reason.contains("pressure") && err.state == bad.to_vec(), "{err}");
    assert!(e.check_state(&[-1.0, 0.0, 0.0, 1.0]).unwrap_err().reason.contains("density"));
    assert!(e.check_state(&[1.0, f64::NAN, 0.0, 1.0]).is_err());
    assert!(e.check_state(&bad).unwrap_err().reason.contains("pressure"));
    assert!(e.check_state(&[1.0, 3.0, 4.0, 12.5]).unwrap_err().reason.contains("pressure")); // p = 0 exactly
    assert!(e.check_state(&[1.0, 3.0, 4.0, 12.5 * (1.0 + 1e-12)]).is_ok());
    assert!(e.check_state(&[1.0, f64::INFINITY, 0.0, 1.0]).unwrap_err().reason.contains("finite"));
    // A dual-number state is admissible only if every derivative part is finite too.
    let dual = |eps: f64| [Dual64::new(1.0, eps), Dual64::from(0.0), Dual64::from(0.0), Dual64::from(3.0)];
    assert!(e.check_state(&dual(1.0)).is_ok());
    assert!(e.check_state(&dual(f64::NAN)).unwrap_err().reason.contains("finite"));
    assert!(e.check_state(&dual(f64::INFINITY)).unwrap_err().reason.contains("finite"));
    assert!(e.sound_speed(&bad).is_err());
    let good: [f64; 4] = prim(&e, 1.2, [10.0, 0.0], 1e5);
    assert!((e.sound_speed(&good).unwrap() - (1.4f64 * 1e5 / 1.2).sqrt()).abs() < 1e-9);
    assert_eq!(
        <Euler<2> as ConservationLaw<2, 4>>::variable_names(&e),
        ["density", "momentum_x", "momentum_y", "total_energy"]
    );
}
