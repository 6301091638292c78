//! Fluxes through tagged boundaries and the stresses on walls (see [`super`]).

use crate::dg::{DgError, DgSpace, Semidiscretization, SpatialOperator};

/// One boundary face node: where it is, the area it stands for and the
/// outward flux density there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryPoint<const D: usize, const NV: usize> {
    /// Index of the node's tag in [`BoundaryFluxes::tags`].
    pub tag: usize,
    /// Position (m).
    pub x: [f64; D],
    /// Outward unit normal.
    pub normal: [f64; D],
    /// Quadrature weight times surface Jacobian: the area (m², in 2-D m per
    /// unit depth, in 1-D 1) the node stands for.
    pub area: f64,
    /// Outward flux of each conserved variable per unit area (for the Euler
    /// and Navier–Stokes variables kg/(m² s), N/m², W/m²).
    pub flux: [f64; NV],
}

/// The outward boundary fluxes of one right-hand-side evaluation, per face
/// node and integrated per tag (see [`super`]).
#[derive(Clone, Debug)]
pub struct BoundaryFluxes<const D: usize, const NV: usize> {
    tags: Vec<String>,
    points: Vec<BoundaryPoint<D, NV>>,
    totals: Vec<[f64; NV]>,
}

/// The stress and energy flux a Navier–Stokes fluid exerts on a wall at one
/// boundary node, from the momentum and energy parts of the outward flux.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallStress<const D: usize> {
    /// Position (m).
    pub x: [f64; D],
    /// Outward unit normal of the fluid domain (into the wall).
    pub normal: [f64; D],
    /// The area the node stands for (as [`BoundaryPoint::area`]).
    pub area: f64,
    /// Traction on the wall $\mathbf t = p\,\mathbf n - \boldsymbol\tau\mathbf n$ (Pa).
    pub traction: [f64; D],
    /// Its normal part $\mathbf t\cdot\mathbf n$ (Pa): the pressure minus the normal viscous stress.
    pub normal_stress: f64,
    /// Wall shear stress $\mathbf t - (\mathbf t\cdot\mathbf n)\,\mathbf n$ (Pa).
    pub shear: [f64; D],
    /// Energy flux into the wall (W/m²): the heat flux $-k\,\partial T/\partial n$ at a wall at rest.
    pub energy_flux: f64,
}

impl<const D: usize> WallStress<D> {
    /// The heat flux into a wall moving at `wall_velocity` (m/s), tangential
    /// to the wall: the energy flux minus the work of the traction,
    /// $\mathbf t\cdot\mathbf v_w$. (A wall velocity with a normal
    /// component would also carry $(\rho E + p)\,\mathbf v_w\cdot\mathbf n$,
    /// which this does not remove.)
    pub fn heat_flux(&self, wall_velocity: &[f64; D]) -> f64 {
        self.energy_flux - (0..D).map(|d| self.traction[d] * wall_velocity[d]).sum::<f64>()
    }
}

impl<const D: usize, const NV: usize> BoundaryFluxes<D, NV> {
    /// The fluxes from `space` and the scaled outward fluxes `scaled` at
    /// every boundary face node (as [`SpatialOperator::add_boundary_flux`]
    /// leaves them); an error if `scaled` has another length or a value
    /// that is not finite (naming the boundary face node).
    pub fn from_scaled(space: &DgSpace<D>, scaled: &[[f64; NV]]) -> Result<Self, DgError> {
        let fl = space.nodes_per_face();
        space.check_boundary_len(scaled.len())?;
        if let Some(q) = scaled.iter().position(|f| !f.iter().all(|v| v.is_finite())) {
            return Err(DgError::InvalidParameter {
                field: "boundary fluxes",
                reason: format!("boundary face node {q} has the non-finite flux {:?}", scaled[q]),
            });
        }
        let weights = super::face_weights(space);
        let g = &space.geometry;
        let tags = space.boundary_tags().to_vec();
        let mut totals = vec![[0.0; NV]; tags.len()];
        let points = scaled
            .iter()
            .enumerate()
            .map(|(q, f)| {
                let tag = space.boundary_tag[q / fl] as usize;
                let (s, w) = (g.boundary_scale[q], weights[q % fl]);
                for k in 0..NV {
                    totals[tag][k] += w * f[k];
                }
                BoundaryPoint {
                    tag,
                    x: g.boundary_x[q],
                    normal: g.boundary_normal[q],
                    area: w * s,
                    flux: f.map(|v| v / s),
                }
            })
            .collect();
        Ok(Self { tags, points, totals })
    }

