//! The cylindrical Sedov blast wave (Sedov 1959) for the `shock-capturing`
//! study: γ = 1.4, ρ0 = 1, energy $E_0 = 0.311357$ per unit length, whose
//! shock reaches $R = 0.75$ at $t = 1$ (ExactPack `sedov`, in
//! `../shared/reference/physics-models.md` §6.3; self-similar
//! $R \propto (E_0 t^2/\rho_0)^{1/4}$).
//!
//! Set-up: the quarter plane $[0, 1.2]^2$ on a Cartesian mesh, slip walls
//! (symmetry) on $x = 0$ and $y = 0$ and on the far sides (the shock stays
//! inside); background pressure $p_0$; the energy $E_0/4$ of the quarter
//! deposited as a Gaussian of pressure, $p = p_0 + (\gamma-1)\,e\,\exp(-r^2/\sigma^2)$
//! with $\sigma = 2h$ ($h$ the element size), $e$ scaled so that the discrete
//! total energy (LGL quadrature) of the quarter is $E_0/4$ above the
//! background exactly. Scheme ([`run_sedov`]): the `blend-zs` of the study (split form with
//! Ranocha's flux blended with the Rusanov subcell FV by the Hennemann et
//! al. indicator on ρp, Rusanov surface flux, Zhang–Shu limiter), SSP RK3 at
//! Courant number $\min(0.4, 0.9/N)$, the step halved and retried when a
//! stage goes bad (as in the 1-D driver); [`run_sedov_with`] also runs
//! `weak-zs` (the weak form with the Rusanov flux and the same limiter).
//!
//! Shock radius: the nodes are binned by radius (bins of a quarter of the
//! node spacing $h/(N+1)$, largest density per bin); the shock radius is the
//! outermost bin whose density reaches half-way from $\rho_0$ to the peak
//! (the front of the smeared shock, the usual measure). Also reported: the
//! radius of the peak density (the layer's inner edge) and the centre of the
//! two. The centre happens to land within 0.1 % of 0.75 on 32² and 64², but
//! the inner edge does not converge monotonically (0.743, 0.735, 0.742 on 16²,
//! 32², 64² at N = 3), so the centre is not claimed as a measure. Symmetry error: the largest
//! $|\rho(x, y) - \rho(y, x)|$ over node pairs, relative to the largest density.

use super::shock_capturing::{CaptureScheme, capture_courant, march_bounded};
use kinspray::dg::boundary_conditions::SlipWall;
use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending, ZhangShuLimiter};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, FluxDifferencing, Parallelism, VolumeIntegral, WeakForm};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::{Ranocha, Rusanov};
use serde::Serialize;

/// Cylindrical blast energy per unit length with $R(1) = 0.75$ for γ = 1.4, ρ0 = 1 (ExactPack `sedov`).
pub const SEDOV_ENERGY: f64 = 0.311357;
/// The shock radius at $t = 1$ for [`SEDOV_ENERGY`].
pub const SEDOV_RADIUS: f64 = 0.75;

/// One Sedov run: the study's `kind: "sedov"` row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SedovRun {
    /// Scheme name.
    pub scheme: &'static str,
    /// Polynomial degree.
    pub degree: usize,
    /// Elements per direction of the quarter domain.
    pub elements: usize,
    /// Background pressure.
    pub background_pressure: f64,
    /// Measured shock radius at t = 1: the outermost radius where the density
    /// reaches half-way from ρ0 to the peak (the front of the smeared shock).
    pub shock_radius: f64,
    /// Half-way between [`peak_radius`](Self::peak_radius) and the front (reported, not a measure).
    pub centre_radius: f64,
    /// The reference radius, 0.75.
    pub reference_radius: f64,
    /// (measured − reference) / reference.
    pub relative_error: f64,
    /// Largest |ρ(x, y) − ρ(y, x)| / max ρ.
    pub symmetry_error: f64,
    /// Largest density at t = 1 (the shock-front value is 6 in the exact solution).
    pub peak_density: f64,
    /// Radius of the largest density (the inner edge of the smeared shock).
    pub peak_radius: f64,
    /// Minimum nodal density over every step.
    pub min_density: f64,
    /// Minimum nodal pressure over every step.
    pub min_pressure: f64,
    /// Time steps.
    pub steps: usize,
    /// Steps retried at half the step.
    pub retries: usize,
    /// Wall time of the run (s, all threads).
    pub wall_time: f64,
    /// Why the run stopped early.
    pub failure: Option<String>,
}

