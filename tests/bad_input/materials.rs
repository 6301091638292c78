//! Materials: every equation of state reproduces its own Hugoniot, and bad
//! parameters and states are errors naming them (issue #11). Each test here
//! fails on the code before that issue: the Mie–Grüneisen EOS was 1.3 % low
//! at u_p = 500 m/s and 28 % low at u_p = 4000 m/s against its own Us–up
//! Hugoniot (0.4 % and 12 % at copper-on-copper impacts of 500 and 4000 m/s), and
//! the probes below returned numbers (0 Pa, −1e8 Pa, −2313 K, NaN) instead
//! of errors.

use kinspray::gas::IdealGas;
use kinspray::materials::cards::{self, MetalCard};
use kinspray::materials::hugoniot::{LinearHugoniot, flyer_plate};
use kinspray::materials::{
    ElasticPerfectlyPlastic, EquationOfState, IdealGasEos, MaterialError, MaterialPoint, MieGruneisen, StiffenedGas,
    StrengthInput, StrengthModel, update_material_point,
};
use proptest::prelude::*;

use crate::common::any_f64;

fn input(eps: f64, rate: f64, t: f64) -> StrengthInput<f64> {
    StrengthInput { plastic_strain: eps, strain_rate: rate, temperature: t, pressure: 0.0, damage: 0.0 }
}

/// The largest particle velocity the card's Mie–Grüneisen EOS accepts on its
/// Hugoniot: 95 % of the singular compression μ = 1/(s − 1), i.e.
/// η = μ/(1 + μ), u_p = η c0/(1 − s η).
fn up_limit(eos: &MieGruneisen) -> f64 {
    let mu = 0.95 / (eos.s - 1.0);
    let eta = mu / (1.0 + mu);
    eta * eos.c0 / (1.0 - eos.s * eta)
}

fn metals() -> [MetalCard; 2] {
    [cards::ofhc_copper(), cards::steel_4340()]
}

/// On the Hugoniot of its own Us–up line (ρ_H = ρ0 Us/(Us − u_p),
/// e_H = u_p²/2 from rest, p_H = ρ0 Us u_p), the EOS returns p_H to
/// round-off. The pre-#11 factor (1 − Γ0 μ/2) gave 1.3 % too low at u_p = 500 m/s.
fn hugoniot_residual(eos: &MieGruneisen, up: f64) -> (f64, f64) {
    let us = eos.c0 + eos.s * up;
    let rho = eos.rho0 * us / (us - up);
    let e = 0.5 * up * up;
    let p_h = eos.rho0 * us * up;
    (eos.pressure(rho, e).unwrap(), p_h)
}

#[test]
fn mie_gruneisen_reproduces_its_hugoniot_at_the_published_velocities() {
    for card in metals() {
        for up in [250.0, 500.0, 1000.0, 2000.0] {
            let (p, p_h) = hugoniot_residual(&card.eos, up);
            assert!((p / p_h - 1.0).abs() < 1e-12, "{} at u_p = {up}: {p:e} vs {p_h:e}", card.eos.name);
        }
    }
}

