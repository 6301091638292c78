//! The compressible Euler equations of an ideal gas in $D$ = 1, 2, 3 dimensions,
//! $\mathbf u = (\rho, \rho\mathbf v, \rho E)$ with $NV = D + 2$ variables:
//!
//! $$\partial_t \begin{pmatrix}\rho\\ \rho\mathbf v\\ \rho E\end{pmatrix}
//! \;+\; \nabla\cdot\begin{pmatrix}\rho\mathbf v\\ \rho\mathbf v\otimes\mathbf v + p I\\
//! (\rho E + p)\mathbf v\end{pmatrix} = \mathbf s,\qquad
//! p = (\gamma - 1)\big(\rho E - \tfrac12\rho|\mathbf v|^2\big),$$
//!
//! with $\gamma$ and $R$ from [`IdealGas`] (SI). Along a unit normal
//! $\mathbf n$ the eigenvalues are $v_n - a, v_n, \dots, v_n, v_n + a$
//! ($v_n = \mathbf v\cdot\mathbf n$, $a = \sqrt{\gamma p/\rho}$); the right
//! eigenvectors, in the order acoustic ($-$), entropy, shear ($D-1$ tangents
//! $\mathbf t_k$), acoustic ($+$), are
//! $\mathbf r_\mp = (1, \mathbf v \mp a\mathbf n, H \mp v_n a)$,
//! $\mathbf r_s = (1, \mathbf v, \tfrac12|\mathbf v|^2)$,
//! $\mathbf r_{t_k} = (0, \mathbf t_k, \mathbf v\cdot\mathbf t_k)$, and with
//! $b_1 = (\gamma - 1)/a^2$, $b_2 = \tfrac12 b_1 |\mathbf v|^2$ the left ones
//! $\mathbf l_\mp = \tfrac12(b_2 \pm v_n/a, -b_1\mathbf v \mp \mathbf n/a, b_1)$,
//! $\mathbf l_s = (1 - b_2, b_1\mathbf v, -b_1)$,
//! $\mathbf l_{t_k} = (-\mathbf v\cdot\mathbf t_k, \mathbf t_k, 0)$
//! (Toro 2009, §3.2; Rohde 2001, AIAA 2001-2609).
//!
//! Wave-speed estimates for the approximate Riemann solvers are in
//! [`WaveSpeedEstimate`].

mod exact_riemann;
mod wave_speeds;

pub use exact_riemann::{ExactRiemannSolver, RiemannError, RiemannSolution, RiemannState, StarState, Wave};
pub(crate) use wave_speeds::SideState;
pub use wave_speeds::{WaveSpeedEstimate, guermond_popov_max_speed};

use super::{ConservationLaw, StateError, dot};
use crate::gas::IdealGas;
use crate::real::Real;

/// The compressible Euler equations of an ideal gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Euler<const D: usize> {
    gas: IdealGas,
}

/// A primitive state $(\rho, \mathbf v, p)$ (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive<T, const D: usize> {
    /// Density (kg/m³).
    pub density: T,
    /// Velocity (m/s).
    pub velocity: [T; D],
    /// Pressure (Pa).
    pub pressure: T,
}

/// Roe-averaged velocity, total enthalpy and sound speed of two states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoeAverage<T, const D: usize> {
    /// $\tilde{\mathbf v} = (\sqrt{\rho_L}\mathbf v_L + \sqrt{\rho_R}\mathbf v_R)/(\sqrt{\rho_L}+\sqrt{\rho_R})$.
    pub velocity: [T; D],
    /// $\tilde H$, averaged the same way.
    pub enthalpy: T,
    /// $\tilde a = \sqrt{(\gamma-1)(\tilde H - \tfrac12|\tilde{\mathbf v}|^2)}$.
    pub sound_speed: T,
}

