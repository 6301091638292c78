//! Strength problems with exact or measured answers (the `impact` study and
//! the tests): the elastic–plastic piston and the Taylor anvil, with their
//! measures.

use kinspray::Error;
use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams, Phase};
use kinspray::materials::cards::MetalCard;
use kinspray::materials::{AnyStrength, ElasticPerfectlyPlastic, Material, MieGruneisen, ThermalProperties};
use kinspray::verify::ElasticPlasticPiston;

/// Piston speed (m/s) of the piston problem (`../shared/reference/physics-models.md` §6.4).
pub const PISTON_VELOCITY: f64 = 100.0;
/// Shear modulus (Pa) of the aluminium-like solid (§6.4: 0.286 Mbar).
pub const PISTON_SHEAR_MODULUS: f64 = 28.6e9;
/// Yield stress (Pa) of the aluminium-like solid (§6.4: 0.0026 Mbar).
pub const PISTON_YIELD: f64 = 0.26e9;
/// Length of the solid (m).
pub const PISTON_LENGTH: f64 = 10e-3;
/// The time the piston runs are measured at (s): the precursor at about 6.4 mm.
pub const PISTON_TIME: f64 = 1e-6;

/// The aluminium-like Mie–Grüneisen solid of §6.4: ρ0 = 2790 kg/m³,
/// c0 = 5330 m/s, s = 1.34, Γ0 = 2.0 (ExactPack `ep_piston` defaults);
/// c_v = 900 J/(kg K) and T0 = 298 K (aluminium; neither enters the
/// elastic–perfectly plastic solution).
pub fn piston_eos() -> MieGruneisen {
    MieGruneisen { name: "piston solid".into(), rho0: 2790.0, c0: 5330.0, s: 1.34, gamma0: 2.0, cv: 900.0, t0: 298.0 }
}

/// The piston solid as a hydrocode material (elastic–perfectly plastic).
pub fn piston_material() -> Material {
    Material {
        eos: piston_eos().into(),
        strength: AnyStrength::ElasticPerfectlyPlastic(ElasticPerfectlyPlastic {
            name: "piston solid".into(),
            shear_modulus: PISTON_SHEAR_MODULUS,
            yield_stress: PISTON_YIELD,
        }),
        thermal: Some(ThermalProperties { cp: 900.0, taylor_quinney: 0.9 }),
    }
}

/// The exact solution of the piston problem.
pub fn piston_exact() -> Result<ElasticPlasticPiston, Error> {
    Ok(ElasticPlasticPiston::hypoelastic(&piston_eos(), PISTON_SHEAR_MODULUS, PISTON_YIELD, PISTON_VELOCITY)?)
}

/// The piston problem in the piston's frame on the grid of `D` dimensions
/// (`n` cells along x, 2 across): the solid streams at −u_p onto a
/// reflecting wall at x = 0 and enters through a transmitting face at
/// `PISTON_LENGTH`; run to [`PISTON_TIME`].
pub fn piston<const D: usize>(n: usize, params: HydroParams) -> Result<Hydro<D>, Error> {
    let mut upper = [2.0 * PISTON_LENGTH / n as f64; D];
    upper[0] = PISTON_LENGTH;
    let mut cells = [2; D];
    cells[0] = n;
    let grid = HydroGrid::<D>::new([0.0; D], upper, cells, Geometry::Planar)?;
    let mut boundaries = BoxBoundaries::all(BoxBoundary::Reflecting);
    boundaries.faces[0][1] = BoxBoundary::Transmitting;
    let mut h = Hydro::new(grid, vec![Phase::material(piston_material())], boundaries, params)?;
    let rho0 = piston_eos().rho0;
    h.fill(|_, cell| cell[0] = CellFill::full(rho0, 0.0))?;
    h.set_velocity(|_| {
        let mut u = [0.0; D];
        u[0] = -PISTON_VELOCITY;
        u
    })?;
    h.run_to(PISTON_TIME)?;
    Ok(h)
}

