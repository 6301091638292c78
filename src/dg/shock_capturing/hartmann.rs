//! Hartmann's residual-based viscosity for [`super::ArtificialViscosity`].
//!
//! Hartmann & Houston (J. Comput. Phys. 183 (2002) 508) and Hartmann (Int.
//! J. Numer. Methods Fluids 51 (2006) 1131) add the viscosity
//! $$\varepsilon_e = C_\varepsilon\,h_e^{2-\beta}\sum_{i=1}^{m}|R_i(\mathbf u_h)|_e,
//! \qquad \mathbf R = \partial_t\mathbf u_h + \nabla\cdot\mathbf F(\mathbf u_h),$$
//! with $\mathbf R$ the residual of the equations in the element and
//! $0 \le \beta < \tfrac12$: in smooth flow $\mathbf R = O(h^N)$ and
//! $\varepsilon$ vanishes faster than the scheme's error, at a shock
//! $\mathbf R \sim [\mathbf u]/h$ and $\varepsilon \sim h^{1-\beta}$, a
//! first-order smearing over about one cell.
//!
//! **The residual of the scheme.** In the collocated Gauss–Lobatto DGSEM the
//! semidiscrete time derivative is, node by node, the strong divergence of
//! the interpolated flux plus the lifted face terms,
//! $\partial_t\mathbf u_i = -(\nabla\cdot\mathbf F)_i - \frac{s_i}{J_i w_0}
//! (\mathbf F^* - \mathbf F(\mathbf u_i))\cdot\mathbf n$ at face nodes. So
//! with the scheme's own $\partial_t\mathbf u_h$ the volume part of
//! $\mathbf R$ cancels exactly and the residual is the lifted face
//! mismatch; its element mean is
//! $$|R_i|_e = \frac{1}{|\Omega_e|}\sum_{f \subset \partial\Omega_e}\int_f
//!   \big|F^*_i(\mathbf u^-, \mathbf u^+, \mathbf n) - F_i(\mathbf u^-)\cdot\mathbf n\big|\,ds,$$
//! evaluated here with the local Lax–Friedrichs flux
//! $\mathbf F^* = \tfrac12(\mathbf F^- + \mathbf F^+)\cdot\mathbf n -
//! \tfrac12\lambda(\mathbf u^+ - \mathbf u^-)$, $\lambda$ the larger wave
//! speed of the two sides, on every interior face (the LGL face quadrature).
//! This needs no time derivative from a previous stage (the lag that
//! `gas-dynamics.md` §4.1 warns of) and reads the same in a steady run,
//! where $\partial_t\mathbf u_h \to 0$. It is the first-order part's
//! residual: a physical viscous term does not enter (a resolved viscous
//! shock has small face jumps, so small $\varepsilon$). Boundary faces are
//! not counted: an element at a boundary is seen through its interior
//! faces. Unlike the modal sensor of [`super::PerssonPeraire`] it sees a
//! jump that sits on an element face.
//!
//! **SI units.** Hartmann's formula is written for non-dimensional
//! variables. Here each component is divided by a reference scale $q_i$
//! the user gives (for Euler $\rho_\infty$, $\rho_\infty c_\infty$ for each
//! momentum, $\rho_\infty c_\infty^2$ for the energy), so
//! $r_e = \sum_i |R_i|_e / q_i$ is a rate (1/s), and $h^{-\beta}$ is made
//! dimensionless with a reference length $\ell$ (the problem's length, a
//! slit width, a domain):
//! $$\varepsilon_e = \min\Big(\varepsilon_{\max},\; c_{\max}\lambda_e\frac{h_e}{N},\;
//!   C_\varepsilon\,\tilde h_e^{2}\Big(\frac{\tilde h_e}{\ell}\Big)^{-\beta} r_e\Big),
//! \qquad \tilde h_e = \frac{h_e}{N},$$
//! with $\tilde h_e$ the resolution length of a degree-$N$ element and the
//! cap $c_{\max}\lambda_e h_e/N$ the first-order viscosity of
//! [`super::PerssonPeraire`] ($\lambda_e$ the largest wave speed in the
//! element). Defaults, chosen here before any run and not tuned:
//! $C_\varepsilon = 1$, $\beta = 0.1$ (the value our reference notes
//! recall as typical, inside Hartmann's range; not checked against the
//! paper), $c_{\max} = 1$, no absolute cap. With these, a strong shock
//! ($[u]/q \sim 1$) gets about $\lambda h/N^2$ before the cap.
//! The sensor value reported is $r_e$ (1/s).