struct Size<const D: usize, const NV: usize>;
impl<const D: usize, const NV: usize> Size<D, NV> {
    const OK: () = assert!(NV == D + 2 && D >= 1 && D <= 3, "Euler<D> has D + 2 variables, D in 1..=3");
}

/// Unit tangents completing the unit normal `n` to an orthonormal basis
/// (`D - 1` of them are meaningful; the rest are zero).
pub fn tangents<T: Real, const D: usize>(n: &[T; D]) -> [[T; D]; 2] {
    let mut t = [[T::zero(); D]; 2];
    match D {
        2 => {
            t[0][0] = -n[1];
            t[0][1] = n[0];
        }
        3 => {
            // Cross n with the axis it is least aligned with.
            let k = (0..3).min_by(|&a, &b| n[a].abs().partial_cmp(&n[b].abs()).unwrap_or(std::cmp::Ordering::Equal));
            let k = k.unwrap_or(0);
            let mut e = [T::zero(); D];
            e[k] = T::one();
            let c = [n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]];
            let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            for d in 0..3 {
                t[0][d] = c[d] / l;
            }
            let t1 = t[0];
            let c2 = [n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]];
            t[1][..3].copy_from_slice(&c2);
        }
        _ => {}
    }
    t
}

impl<const D: usize> Euler<D> {
    /// The Euler equations of `gas`.
    pub fn new(gas: IdealGas) -> Self {
        assert!((1..=3).contains(&D), "dimension must be 1, 2 or 3");
        Self { gas }
    }
    /// The gas.
    pub fn gas(&self) -> &IdealGas {
        &self.gas
    }
    /// $\gamma$.
    pub fn gamma(&self) -> f64 {
        self.gas.gamma()
    }

    /// Pressure of a conservative state (unchecked).
    #[inline(always)]
    pub fn pressure<T: Real, const NV: usize>(&self, u: &[T; NV]) -> T {
        let () = Size::<D, NV>::OK;
        let mut m2 = T::zero();
        for d in 0..D {
            m2 += u[1 + d] * u[1 + d];
        }
        T::c(self.gamma() - 1.0) * (u[D + 1] - T::c(0.5) * m2 / u[0])
    }

    /// Primitive variables of a conservative state, or an error naming the
    /// state if $\rho \le 0$, $p \le 0$ or a value is not finite.
    pub fn primitive<T: Real, const NV: usize>(&self, u: &[T; NV]) -> Result<Primitive<T, D>, StateError> {
        let bad = |reason| Err(StateError { state: u.iter().map(|v| v.value()).collect(), reason });
        if !u.iter().all(|v| v.is_finite()) {
            return bad("non-finite value");
        }
        if u[0].value() <= 0.0 {
            return bad("density is not positive");
        }
        let p = self.pressure(u);
        if !(p.value() > 0.0) {
            return bad("pressure is not positive");
        }
        Ok(self.primitive_unchecked(u))
    }

    /// Primitive variables without checks (for states already checked).
    #[inline(always)]
    pub fn primitive_unchecked<T: Real, const NV: usize>(&self, u: &[T; NV]) -> Primitive<T, D> {
        let inv = T::one() / u[0];
        Primitive { density: u[0], velocity: std::array::from_fn(|d| u[1 + d] * inv), pressure: self.pressure(u) }
    }

    /// The conservative state of a primitive one.
    #[inline(always)]
    pub fn conservative<T: Real, const NV: usize>(&self, w: &Primitive<T, D>) -> [T; NV] {
        let () = Size::<D, NV>::OK;
        let mut u = [T::zero(); NV];
        u[0] = w.density;
        let mut v2 = T::zero();
        for d in 0..D {
            u[1 + d] = w.density * w.velocity[d];
            v2 += w.velocity[d] * w.velocity[d];
        }
        u[D + 1] = w.pressure / T::c(self.gamma() - 1.0) + T::c(0.5) * w.density * v2;
        u
    }

