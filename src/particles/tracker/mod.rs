//! The Lagrangian particle tracker, in 2-D and 3-D.
//!
//! A spherical particle of diameter $d$, density $\rho_p$ and specific heat
//! $c_p$ in a gas flow field obeys (one-way coupling)
//!
//! $$\dot{\mathbf x} = \mathbf v,\qquad
//! \dot{\mathbf v} = \frac{18\mu f}{\rho_p d^2}(\mathbf u - \mathbf v),\qquad
//! \dot T_p = \frac{6\,Nu\,k}{\rho_p c_p d^2}(T - T_p),$$
//!
//! with the drag law's Stokes correction factor $f(Re, M, Kn, T_p/T)$ and the
//! heat-transfer law's Nusselt number $Nu(Re, M, Kn, Pr)$ from the local gas
//! state, and the gas conductivity $k = \mu c_{p,g}/Pr$,
//! $c_{p,g} = \gamma R/(\gamma - 1)$. The temperature equation is solved only
//! when a [`ThermalModel`] is given (a scene that needs only impact velocities
//! does not pay for it); it drives the particle towards the static gas
//! temperature (the recovery temperature of a fast particle is not modelled).
//!
//! Every particle is one system of an [`AdamsBatch`](crate::ode::AdamsBatch)
//! (adaptive steps) or, with [`StepControl::Fixed`](crate::ode::StepControl::Fixed)
//! steps, of an [`AdamsFixedBatch`](crate::ode::AdamsFixedBatch) (constant
//! weights on one time grid, a block of particles at a time; fixed steps
//! ignore [`TrackerParams::max_travel`], as they always did), so runs are
//! parallel and bitwise independent of the thread count. Walls are tagged
//! [`Surface`]s (segments in 2-D, planes and polygons in 3-D); a crossing of a
//! surface from either side, located by the integrator's event search, is an
//! impact (a wall is solid from both sides, so its orientation only fixes the
//! sign convention of its coordinates). A domain box stops particles that
//! leave it, and a particle that leaves the flow field (where
//! [`FlowField::contains`] turns false, e.g. past the edge of a model jet, or
//! off a DG mesh) stops there with [`Outcome::LeftField`]: nothing flies
//! ballistically. $t_{\max}$ marks the rest as trapped. Crossings located
//! within the event time tolerance of each other count as simultaneous, and
//! the surface wins over the domain box, the box over the field edge (a
//! nozzle wall that is also the edge of the field is a wall impact).

mod batch;
mod injection;
mod statistics;
mod surfaces;
mod trajectory;

pub use injection::{at_gas_state, inject_on_segment};
pub use statistics::{OutcomeFractions, WallHistogram, histograms, outcome_fractions};
pub use surfaces::{Plane, Polygon, PolygonError, Surface, Surface3d, Wall};
pub use trajectory::{Trajectory, TrajectorySampling, trajectories_csv};

use super::drag::{
    CunninghamConstants, DragInput, DragLaw, Epstein, Henderson, LawError, Loth, SchillerNaumann, Stokes,
    StokesCunningham,
};
use super::flow_field::FlowField;
use super::heat::{CarlsonHoglund, HeatTransferLaw, RanzMarshall};
use crate::gas::mean_free_path;
use crate::ode::{AbmParams, AbmStats, BatchOutcome, BatchSystem, OdeError};
use batch::Batch;
use serde::{Deserialize, Serialize};

/// The drag law of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum DragModel {
    /// Stokes.
    Stokes,
    /// Schiller–Naumann.
    SchillerNaumann,
    /// Stokes–Cunningham.
    Cunningham(CunninghamConstants),
    /// Epstein.
    Epstein(Epstein),
    /// Henderson (1976).
    Henderson,
    /// Loth (2008).
    Loth,
}

impl std::fmt::Display for DragModel {
    /// The law's name ([`DragLaw::name`]).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DragModel::Stokes => Stokes.name(),
            DragModel::SchillerNaumann => SchillerNaumann.name(),
            DragModel::Cunningham(c) => StokesCunningham(*c).name(),
            DragModel::Epstein(e) => e.name(),
            DragModel::Henderson => Henderson.name(),
            DragModel::Loth => Loth.name(),
        })
    }
}

