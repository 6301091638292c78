//! Loth (2008): compressibility and rarefaction effects on sphere drag
//! (E. Loth, AIAA J. 46 (2008) 2219–2228) with the two errata of Harrison
//! (AIAA J. 59 (2021) 3288): the $2\sqrt\pi/(3s)$ term of $C_{D,fm}$ and the
//! unprimed $C_{D,fm}$ in the Reynolds-number interpolation. Branch switches
//! at $Re = 45$, $M = 1.45$ ($C_M$) and $M = 0.89$ ($G_M$), constant 42500
//! (Clift–Gauvin), as in Loth (2008) with Harrison's errata (restated in
//! `docs/theory/particles.md`).

use super::{DragInput, DragLaw, LawError, finite_positive};
use crate::real::Real;

/// Loth's drag law.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loth;

/// Free-molecular drag coefficient $C_{D,fm}(s)$ (with Harrison's correction).
pub(crate) fn cd_free_molecular<T: Real>(s: T) -> T {
    let pi = std::f64::consts::PI;
    let s2 = s * s;
    (T::one() + T::c(2.0) * s2) * (-s2).exp() / (s2 * s * T::c(pi.sqrt()))
        + (T::c(4.0) * s2 * s2 + T::c(4.0) * s2 - T::one()) * s.erf() / (T::c(2.0) * s2 * s2)
        + T::c(2.0 * pi.sqrt() / 3.0) / s
}

impl DragLaw for Loth {
    fn name(&self) -> &'static str {
        "Loth"
    }
    fn stokes_factor<T: Real>(&self, st: &DragInput<T>) -> Result<T, LawError> {
        st.check(self.name())?;
        let (re, m) = (st.re, st.mach);
        let stokes_re = T::one() + T::c(0.15) * if re.value() > 0.0 { re.powf(0.687) } else { T::zero() };
        if re.value() <= 45.0 {
            let kn = st.kn;
            let fkn = T::one() / (T::one() + kn * (T::c(2.514) + T::c(0.8) * (T::c(-0.55) / kn).exp()));
            let m4 = m.powi(4);
            let s = st.speed_ratio();
            // M^4 C_D,fm,Re Re/24 vanishes like M^3 Re as M -> 0; below s = 1e-4 it is
            // below 1e-12 relative and C_D,fm loses digits to cancellation: dropped.
            let fm_part = if s.value() > 1e-4 {
                let cdfm = cd_free_molecular(s);
                let cdfm_re = cdfm / (T::one() + (cdfm / T::c(1.63) - T::one()) * (re / T::c(45.0)).sqrt());
                m4 * cdfm_re * re / T::c(24.0)
            } else {
                T::zero()
            };
            finite_positive(self.name(), st, (stokes_re * fkn + fm_part) / (T::one() + m4))
        } else {
            let cm = if m.value() <= 1.45 {
                T::c(5.0 / 3.0) + T::c(2.0 / 3.0) * (T::c(3.0) * (m + T::c(0.1)).ln()).tanh()
            } else {
                T::c(2.044) + T::c(0.2) * (T::c(-1.8) * (m / T::c(1.5)).ln().sq()).exp()
            };
            let gm = if m.value() <= 0.89 {
                T::one() - T::c(1.525) * m.powi(4)
            } else {
                T::c(2e-4) + T::c(8e-4) * (T::c(12.77) * (m - T::c(2.02))).tanh()
            };
            let hm = T::one() - T::c(0.258) * cm / (T::one() + T::c(514.0) * gm);
            finite_positive(
                self.name(),
                st,
                stokes_re * hm + T::c(0.42) * cm / (T::one() + T::c(42500.0) * gm / re.powf(1.16)) * re / T::c(24.0),
            )
        }
    }
}
