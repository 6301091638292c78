//! The second-order (parabolic) operator $+\nabla\cdot\mathbf F^v(\mathbf u, \nabla\mathbf w)$
//! of a [`DiffusiveLaw`] on a DG space, in the mixed form
//! $$\mathbf q = \nabla\mathbf w(\mathbf u), \qquad
//! \partial_t\mathbf u = \dots + \nabla\cdot\mathbf F^v(\mathbf u, \mathbf q),$$
//! each equation discretised by the same DGSEM as the hyperbolic part (LGL
//! collocation, weak form, the surface terms lifted with $1/w_0$):
//! $$J_i\,\mathbf q^{(k)}_i = \sum_d\sum_m \hat D_{i m}\,(J a^d_k)_m\,\mathbf w_m +
//!   \sum_{\text{faces}} \frac{\mathbf w^*\,(n_k s)}{w_0},\qquad
//! J_i\,\dot{\mathbf u}_i \mathrel{+}= \sum_d\sum_m \hat D_{i m}\,
//!   \big(\mathbf F^v(\mathbf u_m, \mathbf q_m)\,J\mathbf a^d_m\big) +
//!   \sum_{\text{faces}} \frac{(\mathbf F^v\mathbf n)^*\,s}{w_0},$$
//! with $\hat D_{im}$ along direction $d$ only (tensor lines), $\mathbf n$
//! the outward unit normal and $s$ the surface Jacobian. The common values
//! $\mathbf w^*$ and $(\mathbf F^v\mathbf n)^*$ are the scheme
//! ([`ViscousScheme`]):
//!
//! * **BR1** (Bassi & Rebay 1997, J. Comput. Phys. 131:267), in the form
//!   Gassner, Winters, Hindenlang & Kopriva (2018, J. Sci. Comput.
//!   77:154–200) proved stable with the split-form DGSEM: central values
//!   $\mathbf w^* = \{\mathbf w\}$ and $(\mathbf F^v\mathbf n)^* =
//!   \{\mathbf F^v(\mathbf u, \mathbf q)\}\cdot\mathbf n$, no penalty.
//! * **LDG** (Cockburn & Shu 1998, SIAM J. Numer. Anal. 35:2440), inside
//!   the penalty-free minimal-dissipation variant (Cockburn & Dong 2007, J. Sci.
//!   Comput. 32:233) with a switch per face: $\mathbf w^* = \mathbf w_L$,
//!   $(\mathbf F^v\mathbf n)^* = \mathbf F^v_R\cdot\mathbf n$, where $L$ is
//!   the side the face normal's largest component points away from (the
//!   rule of Trixi.jl's `ParabolicFormulationLocalDG` on P4est meshes). Its
//!   stencil is compact on Cartesian meshes.
//!
//! At a boundary face both schemes take $\mathbf w^* = \mathbf w(\mathbf u_b)$
//! from the condition's [`BoundaryCondition::gradient_state`] and the flux
//! the condition returns from [`BoundaryCondition::viscous_flux`] given
//! $\mathbf F^v(\mathbf u_b, \mathbf q_b)\cdot\mathbf n$, where BR1 takes
//! the interior gradient $\mathbf q_b = \mathbf q^-$ and LDG the penalised
//! $$\mathbf q_b = \mathbf q^- + C_{11}\,\big(\mathbf w(\mathbf u_b) - \mathbf w^-\big)\otimes\mathbf n,
//! \qquad C_{11} = \frac{\eta}{h_n},\quad h_n = \frac{2J}{s},$$
//! ($h_n$ the element's thickness along the normal at the node, $J$ the
//! volume and $s$ the surface Jacobian, $\eta$ =
//! [`LDG_BOUNDARY_PENALTY`]). Since $\mathbf F^v$ is linear in the
//! gradient this adds $-C_{11}\,\mathbf K(\mathbf w^- - \mathbf w_b)$ to the
//! normal flux, the diffusion matrix $\mathbf K$ giving the penalty its
//! units: the LDG Dirichlet-boundary flux $\hat{\mathbf q}\cdot\mathbf n =
//! \mathbf q^-\cdot\mathbf n - C_{11}(u^- - g_D)$ (Cockburn & Shu 1998).
//! Castillo, Cockburn, Perugia & Schötzau (2000, SIAM J. Numer. Anal.
//! 38:1676; their abstract) obtain order $k + 1/2$ for $u$ with penalties of
//! order 1 and $k + 1$ with penalties of order $1/h$ on every face; the
//! minimal-dissipation LDG, penalty-free inside, keeps one on the Dirichlet
//! boundary (Cockburn & Dong 2007, as recalled: the paper was not available
//! to check). It vanishes wherever the condition's gradient state equals
//! the interior state (extrapolated outflow) and in every component it does
//! not change (an adiabatic wall's temperature); it acts wherever the
//! condition imposes part of the state (walls, Dirichlet data, inflow,
//! the pressure outlet, the far field), which LDG then imposes weakly in
//! the viscous flux too. Without it LDG lost about half an order at Dirichlet data
//! and its steady iteration stalled between two isothermal walls
//! (`docs/theory/navier-stokes.md`).
//!
//! Passes, each parallel over faces or elements and without allocation:
//! gradient variables at every node; $\mathbf w^*$ at every face node; $\mathbf q$
//! element by element; $(\mathbf F^v\mathbf n)^*$ at every face node; the
//! divergence element by element. Degree 0 (one node per element) has no
//! gradient and is refused. A factor per node on the flux and the
//! diffusivity carries the viscosity $\varepsilon_i$ of
//! [`crate::dg::shock_capturing::ArtificialViscosity`].

