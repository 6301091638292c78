//! The particle-impact simulation of the aerosol-deposition chain (stage 3,
//! `../shared/reference/ad-process.md`) and the critical-velocity search.
//!
//! **Set-up** ([`ImpactSetup`]): a sphere of diameter $d$ (material 0, the
//! particle) at speed $v$ and angle $\theta$ from the normal, one cell above
//! a substrate block (material 1) filling $z < 0$, in void (material 2).
//! The cell size is $h = d/n$ for $n$ cells per diameter; the particle is
//! sampled at $4^D$ points per cell.
//!
//! - **Normal impacts** run in r–z ([`ImpactGeometry::Axisymmetric`]): the
//!   box is $[0, W d] \times [-H d, 1.5 d + h]$ (whole cells) with a reflecting
//!   axis and absorbing faces elsewhere (outer radius, bottom, top).
//! - **Oblique impacts** run in 3-D on the half space $y \ge 0$
//!   ([`ImpactGeometry::HalfSpace3d`]): the plane of incidence $y = 0$ is a
//!   symmetry plane (reflecting), the box $[-W d, W d] \times [0, W d] \times
//!   [-H d, \dots]$, the velocity $v(\sin\theta, 0, -\cos\theta)$.
//!
//! $W$ ([`ImpactSetup::substrate_half_width`]) and $H$
//! ([`ImpactSetup::substrate_depth`]) are in diameters. The outer faces are
//! [`super::BoxBoundary::Absorbing`] (impedance tractions, Lysmer &
//! Kuhlemeyer 1969), so the waves the impact sends into the substrate leave
//! as they would into a half space; zero-gradient faces
//! ([`super::BoxBoundary::Transmitting`]) let the substrate drift under the
//! particle for the whole 25 ns. The study doubles $W$ and $H$ to show how
//! much the outcome still moves.
//!
//! **Measures** (every [`ImpactSetup::sample_interval`], `measure.rs`):
//! with $m_c$ the particle mass in cell $c$ and $u_c$ the cell velocity,
//!
//! - the particle's mean velocity $\bar u = \sum_c m_c u_c / \sum_c m_c$,
//!   normal $v_n = -\bar u_z$ (towards the substrate) and tangential
//!   $v_t = \bar u_x$;
//! - the contact: a column (cells sharing the in-plane indices) is in
//!   contact where a cell holds particle (fraction ≥ 0.05) and, in it or in
//!   the cell below, substrate (fraction ≥ 0.05); the contact area is the
//!   sum of those columns' cross-sections (the whole plane: $2\pi$ per
//!   radian in r–z, twice the half space in 3-D), the contact radius
//!   $\sqrt{A/\pi}$;
//! - the crater depth: the largest depth below $z = 0$ of the substrate's
//!   top in any column (the highest cell at least half substrate, plus the
//!   substrate fraction of the cell above it);
//! - the largest cell pressure (over every step);
//! - the interface temperature rise: the largest $T_k - T_k(\rho_{0k}, 0)$
//!   of particle and substrate in contact cells and the cells below them,
//!   from the EOS; for an EOS without temperature (JH-2), $e_k / c_{p,k}$,
//!   which includes the (recoverable) elastic energy;
//! - the intact fraction: the particle mass with damage below 1 over the
//!   particle mass (the remap mixes damage mass-weighted, so a fragment mixed
//!   with intact material counts as intact);
//! - splat diameter $2\max_j\sqrt{A_j/\pi}$, with $A_j$ the particle's
//!   area in layer $j$ (fractions times cross-sections), and splat height,
//!   the largest column sum of particle fraction times $h$.
//!
//! **Outcome** at the end ([`ImpactOutcome`], thresholds in
//! [`ImpactSetup`]): *fractures* when the intact fraction is below
//! [`FRACTURED_INTACT_FRACTION`]; else *rebounds* when the particle moves away
//! from the substrate faster than the stationary speed (or has left contact
//! doing so, or has left the grid); else *deposits* when its speed has stayed
//! below the stationary speed in contact for at least
//! [`ImpactSetup::stationary_time`] (5 ns) up to the end; else *unsettled*. A
//! run stops early once the particle has been out of contact and moving away
//! for 1 ns, or once half its mass has left the grid (a rebound nothing can
//! undo).
//!
//! **Critical velocity** ([`critical_velocity`]): the lowest velocity whose
//! outcome is *deposits*, found by a sweep (100 to 500 m/s in steps of 50 by
//! default, the impacts in parallel on the rayon pool) and bisection between
//! the last velocity that does not deposit and the first that does, to 10 m/s.
//! `docs/theory/impact.md` has the definitions and the resolution study.

mod critical_velocity;
mod measure;
mod run;

