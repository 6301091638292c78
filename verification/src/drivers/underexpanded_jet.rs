//! The underexpanded planar jet of the `underexpanded-jet` study: a
//! reservoir at $p_0$, $T_0$ discharging through a sonic slit of width $D$
//! into a quiescent box at the back pressure $p_b$, up to $p_0/500$, the
//! aerosol-deposition ratio (`ad-process.md`: 660 mbar into 1.33 mbar),
//! Euler.
//!
//! **Geometry.** Half of the jet (symmetry plane $y = 0$): the box
//! $[0, L_x]\times[0, L_y]$; on $x = 0$ the slit $0 \le y \le D/2$ carries the
//! reservoir's sonic state ($M = 1$, $T^* = 2T_0/(\gamma+1)$,
//! $p^* = p_0(2/(\gamma+1))^{\gamma/(\gamma-1)}$, along $x$) as a full state
//! (an ideal sonic nozzle: the exit is uniform, so $D$ is the effective
//! width), the rest of that side is a slip wall ([`Partitioned`]); the far
//! sides are characteristic far-field conditions at rest at $p_b$, $T_0$
//! (`FarField`, non-reflecting: with the fully imposed back pressure of
//! `PressureOutlet`, which reflects acoustic waves with $R = -1$, the mean
//! first-shock position at $p_0/p_b = 100$ differed by 4 % and the jet
//! oscillated as much, so the oscillation is the jet's). The box starts
//! at rest at $p_b$, $T_0$. Air, $p_0$ = 66 kPa, $T_0$ = 293 K, $D$ = 0.4 mm
//! (the nozzle study's throat).
//!
//! **Mesh.** Rectilinear and graded: square elements of `first_cell` $\cdot D$
//! on $[0, 2D]$ in both directions (a vertex on the slit's edge), then each
//! element `growth` times its neighbour out to the box's sides; a planar jet's length scale grows with the distance from
//! the slit, so a geometric mesh resolves it at a fixed fraction.
//!
//! **Scheme.** `blend-zs` (Ranocha's split form blended with the Rusanov
//! subcell FV by the Hennemann et al. indicator on $\rho p$, Rusanov
//! surface flux, Zhang–Shu limiter), SSP RK3 at the study's Courant number,
//! failed steps retried at half the step, in physical time: the jet is not
//! steady (its first shock cell moves back and forth; a local-time-stepping
//! march to a steady state did not converge, the residual stalling near its
//! start value), so the run goes to `end_time` and samples the centreline
//! at `samples` equal intervals over its second half.
//!
//! **First shock.** Along the centreline the Mach number is sampled at eight
//! points per element; the first shock is where it falls through half-way
//! from its maximum to 1 ([`first_centreline_shock`]). It is a Mach disk
//! when the flow behind it is subsonic, the reflection of the intercepting
//! shocks on the axis (a regular reflection, possible on a planar symmetry
//! plane, not on the axis of a round jet) when it is not; the row reports the
//! mean, the range and the share of samples with a Mach disk.
//!
//! **What to expect.** Ashkenas & Sherman's $x_M/D = 0.67\sqrt{p_0/p_b}$ is
//! for round jets. The disk stands roughly where the jet's momentum flux
//! per unit area $\rho u^2$ has fallen to the order of $p_b$ (a strong normal
//! shock raises the pressure by $\approx \tfrac{2}{\gamma+1}\rho u^2$). Far from the
//! exit the jet is a source of momentum $J \propto p_0 D^{k}$ spread over an
//! area $\propto x^k$, $k = 2$ round and $k = 1$ planar, so
//! $x_M/D \propto (p_0/p_b)^{1/k}$: the square root for round jets (Ashkenas
//! and Sherman's exponent) and the first power for planar ones. Calibrating the
//! prefactor on the round fit gives $x_M/D \approx (0.5\text{–}1.1)\,p_0/p_b$
//! for a planar jet, the spread from the unknown angular distribution of the
//! momentum (an estimate of this project, not a published correlation: none
//! was found for planar jets at these ratios; Jiang et al., *AIAA J.* 60
//! (2022), model the height of planar Mach disks). At $p_0/p_b = 500$ the
//! planar disk should therefore stand some 250–550 $D$ out, fifteen to thirty-five
//! times the round value of 15 $D$; the study checks the exponent on a sweep
//! of pressure ratios.

