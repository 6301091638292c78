//! Nodal derived fields of a compressible-flow solution (see [`FlowFields`]).

use crate::dg::{BoundaryConditions, DgError, DgSpace, ParabolicOperator, ViscousScheme};
use crate::equations::{NavierStokes, StateError};
use crate::gas::{ViscosityLaw, mean_free_path};
#[cfg(feature = "vtk")]
use crate::io::vtk::PointField;

/// Names of the [`FlowFields`] columns, in order, as they appear in VTK.
pub const FLOW_FIELD_NAMES: [&str; 8] = [
    "pressure",
    "temperature",
    "mach",
    "viscosity",
    "mean_free_path",
    "knudsen",
    "knudsen_gradient_length",
    "bird_breakdown",
];

/// Derived fields of a Navier–Stokes (or Euler) solution at every node, one
/// column per name of [`FLOW_FIELD_NAMES`] (SI):
///
/// * $p$ (Pa), $T = p/(\rho R)$ (K), $M = |\mathbf v|/a$ with $a = \sqrt{\gamma R T}$,
///   $\mu(T)$ (Pa s) from the law's viscosity;
/// * the mean free path $\lambda = (\mu/p)\sqrt{\pi R T/2}$ (m, Bird 1994 eq. 4.52)
///   and the Knudsen number $\lambda/L$ for the reference length $L$ given
///   (a throat height, a particle diameter);
/// * the gradient-length local Knudsen number (Boyd, Chen & Chandler 1995,
///   Phys. Fluids 7:210)
///   $\mathrm{Kn}_{GL} = \lambda\max\big(|\nabla\rho|/\rho,\ |\nabla T|/T,\
///   |\nabla|\mathbf v||/\max(|\mathbf v|, a)\big)$, the speed normalised by
///   the sound speed where the flow is slow (as Wang & Boyd 2003 use it);
///   continuum breakdown is usually placed at $\mathrm{Kn}_{GL} \approx 0.05$;
/// * Bird's breakdown parameter (Bird 1970, Phys. Fluids 13:2676)
///   $P = \nu^{-1}|D\ln\rho/Dt|$ for a steady flow,
///   $P = \lambda\,|\mathbf v\cdot\nabla\rho|/(\bar c\,\rho)$ with the collision
///   frequency $\nu = \bar c/\lambda$ and the mean molecular speed
///   $\bar c = \sqrt{8RT/\pi}$, i.e. $P = \sqrt{\pi\gamma/8}\,M\,(\lambda/\rho)\,|d\rho/ds|$;
///   breakdown of the equilibrium expansion near $P \approx 0.02$.
///
/// (The two breakdown thresholds are the values usually quoted with these
/// definitions; they are guides, not part of the computation.)
///
/// The gradients are the lifted gradients of a BR1 operator with the run's
/// boundary conditions: those a BR1 viscous operator sees (an LDG or
/// inviscid run's own lifting differs by the face values); degree 0 has none
/// and is refused. Where the flow is at rest ($|\mathbf v| = 0$) the speed
/// gradient $|\nabla|\mathbf v||$ is replaced by the Frobenius norm of
/// $\nabla\mathbf v$ (the speed has no gradient direction there).
#[derive(Clone, Debug)]
pub struct FlowFields {
    columns: Vec<Vec<f64>>,
}