use super::artificial_viscosity::{
    ElementData, ElementViscosity, ViscositySensor, element_states, invalid, max_wave_speed, non_negative,
    positive_or_infinite,
};
use crate::dg::kernel::LineLength;
use crate::dg::{DgError, DgOperators, DgSpace};
use crate::equations::ConservationLaw;

/// The default $C_\varepsilon$ of [`HartmannResidual`].
pub const HARTMANN_CONSTANT: f64 = 1.0;
/// The default $\beta$ of [`HartmannResidual`].
pub const HARTMANN_EXPONENT: f64 = 0.1;
/// The default $c_{\max}$ of [`HartmannResidual`] (the cap $c_{\max}\lambda h/N$).
pub const HARTMANN_CAP_SCALE: f64 = 1.0;

/// Hartmann's residual-based viscosity (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct HartmannResidual<const NV: usize> {
    length: f64,
    scales: [f64; NV],
    constant: f64,
    exponent: f64,
    cap_scale: f64,
    max_viscosity: f64,
}

impl<const NV: usize> HartmannResidual<NV> {
    /// The viscosity with reference length $\ell$ = `reference_length` (m)
    /// and reference scales $q_i$ = `scales` (the units of each conserved
    /// variable), the defaults [`HARTMANN_CONSTANT`], [`HARTMANN_EXPONENT`],
    /// [`HARTMANN_CAP_SCALE`] and no absolute cap. Errors unless the length
    /// and every scale are positive and finite.
    pub fn new(reference_length: f64, scales: [f64; NV]) -> Result<Self, DgError> {
        if !(reference_length > 0.0 && reference_length.is_finite()) {
            return Err(invalid("reference_length", format!("{reference_length} m must be in (0, inf)")));
        }
        if let Some((i, q)) = scales.iter().enumerate().find(|(_, q)| !(**q > 0.0 && q.is_finite())) {
            return Err(invalid("scales", format!("scales[{i}] = {q} must be in (0, inf)")));
        }
        Ok(Self {
            length: reference_length,
            scales,
            constant: HARTMANN_CONSTANT,
            exponent: HARTMANN_EXPONENT,
            cap_scale: HARTMANN_CAP_SCALE,
            max_viscosity: f64::INFINITY,
        })
    }

    /// $C_\varepsilon$; an error unless in $[0, \infty)$.
    pub fn with_constant(mut self, c: f64) -> Result<Self, DgError> {
        self.constant = non_negative("constant", c)?;
        Ok(self)
    }

    /// $\beta$; an error unless in $[0, 1/2)$.
    pub fn with_exponent(mut self, beta: f64) -> Result<Self, DgError> {
        if !(0.0..0.5).contains(&beta) {
            return Err(invalid("exponent", format!("{beta} must be in [0, 0.5)")));
        }
        self.exponent = beta;
        Ok(self)
    }

    /// $c_{\max}$ in the cap $c_{\max}\lambda_e h_e/N$; an error unless in
    /// $(0, \infty]$ (infinity: no relative cap).
    pub fn with_cap_scale(mut self, c: f64) -> Result<Self, DgError> {
        self.cap_scale = positive_or_infinite("cap_scale", c)?;
        Ok(self)
    }

    /// The absolute cap $\varepsilon_{\max}$ (m²/s); an error unless in
    /// $(0, \infty]$.
    pub fn with_max_viscosity(mut self, eps: f64) -> Result<Self, DgError> {
        self.max_viscosity = positive_or_infinite("max_viscosity", eps)?;
        Ok(self)
    }

    /// $(\ell, C_\varepsilon, \beta, c_{\max}, \varepsilon_{\max})$.
    pub fn parameters(&self) -> (f64, f64, f64, f64, f64) {
        (self.length, self.constant, self.exponent, self.cap_scale, self.max_viscosity)
    }

