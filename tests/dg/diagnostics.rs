//! Derived quantities: boundary flux integrals (face quadrature, discrete
//! conservation), wall stresses and heat flux on an exact Couette flow, and
//! the nodal flow fields (temperature, Mach, mean free path, Knudsen numbers,
//! Bird's breakdown parameter) against their formulas.

use kinspray::dg::diagnostics::{BoundaryFluxes, FLOW_FIELD_NAMES, FlowFields};
use kinspray::dg::{
    BoundaryConditions, DgError, DgParams, DgSpace, Dirichlet, HyperbolicOperator, Parallelism, Sampler,
    Semidiscretization, ViscousScheme, WeakForm,
};
use kinspray::equations::{Euler, NavierStokes, Primitive};
use kinspray::gas::{IdealGas, Keyes, mean_free_path};
use kinspray::mesh::CartesianMesh;
use kinspray::riemann::Hllc;

use super::navier_stokes::{CouetteSemi, H, MU, P0, PR, U, couette_semi_on};

fn prim(rho: f64, v: [f64; 2], p: f64) -> [f64; 4] {
    Euler::<2>::new(IdealGas::AIR).conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

/// The Couette flow of `navier_stokes.rs` (isothermal wall at rest at y = 0,
/// adiabatic wall moving at U at y = H) on 3 × 4 elements, optionally perturbed.
fn couette_semi(degree: usize, perturbed: bool) -> (CouetteSemi, Vec<[f64; 4]>) {
    let mut m = CartesianMesh::<2>::new([0.0, 0.0], [2.0 * H, H], [3, 4], [true, false]).build().unwrap();
    if perturbed {
        m.perturb(0.2, 11).unwrap();
    }
    couette_semi_on(&m, degree, ViscousScheme::Br1)
}

/// The node areas of a tag sum to its length (face quadrature times surface
/// Jacobian), on a perturbed mesh too, in 2-D and 3-D.
#[test]
fn boundary_node_areas_sum_to_the_boundary_size() {
    let (mut semi, u) = couette_semi(3, true);
    let f = semi.boundary_fluxes(&u, 0.0).unwrap();
    for tag in ["y-", "y+"] {
        let area: f64 = f.points_of(tag).unwrap().map(|p| p.area).sum();
        assert!((area - 2.0 * H).abs() < 1e-14 * H, "{tag}: {area:e}");
    }
    assert!(matches!(f.total("x-"), Err(DgError::UnknownBoundaryTag { .. })));
    assert!(matches!(f.points_of("nowhere"), Err(DgError::UnknownBoundaryTag { .. })));
    let m = CartesianMesh::<3>::new([0.0; 3], [1.0, 2.0, 3.0], [2, 2, 2], [false; 3]).build().unwrap();
    let space =
        DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let zero = vec![[0.0; 1]; space.n_boundary_faces() * space.nodes_per_face()];
    let f = BoundaryFluxes::from_scaled(&space, &zero).unwrap();
    for (tag, expected) in [("x-", 6.0), ("y+", 3.0), ("z-", 2.0)] {
        let area: f64 = f.points_of(tag).unwrap().map(|p| p.area).sum();
        assert!((area - expected).abs() < 1e-13, "{tag}: {area}");
    }
    assert!(matches!(BoundaryFluxes::from_scaled(&space, &zero[1..]), Err(DgError::SizeMismatch { .. })));
    let mut bad = zero.clone();
    bad[3] = [f64::NAN];
    assert!(matches!(
        BoundaryFluxes::from_scaled(&space, &bad),
        Err(DgError::InvalidParameter { field: "boundary fluxes", .. })
    ));
    assert!(BoundaryFluxes::<3, 1>::from_scaled(&space, &[]).is_err());
}

/// |∫du| + |∫G| scales: the round-off of the balance is relative to the
/// sum of the magnitudes that cancel in it.
fn balance_scales<const D: usize, const NV: usize>(
    space: &DgSpace<D>,
    du: &[[f64; NV]],
    f: &BoundaryFluxes<D, NV>,
) -> [f64; NV] {
    let abs: Vec<[f64; NV]> = du.iter().map(|d| d.map(f64::abs)).collect();
    let volume = space.integral(&abs).unwrap();
    std::array::from_fn(|k| volume[k] + f.points().iter().map(|p| p.flux[k].abs() * p.area).sum::<f64>())
}

/// Discrete conservation: d/dt of the total of every variable equals minus
/// the net outward boundary flux to round-off (1e-13 of the magnitudes that
/// cancel), for a state far from steady (Couette plus a smooth
/// disturbance), with the viscous and inviscid boundary terms both in play,
/// on a perturbed mesh; and in 3-D for Euler through inflow and outflow.
#[test]
fn boundary_fluxes_balance_the_change_of_the_totals() {
    for perturbed in [false, true] {
        let (mut semi, exact) = couette_semi(3, perturbed);
        let u: Vec<[f64; 4]> = exact
            .iter()
            .zip(semi.space().node_coordinates())
            .map(|(s, x)| {
                let (a, b) = ((x[0] / H * std::f64::consts::PI).sin(), (x[1] / H * 3.0).cos());
                prim(s[0] * (1.0 + 0.1 * a * b), [s[1] / s[0] + 5.0 * b, 3.0 * a * b], P0 * (1.0 + 0.05 * b))
            })
            .collect();
        let f = semi.boundary_fluxes(&u, 0.0).unwrap();
        let mut du = vec![[0.0; 4]; u.len()];
        semi.rhs(&u, 0.0, &mut du).unwrap();
        let change = semi.space().integral(&du).unwrap();
        let (net, scale) = (f.net(), balance_scales(semi.space(), &du, &f));
        for k in 0..4 {
            assert!((change[k] + net[k]).abs() < 1e-13 * scale[k], "{perturbed} {k}: {} vs {}", change[k], -net[k]);
        }
        assert!(net[2].abs() > 1e-3 && change[3].abs() > 1e-3 * scale[3], "far from steady: {net:?}");
    }
    // 3-D Euler, a disturbed stream through Dirichlet inflow and outflow.
    let m = CartesianMesh::<3>::new([0.0; 3], [1.0, 0.5, 0.5], [3, 2, 2], [false, true, true]).build().unwrap();
    let mut m = m;
    m.perturb(0.15, 3).unwrap();
    let space =
        DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let euler = Euler::<3>::new(IdealGas::AIR);
    let stream = move |x: &[f64; 3]| -> [f64; 5] {
        euler.conservative(&Primitive {
            density: 1.2 * (1.0 + 0.1 * (3.0 * x[0]).sin() * (5.0 * x[1]).cos()),
            velocity: [100.0, 10.0 * (2.0 * x[2]).sin(), 5.0],
            pressure: 1e5 * (1.0 + 0.02 * (4.0 * x[0] + x[2]).cos()),
        })
    };
    let bcs = BoundaryConditions::new()
        .with("x-", Dirichlet(move |x: &[f64; 3], _| stream(x)))
        .with("x+", Dirichlet(move |x: &[f64; 3], _| stream(&[x[0] + 0.1, x[1], x[2]])));
    let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs).unwrap();
    let u = space.project(stream);
    let mut semi = Semidiscretization::from_operator(space, hyp);
    let f = semi.boundary_fluxes(&u, 0.0).unwrap();
    let mut du = vec![[0.0; 5]; u.len()];
    semi.rhs(&u, 0.0, &mut du).unwrap();
    let change = semi.space().integral(&du).unwrap();
    let (net, scale) = (f.net(), balance_scales(semi.space(), &du, &f));
    for k in 0..5 {
        assert!((change[k] + net[k]).abs() < 1e-13 * scale[k], "3-D {k}: {} vs {}", change[k], -net[k]);
    }
    assert!(change[0].abs() > 1e-6 * scale[0], "the 3-D state is not steady: {change:?}");
}