impl DragModel {
    /// The Stokes correction factor $f$ (errors as [`DragLaw::stokes_factor`]).
    pub fn factor(&self, s: &DragInput<f64>) -> Result<f64, LawError> {
        match self {
            DragModel::Stokes => Stokes.stokes_factor(s),
            DragModel::SchillerNaumann => SchillerNaumann.stokes_factor(s),
            DragModel::Cunningham(c) => StokesCunningham(*c).stokes_factor(s),
            DragModel::Epstein(e) => e.stokes_factor(s),
            DragModel::Henderson => Henderson.stokes_factor(s),
            DragModel::Loth => Loth.stokes_factor(s),
        }
    }
}

/// The heat-transfer law of a run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum HeatModel {
    /// Ranz–Marshall (continuum).
    RanzMarshall,
    /// Carlson–Hoglund (rarefied, compressible).
    CarlsonHoglund,
}

impl std::fmt::Display for HeatModel {
    /// The law's name ([`HeatTransferLaw::name`]).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            HeatModel::RanzMarshall => RanzMarshall.name(),
            HeatModel::CarlsonHoglund => CarlsonHoglund.name(),
        })
    }
}

impl HeatModel {
    /// The Nusselt number at Prandtl number `pr` (errors as [`HeatTransferLaw::nusselt`]).
    pub fn nusselt(&self, s: &DragInput<f64>, pr: f64) -> Result<f64, LawError> {
        match self {
            HeatModel::RanzMarshall => RanzMarshall.nusselt(s, pr),
            HeatModel::CarlsonHoglund => CarlsonHoglund.nusselt(s, pr),
        }
    }
}

/// Particle heating: the heat-transfer law, the gas Prandtl number and the
/// particle's specific heat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThermalModel {
    /// Heat-transfer law.
    pub law: HeatModel,
    /// Gas Prandtl number (0.71 for air near room temperature).
    pub prandtl: f64,
    /// Particle specific heat (J/(kg K)).
    pub specific_heat: f64,
}

/// Particle properties.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParticleProps {
    /// Diameter (m).
    pub diameter: f64,
    /// Material density (kg/m³).
    pub density: f64,
}

/// A particle's start state (SI).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParticleStart<const D: usize> {
    /// Position (m).
    #[serde(with = "serde_arrays")]
    pub position: [f64; D],
    /// Velocity (m/s).
    #[serde(with = "serde_arrays")]
    pub velocity: [f64; D],
    /// Temperature (K; used only with a [`ThermalModel`]).
    pub temperature: f64,
}

mod serde_arrays {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};
    pub fn serialize<S: Serializer, const D: usize>(a: &[f64; D], s: S) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }
    pub fn deserialize<'de, De: Deserializer<'de>, const D: usize>(d: De) -> Result<[f64; D], De::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        v.try_into().map_err(|v: Vec<f64>| serde::de::Error::invalid_length(v.len(), &"D values"))
    }
}

/// Settings of a tracking run.
///
/// The [`Default`] is Loth drag (valid from continuum to free-molecular flow
/// and up to hypersonic Mach numbers), no heating, the default
/// [`AbmParams`] (ABM4 PECE, adaptive at tolerance 1e-8), $t_{\max}$ = 1 s,
/// no domain box (both corners infinite), no trajectories and no limit on the
/// distance per step (set [`TrackerParams::max_travel`] for fields with
/// uniform regions).
#[derive(Clone, Copy, Debug)]
pub struct TrackerParams<const D: usize> {
    /// Drag law.
    pub drag: DragModel,
    /// Heating (`None`: the temperature is not tracked).
    pub thermal: Option<ThermalModel>,
    /// Integrator settings (order, mode, tolerances, stiffness guard).
    pub integrator: AbmParams,
    /// Time limit (s): particles still flying are trapped.
    pub t_max: f64,
    /// Lower corner of the domain box (m).
    pub domain_lower: [f64; D],
    /// Upper corner of the domain box (m).
    pub domain_upper: [f64; D],
    /// Trajectories to record (`None`: impact records only).
    pub trajectories: Option<TrajectorySampling>,
    /// Largest distance a particle travels in one adaptive step (m, > 0;
    /// infinite: no limit). Where the gas acceleration is exactly zero (a
    /// uniform channel, outside a field) the error estimate vanishes and the
    /// steps grow without bound, so a step can jump over a feature of the
    /// field (the turn of the flow into a nozzle) and fly through it
    /// ballistically; a fraction of the field's smallest feature (half the
    /// throat half-height for a nozzle, an element for a DG field) prevents that.
    /// The step is capped by `max_travel` over the larger of the particle's and
    /// the local gas speed; it applies to adaptive steps only (a fixed step is
    /// the caller's choice).
    pub max_travel: f64,
}

