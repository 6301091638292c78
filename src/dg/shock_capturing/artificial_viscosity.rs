//! Artificial viscosity: the term $\nabla\cdot(\varepsilon\,\nabla\mathbf u)$
//! on every conserved variable, with a viscosity $\varepsilon(\mathbf x) \ge 0$
//! (m²/s) from a shock sensor, through the second-order operator
//! ([`crate::dg::ParabolicOperator`] with the law [`ConservedDiffusion`]).
//!
//! **Per element.** A [`ViscositySensor`] gives each element $e$ a
//! viscosity $\varepsilon_e$ from its nodal states, its length
//! $h_e = |\Omega_e|^{1/D}$ and, for a sensor that asks for it, its
//! residual ([`ElementData`]): [`super::PerssonPeraire`]'s modal
//! sensor (Persson & Peraire, AIAA 2006-112), [`super::HartmannResidual`]'s
//! residual-based viscosity (Hartmann & Houston, J. Comput. Phys. 183 (2002)
//! 508), or a [`FixedViscosity`]; each module gives its formulas.
//!
//! **Continuous.** Every mesh vertex takes the largest $\varepsilon_e$ of the
//! elements that share it (found through the face connectivity, periodic
//! faces included), and $\varepsilon$ is interpolated multilinearly in the
//! reference coordinates inside each element (as PyFR's current master, with
//! a maximum at the vertices). So $\varepsilon$ is continuous, never exceeds
//! the largest element value nearby, and reaches one element beyond a
//! flagged one.
//!
//! **The term.** $\mathbf F^v_d = \varepsilon\,\partial_d\mathbf u$ on every
//! conserved variable, lifted and differentiated by the second-order operator
//! (BR1 or LDG) with the per-node viscosity. It is in divergence form, so it
//! conserves every variable. Where every $\varepsilon_e$ is zero the operator
//! adds nothing and costs only the sensor. The step limit
//! ([`SpatialOperator::max_dt`]) is the diffusive one of
//! [`crate::dg::DgSpace::diffusive_dt`] with the nodal $\varepsilon$.
//! Boundary conditions are the caller's: a wall condition of Navier–Stokes
//! lets the artificial mass flux through the wall (its viscous flux keeps the
//! mass component), so give walls a [`crate::dg::boundary_conditions::SlipWall`]
//! here, whose viscous flux keeps only the normal momentum.
//!
//! The sensor sees the state the operator is applied to (every Runge–Kutta
//! stage), and [`SpatialOperator::max_dt`] evaluates it afresh: the step
//! limit is that of the state it is asked about. Beside a physical viscous
//! operator the diffusivities add, but a semidiscretization takes the
//! smaller of the two limits, which is up to twice too long where both are
//! of the same size: give such a run a Courant margin.
//!
//! Vertices are found through faces: a vertex that two elements share
//! without a face path between them (a pinched, non-manifold corner) does
//! not get their common maximum.

use super::for_each_tensor_node;
use super::hartmann::{add_volume_residual, interface_residual};
use crate::dg::kernel::{KernelJob, LineLength, dispatch};
use crate::dg::parabolic::for_each_chunk;
use crate::dg::space::check_cfl;
use crate::dg::{
    Accumulate, BoundaryConditions, DgError, DgOperators, DgSpace, ParabolicOperator, PrePassFrequency,
    SpatialOperator, ViscousScheme,
};
use crate::equations::{ConservationLaw, DiffusiveLaw, StateError};
use crate::real::Real;
use std::sync::{Mutex, PoisonError};