/// On the exact Couette state (in the space for N ≥ 2) the wall stresses
/// and heat fluxes are exact: shear μU/H on both walls in opposite senses,
/// normal stress p, heat into the isothermal wall μU²/H (the viscous
/// heating conducted out), none into the adiabatic wall, whose energy flux
/// is the work t·v_w = −μU²/H.
#[test]
fn wall_stress_and_heat_flux_are_exact_on_couette_flow() {
    let (mut semi, u) = couette_semi(2, false);
    let f = semi.boundary_fluxes(&u, 0.0).unwrap();
    let (tau, q) = (MU * U / H, MU * U * U / H);
    for (tag, sense, heat) in [("y-", 1.0, q), ("y+", -1.0, 0.0)] {
        let w = f.wall_stresses(tag).unwrap();
        assert_eq!(w.len(), 3 * 3);
        for s in &w {
            assert!((s.shear[0] - sense * tau).abs() < 1e-8 * tau, "{tag}: {:?} vs {}", s.shear, sense * tau);
            assert!(s.shear[1].abs() < 1e-12 && (s.normal_stress - P0).abs() < 1e-9 * P0, "{tag}: {s:?}");
            let v = if tag == "y+" { [U, 0.0] } else { [0.0, 0.0] };
            assert!((s.heat_flux(&v) - heat).abs() < 1e-7 * q, "{tag}: {} vs {heat}", s.heat_flux(&v));
        }
        let total = f.total(tag).unwrap();
        assert!(total[0].abs() < 1e-12, "no mass through a wall: {total:?}");
        assert!((total[1] - sense * tau * 2.0 * H).abs() < 1e-8 * tau * H);
    }
    assert!(f.wall_stresses("x-").is_err());
    let scalar = BoundaryFluxes::<2, 1>::from_scaled(semi.space(), &vec![[0.0]; f.points().len()]).unwrap();
    assert!(matches!(scalar.wall_stresses("y-"), Err(DgError::InvalidParameter { field: "variables", .. })));
}