proptest! {
    /// Over the whole compression range the card allows, p(ρ_H, e_H) = p_H
    /// to round-off and is positive.
    #[test]
    fn every_metal_eos_is_on_its_hugoniot(log_frac in -8.0f64..0.0, which in 0usize..2) {
        // Log-uniform over 1e-8 to 1 of the limit, so that the realistic range
        // (u_p of a few km/s is 1e-2 of the 150-260 km/s limit) is sampled.
        let card = &metals()[which];
        let up = 10f64.powf(log_frac) * up_limit(&card.eos) * 0.999;
        let (p, p_h) = hugoniot_residual(&card.eos, up);
        prop_assert!(p > 0.0, "negative pressure {p:e} under compression at u_p = {up}");
        // Round-off: ρ_H carries a relative error of a few ε, which μ = ρ/ρ0 − 1
        // amplifies by (1 + μ)/μ, plus a few ε in the formula itself.
        let us = card.eos.c0 + card.eos.s * up;
        let mu = up / (us - up);
        let tol = 1e-13 + 8.0 * f64::EPSILON * (1.0 + mu) / mu;
        prop_assert!((p / p_h - 1.0).abs() < tol, "u_p = {up}: {p:e} vs {p_h:e} (tolerance {tol:e})");
    }

    /// The ideal and stiffened gas on their Rankine–Hugoniot curve from a
    /// state at rest: e_H = e0 + (p_H + p0)(v0 − v)/2, with p_H solved from
    /// the EOS's linearity in e; the EOS returns p_H.
    #[test]
    fn ideal_and_stiffened_gas_are_on_their_hugoniots(ratio in 1.0001f64..5.5, p_inf in 0.0f64..6e8) {
        let water = StiffenedGas { name: "sg".into(), gamma: 4.4, p_inf, rho_ref: 1000.0 };
        let air = IdealGasEos { gas: IdealGas::new(1.4, 287.0).unwrap(), rho_ref: 1.2 };
        rankine_hugoniot(&water, 4.4, p_inf, 1000.0, 1e5, ratio)?;
        rankine_hugoniot(&air, 1.4, 0.0, 1.2, 1e5, ratio)?;
    }
}

/// The Hugoniot of `p = (γ − 1)ρe − γ p∞` from (ρ0, p0) at compression
/// `ratio` (capped below the strong-shock limit (γ + 1)/(γ − 1)).
fn rankine_hugoniot(
    eos: &impl EquationOfState,
    gamma: f64,
    p_inf: f64,
    rho0: f64,
    p0: f64,
    ratio: f64,
) -> Result<(), TestCaseError> {
    let rho = rho0 * ratio.min((gamma + 1.0) / (gamma - 1.0) * 0.999);
    let (v0, v) = (1.0 / rho0, 1.0 / rho);
    let e0 = (p0 + gamma * p_inf) * v0 / (gamma - 1.0);
    // (p + gamma p_inf) v/(gamma - 1) - e0 = (p + p0)(v0 - v)/2, linear in p.
    let p_h = (e0 + p0 * (v0 - v) / 2.0 - gamma * p_inf * v / (gamma - 1.0)) / (v / (gamma - 1.0) - (v0 - v) / 2.0);
    let e_h = e0 + (p_h + p0) * (v0 - v) / 2.0;
    let p = eos.pressure(rho, e_h).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!((p - p_h).abs() <= 1e-9 * (p_h.abs() + p_inf), "{} {p:e} vs {p_h:e}", eos.name());
    Ok(())
}

fn name_of(e: &MaterialError) -> String {
    e.to_string()
}

#[test]
fn eos_states_outside_the_domain_are_errors() {
    let cu = cards::ofhc_copper().eos;
    // e = -1e9 J/kg is below 0 K (-cv T0 = -1.1e5 J/kg): was -1.8e13 Pa and T = -2313 K.
    let err = cu.pressure(8930.0, -1e9).unwrap_err();
    assert!(name_of(&err).contains("0 K"), "{err}");
    assert!(cu.temperature(8930.0, -1e9).is_err());
    assert!(cu.temperature(8930.0, 0.0).unwrap().unwrap() == cu.t0);
    for (rho, e) in [(f64::NAN, 0.0), (-1.0, 0.0), (0.0, 0.0), (8930.0, f64::NAN), (8930.0, f64::INFINITY)] {
        assert!(cu.pressure(rho, e).is_err(), "({rho}, {e})");
    }
    let ideal = IdealGasEos { gas: IdealGas::new(1.4, 287.0).unwrap(), rho_ref: 1.2 };
    assert!(ideal.pressure(1.2, -1.0).is_err(), "negative absolute energy");
    assert!(ideal.temperature(1.2, -1.0).is_err());
    let water = StiffenedGas { name: "water".into(), gamma: 4.4, p_inf: 6e8, rho_ref: 1000.0 };
    // rho e below p_inf: no sound speed (p < -p_inf).
    assert!(water.pressure(1000.0, 1e5).is_err());
    assert!(water.pressure(1000.0, 7e5).is_ok());
}

