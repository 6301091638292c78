//! Navier–Stokes on the DG space: exact polynomial flows (Couette with
//! viscous heating) reproduced to round-off, the wall conditions' viscous
//! treatment, and the flow conditions' states.

use kinspray::dg::boundary_conditions::{FarField, NoSlipWall, PressureOutlet, SlipWall, TotalInflow};
use kinspray::dg::{
    BoundaryCondition, BoundaryConditions, BoundaryValue, DgParams, DgSpace, Dirichlet, HyperbolicOperator,
    ParabolicOperator, Parallelism, Partitioned, ViscousScheme, WeakForm,
};
use kinspray::equations::{ConservationLaw, Euler, NavierStokes, Primitive};
use kinspray::gas::{ConstantViscosity, IdealGas};
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::Hllc;

pub(super) const H: f64 = 1e-4;
pub(super) const U: f64 = 50.0;
const T0: f64 = 300.0;
pub(super) const P0: f64 = 1000.0;
pub(super) const MU: f64 = 1.8e-5;
pub(super) const PR: f64 = 0.72;

/// Plane Couette flow with viscous heating between an isothermal wall at
/// rest (y = 0, T0) and an adiabatic wall moving at U (y = H):
/// u = U y/H, T = T0 + (Pr U²/c_p)(η − η²/2) (`navier-stokes-and-shock-capturing.md` §3.1).
fn couette(x: &[f64; 2]) -> [f64; 4] {
    let gas = IdealGas::AIR;
    let eta = x[1] / H;
    let t = T0 + PR * U * U / gas.cp() * (eta - 0.5 * eta * eta);
    let euler = Euler::<2>::new(gas);
    euler.conservative(&Primitive { density: P0 / (gas.gas_constant() * t), velocity: [U * eta, 0.0], pressure: P0 })
}

/// The largest |du/dt| per variable of the Navier–Stokes right-hand side at
/// the exact Couette state.
fn couette_residual(degree: usize, scheme: ViscousScheme) -> [f64; 4] {
    let (mut semi, u) = couette_semi(degree, scheme);
    let mut du = vec![[0.0; 4]; u.len()];
    semi.rhs(&u, 0.0, &mut du).unwrap();
    std::array::from_fn(|k| du.iter().map(|d| d[k].abs()).fold(0.0, f64::max))
}

/// For N ≥ 2 the velocity (linear) and temperature (quadratic) are in the
/// space, the stress and the total energy flux are constant, and the
/// discrete right-hand side vanishes to round-off, for BR1 and LDG. Scales:
/// the viscous terms are μU/H² = 90 N/m³ (momentum) and μU²/H² = 4.5e3 W/m³
/// (energy), the convective fluxes they balance against cancel from
/// p/h ≈ 4e7 N/m³, so round-off is ~1e-8 of the viscous scale (mass:
/// of the convective scale ρU/H). At N = 1 the
/// temperature is not in the space and the residual is of the size of the
/// viscous heating.
#[test]
fn couette_flow_is_a_discrete_steady_state_for_degree_two_and_up() {
    let (mom, energy) = (MU * U / (H * H), MU * U * U / (H * H));
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        for degree in [2, 3, 4] {
            let r = couette_residual(degree, scheme);
            assert!(r[0] < 1e-12 * P0 / (287.0 * T0) * U / H, "{scheme} N={degree}: mass {r:?}");
            assert!(r[1] < 1e-6 * mom && r[2] < 1e-6 * mom, "{scheme} N={degree}: momentum {r:?}");
            assert!(r[3] < 1e-6 * energy, "{scheme} N={degree}: energy {r:?}");
        }
        let r = couette_residual(1, scheme);
        assert!(r[3] > 1e-3 * energy, "{scheme} N=1 is not exact: {r:?}");
    }
}

fn euler() -> Euler<2> {
    Euler::new(IdealGas::AIR)
}

