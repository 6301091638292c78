//! Particles and gas: the nozzle field keeps particles inside its walls, a
//! particle that leaves a field is an outcome (never a ballistic flight), the
//! tracker's traps are errors, and the drag, heat-transfer and viscosity laws
//! reject inputs outside their ranges (issue #11). On the code before that
//! issue most particles of the `particles-analytic` study flew straight
//! through the converging nozzle walls, and the probes below returned NaN,
//! negative drag or plausible-looking numbers.

use kinspray::gas::{self, ConstantViscosity, GasError, Keyes, PowerLaw, R_AIR, Sutherland, ViscosityLaw};
use kinspray::ode::AbmParams;
use kinspray::particles::drag::{
    CunninghamConstants, DragInput, DragLaw, Epstein, Henderson, LawError, Loth, SchillerNaumann, Stokes,
    StokesCunningham,
};
use kinspray::particles::flow_field::{FlowField, GasState, NOZZLE_WALL_TAG, NozzleJet, StagnationFlow, UniformFlow};
use kinspray::particles::heat::{CarlsonHoglund, HeatTransferLaw, RanzMarshall};
use kinspray::particles::tracker::{
    DragModel, Outcome, ParticleProps, ParticleStart, TrackerError, TrackerParams, TrajectorySampling, Wall,
    at_gas_state, inject_on_segment, track,
};
use proptest::prelude::*;

use crate::common::any_f64;

fn air(u: [f64; 2]) -> GasState<2> {
    GasState { density: 1.177, velocity: u, pressure: 101_325.0, temperature: 300.0, viscosity: 1.846e-5 }
}

fn start(x: [f64; 2], v: [f64; 2]) -> ParticleStart<2> {
    ParticleStart { position: x, velocity: v, temperature: 300.0 }
}

fn nozzle_params() -> TrackerParams<2> {
    TrackerParams {
        integrator: AbmParams::adaptive(1e-6, 1e-6),
        t_max: 1e-3,
        domain_lower: [-12e-3, -10e-3],
        domain_upper: [12e-3, 10e-3],
        max_travel: 0.1e-3,
        ..Default::default()
    }
}

/// The field's velocity is tangent to the walls at |y| = h(x): v/u = h'(x)
/// there, at the isentropic speed of the axis (the pre-#11 field had v = 0
/// everywhere).
#[test]
fn the_nozzle_flow_follows_its_walls() {
    let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
    let slope = (nj.throat_half_height - nj.inlet_half_height) / nj.nozzle_length;
    for x in [-4.5e-3, -2e-3, -0.1e-3] {
        let h = nj.half_height(x);
        let g = nj.state(&[x, h], 0.0).unwrap();
        assert!((g.velocity[1] / g.velocity[0] - slope).abs() < 1e-12, "x = {x}");
        let axis = nj.state(&[x, 0.0], 0.0).unwrap();
        assert!((g.velocity[0].hypot(g.velocity[1]) / axis.velocity[0] - 1.0).abs() < 1e-12, "speed");
        let mid = nj.state(&[x, 0.5 * h], 0.0).unwrap();
        assert!((mid.velocity[1] / mid.velocity[0] - 0.5 * slope).abs() < 1e-12);
        assert_eq!(nj.state(&[x, 0.0], 0.0).unwrap().velocity[1], 0.0);
    }
    let tan = nj.spread_angle_deg.to_radians().tan();
    let g = nj.state(&[2e-3, nj.half_height(2e-3)], 0.0).unwrap();
    assert!((g.velocity[1] / g.velocity[0] - tan).abs() < 1e-12);
    // The channel: straight walls, no transverse flow.
    assert_eq!(nj.state(&[-10e-3, 2e-3], 0.0).unwrap().velocity[1], 0.0);
    let tab = nj.tabulate(256).unwrap();
    let (a, b) = (nj.state(&[-2e-3, 1e-3], 0.0).unwrap(), tab.state(&[-2e-3, 1e-3], 0.0).unwrap());
    assert!((a.velocity[1] / b.velocity[1] - 1.0).abs() < 1e-6);
    assert_eq!(nj.walls().len(), 4);
    assert!(nj.walls().iter().all(|w| w.length() > 0.0));
}