#[test]
fn eos_parameters_are_checked() {
    let cu = cards::ofhc_copper().eos;
    for bad in [
        MieGruneisen { rho0: -1.0, ..cu.clone() },
        MieGruneisen { c0: f64::NAN, ..cu.clone() },
        MieGruneisen { s: -0.5, ..cu.clone() },
        MieGruneisen { gamma0: -2.0, ..cu.clone() },
        MieGruneisen { cv: 0.0, ..cu.clone() },
        MieGruneisen { t0: -1.0, ..cu.clone() },
    ] {
        let err = bad.pressure(8930.0, 0.0).unwrap_err();
        assert!(matches!(err, MaterialError::InvalidParameter { .. }), "{err}");
    }
    // The gas is validated when it is built (gamma > 1), the reference density here.
    assert!(IdealGas::new(1.0, 287.0).unwrap_err().to_string().contains("gamma"));
    let err = IdealGasEos { gas: IdealGas::new(1.4, 287.0).unwrap(), rho_ref: -1.0 }.pressure(1.0, 1.0).unwrap_err();
    assert!(err.to_string().contains("rho_ref"), "{err}");
    // Gamma0 eta >= 2 would reverse the cold-curve pressure: an error, not a negative pressure.
    let odd = MieGruneisen { gamma0: 6.0, s: 1.0, ..cu };
    assert!(odd.pressure(8930.0 * 2.0, 0.0).is_err());
}

#[test]
fn strength_parameters_and_states_are_checked() {
    let cu = cards::ofhc_copper().strength;
    let ok = input(0.1, 1e3, 300.0);
    // Negative yield stress gave 0 Pa (JC) and -1e8 Pa (EPP).
    let neg_a = kinspray::materials::JohnsonCook { a: -90e6, ..cu.clone() };
    assert!(matches!(neg_a.flow_stress(&ok), Err(MaterialError::InvalidParameter { field: "a", .. })));
    let epp = ElasticPerfectlyPlastic { name: "epp".into(), shear_modulus: 40e9, yield_stress: -1e8 };
    assert!(matches!(epp.flow_stress(&ok), Err(MaterialError::InvalidParameter { field: "yield_stress", .. })));
    let melt = kinspray::materials::JohnsonCook { t_melt: cu.t_ref, ..cu.clone() };
    assert!(melt.flow_stress(&ok).is_err(), "t_melt = t_ref divides by zero");
    // T = -50 K or NaN gave full strength; a NaN or negative rate gave the reference-rate value.
    for (s, what) in [
        (input(0.1, 1e3, -50.0), "temperature"),
        (input(0.1, 1e3, f64::NAN), "temperature"),
        (input(0.1, f64::NAN, 300.0), "strain rate"),
        (input(0.1, -1.0, 300.0), "strain rate"),
        (input(-0.1, 1.0, 300.0), "plastic strain"),
        (StrengthInput { damage: 1.5, ..ok }, "damage"),
        (StrengthInput { pressure: f64::NAN, ..ok }, "pressure"),
    ] {
        let err = cu.flow_stress(&s).unwrap_err();
        assert!(matches!(err, MaterialError::InvalidInput { .. }) && err.to_string().contains(what), "{err}");
        let ceramic = cards::alumina_ad995().strength;
        assert!(ceramic.flow_stress(&s).is_err(), "JH-2 {what}");
    }
    // A NaN triaxiality gave instant failure (failure strain 1e-6).
    let err = cu.failure_strain(&ok, f64::NAN).unwrap_err();
    assert!(err.to_string().contains("triaxiality"), "{err}");
    assert!(cu.failure_strain(&ok, 0.33).unwrap().unwrap() > 0.1);
    // JH-2: beta outside [0, 1], HEL below P_HEL.
    let al = cards::alumina_ad995().strength;
    let bad = kinspray::materials::JohnsonHolmquist2 { beta: 1.5, ..al.clone() };
    assert!(matches!(bad.flow_stress(&ok), Err(MaterialError::InvalidParameter { field: "beta", .. })));
    let bad = kinspray::materials::JohnsonHolmquist2 { hel: al.p_hel * 0.5, ..al };
    assert!(matches!(bad.flow_stress(&ok), Err(MaterialError::InvalidParameter { field: "hel", .. })));
}

