//! Henderson (1976): drag of spheres in continuum and rarefied flow, sub-
//! and supersonic (C. B. Henderson, AIAA J. 14 (1976) 707–708), with the
//! original blend between $M = 1$ and $1.75$:
//! $C_D(M) = C_D^{sub}(1, Re) + \tfrac43(M - 1)\,[C_D^{sup}(1.75, Re) - C_D^{sub}(1, Re)]$.
//! $S = M\sqrt{\gamma/2}$, $T_w/T$ the sphere-to-gas temperature ratio.
//! Formulas as in `docs/reference-values.md` (Henderson drag anchors) (with the typos of one
//! public copy avoided: 1.53, 0.03, $M^8$).

use super::{DragInput, DragLaw, LawError, check_input, finite_positive};
use crate::real::Real;

/// Henderson's drag law.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Henderson;

/// $f = C_D Re/24$ of the subsonic branch at Mach `m` (with $M/Re$ given).
fn sub_f<T: Real>(re: T, m: T, m_over_re: T, gamma: f64, tw: f64) -> T {
    let s = m * T::c((0.5 * gamma).sqrt());
    let s_over_re = m_over_re * T::c((0.5 * gamma).sqrt());
    // exp(-0.247 Re/S) from S/Re, finite as both vanish; 0 in the continuum limit S/Re = 0.
    let decay = if s_over_re.value() > 0.0 { (T::c(-0.247) / s_over_re).exp() } else { T::zero() };
    let x = T::c(4.33) + T::c((3.65 - 1.53 * tw) / (1.0 + 0.353 * tw)) * decay;
    // 24 [Re + S x]^-1 * Re/24 = 1 / (1 + (S/Re) x)
    let t1 = T::one() / (T::one() + s_over_re * x);
    let sr = re.sqrt();
    let q = T::c(0.03) * re + T::c(0.48) * sr;
    let t2 = (T::c(-0.5) * m_over_re * sr).exp()
        * ((T::c(4.5) + T::c(0.38) * q) / (T::one() + q) + T::c(0.1) * m * m + T::c(0.2) * m.powi(8));
    let t3 = (T::one() - (-m_over_re).exp()) * T::c(0.6) * s;
    t1 + re / T::c(24.0) * (t2 + t3)
}

/// $C_D$ of the supersonic branch.
fn sup_cd<T: Real>(re: T, m: T, gamma: f64, tw: f64) -> T {
    let s = m * T::c((0.5 * gamma).sqrt());
    let r = (m / re).sqrt();
    let brace = T::c(2.0) + T::c(2.0) / (s * s) + T::c(1.058 * tw.sqrt()) / s - T::one() / s.powi(4);
    (T::c(0.9) + T::c(0.34) / (m * m) + T::c(1.86) * r * brace) / (T::one() + T::c(1.86) * r)
}

impl DragLaw for Henderson {
    fn name(&self) -> &'static str {
        "Henderson"
    }
    fn stokes_factor<T: Real>(&self, s: &DragInput<T>) -> Result<T, LawError> {
        s.check(self.name())?;
        let (re, m, g, tw) = (s.re, s.mach, s.gamma, s.wall_temperature_ratio);
        let mr = s.mach_over_re();
        if m.value() > 1.0 {
            check_input(self.name(), "Re", re.value(), re.value() > 0.0, "> 0 in the supersonic branches")?;
        }
        let f = if m.value() <= 1.0 {
            sub_f(re, m, mr, g, tw)
        } else if m.value() >= 1.75 {
            sup_cd(re, m, g, tw) * re / T::c(24.0)
        } else {
            // M/Re at M = 1 and 1.75 for the same Re.
            let (m1, m2) = (T::one(), T::c(1.75));
            let f1 = sub_f(re, m1, m1 / re, g, tw);
            let c2 = sup_cd(re, m2, g, tw) * re / T::c(24.0);
            f1 + T::c(4.0 / 3.0) * (m - T::one()) * (c2 - f1)
        };
        finite_positive(self.name(), s, f)
    }
}