    /// The reference scales $q_i$.
    pub fn scales(&self) -> &[f64; NV] {
        &self.scales
    }

    /// The uncapped viscosity $C_\varepsilon\tilde h^2(\tilde h/\ell)^{-\beta} r$
    /// of an element of length `size` (m) at degree `degree` ≥ 1 with the
    /// normalised residual `rate` $r$ (1/s).
    pub fn residual_viscosity(&self, size: f64, degree: usize, rate: f64) -> f64 {
        let h = size / degree.max(1) as f64;
        self.constant * h * h * (h / self.length).powf(-self.exponent) * rate
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> ViscositySensor<D, NV, L> for HartmannResidual<NV> {
    fn element_viscosity<N: LineLength>(
        &self,
        law: &L,
        ops: &DgOperators,
        _: N,
        u: &[[f64; NV]],
        element: &ElementData<NV>,
    ) -> Result<ElementViscosity, (usize, String)> {
        let u = element_states::<D, NV>(ops, u)?;
        let size = element.checked_size()?;
        let mut rate = 0.0;
        for (i, (r, q)) in element.residual.iter().zip(&self.scales).enumerate() {
            if !(*r >= 0.0 && r.is_finite()) {
                return Err((0, format!("interface residual {r} of variable {i}")));
            }
            rate += r / q;
        }
        let degree = ops.degree();
        let eps = self.residual_viscosity(size, degree, rate);
        if eps == 0.0 {
            return Ok(ElementViscosity { sensor: rate, viscosity: 0.0 });
        }
        let cap = self.cap_scale * max_wave_speed(law, u)? * size / degree as f64;
        Ok(ElementViscosity { sensor: rate, viscosity: eps.min(cap).min(self.max_viscosity) })
    }

    fn name(&self) -> &'static str {
        "hartmann"
    }

    fn uses_residual(&self) -> bool {
        true
    }
}

/// The element mean of the interface residual (see the module
/// documentation) of `u` into `out` (one per element): every interior face
/// node with the face weights `face_weight`, divided by the element volumes
/// `volume`. An error names the global node whose state has no finite flux
/// or wave speed.
pub(super) fn interface_residual<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>(
    law: &L,
    space: &DgSpace<D>,
    u: &[[f64; NV]],
    face_weight: &[f64],
    volume: &[f64],
    out: &mut [[f64; NV]],
) -> Result<(), (usize, String)> {
    out.iter_mut().for_each(|r| *r = [0.0; NV]);
    let (fl, nn, g) = (space.nodes_per_face(), space.nodes_per_element(), &space.geometry);
    for i in 0..space.n_interior_faces() {
        let (left, right) = (&space.face_nodes[2 * i * fl..], &space.face_nodes[(2 * i + 1) * fl..]);
        for k in 0..fl {
            let (a, b) = (left[k] as usize, right[k] as usize);
            let (ul, ur) = (&u[a], &u[b]);
            let q = i * fl + k;
            let n = &g.interior_normal[q];
            let (fa, fb) = (law.flux(ul, n), law.flux(ur, n));
            let (sa, sb) = (law.max_wave_speed(ul, n), law.max_wave_speed(ur, n));
            let finite = |f: &[f64; NV], s: f64| s >= 0.0 && s.is_finite() && f.iter().all(|v| v.is_finite());
            for (node, f, s) in [(a, &fa, sa), (b, &fb, sb)] {
                if !finite(f, s) {
                    return Err((node, format!("no finite flux or wave speed ({s}) for the interface residual")));
                }
            }
            let (lambda, w) = (sa.max(sb), face_weight[k] * g.interior_scale[q]);
            let (ea, eb) = (a / nn, b / nn);
            for v in 0..NV {
                let (half_jump, dissipation) = (0.5 * (fb[v] - fa[v]), 0.5 * lambda * (ur[v] - ul[v]));
                out[ea][v] += w * (half_jump - dissipation).abs();
                out[eb][v] += w * (half_jump + dissipation).abs();
            }
        }
    }
    for (r, vol) in out.iter_mut().zip(volume) {
        r.iter_mut().for_each(|x| *x /= vol);
    }
    Ok(())
}
