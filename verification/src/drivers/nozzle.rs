//! The boundary-condition cases of the `nozzle` study: a choked planar
//! converging–diverging nozzle run to a steady state from total pressure and
//! temperature to a back-pressure outlet (mass flux against the 1-D choked
//! value and the planar throat correction, mass balance, cost with and
//! without local time stepping), and an acoustic pulse leaving through the
//! pressure outlet (its reflected amplitude).
//!
//! **Nozzle.** Half of a planar nozzle (symmetry plane $y = 0$), wall
//! $h(x) = h^* + x^2/(2R_c)$ for $x \in [-4h^*, 3h^*]$: a throat of half-height
//! $h^* = 0.2$ mm at $x = 0$ whose wall radius of curvature is
//! $R_c = 5h^*$ (the lower limit), inlet half-height $2.6h^*$ (inlet
//! Mach 0.230), exit $1.9h^*$ (isentropic exit Mach 2.139, $p/p_0 = 0.103$).
//! Air (R = 287.05 J/(kg K), γ = 1.4), $p_0$ = 660 mbar and $T_0$ = 293 K as in
//! the AD process (`ad-process.md`), back pressure $0.1\,p_0$, just below the
//! isentropic exit pressure: the exit is supersonic in the core, and the
//! subsonic part of a boundary layer meets nearly its own pressure. The mesh maps the unit square onto the half nozzle
//! (straight-sided elements whose vertices lie on the wall, one vertex at the
//! throat: between vertices the chord lies outside the wall by at most its
//! sagitta $\Delta x^2/(8R_c)$, $6\cdot10^{-3}$, $1.6\cdot10^{-3}$ and $4\cdot10^{-4}\,h^*$
//! on 14, 28 and 56 elements along — a second-order geometry error that
//! limits the observed convergence of the mass flux); the viscous meshes
//! cluster elements toward the wall (the wall cells 0.15 of a uniform one). Inviscid runs have slip
//! walls; viscous runs an adiabatic no-slip wall (Sutherland's viscosity,
//! Pr = 0.72; throat Reynolds number $\rho^*a^*h^*/\mu^* \approx 2000$). The
//! start is the quasi-1-D isentropic solution. HLLC with Ranocha's split form,
//! BR1, SSP-RK3 pseudo-time steps.
//!
//! The reference is the 1-D choked mass flux
//! $\dot m/A^* = p_0\sqrt{\gamma/(RT_0)}\,(2/(\gamma+1))^{(\gamma+1)/(2(\gamma-1))}$
//! (`navier-stokes-and-shock-capturing.md` §3.6) and the two-dimensional
//! throat correction $C_d = 1 - (\gamma+1)/(90R^2)$, $R = R_c/h^*$, the
//! leading term of the transonic small-perturbation (Sauer/Hall-type)
//! solution for a planar throat (§3.5; rederived here: on the throat plane
//! $u'/a^* = (\eta^2 - 1/3)/(2R)$, mass flux $\approx 1 - \tfrac{\gamma+1}{2}u'^2$,
//! and $\int_0^1(\eta^2-1/3)^2 d\eta = 4/45$; the same steps give Hall's
//! axisymmetric $1 - (\gamma+1)/(96R^2)$). At $R = 5$, $C_d = 0.99893$.
//!
//! **Acoustic pulse.** 1-D Euler, $x \in [0, 0.1]$ m, a uniform stream (1000 Pa,
//! 293 K, 100 m/s, Mach 0.29) carrying a right-running Gaussian pressure
//! pulse of amplitude $10^{-3}p$ and width 5 mm (an exact simple wave:
//! isentropic, with the base stream's $u - 2c/(\gamma-1)$) from the far field at the inlet into a
//! [`PressureOutlet`] at the same pressure. After the pulse has left, the
//! extremum of $p - p_b$ in the domain (largest magnitude, with its sign)
//! over the incident amplitude is the reflection coefficient.

use super::dg_scalar::integrate_ck45;
use kinspray::dg::boundary_conditions::{FarField, NoSlipWall, PressureOutlet, SlipWall, TotalInflow};
use kinspray::dg::steady::{SteadyParams, SteadyStop, steady_state};
use kinspray::dg::{
    BoundaryConditions, DgError, DgParams, DgSpace, FluxDifferencing, HyperbolicOperator, ParabolicOperator,
    Parallelism, Semidiscretization, ViscousScheme,
};
use kinspray::equations::{Euler, NavierStokes, Primitive};
use kinspray::gas::{IdealGas, Sutherland};
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::{Hllc, Ranocha};

