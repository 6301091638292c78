//! The Persson–Peraire modal sensor of [`super::ArtificialViscosity`].
//!
//! [`PerssonPeraire`] (Persson & Peraire, "Sub-cell shock capturing for
//! discontinuous Galerkin methods", AIAA 2006-112) looks at the share of the
//! highest modes of a sensor variable
//! $\phi$ (ρ by default, as PyFR): with $\phi$ in orthonormal Legendre modes
//! $m_{\mathbf k}$ on the element,
//! $$S_e = \frac{\sum_{\max_d k_d = N} m_{\mathbf k}^2}{\sum_{\mathbf k} m_{\mathbf k}^2}
//!   = \frac{\langle\phi - \hat\phi, \phi - \hat\phi\rangle}{\langle\phi, \phi\rangle},
//! \qquad s_e = \log_{10} S_e,$$
//! where $\hat\phi$ drops the modes whose largest index is $N$ (the
//! tensor-product reading of "truncated to degree $N - 1$"; the inner
//! products are those of the reference element), and
//! $$\varepsilon_e = \min\Big(\varepsilon_{\max},\;
//!   r(s_e)\,c_\varepsilon\,\lambda_e\,\frac{h_e}{N}\Big),\qquad
//! r(s) = \begin{cases} 0 & s < s_0 - \kappa\\
//!   \tfrac12\big(1 + \sin\tfrac{\pi (s - s_0)}{2\kappa}\big) & |s - s_0| \le \kappa\\
//!   1 & s > s_0 + \kappa\end{cases},\qquad s_0 = -(c_0 + 4\log_{10} N),$$
//! with $\lambda_e$ the largest wave speed $\max_{i,d}\lambda_{\max}(\mathbf u_i,
//! \mathbf e_d)$ over the element's nodes ($|v_d| + c$ for Euler). The ramp
//! and $s_0 \sim \log_{10} N^{-4}$ are Persson & Peraire's (their §3; the
//! form is PyFR's `shocksensor.mako` and mirgecom's `artificial_viscosity`,
//! `navier-stokes-and-shock-capturing.md` §4.1); $\varepsilon_0 = c_\varepsilon
//! \lambda h/N$ is their scaling with $c_\varepsilon$ a parameter, so the
//! viscosity has SI units in any problem (PyFR asks for an absolute
//! `max-artvisc` instead; [`PerssonPeraire::with_max_viscosity`] is that cap).
//! Defaults, chosen here and measured in the `shock-capturing` study
//! (`docs/theory/shock-capturing.md` §3): $c_0 = 3$ (PyFR's documented
//! example has $c_0 = 2$, mirgecom's double Mach example $c_0 \approx 4.1$),
//! $\kappa = 1$ (mirgecom), $c_\varepsilon = 1$, no cap.
//!
//! Here $h_e = |\Omega_e|^{1/D}$ is the element's length.

use super::artificial_viscosity::{
    ElementData, ElementViscosity, SENSOR_FLOOR, ViscositySensor, element_states, invalid, max_wave_speed,
    non_negative, positive_or_infinite,
};
use super::indicator::{IndicatorVariable, highest_mode_fraction, variable_values, with_scratch};
use crate::dg::kernel::LineLength;
use crate::dg::{DgError, DgOperators};
use crate::equations::ConservationLaw;

/// The default $c_0$ of [`PerssonPeraire`] (see the module documentation).
pub const PP_THRESHOLD_OFFSET: f64 = 3.0;
/// The default ramp half-width $\kappa$ of [`PerssonPeraire`] (mirgecom's default).
pub const PP_RAMP_HALF_WIDTH: f64 = 1.0;
/// The default $c_\varepsilon$ of [`PerssonPeraire`].
pub const PP_VISCOSITY_SCALE: f64 = 1.0;

/// The Persson–Peraire (2006) modal sensor with the smooth ramp (see the
/// module documentation), on the variable `I`.
#[derive(Clone, Debug, PartialEq)]
pub struct PerssonPeraire<I> {
    variable: I,
    offset: f64,
    half_width: f64,
    scale: f64,
    max_viscosity: f64,
}

