//! The compressible Navier–Stokes equations of an ideal gas in $D$ = 1, 2, 3
//! dimensions (SI):
//! $$\partial_t \mathbf u + \nabla\cdot\mathbf F(\mathbf u) = \nabla\cdot\mathbf F^v,
//! \qquad \mathbf F^v = \begin{pmatrix} 0 \\ \boldsymbol\tau \\
//! \boldsymbol\tau\mathbf v + k\nabla T\end{pmatrix},$$
//! with $\mathbf F$ the Euler flux ([`Euler`]), Stokes' hypothesis (zero bulk
//! viscosity)
//! $\boldsymbol\tau = \mu\big(\nabla\mathbf v + \nabla\mathbf v^{\mathsf T}\big) -
//! \tfrac23\mu(\nabla\cdot\mathbf v)\,I$, Fourier's law with the
//! conductivity $k = \mu c_p/\mathrm{Pr}$, $c_p = \gamma R/(\gamma - 1)$,
//! the temperature $T = p/(\rho R)$ and the viscosity $\mu(T)$ from any
//! [`ViscosityLaw`] of [`crate::gas`] (constant, Sutherland, Keyes, power law).
//! In 1-D the stress is $\tau_{xx} = \tfrac43\mu\,\partial_x u$, the plane
//! reduction of the three-dimensional law (Trixi.jl's 1-D equations use
//! $\mu\,\partial_x u$; `navier-stokes-and-shock-capturing.md` §1.1).
//!
//! The gradient variables are the primitive $\mathbf w = (\rho, \mathbf v, T)$
//! (as Trixi.jl's default and FLEXI's lifting; §1.2): the viscous flux needs
//! exactly $\nabla\mathbf v$ and $\nabla T$, and a no-slip or isothermal
//! wall prescribes $\mathbf v$ and $T$ directly.

use super::{ConservationLaw, DiffusiveLaw, Euler, StateError};
use crate::gas::{GasError, IdealGas, ViscosityLaw};
use crate::real::Real;

/// The compressible Navier–Stokes equations with viscosity law `V`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavierStokes<const D: usize, V> {
    euler: Euler<D>,
    prandtl: f64,
    viscosity: V,
}

impl<const D: usize, V: ViscosityLaw + Clone> NavierStokes<D, V> {
    /// The equations of `gas` with Prandtl number `prandtl` and viscosity law
    /// `viscosity`: an error naming the parameter for a Prandtl number that is
    /// not positive and finite or a viscosity law with invalid constants.
    pub fn new(gas: IdealGas, prandtl: f64, viscosity: V) -> Result<Self, GasError> {
        if !(prandtl > 0.0 && prandtl.is_finite()) {
            return Err(GasError::InvalidParameter {
                field: "prandtl",
                value: prandtl,
                reason: "must be positive and finite",
            });
        }
        viscosity.validate()?;
        Ok(Self { euler: Euler::new(gas), prandtl, viscosity })
    }

    /// The inviscid part (for the hyperbolic operator and its Riemann solvers).
    pub fn euler(&self) -> &Euler<D> {
        &self.euler
    }

    /// The gas.
    pub fn gas(&self) -> &IdealGas {
        self.euler.gas()
    }

    /// The Prandtl number.
    pub fn prandtl(&self) -> f64 {
        self.prandtl
    }

    /// The viscosity law.
    pub fn viscosity_law(&self) -> &V {
        &self.viscosity
    }

    /// Temperature $T = p/(\rho R)$ (K) of a conservative state (unchecked).
    #[inline(always)]
    pub fn temperature_unchecked<T: Real, const NV: usize>(&self, u: &[T; NV]) -> T {
        self.euler.pressure(u) / (u[0] * T::c(self.gas().gas_constant()))
    }

    /// Temperature (K) of a conservative state, or the state's error.
    pub fn temperature<T: Real, const NV: usize>(&self, u: &[T; NV]) -> Result<T, StateError> {
        self.euler.check_state(u)?;
        Ok(self.temperature_unchecked(u))
    }