pub use critical_velocity::{CriticalVelocity, CriticalVelocitySearch, CvOutcome, critical_velocity};
pub use measure::ImpactSample;
pub use run::{ImpactOptions, ImpactResult, ImpactSummary};

use super::{BoxBoundaries, BoxBoundary, Geometry, Hydro, HydroError, HydroGrid, HydroParams, Phase};
use crate::materials::{EquationOfState, Material, StrengthModel};

/// The particle's index in the material list.
pub const PARTICLE: usize = 0;
/// The substrate's index in the material list.
pub const SUBSTRATE: usize = 1;
/// The void's index in the material list.
pub const VOID: usize = 2;
/// Intact fraction below which the outcome is [`ImpactOutcome::Fractures`].
pub const FRACTURED_INTACT_FRACTION: f64 = 0.01;

/// Where the particle ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ImpactOutcome {
    /// Stationary in contact for the stationary time at the end, partially intact.
    Deposits,
    /// Moving away from the substrate at the end.
    Rebounds,
    /// Fragmented: intact fraction below [`FRACTURED_INTACT_FRACTION`].
    Fractures,
    /// Neither stationary nor moving away at the end.
    Unsettled,
}

impl ImpactOutcome {
    /// The name used in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Deposits => "deposits",
            Self::Rebounds => "rebounds",
            Self::Fractures => "fractures",
            Self::Unsettled => "unsettled",
        }
    }
}

impl std::fmt::Display for ImpactOutcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The grid of an impact.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ImpactGeometry {
    /// r–z, normal impacts only.
    Axisymmetric,
    /// 3-D on the half space $y \ge 0$ (the plane of incidence a symmetry plane).
    HalfSpace3d,
}

/// A particle or substrate material with its tensile (spall) limit.
#[derive(Clone, Debug, PartialEq)]
pub struct ImpactMaterial {
    /// The card's name (see [`crate::materials::cards::CARD_NAMES`]) or the user's.
    pub name: String,
    /// The material (it must have strength).
    pub material: Material,
    /// Tensile limit (Pa) where void is inserted, beyond the strength
    /// model's own (JH-2's $-T(1-D)$, Johnson–Cook's 0 once fully damaged);
    /// `None` for the model's own only.
    pub tensile_limit: Option<f64>,
}

impl ImpactMaterial {
    /// The card `name` ([`crate::materials::cards::card`]) with the
    /// model's own tensile limit.
    pub fn card(name: &str) -> Result<Self, HydroError> {
        let card = crate::materials::cards::card(name)
            .map_err(|e| HydroError::Unsupported { what: format!("impact material: {e}") })?;
        Ok(Self { name: name.into(), material: card.into(), tensile_limit: None })
    }
}

/// One impact: materials, particle, grid and thresholds. Build with
/// [`ImpactSetup::new`] (the defaults below), change fields, then
/// [`ImpactSetup::run`].
#[derive(Clone, Debug, PartialEq)]
pub struct ImpactSetup {
    /// The particle.
    pub particle: ImpactMaterial,
    /// The substrate.
    pub substrate: ImpactMaterial,
    /// Particle diameter (m), in (0, 1 mm].
    pub diameter: f64,
    /// Impact speed (m/s), in (0, 5000].
    pub velocity: f64,
    /// Angle from the substrate normal (degrees), in [0, 60]; non-zero needs
    /// [`ImpactGeometry::HalfSpace3d`].
    pub angle_degrees: f64,
    /// The grid.
    pub geometry: ImpactGeometry,
    /// Cells per particle diameter, in [4, 400] in r–z and [4, 100] in 3-D (default 20).
    pub cells_per_diameter: usize,
    /// Substrate half-width $W$ (diameters, in [1, 20]; default 1.5).
    pub substrate_half_width: f64,
    /// Substrate depth $H$ (diameters, in [0.5, 20]; default 1.5).
    pub substrate_depth: f64,
    /// Simulated time (s), > 0 (default 25 ns).
    pub end_time: f64,
    /// Time between samples (s), > 0 (default 0.1 ns).
    pub sample_interval: f64,
    /// Stationary speed as a fraction of the impact speed, in (0, 1) (default 0.02).
    pub stationary_fraction: f64,
    /// How long the particle must stay stationary to deposit (s), ≥ 0 (default
    /// 5 ns); a run shorter than this cannot deposit (the critical-velocity
    /// search refuses such a set-up).
    pub stationary_time: f64,
    /// Hydrocode parameters (default: [`HydroParams::default`]).
    pub params: HydroParams,
}

impl ImpactSetup {
    /// A normal impact (r–z) of a `diameter` particle at `velocity` with the defaults.
    pub fn new(particle: ImpactMaterial, substrate: ImpactMaterial, diameter: f64, velocity: f64) -> Self {
        Self {
            particle,
            substrate,
            diameter,
            velocity,
            angle_degrees: 0.0,
            geometry: ImpactGeometry::Axisymmetric,
            cells_per_diameter: 20,
            substrate_half_width: 1.5,
            substrate_depth: 1.5,
            end_time: 25e-9,
            sample_interval: 0.1e-9,
            stationary_fraction: 0.02,
            stationary_time: 5e-9,
            params: HydroParams::default(),
        }
    }