/// The flux of a uniform stream through the inlet and outlet of a box is
/// ∓ρU·height, momentum (ρU² + p)·height, energy ρU H_t·height.
#[test]
fn mass_flux_of_a_uniform_stream() {
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.0, 0.5], [4, 2], [false, true]).build().unwrap();
    let space =
        DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let euler = Euler::<2>::new(IdealGas::AIR);
    let s = prim(1.2, [100.0, 0.0], 1e5);
    let bcs = BoundaryConditions::new()
        .with("x-", Dirichlet(move |_: &[f64; 2], _| s))
        .with("x+", Dirichlet(move |_: &[f64; 2], _| s));
    let hyp = HyperbolicOperator::new(&space, euler, Hllc::default(), WeakForm, bcs).unwrap();
    let u = space.project(|_| s);
    let mut semi = Semidiscretization::from_operator(space, hyp);
    let f = semi.boundary_fluxes(&u, 0.0).unwrap();
    let out = f.total("x+").unwrap();
    let inflow = f.total("x-").unwrap();
    let expected = [1.2 * 100.0 * 0.5, (1.2 * 1e4 + 1e5) * 0.5, 0.0, (s[3] + 1e5) * 100.0 * 0.5];
    for k in 0..4 {
        assert!((out[k] - expected[k]).abs() < 1e-12 * expected[k].abs().max(1.0), "{k}: {out:?}");
        assert!((inflow[k] + expected[k]).abs() < 1e-12 * expected[k].abs().max(1.0), "{k}: {inflow:?}");
    }
    let net = f.net();
    // Round-off against the magnitude of the flux of each equation (the
    // y-momentum flux is p n_y: zero up to the round-off of p).
    let scale = [expected[0], expected[1], expected[1], expected[3]];
    assert!(net.iter().zip(&scale).all(|(n, e)| n.abs() < 1e-15 * e * 100.0), "{net:?}");
}

/// Linear ρ, v and T (so the lifted gradients are exact): ρ = r0 + r·x,
/// v_k = v0_k + V_k·x, T = t0 + τ·x.
#[derive(Clone, Copy)]
struct Linear {
    r0: f64,
    r: [f64; 2],
    v0: [f64; 2],
    v: [[f64; 2]; 2],
    t0: f64,
    tau: [f64; 2],
}

