//! Blending factors per element: the modal energy indicator of Hennemann,
//! Rueda-Ramírez, Hindenlang & Gassner (2021) and a fixed factor.
//!
//! The indicator variable $\varepsilon$ (ρp by default) is transformed to
//! orthonormal Legendre modes $m_{\mathbf k}$ on the element (tensor
//! product of [`crate::basis::vandermonde::modal_transform`]). With
//! $E = \sum_{\mathbf k} m_{\mathbf k}^2$, $E_1$ the same sum without the
//! modes whose largest index is $N$, and $E_2$ also without those whose
//! largest index is $N-1$,
//! $$\mathcal E = \max\Big(\frac{E - E_1}{E}, \frac{E_1 - E_2}{E_1}\Big),\qquad
//! T(N) = a\,10^{-c\,(N+1)^{1/4}},\qquad
//! \alpha = \frac{1}{1 + \exp\big(-\tfrac{s}{T}(\mathcal E - T)\big)},$$
//! with $a = 0.5$, $c = 1.8$, $s = \ln(9999) \approx 9.21024$ (so that
//! $\alpha = 10^{-4}$ at $\mathcal E = 0$). Then $\alpha < \alpha_{\min}
//! \Rightarrow 0$, $\alpha > 1 - \alpha_{\min} \Rightarrow 1$, $\alpha \leftarrow
//! \min(\alpha, \alpha_{\max})$, and, with smoothing, $\alpha_e \leftarrow
//! \max(\alpha_e, \tfrac12 \alpha_{\text{neighbour}})$ over the face
//! neighbours (after the cap). Defaults $\alpha_{\min} = 0.001$,
//! $\alpha_{\max} = 0.5$, smoothing on (Trixi.jl's `IndicatorHennemannGassner`;
//! FLEXI uses $\alpha_{\min} = 0.01$).
//!
//! Deviation, documented: at $N = 1$ the second ratio compares the mean
//! with itself ($E_2 = 0$, the ratio is 1 for every field, so Trixi.jl
//! flags every element at $\alpha_{\max}$); here only the first ratio is
//! used at $N = 1$. At $N = 0$ there is no volume term and $\alpha = 0$.
//! A denominator that is zero (a zero field) gives a zero ratio.
//!
//! Reference: S. Hennemann, A. M. Rueda-Ramírez, F. J. Hindenlang,
//! G. J. Gassner, *A provably entropy stable subcell shock capturing
//! approach for high order split form DG for the compressible Euler
//! equations*, J. Comput. Phys. 426 (2021) 109935, §3 and eq. (42).

use crate::dg::kernel::{Dynamic, LineLength};
use crate::dg::{DgError, DgOperators, MAX_DEGREE};
use crate::equations::{ConservationLaw, Euler};

/// The largest number of nodes of an element (degree [`MAX_DEGREE`] in 3-D).
const MAX_ELEMENT_NODES: usize = (MAX_DEGREE + 1) * (MAX_DEGREE + 1) * (MAX_DEGREE + 1);

/// The scalar a modal indicator looks at.
pub trait IndicatorVariable<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// Its value at an (admissible) state.
    fn value(&self, law: &L, u: &[f64; NV]) -> f64;
    /// Name for reports.
    fn name(&self) -> &'static str;
    /// Checks the variable against the law (default: nothing to check).
    fn validate(&self) -> Result<(), DgError> {
        Ok(())
    }
}

/// $\rho p$ (the default of Hennemann et al. 2021): sees shocks (both jump)
/// and contacts (ρ jumps).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DensityTimesPressure;

/// $\rho$.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Density;

/// $p$ (blind to contacts).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pressure;

/// One conserved variable, by index, for any law (e.g. a scalar law's $u$).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Component(pub usize);