    /// Sound speed $a = \sqrt{\gamma p/\rho}$ of a checked state.
    pub fn sound_speed<T: Real, const NV: usize>(&self, u: &[T; NV]) -> Result<T, StateError> {
        let w = self.primitive(u)?;
        Ok((T::c(self.gamma()) * w.pressure / w.density).sqrt())
    }

    /// Eigenvalues along the unit normal `n`, in the eigenvector order.
    pub fn eigenvalues<T: Real, const NV: usize>(&self, u: &[T; NV], n: &[T; D]) -> [T; NV] {
        let w = self.primitive_unchecked(u);
        let a = (T::c(self.gamma()) * w.pressure / w.density).sqrt();
        let vn = dot(&w.velocity, n);
        std::array::from_fn(|k| {
            if k == 0 {
                vn - a
            } else if k == NV - 1 {
                vn + a
            } else {
                vn
            }
        })
    }

    /// Right eigenvectors along the unit normal `n`: column `k` is `r[..][k]`.
    pub fn right_eigenvectors<T: Real, const NV: usize>(&self, u: &[T; NV], n: &[T; D]) -> [[T; NV]; NV] {
        let w = self.primitive_unchecked(u);
        let g = T::c(self.gamma());
        let a = (g * w.pressure / w.density).sqrt();
        let v = w.velocity;
        let v2 = dot(&v, &v);
        let h = g / T::c(self.gamma() - 1.0) * w.pressure / w.density + T::c(0.5) * v2;
        let vn = dot(&v, n);
        let t = tangents(n);
        let mut r = [[T::zero(); NV]; NV];
        let mut col = |k: usize, c: [T; NV]| {
            for (i, ci) in c.iter().enumerate() {
                r[i][k] = *ci;
            }
        };
        let acoustic = |s: T| -> [T; NV] {
            std::array::from_fn(|i| {
                if i == 0 {
                    T::one()
                } else if i <= D {
                    v[i - 1] + s * a * n[i - 1]
                } else {
                    h + s * vn * a
                }
            })
        };
        col(0, acoustic(-T::one()));
        col(NV - 1, acoustic(T::one()));
        col(
            1,
            std::array::from_fn(|i| {
                if i == 0 {
                    T::one()
                } else if i <= D {
                    v[i - 1]
                } else {
                    T::c(0.5) * v2
                }
            }),
        );
        for k in 0..D - 1 {
            let tk = t[k];
            col(
                2 + k,
                std::array::from_fn(|i| {
                    if i == 0 {
                        T::zero()
                    } else if i <= D {
                        tk[i - 1]
                    } else {
                        dot(&v, &tk)
                    }
                }),
            );
        }
        r
    }

    /// Left eigenvectors along the unit normal `n`: row `k` is `l[k]`, and
    /// $L R = I$.
    pub fn left_eigenvectors<T: Real, const NV: usize>(&self, u: &[T; NV], n: &[T; D]) -> [[T; NV]; NV] {
        let w = self.primitive_unchecked(u);
        let g = T::c(self.gamma());
        let a = (g * w.pressure / w.density).sqrt();
        let v = w.velocity;
        let b1 = T::c(self.gamma() - 1.0) / (a * a);
        let b2 = T::c(0.5) * b1 * dot(&v, &v);
        let vn = dot(&v, n);
        let t = tangents(n);
        let mut l = [[T::zero(); NV]; NV];
        let half = T::c(0.5);
        let acoustic = |s: T| -> [T; NV] {
            std::array::from_fn(|i| {
                if i == 0 {
                    half * (b2 - s * vn / a)
                } else if i <= D {
                    half * (-b1 * v[i - 1] + s * n[i - 1] / a)
                } else {
                    half * b1
                }
            })
        };
        l[0] = acoustic(-T::one());
        l[NV - 1] = acoustic(T::one());
        l[1] = std::array::from_fn(|i| {
            if i == 0 {
                T::one() - b2
            } else if i <= D {
                b1 * v[i - 1]
            } else {
                -b1
            }
        });
        for k in 0..D - 1 {
            let tk = t[k];
            l[2 + k] = std::array::from_fn(|i| {
                if i == 0 {
                    -dot(&v, &tk)
                } else if i <= D {
                    tk[i - 1]
                } else {
                    T::zero()
                }
            });
        }
        l
    }