use super::shock_capturing::march_bounded;
use kinspray::dg::boundary_conditions::{FarField, SlipWall, SupersonicInflow};
use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending, ZhangShuLimiter};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, FluxDifferencing, Parallelism, Partitioned, Sampler};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::{Ranocha, Rusanov};
use serde::Serialize;
use std::time::Instant;

/// Slit width $D$ (m): twice the nozzle study's throat half-height.
pub const SLIT_WIDTH: f64 = 4e-4;
/// Ashkenas & Sherman's round-jet prefactor, $x_M/D = 0.67\sqrt{p_0/p_b}$.
pub const ASHKENAS_SHERMAN: f64 = 0.67;

/// One jet case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct JetCase {
    /// Polynomial degree.
    pub degree: usize,
    /// $p_0/p_b$.
    pub pressure_ratio: f64,
    /// Box length $L_x/D$.
    pub length: f64,
    /// Box height $L_y/D$ (the half jet).
    pub height: f64,
    /// Element size on $[0, 2D]^2$ over $D$ (1/2 or $1/2^k$, so that the slit's edge is a vertex).
    pub first_cell: f64,
    /// Size ratio of neighbouring elements beyond $2D$.
    pub growth: f64,
    /// Simulated time in units of $D/c_0$ ($c_0$ the reservoir's sound speed).
    pub end_time: f64,
    /// Centreline samples, equally spaced over the second half of the run.
    pub samples: usize,
}

/// One jet run: the study's `kind: "underexpanded-jet"` row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JetRun {
    /// Scheme name.
    pub scheme: &'static str,
    /// The case.
    pub case: JetCase,
    /// Elements.
    pub elements: [usize; 2],
    /// Ran to the end without an inadmissible state, a centreline shock in every sample.
    pub finished: bool,
    /// $x_M/D$ of the first centreline shock, the mean over the samples.
    pub mach_disk_distance: f64,
    /// Smallest and largest sampled $x_M/D$.
    pub range: [f64; 2],
    /// Share of the samples with subsonic flow behind the shock (a Mach disk,
    /// not a regular reflection on the axis).
    pub mach_disk_fraction: f64,
    /// Ashkenas & Sherman's round-jet value $0.67\sqrt{p_0/p_b}$.
    pub reference: f64,
    /// `mach_disk_distance / reference`.
    pub ratio_to_round: f64,
    /// Largest centreline Mach number ahead of the first shock over the samples.
    pub peak_mach: f64,
    /// The sampled $x_M/D$ (NaN where no shock was found).
    pub history: Vec<f64>,
    /// Minimum nodal density over every step (kg/m³).
    pub min_density: f64,
    /// Minimum nodal pressure over every step (Pa).
    pub min_pressure: f64,
    /// Time steps.
    pub steps: usize,
    /// Steps retried at half the step.
    pub retries: usize,
    /// Wall time (s).
    pub wall_time: f64,
    /// Why the run stopped early.
    pub failure: Option<String>,
    /// Centreline $(x/D, M)$ at the end (not in the JSON).
    #[serde(skip)]
    pub centreline: Vec<(f64, f64)>,
}