/// The most time steps a Sedov run may take before it fails naming the
/// time it reached: about 7 times the longest run that does not collapse
/// (`blend-zs`, N = 3 on 128², 14 492 steps). `weak-zs` at N = 3 on 16²
/// took 4.9e6 steps (67 min of the work–precision study) without it; it
/// now stops after about 80 s as a failed run.
pub const SEDOV_STEP_BUDGET: usize = 100_000;

/// Runs the Sedov blast with `blend-zs` at `degree` on `elements`² elements with background pressure `p0`.
pub fn run_sedov(degree: usize, elements: usize, p0: f64) -> SedovRun {
    run_sedov_with(CaptureScheme::BlendZhangShu, degree, elements, p0)
}

/// [`run_sedov`] with `scheme`: `blend-zs` or `weak-zs` (the weak form with
/// the Rusanov flux and the Zhang–Shu limiter), the two schemes that claim
/// positivity; any other is a failed run naming the scheme.
pub fn run_sedov_with(scheme: CaptureScheme, degree: usize, elements: usize, p0: f64) -> SedovRun {
    let mut run = SedovRun {
        scheme: scheme.name(),
        degree,
        elements,
        background_pressure: p0,
        shock_radius: f64::NAN,
        centre_radius: f64::NAN,
        reference_radius: SEDOV_RADIUS,
        relative_error: f64::NAN,
        symmetry_error: f64::NAN,
        peak_density: f64::NAN,
        peak_radius: f64::NAN,
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        steps: 0,
        retries: 0,
        wall_time: f64::NAN,
        failure: None,
    };
    let start = std::time::Instant::now();
    let r = match scheme {
        CaptureScheme::BlendZhangShu => integrate(
            &mut run,
            SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, HennemannGassner::new(DensityTimesPressure)),
        ),
        CaptureScheme::WeakZhangShu => integrate(&mut run, WeakForm),
        other => Err(format!("scheme `{}` is not run on the Sedov blast (blend-zs or weak-zs)", other.name())),
    };
    run.wall_time = start.elapsed().as_secs_f64();
    if let Err(e) = r {
        run.failure = Some(e);
    }
    run
}