/// The piston along the axis of an r–z grid: the solid (radius
/// `PISTON_LENGTH / 4`, `n / 4` cells across, reflecting axis and outer
/// wall) streams at −u_p in z onto a wall at z = 0; run to [`PISTON_TIME`].
/// With the hoop stress balancing the radial deviator, it stays uniaxial.
pub fn piston_axisymmetric(n: usize) -> Result<Hydro<2>, Error> {
    let grid = HydroGrid::<2>::new([0.0; 2], [PISTON_LENGTH / 4.0, PISTON_LENGTH], [n / 4, n], Geometry::Axisymmetric)?;
    let mut boundaries = BoxBoundaries::all(BoxBoundary::Reflecting);
    boundaries.faces[1][1] = BoxBoundary::Transmitting;
    let mut h = Hydro::new(grid, vec![Phase::material(piston_material())], boundaries, HydroParams::default())?;
    let rho0 = piston_eos().rho0;
    h.fill(|_, cell| cell[0] = CellFill::full(rho0, 0.0))?;
    h.set_velocity(|_| [0.0, -PISTON_VELOCITY])?;
    h.run_to(PISTON_TIME)?;
    Ok(h)
}

/// What a piston run shows, in the piston's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PistonMeasures {
    /// Speed of the elastic precursor relative to the solid ahead of it (m/s).
    pub precursor_speed: f64,
    /// Speed of the plastic shock relative to the solid ahead of the precursor (m/s).
    pub plastic_speed: f64,
    /// Particle velocity behind the precursor, in the solid's rest frame (m/s).
    pub elastic_velocity: f64,
    /// Normal stress $p - s_{xx}$ behind the precursor (Pa).
    pub elastic_normal_stress: f64,
    /// Pressure behind the plastic shock (Pa).
    pub plastic_pressure: f64,
    /// Deviator $s_{xx}$ behind the plastic shock (Pa).
    pub plastic_deviator: f64,
}

/// Fronts and plateaus along the first row of cells: a front is the crossing
/// of the mean of its two exact plateau levels (node velocities,
/// interpolated; the precursor searched from the undisturbed side, the
/// plastic shock from the wall); plateaus are means over the middle half of
/// each region (the plastic region from 20 % to 80 % of its extent, away
/// from the wall).
pub fn piston_measures<const D: usize>(h: &Hydro<D>, exact: &ElasticPlasticPiston) -> PistonMeasures {
    let n = h.grid().cells()[0];
    let hx = h.grid().spacing()[0];
    let t = h.time();
    let up = exact.plastic.velocity;
    // Row j = 0 of nodes and cells (strides: x first).
    let u: Vec<f64> = (0..=n).map(|i| h.velocity()[i][0] + up).collect();
    let crossing = |level: f64, from_right: bool| -> f64 {
        let range: Box<dyn Iterator<Item = usize>> = if from_right { Box::new((1..=n).rev()) } else { Box::new(1..=n) };
        for i in range {
            let (a, b) = (u[i - 1], u[i]);
            if (a - level) * (b - level) <= 0.0 && a != b {
                return (i as f64 - 1.0 + (level - a) / (b - a)) * hx;
            }
        }
        f64::NAN
    };
    let x_e = crossing(0.5 * exact.elastic.velocity, true);
    let x_p = crossing(0.5 * (exact.elastic.velocity + up), false);
    let mean = |lo: f64, hi: f64, f: &dyn Fn(usize) -> f64| -> f64 {
        let (a, b) = ((lo / hx).ceil() as usize, ((hi / hx).floor() as usize).min(n));
        if b <= a {
            return f64::NAN;
        }
        (a..b).map(f).sum::<f64>() / (b - a) as f64
    };
    let m = h.material(0);
    let (xe_mid_lo, xe_mid_hi) = (x_p + 0.25 * (x_e - x_p), x_p + 0.75 * (x_e - x_p));
    PistonMeasures {
        precursor_speed: x_e / t + up,
        plastic_speed: x_p / t + up,
        elastic_velocity: mean(xe_mid_lo, xe_mid_hi, &|i| u[i]),
        elastic_normal_stress: mean(xe_mid_lo, xe_mid_hi, &|c| h.pressure()[c] - m.stress[c][0]),
        plastic_pressure: mean(0.2 * x_p, 0.8 * x_p, &|c| h.pressure()[c]),
        plastic_deviator: mean(0.2 * x_p, 0.8 * x_p, &|c| m.stress[c][0]),
    }
}