/// The diffusive law of artificial viscosity: gradient variables $\mathbf u$,
/// flux $\mathbf F^v_d = \partial_d\mathbf u$ and diffusivity 1 (the
/// operator scales both by the nodal $\varepsilon$); the first-order part
/// and the admissibility check are those of the wrapped law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConservedDiffusion<L>(pub L);

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> ConservationLaw<D, NV> for ConservedDiffusion<L> {
    fn variable_names(&self) -> [&'static str; NV] {
        self.0.variable_names()
    }
    fn flux<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> [T; NV] {
        self.0.flux(u, normal)
    }
    fn max_wave_speed<T: Real>(&self, u: &[T; NV], normal: &[T; D]) -> T {
        self.0.max_wave_speed(u, normal)
    }
    fn check_state<T: Real>(&self, u: &[T; NV]) -> Result<(), StateError> {
        self.0.check_state(u)
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> DiffusiveLaw<D, NV> for ConservedDiffusion<L> {
    #[inline(always)]
    fn gradient_variables<T: Real>(&self, u: &[T; NV]) -> [T; NV] {
        *u
    }
    #[inline(always)]
    fn viscous_flux<T: Real>(&self, _u: &[T; NV], grad: &[[T; NV]; D]) -> Result<[[T; NV]; D], StateError> {
        Ok(*grad)
    }
    fn diffusivity(&self, _u: &[f64; NV]) -> Result<f64, StateError> {
        Ok(1.0)
    }
}

/// What a sensor knows of one element besides its node states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementData<const NV: usize> {
    /// $h_e = |\Omega_e|^{1/D}$ (m).
    pub size: f64,
    /// The element mean of the residual $|R_i|$ (volume and interface parts)
    /// of each conserved variable (its units per second; see
    /// [`super::HartmannResidual`]); zero unless the sensor asks for it
    /// ([`ViscositySensor::uses_residual`]).
    pub residual: [f64; NV],
}

impl<const NV: usize> ElementData<NV> {
    /// An element of length `size` (m) without a residual.
    pub fn of_size(size: f64) -> Self {
        Self { size, residual: [0.0; NV] }
    }

    /// The size, or an error (node 0) unless positive and finite.
    pub(super) fn checked_size(&self) -> Result<f64, (usize, String)> {
        let h = self.size;
        if h > 0.0 && h.is_finite() { Ok(h) } else { Err((0, format!("element size {h:e} m must be in (0, inf)"))) }
    }
}

/// The largest wave speed $\lambda_e = \max_{i,d}\lambda_{\max}(\mathbf u_i,
/// \mathbf e_d)$ over the states `u`, or an error naming the node.
pub(super) fn max_wave_speed<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>(
    law: &L,
    u: &[[f64; NV]],
) -> Result<f64, (usize, String)> {
    let mut speed: f64 = 0.0;
    for (i, ui) in u.iter().enumerate() {
        for d in 0..D {
            let e: [f64; D] = std::array::from_fn(|k| if k == d { 1.0 } else { 0.0 });
            let s = law.max_wave_speed(ui, &e);
            if !(s >= 0.0 && s.is_finite()) {
                return Err((i, format!("wave speed {s} for the artificial viscosity")));
            }
            speed = speed.max(s);
        }
    }
    Ok(speed)
}

/// What a sensor found in one element.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ElementViscosity {
    /// The sensor's value (for [`super::PerssonPeraire`], $s_e = \log_{10} S_e$, at
    /// least [`SENSOR_FLOOR`]; for [`super::HartmannResidual`], the rate $r_e$ in 1/s).
    pub sensor: f64,
    /// $\varepsilon_e$ (m²/s), finite and at least 0.
    pub viscosity: f64,
}

/// The lowest sensor value reported: $\log_{10} S_e$ of a field without
/// highest modes is $-\infty$, reported as this.
pub const SENSOR_FLOOR: f64 = -30.0;

/// A rule for the viscosity of one element.
pub trait ViscositySensor<const D: usize, const NV: usize, L: ConservationLaw<D, NV>>: Clone + Send + Sync {
    /// $\varepsilon_e$ and the sensor value of an element with node states
    /// `u` (tensor order, degree `ops.degree()` ≥ 1, `n` = `ops.n()` nodes
    /// per direction as a [`LineLength`]) and `element`'s length (m,
    /// positive) and residual; an error names the node (an index into `u`)
    /// and what is wrong.
    fn element_viscosity<N: LineLength>(
        &self,
        law: &L,
        ops: &DgOperators,
        n: N,
        u: &[[f64; NV]],
        element: &ElementData<NV>,
    ) -> Result<ElementViscosity, (usize, String)>;
    /// Name for reports.
    fn name(&self) -> &'static str;
    /// Whether the sensor reads [`ElementData::residual`] (default: no; the
    /// operator then skips the face pass that computes it).
    fn uses_residual(&self) -> bool {
        false
    }
    /// Checks the sensor against the law (default: nothing to check).
    fn validate(&self) -> Result<(), DgError> {
        Ok(())
    }
}