impl<const D: usize> Default for TrackerParams<D> {
    fn default() -> Self {
        Self {
            drag: DragModel::Loth,
            thermal: None,
            integrator: AbmParams::default(),
            t_max: 1.0,
            domain_lower: [f64::NEG_INFINITY; D],
            domain_upper: [f64::INFINITY; D],
            trajectories: None,
            max_travel: f64::INFINITY,
        }
    }
}

/// Errors of a tracking run (invalid input names the field).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrackerError {
    /// An invalid parameter.
    #[error("invalid tracker parameter `{field}`: {reason}")]
    InvalidParameter {
        /// The field.
        field: &'static str,
        /// Why.
        reason: String,
    },
    /// A start point outside the flow field.
    #[error("start point {index} at {position:?} m lies outside the flow field")]
    OutsideField {
        /// Particle index.
        index: usize,
        /// Position (m).
        position: Vec<f64>,
    },
    /// A start point outside the domain box.
    #[error("start point {index} at {position:?} m lies outside the domain box {lower:?} to {upper:?} m")]
    OutsideDomain {
        /// Particle index.
        index: usize,
        /// Position (m).
        position: Vec<f64>,
        /// Lower corner of the box (m).
        lower: Vec<f64>,
        /// Upper corner of the box (m).
        upper: Vec<f64>,
    },
    /// A start state that is not finite (or a non-positive temperature with heating).
    #[error("start state {index} is invalid: {reason}")]
    InvalidStart {
        /// Particle index.
        index: usize,
        /// What is wrong.
        reason: String,
    },
    /// The integrator rejected its settings.
    #[error(transparent)]
    Ode(#[from] OdeError),
}

/// One particle's impact on a surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImpactRecord {
    /// Particle index.
    pub particle: usize,
    /// Surface index.
    pub wall: usize,
    /// Surface tag.
    pub tag: String,
    /// Impact point (m).
    pub point: Vec<f64>,
    /// Position along the surface's first axis from its origin (m).
    pub position: f64,
    /// Position along the second axis (m; 0 in 2-D).
    pub position2: f64,
    /// Normal velocity towards the surface (m/s, ≥ 0).
    pub normal_velocity: f64,
    /// Tangential velocity along the first axis (m/s).
    pub tangential_velocity: f64,
    /// Tangential velocity along the second axis (m/s; 0 in 2-D).
    pub tangential_velocity2: f64,
    /// Angle between the velocity and the surface normal (degrees; 0 = head-on).
    pub angle_deg: f64,
    /// Time of impact (s).
    pub time: f64,
    /// Particle diameter (m).
    pub diameter: f64,
    /// Particle temperature at impact (K; with a [`ThermalModel`]).
    pub temperature: Option<f64>,
}

/// How a particle's flight ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Outcome {
    /// Hit surface `wall`.
    Hit {
        /// Surface index.
        wall: usize,
    },
    /// Left the domain box.
    LeftDomain,
    /// Left the flow field ([`FlowField::contains`] turned false), at the
    /// recorded position; the tracker has no gas state to go on with.
    LeftField {
        /// Time (s).
        time: f64,
        /// Position (m).
        point: Vec<f64>,
    },
    /// Still flying at the time limit.
    Trapped,
    /// The integration failed (message with time and cause).
    Failed(String),
}

/// The result of a run.
#[derive(Clone, Debug)]
pub struct TrackResult {
    /// Outcome per particle.
    pub outcomes: Vec<Outcome>,
    /// Impact records, in particle order.
    pub impacts: Vec<ImpactRecord>,
    /// Sampled trajectories (empty unless asked for).
    pub trajectories: Vec<Trajectory>,
    /// Summed integrator counters (main run).
    pub stats: AbmStats,
}

struct System<'a, const D: usize, F, S> {
    field: &'a F,
    surfaces: &'a [S],
    particle: ParticleProps,
    p: TrackerParams<D>,
}