impl<I> PerssonPeraire<I> {
    /// The sensor on `variable` with the defaults [`PP_THRESHOLD_OFFSET`],
    /// [`PP_RAMP_HALF_WIDTH`], [`PP_VISCOSITY_SCALE`] and no cap.
    pub fn new(variable: I) -> Self {
        Self {
            variable,
            offset: PP_THRESHOLD_OFFSET,
            half_width: PP_RAMP_HALF_WIDTH,
            scale: PP_VISCOSITY_SCALE,
            max_viscosity: f64::INFINITY,
        }
    }

    /// $c_0$ in $s_0 = -(c_0 + 4\log_{10}N)$: larger switches on earlier;
    /// an error unless finite.
    pub fn with_threshold_offset(mut self, c0: f64) -> Result<Self, DgError> {
        if !c0.is_finite() {
            return Err(invalid("threshold_offset", format!("{c0} must be finite")));
        }
        self.offset = c0;
        Ok(self)
    }

    /// The ramp half-width $\kappa$ (decades of $S_e$); an error unless
    /// positive and finite.
    pub fn with_ramp_half_width(mut self, kappa: f64) -> Result<Self, DgError> {
        if !(kappa > 0.0 && kappa.is_finite()) {
            return Err(invalid("ramp_half_width", format!("{kappa} must be in (0, inf)")));
        }
        self.half_width = kappa;
        Ok(self)
    }

    /// $c_\varepsilon$ in $\varepsilon_0 = c_\varepsilon\lambda h/N$; an error
    /// unless in $[0, \infty)$.
    pub fn with_viscosity_scale(mut self, c: f64) -> Result<Self, DgError> {
        self.scale = non_negative("viscosity_scale", c)?;
        Ok(self)
    }

    /// The cap $\varepsilon_{\max}$ (m²/s); an error unless positive
    /// (infinity means no cap).
    pub fn with_max_viscosity(mut self, eps: f64) -> Result<Self, DgError> {
        self.max_viscosity = positive_or_infinite("max_viscosity", eps)?;
        Ok(self)
    }

    /// The variable the sensor looks at.
    pub fn variable(&self) -> &I {
        &self.variable
    }

    /// $(c_0, \kappa, c_\varepsilon, \varepsilon_{\max})$.
    pub fn parameters(&self) -> (f64, f64, f64, f64) {
        (self.offset, self.half_width, self.scale, self.max_viscosity)
    }

    /// $s_0 = -(c_0 + 4\log_{10}N)$ at degree `degree` ≥ 1.
    pub fn threshold(&self, degree: usize) -> f64 {
        -(self.offset + 4.0 * (degree.max(1) as f64).log10())
    }

    /// The ramp $r(s) \in [0, 1]$ at degree `degree`; $r(-\infty) = 0$, and
    /// a NaN sensor gives 0.
    pub fn ramp(&self, s: f64, degree: usize) -> f64 {
        let x = s - self.threshold(degree);
        if x.is_nan() || x < -self.half_width {
            0.0
        } else if x > self.half_width {
            1.0
        } else {
            0.5 * (1.0 + (std::f64::consts::FRAC_PI_2 * x / self.half_width).sin())
        }
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, I: IndicatorVariable<D, NV, L>>
    ViscositySensor<D, NV, L> for PerssonPeraire<I>
{
    fn element_viscosity<N: LineLength>(
        &self,
        law: &L,
        ops: &DgOperators,
        n: N,
        u: &[[f64; NV]],
        element: &ElementData<NV>,
    ) -> Result<ElementViscosity, (usize, String)> {
        let u = element_states::<D, NV>(ops, u)?;
        let nn = u.len();
        let size = element.checked_size()?;
        let fraction = with_scratch(nn, |modes| {
            variable_values(&self.variable, law, u, modes, "viscosity sensor")?;
            Ok(highest_mode_fraction::<D, N>(ops, n, modes))
        })?;
        let sensor = if fraction > 0.0 { fraction.log10().max(SENSOR_FLOOR) } else { SENSOR_FLOOR };
        let degree = ops.degree();
        let r = self.ramp(sensor, degree);
        if r == 0.0 || self.scale == 0.0 {
            return Ok(ElementViscosity { sensor, viscosity: 0.0 });
        }
        let speed = max_wave_speed(law, u)?;
        let viscosity = (r * self.scale * speed * size / degree as f64).min(self.max_viscosity);
        Ok(ElementViscosity { sensor, viscosity })
    }

    fn name(&self) -> &'static str {
        "persson-peraire"
    }

    fn validate(&self) -> Result<(), DgError> {
        self.variable.validate()
    }
}