    /// The same impact at `angle_degrees` from the normal, in 3-D.
    pub fn oblique(mut self, angle_degrees: f64) -> Self {
        self.angle_degrees = angle_degrees;
        self.geometry = ImpactGeometry::HalfSpace3d;
        self
    }

    /// Checks every field, naming the first out of range.
    pub fn validate(&self) -> Result<(), HydroError> {
        let check = |name: &'static str, v: f64, ok: bool, range: &'static str| {
            if ok && v.is_finite() { Ok(()) } else { Err(HydroError::invalid(name, v, range)) }
        };
        check("impact diameter (m)", self.diameter, self.diameter > 0.0 && self.diameter <= 1e-3, "(0, 1e-3]")?;
        check("impact velocity (m/s)", self.velocity, self.velocity > 0.0 && self.velocity <= 5000.0, "(0, 5000]")?;
        let a = self.angle_degrees;
        check("impact angle (degrees)", a, (0.0..=60.0).contains(&a), "[0, 60]")?;
        if a != 0.0 && self.geometry == ImpactGeometry::Axisymmetric {
            return Err(HydroError::invalid(
                "impact angle (degrees)",
                a,
                "0 in r–z (oblique impacts need HalfSpace3d)",
            ));
        }
        let n = self.cells_per_diameter;
        if self.geometry == ImpactGeometry::HalfSpace3d {
            check("cells per diameter", n as f64, (4..=100).contains(&n), "[4, 100] in 3-D")?;
        } else {
            check("cells per diameter", n as f64, (4..=400).contains(&n), "[4, 400]")?;
        }
        let w = self.substrate_half_width;
        check("substrate half-width (diameters)", w, (1.0..=20.0).contains(&w), "[1, 20]")?;
        let dpt = self.substrate_depth;
        check("substrate depth (diameters)", dpt, (0.5..=20.0).contains(&dpt), "[0.5, 20]")?;
        check("impact end time (s)", self.end_time, self.end_time > 0.0, "> 0")?;
        let s = self.sample_interval;
        check("impact sample interval (s)", s, s > 0.0 && s <= self.end_time, "(0, end time]")?;
        let f = self.stationary_fraction;
        check("stationary fraction", f, f > 0.0 && f < 1.0, "(0, 1)")?;
        let st = self.stationary_time;
        check("stationary time (s)", st, st >= 0.0, ">= 0")?;
        for (what, m) in [("particle", &self.particle), ("substrate", &self.substrate)] {
            let g = m.material.strength.shear_modulus();
            if !(g > 0.0 && g.is_finite()) {
                return Err(HydroError::Unsupported {
                    what: format!("impact {what} `{}`: the impact needs a material with strength", m.name),
                });
            }
            if let Some(l) = m.tensile_limit {
                let name =
                    if what == "particle" { "particle tensile limit (Pa)" } else { "substrate tensile limit (Pa)" };
                check(name, l, l >= 0.0, ">= 0 and finite")?;
            }
        }
        self.params.validate()
    }

    /// Stationary speed (m/s).
    pub fn stationary_speed(&self) -> f64 {
        self.stationary_fraction * self.velocity
    }

    /// Cell size (m).
    pub fn cell_size(&self) -> f64 {
        self.diameter / self.cells_per_diameter as f64
    }

    /// The box: lower and upper corners along (in-plane…, z), cells per axis.
    fn extent<const D: usize>(&self) -> ([f64; D], [f64; D], [usize; D]) {
        let h = self.cell_size();
        let n = self.cells_per_diameter as f64;
        let nw = (self.substrate_half_width * n).ceil() as usize;
        let nd = (self.substrate_depth * n).ceil() as usize;
        // Above the surface: the one-cell gap, the particle and half a diameter.
        let nu = (n + 1.0 + 0.5 * n).ceil() as usize;
        let mut lo = [0.0; D];
        let mut hi = [0.0; D];
        let mut cells = [0; D];
        for d in 0..D - 1 {
            let both = D == 3 && d == 0;
            lo[d] = if both { -(nw as f64) * h } else { 0.0 };
            hi[d] = nw as f64 * h;
            cells[d] = if both { 2 * nw } else { nw };
        }
        lo[D - 1] = -(nd as f64) * h;
        hi[D - 1] = nu as f64 * h;
        cells[D - 1] = nd + nu;
        (lo, hi, cells)
    }

