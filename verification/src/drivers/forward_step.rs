//! The Mach 3 forward-facing step of Woodward & Colella (1984, *J. Comput.
//! Phys.* 54, 115–173) for the `shock-capturing-2d` study.
//!
//! Set-up (W&C §IV.b; `gas-dynamics.md` §3): a wind tunnel
//! $[0, 3]\times[0, 1]$ with a step of height 0.2 from $x = 0.6$ on, filled at
//! $t = 0$ with the inflow state $(\rho, u, v, p) = (1.4, 3, 0, 1)$ (Mach 3,
//! sound speed 1), run to $t = 4$. Boundaries: the inflow state on the left
//! (a full state), zero-gradient outflow on the right (the exit flow is
//! supersonic), slip (reflecting) walls elsewhere, the step's faces
//! included. W&C modify the scheme near the step's corner (the expansion
//! fan's singularity); here nothing is special at the corner, so the
//! entropy layer it produces along the step's top is part of the result.
//!
//! Mesh: square elements, `per_unit` of them per unit length (a multiple of
//! 5, so the step's edges are element faces), built from its parts (the
//! step's block left out). Resolution `resolution` $= 1/h$ with $h$ the node
//! spacing, as in the double Mach reflection. Scheme: `blend-zs`, SSP RK3 at
//! [`capture_courant`](super::capture_courant), failed steps retried at half the step.
//!
//! No exact solution: the checks are the run (no inadmissible state,
//! minimum density and pressure over every step) and the bow shock's
//! position in front of the step on $y = 0.1$ at $t = 4$ (the smallest $x$ at
//! which the density, sampled at $h/4$ from the inflow, exceeds 3.4, half-way
//! from 1.4 to 5.4, the density behind a normal Mach 3 shock,
//! $\rho_2/\rho_1 = (\gamma+1)M^2/((\gamma-1)M^2+2) = 27/7$), whose spread
//! between resolutions shows how converged the picture is.

use super::double_mach::SampledField;
use super::shock_capturing::{capture_courant, march_bounded};
use kinspray::dg::boundary_conditions::{SlipWall, SupersonicInflow};
use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending, ZhangShuLimiter};
use kinspray::dg::{BoundaryConditions, Dg, DgParams, Extrapolation, FluxDifferencing, Parallelism, Sampler};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::UnstructuredMesh;
use kinspray::riemann::{Ranocha, Rusanov};
use serde::Serialize;
use std::collections::HashMap;
use std::time::Instant;

/// End time of the forward-facing step (W&C).
pub const FORWARD_STEP_END: f64 = 4.0;
/// The height of the line on which the bow shock is located.
pub const FORWARD_STEP_PROBE: f64 = 0.1;
/// Density between which the bow shock is located.
const HALF_WAY: f64 = 3.4;

/// One forward-step run: the study's `kind: "forward-step"` row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ForwardStepRun {
    /// Scheme name.
    pub scheme: &'static str,
    /// Polynomial degree.
    pub degree: usize,
    /// $1/h$, $h$ the node spacing.
    pub resolution: usize,
    /// Elements.
    pub elements: usize,
    /// Reached $t = 4$.
    pub finished: bool,
    /// Bow-shock position on $y = 0.1$ at the end.
    pub bow_shock: f64,
    /// Minimum nodal density over every step.
    pub min_density: f64,
    /// Minimum nodal pressure over every step.
    pub min_pressure: f64,
    /// Time steps.
    pub steps: usize,
    /// Steps retried at half the step.
    pub retries: usize,
    /// Wall time (s).
    pub wall_time: f64,
    /// Why the run stopped early.
    pub failure: Option<String>,
    /// Density on $[0, 3]\times[0, 1]$ at the end, NaN inside the step (not in the JSON).
    #[serde(skip)]
    pub density: SampledField,
}

/// The tunnel with its step: `per_unit` square elements per unit length
/// (a positive multiple of 5); tags `inflow` ($x = 0$), `outflow` ($x = 3$)
/// and `wall`.
pub fn forward_step_mesh(per_unit: usize) -> Result<UnstructuredMesh<2>, String> {
    if per_unit == 0 || !per_unit.is_multiple_of(5) {
        return Err(format!("elements per unit length {per_unit} must be a positive multiple of 5"));
    }
    let (nx, ny) = (3 * per_unit, per_unit);
    let (step_i, step_j) = (3 * per_unit / 5, per_unit / 5);
    let solid = |i: usize, j: usize| i >= step_i && j < step_j;
    let h = 1.0 / per_unit as f64;
    let mut index: HashMap<(usize, usize), usize> = HashMap::new();
    let mut vertices = Vec::new();
    let mut vertex = |i: usize, j: usize| {
        *index.entry((i, j)).or_insert_with(|| {
            vertices.push([i as f64 * h, j as f64 * h]);
            vertices.len() - 1
        })
    };
    let mut elements = Vec::new();
    let mut boundary = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            if solid(i, j) {
                continue;
            }
            let c = [vertex(i, j), vertex(i + 1, j), vertex(i, j + 1), vertex(i + 1, j + 1)];
            elements.extend_from_slice(&c);
            // Faces without a fluid neighbour: (neighbour, its two corners).
            let faces = [
                (i.checked_sub(1).map(|a| (a, j)), [c[0], c[2]], i == 0),
                (Some((i + 1, j)).filter(|&(a, _)| a < nx), [c[1], c[3]], false),
                (j.checked_sub(1).map(|b| (i, b)), [c[0], c[1]], false),
                (Some((i, j + 1)).filter(|&(_, b)| b < ny), [c[2], c[3]], false),
            ];
            for (k, (next, corners, inflow)) in faces.into_iter().enumerate() {
                if next.is_none_or(|(a, b)| solid(a, b)) {
                    let tag = if inflow {
                        "inflow"
                    } else if k == 1 && i + 1 == nx {
                        "outflow"
                    } else {
                        "wall"
                    };
                    boundary.push((corners.to_vec(), tag.to_string()));
                }
            }
        }
    }
    UnstructuredMesh::from_parts(vertices, elements, &boundary, &[]).map_err(|e| e.to_string())
}