impl<const D: usize, const NV: usize> IndicatorVariable<D, NV, Euler<D>> for DensityTimesPressure {
    #[inline]
    fn value(&self, law: &Euler<D>, u: &[f64; NV]) -> f64 {
        // ρp = (γ − 1)(ρ·ρE − |ρv|²/2): the pressure without its division by ρ.
        let m2: f64 = (1..=D).map(|d| u[d] * u[d]).sum();
        (law.gamma() - 1.0) * (u[0] * u[D + 1] - 0.5 * m2)
    }
    fn name(&self) -> &'static str {
        "density_pressure"
    }
}

impl<const D: usize, const NV: usize> IndicatorVariable<D, NV, Euler<D>> for Density {
    #[inline]
    fn value(&self, _law: &Euler<D>, u: &[f64; NV]) -> f64 {
        u[0]
    }
    fn name(&self) -> &'static str {
        "density"
    }
}

impl<const D: usize, const NV: usize> IndicatorVariable<D, NV, Euler<D>> for Pressure {
    #[inline]
    fn value(&self, law: &Euler<D>, u: &[f64; NV]) -> f64 {
        law.pressure(u)
    }
    fn name(&self) -> &'static str {
        "pressure"
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> IndicatorVariable<D, NV, L> for Component {
    #[inline]
    fn value(&self, _law: &L, u: &[f64; NV]) -> f64 {
        u[self.0]
    }
    fn name(&self) -> &'static str {
        "component"
    }
    fn validate(&self) -> Result<(), DgError> {
        if self.0 < NV {
            Ok(())
        } else {
            Err(DgError::InvalidParameter {
                field: "indicator variable",
                reason: format!("component {} of a law with {NV} variables", self.0),
            })
        }
    }
}

/// How a blended volume integral chooses its factor $\alpha \in [0, 1]$ per element.
pub trait BlendingIndicator<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// The element's factor before smoothing, from its states `u` (tensor
    /// ordering) on the reference operators `ops`; an error (the node and
    /// what is wrong, named by the caller with the element and time) if the
    /// indicator variable is not finite.
    /// `n` is the number of nodes per direction (`ops.n()`), a compile-time
    /// constant for degrees 1–5 ([`crate::dg::kernel::dispatch`]).
    fn alpha<N: LineLength>(&self, law: &L, ops: &DgOperators, n: N, u: &[[f64; NV]]) -> Result<f64, (usize, String)>;
    /// Whether $\alpha_e \leftarrow \max(\alpha_e, \tfrac12\alpha_{\text{neighbour}})$ follows.
    fn smoothing(&self) -> bool;
    /// Checks the index of an indicator variable against `NV`, etc.
    fn validate(&self) -> Result<(), DgError> {
        Ok(())
    }
}

/// The same factor in every element: $\alpha = 1$ is the pure subcell
/// finite-volume scheme, $\alpha = 0$ the high-order one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedBlending(f64);

impl FixedBlending {
    /// The factor `alpha`, in $[0, 1]$.
    pub fn new(alpha: f64) -> Result<Self, DgError> {
        if (0.0..=1.0).contains(&alpha) {
            Ok(Self(alpha))
        } else {
            Err(DgError::InvalidParameter { field: "alpha", reason: format!("{alpha} is outside [0, 1]") })
        }
    }

