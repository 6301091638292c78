//! Material cards: the five materials of the aerosol-deposition study
//! (R. Saunders et al., J. Therm. Spray Technol. 2021), every parameter with
//! its source and provenance tag as in `docs/reference-values.md` (Material cards and flyer-plate Hugoniot):
//! **\[V\]** read in a public (secondary) source, **\[R\]** recalled from the
//! primary literature and not checked here, **\[C\]** computed.
//!
//! The JH-2 ceramic sets could not be checked against the primary papers
//! from this machine (no access to Johnson & Holmquist 1994, Anderson et al.
//! 1995, Holmquist et al. 2001); their cards say so. The tests hold the
//! models to the *formulas* with these parameters, not to the parameters
//! themselves.

use super::{Jh2Polynomial, JohnsonCook, JohnsonCookDamage, JohnsonHolmquist2, MieGruneisen, ThermalProperties};
use crate::materials::hugoniot::LinearHugoniot;

/// A Johnson–Cook metal with a Mie–Grüneisen EOS.
#[derive(Clone, Debug)]
pub struct MetalCard {
    /// Equation of state.
    pub eos: MieGruneisen,
    /// Strength and damage.
    pub strength: JohnsonCook,
    /// Thermal properties.
    pub thermal: ThermalProperties,
}

impl MetalCard {
    /// The linear Hugoniot of the EOS.
    pub fn hugoniot(&self) -> LinearHugoniot {
        LinearHugoniot { rho0: self.eos.rho0, c0: self.eos.c0, s: self.eos.s }
    }
}

/// A JH-2 ceramic with the JH-2 polynomial EOS.
#[derive(Clone, Debug)]
pub struct CeramicCard {
    /// Equation of state.
    pub eos: Jh2Polynomial,
    /// Strength, damage and bulking.
    pub strength: JohnsonHolmquist2,
    /// Thermal properties.
    pub thermal: ThermalProperties,
}

const GPA: f64 = 1e9;
const MPA: f64 = 1e6;
/// Taylor–Quinney factor 0.9 (Taylor & Quinney, Proc. R. Soc. A 143 (1934) 307).
const CHI: f64 = 0.9;

/// OFHC copper.
///
/// - JC strength A = 90 MPa, B = 292 MPa, n = 0.31, C = 0.025, m = 1.09,
///   T_m = 1356 K, T_r = 298 K \[V\] (Johnson & Cook 1983; Uintah
///   `JohnsonCookPlasticOFHCCopper.xml`);
/// - JC damage D1..D5 = 0.54, 4.89, −3.03, 0.014, 1.12 \[V\] (Johnson & Cook 1985;
///   Uintah `JohnsonCookDamageOFHCCopper.xml`);
/// - Mie–Grüneisen ρ0 = 8930 kg/m³, c0 = 3940 m/s, s = 1.489, Γ0 = 2.02 \[V\]
///   (Steinberg UCRL-MA-106439 via Uintah `SCG_CopperOFHC.xml`);
/// - G = 46 GPa (annealed) \[V\], c_p = 383 J/(kg K) \[V\].
pub fn ofhc_copper() -> MetalCard {
    MetalCard {
        eos: MieGruneisen {
            name: "OFHC copper".into(),
            rho0: 8930.0,
            c0: 3940.0,
            s: 1.489,
            gamma0: 2.02,
            cv: 383.0,
            t0: 298.0,
        },
        strength: JohnsonCook {
            name: "OFHC copper".into(),
            shear_modulus: 46.0 * GPA,
            a: 90.0 * MPA,
            b: 292.0 * MPA,
            n: 0.31,
            c: 0.025,
            m: 1.09,
            t_ref: 298.0,
            t_melt: 1356.0,
            rate_ref: 1.0,
            damage: Some(JohnsonCookDamage { d1: 0.54, d2: 4.89, d3: -3.03, d4: 0.014, d5: 1.12 }),
        },
        thermal: ThermalProperties { cp: 383.0, taylor_quinney: CHI },
    }
}