/// Runs the forward-facing step at `degree` with node spacing `1/resolution`
/// (`resolution / (degree + 1)` a multiple of 5), sampling the final density
/// on `samples` × `samples / 3` points.
pub fn run_forward_step(degree: usize, resolution: usize, samples: usize) -> ForwardStepRun {
    let mut run = ForwardStepRun {
        scheme: "blend-zs",
        degree,
        resolution,
        elements: 0,
        finished: false,
        bow_shock: f64::NAN,
        min_density: f64::INFINITY,
        min_pressure: f64::INFINITY,
        steps: 0,
        retries: 0,
        wall_time: 0.0,
        failure: None,
        density: SampledField::default(),
    };
    let start = Instant::now();
    if let Err(e) = integrate(&mut run, samples) {
        run.failure = Some(e);
    }
    run.wall_time = start.elapsed().as_secs_f64();
    run
}

fn integrate(run: &mut ForwardStepRun, samples: usize) -> Result<(), String> {
    let degree = run.degree;
    if degree == 0 || !run.resolution.is_multiple_of(degree + 1) {
        return Err(format!("resolution {} is not a multiple of N + 1 = {}", run.resolution, degree + 1));
    }
    let mesh = forward_step_mesh(run.resolution / (degree + 1))?;
    run.elements = mesh.n_elements();
    let law = Euler::<2>::new(IdealGas::new(1.4, kinspray::gas::R_AIR).map_err(|e| e.to_string())?);
    let inflow: [f64; 4] = law.conservative(&Primitive { density: 1.4, velocity: [3.0, 0.0], pressure: 1.0 });
    let bcs = BoundaryConditions::new()
        .with("inflow", SupersonicInflow::new(law, inflow).map_err(|e| e.to_string())?)
        .with("outflow", Extrapolation)
        .with("wall", SlipWall::new(law));
    let volume = SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, HennemannGassner::new(DensityTimesPressure));
    let params = DgParams { degree, parallelism: Parallelism::Rayon, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, Rusanov, volume, bcs, params)
        .map_err(|e| e.to_string())?
        .with_limiter(ZhangShuLimiter::new(law));
    let mut u = dg.project(|_| inflow);
    let mut bounds = (1.4f64, 1.0f64);
    let courant = capture_courant(degree);
    let result =
        march_bounded(&mut dg, &mut u, (FORWARD_STEP_END, courant, usize::MAX), &mut run.retries, &mut bounds, |c| {
            law.pressure(c)
        });
    (run.min_density, run.min_pressure) = bounds;
    run.steps = result?;
    run.finished = true;
    let sampler = Sampler::new(dg.space());
    let density = |x: f64, y: f64| -> Result<f64, String> {
        Ok(sampler.sample(&u, &[x, y]).map_err(|e| e.to_string())?.map_or(f64::NAN, |c| c[0]))
    };
    let step = 0.25 / run.resolution as f64;
    let mut x = 0.5 * step;
    let mut left = density(x, FORWARD_STEP_PROBE)?;
    loop {
        let xr = x + step;
        if xr >= 0.6 {
            return Err("no bow shock in front of the step on y = 0.1".into());
        }
        let right = density(xr, FORWARD_STEP_PROBE)?;
        if right > HALF_WAY {
            run.bow_shock = x + step * (HALF_WAY - left) / (right - left);
            break;
        }
        (x, left) = (xr, right);
    }
    let (nx, ny) = (samples, (samples / 3).max(1));
    let mut values = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            values.push(density(3.0 * (i as f64 + 0.5) / nx as f64, (j as f64 + 0.5) / ny as f64)?);
        }
    }
    run.density = SampledField { nx, ny, extent: [0.0, 3.0, 0.0, 1.0], values };
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::forward_step_mesh;

    #[test]
    fn the_step_mesh_leaves_out_the_step_and_tags_its_sides() {
        let m = forward_step_mesh(10).unwrap();
        assert_eq!(m.n_elements(), 30 * 10 - 24 * 2);
        let mut tags = m.boundary_tags().to_vec();
        tags.sort();
        assert_eq!(tags, ["inflow", "outflow", "wall"]);
        // Boundary faces: inflow 10, outflow 8, walls: bottom 6 + step face 2 + step top 24 + top 30.
        let count = |t: &str| {
            let k = m.tag_index(t).unwrap();
            m.boundary_faces().iter().filter(|f| f.tag == k).count()
        };
        assert_eq!((count("inflow"), count("outflow"), count("wall")), (10, 8, 62));
        assert!(forward_step_mesh(7).unwrap_err().contains("multiple of 5"));
    }
}