mod divergence;
mod gradient;

pub(crate) use gradient::for_each_chunk;

use super::space::check_cfl;
use super::{Accumulate, BoundaryCondition, BoundaryConditions, DgError, DgSpace, SpatialOperator};
use crate::equations::DiffusiveLaw;
use std::sync::Arc;

/// The common interface values of the second-order operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum ViscousScheme {
    /// Bassi–Rebay 1: central gradient and flux values, no penalty.
    #[default]
    Br1,
    /// Local DG, one-sided values switched per face, penalty-free inside
    /// and with the penalty [`LDG_BOUNDARY_PENALTY`] at boundary faces.
    Ldg,
}

impl std::fmt::Display for ViscousScheme {
    /// `br1`, `ldg`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ViscousScheme::Br1 => "br1",
            ViscousScheme::Ldg => "ldg",
        })
    }
}

/// FLEXI's viscous time-step factors $\alpha_v(N)$ for LGL nodes and RK3,
/// $N = 1, \dots, 10$ (`timedisc_vars.f90`;
/// `navier-stokes-and-shock-capturing.md` §5).
const ALPHA_VISCOUS: [f64; 10] = [4.50, 1.95, 1.18, 0.79, 0.56, 0.42, 0.32, 0.25, 0.20, 0.17];

/// $\alpha_v(N)$: the table for $N \le 10$, beyond it $0.17\,(10/N)^2$ (a
/// conservative continuation of the table's decay, which is about $N^{-1.6}$
/// at its end).
pub fn viscous_step_factor(degree: usize) -> f64 {
    match degree {
        0 => ALPHA_VISCOUS[0],
        1..=10 => ALPHA_VISCOUS[degree - 1],
        n => ALPHA_VISCOUS[9] * (10.0 / n as f64).powi(2),
    }
}

/// LDG's viscous step relative to BR1's: its one-sided fluxes give a larger
/// spectral radius. Measured on the Couette flow of the tests (N = 2,
/// SSP-RK3, local steps): BR1 stable at cfl 0.8, unstable at 1.2; LDG stable
/// at 0.4, unstable at 0.5; 0.4 keeps LDG stable wherever BR1 is.
pub const LDG_STEP_FACTOR: f64 = 0.4;

/// $\eta$ of LDG's boundary penalty $C_{11} = \eta/h_n$ (see the module
/// documentation): $C_{11} = O(1/h)$, the scaling for which Castillo,
/// Cockburn, Perugia & Schötzau (2000) obtain order $k + 1$; they leave the
/// constant free and 1 is not tuned. The penalised boundary term adds
/// about $N(N+1)K/h^2$ to the boundary nodes' rate, against an interior
/// viscous spectral radius growing as $N^4K/h^2$: not small at $N = 1, 2$,
/// and [`LDG_STEP_FACTOR`] was not re-measured with it; the LDG runs with
/// walls and Dirichlet data of `ns-exact` (Couette and Poiseuille steady
/// states at N = 1–3, Becker's shock at N = 1–4) are stable at that factor.
pub const LDG_BOUNDARY_PENALTY: f64 = 1.0;