    /// Roe averages of two (checked) states.
    pub fn roe_average<T: Real, const NV: usize>(&self, ul: &[T; NV], ur: &[T; NV]) -> RoeAverage<T, D> {
        let (wl, wr) = (self.primitive_unchecked(ul), self.primitive_unchecked(ur));
        let (sl, sr) = (wl.density.sqrt(), wr.density.sqrt());
        let inv = T::one() / (sl + sr);
        let velocity: [T; D] = std::array::from_fn(|d| (sl * wl.velocity[d] + sr * wr.velocity[d]) * inv);
        let hl = (ul[D + 1] + wl.pressure) / wl.density;
        let hr = (ur[D + 1] + wr.pressure) / wr.density;
        let enthalpy = (sl * hl + sr * hr) * inv;
        let a2 = T::c(self.gamma() - 1.0) * (enthalpy - T::c(0.5) * dot(&velocity, &velocity));
        RoeAverage { velocity, enthalpy, sound_speed: a2.max(T::zero()).sqrt() }
    }

    /// The mathematical entropy $S = -\rho s/(\gamma - 1)$, $s = \ln(p\rho^{-\gamma})$.
    pub fn entropy<T: Real, const NV: usize>(&self, u: &[T; NV]) -> T {
        let w = self.primitive_unchecked(u);
        let s = w.pressure.ln() - T::c(self.gamma()) * w.density.ln();
        -w.density * s / T::c(self.gamma() - 1.0)
    }

    /// The entropy variables $\mathbf w = \partial S/\partial\mathbf u =
    /// \big(\frac{\gamma - s}{\gamma - 1} - \frac{\rho|\mathbf v|^2}{2p}, \frac{\rho\mathbf v}{p}, -\frac{\rho}{p}\big)$.
    pub fn entropy_variables<T: Real, const NV: usize>(&self, u: &[T; NV]) -> [T; NV] {
        let w = self.primitive_unchecked(u);
        let g = self.gamma();
        let s = w.pressure.ln() - T::c(g) * w.density.ln();
        let beta = w.density / w.pressure;
        let v2 = dot(&w.velocity, &w.velocity);
        std::array::from_fn(|i| {
            if i == 0 {
                (T::c(g) - s) / T::c(g - 1.0) - T::c(0.5) * beta * v2
            } else if i <= D {
                beta * w.velocity[i - 1]
            } else {
                -beta
            }
        })
    }
}

/// $p = (\gamma - 1)(\rho E - \tfrac12|\rho\mathbf v|^2\,\rho^{-1})$ and $\rho^{-1}$,
/// with one division: the form every flux and wave speed of [`Euler`] uses
/// (it may differ from [`Euler::pressure`], which divides, in the last bit).
#[inline(always)]
fn pressure_and_inverse_density<T: Real, const D: usize, const NV: usize>(gamma: f64, u: &[T; NV]) -> (T, T) {
    let inv = T::one() / u[0];
    let mut m2 = T::zero();
    for d in 0..D {
        m2 += u[1 + d] * u[1 + d];
    }
    (T::c(gamma - 1.0) * (u[D + 1] - T::c(0.5) * m2 * inv), inv)
}