/// 4340 steel (Rc 30).
///
/// - JC strength A = 792 MPa, B = 510 MPa \[R\] (Johnson & Cook 1983, not
///   re-read; the shear-yield forms 457.3 = 792/√3 and 294.4 = 510/√3 MPa are
///   \[V\]), n = 0.26, C = 0.014, m = 1.03, T_m = 1793 K, T_r = 298 K \[V\];
/// - JC damage D1..D5 = 0.05, 3.44, −2.12, 0.002, 0.61 \[V\] (Johnson & Cook
///   1985; Uintah `JohnsonCookDamage4340Steel.xml`);
/// - Mie–Grüneisen ρ0 = 7850 kg/m³, c0 = 4578 m/s, s = 1.33, Γ0 = 1.67 \[R\]
///   (Steinberg 1996, not re-read);
/// - G = 77.5 GPa, c_p = 477 J/(kg K) \[V\].
pub fn steel_4340() -> MetalCard {
    MetalCard {
        eos: MieGruneisen {
            name: "4340 steel".into(),
            rho0: 7850.0,
            c0: 4578.0,
            s: 1.33,
            gamma0: 1.67,
            cv: 477.0,
            t0: 298.0,
        },
        strength: JohnsonCook {
            name: "4340 steel".into(),
            shear_modulus: 77.5 * GPA,
            a: 792.0 * MPA,
            b: 510.0 * MPA,
            n: 0.26,
            c: 0.014,
            m: 1.03,
            t_ref: 298.0,
            t_melt: 1793.0,
            rate_ref: 1.0,
            damage: Some(JohnsonCookDamage { d1: 0.05, d2: 3.44, d3: -2.12, d4: 0.002, d5: 0.61 }),
        },
        thermal: ThermalProperties { cp: 477.0, taylor_quinney: CHI },
    }
}

/// 42CrMo4 steel of DynELA's code-to-code Taylor benchmark
/// (`../shared/reference/physics-models.md` §6.7 \[V\]: P. Pantalé,
/// DynELA v3.0 `Documentation/ImpactSamples.tex` and
/// `Samples/Taylor/Taylor-Axi/Taylor.py`).
///
/// - JC strength A = 806 MPa, B = 614 MPa, C = 0.0089, n = 0.168, m = 1.1,
///   reference strain rate 1 /s, T_r = 20 °C, T_m = 1540 °C, no damage \[V\];
/// - elastic E = 206.9 GPa (the sample script has 206 GPa), ν = 0.3 \[V\], so
///   G = E/(2(1 + ν)) = 79.58 GPa and K = E/(3(1 − 2ν)) = 172.4 GPa;
/// - ρ0 = 7830 kg/m³, c_p = 460 J/(kg K), Taylor–Quinney 0.9 \[V\];
/// - DynELA's pressure is hypoelastic, $\dot p = -K\,\mathrm{tr}\,\mathbf D$,
///   with no thermal part. Here it is the Mie–Grüneisen form with s = 0 and
///   Γ0 = 0, $p = K(1 - \rho_0/\rho)$ in compression and $K(\rho/\rho_0 - 1)$
///   in tension, $c_0 = \sqrt{K/\rho_0}$ = 4692.5 m/s: the same to first
///   order in the volumetric strain; at the 3 % of the initial impact shock
///   (about 5 GPa) the two pressures differ by 1.6 %, later by less.
pub fn steel_42crmo4() -> MetalCard {
    let (e, nu, rho0) = (206.9 * GPA, 0.3, 7830.0);
    let bulk = e / (3.0 * (1.0 - 2.0 * nu));
    MetalCard {
        eos: MieGruneisen {
            name: "42CrMo4 steel".into(),
            rho0,
            c0: (bulk / rho0).sqrt(),
            s: 0.0,
            gamma0: 0.0,
            cv: 460.0,
            t0: 293.15,
        },
        strength: JohnsonCook {
            name: "42CrMo4 steel".into(),
            shear_modulus: e / (2.0 * (1.0 + nu)),
            a: 806.0 * MPA,
            b: 614.0 * MPA,
            n: 0.168,
            c: 0.0089,
            m: 1.1,
            t_ref: 293.15,
            t_melt: 1813.15,
            rate_ref: 1.0,
            damage: None,
        },
        thermal: ThermalProperties { cp: 460.0, taylor_quinney: CHI },
    }
}