    /// Viscosity $\mu(T)$ (Pa s) at a conservative state.
    pub fn viscosity<T: Real, const NV: usize>(&self, u: &[T; NV]) -> Result<T, StateError> {
        let t = self.temperature(u)?;
        self.viscosity.viscosity(t).map_err(|_| StateError {
            state: u.iter().map(|v| v.value()).collect(),
            reason: "the viscosity law has no finite value at this temperature",
        })
    }

    /// $c_p/\mathrm{Pr}$ (J/(kg K)): the conductivity is this times $\mu$.
    pub fn conductivity_per_viscosity(&self) -> f64 {
        self.gas().cp() / self.prandtl
    }
}

impl<const D: usize, const NV: usize, V: ViscosityLaw + Clone> ConservationLaw<D, NV> for NavierStokes<D, V> {
    fn variable_names(&self) -> [&'static str; NV] {
        <Euler<D> as ConservationLaw<D, NV>>::variable_names(&self.euler)
    }
    #[inline(always)]
    fn flux<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> [T; NV] {
        self.euler.flux(u, normal)
    }
    #[inline(always)]
    fn flux_contravariant<T: Real>(&self, u: &[T; NV], metric: &[[T; D]; D]) -> [[T; NV]; D] {
        self.euler.flux_contravariant(u, metric)
    }
    #[inline(always)]
    fn max_wave_speed<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> T {
        self.euler.max_wave_speed(u, normal)
    }
    #[inline(always)]
    fn wave_speed_parts<T: Real>(&self, u: &[T; NV]) -> Option<([T; D], T)> {
        self.euler.wave_speed_parts(u)
    }
    #[inline(always)]
    fn check_state<T: Real>(&self, u: &[T; NV]) -> Result<(), StateError> {
        self.euler.check_state(u)
    }
}

impl<const D: usize, const NV: usize, V: ViscosityLaw + Clone> DiffusiveLaw<D, NV> for NavierStokes<D, V> {
    /// $(\rho, \mathbf v, T)$.
    #[inline(always)]
    fn gradient_variables<T: Real>(&self, u: &[T; NV]) -> [T; NV] {
        let inv = T::one() / u[0];
        let temperature = self.temperature_unchecked(u);
        std::array::from_fn(|k| {
            if k == 0 {
                u[0]
            } else if k <= D {
                u[k] * inv
            } else {
                temperature
            }
        })
    }

    #[inline(always)]
    fn viscous_flux<T: Real>(&self, u: &[T; NV], grad: &[[T; NV]; D]) -> Result<[[T; NV]; D], StateError> {
        let mu = self.viscosity(u)?;
        let kappa = mu * T::c(self.conductivity_per_viscosity());
        let inv = T::one() / u[0];
        let v: [T; D] = std::array::from_fn(|k| u[1 + k] * inv);
        let mut div = T::zero();
        for d in 0..D {
            div += grad[d][1 + d];
        }
        let lambda = T::c(-2.0 / 3.0) * mu * div;
        Ok(std::array::from_fn(|d| {
            let tau: [T; D] = std::array::from_fn(|k| {
                let s = mu * (grad[d][1 + k] + grad[k][1 + d]);
                if k == d { s + lambda } else { s }
            });
            let mut work = kappa * grad[d][D + 1];
            for k in 0..D {
                work += tau[k] * v[k];
            }
            std::array::from_fn(|c| {
                if c == 0 {
                    T::zero()
                } else if c <= D {
                    tau[c - 1]
                } else {
                    work
                }
            })
        }))
    }