    /// The factor.
    pub fn value(&self) -> f64 {
        self.0
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> BlendingIndicator<D, NV, L> for FixedBlending {
    fn alpha<N: LineLength>(&self, _: &L, _: &DgOperators, _: N, _: &[[f64; NV]]) -> Result<f64, (usize, String)> {
        Ok(self.0)
    }
    fn smoothing(&self) -> bool {
        false
    }
}

/// $T(N) = a\,10^{-c(N+1)^{1/4}}$ computed.
fn threshold_of_degree(degree: usize) -> f64 {
    THRESHOLD_A * 10f64.powf(-THRESHOLD_C * ((degree + 1) as f64).powf(0.25))
}

/// The modal energy indicator of Hennemann et al. (2021) (see the module
/// documentation) on the variable `I`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HennemannGassner<I> {
    variable: I,
    alpha_min: f64,
    alpha_max: f64,
    smoothing: bool,
    /// $\ln(1/\alpha_{\min} - 1)$: a ramp exponent above it gives $\alpha < \alpha_{\min}$ (no `exp` needed).
    zero_above: f64,
}

/// $\ln(1/\alpha_{\min} - 1)$ (infinite for $\alpha_{\min} = 0$).
fn ramp_cutoff(alpha_min: f64) -> f64 {
    (1.0 / alpha_min - 1.0).ln()
}

/// Threshold prefactor $a$ of $T(N) = a\,10^{-c(N+1)^{1/4}}$ (Hennemann et al. 2021, eq. 42).
pub const THRESHOLD_A: f64 = 0.5;
/// Threshold exponent factor $c$ (Hennemann et al. 2021, eq. 42).
pub const THRESHOLD_C: f64 = 1.8;
/// Sharpness $s = \ln((1 - 10^{-4})/10^{-4})$ of the logistic ramp (Hennemann et al. 2021, §3).
pub const SHARPNESS: f64 = 9.210240366975849;

impl<I> HennemannGassner<I> {
    /// The indicator on `variable` with the defaults $\alpha_{\min} = 0.001$,
    /// $\alpha_{\max} = 0.5$ and smoothing on (Trixi.jl).
    pub fn new(variable: I) -> Self {
        Self { variable, alpha_min: 0.001, alpha_max: 0.5, smoothing: true, zero_above: ramp_cutoff(0.001) }
    }

    /// Sets $\alpha_{\min} \in [0, 0.5)$ and $\alpha_{\max} \in (0, 1]$ with $\alpha_{\min} < \alpha_{\max}$.
    pub fn with_alpha_bounds(mut self, alpha_min: f64, alpha_max: f64) -> Result<Self, DgError> {
        if !(0.0..0.5).contains(&alpha_min) {
            return Err(DgError::InvalidParameter {
                field: "alpha_min",
                reason: format!("{alpha_min} is outside [0, 0.5)"),
            });
        }
        if !(alpha_max > 0.0 && alpha_max <= 1.0) {
            return Err(DgError::InvalidParameter {
                field: "alpha_max",
                reason: format!("{alpha_max} is outside (0, 1]"),
            });
        }
        if alpha_min >= alpha_max {
            return Err(DgError::InvalidParameter {
                field: "alpha_min",
                reason: format!("{alpha_min} is not below alpha_max = {alpha_max}"),
            });
        }
        self.alpha_min = alpha_min;
        self.alpha_max = alpha_max;
        self.zero_above = ramp_cutoff(alpha_min);
        Ok(self)
    }

    /// Switches the neighbour smoothing on or off.
    pub fn with_smoothing(mut self, on: bool) -> Self {
        self.smoothing = on;
        self
    }

    /// $(\alpha_{\min}, \alpha_{\max})$.
    pub fn alpha_bounds(&self) -> (f64, f64) {
        (self.alpha_min, self.alpha_max)
    }

    /// The indicator variable.
    pub fn variable(&self) -> &I {
        &self.variable
    }

    /// $T(N) = 0.5\cdot 10^{-1.8 (N+1)^{1/4}}$.
    pub fn threshold(degree: usize) -> f64 {
        // Tabulated once: two `powf` per element were a third of the indicator's cost.
        static TABLE: std::sync::OnceLock<[f64; MAX_DEGREE + 1]> = std::sync::OnceLock::new();
        let table = TABLE.get_or_init(|| std::array::from_fn(threshold_of_degree));
        table.get(degree).copied().unwrap_or_else(|| threshold_of_degree(degree))
    }

