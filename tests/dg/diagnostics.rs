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
    let m = CartesianMesh::<3>::new([0.0; 3], [1.0, 2.0, 3.0], [2, 2, 2], [false; 3]).build().unwrap();
    let space = DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial }).unwrap();
    let zero = vec![[0.0; 1]; space.n_boundary_faces() * space.nodes_per_face()];
    let f = BoundaryFluxes::from_scaled(&space, &zero).unwrap();
    for (tag, expected) in [("x-", 6.0), ("y+", 3.0), ("z-", 2.0)] {
        let area: f64 = f.points_of(tag).unwrap().map(|p| p.area).sum();
        assert!((area - expected).abs() < 1e-13, "{tag}: {area}");
    }
    assert!(matches!(BoundaryFluxes::from_scaled(&space, &zero[1..]), Err(DgError::SizeMismatch { .. })));
}

/// Discrete conservation: d/dt of the total of every variable equals minus
/// the net outward boundary flux to round-off, for a state far from steady
/// (Couette plus a smooth disturbance), with the viscous and inviscid
/// boundary terms both in play, on a perturbed mesh.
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
        let net = f.net();
        // Scales: the total momentum flux through a wall ~ p·2H = 0.2 N/m,
        // the energy change ~ the viscous work; round-off is ~1e-15 of the
        // largest term per node times the node count.
        let scale = [1e-12, 0.2, 0.2, 0.2 * U];
        for k in 0..4 {
            assert!(
                (change[k] + net[k]).abs() < 1e-12 * scale[k].max(1.0),
                "{perturbed} {k}: {} vs {}",
                change[k],
                -net[k]
            );
        }
        assert!(net[2].abs() > 1e-3, "the test state is far from steady: {net:?}");
    }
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
    let space = DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Serial }).unwrap();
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

/// The nodal fields against their formulas for a flow with linear density,
/// velocity and temperature (so the lifted gradients are exact), Keyes'
/// viscosity at 40–60 K; evaluated through the sampler; bad input refused.
#[test]
fn flow_fields_follow_their_formulas() {
    let gas = IdealGas::AIR;
    let (r, gamma) = (gas.gas_constant(), gas.gamma());
    let field = move |x: &[f64; 2]| {
        let (rho, vx, t) = (1e-3 * (1.0 + x[0]), 300.0 + 200.0 * x[1], 40.0 + 20.0 * x[0]);
        prim(rho, [vx, 0.0], rho * r * t)
    };
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [4, 4], [false, false]).build().unwrap();
    let space = DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial }).unwrap();
    let ns = NavierStokes::<2, _>::new(gas, PR, Keyes::AIR).unwrap();
    let bcs = BoundaryConditions::new().with_all(space.boundary_tags(), || Dirichlet(move |x: &[f64; 2], _| field(x)));
    let u = space.project(field);
    let length = 2e-3;
    let ff = FlowFields::compute(&space, &ns, bcs.clone(), &u, 0.0, length).unwrap();
    let sampler = Sampler::new(&space);
    let nodal = ff.nodal();
    let x = [0.3, 0.7];
    let at = sampler.sample(&nodal, &x).unwrap().unwrap();
    let (rho, vx, t): (f64, f64, f64) = (1e-3 * 1.3, 300.0 + 140.0, 40.0 + 6.0);
    let p = rho * r * t;
    let a = (gamma * r * t).sqrt();
    let mu = kinspray::gas::ViscosityLaw::viscosity(&Keyes::AIR, t).unwrap();
    let lambda = mean_free_path(mu, p, r, t).unwrap();
    // |grad rho|/rho = 1/1.3, |grad T|/T = 20/46, |grad |v|| / |v| = 200/440.
    let kn_gl = lambda * (1.0f64 / 1.3).max(20.0 / 46.0).max(200.0 / 440.0);
    let bird = lambda * (vx * 1e-3).abs() / ((8.0 * r * t / std::f64::consts::PI).sqrt() * rho);
    let expected = [p, t, vx / a, mu, lambda, lambda / length, kn_gl, bird];
    for k in 0..8 {
        // Quadratic interpolation of non-polynomial fields (p, μ, λ) between the nodes.
        assert!(
            (at[k] - expected[k]).abs() < 2e-3 * expected[k].abs(),
            "{}: {} vs {}",
            FLOW_FIELD_NAMES[k],
            at[k],
            expected[k]
        );
    }
    // At the nodes the formulas hold to round-off.
    let node = 7;
    let xi = space.node_coordinates()[node];
    let ti = 40.0 + 20.0 * xi[0];
    assert!((ff.column("temperature").unwrap()[node] - ti).abs() < 1e-12 * ti);
    let b = ff.column("bird_breakdown").unwrap()[node];
    let (ri, vi) = (1e-3 * (1.0 + xi[0]), 300.0 + 200.0 * xi[1]);
    let mui = kinspray::gas::ViscosityLaw::viscosity(&Keyes::AIR, ti).unwrap();
    let li = mean_free_path(mui, ri * r * ti, r, ti).unwrap();
    let bi = li * vi * 1e-3 / ((8.0 * r * ti / std::f64::consts::PI).sqrt() * ri);
    assert!((b - bi).abs() < 1e-9 * bi, "{b} vs {bi}");
    assert!(ff.column("nonsense").is_none());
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
    assert!(matches!(FlowFields::compute(&space, &ns, bcs, &u[1..], 0.0, length), Err(DgError::SizeMismatch { .. })));
}
