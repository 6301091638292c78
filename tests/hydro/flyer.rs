//! Flyer-plate impacts with the Mie–Grüneisen EOS against impedance matching.

use super::common::{FLYER_TIME, flyer, flyer_measures, mass_error};
use kinspray::materials::cards::{ofhc_copper, steel_4340};
use kinspray::materials::hugoniot::flyer_plate;

#[test]
fn copper_and_steel_flyer_plates_match_impedance_matching() {
    // §6.5 of physics-models.md: Cu on Cu at 400 m/s 7.57 GPa, 4340 on 4340 7.61 GPa.
    for (a, b, quoted) in [
        (ofhc_copper(), ofhc_copper(), Some(7.57e9)),
        (steel_4340(), steel_4340(), Some(7.61e9)),
        (ofhc_copper(), steel_4340(), None),
    ] {
        let exact = flyer_plate(&a.hugoniot(), &b.hugoniot(), 400.0).unwrap();
        if let Some(q) = quoted {
            assert!((exact.pressure / q - 1.0).abs() < 1e-3, "{} vs {q}", exact.pressure);
        }
        let t = FLYER_TIME;
        let xs = 2e-3 + exact.shock_velocity * t;
        let h = flyer(&a, &b, 400.0, 300).unwrap();
        let (plateau, shock) = flyer_measures(&h, xs);
        assert!((plateau / exact.pressure - 1.0).abs() < 1e-3, "plateau {plateau} vs {}", exact.pressure);
        let speed = (shock - 2e-3) / t;
        assert!((speed / exact.shock_velocity - 1.0).abs() < 0.01, "shock speed {speed} vs {}", exact.shock_velocity);
        for k in 0..2 {
            assert!(mass_error(&h, k).abs() < 1e-13);
        }
    }
}