impl Linear {
    fn prim(&self, x: &[f64; 2]) -> (f64, [f64; 2], f64) {
        let dot = |a: &[f64; 2]| a[0] * x[0] + a[1] * x[1];
        (self.r0 + dot(&self.r), std::array::from_fn(|k| self.v0[k] + dot(&self.v[k])), self.t0 + dot(&self.tau))
    }
    fn state(&self, x: &[f64; 2]) -> [f64; 4] {
        let (rho, v, t) = self.prim(x);
        prim(rho, v, rho * IdealGas::AIR.gas_constant() * t)
    }
    /// The expected fields at `x` from the analytic gradients.
    fn expected(&self, x: &[f64; 2], length: f64) -> [f64; 8] {
        let gas = IdealGas::AIR;
        let (r, gamma) = (gas.gas_constant(), gas.gamma());
        let (rho, v, t) = self.prim(x);
        let p = rho * r * t;
        let a = (gamma * r * t).sqrt();
        let speed = (v[0] * v[0] + v[1] * v[1]).sqrt();
        let mu = kinspray::gas::ViscosityLaw::viscosity(&Keyes::AIR, t).unwrap();
        let lambda = mean_free_path(mu, p, r, t).unwrap();
        let norm = |g: [f64; 2]| (g[0] * g[0] + g[1] * g[1]).sqrt();
        // grad |v| = (v_k dv_k/dx_d) / |v|; at rest the Frobenius norm of grad v.
        let speed_gradient = if speed > 0.0 {
            norm(std::array::from_fn(|d| (v[0] * self.v[0][d] + v[1] * self.v[1][d]) / speed))
        } else {
            (self.v.iter().flatten().map(|g| g * g).sum::<f64>()).sqrt()
        };
        let kn_gl = lambda * (norm(self.r) / rho).max(norm(self.tau) / t).max(speed_gradient / speed.max(a));
        let c_mean = (8.0 * r * t / std::f64::consts::PI).sqrt();
        let bird = lambda * (v[0] * self.r[0] + v[1] * self.r[1]).abs() / (c_mean * rho);
        [p, t, speed / a, mu, lambda, lambda / length, kn_gl, bird]
    }
}