    /// The mesh's boundary tags.
    pub fn tags(&self) -> &[String] {
        &self.tags
    }

    fn tag_index(&self, tag: &str) -> Result<usize, DgError> {
        self.tags
            .iter()
            .position(|t| t == tag)
            .ok_or_else(|| DgError::UnknownBoundaryTag { tag: tag.to_string(), available: self.tags.clone() })
    }

    /// $\oint_{\Gamma_\text{tag}}\mathbf G\,dA$: the outward flux of each
    /// conserved variable through the boundary `tag` (negative for inflow);
    /// an error naming the tags if the mesh has no such tag.
    pub fn total(&self, tag: &str) -> Result<[f64; NV], DgError> {
        Ok(self.totals[self.tag_index(tag)?])
    }

    /// The outward flux through the whole boundary (zero at a steady state
    /// of a law without sources).
    pub fn net(&self) -> [f64; NV] {
        std::array::from_fn(|k| self.totals.iter().map(|t| t[k]).sum())
    }

    /// The face nodes of every boundary, boundary face by face.
    pub fn points(&self) -> &[BoundaryPoint<D, NV>] {
        &self.points
    }

    /// The face nodes of the boundary `tag` (an error for an unknown tag).
    pub fn points_of(&self, tag: &str) -> Result<impl Iterator<Item = &BoundaryPoint<D, NV>>, DgError> {
        let i = self.tag_index(tag)?;
        Ok(self.points.iter().filter(move |p| p.tag == i))
    }

    /// The wall stresses at the face nodes of `tag` for the Euler or
    /// Navier–Stokes variables $(\rho, \rho\mathbf v, \rho E)$: an error if
    /// the law has not $D + 2$ variables or the tag is unknown.
    pub fn wall_stresses(&self, tag: &str) -> Result<Vec<WallStress<D>>, DgError> {
        if NV != D + 2 {
            return Err(DgError::InvalidParameter {
                field: "variables",
                reason: format!("wall stresses need the {} Euler/Navier-Stokes variables, the law has {NV}", D + 2),
            });
        }
        Ok(self
            .points_of(tag)?
            .map(|p| {
                let traction: [f64; D] = std::array::from_fn(|d| p.flux[1 + d]);
                let normal_stress: f64 = (0..D).map(|d| traction[d] * p.normal[d]).sum();
                WallStress {
                    x: p.x,
                    normal: p.normal,
                    area: p.area,
                    traction,
                    normal_stress,
                    shear: std::array::from_fn(|d| traction[d] - normal_stress * p.normal[d]),
                    energy_flux: p.flux[D + 1],
                }
            })
            .collect())
    }
}

impl<const D: usize, const NV: usize, H: SpatialOperator<D, NV>> Semidiscretization<D, NV, H> {
    /// Evaluates the right-hand side at `u`, `t` and returns the outward
    /// fluxes through every boundary that its operators applied (see
    /// [`super`]); errors as [`Self::rhs`].
    pub fn boundary_fluxes(&mut self, u: &[[f64; NV]], t: f64) -> Result<BoundaryFluxes<D, NV>, DgError> {
        let mut du = vec![[0.0; NV]; u.len()];
        self.rhs(u, t, &mut du)?;
        let space = self.space();
        let mut scaled = vec![[0.0; NV]; space.n_boundary_faces() * space.nodes_per_face()];
        self.add_boundary_flux(&mut scaled)?;
        BoundaryFluxes::from_scaled(self.space(), &scaled)
    }
}