impl<const D: usize, F: FlowField<D>, S: Surface<D>> System<'_, D, F, S> {
    fn dim(&self) -> usize {
        2 * D + usize::from(self.p.thermal.is_some())
    }
}

impl<const D: usize, F: FlowField<D>, S: Surface<D>> BatchSystem for System<'_, D, F, S> {
    fn dim(&self) -> usize {
        System::dim(self)
    }
    fn rhs(&self, _i: usize, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        dy[..D].copy_from_slice(&y[D..2 * D]);
        let x: [f64; D] = std::array::from_fn(|k| y[k]);
        let Some(g) = self.field.state(&x, t) else {
            // Outside the field: only inside a step that the field-edge event then
            // cuts at the edge (the state beyond it is never used).
            dy[D..].fill(0.0);
            return Ok(());
        };
        let d = self.particle.diameter;
        let rel: [f64; D] = std::array::from_fn(|k| g.velocity[k] - y[D + k]);
        let du = rel.iter().map(|r| r * r).sum::<f64>().sqrt();
        let gamma = self.field.gamma();
        let r = self.field.gas_constant();
        let tp = if self.p.thermal.is_some() { y[2 * D] } else { g.temperature };
        let lambda =
            mean_free_path(g.viscosity, g.pressure, r, g.temperature).map_err(|e| format!("{e} at x = {x:?}"))?;
        let input = DragInput {
            re: g.density * du * d / g.viscosity,
            mach: du / (gamma * r * g.temperature).sqrt(),
            kn: lambda / d,
            gamma,
            wall_temperature_ratio: tp / g.temperature,
        };
        let f = self.p.drag.factor(&input).map_err(|e| format!("{e} at x = {x:?}"))?;
        let k = 18.0 * g.viscosity * f / (self.particle.density * d * d);
        for j in 0..D {
            dy[D + j] = k * rel[j];
        }
        if let Some(th) = &self.p.thermal {
            let conductivity = g.viscosity * gamma * r / ((gamma - 1.0) * th.prandtl);
            let nu = th.law.nusselt(&input, th.prandtl).map_err(|e| format!("{e} at x = {x:?}"))?;
            dy[2 * D] =
                6.0 * nu * conductivity * (g.temperature - tp) / (self.particle.density * th.specific_heat * d * d);
        }
        Ok(())
    }
    fn n_events(&self) -> usize {
        self.surfaces.len() + 2 * D + 1
    }
    fn events(&self, _i: usize, t: f64, y: &[f64], g: &mut [f64]) {
        let n = self.surfaces.len();
        for (k, w) in self.surfaces.iter().enumerate() {
            g[k] = w.signed_distance(y);
        }
        let (lo, hi) = (self.p.domain_lower, self.p.domain_upper);
        for j in 0..D {
            g[n + 2 * j] = y[j] - lo[j];
            g[n + 2 * j + 1] = hi[j] - y[j];
        }
        // The field edge: an indicator, located by the event search's bracketing.
        let x: [f64; D] = std::array::from_fn(|k| y[k]);
        g[n + 2 * D] = if self.field.contains(&x, t) { 1.0 } else { -1.0 };
    }
    fn event_direction(&self, k: usize) -> i8 {
        // Surfaces count from either side; the box and the field edge only on leaving.
        if k < self.surfaces.len() { 0 } else { -1 }
    }
    fn accept_event(&self, _i: usize, k: usize, _t: f64, y: &[f64]) -> bool {
        self.surfaces.get(k).is_none_or(|w| w.covers(y))
    }
    fn max_step(&self, _i: usize, t: f64, y: &[f64]) -> f64 {
        if self.p.max_travel == f64::INFINITY {
            return f64::INFINITY;
        }
        // The particle moves at most at the larger of its own and the gas speed
        // (it relaxes towards the gas velocity within the step).
        let norm = |v: &[f64]| v.iter().map(|c| c * c).sum::<f64>().sqrt();
        let x: [f64; D] = std::array::from_fn(|k| y[k]);
        let gas = self.field.state(&x, t).map_or(0.0, |g| norm(&g.velocity));
        let speed = norm(&y[D..2 * D]).max(gas);
        if speed > 0.0 { self.p.max_travel / speed } else { f64::INFINITY }
    }
}

