//! The exact Riemann solver (issue #3, item 4) against Toro's published star
//! states (Toro 2009, *Riemann Solvers and Numerical Methods for Fluid
//! Dynamics*, 3rd ed., Table 4.3: tests 1–5, gamma = 1.4) and the `[calc]`
//! anchors of `docs/reference-values.md` (Shock-tube anchors) (Sod, Lax, Leblanc).

use kinspray::riemann::{ExactRiemannSolver, RiemannError, RiemannState, Wave};

fn s(rho: f64, u: f64, p: f64) -> RiemannState<f64> {
    RiemannState::new(rho, u, p)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn star_states_match_toro_table_4_3() {
    let solver = ExactRiemannSolver::new(1.4);
    // (left, right, p*, u*, rho*L, rho*R), Toro Table 4.3 (5-6 significant digits).
    let cases = [
        (s(1.0, 0.0, 1.0), s(0.125, 0.0, 0.1), 0.30313, 0.92745, 0.42632, 0.26557),
        (s(1.0, -2.0, 0.4), s(1.0, 2.0, 0.4), 0.00189, 0.0, 0.02185, 0.02185),
        (s(1.0, 0.0, 1000.0), s(1.0, 0.0, 0.01), 460.894, 19.5975, 0.57506, 5.99924),
        (s(1.0, 0.0, 0.01), s(1.0, 0.0, 100.0), 46.0950, -6.19633, 5.99242, 0.57511),
        (s(5.99924, 19.5975, 460.894), s(5.99242, -6.19633, 46.0950), 1691.64, 8.68975, 14.2823, 31.0426),
    ];
    for (k, (l, r, p, u, rl, rr)) in cases.into_iter().enumerate() {
        let st = solver.solve(l, r).unwrap().star.unwrap();
        let tol = 1e-4 * 5.0; // table rounding
        assert!(rel(st.pressure, p) < if k == 1 { 3e-3 } else { tol }, "test {}: p* {}", k + 1, st.pressure);
        assert!((st.velocity - u).abs() < tol * (1.0 + u.abs()), "test {}: u* {}", k + 1, st.velocity);
        assert!(rel(st.density_left, rl) < tol && rel(st.density_right, rr) < tol, "test {}: {st:?}", k + 1);
        assert!(st.iterations <= 10, "test {}: {} Newton iterations", k + 1, st.iterations);
    }
}

#[test]
fn sod_lax_leblanc_and_the_wave_structure() {
    // docs/reference-values.md (shock-tube anchors) [C]: Sod shock 1.75216, rarefaction head -1.18322, tail -0.07027.
    let sod = ExactRiemannSolver::new(1.4).solve(s(1.0, 0.0, 1.0), s(0.125, 0.0, 0.1)).unwrap();
    let st = sod.star.unwrap();
    assert_eq!((st.left_wave, st.right_wave), (Wave::Rarefaction, Wave::Shock));
    let at = |xi: f64| sod.sample(xi);
    assert_eq!(at(-1.18322 - 1e-4), s(1.0, 0.0, 1.0));
    assert!(at(-1.18322 + 1e-3).density < 1.0 && at(-0.07027 - 1e-3).density > st.density_left);
    assert!((at(-0.07027 + 1e-3).density - st.density_left).abs() < 1e-14);
    assert!((at(1.75216 - 1e-4).density - st.density_right).abs() < 1e-14);
    assert_eq!(at(1.75216 + 1e-4), s(0.125, 0.0, 0.1));
    // The fan is continuous at its head and tail.
    let (head, tail) = (-(1.4f64).sqrt(), st.velocity - (1.4 * st.pressure / st.density_left).sqrt());
    assert!(rel(at(head + 1e-12).pressure, 1.0) < 1e-10 && rel(at(tail - 1e-12).pressure, st.pressure) < 1e-10);
    // Rankine-Hugoniot across the right shock: mass flux continuity in the shock frame.
    let shock = 1.75216;
    assert!(rel(0.125 * (0.0 - shock), st.density_right * (st.velocity - shock)) < 1e-5);

    // Lax: p* = 2.4661, u* = 1.52872, rho*L = 0.34457, rho*R = 1.30408.
    let lax = ExactRiemannSolver::new(1.4).solve(s(0.445, 0.698, 3.528), s(0.5, 0.0, 0.571)).unwrap();
    let st = lax.star.unwrap();
    assert!(rel(st.pressure, 2.4661) < 1e-4 && rel(st.velocity, 1.52872) < 1e-4);
    assert!(rel(st.density_left, 0.34457) < 1e-4 && rel(st.density_right, 1.30408) < 1e-4);

    // Leblanc (gamma = 5/3): p* = 5.156e-4, u* = 0.62184, rho*L = 0.05408, rho*R ~ 0.004.
    let g = 5.0 / 3.0;
    let leb = ExactRiemannSolver::new(g).solve(s(1.0, 0.0, (g - 1.0) * 0.1), s(1e-3, 0.0, (g - 1.0) * 1e-10)).unwrap();
    let st = leb.star.unwrap();
    assert!(rel(st.pressure, 5.156e-4) < 2e-4 && rel(st.velocity, 0.62184) < 1e-4, "{st:?}");
    assert!(rel(st.density_left, 0.05408) < 2e-4 && rel(st.density_right, 0.004) < 1e-2, "{st:?}");
}

#[test]
fn vacuum_states_and_vacuum_generation() {
    let solver = ExactRiemannSolver::new(1.4);
    let g = 1.4f64;
    // Generation: u_R - u_L = 10 > 2 (a_L + a_R)/(gamma - 1) = 10 sqrt(1.4) * 0.4 / ... -> vacuum in the middle.
    let (l, r) = (s(1.0, -5.0, 0.4), s(1.0, 5.0, 0.4));
    let a = (g * 0.4f64).sqrt();
    assert!(10.0 >= 2.0 * 2.0 * a / (g - 1.0));
    let sol = solver.solve(l, r).unwrap();
    assert!(sol.star.is_none());
    let mid = sol.sample(0.0);
    assert_eq!((mid.density, mid.pressure), (0.0, 0.0));
    assert_eq!(sol.sample(-5.0 - a - 1e-9), l);
    let left_tail = -5.0 + 2.0 * a / (g - 1.0);
    assert!(sol.sample(left_tail - 1e-6).density > 0.0 && sol.sample(left_tail + 1e-6).density == 0.0);
    // Right vacuum: the left rarefaction runs into it, its tail moves at u_L + 2 a_L / (gamma - 1).
    let sol = solver.solve(s(1.0, 0.0, 1.0), s(0.0, 0.0, 0.0)).unwrap();
    let tail = 2.0 * g.sqrt() / (g - 1.0);
    assert!(sol.sample(tail - 1e-6).density > 0.0 && sol.sample(tail - 1e-6).density < 1e-12);
    assert_eq!(sol.sample(tail + 1e-6).density, 0.0);
    assert_eq!(sol.sample(-g.sqrt() - 1e-9), s(1.0, 0.0, 1.0));
    // Left vacuum, mirrored.
    let sol = solver.solve(s(0.0, 0.0, 0.0), s(1.0, 0.0, 1.0)).unwrap();
    let m = sol.sample(-tail + 1e-6);
    assert!(m.density > 0.0 && m.velocity < 0.0);
    assert_eq!(sol.sample(-tail - 1e-6).density, 0.0);
    // The fan state is consistent: isentropic, p / rho^gamma constant.
    let w = sol.sample(-1.0);
    assert!(rel(w.pressure / w.density.powf(g), 1.0) < 1e-12);
}

#[test]
fn invalid_input_is_an_error_not_a_nan() {
    let solver = ExactRiemannSolver::new(1.4);
    let e = solver.solve(s(1.0, 0.0, -1.0), s(1.0, 0.0, 1.0)).unwrap_err();
    assert!(matches!(e, RiemannError::InvalidState { side: "left", quantity: "pressure", .. }), "{e}");
    let e = solver.solve(s(1.0, 0.0, 1.0), s(f64::NAN, 0.0, 1.0)).unwrap_err();
    assert!(matches!(e, RiemannError::InvalidState { side: "right", quantity: "density", .. }));
    assert!(solver.solve(s(0.0, 0.0, 1.0), s(1.0, 0.0, 1.0)).is_err(), "vacuum with pressure");
    assert!(solver.solve(s(1.0, 0.0, 0.0), s(1.0, 0.0, 1.0)).is_err(), "zero pressure, positive density");
    assert!(e.to_string().contains("right"));
}

#[test]
fn extreme_ratios_converge() {
    // Pressure ratios up to 1e10 and density ratios up to 1e8 (SI magnitudes): finite star states.
    let solver = ExactRiemannSolver::new(1.4);
    for (pl, pr, rl, rr, du) in
        [(1e10, 1.0, 1.0, 1e-8, 0.0), (1e5, 1e-5, 1e3, 1e-5, 10.0), (1.0, 1e10, 1e8, 1.0, -50.0)]
    {
        let st = solver.solve(s(rl, 0.0, pl), s(rr, du, pr)).unwrap().star.unwrap();
        assert!(st.pressure.is_finite() && st.pressure > 0.0 && st.velocity.is_finite(), "{st:?}");
        assert!(st.density_left > 0.0 && st.density_right > 0.0);
    }
}