/// Particles injected across the channel 10.6 mm ahead of the throat (as the
/// `particles-analytic` study and the AD study do) never leave the space
/// between the walls: every sampled point upstream of the throat has
/// |y| ≤ h(x), and heavy particles near the wall, which cannot follow the
/// flow turning into the constriction, end on the nozzle wall. Before #11,
/// 92 % of the substrate impacts of such a run came from particles that had
/// crossed a wall.
#[test]
fn particles_stay_inside_the_nozzle_walls() {
    let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
    let mut walls = nj.walls();
    walls.push(Wall { a: [10e-3, -3.75e-3], b: [10e-3, 3.75e-3], tag: "substrate".into() });
    let points = inject_on_segment([-10.6e-3, 0.0], [-10.6e-3, 2.45e-3], 64, 10, 7);
    let starts = at_gas_state(&nj, &points).unwrap();
    for d in [0.25e-6, 2e-6] {
        let mut p = nozzle_params();
        p.trajectories = Some(TrajectorySampling { every: 1, interval: 2e-7 });
        let r = track(&nj, &walls, ParticleProps { diameter: d, density: 3950.0 }, &starts, p).unwrap();
        for tr in &r.trajectories {
            for s in tr.states.chunks(4) {
                if s[0] <= 0.0 {
                    let h = nj.half_height(s[0]);
                    assert!(
                        s[1].abs() <= h * (1.0 + 1e-6),
                        "d = {d}: particle {} at {s:?} outside h = {h}",
                        tr.particle
                    );
                }
            }
        }
        let on_wall = r.impacts.iter().filter(|i| i.tag == NOZZLE_WALL_TAG).count();
        if d > 1e-6 {
            assert!(on_wall > 0, "2 um particles near the wall cannot follow the converging flow");
        }
        assert!(r.outcomes.iter().all(|o| matches!(o, Outcome::Hit { .. } | Outcome::LeftDomain)), "{:?}", r.outcomes);
        for imp in r.impacts.iter().filter(|i| i.tag == NOZZLE_WALL_TAG) {
            assert!(imp.point[0] <= 1e-12 && imp.point[0] >= -nj.nozzle_length - 1e-12, "{:?}", imp.point);
        }
    }
}

/// The trap `max_travel` closes: a particle starting at the gas velocity in
/// the uniform channel has zero acceleration, the error estimate vanishes and
/// the adaptive step grows until one step jumps over the turn of the flow
/// into the constriction, so the particle flies straight into the wall.
/// With steps of at most 0.1 mm it follows the turn (0.25 µm particles do).
#[test]
fn a_step_limit_keeps_steps_from_jumping_over_the_nozzle_entry() {
    let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
    let start = at_gas_state(&nj, &[[-10.6e-3, 1.5e-3]]).unwrap();
    let p = ParticleProps { diameter: 0.25e-6, density: 3950.0 };
    let unlimited = TrackerParams { max_travel: f64::INFINITY, ..nozzle_params() };
    let r = track(&nj, &nj.walls(), p, &start, unlimited).unwrap();
    assert_eq!(r.impacts[0].tag, NOZZLE_WALL_TAG);
    assert!((r.impacts[0].point[1] - 1.5e-3).abs() < 1e-9, "flew straight: {:?}", r.impacts[0].point);
    let r = track(&nj, &nj.walls(), p, &start, nozzle_params()).unwrap();
    assert_eq!(r.outcomes[0], Outcome::LeftDomain, "follows the flow through the throat: {:?}", r.impacts);
}

/// A particle that leaves the field ends there with `LeftField` (it used to
/// fly on ballistically), and a particle that hits a nozzle wall (which is
/// also the field's edge) is a wall impact, not a field exit.
#[test]
fn leaving_the_field_is_an_outcome() {
    let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
    let x0 = 1e-3;
    let p = ParticleProps { diameter: 10e-6, density: 3950.0 };
    // Fired sideways out of the model jet.
    let r = track(&nj, &nj.walls(), p, &[start([x0, 0.0], [300.0, 400.0])], nozzle_params()).unwrap();
    let Outcome::LeftField { time, point } = &r.outcomes[0] else { panic!("{:?}", r.outcomes[0]) };
    assert!(*time > 0.0 && (point[1] - nj.half_height(point[0])).abs() < 1e-6, "{point:?}");
    // Fired into the upper nozzle wall: a wall hit.
    let r = track(&nj, &nj.walls(), p, &[start([-2e-3, 0.0], [0.0, 300.0])], nozzle_params()).unwrap();
    assert!(matches!(r.outcomes[0], Outcome::Hit { .. }), "{:?}", r.outcomes[0]);
    assert_eq!(r.impacts[0].tag, NOZZLE_WALL_TAG);
}