fn check(ok: bool, field: &'static str, reason: impl FnOnce() -> String) -> Result<(), TrackerError> {
    if ok { Ok(()) } else { Err(TrackerError::InvalidParameter { field, reason: reason() }) }
}

fn validate<const D: usize>(particle: &ParticleProps, p: &TrackerParams<D>) -> Result<(), TrackerError> {
    let pos = |v: f64| v > 0.0 && v.is_finite();
    for j in 0..D {
        check(!p.domain_lower[j].is_nan() && !p.domain_upper[j].is_nan(), "domain_lower", || {
            format!("{:?} to {:?} must not be NaN", p.domain_lower, p.domain_upper)
        })?;
    }
    check(pos(particle.diameter), "particle.diameter", || format!("{} m must be positive", particle.diameter))?;
    check(pos(particle.density), "particle.density", || format!("{} kg/m^3 must be positive", particle.density))?;
    check(pos(p.t_max), "t_max", || format!("{} s must be positive", p.t_max))?;
    check(p.max_travel > 0.0, "max_travel", || format!("{} m must be positive (infinite: no limit)", p.max_travel))?;
    for j in 0..D {
        check(p.domain_lower[j] < p.domain_upper[j], "domain_upper", || {
            format!("{:?} must exceed domain_lower {:?} in every direction", p.domain_upper, p.domain_lower)
        })?;
    }
    if let Some(th) = &p.thermal {
        check(pos(th.prandtl), "thermal.prandtl", || format!("{} must be positive", th.prandtl))?;
        check(pos(th.specific_heat), "thermal.specific_heat", || {
            format!("{} J/(kg K) must be positive", th.specific_heat)
        })?;
    }
    if let Some(s) = &p.trajectories {
        check(s.every >= 1, "trajectories.every", || "must be at least 1".into())?;
        check(pos(s.interval), "trajectories.interval", || format!("{} s must be positive", s.interval))?;
    }
    Ok(())
}

fn validate_surfaces<const D: usize, S: Surface<D>>(surfaces: &[S]) -> Result<(), TrackerError> {
    for (k, w) in surfaces.iter().enumerate() {
        let n = w.normal();
        let norm = n.iter().map(|c| c * c).sum::<f64>().sqrt();
        let finite = w.origin().iter().chain(n.iter()).all(|c| c.is_finite());
        check(finite && (norm - 1.0).abs() < 1e-9, "surfaces", || {
            format!("surface {k} (`{}`) is degenerate: zero length or area, or not finite", w.tag())
        })?;
    }
    Ok(())
}

fn validate_starts<const D: usize, F: FlowField<D>>(
    field: &F,
    starts: &[ParticleStart<D>],
    p: &TrackerParams<D>,
) -> Result<(), TrackerError> {
    for (index, s) in starts.iter().enumerate() {
        if !s.position.iter().chain(s.velocity.iter()).all(|c| c.is_finite()) {
            return Err(TrackerError::InvalidStart { index, reason: format!("{s:?} is not finite") });
        }
        if p.thermal.is_some() && !(s.temperature > 0.0 && s.temperature.is_finite()) {
            return Err(TrackerError::InvalidStart {
                index,
                reason: format!("temperature {} K must be positive with a thermal model", s.temperature),
            });
        }
        if (0..D).any(|j| !(s.position[j] >= p.domain_lower[j] && s.position[j] <= p.domain_upper[j])) {
            return Err(TrackerError::OutsideDomain {
                index,
                position: s.position.to_vec(),
                lower: p.domain_lower.to_vec(),
                upper: p.domain_upper.to_vec(),
            });
        }
        if !field.contains(&s.position, 0.0) {
            return Err(TrackerError::OutsideField { index, position: s.position.to_vec() });
        }
    }
    Ok(())
}

fn flat<const D: usize>(starts: &[ParticleStart<D>], thermal: bool) -> Vec<f64> {
    let mut y = Vec::with_capacity(starts.len() * (2 * D + 1));
    for s in starts {
        y.extend_from_slice(&s.position);
        y.extend_from_slice(&s.velocity);
        if thermal {
            y.push(s.temperature);
        }
    }
    y
}