fn ceramic(name: &str, rho0: f64, k: [f64; 3], jh: JohnsonHolmquist2, cp: f64) -> CeramicCard {
    CeramicCard {
        eos: Jh2Polynomial { name: name.into(), rho0, k1: k[0], k2: k[1], k3: k[2] },
        strength: jh,
        thermal: ThermalProperties { cp, taylor_quinney: CHI },
    }
}

/// The JH-2 example ceramic of Johnson & Holmquist (1994), self-consistent
/// (its HEL and P_HEL satisfy the uniaxial-strain identity) [R, not checked
/// against the paper]: ρ0 = 3700, G = 90.16 GPa, A = 0.93, B = 0.31, C = 0,
/// M = N = 0.6, T = 0.2 GPa, HEL = 2.79 GPa, P_HEL = 1.46 GPa, D1 = 0.005,
/// D2 = 1, K1 = 130.95 GPa, β = 1; σ*_fmax not given (taken as 1e9, no cap).
/// Used for the HEL test because it is self-consistent; c_p = 880 J/(kg K)
/// (alumina-like, \[R\]).
pub fn jh2_example_ceramic() -> CeramicCard {
    let jh = JohnsonHolmquist2 {
        name: "JH-2 example ceramic (1994)".into(),
        shear_modulus: 90.16 * GPA,
        a: 0.93,
        b: 0.31,
        c: 0.0,
        m: 0.6,
        n: 0.6,
        tensile_strength: 0.2 * GPA,
        sf_max: 1e9,
        hel: 2.79 * GPA,
        p_hel: 1.46 * GPA,
        d1: 0.005,
        d2: 1.0,
        eps_f_min: 0.0,
        beta: 1.0,
        k1: 130.95 * GPA,
        rate_ref: 1.0,
    };
    ceramic("JH-2 example ceramic (1994)", 3700.0, [130.95 * GPA, 0.0, 0.0], jh, 880.0)
}

/// Alumina AD-995 (99.5 %), JH-2 after Anderson, Johnson & Holmquist (1995)
/// **\[R\], not checked; several entries uncertain in the reference**: ρ0 = 3890,
/// G = 152 GPa, A = 0.88, B = 0.28, C = 0.007, M = 0.6, N = 0.64, T = 0.462 GPa,
/// σ*_fmax = 1.0 (uncertain), HEL = 6.57 GPa (uncertain), D1 = 0.01 (0.01–0.0125
/// in the reference), D2 = 0.7, K1/K2/K3 = 231/−160/2774 GPa, β = 1. P_HEL is not
/// given: 3.51 GPa is the value that makes the EOS and the uniaxial-strain
/// identity consistent with the HEL \[C\]. c_p = 880 J/(kg K) \[R\].
pub fn alumina_ad995() -> CeramicCard {
    let jh = JohnsonHolmquist2 {
        name: "alumina AD-995".into(),
        shear_modulus: 152.0 * GPA,
        a: 0.88,
        b: 0.28,
        c: 0.007,
        m: 0.6,
        n: 0.64,
        tensile_strength: 0.462 * GPA,
        sf_max: 1.0,
        hel: 6.57 * GPA,
        p_hel: 3.51 * GPA,
        d1: 0.01,
        d2: 0.7,
        eps_f_min: 0.0,
        beta: 1.0,
        k1: 231.0 * GPA,
        rate_ref: 1.0,
    };
    ceramic("alumina AD-995", 3890.0, [231.0 * GPA, -160.0 * GPA, 2774.0 * GPA], jh, 880.0)
}

/// Silicon carbide, the Holmquist & Johnson "SiC-N" set as used in LS-DYNA
/// decks [V, secondary: public decks give K1 = 204.785 GPa, G = 183 GPa,
/// HEL = 14.457 GPa, P_HEL = 5.9 GPa, T = 0.37 GPa, A = 0.96, B = 0.35, C = 0,
/// N = 0.65, M = 1, D1 = D2 = 0.48, σ*_fmax = 0.8, β = 1]; ρ0 = 3215 \[R\]
/// (3163 in one deck). Not self-consistent (P_HEL 5.9 GPa implies HEL 13.1
/// GPa \[C\]): HEL and P_HEL are used as given normalisers. c_p = 750 J/(kg K) \[R\].
pub fn silicon_carbide() -> CeramicCard {
    let jh = JohnsonHolmquist2 {
        name: "silicon carbide".into(),
        shear_modulus: 183.0 * GPA,
        a: 0.96,
        b: 0.35,
        c: 0.0,
        m: 1.0,
        n: 0.65,
        tensile_strength: 0.37 * GPA,
        sf_max: 0.8,
        hel: 14.457 * GPA,
        p_hel: 5.9 * GPA,
        d1: 0.48,
        d2: 0.48,
        eps_f_min: 0.0,
        beta: 1.0,
        k1: 204.785 * GPA,
        rate_ref: 1.0,
    };
    ceramic("silicon carbide", 3215.0, [204.785 * GPA, 0.0, 0.0], jh, 750.0)
}