/// The same viscosity $\varepsilon$ (m²/s) in every element: a fixed
/// dissipation, and the check of the operator against a physical viscosity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedViscosity(f64);

impl FixedViscosity {
    /// $\varepsilon$ everywhere; an error unless in $[0, \infty)$.
    pub fn new(viscosity: f64) -> Result<Self, DgError> {
        Ok(Self(non_negative("viscosity", viscosity)?))
    }

    /// $\varepsilon$ (m²/s).
    pub fn value(&self) -> f64 {
        self.0
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>> ViscositySensor<D, NV, L> for FixedViscosity {
    /// The sensor value is 0.
    fn element_viscosity<N: LineLength>(
        &self,
        _: &L,
        _: &DgOperators,
        _: N,
        _: &[[f64; NV]],
        _: &ElementData<NV>,
    ) -> Result<ElementViscosity, (usize, String)> {
        Ok(ElementViscosity { sensor: 0.0, viscosity: self.0 })
    }
    fn name(&self) -> &'static str {
        "constant"
    }
}

/// `value` if in $[0, \infty)$, else an error naming `field`.
pub(super) fn non_negative(field: &'static str, value: f64) -> Result<f64, DgError> {
    if value >= 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(field, format!("{value} must be in [0, inf)")))
    }
}

/// `value` if in $(0, \infty]$ (infinity: no limit), else an error naming `field`.
pub(super) fn positive_or_infinite(field: &'static str, value: f64) -> Result<f64, DgError> {
    if value > 0.0 { Ok(value) } else { Err(invalid(field, format!("{value} must be in (0, inf]"))) }
}

/// The first $(N+1)^D$ of an element's states `u`, or an error (node 0).
pub(super) fn element_states<'a, const D: usize, const NV: usize>(
    ops: &DgOperators,
    u: &'a [[f64; NV]],
) -> Result<&'a [[f64; NV]], (usize, String)> {
    let nn = ops.n().pow(D as u32);
    u.get(..nn).ok_or_else(|| (0, format!("{} states for an element of {nn} nodes", u.len())))
}

pub(super) fn invalid(field: &'static str, reason: String) -> DgError {
    DgError::InvalidParameter { field, reason }
}

/// The viscosity at a state: per element and per node, for output.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViscosityFields {
    /// The sensor value of each node's element (element-constant; VTK).
    pub sensor: Vec<f64>,
    /// $\varepsilon$ (m²/s) at every node, continuous across elements.
    pub viscosity: Vec<f64>,
    /// $\varepsilon_e$ per element (before the vertex maximum).
    pub element_viscosity: Vec<f64>,
}

/// Buffers of the viscosity field, reused by every evaluation.
#[derive(Debug, Default)]
struct Field<const NV: usize> {
    element: Vec<ElementViscosity>,
    /// The residual per element (sensors that use it).
    residual: Vec<[f64; NV]>,
    corner: Vec<f64>,
    node: Vec<f64>,
}

/// The sensor pass over every element as a job for [`dispatch`].
struct Sense<'a, const D: usize, const NV: usize, L, S> {
    law: &'a L,
    sensor: &'a S,
    space: &'a DgSpace<D>,
    u: &'a [[f64; NV]],
    t: f64,
    size: &'a [f64],
    residual: &'a [[f64; NV]],
    element: &'a mut [ElementViscosity],
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, S: ViscositySensor<D, NV, L>> KernelJob
    for Sense<'_, D, NV, L, S>
{
    type Output = Result<(), DgError>;
    fn run<N: LineLength>(self, n: N) -> Self::Output {
        let Sense { law, sensor, space, u, t, size, residual, element } = self;
        let (nn, ops) = (space.nodes_per_element(), space.operators());
        for_each_chunk(space.effective_parallelism(), element, 1, |e, out| {
            let ue = &u[e * nn..(e + 1) * nn];
            let data = ElementData { size: size[e], residual: residual.get(e).copied().unwrap_or([0.0; NV]) };
            let v = sensor
                .element_viscosity(law, ops, n, ue, &data)
                .map_err(|(i, reason)| space.state_error(t, e, i, &ue[i.min(nn - 1)], reason))?;
            if !(v.viscosity >= 0.0 && v.viscosity.is_finite()) {
                let reason = format!("sensor `{}` gave the viscosity {:e} (m^2/s)", sensor.name(), v.viscosity);
                return Err(space.state_error(t, e, 0, &ue[0], reason));
            }
            out[0] = v;
            Ok(())
        })
    }
}