#[test]
fn tracker_traps_are_errors_or_outcomes() {
    let field = UniformFlow { state: air([10.0, 0.0]), gamma: 1.4, r_gas: R_AIR };
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let params = || TrackerParams { t_max: 1.0, domain_lower: [-1.0; 2], domain_upper: [1.0; 2], ..Default::default() };
    // A wall given the wrong way round (normal away from the particle) recorded nothing.
    let reversed = vec![Wall { a: [0.05, 1.0], b: [0.05, -1.0], tag: "target".into() }];
    let r = track(&field, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], params()).unwrap();
    assert_eq!(r.outcomes[0], Outcome::Hit { wall: 0 });
    assert!(r.impacts[0].normal_velocity > 0.0 && r.impacts[0].angle_deg.abs() < 1e-6);
    // A zero-length wall silently recorded nothing.
    let dot = vec![Wall { a: [0.05, 0.0], b: [0.05, 0.0], tag: "dot".into() }];
    let err = track(&field, &dot, p, &[start([0.0, 0.0], [0.0, 0.0])], params()).unwrap_err();
    assert!(err.to_string().contains("degenerate") && err.to_string().contains("dot"), "{err}");
    // A start outside the domain box was "trapped" without a word.
    let err = track(&field, &reversed, p, &[start([2.0, 0.0], [0.0, 0.0])], params()).unwrap_err();
    assert!(matches!(err, TrackerError::OutsideDomain { index: 0, .. }), "{err}");
    // A start outside the field.
    let sf = StagnationFlow { base: air([0.0; 2]), strain_rate: 100.0, gamma: 1.4, r_gas: R_AIR };
    let err = track(&sf, &reversed, p, &[start([0.0, -0.5], [0.0, 0.0])], params()).unwrap_err();
    assert!(matches!(err, TrackerError::OutsideField { index: 0, .. }), "{err}");
    let err = track(&field, &reversed, p, &[start([f64::NAN, 0.0], [0.0, 0.0])], params()).unwrap_err();
    assert!(matches!(err, TrackerError::InvalidStart { .. }), "{err}");
    // An invalid field.
    let bad = UniformFlow { state: GasState { pressure: -1.0, ..air([10.0, 0.0]) }, gamma: 1.4, r_gas: R_AIR };
    assert!(track(&bad, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], params()).is_err());
    let bad = UniformFlow { state: air([10.0, 0.0]), gamma: 1.0, r_gas: R_AIR };
    assert!(
        track(&bad, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], params())
            .unwrap_err()
            .to_string()
            .contains("gamma")
    );
    // A NaN or non-positive step limit, a NaN box corner.
    for max_travel in [f64::NAN, 0.0, -1e-3] {
        let err =
            track(&field, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], TrackerParams { max_travel, ..params() });
        assert!(err.unwrap_err().to_string().contains("max_travel"), "{max_travel}");
    }
    let nan_box = TrackerParams { domain_lower: [f64::NAN, -1.0], ..params() };
    assert!(track(&field, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], nan_box).is_err());
    assert_eq!(kinspray::particles::tracker::outcome_fractions(&[], 2).left_domain, 0.0);
    // The documented default: Loth drag, no box, 1 s.
    let d = TrackerParams::<2>::default();
    assert_eq!(
        (d.drag, d.t_max, d.domain_lower, d.domain_upper),
        (DragModel::Loth, 1.0, [f64::NEG_INFINITY; 2], [f64::INFINITY; 2])
    );
    let r = track(&field, &reversed, p, &[start([0.0, 0.0], [0.0, 0.0])], d).unwrap();
    assert_eq!(r.outcomes[0], Outcome::Hit { wall: 0 });
    let nj = NozzleJet { back_pressure: 1e6, ..NozzleJet::aerosol_deposition(Keyes::AIR) };
    assert!(nj.validate().unwrap_err().to_string().contains("back_pressure"));
    assert!(
        NozzleJet { viscosity: ConstantViscosity(-1.0), ..NozzleJet::aerosol_deposition(ConstantViscosity(1.8e-5)) }
            .tabulate(64)
            .is_err()
    );
}