/// Under strong compression Johnson–Cook's exp(D3 σ*) overflows: the failure
/// strain is infinite and no damage accumulates (a finiteness check there made
/// the update fail after a few thousand compression steps; found by the
/// `materials` bench).
#[test]
fn strong_compression_accumulates_no_damage() {
    let c = cards::ofhc_copper();
    let ef = c.strength.failure_strain(&input(0.0, 1.0, 298.0), -2000.0).unwrap().unwrap();
    assert_eq!(ef, f64::INFINITY);
    let rate = 1e6;
    let grad = [[-rate, 0.5 * rate, 0.0], [0.0, 0.2 * rate, 0.0], [0.0, 0.0, 0.1 * rate]];
    let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).unwrap();
    for _ in 0..10_000 {
        update_material_point(&c.eos, &c.strength, &c.thermal, &grad, 1e-4 / rate, &mut pt).unwrap();
    }
    assert!(pt.damage < 1.0 && pt.plastic_strain > 0.0, "{pt:?}");
}

#[test]
fn the_point_update_checks_its_step_and_state() {
    let c = cards::ofhc_copper();
    let grad = [[1e5, 0.0, 0.0], [0.0; 3], [0.0; 3]];
    let start = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).unwrap();
    let run =
        |dt: f64, pt: &mut MaterialPoint<f64>| update_material_point(&c.eos, &c.strength, &c.thermal, &grad, dt, pt);
    // dt < 0 grew the plastic strain; dt = 1 s gave T = 3.5e8 K; NaN dt was "a density problem".
    for (dt, what) in [(-1e-9, "time step"), (0.0, "time step"), (f64::NAN, "time step"), (1.0, "strain increment")] {
        let mut pt = start;
        let err = run(dt, &mut pt).unwrap_err();
        assert!(err.to_string().contains(what), "dt = {dt}: {err}");
        assert_eq!(pt, start, "the point is left as it was");
    }
    let mut pt = start;
    assert!(run(1e-8, &mut pt).is_ok());
    // A corrupt state is named.
    for (bad, what) in [
        (MaterialPoint { temperature: -1.0, ..start }, "temperature"),
        (MaterialPoint { damage: 2.0, ..start }, "damage"),
        (MaterialPoint { density: f64::NAN, ..start }, "density"),
        (MaterialPoint { stress_dev: [f64::NAN; 6], ..start }, "deviatoric stress"),
    ] {
        let mut pt = bad;
        let err = run(1e-8, &mut pt).unwrap_err();
        assert!(err.to_string().contains(what), "{err}");
    }
    let nan_grad = [[f64::NAN, 0.0, 0.0], [0.0; 3], [0.0; 3]];
    let mut pt = start;
    let err = update_material_point(&c.eos, &c.strength, &c.thermal, &nan_grad, 1e-8, &mut pt).unwrap_err();
    assert!(err.to_string().contains("velocity gradient"), "{err}");
    let thermal = kinspray::materials::ThermalProperties { cp: 0.0, taylor_quinney: 0.9 };
    let err = update_material_point(&c.eos, &c.strength, &thermal, &grad, 1e-8, &mut pt).unwrap_err();
    assert!(err.to_string().contains("cp"), "{err}");
    assert!(MaterialPoint::<f64>::at_rest(-1.0, 300.0).is_err());
    assert!(MaterialPoint::<f64>::at_rest(8930.0, 0.0).is_err());
}

