//! Material models (issue #5): Johnson–Cook and JH-2 against their formulas
//! with the published parameter sets, the HEL from a uniaxial-strain path,
//! flyer-plate Hugoniot pressures, update invariants, extremes.

use kinspray::materials::cards::{self, CeramicCard, MetalCard};
use kinspray::materials::hugoniot::flyer_plate;
use kinspray::materials::{EquationOfState, MaterialPoint, StrengthInput, StrengthModel, update_material_point};
use proptest::prelude::*;

fn input(eps: f64, rate: f64, t: f64) -> StrengthInput<f64> {
    StrengthInput { plastic_strain: eps, strain_rate: rate, temperature: t, pressure: 0.0, damage: 0.0 }
}

#[test]
fn johnson_cook_flow_stress_follows_the_1983_form() {
    let cu = cards::ofhc_copper().strength;
    // At the reference state the flow stress is A; strain, rate and temperature as in the formula.
    assert!((cu.flow_stress(&input(0.0, 1.0, 298.0)).unwrap() - 90e6).abs() < 1e-6);
    let (eps, rate, t): (f64, f64, f64) = (0.5, 1e4, 600.0);
    let ts = (t - 298.0) / (1356.0 - 298.0);
    let expect = (90e6 + 292e6 * 0.5f64.powf(0.31)) * (1.0 + 0.025 * 1e4f64.ln()) * (1.0 - ts.powf(1.09));
    assert!((cu.flow_stress(&input(eps, rate, t)).unwrap() - expect).abs() < 1e-6 * expect);
    // 4340 at eps = 0.2, 1e3 /s, room temperature.
    let st = cards::steel_4340().strength;
    let expect = (792e6 + 510e6 * 0.2f64.powf(0.26)) * (1.0 + 0.014 * 1e3f64.ln());
    assert!((st.flow_stress(&input(0.2, 1e3, 298.0)).unwrap() - expect).abs() < 1e-6 * expect);
    // No strength at melt; no softening below the reference rate.
    assert_eq!(cu.flow_stress(&input(0.3, 1.0, 1356.0)).unwrap(), 0.0);
    assert_eq!(cu.flow_stress(&input(0.3, 1e-3, 298.0)).unwrap(), cu.flow_stress(&input(0.3, 1.0, 298.0)).unwrap());
}

#[test]
fn johnson_cook_failure_strain_follows_the_1985_form() {
    let cu = cards::ofhc_copper().strength;
    // Uniaxial tension (triaxiality 1/3) at 1 /s, room temperature.
    let ef = cu.failure_strain(&input(0.0, 1.0, 298.0), 1.0 / 3.0).unwrap().unwrap();
    let expect = 0.54 + 4.89 * (-3.03f64 / 3.0).exp();
    assert!((ef - expect).abs() < 1e-12, "{ef} vs {expect}");
    let st = cards::steel_4340().strength;
    let ef = st.failure_strain(&input(0.0, 1e4, 500.0), 0.6).unwrap().unwrap();
    let ts = (500.0 - 298.0) / (1793.0 - 298.0);
    let expect = (0.05 + 3.44 * (-2.12f64 * 0.6).exp()) * (1.0 + 0.002 * 1e4f64.ln()) * (1.0 + 0.61 * ts);
    assert!((ef - expect).abs() < 1e-12);
    // More triaxiality, less ductility.
    assert!(
        st.failure_strain(&input(0.0, 1.0, 298.0), 1.0).unwrap().unwrap()
            < st.failure_strain(&input(0.0, 1.0, 298.0), 0.0).unwrap().unwrap()
    );
}