/// The nodal fields against their formulas at every node, for linear
/// fields in which each term of the gradient-length Knudsen number
/// dominates in turn (density, temperature, speed, and a flow at rest on a
/// line, where the speed gradient is the Frobenius norm), with both velocity
/// components and a density gradient across the flow (so a transposed
/// gradient in Bird's parameter shows); Keyes' viscosity at 30–70 K; the
/// sampler interpolates them; bad input refused.
#[test]
fn flow_fields_follow_their_formulas() {
    let cases = [
        // density dominates
        Linear {
            r0: 1e-3,
            r: [1e-3, 4e-4],
            v0: [300.0, 50.0],
            v: [[0.0, 200.0], [80.0, 0.0]],
            t0: 40.0,
            tau: [20.0, 5.0],
        },
        // temperature dominates
        Linear {
            r0: 1e-3,
            r: [1e-5, 2e-5],
            v0: [300.0, 50.0],
            v: [[10.0, 20.0], [5.0, 0.0]],
            t0: 40.0,
            tau: [30.0, 10.0],
        },
        // speed dominates
        Linear {
            r0: 1e-3,
            r: [1e-5, 3e-5],
            v0: [300.0, 100.0],
            v: [[500.0, 2000.0], [1000.0, 0.0]],
            t0: 40.0,
            tau: [1.0, 2.0],
        },
        // at rest on x = 0.5 (a line of element-boundary nodes)
        Linear {
            r0: 1e-3,
            r: [1e-5, 1e-5],
            v0: [-1000.0, 0.0],
            v: [[2000.0, 0.0], [0.0, 0.0]],
            t0: 40.0,
            tau: [1.0, 1.0],
        },
    ];
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [4, 4], [false, false]).build().unwrap();
    let space =
        DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let ns = NavierStokes::<2, _>::new(IdealGas::AIR, PR, Keyes::AIR).unwrap();
    let length = 2e-3;
    let mut dominant = [0usize; 3];
    for (c, case) in cases.iter().enumerate() {
        let case = *case;
        let bcs = BoundaryConditions::new()
            .with_all(space.boundary_tags(), || Dirichlet(move |x: &[f64; 2], _| case.state(x)));
        let u = space.project(|x| case.state(x));
        let ff = FlowFields::compute(&space, &ns, bcs, &u, 0.0, length).unwrap();
        let nodal = ff.nodal();
        let mut at_rest = 0;
        for (i, x) in space.node_coordinates().iter().enumerate() {
            let e = case.expected(x, length);
            for k in 0..8 {
                let tol = 1e-9 * e[k].abs() + 1e-300;
                assert!(
                    (nodal[i][k] - e[k]).abs() <= tol,
                    "case {c}, node {i}, {}: {} vs {}",
                    FLOW_FIELD_NAMES[k],
                    nodal[i][k],
                    e[k]
                );
            }
            let (rho, v, t) = case.prim(x);
            let (r, tau) = (case.r, case.tau);
            let terms =
                [(r[0] * r[0] + r[1] * r[1]).sqrt() / rho, (tau[0] * tau[0] + tau[1] * tau[1]).sqrt() / t, e[6] / e[4]];
            if terms[2] > terms[0].max(terms[1]) {
                dominant[2] += 1;
            } else if terms[1] > terms[0] {
                dominant[1] += 1;
            } else {
                dominant[0] += 1;
            }
            if v == [0.0, 0.0] {
                at_rest += 1;
            }
        }
        if c == 3 {
            assert!(at_rest > 0, "no node at rest");
        }
        // The sampler interpolates the nodal fields (quadratic interpolation
        // of non-polynomial fields: 2e-3 between the nodes).
        let sampler = Sampler::new(&space);
        let x = [0.3, 0.7];
        let at = sampler.sample(&nodal, &x).unwrap().unwrap();
        let e = case.expected(&x, length);
        for k in [0, 1, 3, 4, 5] {
            assert!((at[k] - e[k]).abs() < 2e-3 * e[k].abs(), "case {c} at {x:?}: {}", FLOW_FIELD_NAMES[k]);
        }
    }
    assert!(dominant.iter().all(|&d| d > 0), "every Kn_GL term dominates somewhere: {dominant:?}");
    let case = cases[0];
    let bcs =
        BoundaryConditions::new().with_all(space.boundary_tags(), || Dirichlet(move |x: &[f64; 2], _| case.state(x)));
    let u = space.project(|x| case.state(x));
    assert!(FlowFields::compute(&space, &ns, bcs.clone(), &u, 0.0, length).unwrap().column("nonsense").is_none());
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = FlowFields::compute(&space, &ns, bcs.clone(), &u, 0.0, bad).unwrap_err();
        assert!(matches!(e, DgError::InvalidParameter { field: "reference_length", .. }), "{e}");
    }
    let mut bad_u = u.clone();
    bad_u[5][0] = -1.0;
    assert!(matches!(
        FlowFields::compute(&space, &ns, bcs.clone(), &bad_u, 0.0, length),
        Err(DgError::InvalidState { element: 0, node: 5, .. })
    ));
    assert!(matches!(
        FlowFields::compute(&space, &ns, bcs.clone(), &u[1..], 0.0, length),
        Err(DgError::SizeMismatch { .. })
    ));
    // A missing boundary condition and degree 0 (a law with other than D + 2
    // variables does not compile: `Euler` asserts it).
    let partial = BoundaryConditions::new().with("x-", Dirichlet(move |x: &[f64; 2], _| case.state(x)));
    assert!(matches!(
        FlowFields::compute(&space, &ns, partial, &u, 0.0, length),
        Err(DgError::MissingBoundaryCondition { .. })
    ));
    let fv = DgSpace::new(&m, DgParams { degree: 0, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let u0 = fv.project(|x| case.state(x));
    assert!(matches!(
        FlowFields::compute(&fv, &ns, bcs, &u0, 0.0, length),
        Err(DgError::InvalidParameter { field: "degree", .. })
    ));
}