/// $\mathbf F(\mathbf u)\,\mathbf n$ given the pressure `p` and `inv` $= 1/\rho$.
#[inline(always)]
fn flux_along<T: Real, const D: usize, const NV: usize>(u: &[T; NV], n: &[T; D], p: T, inv: T) -> [T; NV] {
    let mut mn = T::zero();
    for d in 0..D {
        mn += u[1 + d] * n[d];
    }
    let vn = mn * inv;
    std::array::from_fn(|i| {
        if i == 0 {
            mn
        } else if i <= D {
            u[i] * vn + p * n[i - 1]
        } else {
            (u[D + 1] + p) * vn
        }
    })
}

impl<const D: usize, const NV: usize> ConservationLaw<D, NV> for Euler<D> {
    fn variable_names(&self) -> [&'static str; NV] {
        let () = Size::<D, NV>::OK;
        let names = ["density", "momentum_x", "momentum_y", "momentum_z"];
        std::array::from_fn(|i| if i == D + 1 { "total_energy" } else { names[i] })
    }

    /// One division: the pressure from $1/\rho$ (`pressure_and_inverse_density`).
    #[inline(always)]
    fn flux<T: Real>(&self, u: &[T; NV], n: &[T; D]) -> [T; NV] {
        let (p, inv) = pressure_and_inverse_density::<T, D, NV>(self.gamma(), u);
        flux_along(u, n, p, inv)
    }

    /// One division and one pressure for all `D` directions, bitwise
    /// [`Self::flux`] along each.
    #[inline(always)]
    fn flux_contravariant<T: Real>(&self, u: &[T; NV], metric: &[[T; D]; D]) -> [[T; NV]; D] {
        let (p, inv) = pressure_and_inverse_density::<T, D, NV>(self.gamma(), u);
        std::array::from_fn(|d| flux_along(u, &metric[d], p, inv))
    }

    /// $\mathbf v = \rho\mathbf v/\rho$ and $c = \sqrt{\gamma p/\rho}$ (one division, one root).
    #[inline(always)]
    fn wave_speed_parts<T: Real>(&self, u: &[T; NV]) -> Option<([T; D], T)> {
        let (p, inv) = pressure_and_inverse_density::<T, D, NV>(self.gamma(), u);
        Some((std::array::from_fn(|d| u[1 + d] * inv), (T::c(self.gamma()) * p * inv).sqrt()))
    }

    /// $|\mathbf v\cdot\mathbf n| + c\,|\mathbf n|$ with the pressure and $1/\rho$
    /// of [`Self::flux`] (so a numerical flux that calls both shares them).
    #[inline(always)]
    fn max_wave_speed<T: Real>(&self, u: &[T; NV], n: &[T; D]) -> T {
        let (p, inv) = pressure_and_inverse_density::<T, D, NV>(self.gamma(), u);
        let mut mn = T::zero();
        let mut nn = T::zero();
        for d in 0..D {
            mn += u[1 + d] * n[d];
            nn += n[d] * n[d];
        }
        (mn * inv).abs() + (T::c(self.gamma()) * p * inv * nn).sqrt()
    }

    /// Finite values, $\rho > 0$ and $p > 0$ (the checks of [`Euler::primitive`],
    /// without computing the velocity).
    #[inline(always)]
    fn check_state<T: Real>(&self, u: &[T; NV]) -> Result<(), StateError> {
        // p > 0 with ρ > 0 is 2ρ(ρE) > |ρv|²: no division on the fast path. A state
        // that fails it gets the exact checks of `primitive`, which name the reason.
        // v - v is zero for a finite v and NaN otherwise (in every derivative part of
        // a dual number too): one sum and one finiteness test, no branch per value.
        #[allow(clippy::eq_op)] // v - v on purpose: it is the finiteness test
        let zero = u.iter().fold(T::c(0.0), |acc, &v| acc + (v - v));
        let (rho, m2) = (u[0].value(), (1..=D).map(|d| u[d].value() * u[d].value()).sum::<f64>());
        if zero.is_finite() && rho > 0.0 && 2.0 * rho * u[D + 1].value() > m2 {
            return Ok(());
        }
        self.primitive(u).map(|_| ())
    }
}