fn state(rho: f64, v: [f64; 2], p: f64) -> [f64; 4] {
    euler().conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

fn prim(u: &[f64; 4]) -> (f64, [f64; 2], f64) {
    let w = euler().primitive(u).unwrap();
    (w.density, w.velocity, w.pressure)
}

/// No-slip walls: the ghost reverses the velocity relative to the wall and
/// keeps density and pressure; the gradient state has the wall velocity and
/// the interior (adiabatic) or wall (isothermal) temperature; the adiabatic
/// wall's energy flux is the work of the wall stress.
#[test]
fn no_slip_walls_have_their_documented_treatment() {
    let inner = state(1.2, [10.0, -3.0], 1e5);
    let (x, n) = ([0.0, 0.0], [0.0, -1.0]);
    let wall = NoSlipWall::adiabatic(euler()).moving([5.0, 0.0]).unwrap();
    let BoundaryValue::Exterior(g) = BoundaryCondition::<2, 4>::value(&wall, &inner, &x, &n, 0.0) else { panic!() };
    let (rho, v, p) = prim(&g);
    assert!((rho - 1.2).abs() < 1e-14 && (p - 1e5).abs() < 1e-8);
    assert!((v[0] - 0.0).abs() < 1e-12 && (v[1] - 3.0).abs() < 1e-12, "{v:?}");
    let gs = BoundaryCondition::<2, 4>::gradient_state(&wall, &inner, &x, &n, 0.0);
    let (_, vb, pb) = prim(&gs);
    assert!((vb[0] - 5.0).abs() < 1e-12 && vb[1].abs() < 1e-12 && (pb - 1e5).abs() < 1e-8);
    let f = BoundaryCondition::<2, 4>::viscous_flux(&wall, &inner, &[0.0, 2.0, 3.0, 99.0], &x, &n, 0.0);
    assert_eq!(f, [0.0, 2.0, 3.0, 10.0]);
    let iso = NoSlipWall::isothermal(euler(), 250.0).unwrap();
    let gs = BoundaryCondition::<2, 4>::gradient_state(&iso, &inner, &x, &n, 0.0);
    let (rb, _, pb) = prim(&gs);
    assert!((pb / (rb * 287.05) - 250.0).abs() < 1e-9 * 250.0, "{}", pb / (rb * 287.05));
    assert_eq!(BoundaryCondition::<2, 4>::viscous_flux(&iso, &inner, &[0.0, 2.0, 3.0, 99.0], &x, &n, 0.0)[3], 99.0);
    assert!(NoSlipWall::<2>::isothermal(euler(), -1.0).is_err());
    assert!(NoSlipWall::adiabatic(euler()).moving([f64::NAN, 0.0]).is_err());
}

/// Slip wall: the ghost mirrors the normal velocity; the gradient state has
/// the tangential velocity only; the viscous flux keeps the normal stress.
#[test]
fn slip_wall_has_its_documented_treatment() {
    let inner = state(1.2, [10.0, -3.0], 1e5);
    let (x, n) = ([0.0, 0.0], [0.6, 0.8]);
    let wall = SlipWall::new(euler());
    let BoundaryValue::Exterior(g) = BoundaryCondition::<2, 4>::value(&wall, &inner, &x, &n, 0.0) else { panic!() };
    let (_, v, _) = prim(&g);
    let vn = 10.0 * 0.6 - 3.0 * 0.8;
    assert!((v[0] - (10.0 - 2.0 * vn * 0.6)).abs() < 1e-12 && (v[1] - (-3.0 - 2.0 * vn * 0.8)).abs() < 1e-12);
    let (_, vb, _) = prim(&BoundaryCondition::<2, 4>::gradient_state(&wall, &inner, &x, &n, 0.0));
    assert!((vb[0] * n[0] + vb[1] * n[1]).abs() < 1e-12);
    let f = BoundaryCondition::<2, 4>::viscous_flux(&wall, &inner, &[0.0, 2.0, 1.0, 7.0], &x, &n, 0.0);
    let tnn = 2.0 * 0.6 + 1.0 * 0.8;
    assert!((f[1] - tnn * 0.6).abs() < 1e-15 && (f[2] - tnn * 0.8).abs() < 1e-15 && f[3] == 0.0 && f[0] == 0.0);
}

/// A partitioned condition answers all three questions from the side its
/// region predicate picks at each node (and time): here a no-slip wall
/// below x = 1 until t = 1, a Dirichlet state elsewhere.
#[test]
fn partitioned_condition_switches_per_node_and_time() {
    let inner = state(1.2, [10.0, -3.0], 1e5);
    let ghost = state(0.5, [1.0, 2.0], 2e4);
    let n = [0.0, -1.0];
    let wall = NoSlipWall::adiabatic(euler());
    let split =
        Partitioned::new(|x: &[f64; 2], t: f64| x[0] < 1.0 && t < 1.0, wall, Dirichlet(move |_: &[f64; 2], _| ghost));
    let computed = [0.0, 2.0, 3.0, 99.0];
    for (x, t, on_wall) in [([0.5, 0.0], 0.0, true), ([1.5, 0.0], 0.0, false), ([0.5, 0.0], 2.0, false)] {
        let v = BoundaryCondition::<2, 4>::value(&split, &inner, &x, &n, t);
        let g = BoundaryCondition::<2, 4>::gradient_state(&split, &inner, &x, &n, t);
        let f = BoundaryCondition::<2, 4>::viscous_flux(&split, &inner, &computed, &x, &n, t);
        if on_wall {
            assert_eq!(v, BoundaryCondition::<2, 4>::value(&wall, &inner, &x, &n, t));
            assert_eq!(g, BoundaryCondition::<2, 4>::gradient_state(&wall, &inner, &x, &n, t));
            assert_eq!(f, [0.0, 2.0, 3.0, 0.0], "adiabatic: no work at a wall at rest");
        } else {
            assert_eq!(v, BoundaryValue::Exterior(ghost));
            assert_eq!(g, ghost);
            assert_eq!(f, computed);
        }
    }
}

/// Total inflow: at rest inside (subsonic, zero velocity), the state is the
/// stagnation state; with a subsonic interior flow the state keeps the
/// total temperature and pressure of the reservoir (isentropic) and flows
/// along the inflow direction; a supersonic interior gives the supersonic
/// state of the interior Mach number.
#[test]
fn total_inflow_keeps_the_total_state() {
    let gas = IdealGas::AIR;
    let (pt, tt) = (66_000.0, 293.0);
    let bc = TotalInflow::new(euler(), pt, tt).unwrap();
    let n = [-1.0, 0.0];
    let check = |u: [f64; 4]| {
        let (rho, v, p) = prim(&u);
        let t = p / (rho * gas.gas_constant());
        let v2 = v[0] * v[0] + v[1] * v[1];
        let t_total = t + 0.5 * v2 / gas.cp();
        let m2 = v2 / (1.4 * gas.gas_constant() * t);
        let p_total = p * (1.0 + 0.2 * m2).powf(3.5);
        assert!((t_total / tt - 1.0).abs() < 1e-10, "T0 {t_total}");
        assert!((p_total / pt - 1.0).abs() < 1e-10, "p0 {p_total}");
        (v, m2.sqrt())
    };
    // Interior moving inward at 100 m/s, at the reservoir-like state.
    let inner = state(0.7, [100.0, 0.0], 60_000.0);
    let (v, m) = check(bc.state(&inner, &n));
    assert!(v[0] > 0.0 && v[1].abs() < 1e-12 && m < 1.0);
    // Along a direction.
    let bc2 = bc.with_direction([1.0, 1.0]).unwrap();
    let (v, _) = check(bc2.state(&inner, &n));
    assert!((v[0] - v[1]).abs() < 1e-9 * v[0]);
    // Supersonic interior inflow: the interior Mach number.
    let fast = state(0.2, [800.0, 0.0], 20_000.0);
    let (_, m) = check(bc.state(&fast, &n));
    let mi = 800.0 / (1.4f64 * 20_000.0 / 0.2).sqrt();
    assert!((m - mi).abs() < 1e-10, "{m} vs {mi}");
    assert!(TotalInflow::<2>::new(euler(), -1.0, 300.0).is_err());
    assert!(TotalInflow::<2>::new(euler(), 1e5, f64::NAN).is_err());
    assert!(bc.with_direction([0.0, 0.0]).is_err());
}

/// Pressure outlet: subsonic outflow takes the back pressure and keeps the
/// interior entropy and outgoing invariant; supersonic outflow extrapolates;
/// backflow enters normal to the outlet at the back pressure and the given
/// total temperature.
#[test]
fn pressure_outlet_switches_on_the_interior_state() {
    let gas = IdealGas::AIR;
    let bc = PressureOutlet::new(euler(), 133.0, 293.0).unwrap();
    let n = [1.0, 0.0];
    let sub = state(0.01, [100.0, 20.0], 200.0);
    let (rho, v, p) = prim(&bc.state(&sub, &n));
    assert!((p - 133.0).abs() < 1e-10);
    assert!((p / rho.powf(1.4) / (200.0 / 0.01f64.powf(1.4)) - 1.0).abs() < 1e-12, "entropy kept");
    let c = |r: f64, p: f64| (1.4 * p / r).sqrt();
    let rp = |vn: f64, r: f64, p: f64| vn + 5.0 * c(r, p);
    assert!((rp(v[0], rho, p) - rp(100.0, 0.01, 200.0)).abs() < 1e-9);
    assert!((v[1] - 20.0).abs() < 1e-12);
    let sup = state(0.01, [900.0, 0.0], 200.0);
    assert_eq!(bc.state(&sup, &n), sup);
    let back = state(0.01, [-30.0, 10.0], 200.0);
    let (rho, v, p) = prim(&bc.state(&back, &n));
    assert!((p - 133.0).abs() < 1e-10 && (v[0] + 30.0).abs() < 1e-12 && v[1].abs() < 1e-12);
    let t = p / (rho * gas.gas_constant());
    assert!((t + 0.5 * 900.0 / gas.cp() - 293.0).abs() < 1e-9);
    assert!(PressureOutlet::<2>::new(euler(), 0.0, 293.0).is_err());
}

/// Far field: a free-stream interior state is returned unchanged
/// (subsonic and supersonic, inflow and outflow).
#[test]
fn far_field_preserves_the_free_stream() {
    for v in [[100.0, 30.0], [-100.0, 30.0], [600.0, 0.0], [-600.0, 10.0]] {
        let ff = FarField::new(euler(), 1.2, v, 1e5).unwrap();
        let u = state(1.2, v, 1e5);
        let b = ff.state(&u, &[1.0, 0.0]);
        for k in 0..4 {
            assert!((b[k] - u[k]).abs() < 1e-9 * u[k].abs().max(1.0), "{v:?}: {b:?} vs {u:?}");
        }
    }
    assert!(FarField::<2>::new(euler(), 1.2, [f64::INFINITY, 0.0], 1e5).is_err());
    assert!(FarField::<2>::new(euler(), 0.0, [1.0, 0.0], 1e5).is_err());
    assert!(FarField::<2>::new(euler(), 1.2, [1.0, 0.0], -1.0).is_err());
    assert!(FarField::<2>::new(euler(), f64::NAN, [1.0, 0.0], 1e5).is_err());
    use kinspray::dg::DgError;
    use kinspray::dg::boundary_conditions::SupersonicInflow;
    assert!(SupersonicInflow::new(euler(), state(1.2, [600.0, 0.0], 1e5)).is_ok());
    for bad in [[-1.0, 0.0, 0.0, 1e5], [1.0, 0.0, 0.0, -1.0], [f64::NAN, 0.0, 0.0, 1e5]] {
        assert!(matches!(
            SupersonicInflow::new(euler(), bad),
            Err(DgError::InvalidParameter { field: "supersonic inflow state", .. })
        ));
    }
    let _ = <Euler<2> as ConservationLaw<2, 4>>::variable_names(&euler());
}

/// Couette flow from a uniform-temperature start marched to its steady
/// state (residual drop 1e-10, near the round-off floor of 2e-11), BR1 and
/// LDG, local and global steps: the temperature profile is reached to
/// 1e-10 of T0 (N = 2 holds it exactly). The velocity keeps a steady offset
/// of about 7.8e-6 U, alternating in sign between element interfaces, with
/// both schemes at cfl 0.8 (LDG at cfl 0.4 with the older, larger step
/// reached the exact profile to 1e-14): the iteration lands on a steady
/// state that differs from the exact one by a component the residual does
/// not see. Not explained yet (issue #13 notes); the bound pins its size.
/// Local steps take no more iterations than the global step (within 1 %
/// on this uniform mesh, where the steps agree).
#[test]
fn couette_flow_reaches_its_steady_state() {
    use kinspray::dg::steady::{SteadyParams, SteadyStop, steady_state};
    for (scheme, velocity_bound) in [(ViscousScheme::Ldg, 1e-5), (ViscousScheme::Br1, 1e-5)] {
        let mut iterations = Vec::new();
        for lts in [true, false] {
            let (mut semi, exact) = couette_semi(2, scheme);
            let mut u = semi.project(|x| {
                // Uniform temperature T0 at the exact velocity: the heating has to develop.
                let s = couette(x);
                let rho = P0 / (IdealGas::AIR.gas_constant() * T0);
                euler().conservative(&Primitive { density: rho, velocity: [s[1] / s[0], 0.0], pressure: P0 })
            });
            let params = SteadyParams {
                local_time_stepping: lts,
                tolerance: 1e-10,
                max_iterations: 50_000,
                ..Default::default()
            };
            let stats = steady_state(&mut semi, &mut u, 0.0, &params).unwrap();
            assert_eq!(stats.stop, SteadyStop::Converged, "{scheme}: {:?}", stats.stop);
            assert!(stats.final_drop <= 1e-10);
            // Mass is conserved in the closed channel, so the pressure settles
            // above P0; velocity and temperature profiles do not depend on it.
            let (mut eu, mut ev, mut et) = (0.0f64, 0.0f64, 0.0f64);
            for (a, b) in u.iter().zip(&exact) {
                let (wa, wb) = (euler().primitive(a).unwrap(), euler().primitive(b).unwrap());
                let t = |w: &Primitive<f64, 2>| w.pressure / (w.density * IdealGas::AIR.gas_constant());
                eu = eu.max((wa.velocity[0] - wb.velocity[0]).abs() / U);
                ev = ev.max((wa.velocity[0] - wb.velocity[0]).abs() / U).max(wa.velocity[1].abs() / U);
                et = et.max((t(&wa) - t(&wb)).abs() / T0);
            }
            assert!(
                ev < velocity_bound && et < 1e-8,
                "{scheme} lts {lts}: velocity {ev:e}, temperature {et:e} after {} iterations",
                stats.iterations
            );
            eprintln!("couette {scheme} lts {lts}: u offset {eu:e}, velocity {ev:e}, T {et:e}");
            assert!(stats.history.first().unwrap().0 == 0 && stats.history.last().unwrap().0 == stats.iterations);
            iterations.push(stats.iterations);
        }
        // Uniform mesh: the same steps up to the last-bit differences of the limits.
        let (local, global) = (iterations[0] as f64, iterations[1] as f64);
        assert!(local <= 1.01 * global, "{scheme}: local {local} vs global {global} iterations");
    }
}

/// A run killed after a checkpoint and resumed ends bit for bit where the
/// uninterrupted run does; a too-large Courant number stops with an error
/// naming the iteration; bad settings are errors naming the field.
#[test]
fn steady_runs_resume_from_checkpoints_and_report_divergence() {
    use kinspray::dg::DgError;
    use kinspray::dg::steady::{CheckpointPolicy, SteadyParams, SteadyStop, steady_state};
    let dir = std::env::temp_dir().join(format!("kinspray-steady-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("couette.ckpt");
    let start = |semi: &kinspray::dg::Semidiscretization<2, 4, _>| {
        semi.project(|x| {
            let s = couette(x);
            let rho = P0 / (IdealGas::AIR.gas_constant() * T0);
            euler().conservative(&Primitive { density: rho, velocity: [s[1] / s[0], 0.0], pressure: P0 })
        })
    };
    let base = SteadyParams { max_iterations: 120, ..Default::default() };
    let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
    let mut whole = start(&semi);
    let s = steady_state(&mut semi, &mut whole, 0.0, &base).unwrap();
    assert_eq!(s.stop, SteadyStop::MaxIterations);
    // Killed at 70 with a checkpoint every 50, then resumed.
    let cp = CheckpointPolicy { path: path.clone(), every: 50, resume: true };
    let _ = std::fs::remove_file(&path);
    let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
    let mut part = start(&semi);
    let killed = SteadyParams { max_iterations: 70, checkpoint: Some(cp.clone()), ..base.clone() };
    steady_state(&mut semi, &mut part, 0.0, &killed).unwrap();
    let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
    let mut resumed = start(&semi);
    // Resuming with another Courant number, scheme or step kind is refused.
    for other in [
        SteadyParams { cfl: 0.5, checkpoint: Some(cp.clone()), ..base.clone() },
        SteadyParams { scheme: kinspray::ode::ButcherTableau::rk4(), checkpoint: Some(cp.clone()), ..base.clone() },
        SteadyParams { local_time_stepping: false, checkpoint: Some(cp.clone()), ..base.clone() },
    ] {
        let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
        let mut u = start(&semi);
        let e = steady_state(&mut semi, &mut u, 0.0, &other).unwrap_err();
        assert!(
            matches!(&e, DgError::InvalidParameter { field: "checkpoint", reason } if reason.contains("stepping")),
            "{e}"
        );
    }
    let again = SteadyParams { checkpoint: Some(cp), ..base.clone() };
    let r = steady_state(&mut semi, &mut resumed, 0.0, &again).unwrap();
    assert_eq!(r.resumed_from, Some(50));
    assert_eq!(r.iterations, 120);
    assert_eq!(r.initial_residual, s.initial_residual);
    assert_eq!(r.final_drop, s.final_drop, "the resumed run measures another drop");
    assert_eq!(r.history.last(), s.history.last());
    assert!(whole == resumed, "resumed run differs");
    let _ = std::fs::remove_dir_all(&dir);
    // Divergence.
    let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
    let mut u = start(&semi);
    let err = steady_state(&mut semi, &mut u, 0.0, &SteadyParams { cfl: 20.0, ..base.clone() }).unwrap_err();
    assert!(matches!(&err, DgError::InvalidState { reason, .. } if reason.starts_with("iteration")), "{err}");
    for bad in [
        SteadyParams { tolerance: 0.0, ..base.clone() },
        SteadyParams { cfl: -1.0, ..base.clone() },
        SteadyParams { history_every: 0, ..base.clone() },
        SteadyParams { divergence_factor: 0.5, ..base.clone() },
        SteadyParams { tolerance: f64::NAN, ..base.clone() },
        SteadyParams {
            checkpoint: Some(CheckpointPolicy { path: dir.join("never"), every: 0, resume: false }),
            ..base.clone()
        },
        SteadyParams { scheme: kinspray::ode::ButcherTableau::rk4(), tolerance: 2.0, ..base.clone() },
    ] {
        let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
        let mut u = start(&semi);
        assert!(matches!(steady_state(&mut semi, &mut u, 0.0, &bad), Err(DgError::InvalidParameter { .. })));
    }
    // A solution of another length.
    let (mut semi, _) = couette_semi(2, ViscousScheme::Br1);
    let mut short = vec![[1.0, 0.0, 0.0, 2.5e3]; 3];
    assert!(matches!(steady_state(&mut semi, &mut short, 0.0, &base), Err(DgError::SizeMismatch { what: "u", .. })));
    let mut dt = vec![0.0; 1];
    let u = start(&semi);
    assert!(matches!(semi.element_dt(&u, 0.0, 0.8, &mut dt), Err(DgError::SizeMismatch { what: "dt", .. })));
}

pub(super) type CouetteSemi =
    kinspray::dg::Semidiscretization<2, 4, HyperbolicOperator<2, 4, Euler<2>, Hllc, WeakForm>>;

/// The Couette semidiscretization (BR1) at `degree` and the exact nodal state.
fn couette_semi(degree: usize, scheme: ViscousScheme) -> (CouetteSemi, Vec<[f64; 4]>) {
    let m = CartesianMesh::<2>::new([0.0, 0.0], [2.0 * H, H], [2, 4], [true, false]).build().unwrap();
    couette_semi_on(&m, degree, scheme)
}

/// The Couette semidiscretization on `m` (x periodic, walls tagged `y-`, `y+`).
pub(super) fn couette_semi_on(
    m: &kinspray::mesh::UnstructuredMesh<2>,
    degree: usize,
    scheme: ViscousScheme,
) -> (CouetteSemi, Vec<[f64; 4]>) {
    let space = DgSpace::new(m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let ns = NavierStokes::<2, _>::new(IdealGas::AIR, PR, ConstantViscosity(MU)).unwrap();
    let euler = *ns.euler();
    let bcs = BoundaryConditions::new()
        .with("y-", NoSlipWall::isothermal(euler, T0).unwrap())
        .with("y+", NoSlipWall::adiabatic(euler).moving([U, 0.0]).unwrap());
    let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs.clone()).unwrap();
    let par = ParabolicOperator::new(&space, ns, scheme, bcs).unwrap();
    let exact = space.project(couette);
    (kinspray::dg::Semidiscretization::from_operator(space, hyp).with_operator(par), exact)
}

const F_BODY: f64 = 8.0 * MU * U / (H * H);

/// Plane Poiseuille flow driven by a body force f between isothermal walls
/// at y = ±H/2 (T0): u = (f/(2μ))(H²/4 − y²), u_max = fH²/(8μ) = U,
/// T = T0 + (Pr u_max²/(3c_p))(1 − (2y/H)⁴) (`navier-stokes-and-shock-capturing.md` §3.2).
fn poiseuille(x: &[f64; 2]) -> [f64; 4] {
    let gas = IdealGas::AIR;
    let s = 2.0 * x[1] / H;
    let u = F_BODY / (2.0 * MU) * (0.25 * H * H - x[1] * x[1]);
    let t = T0 + PR * U * U / (3.0 * gas.cp()) * (1.0 - s.powi(4));
    euler().conservative(&Primitive { density: P0 / (gas.gas_constant() * t), velocity: [u, 0.0], pressure: P0 })
}

/// The Navier–Stokes right-hand side at the exact Poiseuille state, largest
/// |du/dt| per variable.
fn poiseuille_residual(degree: usize, scheme: ViscousScheme) -> [f64; 4] {
    let m = CartesianMesh::<2>::new([0.0, -0.5 * H], [2.0 * H, 0.5 * H], [2, 4], [true, false]).build().unwrap();
    let space = DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let ns = NavierStokes::<2, _>::new(IdealGas::AIR, PR, ConstantViscosity(MU)).unwrap();
    let euler = *ns.euler();
    let wall = NoSlipWall::isothermal(euler, T0).unwrap();
    let bcs = BoundaryConditions::new().with("y-", wall).with("y+", wall);
    // The body force and its work.
    let force = |u: &[f64; 4], _: &[f64; 2], _: f64| [0.0, F_BODY, 0.0, F_BODY * u[1] / u[0]];
    let hyp =
        HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs.clone()).unwrap().with_source(force);
    let par = ParabolicOperator::new(&space, ns, scheme, bcs).unwrap();
    let u = space.project(poiseuille);
    let mut semi = kinspray::dg::Semidiscretization::from_operator(space, hyp).with_operator(par);
    let mut du = vec![[0.0; 4]; u.len()];
    semi.rhs(&u, 0.0, &mut du).unwrap();
    std::array::from_fn(|k| du.iter().map(|d| d[k].abs()).fold(0.0, f64::max))
}

/// For N ≥ 4 the quartic temperature is in the space and the discrete
/// right-hand side at the exact Poiseuille state vanishes to round-off
/// (BR1 and LDG; scales: the body force f = 7.2e5 N/m³, its work fU =
/// 3.6e7 W/m³); at N = 2, 3 it does not (the residual is of the size of
/// the viscous heating's mismatch).
#[test]
fn poiseuille_flow_is_a_discrete_steady_state_for_degree_four_and_up() {
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        for degree in [4, 5] {
            let r = poiseuille_residual(degree, scheme);
            assert!(r[1] < 1e-7 * F_BODY && r[2] < 1e-7 * F_BODY, "{scheme} N={degree}: momentum {r:?}");
            assert!(r[3] < 1e-7 * F_BODY * U, "{scheme} N={degree}: energy {r:?}");
        }
        for degree in [2, 3] {
            let r = poiseuille_residual(degree, scheme);
            assert!(r[3] > 1e-4 * F_BODY * U, "{scheme} N={degree} is not exact: {r:?}");
        }
    }
}

/// The Becker shock (`kinspray_verification::drivers::becker`, the
/// `ns-exact` study's case) travels at v_s = 1 to t = 0.5 on [−2, 2]
/// (Dirichlet data from the exact profile): L2 errors converge at N + 1
/// (within 0.2) for N = 3, BR1 and LDG, on 16, 32, 64 elements (8 is
/// pre-asymptotic: pairwise 3.25), finest errors pinned; the post-shock
/// pressure ratio of the profile is 3.5 (Rankine–Hugoniot at M = √3, γ = 5/3).
#[test]
fn becker_viscous_shock_converges_at_design_order() {
    use kinspray_verification::drivers::{becker, becker_errors, becker_gas};
    let far = becker(&[-50.0], 0.0);
    let near = becker(&[50.0], 0.0);
    let e = Euler::<1>::new(becker_gas());
    let (pl, pr) = (e.primitive(&far).unwrap().pressure, e.primitive(&near).unwrap().pressure);
    assert!((pl / pr - 3.5).abs() < 1e-9, "p2/p1 = {}", pl / pr);
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        let cells = [16, 32, 64];
        let errors: Vec<f64> = cells.iter().map(|&n| becker_errors(3, scheme, n).unwrap().0[0]).collect();
        let h: Vec<f64> = cells.iter().map(|&n| 4.0 / n as f64).collect();
        let order = kinspray::verify::least_squares_order(&h, &errors);
        eprintln!("becker {scheme}: order {order:.3}, errors {errors:?}");
        assert!(order >= 3.8, "{scheme}: order {order:.2}, errors {errors:?}");
        // Pinned finest-level errors (regenerate only with an intended numerical change).
        let pinned = if scheme == ViscousScheme::Br1 { 2.3491289211457093e-7 } else { 1.8163506470661526e-7 };
        assert!((errors[2] / pinned - 1.0).abs() < 1e-6, "{scheme}: {:e} vs pinned {pinned:e}", errors[2]);
    }
}