/// Tracks particles from `starts` to their outcomes through `field`, with
/// tagged `surfaces`.
pub fn track<const D: usize, F: FlowField<D>, S: Surface<D>>(
    field: &F,
    surfaces: &[S],
    particle: ParticleProps,
    starts: &[ParticleStart<D>],
    params: TrackerParams<D>,
) -> Result<TrackResult, TrackerError> {
    validate(&particle, &params)?;
    field.validate()?;
    validate_surfaces(surfaces)?;
    validate_starts(field, starts, &params)?;
    let thermal = params.thermal.is_some();
    let sys = System { field, surfaces, particle, p: params };
    let n = sys.dim();
    let m = starts.len();
    let mut batch = Batch::new(n, params.integrator, m, flat(starts, thermal))?;
    let stats = batch.integrate(&sys, params.t_max)?;
    let mut outcomes = Vec::with_capacity(m);
    let mut impacts = Vec::new();
    for (i, o) in batch.outcome().iter().enumerate() {
        let y = &batch.y()[n * i..n * (i + 1)];
        outcomes.push(match o {
            BatchOutcome::Event { index, t } if *index < surfaces.len() => {
                impacts.push(impact(&surfaces[*index], i, *index, *t, y, particle.diameter, thermal));
                Outcome::Hit { wall: *index }
            }
            BatchOutcome::Event { index, t } if *index == surfaces.len() + 2 * D => {
                Outcome::LeftField { time: *t, point: y[..D].to_vec() }
            }
            BatchOutcome::Event { .. } => Outcome::LeftDomain,
            BatchOutcome::Reached => Outcome::Trapped,
            BatchOutcome::Failed(e) => Outcome::Failed(e.clone()),
            BatchOutcome::Pending => Outcome::Failed("not integrated".into()),
        });
    }
    let trajectories = match params.trajectories {
        Some(s) => sample(&sys, starts, s, thermal)?,
        None => Vec::new(),
    };
    Ok(TrackResult { outcomes, impacts, trajectories, stats })
}

fn impact<const D: usize, S: Surface<D>>(
    w: &S,
    particle: usize,
    wall: usize,
    time: f64,
    y: &[f64],
    diameter: f64,
    thermal: bool,
) -> ImpactRecord {
    let (nrm, [e1, e2]) = (w.normal(), w.axes());
    let v = &y[D..2 * D];
    let comp = |a: &[f64; D]| a.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
    // From either side: the normal velocity is the speed towards the surface.
    let (vn, vt, vt2) = (comp(&nrm).abs(), comp(&e1), comp(&e2));
    let [position, position2] = w.coordinates(y);
    ImpactRecord {
        particle,
        wall,
        tag: w.tag().into(),
        point: y[..D].to_vec(),
        position,
        position2,
        normal_velocity: vn,
        tangential_velocity: vt,
        tangential_velocity2: vt2,
        angle_deg: vt.hypot(vt2).atan2(vn).to_degrees(),
        time,
        diameter,
        temperature: thermal.then(|| y[2 * D]),
    }
}

fn sample<const D: usize, F: FlowField<D>, S: Surface<D>>(
    sys: &System<'_, D, F, S>,
    starts: &[ParticleStart<D>],
    s: TrajectorySampling,
    thermal: bool,
) -> Result<Vec<Trajectory>, TrackerError> {
    let n = sys.dim();
    let picked: Vec<ParticleStart<D>> = starts.iter().step_by(s.every).copied().collect();
    let y0 = flat(&picked, thermal);
    let mut out: Vec<Trajectory> = (0..picked.len())
        .map(|j| Trajectory { particle: j * s.every, times: vec![0.0], states: y0[n * j..n * (j + 1)].to_vec() })
        .collect();
    let mut batch = Batch::new(n, sys.p.integrator, picked.len(), y0)?;
    let mut t = 0.0;
    let mut active = vec![true; picked.len()];
    while t < sys.p.t_max && active.iter().any(|a| *a) {
        t = (t + s.interval).min(sys.p.t_max);
        batch.integrate(sys, t)?;
        for (j, tr) in out.iter_mut().enumerate() {
            if !active[j] {
                continue;
            }
            tr.times.push(batch.t()[j]);
            tr.states.extend_from_slice(&batch.y()[n * j..n * (j + 1)]);
            active[j] = matches!(batch.outcome()[j], BatchOutcome::Reached) && batch.t()[j] < sys.p.t_max;
        }
    }
    Ok(out)
}