/// Vertex coordinates from 0: cells of `first` up to `uniform`, then each
/// `growth` times the last, the final cell ending exactly at `length` (merged into its
/// neighbour when it would be under half of it).
pub fn graded_coordinates(first: f64, uniform: f64, growth: f64, length: f64) -> Result<Vec<f64>, String> {
    let positive = |name: &str, v: f64| {
        if v.is_finite() && v > 0.0 { Ok(()) } else { Err(format!("{name} = {v} must be positive and finite")) }
    };
    positive("first cell", first)?;
    positive("length", length)?;
    if !(uniform.is_finite() && uniform >= 0.0) {
        return Err(format!("uniform part = {uniform} must be non-negative and finite"));
    }
    if !(growth.is_finite() && (1.0..=4.0).contains(&growth)) {
        return Err(format!("growth = {growth} must be in [1, 4]"));
    }
    // Cells in the uniform part plus a geometric series to the length: refuse meshes past a million.
    let graded = if growth > 1.0 { (1.0 + (growth - 1.0) * length / first).ln() / growth.ln() } else { length / first };
    if uniform.min(length) / first + graded > 1e6 {
        return Err(format!("first cell {first} over length {length} at growth {growth}: more than 1e6 cells"));
    }
    let mut x = vec![0.0];
    let mut h = first;
    while *x.last().expect("non-empty") < length - 1e-9 * length {
        let last = *x.last().expect("non-empty");
        if last >= uniform - 1e-9 * first {
            h *= growth;
        }
        x.push(last + h);
    }
    let n = x.len();
    if n > 2 && length - x[n - 2] < 0.5 * (x[n - 2] - x[n - 3]) {
        x.remove(n - 2);
    }
    *x.last_mut().expect("non-empty") = length;
    Ok(x)
}

/// The jet's graded mesh (metres) and its elements along $x$ and $y$.
pub fn jet_mesh(case: &JetCase) -> Result<(UnstructuredMesh<2>, [usize; 2]), String> {
    let first = SLIT_WIDTH * case.first_cell;
    let cells_per_half_slit = 0.5 / case.first_cell;
    if !(cells_per_half_slit >= 1.0 && (cells_per_half_slit - cells_per_half_slit.round()).abs() < 1e-9) {
        return Err(format!("first cell {} D must divide the half slit D/2 (1/2, 1/4, ...)", case.first_cell));
    }
    for (name, v) in [("length", case.length), ("height", case.height)] {
        if !(v.is_finite() && v > 2.0) {
            return Err(format!("box {name} {v} D must be finite and above the uniform part, 2 D"));
        }
    }
    let xs = graded_coordinates(first, 2.0 * SLIT_WIDTH, case.growth, case.length * SLIT_WIDTH)?;
    let ys = graded_coordinates(first, 2.0 * SLIT_WIDTH, case.growth, case.height * SLIT_WIDTH)?;
    let (nx, ny) = (xs.len() - 1, ys.len() - 1);
    let m =
        CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [nx, ny], [false, false]).build().map_err(|e| e.to_string())?;
    let m = m
        .map_vertices(|[a, b]| [xs[(a * nx as f64).round() as usize], ys[(b * ny as f64).round() as usize]])
        .map_err(|e| e.to_string())?;
    Ok((m, [nx, ny]))
}

/// The first shock on a centreline profile of $(x/D, M)$: where $M$ falls
/// through half-way from its peak to 1 after the peak (linearly
/// interpolated), with the peak and the smallest $M$ behind the shock (up to
/// the next rise); `None` without a fall.
pub fn first_centreline_shock(line: &[(f64, f64)]) -> Option<(f64, f64, f64)> {
    let (peak_at, peak) = line.iter().enumerate().fold((0, 0.0), |a, (i, p)| if p.1 > a.1 { (i, p.1) } else { a });
    let level = 0.5 * (peak + 1.0);
    let k = peak_at + line[peak_at..].windows(2).position(|w| w[1].1 < level)?;
    let (a, b) = (line[k], line[k + 1]);
    let x = a.0 + (b.0 - a.0) * (a.1 - level) / (a.1 - b.1);
    let mut behind = f64::INFINITY;
    for p in &line[k + 1..] {
        if p.1 > behind + 0.05 {
            break;
        }
        behind = behind.min(p.1);
    }
    Some((x, peak, behind))
}

/// Runs `case`.
pub fn run_jet(case: &JetCase) -> JetRun {
    let mut run = JetRun {
        scheme: "blend-zs",
        case: *case,
        elements: [0, 0],
        finished: false,
        mach_disk_distance: f64::NAN,
        range: [f64::NAN; 2],
        mach_disk_fraction: f64::NAN,
        reference: ASHKENAS_SHERMAN * case.pressure_ratio.sqrt(),
        ratio_to_round: f64::NAN,
        peak_mach: f64::NEG_INFINITY,
        history: Vec::new(),
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        steps: 0,
        retries: 0,
        wall_time: 0.0,
        failure: None,
        centreline: Vec::new(),
    };
    let start = Instant::now();
    if let Err(e) = integrate(&mut run) {
        run.failure = Some(e);
    }
    run.wall_time = start.elapsed().as_secs_f64();
    run
}

