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
//! **The residual of the polynomial state.** $\mathbf R$ is evaluated for
//! the DG state $\mathbf u_h$ with the time derivative of a reference
//! scheme, the strong-form collocated Gauss–Lobatto DGSEM with the local
//! Lax–Friedrichs flux (a surrogate: a run with another surface flux or a
//! flux-differencing volume term has a slightly different one). That
//! derivative is, node by node, minus
//! the strong divergence of the *interpolated* flux plus the lifted face
//! terms, $\partial_t\mathbf u_i = -(\nabla\cdot I_N\mathbf F)_i -
//! \frac{s_i}{J_i w_0}(\mathbf F^* - \mathbf F(\mathbf u_i))\cdot\mathbf n$
//! (face nodes only), so
//! $$\mathbf R_i = \big(\nabla\cdot\mathbf F(\mathbf u_h) - \nabla\cdot I_N\mathbf F(\mathbf u_h)\big)_i -
//!   \text{lift}_i(\mathbf F^* - \mathbf F),$$
//! a volume part (the collocation error of the flux: zero for a linear
//! flux; in smooth flow $O(h^N)$ on affine elements and $O(h^{N-1})$ on
//! bilinear ones, where $J\mathbf a^k\cdot\mathbf F$ has degree $N + 1$;
//! $O([\mathbf u]/h)$ at a jump inside an element) and an interface part (the face mismatch). The exact divergence
//! $\nabla\cdot\mathbf F(\mathbf u_h) = \frac1J\sum_k
//! \frac{\partial\tilde{\mathbf F}_k}{\partial\mathbf u}\,\partial_{\xi_k}\mathbf u_h$,
//! $\tilde{\mathbf F}_k = J\mathbf a^k\cdot\mathbf F$, is taken by
//! forward-mode dual numbers. The element mean of $|R_i|$ is taken as the
//! sum of the two parts' means (an upper bound: they overlap at face nodes) (the LGL quadrature in the volume,
//! $\frac{1}{|\Omega_e|}\sum_f\int_f |F^*_i - F_i(\mathbf u^-)\cdot\mathbf n|\,ds$
//! on the faces), with the face flux the local Lax–Friedrichs
//! $\mathbf F^* = \tfrac12(\mathbf F^- + \mathbf F^+)\cdot\mathbf n -
//! \tfrac12\lambda(\mathbf u^+ - \mathbf u^-)$, $\lambda$ the larger wave
//! speed of the two sides, on every interior face. This needs no time
//! derivative from a previous stage (the lag that `gas-dynamics.md` §4.1
//! warns of) and reads the same in a steady run. It is the first-order
//! part's residual: a physical viscous term does not enter (a resolved
//! viscous shock has small face jumps and a small collocation error, so a
//! small $\varepsilon$). Boundary faces are not counted: an element at a
//! boundary is seen through its volume and interior faces. Unlike the
//! modal sensor of [`super::PerssonPeraire`] it sees a jump that sits on an
//! element face; it is blind at the first stage to a jump across which the
//! flux is linear (Sod's initial state, v = 0) inside an element whose faces
//! are continuous.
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
//! recall as typical, inside Hartmann's range, and the value of an
//! independent implementation of the same isotropic sensor, PDESolver.jl's
//! `ShockSensorHIso`, which takes $C_\varepsilon = 1/25$ on non-dimensional
//! data; the paper itself was not available to check), $c_{\max} = 1$, no
//! absolute cap. With these, a strong shock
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

/// The default floor of [`HartmannResidual`]: a residual viscosity below
/// this fraction of the first-order $\lambda_e h_e/N$ is round-off (the
/// free-stream error of the metric terms: about 1e-13 relative where the
/// metric varies at round-off between nodes, more on curved meshes) and
/// gives none.
pub const HARTMANN_ROUND_OFF: f64 = 1e-10;