/// A field whose gas state becomes invalid mid-flight fails that particle
/// with the law's message, not NaN.
#[test]
fn a_law_error_fails_the_particle_with_its_message() {
    struct Vacuum;
    impl FlowField<2> for Vacuum {
        fn state(&self, x: &[f64; 2], _t: f64) -> Option<GasState<2>> {
            Some(GasState { pressure: if x[0] > 0.01 { 0.0 } else { 101_325.0 }, ..air([10.0, 0.0]) })
        }
        fn gamma(&self) -> f64 {
            1.4
        }
        fn gas_constant(&self) -> f64 {
            R_AIR
        }
    }
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let walls = vec![Wall { a: [0.05, -1.0], b: [0.05, 1.0], tag: "target".into() }];
    let r = track(&Vacuum, &walls, p, &[start([0.0, 0.0], [10.0, 0.0])], TrackerParams::default()).unwrap();
    let Outcome::Failed(msg) = &r.outcomes[0] else { panic!("{:?}", r.outcomes[0]) };
    assert!(msg.contains("pressure") && msg.contains("t ="), "{msg}");
}

fn laws(s: &DragInput<f64>) -> Vec<(&'static str, Result<f64, LawError>)> {
    vec![
        ("Stokes", Stokes.stokes_factor(s)),
        ("Schiller-Naumann", SchillerNaumann.stokes_factor(s)),
        ("Cunningham", StokesCunningham(CunninghamConstants::DAVIES).stokes_factor(s)),
        ("Epstein", Epstein::DIFFUSE.stokes_factor(s)),
        ("Henderson", Henderson.stokes_factor(s)),
        ("Loth", Loth.stokes_factor(s)),
    ]
}

proptest! {
    /// For any input in range every law is finite and positive; for any
    /// input out of range (negative or non-finite Re, M, Kn) it is an error
    /// naming the quantity. Before #11: NaN or negative drag.
    #[test]
    fn drag_laws_are_finite_or_errors(re in -1e3f64..1e5, m in -2.0f64..12.0, kn in -1.0f64..100.0, nan in 0usize..4) {
        let mut s = DragInput { re: re.abs(), mach: m.abs(), kn: kn.abs() + 1e-9, gamma: 1.4, wall_temperature_ratio: 1.0 };
        for (name, f) in laws(&s) {
            let f = f.map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
            prop_assert!(f.is_finite() && f > 0.0, "{name} at {s:?}: {f}");
        }
        let heat = [RanzMarshall.nusselt(&s, 0.71), CarlsonHoglund.nusselt(&s, 0.71)];
        prop_assert!(heat.iter().all(|n| n.as_ref().is_ok_and(|n| n.is_finite() && *n > 0.0)));
        match nan {
            0 => s.re = if re < 0.0 { re } else { f64::NAN },
            1 => s.mach = if m < 0.0 { m } else { f64::INFINITY },
            2 => s.kn = if kn < 0.0 { kn } else { f64::NAN },
            _ => s.wall_temperature_ratio = -1.0,
        }
        for (name, f) in laws(&s) {
            prop_assert!(matches!(f, Err(LawError::InvalidInput { .. })), "{name} at {s:?}: {f:?}");
        }
        prop_assert!(RanzMarshall.nusselt(&s, 0.71).is_err() && CarlsonHoglund.nusselt(&s, 0.71).is_err());
    }
}