fn integrate<V: VolumeIntegral<2, 4, Euler<2>>>(run: &mut SedovRun, volume: V) -> Result<(), String> {
    let (degree, elements, p0) = (run.degree, run.elements, run.background_pressure);
    if degree == 0 || elements == 0 {
        return Err(format!("degree {degree} and {elements} elements: both must be at least 1"));
    }
    if !(p0 > 0.0 && p0.is_finite()) {
        return Err(format!("background pressure {p0} must be positive and finite"));
    }
    let law = Euler::<2>::new(IdealGas::new(1.4, kinspray::gas::R_AIR).map_err(|e| e.to_string())?);
    let length = 1.2;
    let mesh = CartesianMesh::<2>::cube(0.0, length, elements, false).build().map_err(|e| e.to_string())?;
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || SlipWall::new(law));
    let params = DgParams { degree, parallelism: Parallelism::Rayon, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, Rusanov, volume, bcs, params)
        .map_err(|e| e.to_string())?
        .with_limiter(ZhangShuLimiter::new(law));
    let h = length / elements as f64;
    let sigma = 2.0 * h;
    let g1 = law.gamma() - 1.0;
    let shape = |x: &[f64; 2]| (-(x[0] * x[0] + x[1] * x[1]) / (sigma * sigma)).exp();
    // Discrete energy of the unit-amplitude Gaussian (ρE = p/(γ-1) at rest), to scale it to E0/4 exactly.
    let unit = dg.project(|x| [shape(x), 0.0, 0.0, 0.0]);
    let integral = dg.space().integral(&unit).map_err(|e| e.to_string())?[0];
    let amplitude = 0.25 * SEDOV_ENERGY / integral;
    let mut u = dg.project(|x| {
        law.conservative(&Primitive { density: 1.0, velocity: [0.0, 0.0], pressure: p0 + g1 * amplitude * shape(x) })
    });
    let mut bounds = u.iter().fold((f64::INFINITY, f64::INFINITY), |b, c| (b.0.min(c[0]), b.1.min(law.pressure(c))));
    run.steps = march_bounded(
        &mut dg,
        &mut u,
        (1.0, capture_courant(degree), SEDOV_STEP_BUDGET),
        &mut run.retries,
        &mut bounds,
        |c| law.pressure(c),
    )?;
    (run.min_density, run.min_pressure) = bounds;
    // Shock radius: radial bins of a quarter node spacing, outermost bin reaching half-way to the peak.
    let x = dg.space().node_coordinates();
    let nn = dg.space().nodes_per_element();
    let peak = u.iter().map(|c| c[0]).fold(f64::NEG_INFINITY, f64::max);
    let bin = h / (degree + 1) as f64 / 4.0;
    let bins = (length * std::f64::consts::SQRT_2 / bin).ceil() as usize + 1;
    let mut top = vec![f64::NEG_INFINITY; bins];
    for (c, xi) in u.iter().zip(x) {
        let k = ((xi[0] * xi[0] + xi[1] * xi[1]).sqrt() / bin) as usize;
        top[k] = top[k].max(c[0]);
    }
    let half = 1.0 + 0.5 * (peak - 1.0);
    let front = top.iter().rposition(|&r| r >= half).ok_or("no shock found")?;
    run.shock_radius = (front as f64 + 0.5) * bin;
    run.peak_density = peak;
    let at_peak = top.iter().enumerate().fold((0, f64::NEG_INFINITY), |a, (k, &r)| if r > a.1 { (k, r) } else { a }).0;
    run.peak_radius = (at_peak as f64 + 0.5) * bin;
    run.centre_radius = 0.5 * (run.peak_radius + run.shock_radius);
    run.relative_error = (run.shock_radius - SEDOV_RADIUS) / SEDOV_RADIUS;
    // Symmetry about the diagonal: element (i, j) against its mirror (j, i), found by the rounded
    // centroid, node (a, b) against node (b, a), so that shared face nodes pair with their own side.
    let n = degree + 1;
    let key = |c: [f64; 2]| ((c[0] * 1e9).round() as i64, (c[1] * 1e9).round() as i64);
    let centroid = |e: usize| -> [f64; 2] {
        let pts = &x[e * nn..(e + 1) * nn];
        let s = pts.iter().fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
        [s[0] / nn as f64, s[1] / nn as f64]
    };
    let n_el = u.len() / nn;
    let index: std::collections::HashMap<(i64, i64), usize> = (0..n_el).map(|e| (key(centroid(e)), e)).collect();
    let mut sym: f64 = 0.0;
    for e in 0..n_el {
        let c = centroid(e);
        let m = *index.get(&key([c[1], c[0]])).ok_or("an element without its mirror image")?;
        for b in 0..n {
            for a in 0..n {
                sym = sym.max((u[e * nn + a + n * b][0] - u[m * nn + b + n * a][0]).abs());
            }
        }
    }
    run.symmetry_error = sym / peak;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bad settings are failed runs naming the parameter, before any step.
    #[test]
    fn bad_sedov_settings_are_failures_naming_the_parameter() {
        for (scheme, degree, elements, p0, word) in [
            (CaptureScheme::BlendZhangShu, 0, 8, 1e-5, "degree"),
            (CaptureScheme::BlendZhangShu, 2, 0, 1e-5, "elements"),
            (CaptureScheme::WeakZhangShu, 2, 8, 0.0, "background pressure"),
            (CaptureScheme::WeakZhangShu, 2, 8, -1.0, "background pressure"),
            (CaptureScheme::BlendZhangShu, 2, 8, f64::NAN, "background pressure"),
            (CaptureScheme::Blend, 2, 8, 1e-5, "scheme `blend`"),
        ] {
            let r = run_sedov_with(scheme, degree, elements, p0);
            let f = r.failure.unwrap_or_default();
            assert!(f.contains(word) && r.steps == 0, "{scheme:?} N = {degree}, {elements}², p0 = {p0}: {f}");
        }
    }
}