#[test]
fn jh2_strength_curves_follow_the_1994_form() {
    for card in
        [cards::jh2_example_ceramic(), cards::alumina_ad995(), cards::silicon_carbide(), cards::aluminium_nitride()]
    {
        let jh = &card.strength;
        let t_star = jh.tensile_strength / jh.p_hel;
        for ps in [-0.5 * t_star, 0.0, 0.3, 1.0, 2.5, 6.0f64] {
            let si: f64 = jh.intact(ps, 1.0);
            let expect = if ps + t_star > 0.0 { jh.a * (ps + t_star).powf(jh.n) } else { 0.0 };
            assert!((si - expect).abs() < 1e-12, "{}: intact at P* = {ps}", jh.name);
            let sf: f64 = jh.fractured(ps, 1.0);
            let expect = if ps > 0.0 { (jh.b * ps.powf(jh.m)).min(jh.sf_max) } else { 0.0 };
            assert!((sf - expect).abs() < 1e-12, "{}: fractured at P* = {ps}", jh.name);
            assert!(sf <= si + 1e-12 || ps > 3.0, "{}: fractured above intact at P* = {ps}", jh.name);
        }
        // Damage interpolates between the curves.
        let p = jh.p_hel;
        let s = |d: f64| {
            jh.flow_stress(&StrengthInput {
                plastic_strain: 0.0,
                strain_rate: 1.0,
                temperature: 300.0,
                pressure: p,
                damage: d,
            })
            .unwrap()
        };
        let (i, f) = (jh.intact(1.0f64, 1.0) * jh.sigma_hel(), jh.fractured(1.0f64, 1.0) * jh.sigma_hel());
        assert!((s(0.0) - i).abs() < 1e-3 && (s(1.0) - f).abs() < 1e-3 && (s(0.5) - 0.5 * (i + f)).abs() < 1e-3);
    }
    // The 1994 example set passes through (P*, sigma*) = (1, 1) within 0.5 %.
    let ex = cards::jh2_example_ceramic().strength;
    assert!((ex.intact(1.0f64, 1.0) - 1.0).abs() < 5e-3);
}

/// Uniaxial strain compression at `rate` (1/s) until first yield; returns the
/// longitudinal stress at yield (Pa, compressive positive).
fn hel_of(card: &CeramicCard, rate: f64) -> f64 {
    let mut pt = MaterialPoint::<f64>::at_rest(card.eos.rho0, 300.0).expect("valid point");
    let l = [[-rate, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
    let dt = 1e-6 / rate; // strain increments of 1e-6
    let mut last = 0.0f64;
    for _ in 0..200_000 {
        let info = update_material_point(&card.eos, &card.strength, &card.thermal, &l, dt, &mut pt).unwrap();
        let sxx = -pt.cauchy()[0];
        if info.yielded {
            return last.max(sxx);
        }
        last = sxx;
    }
    panic!("no yield");
}

/// The uniaxial-strain path of the self-consistent 1994 set yields at its
/// HEL: expected within 1 % (the identity uses mu/(1+mu), the hypoelastic
/// path ln(1+mu): 0.3 %; the intact curve passes 0.4 % above (1, 1)).
#[test]
fn uniaxial_strain_path_reproduces_the_hel() {
    let card = cards::jh2_example_ceramic();
    let hel = hel_of(&card, 1.0);
    assert!((hel / card.strength.hel - 1.0).abs() < 0.01, "HEL {hel:e} vs {:e}", card.strength.hel);
}

/// Symmetric flyer-plate impacts, P = rho0 (c0 + s v/2) v/2: the table of
/// `docs/reference-values.md` (Material cards and flyer-plate Hugoniot) [C] (Cu: 8930, 3940, 1.489;
/// 4340: 7850, 4578, 1.33).
#[test]
fn flyer_plate_pressures_match_the_reference_table() {
    let cu = cards::ofhc_copper().hugoniot();
    let st = cards::steel_4340().hugoniot();
    for (v, p_cu, p_st) in [(200.0, 3.65e9, 3.70e9), (400.0, 7.57e9, 7.61e9), (1000.0, 20.92e9, 20.58e9)] {
        let a = flyer_plate(&cu, &cu, v).unwrap();
        let b = flyer_plate(&st, &st, v).unwrap();
        assert!((a.pressure / p_cu - 1.0).abs() < 2e-3, "Cu {v}: {:e}", a.pressure);
        assert!((b.pressure / p_st - 1.0).abs() < 2e-3, "4340 {v}: {:e}", b.pressure);
        assert!((a.particle_velocity - v / 2.0).abs() < 1e-9);
    }
    assert!((flyer_plate(&cu, &cu, 200.0).unwrap().shock_velocity - 4089.0).abs() < 0.5);
}

fn metal(i: usize) -> MetalCard {
    if i.is_multiple_of(2) { cards::ofhc_copper() } else { cards::steel_4340() }
}

fn ceramic(i: usize) -> CeramicCard {
    [cards::alumina_ad995(), cards::silicon_carbide(), cards::aluminium_nitride(), cards::jh2_example_ceramic()][i % 4]
        .clone()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// After every update the stress is on or inside the yield surface,
    /// plastic work is non-negative and damage is monotone in [0, 1].
    #[test]
    fn updates_respect_the_yield_surface_and_damage_bounds(
        which in 0usize..8,
        l in proptest::collection::vec(-1.0f64..1.0, 9),
        log_rate in 0.0f64..9.0,
        steps in 1usize..40,
    ) {
        let rate = 10f64.powf(log_rate);
        let grad: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| l[3 * i + j] * rate));
        let dt = 2e-3 / rate; // strain increment ~ 2e-3 per step
        // Equivalent total strain rate sqrt(2/3 D':D') of the imposed gradient.
        let d: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (grad[i][j] + grad[j][i])));
        let tr = (d[0][0] + d[1][1] + d[2][2]) / 3.0;
        let dd: f64 = (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| (d[i][j] - if i == j { tr } else { 0.0 }).powi(2)).sum();
        let total_rate = (2.0 / 3.0 * dd).sqrt();
        macro_rules! run {
            ($c:expr, $t0:expr) => {{
                let c = $c;
                let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, $t0).expect("valid point");
                for _ in 0..steps {
                    let before = pt;
                    let info = update_material_point(&c.eos, &c.strength, &c.thermal, &grad, dt, &mut pt).unwrap();
                    // The state the return used: new density, old energy, old temperature.
                    let p_used = c.eos.pressure(pt.density, before.energy).unwrap() + before.bulking;
                    let rate = if info.yielded { info.plastic_increment / dt } else { total_rate };
                    let eps = if info.yielded { pt.plastic_strain } else { before.plastic_strain };
                    let y = |dmg: f64| c.strength.flow_stress(&StrengthInput { plastic_strain: eps, strain_rate: rate, temperature: before.temperature, pressure: p_used, damage: dmg }).unwrap();
                    let allowed = y(before.damage).max(y(pt.damage));
                    prop_assert!(pt.equivalent_stress() <= allowed * (1.0 + 1e-9) + 1.0,
                        "{}: s_eq {:e} above the yield stress {:e}", c.strength.name, pt.equivalent_stress(), allowed);
                    prop_assert!(info.plastic_work >= 0.0, "negative plastic work");
                    prop_assert!(pt.damage >= before.damage && (0.0..=1.0).contains(&pt.damage), "damage {} -> {}", before.damage, pt.damage);
                    prop_assert!(pt.pressure >= c.strength.min_pressure(pt.damage) - 1.0);
                }
            }};
        }
        if which < 4 { run!(metal(which), 298.0) } else { run!(ceramic(which), 300.0) }
    }
}