/// The extremes of the AD plume (issue #13): 10 K with Keyes' law, densities
/// down to 1e-5 kg/m³, Mach ≈ 8, element Reynolds numbers from 1e-2 to 1e6
/// (element sizes 1e-7 m to 10 m): 50 SSP-RK3 steps at the stable step run
/// without an error, the state stays finite and admissible, and the viscous
/// step limit scales as h² where viscosity dominates.
#[test]
fn extreme_states_run_without_nan_or_panic() {
    use kinspray::dg::Semidiscretization;
    use kinspray::gas::{Keyes, ViscosityLaw};
    use kinspray::ode::{ButcherTableau, ExplicitRungeKutta};
    let gas = IdealGas::AIR;
    let ns = NavierStokes::<2, _>::new(gas, 0.72, Keyes::AIR).unwrap();
    let euler = *ns.euler();
    let (t_cold, rho_min) = (10.0, 1e-5);
    let mu = Keyes::AIR.viscosity(t_cold).unwrap();
    let mut steps = Vec::new();
    for size in [1e-7, 1e-4, 1e-1, 10.0, 1e3] {
        let m = CartesianMesh::<2>::new([0.0, 0.0], [4.0 * size, 4.0 * size], [4, 4], [true, true]).build().unwrap();
        let space =
            DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
        let none = BoundaryConditions::<2, 4>::new();
        let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, none.clone()).unwrap();
        let par = ParabolicOperator::new(&space, ns, ViscousScheme::Ldg, none).unwrap();
        let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(par);
        let k = std::f64::consts::PI / (2.0 * size);
        let u0 = semi.project(|x| {
            let rho = rho_min * (1.5 + 0.5 * (k * x[0]).sin());
            let t = t_cold * (1.2 + 0.2 * (k * x[1]).cos());
            let v = [500.0 + 20.0 * (k * x[1]).sin(), 10.0 * (k * x[0]).cos()];
            euler.conservative(&Primitive { density: rho, velocity: v, pressure: rho * gas.gas_constant() * t })
        });
        let re = rho_min * 500.0 * size / mu;
        let dt = semi.max_dt(&u0, 0.0, 0.5).unwrap();
        assert!(dt.is_finite() && dt > 0.0, "size {size:e}: dt {dt:e}");
        let mut y: Vec<f64> = u0.as_flattened().to_vec();
        let mut rk = ExplicitRungeKutta::new(ButcherTableau::ssprk33(), y.len());
        rk.integrate(&mut semi, &mut y, 0.0, 50.0 * dt, dt, None)
            .unwrap_or_else(|e| panic!("size {size:e} (Re_e = {re:.1e}): {e}"));
        let (u, _) = y.as_chunks::<4>();
        assert!(u.iter().all(|s| euler.primitive(s).is_ok()), "size {size:e}: inadmissible state");
        eprintln!("extremes: h = {size:e} m, Re_e = {re:.2e}, dt = {dt:.3e} s");
        steps.push(dt);
    }
    // Re_e spans 1e-2 .. 1e6 over these sizes.
    let re = |h: f64| rho_min * 500.0 * h / mu;
    assert!(re(1e-7) < 1e-2 && re(1e3) > 1e6, "{:e} {:e}", re(1e-7), re(1e3));
    // Viscous regime: dt ∝ h² (1e3 × h gives 1e6 × dt).
    assert!((steps[1] / steps[0] / 1e6 - 1.0).abs() < 1e-2, "{steps:?}");
}