/// Hartmann's residual-based viscosity (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct HartmannResidual<const NV: usize> {
    length: f64,
    scales: [f64; NV],
    constant: f64,
    exponent: f64,
    cap_scale: f64,
    max_viscosity: f64,
    floor: f64,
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
            floor: HARTMANN_ROUND_OFF,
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

    /// The floor $f$: a residual viscosity below $f\lambda_e h_e/N$ is set to
    /// zero (default [`HARTMANN_ROUND_OFF`]). Smooth nonlinear flow always
    /// has some residual, so with the default the second-order term runs in
    /// every element; a larger floor (1e-4, say) leaves smooth regions
    /// without viscosity and saves its cost there. An error unless in $[0, 1)$.
    pub fn with_floor(mut self, f: f64) -> Result<Self, DgError> {
        if !(0.0..1.0).contains(&f) {
            return Err(invalid("floor", format!("{f} must be in [0, 1)")));
        }
        self.floor = f;
        Ok(self)
    }

    /// The floor $f$.
    pub fn floor(&self) -> f64 {
        self.floor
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
    /// (m²/s) of an element of length `size` (m) at degree `degree` with the
    /// normalised residual `rate` $r$ (1/s). Errors unless `size` is in
    /// $(0, \infty)$, `degree` at least 1 and `rate` in $[0, \infty)$.
    pub fn residual_viscosity(&self, size: f64, degree: usize, rate: f64) -> Result<f64, DgError> {
        if !(size > 0.0 && size.is_finite()) {
            return Err(invalid("size", format!("{size} m must be in (0, inf)")));
        }
        if degree == 0 {
            return Err(invalid("degree", "0 has no residual viscosity; it must be at least 1".into()));
        }
        Ok(self.uncapped(size, degree, non_negative("rate", rate)?))
    }

    /// [`Self::residual_viscosity`] of checked arguments.
    fn uncapped(&self, size: f64, degree: usize, rate: f64) -> f64 {
        let h = size / degree as f64;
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
        if ops.degree() == 0 {
            return Err((0, "degree 0 has no residual viscosity (degree must be at least 1)".into()));
        }
        let mut rate = 0.0;
        for (i, (r, q)) in element.residual.iter().zip(&self.scales).enumerate() {
            if !(*r >= 0.0 && r.is_finite()) {
                return Err((0, format!("residual {r} of variable {i}")));
            }
            rate += r / q;
        }
        let degree = ops.degree();
        let eps = self.uncapped(size, degree, rate);
        if eps == 0.0 {
            return Ok(ElementViscosity { sensor: rate, viscosity: 0.0 });
        }
        let first_order = max_wave_speed(law, u)? * size / degree as f64;
        if eps < self.floor * first_order {
            return Ok(ElementViscosity { sensor: rate, viscosity: 0.0 });
        }
        Ok(ElementViscosity { sensor: rate, viscosity: eps.min(self.cap_scale * first_order).min(self.max_viscosity) })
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

thread_local! {
    /// Per-thread accumulator of one element's volume residual (grown once,
    /// then reused: no allocation in the right-hand side after the first).
    static VOLUME_SCRATCH: std::cell::RefCell<Vec<f64>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Adds to `out` (one per element) the element mean of the volume residual
/// $|\nabla\cdot\mathbf F(\mathbf u_h) - \nabla\cdot I_N\mathbf F(\mathbf u_h)|$
/// (see the module documentation): the exact divergence of the flux of the
/// polynomial state, $\frac1J\sum_k \frac{\partial\tilde{\mathbf F}_k}{\partial\mathbf u}
/// \partial_{\xi_k}\mathbf u$ by forward-mode dual numbers, against the
/// strong collocation divergence $\frac1J\sum_k \partial_{\xi_k} I_N\tilde{\mathbf F}_k$
/// of the DGSEM, $\tilde{\mathbf F}_k = J\mathbf a^k\cdot\mathbf F$, by the LGL
/// quadrature with the element volumes `volume`. Both derivatives are taken
/// of differences to the node's own value, so a constant state on an affine
/// element gives zero (on a curved one, the metric identities' round-off).
/// After a failed parallel pass the serial rerun adds to elements already
/// done; the result is then an error and the buffer is zeroed next call.
pub(super) fn add_volume_residual<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>(
    law: &L,
    space: &DgSpace<D>,
    u: &[[f64; NV]],
    volume: &[f64],
    t: f64,
    out: &mut [[f64; NV]],
) -> Result<(), DgError> {
    use num_dual::Dual64;
    let ops = space.operators();
    let (n, nn) = (ops.n(), space.nodes_per_element());
    let (dm, w) = (ops.d(), ops.weights());
    let g = &space.geometry;
    crate::dg::parabolic::for_each_chunk(space.effective_parallelism(), out, 1, |e, r| {
        let base = e * nn;
        let (ue, metric) = (&u[base..base + nn], &g.metric[base..base + nn]);
        VOLUME_SCRATCH.with_borrow_mut(|scratch| {
            // The contravariant fluxes F̃_k of every node, node-major.
            scratch.clear();
            scratch.resize(nn * D * NV, 0.0);
            let (flux, _) = scratch.as_chunks_mut::<NV>();
            for m in 0..nn {
                for k in 0..D {
                    flux[m * D + k] = law.flux(&ue[m], &metric[m][k]);
                }
            }
            let mut sum = [0.0; NV];
            let mut result = Ok(());
            super::for_each_tensor_node::<D>(n, |m, idx| {
                // Both derivatives of differences to the node's own value (the
                // rows of D sum to zero), so a constant state has exactly none.
                let (mut exact, mut collocated) = ([0.0; NV], [0.0; NV]);
                let mut stride = 1;
                for (k, &mk) in idx.iter().enumerate().take(D) {
                    let line = m - mk * stride;
                    let (mut du, mut df) = ([0.0; NV], [0.0; NV]);
                    for j in 0..n {
                        let (dij, node) = (dm.get(mk, j), line + j * stride);
                        for c in 0..NV {
                            du[c] += dij * (ue[node][c] - ue[m][c]);
                            df[c] += dij * (flux[node * D + k][c] - flux[m * D + k][c]);
                        }
                    }
                    let ud: [Dual64; NV] = std::array::from_fn(|c| Dual64::new(ue[m][c], du[c]));
                    let nd: [Dual64; D] = std::array::from_fn(|d| Dual64::from(metric[m][k][d]));
                    let f = law.flux(&ud, &nd);
                    for c in 0..NV {
                        exact[c] += f[c].eps;
                        collocated[c] += df[c];
                    }
                    stride *= n;
                }
                let weight: f64 = idx.iter().take(D).map(|&k| w[k]).product();
                for c in 0..NV {
                    // w_i J_i |R_i| with R_i = (exact − collocated) / J_i.
                    let v = weight * (exact[c] - collocated[c]).abs();
                    if !v.is_finite() && result.is_ok() {
                        result = Err(m);
                    }
                    sum[c] += v;
                }
            });
            match result {
                Ok(()) => {
                    for c in 0..NV {
                        r[0][c] += sum[c] / volume[e];
                    }
                    Ok(())
                }
                Err(m) => {
                    // Name the first node with a non-finite state (the residual spreads along lines).
                    let bad = ue.iter().position(|s| s.iter().any(|v| !v.is_finite())).unwrap_or(m);
                    Err(space.state_error(t, e, bad, &ue[bad], "no finite volume residual".into()))
                }
            }
        })
    })
}