/// The radial return puts a yielded point exactly on the yield surface of
/// its new state (same rate and temperature as the return used).
#[test]
fn radial_return_lands_on_the_yield_surface() {
    let c = cards::ofhc_copper();
    let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).expect("valid point");
    let rate = 1e5;
    let grad = [[0.0, rate, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]; // simple shear
    let dt = 1e-3 / rate;
    for _ in 0..300 {
        let t0 = pt.temperature;
        let p_before = c.eos.pressure(pt.density, pt.energy).unwrap();
        let info = update_material_point(&c.eos, &c.strength, &c.thermal, &grad, dt, &mut pt).unwrap();
        if info.yielded {
            let y = c
                .strength
                .flow_stress(&StrengthInput {
                    plastic_strain: pt.plastic_strain,
                    strain_rate: info.plastic_increment / dt,
                    temperature: t0,
                    pressure: p_before,
                    damage: 0.0,
                })
                .unwrap();
            assert!((pt.equivalent_stress() - y).abs() < 1e-6 * y, "{} vs {y}", pt.equivalent_stress());
        }
    }
    assert!(pt.plastic_strain > 0.1 && pt.temperature > 298.0);
}

/// Strain rates 1e-3 .. 1e10 /s, past melt, deep tension, full damage:
/// finite states, never NaN.
#[test]
fn extremes_stay_finite() {
    for rate in [1e-3, 1.0, 1e3, 1e6, 1e9, 1e10] {
        for c in [cards::ofhc_copper(), cards::steel_4340()] {
            let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).expect("valid point");
            let grad = [[-rate, 0.3 * rate, 0.0], [0.0, 0.5 * rate, 0.0], [0.0, 0.0, 0.2 * rate]];
            let dt = 1e-3 / rate;
            for _ in 0..500 {
                update_material_point(&c.eos, &c.strength, &c.thermal, &grad, dt, &mut pt).unwrap();
            }
            assert!(pt.equivalent_stress().is_finite() && pt.pressure.is_finite());
        }
        for i in 0..4 {
            let c = ceramic(i);
            let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 300.0).expect("valid point");
            let grad = [[-rate, rate, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]];
            for _ in 0..300 {
                update_material_point(&c.eos, &c.strength, &c.thermal, &grad, 1e-3 / rate, &mut pt).unwrap();
            }
            assert!(pt.equivalent_stress().is_finite() && pt.pressure.is_finite() && pt.bulking >= 0.0);
        }
    }
    // Past melt: no deviatoric stress can build up.
    let c = cards::ofhc_copper();
    let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 1500.0).expect("valid point");
    let grad = [[0.0, 1e4, 0.0], [0.0; 3], [0.0; 3]];
    for _ in 0..50 {
        update_material_point(&c.eos, &c.strength, &c.thermal, &grad, 1e-7, &mut pt).unwrap();
    }
    assert!(pt.equivalent_stress() < 1.0);
    // Tension beyond spall: expansion of a ceramic limits the pressure to -T(1-D), then 0 when failed.
    let c = cards::silicon_carbide();
    let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 300.0).expect("valid point");
    let grad = [[1e5, 0.0, 0.0], [0.0, 1e5, 0.0], [0.0, 0.0, 1e5]];
    for _ in 0..2000 {
        update_material_point(&c.eos, &c.strength, &c.thermal, &grad, 1e-8, &mut pt).unwrap();
        assert!(pt.pressure >= -c.strength.tensile_strength - 1.0);
    }
    // Fully damaged copper in tension carries no tension.
    let c = cards::ofhc_copper();
    let mut pt = MaterialPoint::<f64>::at_rest(c.eos.rho0, 298.0).expect("valid point");
    pt.damage = 1.0;
    let grad = [[1e5, 0.0, 0.0], [0.0; 3], [0.0; 3]];
    for _ in 0..100 {
        update_material_point(&c.eos, &c.strength, &c.thermal, &grad, 1e-8, &mut pt).unwrap();
        assert!(pt.pressure >= 0.0 && pt.equivalent_stress() == 0.0);
    }
}