/// The artificial-viscosity term of a law `L` with sensor `S`, an added
/// [`SpatialOperator`] (see the module documentation).
pub struct ArtificialViscosity<const D: usize, const NV: usize, L, S> {
    law: L,
    sensor: S,
    inner: ParabolicOperator<D, NV, ConservedDiffusion<L>>,
    /// $h_e$ (m) per element.
    size: Vec<f64>,
    /// $|\Omega_e|$ (m^D) per element.
    volume: Vec<f64>,
    /// The quadrature weight of each face node on the reference face.
    face_weight: Vec<f64>,
    /// Pairs of coincident element corners across interior faces (slots
    /// `e * 2^D + corner`).
    links: Vec<[u32; 2]>,
    field: Mutex<Field<NV>>,
    /// Whether the last [`SpatialOperator::apply`] had any viscosity (else
    /// the inner operator's boundary fluxes are stale and zero is right).
    active: bool,
    /// How often the sensor and the viscosity field are evaluated.
    frequency: PrePassFrequency,
    /// Evaluations left that keep the viscosity of the step's start, and
    /// whether it has any ([`SpatialOperator::begin_step`]).
    kept_for: usize,
    kept_active: bool,
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, S: ViscositySensor<D, NV, L>>
    ArtificialViscosity<D, NV, L, S>
{
    /// The term on `space` for `law`, with `sensor`, the second-order
    /// `scheme` and boundary conditions `bcs` (every tag, see the module
    /// documentation for walls). Errors: degree 0, a sensor that does not
    /// fit the law, a tag without a condition.
    pub fn new(
        space: &DgSpace<D>,
        law: L,
        sensor: S,
        scheme: ViscousScheme,
        bcs: BoundaryConditions<D, NV>,
    ) -> Result<Self, DgError> {
        sensor.validate()?;
        // Its residual and corner tables read face states at volume nodes.
        space.require_face_nodes("artificial viscosity")?;
        let inner = ParabolicOperator::new(space, ConservedDiffusion(law.clone()), scheme, bcs)?;
        let (n, nn, ne) = (space.operators().n(), space.nodes_per_element(), space.n_elements());
        let w = space.operators().weights();
        let mut volume = vec![0.0; ne];
        for (e, vol) in volume.iter_mut().enumerate() {
            for_each_tensor_node::<D>(n, |m, idx| {
                let weight: f64 = idx.iter().take(D).map(|&k| w[k]).product();
                *vol += weight / space.inv_jacobian[e * nn + m];
            });
        }
        let size = volume.iter().map(|v| v.powf(1.0 / D as f64)).collect();
        // Face nodes are a tensor grid in D - 1 directions.
        let face_weight =
            (0..space.nodes_per_face()).map(|k| (0..D - 1).map(|d| w[(k / n.pow(d as u32)) % n]).product()).collect();
        let corner_of = |node: usize| -> Option<u32> {
            let (e, mut local) = (node / nn, node % nn);
            let mut c = 0;
            for d in 0..D {
                let k = local % n;
                local /= n;
                if k == n - 1 {
                    c |= 1 << d;
                } else if k != 0 {
                    return None;
                }
            }
            Some((e * (1 << D) + c) as u32)
        };
        let fl = space.nodes_per_face();
        let mut links = Vec::new();
        for i in 0..space.n_interior_faces() {
            let (left, right) = (&space.face_nodes[2 * i * fl..], &space.face_nodes[(2 * i + 1) * fl..]);
            for k in 0..fl {
                if let (Some(a), Some(b)) = (corner_of(left[k] as usize), corner_of(right[k] as usize)) {
                    links.push([a, b]);
                }
            }
        }
        let field = Field {
            element: vec![ElementViscosity::default(); ne],
            residual: if sensor.uses_residual() { vec![[0.0; NV]; ne] } else { Vec::new() },
            corner: vec![0.0; ne << D],
            node: vec![0.0; space.n_nodes()],
        };
        let mut inner = inner;
        // Full length from the start: `apply` swaps it with the field's nodes.
        *inner.node_scale_mut() = vec![0.0; space.n_nodes()];
        Ok(Self {
            law,
            sensor,
            inner,
            size,
            volume,
            face_weight,
            links,
            field: Mutex::new(field),
            active: false,
            frequency: PrePassFrequency::EveryStage,
            kept_for: 0,
            kept_active: false,
        })
    }

    /// The viscosity evaluated before every stage (the default,
    /// [`PrePassFrequency::EveryStage`]) or once per time step, at its start
    /// state, and kept for the step's own right-hand sides
    /// ([`PrePassFrequency::EveryStep`], through
    /// [`SpatialOperator::begin_step`]; every other evaluation, and
    /// [`SpatialOperator::max_dt`], evaluates afresh).
    pub fn with_pre_pass_frequency(mut self, frequency: PrePassFrequency) -> Self {
        self.frequency = frequency;
        self
    }

    /// The sensor pass into the inner operator's node scale; whether any
    /// element has viscosity.
    fn refresh(&mut self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64) -> Result<bool, DgError> {
        // The buffers leave the lock while `evaluate` borrows `self` (moving
        // and swapping the vectors allocates nothing).
        let mut field = std::mem::take(self.field.get_mut().unwrap_or_else(PoisonError::into_inner));
        let result = self.evaluate(space, u, t, &mut field);
        if let Ok(true) = result {
            std::mem::swap(self.inner.node_scale_mut(), &mut field.node);
        }
        *self.field.get_mut().unwrap_or_else(PoisonError::into_inner) = field;
        result
    }

    /// The sensor.
    pub fn sensor(&self) -> &S {
        &self.sensor
    }

    /// $h_e$ (m) of every element.
    pub fn element_sizes(&self) -> &[f64] {
        &self.size
    }

    /// The sensor and the viscosity of the state `u` at time `t` (for VTK
    /// output and reports; allocates).
    pub fn fields(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64) -> Result<ViscosityFields, DgError> {
        self.inner.check(space, u.len())?;
        let mut field = self.field.lock().unwrap_or_else(PoisonError::into_inner);
        self.evaluate(space, u, t, &mut field)?;
        let nn = space.nodes_per_element();
        Ok(ViscosityFields {
            sensor: field.element.iter().flat_map(|v| std::iter::repeat_n(v.sensor, nn)).collect(),
            viscosity: field.node.clone(),
            element_viscosity: field.element.iter().map(|v| v.viscosity).collect(),
        })
    }

    /// The viscosity of `u` into `field`; whether any element has some.
    fn evaluate(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, field: &mut Field<NV>) -> Result<bool, DgError> {
        let Field { element, residual, corner, node } = field;
        let nn = space.nodes_per_element();
        if element.len() != self.size.len() || node.len() != u.len() {
            // Only after a panic inside an earlier evaluation left the buffers out.
            return Err(DgError::SizeMismatch { what: "viscosity buffers", expected: u.len(), got: node.len() });
        }
        let (law, sensor, size, ops) = (&self.law, &self.sensor, &self.size[..], space.operators());
        if !residual.is_empty() {
            interface_residual(law, space, u, &self.face_weight, &self.volume, residual)
                .map_err(|(i, reason)| space.state_error(t, i / nn, i % nn, &u[i], reason))?;
            add_volume_residual(law, space, u, &self.volume, t, residual)?;
        }
        let residual = &residual[..];
        dispatch(ops.n(), Sense { law, sensor, space, u, t, size, residual, element })?;
        if element.iter().all(|v| v.viscosity == 0.0) {
            node.iter_mut().for_each(|v| *v = 0.0);
            return Ok(false);
        }
        let corners = 1 << D;
        for (c, v) in corner.chunks_mut(corners).zip(element.iter()) {
            c.iter_mut().for_each(|x| *x = v.viscosity);
        }
        // The maximum spreads one face per sweep; a vertex shared by k
        // elements needs at most k / 2 sweeps.
        loop {
            let mut changed = false;
            for &[a, b] in &self.links {
                let (a, b) = (a as usize, b as usize);
                if corner[a] < corner[b] {
                    corner[a] = corner[b];
                    changed = true;
                } else if corner[b] < corner[a] {
                    corner[b] = corner[a];
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let (n, xi, corner) = (ops.n(), &ops.nodes, &*corner);
        for_each_chunk(space.effective_parallelism(), node, nn, |e, out| {
            let ce = &corner[e * corners..(e + 1) * corners];
            for_each_tensor_node::<D>(n, |m, idx| {
                // Nested linear interpolation, one direction at a time: exact
                // where the corners are equal and never outside their range.
                let mut v = [0.0; 8];
                v[..corners].copy_from_slice(ce);
                for d in 0..D {
                    let w = 0.5 * (1.0 + xi[idx[d]]);
                    let step = 1 << d;
                    for c in (0..corners).step_by(2 * step) {
                        v[c] += w * (v[c + step] - v[c]);
                    }
                }
                out[m] = v[0];
            });
            Ok(())
        })?;
        Ok(true)
    }
}

impl<const D: usize, const NV: usize, L: ConservationLaw<D, NV>, S: ViscositySensor<D, NV, L>> SpatialOperator<D, NV>
    for ArtificialViscosity<D, NV, L, S>
{
    /// The sensor, the continuous viscosity, then the second-order operator
    /// with it (nothing where every element's viscosity is zero). Errors
    /// name the time, element, node and state.
    fn apply(
        &mut self,
        space: &DgSpace<D>,
        u: &[[f64; NV]],
        t: f64,
        du: &mut [[f64; NV]],
        mode: Accumulate,
    ) -> Result<(), DgError> {
        self.inner.check(space, u.len())?;
        space.check_len("du", du.len())?;
        self.active = false;
        let viscous = if self.kept_for > 0 {
            self.kept_for -= 1;
            self.kept_active
        } else {
            self.refresh(space, u, t)?
        };
        if !viscous {
            if mode == Accumulate::Overwrite {
                du.iter_mut().for_each(|d| *d = [0.0; NV]);
            }
            return Ok(());
        }
        self.inner.apply(space, u, t, du, mode)?;
        self.active = true;
        Ok(())
    }

    /// With [`PrePassFrequency::EveryStep`], evaluates the viscosity of `u`
    /// and keeps it for the next `evaluations` right-hand sides; a failure
    /// keeps nothing. Nothing with [`PrePassFrequency::EveryStage`].
    fn begin_step(&mut self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, evaluations: usize) -> Result<(), DgError> {
        self.inner.check(space, u.len())?;
        self.kept_for = 0;
        if self.frequency == PrePassFrequency::EveryStep {
            self.kept_active = self.refresh(space, u, t)?;
            self.kept_for = evaluations;
        }
        Ok(())
    }

    /// The diffusive limit of [`DgSpace::diffusive_dt`] with the nodal
    /// viscosity of `u` and the second-order operator's Courant number;
    /// infinite where there is none.
    fn max_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64) -> Result<f64, DgError> {
        check_cfl(cfl)?;
        self.inner.check(space, u.len())?;
        let mut field = self.field.lock().unwrap_or_else(PoisonError::into_inner);
        if !self.evaluate(space, u, t, &mut field)? {
            return Ok(f64::INFINITY);
        }
        let c = self.inner.cfl_for(space, cfl);
        space.diffusive_dt_range(u, t, 0..u.len(), c, |i| Ok(field.node[i]))
    }

    /// The same limit with the maximum over each element's nodes.
    fn element_dt(&self, space: &DgSpace<D>, u: &[[f64; NV]], t: f64, cfl: f64, dt: &mut [f64]) -> Result<(), DgError> {
        check_cfl(cfl)?;
        self.inner.check(space, u.len())?;
        space.check_elements("dt", dt.len())?;
        let mut field = self.field.lock().unwrap_or_else(PoisonError::into_inner);
        let active = self.evaluate(space, u, t, &mut field)?;
        let (nn, c) = (space.nodes_per_element(), self.inner.cfl_for(space, cfl));
        for (e, out) in dt.iter_mut().enumerate() {
            let lo = e * nn;
            *out = if active {
                space.diffusive_dt_range(u, t, lo..lo + nn, c, |i| Ok(field.node[i]))?
            } else {
                f64::INFINITY
            };
        }
        Ok(())
    }

    /// The inner operator's boundary fluxes, or none when the last
    /// evaluation had no viscosity.
    fn add_boundary_flux(&self, space: &DgSpace<D>, out: &mut [[f64; NV]]) -> Result<(), DgError> {
        if self.active { self.inner.add_boundary_flux(space, out) } else { space.check_boundary_len(out.len()) }
    }
}