/// Total pressure (Pa): 660 mbar (`ad-process.md`).
pub const TOTAL_PRESSURE: f64 = 66_000.0;
/// Total temperature (K) (`ad-process.md`).
pub const TOTAL_TEMPERATURE: f64 = 293.0;
/// Throat half-height $h^*$ (m).
pub const THROAT: f64 = 2e-4;
/// Wall radius of curvature at the throat over $h^*$.
pub const CURVATURE: f64 = 5.0;
/// Back pressure over total pressure.
pub const BACK_PRESSURE_RATIO: f64 = 0.1;
const CONVERGING: f64 = 4.0;
const DIVERGING: f64 = 3.0;
/// Prandtl number of the viscous runs.
const PRANDTL: f64 = 0.72;

/// Wall half-height $h(x) = h^* + x^2/(2R_c)$ (m).
pub fn wall_height(x: f64) -> f64 {
    THROAT + x * x / (2.0 * CURVATURE * THROAT)
}

/// The 1-D choked mass flux per unit throat area (kg/(s m²)).
pub fn choked_mass_flux(gas: &IdealGas, p0: f64, t0: f64) -> f64 {
    let g = gas.gamma();
    p0 * (g / (gas.gas_constant() * t0)).sqrt() * (2.0 / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0)))
}

/// The planar throat's discharge coefficient $1 - (\gamma+1)/(90R^2)$ (see the module documentation).
pub fn planar_discharge_coefficient(gamma: f64, r: f64) -> f64 {
    1.0 - (gamma + 1.0) / (90.0 * r * r)
}

/// The isentropic Mach number of the area ratio `ratio` ≥ 1 on the subsonic
/// or supersonic branch (bisection to round-off); an error for γ ≤ 1, a
/// ratio below 1 or not finite.
pub fn area_mach(gamma: f64, ratio: f64, supersonic: bool) -> Result<f64, String> {
    if !(gamma > 1.0 && gamma.is_finite()) {
        return Err(format!("gamma = {gamma}: must exceed 1"));
    }
    if !(ratio >= 1.0 && ratio.is_finite()) {
        return Err(format!("area ratio {ratio}: must be at least 1 and finite"));
    }
    let f = |m: f64| {
        let e = (gamma + 1.0) / (2.0 * (gamma - 1.0));
        (2.0 / (gamma + 1.0) * (1.0 + 0.5 * (gamma - 1.0) * m * m)).powf(e) / m - ratio
    };
    let (mut lo, mut hi) = if supersonic { (1.0, 50.0) } else { (1e-8, 1.0) };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        // f decreases on the subsonic branch and increases on the supersonic one.
        if (f(mid) > 0.0) == supersonic {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// One nozzle run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NozzleCase {
    /// No-slip viscous wall (Navier–Stokes) or slip wall (Euler).
    pub viscous: bool,
    /// Polynomial degree.
    pub degree: usize,
    /// Elements along and across the nozzle.
    pub cells: [usize; 2],
    /// Local (element-wise) pseudo-time steps.
    pub local_time_stepping: bool,
    /// Residual drop to converge to.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: u64,
    /// Show a progress bar.
    pub progress: bool,
}

/// What a nozzle run gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NozzleRun {
    /// The case.
    pub case: NozzleCase,
    /// Elements.
    pub elements: usize,
    /// Mass flux in through the inlet per unit throat area (kg/(s m²)).
    pub mass_flux_in: f64,
    /// Mass flux out through the outlet per unit throat area.
    pub mass_flux_out: f64,
    /// The 1-D choked value.
    pub reference: f64,
    /// The 1-D value times the planar throat correction.
    pub corrected_reference: f64,
    /// Pseudo-time iterations.
    pub iterations: u64,
    /// Wall time (s).
    pub wall_time: f64,
    /// Final residual drop.
    pub final_drop: f64,
    /// Whether the drop reached the tolerance.
    pub converged: bool,
}

impl NozzleRun {
    /// $(\dot m_\text{out} - \dot m^*)/\dot m^*$ against the 1-D value.
    pub fn relative_error(&self) -> f64 {
        self.mass_flux_out / self.reference - 1.0
    }
    /// The same against the corrected (two-dimensional) value.
    pub fn corrected_error(&self) -> f64 {
        self.mass_flux_out / self.corrected_reference - 1.0
    }
    /// $(\dot m_\text{in} - \dot m_\text{out})/\dot m_\text{in}$.
    pub fn imbalance(&self) -> f64 {
        (self.mass_flux_in - self.mass_flux_out) / self.mass_flux_in
    }
    /// $C_d = \dot m_\text{out}/\dot m^*$.
    pub fn discharge_coefficient(&self) -> f64 {
        self.mass_flux_out / self.reference
    }
}