/// Enum dispatch changes nothing: a `Material` built from a card gives the
/// card's pressures, sound speeds, flow stresses and material-point updates
/// bit for bit, and a list of materials of different kinds is one type.
#[test]
fn any_material_dispatches_to_its_card() {
    use kinspray::gas::IdealGas;
    use kinspray::materials::{AnyEos, AnyStrength, IdealGasEos, Material};
    let cu = cards::ofhc_copper();
    let al2o3 = cards::alumina_ad995();
    let air = IdealGasEos { gas: IdealGas::new(1.4, 287.0).unwrap(), rho_ref: 1.2 };
    let cell: Vec<Material> = vec![cu.clone().into(), al2o3.clone().into(), Material::fluid(air.clone())];
    for m in &cell {
        m.validate().unwrap();
    }
    assert_eq!(cell[2].name(), "ideal gas");
    assert_eq!(cell[2].strength.shear_modulus(), 0.0);
    assert_eq!(cell[2].strength.flow_stress(&input(0.1, 1e3, 300.0)).unwrap(), 0.0);
    for (rho, e) in [(8930.0, 0.0), (9500.0, 1e5), (8500.0, 2e4)] {
        assert_eq!(cell[0].eos.pressure(rho, e).unwrap(), cu.eos.pressure(rho, e).unwrap());
        assert_eq!(cell[0].eos.sound_speed(rho, e).unwrap(), cu.eos.sound_speed(rho, e).unwrap());
        assert_eq!(cell[0].eos.temperature(rho, e).unwrap(), cu.eos.temperature(rho, e).unwrap());
    }
    assert_eq!(cell[2].eos.pressure(1.2, 2.5e5).unwrap(), air.pressure(1.2, 2.5e5).unwrap());
    let s = input(0.2, 1e5, 400.0);
    assert_eq!(cell[0].strength.flow_stress(&s).unwrap(), cu.strength.flow_stress(&s).unwrap());
    assert_eq!(cell[1].strength.flow_stress(&s).unwrap(), al2o3.strength.flow_stress(&s).unwrap());
    assert_eq!(cell[1].strength.bulking(), al2o3.strength.bulking());
    assert_eq!(cell[1].strength.min_pressure(0.5), al2o3.strength.min_pressure(0.5));
    assert!(matches!(cell[1].eos, AnyEos::Jh2Polynomial(_)) && matches!(cell[0].strength, AnyStrength::JohnsonCook(_)));
    // The same update through the enum and through the card.
    let l = [[-1e5, 0.0, 0.0], [0.0, 5e4, 0.0], [0.0, 0.0, 5e4]];
    let mut a = MaterialPoint::at_rest(cu.eos.rho0, 298.0).unwrap();
    let mut b = a;
    let thermal = cell[0].thermal.unwrap();
    for _ in 0..20 {
        update_material_point(&cu.eos, &cu.strength, &cu.thermal, &l, 1e-8, &mut a).unwrap();
        update_material_point(&cell[0].eos, &cell[0].strength, &thermal, &l, 1e-8, &mut b).unwrap();
    }
    assert_eq!(a, b);
}