/// The second-order operator of a diffusive law `L` (see the module documentation).
pub struct ParabolicOperator<const D: usize, const NV: usize, L> {
    law: L,
    scheme: ViscousScheme,
    bcs: Vec<Arc<dyn BoundaryCondition<D, NV>>>,
    /// Gradient variables at every node.
    w: Vec<[f64; NV]>,
    /// Common gradient values at every face-node slot (interior, then boundary).
    face_w: Vec<[f64; NV]>,
    /// The conditions' gradient states $\mathbf u_b$ at every boundary face
    /// node (from the gradient pass, reused by the divergence pass).
    boundary_state: Vec<[f64; NV]>,
    /// Per interior face: whether side 0 is the LDG "left" side (the sign of
    /// the largest component of the normal at the face's first node: one
    /// choice per face; on a curved face whose largest component changes
    /// along the face the choice is arbitrary but consistent).
    left_is_side0: Vec<bool>,
    /// $\mathbf q = \nabla\mathbf w$ at every node, `grad[i][d][k]`.
    grad: Vec<[[f64; NV]; D]>,
    /// The Cartesian viscous flux at every node, `flux[i][d]`.
    flux: Vec<[[f64; NV]; D]>,
    /// Scaled common viscous fluxes at every face-node slot.
    face_flux: Vec<[f64; NV]>,
    /// $J\dot{\mathbf u}$ of this operator before the $1/J$ scaling.
    acc: Vec<[f64; NV]>,
    /// A factor on the viscous flux and the diffusivity at every node (the
    /// artificial viscosity $\varepsilon_i$); empty means 1 everywhere.
    node_scale: Vec<f64>,
    shape: [usize; 7],
}

impl<const D: usize, const NV: usize, L: DiffusiveLaw<D, NV>> ParabolicOperator<D, NV, L> {
    /// The operator on `space` with `scheme`. Every boundary tag needs a
    /// condition in `bcs` (clone the hyperbolic operator's to share them);
    /// degree 0 is refused (a single node per element has no gradient), and
    /// so is a space on Gauss–Legendre nodes (the operator reads face states
    /// at nodes; not implemented there).
    pub fn new(
        space: &DgSpace<D>,
        law: L,
        scheme: ViscousScheme,
        bcs: BoundaryConditions<D, NV>,
    ) -> Result<Self, DgError> {
        if space.degree() == 0 {
            return Err(DgError::InvalidParameter {
                field: "degree",
                reason: "0 has no gradient inside an element: the viscous operator needs degree >= 1".into(),
            });
        }
        space.require_face_nodes("the viscous (second-order) operator")?;
        let bcs = bcs.resolve(space.boundary_tags())?;
        let fl = space.nodes_per_face();
        let slots = (space.n_interior_faces() + space.n_boundary_faces()) * fl;
        let g = &space.geometry;
        let left_is_side0 = (0..space.n_interior_faces())
            .map(|i| {
                let n = &g.interior_normal[i * fl];
                let k = (0..D).fold(0, |k, d| if n[d].abs() > n[k].abs() { d } else { k });
                n[k] >= 0.0
            })
            .collect();
        Ok(Self {
            law,
            scheme,
            bcs,
            w: vec![[0.0; NV]; space.n_nodes()],
            face_w: vec![[0.0; NV]; slots],
            boundary_state: vec![[0.0; NV]; space.n_boundary_faces() * fl],
            left_is_side0,
            grad: vec![[[0.0; NV]; D]; space.n_nodes()],
            flux: vec![[[0.0; NV]; D]; space.n_nodes()],
            face_flux: vec![[0.0; NV]; slots],
            acc: vec![[0.0; NV]; space.n_nodes()],
            node_scale: Vec::new(),
            shape: space.shape(),
        })
    }

    /// The law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The scheme.
    pub fn scheme(&self) -> ViscousScheme {
        self.scheme
    }

    /// The lifted gradient $\mathbf q = \nabla\mathbf w$ of the last
    /// evaluation, `gradient()[i][d][k]` $= \partial w_k/\partial x_d$ at node
    /// `i` (wall shear stress and heat flux are computed from it).
    pub fn gradient(&self) -> &[[[f64; NV]; D]] {
        &self.grad
    }

    /// Computes the lifted gradient of `u` at time `t` only (the first
    /// passes of [`SpatialOperator::apply`]); read it with [`Self::gradient`].
    pub fn compute_gradient(&mut self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64) -> Result<(), DgError> {
        self.check(space, u.len())?;
        gradient::lift(self, space, u, t)
    }

    /// FLEXI's $\text{cfl}\cdot\alpha_v(N)$ for BR1; for LDG
    /// [`LDG_STEP_FACTOR`] of it.
    pub(crate) fn cfl_for(&self, space: &DgSpace<D>, cfl: f64) -> f64 {
        let scheme = match self.scheme {
            ViscousScheme::Br1 => 1.0,
            ViscousScheme::Ldg => LDG_STEP_FACTOR,
        };
        cfl * scheme * viscous_step_factor(space.degree())
    }