fn integrate(run: &mut JetRun) -> Result<(), String> {
    let s = |e: kinspray::dg::DgError| e.to_string();
    let case = run.case;
    if !(case.pressure_ratio.is_finite() && case.pressure_ratio > 1.9) {
        return Err(format!("pressure ratio {} must exceed the critical 1.893 (a choked slit)", case.pressure_ratio));
    }
    if !(case.end_time.is_finite() && case.end_time > 0.0) || case.samples == 0 || case.degree == 0 {
        return Err(format!(
            "end time {} D/c0 must be positive and finite, samples {} at least 1, degree {} at least 1",
            case.end_time, case.samples, case.degree
        ));
    }
    let gas = IdealGas::AIR;
    let law = Euler::<2>::new(gas);
    let (g, r) = (gas.gamma(), gas.gas_constant());
    let (p0, t0) = (super::nozzle::TOTAL_PRESSURE, super::nozzle::TOTAL_TEMPERATURE);
    let pb = p0 / case.pressure_ratio;
    let t_star = 2.0 * t0 / (g + 1.0);
    let p_star = p0 * (2.0 / (g + 1.0)).powf(g / (g - 1.0));
    let sonic: [f64; 4] = law.conservative(&Primitive {
        density: p_star / (r * t_star),
        velocity: [(g * r * t_star).sqrt(), 0.0],
        pressure: p_star,
    });
    let (mesh, elements) = jet_mesh(&case)?;
    run.elements = elements;
    let n_el = mesh.n_elements();
    let half = 0.5 * SLIT_WIDTH;
    let slit = Partitioned::new(
        move |x: &[f64; 2], _t: f64| x[1] <= half * (1.0 + 1e-9),
        SupersonicInflow::new(law, sonic).map_err(s)?,
        SlipWall::new(law),
    );
    let outlet = FarField::new(law, pb / (r * t0), [0.0, 0.0], pb).map_err(s)?;
    let bcs =
        BoundaryConditions::new().with("x-", slit).with("y-", SlipWall::new(law)).with("x+", outlet).with("y+", outlet);
    let volume = SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, HennemannGassner::new(DensityTimesPressure));
    let params = DgParams { degree: case.degree, parallelism: Parallelism::Rayon, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, Rusanov, volume, bcs, params).map_err(s)?.with_limiter(ZhangShuLimiter::new(law));
    let rest: [f64; 4] = law.conservative(&Primitive { density: pb / (r * t0), velocity: [0.0, 0.0], pressure: pb });
    let mut u = dg.project(|_| rest);
    let c0 = (g * r * t0).sqrt();
    let courant = super::shock_capturing::capture_courant(case.degree);
    // Centreline sample points: eight per element of the bottom row.
    let sampler = Sampler::new(dg.space());
    let mut xs: Vec<f64> = (0..n_el)
        .filter(|&e| mesh.element_corners(e).iter().any(|c| c[1] == 0.0))
        .flat_map(|e| {
            let c = mesh.element_corners(e);
            let (a, b) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[0]), b.max(p[0])));
            (0..8).map(move |k| a + (b - a) * (k as f64 + 0.5) / 8.0)
        })
        .collect();
    xs.sort_by(f64::total_cmp);
    let mut bounds = (f64::INFINITY, f64::INFINITY);
    let samples = case.samples;
    let half = 0.5 * case.end_time * SLIT_WIDTH / c0;
    let mut subsonic = 0;
    for k in 0..=samples {
        let span = if k == 0 { half } else { half / samples as f64 };
        let result = march_bounded(&mut dg, &mut u, (span, courant, usize::MAX), &mut run.retries, &mut bounds, |c| {
            law.pressure(c)
        });
        (run.min_density, run.min_pressure) = bounds;
        run.steps += result?;
        if k == 0 {
            continue;
        }
        let mut line = Vec::with_capacity(xs.len());
        for &x in &xs {
            let c = sampler.sample(&u, &[x, 0.0]).map_err(s)?.ok_or(format!("x = {x} m is outside the mesh"))?;
            let w = law.primitive(&c).map_err(|e| e.to_string())?;
            let speed = w.velocity[0].hypot(w.velocity[1]);
            line.push((x / SLIT_WIDTH, speed / (g * w.pressure / w.density).sqrt()));
        }
        let shock = first_centreline_shock(&line);
        run.peak_mach = run.peak_mach.max(shock.map_or(f64::NAN, |s| s.1));
        if shock.is_some_and(|s| s.2 < 1.0) {
            subsonic += 1;
        }
        run.history.push(shock.map_or(f64::NAN, |s| s.0));
        run.centreline = line;
    }
    let found: Vec<f64> = run.history.iter().copied().filter(|x| x.is_finite()).collect();
    run.finished = found.len() == run.history.len();
    if !found.is_empty() {
        run.mach_disk_distance = found.iter().sum::<f64>() / found.len() as f64;
        run.range = found.iter().fold([f64::INFINITY, f64::NEG_INFINITY], |r, &x| [r[0].min(x), r[1].max(x)]);
    }
    run.mach_disk_fraction = subsonic as f64 / samples as f64;
    run.ratio_to_round = run.mach_disk_distance / run.reference;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{JetCase, graded_coordinates, run_jet};

    #[test]
    fn graded_coordinates_are_uniform_then_geometric_and_end_on_the_length() {
        let x = graded_coordinates(0.25, 2.0, 1.1, 100.0).unwrap();
        assert_eq!((x[0], *x.last().unwrap()), (0.0, 100.0));
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(h[..8].iter().all(|&d| (d - 0.25).abs() < 1e-12), "{h:?}");
        assert!((x[8] - 2.0).abs() < 1e-12, "a vertex at the end of the uniform part");
        for w in h[8..h.len() - 1].windows(2) {
            assert!((w[1] / w[0] - 1.1).abs() < 1e-9, "{w:?}");
        }
        // The last cell is between half and (1 + growth) times the one before it.
        let r = h[h.len() - 1] / h[h.len() - 2];
        assert!((0.5..=2.1 * 1.1).contains(&r), "{r}");
    }

    #[test]
    fn bad_grading_and_bad_jet_cases_are_errors_naming_the_parameter() {
        for (args, name) in [
            ((0.0, 2.0, 1.1, 10.0), "first cell"),
            ((f64::NAN, 2.0, 1.1, 10.0), "first cell"),
            ((0.25, 2.0, 1.1, -1.0), "length"),
            ((0.25, f64::NAN, 1.1, 10.0), "uniform"),
            ((0.25, 2.0, 0.9, 10.0), "growth"),
            ((0.25, 2.0, f64::INFINITY, 10.0), "growth"),
            ((1e-9, 2.0, 1.0, 10.0), "1e6 cells"),
        ] {
            let e = graded_coordinates(args.0, args.1, args.2, args.3).unwrap_err();
            assert!(e.contains(name), "{args:?}: {e}");
        }
        let good = JetCase {
            degree: 1,
            pressure_ratio: 20.0,
            length: 40.0,
            height: 24.0,
            first_cell: 0.25,
            growth: 1.15,
            end_time: 1.0,
            samples: 1,
        };
        let bad = [
            (JetCase { pressure_ratio: 1.5, ..good }, "pressure ratio"),
            (JetCase { pressure_ratio: f64::NAN, ..good }, "pressure ratio"),
            (JetCase { first_cell: 0.3, ..good }, "half slit"),
            (JetCase { first_cell: -0.25, ..good }, "half slit"),
            (JetCase { length: f64::NAN, ..good }, "length"),
            (JetCase { height: 1.0, ..good }, "height"),
            (JetCase { growth: 0.5, ..good }, "growth"),
            (JetCase { end_time: -1.0, ..good }, "end time"),
            (JetCase { samples: 0, ..good }, "samples"),
            (JetCase { degree: 0, ..good }, "degree"),
        ];
        for (case, name) in bad {
            let run = run_jet(&case);
            let e = run.failure.unwrap_or_else(|| panic!("{case:?} ran"));
            assert!(e.contains(name) && !run.finished, "{case:?}: {e}");
        }
    }
}
