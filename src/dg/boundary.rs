//! Boundary conditions (per boundary tag) and source terms.
//!
//! A boundary condition sees the interior state at a face node and returns
//! either an exterior ("ghost") state, which the solver's numerical flux
//! combines with the interior state, or the boundary flux itself (for walls
//! and characteristic conditions that prescribe it). Periodicity is not a
//! boundary condition: it is part of the mesh connectivity.
//!
//! Second-order (viscous) operators ask a condition a second question
//! ([`BoundaryCondition::viscous`]): which boundary state the gradient pass
//! uses, $\mathbf u_b$ in the lifted gradient
//! $\nabla\mathbf u \leftarrow \nabla\mathbf u + (\mathbf u_b - \mathbf u^-)\,\hat{\mathbf n}\cdots$,
//! and which components of the normal viscous flux are prescribed rather
//! than computed from $\mathbf u_b$ and the interior gradient (an adiabatic
//! wall prescribes a zero normal energy flux; an isothermal no-slip wall
//! prescribes the wall state and computes every flux). The default, which
//! every condition that prescribes a state satisfies, uses the exterior state
//! of [`BoundaryCondition::value`] (the interior state where the condition
//! prescribes a flux) and prescribes no flux component.

use super::DgError;

/// What a boundary condition prescribes at one face node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoundaryValue<const NV: usize> {
    /// An exterior state for the numerical flux.
    Exterior([f64; NV]),
    /// The outward flux along the unit normal itself.
    Flux([f64; NV]),
}

/// What a boundary condition prescribes for a second-order (viscous)
/// operator at one face node (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscousBoundaryValue<const NV: usize> {
    /// The boundary state $\mathbf u_b$ of the gradient pass.
    pub gradient_state: [f64; NV],
    /// Per variable: the prescribed outward normal viscous flux (per unit
    /// area, along the unit normal), or `None` to compute it from
    /// `gradient_state` and the interior gradient.
    pub normal_flux: [Option<f64>; NV],
}

/// A boundary condition.
pub trait BoundaryCondition<const D: usize, const NV: usize>: Send + Sync {
    /// The prescription at a face node with interior state `inner`,
    /// coordinates `x` (m), outward unit normal `normal` and time `t` (s).
    fn value(&self, inner: &[f64; NV], x: &[f64; D], normal: &[f64; D], t: f64) -> BoundaryValue<NV>;

    /// The prescription for a viscous operator at the same node. Default:
    /// the exterior state of [`value`](Self::value) (the interior state
    /// where it prescribes a flux) and no prescribed flux component.
    fn viscous(&self, inner: &[f64; NV], x: &[f64; D], normal: &[f64; D], t: f64) -> ViscousBoundaryValue<NV> {
        let gradient_state = match self.value(inner, x, normal, t) {
            BoundaryValue::Exterior(ue) => ue,
            BoundaryValue::Flux(_) => *inner,
        };
        ViscousBoundaryValue { gradient_state, normal_flux: [None; NV] }
    }
}

/// A time-dependent Dirichlet condition: the exterior state is $g(\mathbf x, t)$
/// (weakly imposed through the numerical flux, so an upwind flux takes only
/// the incoming characteristics from it).
#[derive(Clone, Copy, Debug)]
pub struct Dirichlet<G>(pub G);

impl<const D: usize, const NV: usize, G> BoundaryCondition<D, NV> for Dirichlet<G>
where
    G: Fn(&[f64; D], f64) -> [f64; NV] + Send + Sync,
{
    fn value(&self, _inner: &[f64; NV], x: &[f64; D], _n: &[f64; D], t: f64) -> BoundaryValue<NV> {
        BoundaryValue::Exterior((self.0)(x, t))
    }
}

/// Extrapolation (supersonic / upwind outflow): the exterior state is the interior one.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extrapolation;

impl<const D: usize, const NV: usize> BoundaryCondition<D, NV> for Extrapolation {
    fn value(&self, inner: &[f64; NV], _x: &[f64; D], _n: &[f64; D], _t: f64) -> BoundaryValue<NV> {
        BoundaryValue::Exterior(*inner)
    }
}

/// Boundary conditions by tag name.
#[derive(Default)]
pub struct BoundaryConditions<const D: usize, const NV: usize> {
    entries: Vec<(String, Box<dyn BoundaryCondition<D, NV>>)>,
}

impl<const D: usize, const NV: usize> BoundaryConditions<D, NV> {
    /// No conditions (for fully periodic meshes).
    pub fn new() -> Self {
        Self { entries: Vec::new() }
    }

    /// Adds (or replaces) the condition for `tag`.
    pub fn with(mut self, tag: &str, bc: impl BoundaryCondition<D, NV> + 'static) -> Self {
        self.entries.retain(|(t, _)| t != tag);
        self.entries.push((tag.to_string(), Box::new(bc)));
        self
    }

    /// The same condition for every tag in `tags`, built by `make`.
    pub fn with_all<B: BoundaryCondition<D, NV> + 'static>(mut self, tags: &[String], make: impl Fn() -> B) -> Self {
        for t in tags {
            self = self.with(t, make());
        }
        self
    }

    /// Orders the conditions by the mesh's tag indices, checking that every
    /// tag has one and every condition names a tag.
    pub(crate) fn resolve(self, tags: &[String]) -> Result<Vec<Box<dyn BoundaryCondition<D, NV>>>, DgError> {
        for (t, _) in &self.entries {
            if !tags.contains(t) {
                return Err(DgError::UnknownBoundaryTag { tag: t.clone(), available: tags.to_vec() });
            }
        }
        let given: Vec<String> = self.entries.iter().map(|(t, _)| t.clone()).collect();
        let mut entries: Vec<Option<Box<dyn BoundaryCondition<D, NV>>>> = (0..tags.len()).map(|_| None).collect();
        for (t, bc) in self.entries {
            let i = tags.iter().position(|x| *x == t).expect("checked above");
            entries[i] = Some(bc);
        }
        entries
            .into_iter()
            .enumerate()
            .map(|(i, bc)| {
                bc.ok_or_else(|| DgError::MissingBoundaryCondition { tag: tags[i].clone(), given: given.clone() })
            })
            .collect()
    }
}

/// A source term $\mathbf s(\mathbf u, \mathbf x, t)$.
pub trait Source<const D: usize, const NV: usize>: Send + Sync {
    /// The source at one node.
    fn source(&self, u: &[f64; NV], x: &[f64; D], t: f64) -> [f64; NV];
}

impl<const D: usize, const NV: usize, F> Source<D, NV> for F
where
    F: Fn(&[f64; NV], &[f64; D], f64) -> [f64; NV] + Send + Sync,
{
    fn source(&self, u: &[f64; NV], x: &[f64; D], t: f64) -> [f64; NV] {
        self(u, x, t)
    }
}