#[test]
fn drag_and_heat_edge_cases() {
    // M = Re = 0: Kn undefined by the Re-M identity (was NaN for every law but Stokes).
    assert!(DragInput::from_re_mach(0.0, 0.0, 1.4).is_err());
    assert!(DragInput::from_re_mach(1.0, 0.5, 1.0).unwrap_err().to_string().contains("gamma"));
    let still = DragInput { re: 0.0, mach: 0.0, kn: 0.1, gamma: 1.4, wall_temperature_ratio: 1.0 };
    assert!(laws(&still).iter().all(|(_, f)| f.as_ref().is_ok_and(|f| f.is_finite())));
    // Epstein is a free-molecular law: Kn = 0 is an error, not infinite drag.
    let continuum = DragInput { kn: 0.0, ..still };
    assert!(Epstein::DIFFUSE.stokes_factor(&continuum).is_err());
    assert!(Epstein { delta: 3.0 }.stokes_factor(&still).is_err());
    assert!(StokesCunningham(CunninghamConstants { a1: -1.0, a2: 0.4, a3: 1.1 }).stokes_factor(&still).is_err());
    // C_D at Re = 0 is infinite: an error.
    assert!(Stokes.cd(&still).is_err());
    // Henderson's supersonic branches need Re > 0.
    let sup = DragInput { re: 0.0, mach: 3.0, kn: 1.0, gamma: 1.4, wall_temperature_ratio: 1.0 };
    assert!(Henderson.stokes_factor(&sup).is_err());
    for pr in [0.0, -0.7, f64::NAN] {
        assert!(RanzMarshall.nusselt(&still, pr).is_err() && CarlsonHoglund.nusselt(&still, pr).is_err());
    }
}

#[test]
fn viscosity_laws_and_gas_functions_check_their_inputs() {
    for t in [0.0, -50.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(Keyes::AIR.viscosity(t), Err(GasError::InvalidState { .. })), "Keyes {t}");
        assert!(Sutherland::AIR.viscosity(t).is_err(), "Sutherland {t}");
        // The corrected law returned mu(40 K) for T < 0.
        assert!(Sutherland { low_temperature_correction: true, ..Sutherland::AIR }.viscosity(t).is_err());
        assert!(PowerLaw { mu_ref: 1.8e-5, t_ref: 300.0, omega: 0.76 }.viscosity(t).is_err());
        assert!(ConstantViscosity(1.8e-5).viscosity(t).is_err());
    }
    assert!(ConstantViscosity(-1.8e-5).viscosity(300.0).is_err());
    assert!(Keyes { a0: 0.0, ..Keyes::AIR }.viscosity(300.0).is_err());
    assert!(Sutherland::AIR.derivative(-1.0).is_err());
    // Below 40 K the corrected law is constant by definition (documented).
    let corr = Sutherland { low_temperature_correction: true, ..Sutherland::AIR };
    assert_eq!(corr.viscosity(10.0).unwrap(), corr.viscosity(40.0).unwrap());
    // p = 0 gave an infinite mean free path; T < 0 NaN.
    assert!(gas::mean_free_path(1.8e-5, 0.0, R_AIR, 300.0).is_err());
    assert!(gas::mean_free_path(1.8e-5, 133.0, R_AIR, -1.0).is_err());
    assert!(gas::knudsen(1e-6, 0.0).is_err());
    assert!(gas::reynolds(1.2, 10.0, 1e-6, 0.0).is_err());
    assert!(gas::mach(10.0, 1.4, R_AIR, 0.0).is_err());
    assert!(gas::conductivity(1.8e-5, 1005.0, 0.0).is_err());
    assert!(gas::mean_free_path(1.8e-5, 133.0, R_AIR, 300.0).unwrap() > 0.0);
}

proptest! {
    /// For any inputs at all, every drag, heat-transfer and viscosity law is an
    /// error or a finite, positive value.
    #[test]
    fn laws_never_return_garbage(re in any_f64(), m in any_f64(), kn in any_f64(), tw in any_f64(), pr in any_f64(), t in any_f64()) {
        let s = DragInput { re, mach: m, kn, gamma: 1.4, wall_temperature_ratio: tw };
        for (name, f) in laws(&s) {
            if let Ok(f) = f {
                prop_assert!(f.is_finite() && f > 0.0, "{name} at {s:?}: {f}");
            }
        }
        for nu in [RanzMarshall.nusselt(&s, pr), CarlsonHoglund.nusselt(&s, pr)].into_iter().flatten() {
            prop_assert!(nu.is_finite() && nu > 0.0, "Nu = {nu} at {s:?}, Pr = {pr}");
        }
        let corr = Sutherland { low_temperature_correction: true, ..Sutherland::AIR };
        for mu in [Keyes::AIR.viscosity(t), Sutherland::AIR.viscosity(t), corr.viscosity(t)].into_iter().flatten() {
            prop_assert!(mu.is_finite() && mu > 0.0, "mu({t}) = {mu}");
        }
    }
}