    /// The per-node factor on the flux and the diffusivity (empty: none;
    /// otherwise one value per node, set by the artificial viscosity).
    pub(crate) fn node_scale_mut(&mut self) -> &mut Vec<f64> {
        &mut self.node_scale
    }

    /// The diffusivity at node `i` of `u`, with the node factor.
    fn node_diffusivity(&self, u: &[[f64; NV]], i: usize) -> Result<f64, crate::equations::StateError> {
        let nu = self.law.diffusivity(&u[i])?;
        Ok(self.node_scale.get(i).map_or(nu, |s| nu * s))
    }

    /// That `space` has the shape this operator was built on and `len` nodes.
    pub(crate) fn check(&self, space: &DgSpace<D>, len: usize) -> Result<(), DgError> {
        if space.shape() != self.shape {
            return Err(DgError::SizeMismatch { what: "space", expected: self.shape[0], got: space.n_nodes() });
        }
        space.check_len("u", len)
    }
}

impl<const D: usize, const NV: usize, L: DiffusiveLaw<D, NV>> SpatialOperator<D, NV> for ParabolicOperator<D, NV, L> {
    /// Errors name the time, element, node and state: an inadmissible state,
    /// a viscous flux the law cannot evaluate, or a non-finite result. On an
    /// error in [`Accumulate::Add`] mode `du` is left unchanged.
    fn apply(
        &mut self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
        mode: Accumulate,
    ) -> Result<(), DgError> {
        self.check(space, u.len())?;
        space.check_len("du", du.len())?;
        gradient::lift(self, space, u, t)?;
        divergence::apply(self, space, u, t)?;
        let ij = &space.inv_jacobian;
        // A non-finite result (an overflow in the flux) is named before `du` changes.
        let nn = space.nodes_per_element();
        for (e, a) in self.acc.chunks(nn).enumerate() {
            space.check_finite_element(t, e, &u[e * nn..(e + 1) * nn], a, "non-finite viscous right-hand side")?;
        }
        match mode {
            Accumulate::Overwrite => {
                for ((d, a), j) in du.iter_mut().zip(&self.acc).zip(ij) {
                    *d = a.map(|v| v * j);
                }
            }
            Accumulate::Add => {
                for ((d, a), j) in du.iter_mut().zip(&self.acc).zip(ij) {
                    for k in 0..NV {
                        d[k] += a[k] * j;
                    }
                }
            }
        }
        Ok(())
    }

    /// $\Delta t_v$ of [`DgSpace::diffusive_dt`] with the law's
    /// [`DiffusiveLaw::diffusivity`] (times the node factor where one is set)
    /// and the Courant number
    /// $\text{cfl}\cdot\alpha_v(N)$ ([`viscous_step_factor`], FLEXI's factor for
    /// RK3; `cfl` is FLEXI's DFL scale), times [`LDG_STEP_FACTOR`] for LDG.
    fn max_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64) -> Result<f64, DgError> {
        check_cfl(cfl)?;
        self.check(space, u.len())?;
        space.diffusive_dt_range(u, t, 0..u.len(), self.cfl_for(space, cfl), |i| self.node_diffusivity(u, i))
    }

    /// The same limit with the maximum over each element's nodes.
    fn element_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64, dt: &mut [f64]) -> Result<(), DgError> {
        check_cfl(cfl)?;
        self.check(space, u.len())?;
        space.check_elements("dt", dt.len())?;
        let nn = space.nodes_per_element();
        let c = self.cfl_for(space, cfl);
        for (e, out) in dt.iter_mut().enumerate() {
            let lo = e * nn;
            *out = space.diffusive_dt_range(u, t, lo..lo + nn, c, |i| self.node_diffusivity(u, i))?;
        }
        Ok(())
    }

    /// Minus the boundary viscous fluxes $(\mathbf F^v\cdot\mathbf n)^* s$ of the last evaluation.
    fn add_boundary_flux(&self, space: &DgSpace<D>, out: &mut [[f64; NV]]) -> Result<(), DgError> {
        space.check_boundary_len(out.len())?;
        let start = space.n_interior * space.nodes_per_face();
        for (o, f) in out.iter_mut().zip(&self.face_flux[start..]) {
            for k in 0..NV {
                o[k] -= f[k];
            }
        }
        Ok(())
    }
}
