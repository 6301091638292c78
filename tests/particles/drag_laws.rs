//! Drag and heat-transfer laws (issue #6, item 2): reference values of
//! `docs/reference-values.md` (mean free path and Cunningham correction,
//! Henderson and Loth drag anchors, particle heat transfer: [C] anchors of the
//! stated formulas), limits and properties.

use kinspray::gas::{Keyes, R_AIR, ViscosityLaw, mean_free_path};
use kinspray::particles::drag::{
    CunninghamConstants, DragInput, DragLaw, Epstein, Henderson, Loth, SchillerNaumann, Stokes, StokesCunningham,
};
use kinspray::particles::heat::{CarlsonHoglund, HeatTransferLaw, RanzMarshall};
use proptest::prelude::*;

/// A drag input at (Re, M), gamma = 1.4, Kn from the Re-M identity.
fn at(re: f64, m: f64) -> DragInput<f64> {
    DragInput::from_re_mach(re, m, 1.4).unwrap()
}

#[test]
fn henderson_matches_the_reference_anchors() {
    // docs/reference-values.md (Henderson drag anchors), Tw/T = 1, gamma = 1.4, original blend [C].
    for (re, m, cd) in [
        (0.1, 0.1, 46.271),
        (1.0, 0.5, 10.100),
        (1.0, 1.5, 4.048),
        (10.0, 0.3, 3.935),
        (10.0, 2.0, 1.9995),
        (100.0, 0.5, 1.0894),
        (100.0, 2.0, 1.4503),
        (1000.0, 0.3, 0.500),
    ] {
        let got = Henderson.cd(&at(re, m)).unwrap();
        assert!((got / cd - 1.0).abs() < 2e-3, "Henderson ({re}, {m}): {got} vs {cd}");
    }
    // Branch values at Re = 1, 10, 100: CD_sub(M = 1), CD_sup(M = 1.75).
    for (re, sub, sup) in [(1.0, 6.6715, 2.7366), (10.0, 3.6295, 2.0730), (100.0, 1.3288, 1.4903)] {
        assert!((Henderson.cd(&at(re, 1.0)).unwrap() / sub - 1.0).abs() < 1e-3, "sub {re}");
        assert!((Henderson.cd(&at(re, 1.75)).unwrap() / sup - 1.0).abs() < 1e-3, "sup {re}");
    }
}

#[test]
fn loth_matches_the_reference_anchors() {
    // docs/reference-values.md (Loth drag anchors) [C], away from the branch switches.
    for (re, m, cd) in [
        (1.0, 0.5, 8.593),
        (1.0, 1.5, 3.326),
        (10.0, 0.3, 3.729),
        (10.0, 2.0, 2.244),
        (100.0, 0.5, 1.0935),
        (100.0, 2.0, 1.3983),
        (1000.0, 0.3, 0.4664),
    ] {
        let got = Loth.cd(&at(re, m)).unwrap();
        assert!((got / cd - 1.0).abs() < 2e-3, "Loth ({re}, {m}): {got} vs {cd}");
    }
}

#[test]
fn cunningham_table_at_the_chamber_pressure() {
    // docs/reference-values.md (mean free path and Cunningham correction) [C]: 1.33 mbar, 300 K, Keyes viscosity.
    let lam: f64 = mean_free_path(Keyes::AIR.viscosity(300.0f64).unwrap(), 133.3, R_AIR, 300.0).unwrap();
    for (d_um, kn, davies, allen) in
        [(0.1, 511.0, 1694.0, 1738.0), (0.5, 102.0, 339.0, 348.0), (1.0, 51.0, 170.0, 174.0), (2.0, 26.0, 85.0, 87.0)]
    {
        let k: f64 = lam / (d_um * 1e-6);
        // The table prints whole numbers: compare to half a unit.
        assert!((k - kn).abs() <= 0.5, "Kn at {d_um} um: {k}");
        let cd: f64 = StokesCunningham(CunninghamConstants::DAVIES).correction(k);
        let ca: f64 = StokesCunningham(CunninghamConstants::ALLEN_RAABE).correction(k);
        // Whole numbers again; the table's Kn is itself rounded (0.2 % at 1.33 mbar).
        assert!(
            (cd - davies).abs() <= 0.5 + 2e-3 * davies && (ca - allen).abs() <= 0.5 + 2e-3 * allen,
            "{d_um} um: {cd} {ca}"
        );
    }
}