    /// The initial run on a grid of `D` = 2 (r–z) or 3 (half space) dimensions.
    pub fn build<const D: usize>(&self) -> Result<Hydro<D>, HydroError> {
        self.validate()?;
        let (geometry, ok) = match self.geometry {
            ImpactGeometry::Axisymmetric => (Geometry::Axisymmetric, D == 2),
            ImpactGeometry::HalfSpace3d => (Geometry::Planar, D == 3),
        };
        if !ok {
            return Err(HydroError::SizeMismatch {
                what: "impact grid dimension",
                expected: if self.geometry == ImpactGeometry::Axisymmetric { 2 } else { 3 },
                got: D,
            });
        }
        let (lo, hi, cells) = self.extent::<D>();
        let grid = HydroGrid::<D>::new(lo, hi, cells, geometry)?;
        let mut boundaries = BoxBoundaries::all(BoxBoundary::Absorbing);
        // The axis (r–z) or the plane of incidence (3-D).
        let sym = if D == 2 { 0 } else { 1 };
        boundaries.faces[sym][0] = BoxBoundary::Reflecting;
        let phases = vec![
            Phase::material(self.particle.material.clone()),
            Phase::material(self.substrate.material.clone()),
            Phase::Void,
        ];
        let mut hydro = Hydro::new(grid, phases, boundaries, self.params)?;
        for (k, m) in [(PARTICLE, &self.particle), (SUBSTRATE, &self.substrate)] {
            if let Some(l) = m.tensile_limit {
                hydro.set_tensile_limit(k, l)?;
            }
        }
        let h = self.cell_size();
        let r = 0.5 * self.diameter;
        let mut centre = [0.0; D];
        centre[D - 1] = h + r;
        let inside = |x: [f64; D]| (0..D).map(|d| (x[d] - centre[d]).powi(2)).sum::<f64>() <= r * r;
        let (rho_p, rho_s) = (reference_density(&self.particle)?, reference_density(&self.substrate)?);
        hydro.fill_sampled(4, |x| {
            if inside(x) {
                (PARTICLE, rho_p, 0.0)
            } else if x[D - 1] < 0.0 {
                (SUBSTRATE, rho_s, 0.0)
            } else {
                (VOID, 0.0, 0.0)
            }
        })?;
        let theta = self.angle_degrees.to_radians();
        let mut u = [0.0; D];
        u[D - 1] = -self.velocity * theta.cos();
        if D == 3 {
            u[0] = self.velocity * theta.sin();
        }
        // The particle's nodes: those of cells holding particle and no substrate.
        let grid = hydro.grid().clone();
        let moving: Vec<bool> = (0..grid.num_nodes())
            .map(|p| {
                let (mut particle, mut substrate) = (false, false);
                for c in node_cells(&grid, p) {
                    particle |= hydro.volume_fraction(PARTICLE, c) > 0.0;
                    substrate |= hydro.volume_fraction(SUBSTRATE, c) > 0.0;
                }
                particle && !substrate
            })
            .collect();
        let (lo, _, _) = self.extent::<D>();
        hydro.set_velocity(|x| {
            let i: [usize; D] = std::array::from_fn(|d| ((x[d] - lo[d]) / h).round() as usize);
            if moving[grid.node_index(i)] { u } else { [0.0; D] }
        })?;
        Ok(hydro)
    }

    /// Runs the impact (r–z or 3-D as [`ImpactSetup::geometry`] says) with no output.
    pub fn run(&self) -> Result<ImpactResult, HydroError> {
        self.run_with(&ImpactOptions::default())
    }

    /// Runs the impact with `options` (snapshots, progress bar).
    pub fn run_with(&self, options: &ImpactOptions) -> Result<ImpactResult, HydroError> {
        match self.geometry {
            ImpactGeometry::Axisymmetric => run::run(self, self.build::<2>()?, options),
            ImpactGeometry::HalfSpace3d => run::run(self, self.build::<3>()?, options),
        }
    }
}

/// The cells around node `p`.
fn node_cells<const D: usize>(grid: &HydroGrid<D>, p: usize) -> impl Iterator<Item = usize> + '_ {
    let n = grid.node_multi(p);
    let cells = grid.cells();
    (0..1usize << D).filter_map(move |b| {
        let mut c = 0;
        for d in 0..D {
            let i = n[d] as isize - 1 + ((b >> d) & 1) as isize;
            if i < 0 || i >= cells[d] as isize {
                return None;
            }
            c += i as usize * grid.cell_stride(d);
        }
        Some(c)
    })
}

/// The reference density of a material (kg/m³).
fn reference_density(m: &ImpactMaterial) -> Result<f64, HydroError> {
    let rho = m.material.eos.reference_density();
    if rho > 0.0 && rho.is_finite() {
        Ok(rho)
    } else {
        Err(HydroError::Unsupported { what: format!("impact material `{}`: no reference density", m.name) })
    }
}