    /// $\lambda_v = (\mu/\rho)\max(4/3, \gamma/\mathrm{Pr})$, the viscous
    /// spectral radius of Dwight (2006, thesis, eqs. 3.24–3.25) as Trixi.jl
    /// and FLEXI use it (`navier-stokes-and-shock-capturing.md` §1.6).
    fn diffusivity(&self, u: &[f64; NV]) -> Result<f64, StateError> {
        let mu = self.viscosity(u)?;
        Ok(mu / u[0] * (4.0f64 / 3.0).max(self.gas().gamma() / self.prandtl))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::{ConstantViscosity, Sutherland};

    fn air() -> IdealGas {
        IdealGas::new(1.4, 287.0).unwrap()
    }

    #[test]
    fn couette_shear_stress_and_heat_flux() {
        // u = (U y / H, 0), uniform T: tau_xy = mu U / H, energy flux tau_xy u.
        let ns = NavierStokes::<2, _>::new(air(), 0.72, ConstantViscosity(1.8e-5)).unwrap();
        let (rho, ux, t) = (1.2, 30.0, 300.0);
        let p = rho * 287.0 * t;
        let u = [rho, rho * ux, 0.0, p / 0.4 + 0.5 * rho * ux * ux];
        let dudy = 1.0e3;
        let dtdy = 50.0;
        let grad = [[0.0, 0.0, 0.0, 0.0], [0.0, dudy, 0.0, dtdy]];
        let f = ns.viscous_flux(&u, &grad).unwrap();
        let tau = 1.8e-5 * dudy;
        assert!((f[1][1] - tau).abs() < 1e-15 && (f[0][2] - tau).abs() < 1e-15);
        assert_eq!(f[0][1], 0.0);
        let kappa = 1.8e-5 * 1004.5 / 0.72;
        assert!((f[1][3] - (tau * ux + kappa * dtdy)).abs() < 1e-12 * kappa * dtdy);
        assert!((f[0][3] - tau * 0.0 - 0.0).abs() < 1e-15 || f[0][3] == 0.0);
        // Gradient variables and temperature.
        let w = ns.gradient_variables(&u);
        assert!((w[3] - t).abs() < 1e-10 && (w[1] - ux).abs() < 1e-13);
    }

    #[test]
    fn one_d_stress_is_four_thirds_mu_du_dx() {
        let ns = NavierStokes::<1, _>::new(air(), 0.72, ConstantViscosity(2.0)).unwrap();
        let u = [1.0, 0.0, 2.5e5];
        let f = ns.viscous_flux(&u, &[[0.0, 3.0, 0.0]]).unwrap();
        assert!((f[0][1] - 8.0).abs() < 1e-14);
    }

    #[test]
    fn stress_is_traceless_and_symmetric_in_3d() {
        let ns = NavierStokes::<3, _>::new(air(), 0.72, Sutherland::AIR).unwrap();
        let u = [1.0, 10.0, -5.0, 2.0, 2.6e5];
        let g = [[0.0, 1.0, 2.0, 3.0, 0.1], [0.0, -4.0, 5.0, 6.0, 0.2], [0.0, 7.0, 8.0, -9.0, 0.3]];
        let f = ns.viscous_flux(&u, &g).unwrap();
        let tr = f[0][1] + f[1][2] + f[2][3];
        assert!(tr.abs() < 1e-18, "{tr}");
        for d in 0..3 {
            for k in 0..3 {
                assert!((f[d][1 + k] - f[k][1 + d]).abs() < 1e-18);
            }
        }
    }

    #[test]
    fn diffusivity_and_errors() {
        let ns = NavierStokes::<2, _>::new(air(), 0.72, ConstantViscosity(1.8e-5)).unwrap();
        let u = [1.2, 0.0, 0.0, 1.2 * 287.0 * 300.0 / 0.4];
        let lam = ns.diffusivity(&u).unwrap();
        assert!((lam - 1.8e-5 / 1.2 * (1.4 / 0.72)).abs() < 1e-18);
        assert!(ns.viscous_flux(&[1.0, 0.0, 0.0, -1.0], &[[0.0; 4]; 2]).is_err());
        assert!(ns.diffusivity(&[-1.0, 0.0, 0.0, 1.0]).is_err());
        assert!(matches!(
            NavierStokes::<2, _>::new(air(), 0.0, ConstantViscosity(1.0)),
            Err(GasError::InvalidParameter { field: "prandtl", .. })
        ));
        assert!(NavierStokes::<2, _>::new(air(), 0.72, ConstantViscosity(-1.0)).is_err());
    }
}