/// The half-nozzle mesh: `cells` elements, clustered toward the wall by a
/// tanh stretching of strength `cluster` (0: uniform).
pub fn nozzle_mesh(cells: [usize; 2], cluster: f64) -> Result<UnstructuredMesh<2>, String> {
    let m =
        CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], cells, [false, false]).build().map_err(|e| e.to_string())?;
    m.map_vertices(|[xi, eta]| {
        let x = THROAT * (-CONVERGING + xi * (CONVERGING + DIVERGING));
        // s(1) = 1 with ds/dη = c(1 − tanh² c)/tanh c at the wall: cells
        // there are that fraction of a uniform cell (0.15 at c = 2).
        let s = if cluster > 0.0 { (cluster * eta).tanh() / cluster.tanh() } else { eta };
        [x, s * wall_height(x)]
    })
    .map_err(|e| e.to_string())
}

/// The quasi-1-D isentropic state at `x` (subsonic upstream of the throat,
/// supersonic downstream), the velocity along the local streamline slope.
fn quasi_one_dimensional(euler: &Euler<2>, x: &[f64; 2]) -> [f64; 4] {
    // The wall is at least the throat height and γ = 1.4: always in range.
    let gas = euler.gas();
    let g = gas.gamma();
    let h = wall_height(x[0]);
    let m = area_mach(g, (h / THROAT).max(1.0), x[0] > 0.0).expect("ratio >= 1, gamma > 1");
    let t = TOTAL_TEMPERATURE / gas.total_temperature_ratio(m);
    let p = TOTAL_PRESSURE / gas.total_pressure_ratio(m);
    let rho = p / (gas.gas_constant() * t);
    let speed = m * (g * gas.gas_constant() * t).sqrt();
    let slope = x[1] / h * x[0] / (CURVATURE * THROAT);
    let norm = (1.0 + slope * slope).sqrt();
    euler.conservative(&Primitive { density: rho, velocity: [speed / norm, speed * slope / norm], pressure: p })
}

/// Runs `case` to its steady state.
pub fn run_nozzle(case: &NozzleCase) -> Result<NozzleRun, String> {
    let s = |e: DgError| e.to_string();
    let gas = IdealGas::AIR;
    let euler = Euler::<2>::new(gas);
    let mesh = nozzle_mesh(case.cells, if case.viscous { 2.0 } else { 0.0 })?;
    let space =
        DgSpace::new(&mesh, DgParams { degree: case.degree, parallelism: Parallelism::Rayon, ..Default::default() })
            .map_err(s)?;
    let inflow = TotalInflow::new(euler, TOTAL_PRESSURE, TOTAL_TEMPERATURE).map_err(s)?;
    let outlet = PressureOutlet::new(euler, BACK_PRESSURE_RATIO * TOTAL_PRESSURE, TOTAL_TEMPERATURE).map_err(s)?;
    let bcs = BoundaryConditions::new().with("x-", inflow).with("x+", outlet).with("y-", SlipWall::new(euler));
    let bcs =
        if case.viscous { bcs.with("y+", NoSlipWall::adiabatic(euler)) } else { bcs.with("y+", SlipWall::new(euler)) };
    let hyp =
        HyperbolicOperator::new(&space, euler, Hllc::default(), FluxDifferencing(Ranocha), bcs.clone()).map_err(s)?;
    let mut u = space.project(|x| quasi_one_dimensional(&euler, x));
    let elements = space.n_elements();
    let mut semi = Semidiscretization::from_operator(space.clone(), hyp);
    if case.viscous {
        let ns = NavierStokes::<2, _>::new(gas, PRANDTL, Sutherland::AIR).map_err(|e| e.to_string())?;
        semi = semi.with_operator(ParabolicOperator::new(&space, ns, ViscousScheme::Br1, bcs).map_err(s)?);
    }
    let params = SteadyParams {
        local_time_stepping: case.local_time_stepping,
        tolerance: case.tolerance,
        max_iterations: case.max_iterations,
        progress: case.progress,
        ..SteadyParams::default()
    };
    let stats = steady_state(&mut semi, &mut u, 0.0, &params).map_err(s)?;
    let fluxes = semi.boundary_fluxes(&u, 0.0).map_err(s)?;
    let reference = choked_mass_flux(&gas, TOTAL_PRESSURE, TOTAL_TEMPERATURE);
    Ok(NozzleRun {
        case: *case,
        elements,
        mass_flux_in: -fluxes.total("x-").map_err(s)?[0] / THROAT,
        mass_flux_out: fluxes.total("x+").map_err(s)?[0] / THROAT,
        reference,
        corrected_reference: reference * planar_discharge_coefficient(gas.gamma(), CURVATURE),
        iterations: stats.iterations,
        wall_time: stats.wall_time.as_secs_f64(),
        final_drop: stats.final_drop,
        converged: stats.stop == SteadyStop::Converged,
    })
}

/// The acoustic-pulse case: base pressure (Pa), temperature (K), velocity (m/s).
const PULSE_BASE: (f64, f64, f64) = (1000.0, 293.0, 100.0);
const PULSE_LENGTH: f64 = 0.1;
const PULSE_CENTRE: f64 = 0.05;
const PULSE_WIDTH: f64 = 5e-3;
const PULSE_AMPLITUDE: f64 = 1e-3;