#[test]
fn limits_reduce_to_stokes_and_epstein() {
    // Re -> 0 in the continuum: Schiller-Naumann, Loth and Henderson tend to Stokes (f -> 1).
    let cont: DragInput<f64> = DragInput { re: 1e-6, mach: 1e-9, kn: 1e-8, gamma: 1.4, wall_temperature_ratio: 1.0 };
    for f in [
        SchillerNaumann.stokes_factor(&cont).unwrap(),
        Loth.stokes_factor(&cont).unwrap(),
        Henderson.stokes_factor(&cont).unwrap(),
    ] {
        assert!((f - 1.0).abs() < 1e-3, "{f}");
    }
    // Kn -> infinity at low Mach: Cunningham (Davies) and Loth approach Epstein with diffuse
    // reflection within the few per cent that separate the fits (Millikan's data).
    for kn in [100.0, 1000.0] {
        let s: DragInput<f64> = DragInput {
            re: 1e-4,
            mach: 1e-4 * kn / (std::f64::consts::PI * 0.7f64).sqrt(),
            kn,
            gamma: 1.4,
            wall_temperature_ratio: 1.0,
        };
        let ep = Epstein::DIFFUSE.stokes_factor(&s).unwrap();
        let cu = StokesCunningham(CunninghamConstants::DAVIES).stokes_factor(&s).unwrap();
        let lo = Loth.stokes_factor(&s).unwrap();
        assert!(
            (cu / ep - 1.0).abs() < 0.04 && (lo / ep - 1.0).abs() < 0.04,
            "Kn {kn}: Epstein {ep}, Cunningham {cu}, Loth {lo}"
        );
    }
    assert_eq!(Stokes.stokes_factor(&cont).unwrap(), 1.0);
}

#[test]
fn heat_transfer_limits() {
    let s = at(100.0, 0.01);
    assert!((RanzMarshall.nusselt(&s, 0.72).unwrap() - (2.0 + 0.6 * 10.0 * 0.72f64.powf(1.0 / 3.0))).abs() < 1e-12);
    // Carlson-Hoglund tends to its continuum value as M/Re -> 0, and drops with rarefaction.
    let cont: DragInput<f64> = DragInput { re: 100.0, mach: 1e-8, kn: 1e-10, gamma: 1.4, wall_temperature_ratio: 1.0 };
    let nu0 = 2.0 + 0.459 * 100f64.powf(0.55) * 0.72f64.powf(0.33);
    assert!((CarlsonHoglund.nusselt(&cont, 0.72).unwrap() - nu0).abs() < 1e-6);
    assert!(CarlsonHoglund.nusselt(&at(0.1, 0.5), 0.72).unwrap() < 0.1 * nu0);
}

proptest! {
    /// Drag never pushes the particle along the relative velocity (f ≥ 0) and is
    /// finite at vanishing relative velocity and at M = 0, 1, 1.75, 10.
    #[test]
    fn drag_is_non_negative_and_finite(log_re in -6.0f64..5.0, m_idx in 0usize..6, log_kn in -6.0f64..3.0) {
        let m = [0.0, 0.3, 1.0, 1.75, 10.0, 2.5][m_idx];
        let s = DragInput { re: 10f64.powf(log_re), mach: m, kn: 10f64.powf(log_kn), gamma: 1.4, wall_temperature_ratio: 1.0 };
        for (name, f) in [
            ("Stokes", Stokes.stokes_factor(&s).unwrap()),
            ("Schiller-Naumann", SchillerNaumann.stokes_factor(&s).unwrap()),
            ("Cunningham", StokesCunningham(CunninghamConstants::DAVIES).stokes_factor(&s).unwrap()),
            ("Epstein", Epstein::DIFFUSE.stokes_factor(&s).unwrap()),
            ("Henderson", Henderson.stokes_factor(&s).unwrap()),
            ("Loth", Loth.stokes_factor(&s).unwrap()),
        ] {
            prop_assert!(f.is_finite() && f >= 0.0, "{} at {:?}: {}", name, s, f);
        }
        for nu in [RanzMarshall.nusselt(&s, 0.72).unwrap(), CarlsonHoglund.nusselt(&s, 0.72).unwrap()] {
            prop_assert!(nu.is_finite() && nu > 0.0);
        }
    }
}

/// At zero relative velocity (Re = M = 0) the factors stay finite.
#[test]
fn zero_relative_velocity_is_finite() {
    let s: DragInput<f64> = DragInput { re: 0.0, mach: 0.0, kn: 50.0, gamma: 1.4, wall_temperature_ratio: 1.0 };
    for f in [
        Henderson.stokes_factor(&s).unwrap(),
        Loth.stokes_factor(&s).unwrap(),
        SchillerNaumann.stokes_factor(&s).unwrap(),
        Epstein::DIFFUSE.stokes_factor(&s).unwrap(),
    ] {
        assert!(f.is_finite() && f > 0.0, "{f}");
    }
}