impl FlowFields {
    /// The fields of `u` at time `t` on `space` for the gas and viscosity of
    /// `law`, with the boundary conditions `bcs` for the gradient's face
    /// values and the reference length `reference_length` (m) of the
    /// Knudsen number. Errors: a reference length not positive and finite,
    /// degree 0, `u` of another length, and any inadmissible state (named
    /// by time, element, node and state).
    pub fn compute<const D: usize, const NV: usize, V: ViscosityLaw + Clone + 'static>(
        space: &DgSpace<D>,
        law: &NavierStokes<D, V>,
        bcs: BoundaryConditions<D, NV>,
        u: &[[f64; NV]],
        t: f64,
        reference_length: f64,
    ) -> Result<Self, DgError> {
        if !(reference_length > 0.0 && reference_length.is_finite()) {
            return Err(DgError::InvalidParameter {
                field: "reference_length",
                reason: format!("{reference_length:e} m: must be positive and finite"),
            });
        }
        space.check_len("u", u.len())?;
        let mut op = ParabolicOperator::new(space, law.clone(), ViscousScheme::Br1, bcs)?;
        op.compute_gradient(space, u, t)?;
        let gas = *law.gas();
        let (r, gamma) = (gas.gas_constant(), gas.gamma());
        let nn = space.nodes_per_element();
        let mut columns = vec![Vec::with_capacity(u.len()); FLOW_FIELD_NAMES.len()];
        for (i, (ui, grad)) in u.iter().zip(op.gradient()).enumerate() {
            let fail = |err: StateError| space.state_error(t, i / nn, i % nn, ui, err.reason.to_string());
            let temperature = law.temperature(ui).map_err(fail)?;
            let mu = law.viscosity(ui).map_err(fail)?;
            let rho = ui[0];
            let p = rho * r * temperature;
            let v: [f64; D] = std::array::from_fn(|k| ui[1 + k] / rho);
            let speed = v.iter().map(|c| c * c).sum::<f64>().sqrt();
            let a = (gamma * r * temperature).sqrt();
            let lambda = mean_free_path(mu, p, r, temperature)
                .map_err(|e| space.state_error(t, i / nn, i % nn, ui, format!("mean free path: {e}")))?;
            let norm = |k: usize| (0..D).map(|d| grad[d][k] * grad[d][k]).sum::<f64>().sqrt();
            // d|v|/dx_d = v_k dv_k/dx_d / |v|; at rest the Frobenius norm of grad v.
            let speed_gradient = if speed > 0.0 {
                (0..D)
                    .map(|d| {
                        let g: f64 = (0..D).map(|k| v[k] * grad[d][1 + k]).sum::<f64>() / speed;
                        g * g
                    })
                    .sum::<f64>()
                    .sqrt()
            } else {
                (0..D).flat_map(|d| (0..D).map(move |k| grad[d][1 + k] * grad[d][1 + k])).sum::<f64>().sqrt()
            };
            let kn_gl = lambda * (norm(0) / rho).max(norm(D + 1) / temperature).max(speed_gradient / speed.max(a));
            let drho_dt: f64 = (0..D).map(|d| v[d] * grad[d][0]).sum();
            let c_mean = (8.0 * r * temperature / std::f64::consts::PI).sqrt();
            let bird = lambda * drho_dt.abs() / (c_mean * rho);
            let values = [p, temperature, speed / a, mu, lambda, lambda / reference_length, kn_gl, bird];
            for (c, v) in columns.iter_mut().zip(values) {
                c.push(v);
            }
        }
        Ok(Self { columns })
    }

    /// The column of `name` (one of [`FLOW_FIELD_NAMES`]), one value per node.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        FLOW_FIELD_NAMES.iter().position(|n| *n == name).map(|k| self.columns[k].as_slice())
    }

    /// All fields at every node, in the order of [`FLOW_FIELD_NAMES`] (for
    /// a [`crate::dg::Sampler`]).
    pub fn nodal(&self) -> Vec<[f64; 8]> {
        (0..self.columns[0].len()).map(|i| std::array::from_fn(|k| self.columns[k][i])).collect()
    }

    /// The fields as extra VTK point arrays for [`DgSpace::write_vtu`] (feature `vtk`).
    #[cfg(feature = "vtk")]
    pub fn point_fields(&self) -> Vec<PointField<'_>> {
        FLOW_FIELD_NAMES
            .iter()
            .zip(&self.columns)
            .map(|(name, values)| PointField { name, components: 1, values })
            .collect()
    }
}