#[test]
fn flyer_plate_rejects_bad_velocities_and_hugoniots() {
    let cu = cards::ofhc_copper().hugoniot();
    // v < 0 gave negative pressures; NaN gave NaN.
    for v in [-500.0, f64::NAN, f64::INFINITY] {
        let err = flyer_plate(&cu, &cu, v).unwrap_err();
        assert!(err.to_string().contains("impact velocity"), "{v}: {err}");
    }
    let bad = LinearHugoniot { rho0: 0.0, ..cu };
    assert!(matches!(flyer_plate(&bad, &cu, 100.0), Err(MaterialError::InvalidParameter { field: "rho0", .. })));
    let rest = flyer_plate(&cu, &cu, 0.0).unwrap();
    assert_eq!((rest.pressure, rest.particle_velocity), (0.0, 0.0));
}

proptest! {
    /// For any density and energy, every card's EOS gives an error or a
    /// finite pressure (never NaN or infinity), and a finite positive
    /// temperature where it defines one.
    #[test]
    fn eos_never_returns_garbage(rho in any_f64(), e in any_f64()) {
        let metals = metals();
        let ceramics = [cards::alumina_ad995(), cards::silicon_carbide(), cards::aluminium_nitride()];
        for eos in metals.iter().map(|c| &c.eos) {
            if let Ok(p) = eos.pressure(rho, e) {
                prop_assert!(p.is_finite(), "{}: p({rho}, {e}) = {p}", eos.name);
            }
            if let Ok(Some(t)) = eos.temperature(rho, e) {
                prop_assert!(t > 0.0 && t.is_finite(), "{}: T({rho}, {e}) = {t}", eos.name);
            }
        }
        for eos in ceramics.iter().map(|c| &c.eos) {
            if let Ok(p) = eos.pressure(rho, e) {
                prop_assert!(p.is_finite(), "{}: p({rho}, {e}) = {p}", eos.name);
            }
        }
    }

    /// For any state, every card's strength model gives an error or a finite,
    /// non-negative flow stress, and an error or a positive failure strain.
    #[test]
    fn strength_never_returns_garbage(
        eps in any_f64(), rate in any_f64(), t in any_f64(), p in any_f64(), d in any_f64(), triax in any_f64()
    ) {
        let s = StrengthInput { plastic_strain: eps, strain_rate: rate, temperature: t, pressure: p, damage: d };
        for c in metals() {
            if let Ok(y) = c.strength.flow_stress(&s) {
                prop_assert!(y.is_finite() && y >= 0.0, "{}: {y} at {s:?}", c.strength.name);
            }
            if let Ok(Some(ef)) = c.strength.failure_strain(&s, triax) {
                // Infinite is the no-damage limit under strong compression (see the test below).
                prop_assert!(ef > 0.0, "{}: {ef}", c.strength.name);
            }
        }
        for c in [cards::alumina_ad995(), cards::silicon_carbide()] {
            if let Ok(y) = c.strength.flow_stress(&s) {
                prop_assert!(y.is_finite() && y >= 0.0, "{}: {y} at {s:?}", c.strength.name);
            }
        }
    }

    /// For any step and gradient, the point update is an error (leaving the
    /// point as it was) or a finite, admissible state.
    #[test]
    fn the_point_update_never_returns_garbage(dt in any_f64(), l00 in any_f64(), l01 in any_f64()) {
        let c = cards::ofhc_copper();
        let start = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).unwrap();
        let mut pt = start;
        let grad = [[l00, l01, 0.0], [0.0; 3], [0.0; 3]];
        match update_material_point(&c.eos, &c.strength, &c.thermal, &grad, dt, &mut pt) {
            Ok(_) => prop_assert!(
                pt.density > 0.0 && pt.temperature > 0.0 && pt.energy.is_finite() && pt.pressure.is_finite()
                    && (0.0..=1.0).contains(&pt.damage) && pt.plastic_strain >= 0.0,
                "{pt:?}"
            ),
            Err(_) => prop_assert_eq!(pt, start),
        }
    }
}