/// Rod length $L_0$ (m) of the Johnson & Cook (1983) Taylor tests (§6.6).
pub const TAYLOR_LENGTH: f64 = 25.4e-3;
/// Rod diameter $D_0$ (m) of the Johnson & Cook (1983) Taylor tests (§6.6).
pub const TAYLOR_DIAMETER: f64 = 7.62e-3;
/// The time the Johnson & Cook rods are measured at (s): they have stopped
/// deforming by then (the length changes by less than 0.5 % after 70 µs).
pub const TAYLOR_TIME: f64 = 100e-6;

/// A Taylor test: the rod and the time it is measured at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaylorRod {
    /// Length $L_0$ (m).
    pub length: f64,
    /// Diameter $D_0$ (m).
    pub diameter: f64,
    /// Impact velocity (m/s).
    pub velocity: f64,
    /// Simulated time at which the rod is measured (s).
    pub time: f64,
}

impl TaylorRod {
    /// A rod of the Johnson & Cook (1983) tests: diameter
    /// [`TAYLOR_DIAMETER`], measured at [`TAYLOR_TIME`].
    pub fn johnson_cook(length: f64, velocity: f64) -> Self {
        Self { length, diameter: TAYLOR_DIAMETER, velocity, time: TAYLOR_TIME }
    }

    /// The 42CrMo4 rod of DynELA's code-to-code test (§6.7): 32.4 mm long,
    /// 6.4 mm across, at 287 m/s, measured at 80 µs.
    pub fn dynela() -> Self {
        Self { length: 32.4e-3, diameter: 6.4e-3, velocity: 287.0, time: 80e-6 }
    }
}

/// DynELA's results for [`TaylorRod::dynela`] (§6.7): final length (m),
/// final impact-face diameter (m), largest plastic strain.
pub const DYNELA_42CRMO4: (f64, f64, f64) = (26.52e-3, 11.15e-3, 1.78);

/// A Taylor anvil in r–z: a rod of `card` (Johnson–Cook strength without
/// damage, as the 1983 comparison; its EOS) with the size and speed of
/// `rod` onto a rigid, frictionless wall (reflecting) at z = 0, in void;
/// `cells_per_radius` cells across the rod's radius, the box 2.8 radii wide
/// and 1.05 lengths high, default parameters. Returns the run at t = 0 (see
/// [`taylor_run`]).
pub fn taylor(card: &MetalCard, rod: TaylorRod, cells_per_radius: usize) -> Result<Hydro<2>, Error> {
    let (r0, length) = (rod.diameter / 2.0, rod.length);
    let h = r0 / cells_per_radius as f64;
    let (nr, nz) = ((2.8 * cells_per_radius as f64).round() as usize, (1.05 * length / h).ceil() as usize);
    let grid = HydroGrid::<2>::new([0.0; 2], [nr as f64 * h, nz as f64 * h], [nr, nz], Geometry::Axisymmetric)?;
    let mut material = Material::from(card.clone());
    if let AnyStrength::JohnsonCook(jc) = &mut material.strength {
        jc.damage = None;
    }
    let phases = vec![Phase::material(material), Phase::Void];
    let mut hydro = Hydro::new(grid, phases, BoxBoundaries::all(BoxBoundary::Reflecting), HydroParams::default())?;
    let rho0 = card.eos.rho0;
    let inside = |x: [f64; 2]| x[0] < r0 && x[1] < length;
    hydro.fill_sampled(4, |x| if inside(x) { (0, rho0, 0.0) } else { (1, 0.0, 0.0) })?;
    let eps = 1e-9 * h;
    let v = rod.velocity;
    hydro.set_velocity(|x| if x[0] <= r0 + eps && x[1] <= length + eps { [0.0, -v] } else { [0.0; 2] })?;
    Ok(hydro)
}

/// What a Taylor run shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaylorMeasures {
    /// Final length over the initial length (rod material on the axis).
    pub lf_over_l0: f64,
    /// Final diameter of the impact face over the initial diameter.
    pub df_over_d0: f64,
    /// Largest equivalent plastic strain.
    pub max_plastic_strain: f64,
    /// Simulated time (s).
    pub time: f64,
}