    /// $\alpha$ from the modal energy $\mathcal E \in [0, 1]$ at degree
    /// `degree`, before smoothing; an error for an energy that is not finite
    /// or outside $[0, 1]$.
    pub fn alpha_of_energy(&self, energy: f64, degree: usize) -> Result<f64, DgError> {
        if !(0.0..=1.0).contains(&energy) {
            return Err(DgError::InvalidParameter {
                field: "energy",
                reason: format!("{energy} is outside [0, 1] (a modal energy fraction)"),
            });
        }
        Ok(self.alpha_unchecked(energy, degree))
    }

    /// [`alpha_of_energy`](Self::alpha_of_energy) for an energy known to be in $[0, 1]$.
    #[inline]
    fn alpha_unchecked(&self, energy: f64, degree: usize) -> f64 {
        let t = Self::threshold(degree);
        let z = -SHARPNESS / t * (energy - t);
        // α = 1/(1 + e^z) < α_min exactly when z > ln(1/α_min - 1): smooth elements skip the `exp`.
        if z > self.zero_above {
            return 0.0;
        }
        let a = 1.0 / (1.0 + z.exp());
        let a = if a < self.alpha_min {
            0.0
        } else if a > 1.0 - self.alpha_min {
            1.0
        } else {
            a
        };
        a.min(self.alpha_max)
    }
}

/// The modal energy $\mathcal E$ of nodal values `values` (tensor ordering,
/// `ops.n()` per direction, `D` directions): see the module documentation.
/// Zero at degree 0 and for a zero field. Errors: `D` outside 1–3,
/// `values` not of length `ops.n()^D`, or a value that is not finite.
pub fn modal_energy<const D: usize>(ops: &DgOperators, values: &[f64]) -> Result<f64, DgError> {
    if !(1..=3).contains(&D) {
        return Err(DgError::InvalidParameter { field: "dimension", reason: format!("{D} is outside 1..=3") });
    }
    let nn = ops.n().pow(D as u32);
    if values.len() != nn {
        return Err(DgError::SizeMismatch { what: "nodal values", expected: nn, got: values.len() });
    }
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(DgError::InvalidParameter { field: "values", reason: format!("value {i} is {v}") });
    }
    Ok(with_scratch(nn, |modes| {
        modes.copy_from_slice(values);
        modal_energy_in_place::<D, _>(ops, Dynamic(ops.n()), modes)
    }))
}

/// The values of `variable` at the states `u` into `values`; an error names
/// the first node where it is not finite (`what` names the user).
#[inline(always)]
pub(super) fn variable_values<const D: usize, const NV: usize, L, I>(
    variable: &I,
    law: &L,
    u: &[[f64; NV]],
    values: &mut [f64],
    what: &str,
) -> Result<(), (usize, String)>
where
    L: ConservationLaw<D, NV>,
    I: IndicatorVariable<D, NV, L>,
{
    // One flag over the element, no branch per node; the failing node is looked up only on failure.
    let mut finite = true;
    for (v, ui) in values.iter_mut().zip(u) {
        *v = variable.value(law, ui);
        finite &= v.is_finite();
    }
    if finite {
        return Ok(());
    }
    let (i, v) = values.iter().enumerate().find(|(_, v)| !v.is_finite()).map_or((0, f64::NAN), |(i, v)| (i, *v));
    Err((i, format!("{what} variable `{}` is {v}", variable.name())))
}

/// Runs `f` on a zeroed stack scratch of exactly `len` values (at most
/// [`MAX_ELEMENT_NODES`]), from the smallest of four size classes, so that
/// a small element does not clear 32 KB per call.
#[inline]
pub(super) fn with_scratch<R>(len: usize, f: impl FnOnce(&mut [f64]) -> R) -> R {
    // Sized to the element (2-D N = 3 has 16 nodes): zeroing a larger buffer per element was measurable.
    if len <= 16 {
        f(&mut [0.0; 16][..len])
    } else if len <= 64 {
        f(&mut [0.0; 64][..len])
    } else if len <= 512 {
        f(&mut [0.0; 512][..len])
    } else {
        f(&mut [0.0; MAX_ELEMENT_NODES][..len])
    }
}