/// The outlet conditions whose reflection the pulse measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PulseOutlet {
    /// [`PressureOutlet`] at the base pressure.
    Pressure,
    /// [`FarField`] with the base state.
    FarField,
    /// [`kinspray::dg::Extrapolation`].
    Extrapolation,
}

impl PulseOutlet {
    /// The name in the study's rows.
    pub fn name(self) -> &'static str {
        match self {
            PulseOutlet::Pressure => "pressure-outlet",
            PulseOutlet::FarField => "far-field",
            PulseOutlet::Extrapolation => "extrapolation",
        }
    }
}

/// The signed reflection coefficient (reflected over incident pressure amplitude)
/// of `outlet` for the acoustic pulse (see the module documentation) at
/// `degree` on `cells` elements.
pub fn outlet_reflection(outlet: PulseOutlet, degree: usize, cells: usize) -> Result<f64, String> {
    let s = |e: DgError| e.to_string();
    let gas = IdealGas::AIR;
    let euler = Euler::<1>::new(gas);
    let (p0, t0, u0) = PULSE_BASE;
    let rho0 = p0 / (gas.gas_constant() * t0);
    let c0 = (gas.gamma() * p0 / rho0).sqrt();
    // An exact right-running simple wave: isentropic, with the left-running
    // Riemann invariant u - 2c/(γ-1) of the base stream.
    let g = gas.gamma();
    let state = move |x: &[f64; 1]| -> [f64; 3] {
        let p = p0 * (1.0 + PULSE_AMPLITUDE * (-((x[0] - PULSE_CENTRE) / PULSE_WIDTH).powi(2)).exp());
        let rho = rho0 * (p / p0).powf(1.0 / g);
        let c = (g * p / rho).sqrt();
        euler.conservative(&Primitive { density: rho, velocity: [u0 + 2.0 * (c - c0) / (g - 1.0)], pressure: p })
    };
    let mesh = CartesianMesh::<1>::new([0.0], [PULSE_LENGTH], [cells], [false]).build().map_err(|e| e.to_string())?;
    let space =
        DgSpace::new(&mesh, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() }).map_err(s)?;
    let bcs = BoundaryConditions::new().with("x-", FarField::new(euler, rho0, [u0], p0).map_err(s)?);
    let bcs = match outlet {
        PulseOutlet::Pressure => bcs.with("x+", PressureOutlet::new(euler, p0, t0).map_err(s)?),
        PulseOutlet::FarField => bcs.with("x+", FarField::new(euler, rho0, [u0], p0).map_err(s)?),
        PulseOutlet::Extrapolation => bcs.with("x+", kinspray::dg::Extrapolation),
    };
    let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), FluxDifferencing(Ranocha), bcs).map_err(s)?;
    let u0_nodes = space.project(state);
    let mut semi = Semidiscretization::from_operator(space, hyp);
    // The incident pulse has left (its tail below e^-16 of the peak) when it
    // has travelled from the centre past the outlet by four widths.
    let t_end = (PULSE_LENGTH - PULSE_CENTRE + 4.0 * PULSE_WIDTH) / (u0 + c0);
    let dt = 0.5 * semi.max_dt(&u0_nodes, 0.0, 1.0).map_err(s)?;
    let y = integrate_ck45(&mut semi, &u0_nodes, t_end, dt).map_err(s)?;
    // The signed extremum of p − p_b: the reflected wave's amplitude with its sign.
    let reflected = y
        .chunks(3)
        .map(|c| euler.pressure(&[c[0], c[1], c[2]]) - p0)
        .fold(0.0, |a: f64, d| if d.abs() > a.abs() { d } else { a });
    Ok(reflected / (PULSE_AMPLITUDE * p0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Isentropic area–Mach values (γ = 1.4: A/A* = 1.6875 at M = 2, 1.1762
    /// at M = 0.6, the standard table) on both branches; bad input refused.
    #[test]
    fn area_mach_inverts_the_area_ratio_and_refuses_bad_input() {
        assert!((area_mach(1.4, 1.6875, true).unwrap() - 2.0).abs() < 1e-4);
        assert!((area_mach(1.4, 1.1882, false).unwrap() - 0.6).abs() < 2e-4);
        assert!((area_mach(1.4, 1.0, false).unwrap() - 1.0).abs() < 1e-6);
        for (g, r) in [(1.0, 2.0), (f64::NAN, 2.0), (1.4, 0.5), (1.4, f64::NAN), (1.4, f64::INFINITY), (1.4, -1.0)] {
            assert!(area_mach(g, r, true).is_err(), "gamma {g}, ratio {r}");
        }
    }
}