/// Aluminium nitride after Holmquist, Templeton & Bishnoi (2001, IJIE 25, 211)
/// **\[R\], not checked**: ρ0 = 3226, G = 127 GPa, A = 0.85, B = 0.31, C = 0.013,
/// M = 0.21 (0.21 or 0.29 in the reference), N = 0.29, T = 0.32 GPa, HEL = 9 GPa,
/// D1 = 0.02, D2 = 1.85, K1/K2 = 201/260 GPa, β = 1; σ*_fmax not given (no cap);
/// P_HEL = 5.0 GPa makes the HEL consistent \[C\]. The phase change near 20 GPa
/// is not modelled. c_p = 740 J/(kg K) \[R\].
pub fn aluminium_nitride() -> CeramicCard {
    let jh = JohnsonHolmquist2 {
        name: "aluminium nitride".into(),
        shear_modulus: 127.0 * GPA,
        a: 0.85,
        b: 0.31,
        c: 0.013,
        m: 0.21,
        n: 0.29,
        tensile_strength: 0.32 * GPA,
        sf_max: 1e9,
        hel: 9.0 * GPA,
        p_hel: 5.0 * GPA,
        d1: 0.02,
        d2: 1.85,
        eps_f_min: 0.0,
        beta: 1.0,
        k1: 201.0 * GPA,
        rate_ref: 1.0,
    };
    ceramic("aluminium nitride", 3226.0, [201.0 * GPA, 260.0 * GPA, 0.0], jh, 740.0)
}

/// A material card of either family, as [`card`] returns it.
#[derive(Clone, Debug)]
pub enum Card {
    /// A Johnson–Cook metal.
    Metal(MetalCard),
    /// A JH-2 ceramic.
    Ceramic(CeramicCard),
}

impl From<Card> for super::Material {
    fn from(c: Card) -> Self {
        match c {
            Card::Metal(m) => m.into(),
            Card::Ceramic(m) => m.into(),
        }
    }
}

/// The names [`card`] knows: the five materials of the aerosol-deposition
/// study, the JH-2 example ceramic and the 42CrMo4 steel of the Taylor
/// code-to-code test.
pub const CARD_NAMES: [&str; 7] =
    ["copper", "steel-4340", "alumina", "silicon-carbide", "aluminium-nitride", "jh2-example-ceramic", "steel-42crmo4"];

/// The card called `name` (one of [`CARD_NAMES`]: `copper` = [`ofhc_copper`],
/// `steel-4340` = [`steel_4340`], `alumina` = [`alumina_ad995`],
/// `silicon-carbide`, `aluminium-nitride`, `jh2-example-ceramic`,
/// `steel-42crmo4` = [`steel_42crmo4`]); any other
/// name is an error listing the known ones.
pub fn card(name: &str) -> Result<Card, super::MaterialError> {
    Ok(match name {
        "copper" => Card::Metal(ofhc_copper()),
        "steel-4340" => Card::Metal(steel_4340()),
        "alumina" => Card::Ceramic(alumina_ad995()),
        "silicon-carbide" => Card::Ceramic(silicon_carbide()),
        "aluminium-nitride" => Card::Ceramic(aluminium_nitride()),
        "jh2-example-ceramic" => Card::Ceramic(jh2_example_ceramic()),
        "steel-42crmo4" => Card::Metal(steel_42crmo4()),
        other => {
            return Err(super::MaterialError::InvalidParameter {
                material: other.into(),
                field: "card name",
                reason: format!("unknown; known cards: {}", CARD_NAMES.join(", ")),
            });
        }
    })
}