/// [`modal_energy`] of `modes` (nodal values on entry, overwritten by the
/// modal coefficients); `modes.len()` is `n^D`, `n = ops.n()`.
#[inline(always)]
fn modal_energy_in_place<const D: usize, N: LineLength>(ops: &DgOperators, n: N, modes: &mut [f64]) -> f64 {
    if n.get() == 1 {
        return 0.0;
    }
    let (total, clip1, clip2) = mode_energies::<D, N>(ops, n, modes);
    let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { 0.0 };
    let first = ratio(total - clip1, total);
    if n.get() == 2 { first } else { first.max(ratio(clip1 - clip2, clip1)) }
}

/// The share of the modes whose largest index is $N$ in the energy of the
/// nodal values `modes` (overwritten by the modal coefficients), the
/// Persson–Peraire $S_e$: zero at degree 0 and for a zero field.
#[inline(always)]
pub(super) fn highest_mode_fraction<const D: usize, N: LineLength>(ops: &DgOperators, n: N, modes: &mut [f64]) -> f64 {
    if n.get() == 1 {
        return 0.0;
    }
    let (total, clip1, _) = mode_energies::<D, N>(ops, n, modes);
    if total > 0.0 { (total - clip1) / total } else { 0.0 }
}

/// Transforms the nodal values `modes` to orthonormal Legendre modes in
/// place and returns $(E, E_1, E_2)$ of the module documentation.
#[inline(always)]
fn mode_energies<const D: usize, N: LineLength>(ops: &DgOperators, n: N, modes: &mut [f64]) -> (f64, f64, f64) {
    let n = n.get();
    let nn = modes.len();
    let v = &ops.to_modal;
    let mut line = [0.0; MAX_DEGREE + 1];
    let mut s = 1;
    for _ in 0..D {
        for o in 0..nn / (s * n) {
            for inner in 0..s {
                let start = o * s * n + inner;
                for (k, l) in line.iter_mut().enumerate().take(n) {
                    *l = (0..n).map(|m| v[k * n + m] * modes[start + m * s]).sum();
                }
                for k in 0..n {
                    modes[start + k * s] = line[k];
                }
            }
        }
        s *= n;
    }
    let (mut total, mut clip1, mut clip2) = (0.0, 0.0, 0.0);
    super::for_each_tensor_node::<D>(n, |i, idx| {
        // The largest of the node's D mode indices.
        let top = idx.iter().take(D).copied().max().unwrap_or(0);
        let e = modes[i] * modes[i];
        total += e;
        if top < n - 1 {
            clip1 += e;
        }
        if top + 2 < n {
            clip2 += e;
        }
    });
    (total, clip1, clip2)
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, I: IndicatorVariable<D, NV, L>>
    BlendingIndicator<D, NV, L> for HennemannGassner<I>
{
    fn alpha<N: LineLength>(&self, law: &L, ops: &DgOperators, n: N, u: &[[f64; NV]]) -> Result<f64, (usize, String)> {
        if ops.degree() == 0 {
            return Ok(0.0);
        }
        let nn = ops.n().pow(D as u32);
        let Some(u) = u.get(..nn) else {
            return Err((0, format!("{} states for an element of {nn} nodes", u.len())));
        };
        let energy = with_scratch(nn, |modes| {
            variable_values(&self.variable, law, u, modes, "shock indicator")?;
            Ok(modal_energy_in_place::<D, N>(ops, n, modes))
        })?;
        // The energy of finite values is a ratio of sums of squares, in [0, 1].
        Ok(self.alpha_unchecked(energy, ops.degree()))
    }
    fn smoothing(&self) -> bool {
        self.smoothing
    }
    fn validate(&self) -> Result<(), DgError> {
        self.variable.validate()
    }
}