/// The rod's length (the metal fraction summed up the axis column), its
/// impact-face diameter (twice the fraction summed along the bottom row)
/// and the largest plastic strain, relative to `rod`'s size.
pub fn taylor_measures(h: &Hydro<2>, rod: TaylorRod) -> TaylorMeasures {
    let [nr, nz] = h.grid().cells();
    let [hr, hz] = h.grid().spacing();
    let f = |i: usize, j: usize| h.volume_fraction(0, j * nr + i);
    let length: f64 = (0..nz).map(|j| f(0, j) * hz).sum();
    let radius: f64 = (0..nr).map(|i| f(i, 0) * hr).sum();
    let eps = h.material(0).plastic_strain.iter().copied().fold(0.0, f64::max);
    TaylorMeasures {
        lf_over_l0: length / rod.length,
        df_over_d0: 2.0 * radius / rod.diameter,
        max_plastic_strain: eps,
        time: h.time(),
    }
}

/// A Taylor anvil of `card` and `rod` on `cells_per_radius`, run to
/// `rod.time`; the measures and the relative total-energy error (the
/// void-closure energy counted).
pub fn taylor_run(
    card: &MetalCard,
    rod: TaylorRod,
    cells_per_radius: usize,
) -> Result<(TaylorMeasures, f64, Hydro<2>), Error> {
    let mut h = taylor(card, rod, cells_per_radius)?;
    h.run_to(rod.time)?;
    let (t0, t) = (h.initial_totals(), h.totals());
    let de = (t.energy() - t0.energy() + h.stats().energy_fix_withheld - h.stats().void_closure_energy) / t0.energy();
    Ok((taylor_measures(&h, rod), de, h))
}

/// The spall limit of copper (Pa): pyKO test 9's `pfrac`
/// (`../shared/reference/hydro-methods.md` §5, checked there).
pub const COPPER_SPALL: f64 = 1.9e9;

/// A symmetric spall: a 1 mm copper flyer at 400 m/s onto a 2 mm copper
/// target, void around both (1-D, `n` cells over 5 mm: void, flyer on
/// 0.5–1.5 mm, target on 1.5–3.5 mm, void), Johnson–Cook copper with the
/// tensile limit `limit` (Pa, none: no spall); run to 1 µs. The releases
/// from the flyer's back and the target's free surface meet 1 mm inside the
/// target's free surface, where it spalls.
pub fn spall(n: usize, limit: Option<f64>) -> Result<Hydro<1>, Error> {
    let grid = HydroGrid::<1>::new([0.0], [5e-3], [n], Geometry::Planar)?;
    let card = kinspray::materials::cards::ofhc_copper();
    let phases = vec![Phase::material(Material::from(card.clone())), Phase::Void];
    let mut h = Hydro::new(grid, phases, BoxBoundaries::all(BoxBoundary::Transmitting), HydroParams::default())?;
    if let Some(l) = limit {
        h.set_tensile_limit(0, l)?;
    }
    let rho0 = card.eos.rho0;
    h.fill_sampled(4, |x| if (0.5e-3..3.5e-3).contains(&x[0]) { (0, rho0, 0.0) } else { (1, 0.0, 0.0) })?;
    h.set_velocity(|x| {
        [if (0.5e-3..1.5e-3 - 1e-12).contains(&x[0]) {
            400.0
        } else if (x[0] - 1.5e-3).abs() <= 1e-12 {
            200.0
        } else {
            0.0
        }]
    })?;
    h.run_to(SPALL_TIME)?;
    Ok(h)
}

/// The time the spall runs are measured at (s).
pub const SPALL_TIME: f64 = 1e-6;

/// The void-weighted mean position (m) of the void inside the plates
/// (between the first and the last cell more than half copper, those
/// excluded), or `None` without such void.
pub fn spall_plane(h: &Hydro<1>) -> Option<f64> {
    let n = h.grid().cells()[0];
    let hx = h.grid().spacing()[0];
    let solid: Vec<usize> = (0..n).filter(|&c| h.volume_fraction(0, c) > 0.5).collect();
    let (&first, &last) = (solid.first()?, solid.last()?);
    let (mut sum, mut weight) = (0.0, 0.0);
    for c in first + 1..last {
        let f = h.volume_fraction(1, c);
        if f > 1e-6 {
            sum += f * (c as f64 + 0.5) * hx;
            weight += f;
        }
    }
    (weight > 0.0).then(|| sum / weight)
}
