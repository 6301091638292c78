//! The second-order (parabolic) operator: observed orders of BR1 and LDG on
//! advection–diffusion with an exact solution, the step limit, degree 0 and
//! size checks.

use kinspray::dg::{
    Accumulate, BoundaryConditions, DgError, DgParams, DgSpace, Dirichlet, HyperbolicOperator, ParabolicOperator,
    Parallelism, Semidiscretization, SpatialOperator, ViscousScheme, WeakForm,
};
use kinspray::equations::AdvectionDiffusion;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::ode::LowStorageRk;
use kinspray::riemann::Upwind;
use kinspray::verify::least_squares_order;
use std::f64::consts::PI;

const NU: f64 = 0.05;
const A: [f64; 2] = [0.8, -0.4];

/// $u = 1 + \tfrac12\sin(\pi(x - a_x t))\sin(\pi(y - a_y t))e^{-2\nu\pi^2 t}$ solves
/// $u_t + \mathbf a\cdot\nabla u = \nu\Delta u$ on the periodic $[-1, 1]^2$.
fn exact(a: [f64; 2], x: &[f64; 2], t: f64) -> [f64; 1] {
    let decay = (-2.0 * NU * PI * PI * t).exp();
    [1.0 + 0.5 * (PI * (x[0] - a[0] * t)).sin() * (PI * (x[1] - a[1] * t)).sin() * decay]
}

fn mesh(n: usize, periodic: bool) -> UnstructuredMesh<2> {
    CartesianMesh::<2>::cube(-1.0, 1.0, n, periodic).build().unwrap()
}

/// L2 error at t = 0.2 on an n × n mesh at degree `degree` (Dirichlet data
/// from the exact solution on a bounded mesh).
fn l2_error(a: [f64; 2], n: usize, degree: usize, scheme: ViscousScheme, periodic: bool) -> f64 {
    let m = mesh(n, periodic);
    let space = DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let law = AdvectionDiffusion::new(a, NU).unwrap();
    let bcs = if periodic {
        BoundaryConditions::new()
    } else {
        BoundaryConditions::new().with_all(m.boundary_tags(), || Dirichlet(move |x: &[f64; 2], t| exact(a, x, t)))
    };
    let hyp = HyperbolicOperator::new(&space, law, Upwind, WeakForm, bcs.clone()).unwrap();
    let par = ParabolicOperator::new(&space, law, scheme, bcs).unwrap();
    let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(par);
    let u0 = semi.project(|x| exact(a, x, 0.0));
    let t_end = 0.2;
    let dt = semi.max_dt(&u0, 0.0, 0.5).unwrap();
    let mut y: Vec<f64> = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
    rk.integrate(&mut semi, &mut y, 0.0, t_end, dt, None).unwrap();
    let u: Vec<[f64; 1]> = y.iter().map(|v| [*v]).collect();
    semi.space().errors(&u, t_end, |x, t| exact(a, x, t)).unwrap().l2[0]
}

/// The observed L2 order on `cells` (least squares) against the expected
/// one: N + 1, except BR1 at odd N >= 3, which converges at order N for
/// diffusion (measured here: pairwise 2.99, 2.99 at N = 3 on 8 → 16 → 32;
/// the odd/even behaviour of central fluxes recalled from Kirby &
/// Karniadakis 2005, J. Sci. Comput. 22:385, not checked in the paper;
/// Trixi.jl's documentation warns of reduced BR1 convergence for
/// diffusion-dominated problems; `docs/theory/navier-stokes.md`).
fn check_order(a: [f64; 2], degree: usize, scheme: ViscousScheme, periodic: bool, cells: &[usize]) -> (f64, Vec<f64>) {
    let e: Vec<f64> = cells.iter().map(|&n| l2_error(a, n, degree, scheme, periodic)).collect();
    let h: Vec<f64> = cells.iter().map(|&n| 2.0 / n as f64).collect();
    let order = least_squares_order(&h, &e);
    let expected = expected_order(degree, scheme);
    assert!(order >= expected - 0.2, "{scheme} N = {degree}: order {order:.2} < {expected} - 0.2, errors {e:?}");
    (order, e)
}

fn expected_order(degree: usize, scheme: ViscousScheme) -> f64 {
    let odd_br1 = scheme == ViscousScheme::Br1 && degree % 2 == 1 && degree >= 3;
    if odd_br1 { degree as f64 } else { degree as f64 + 1.0 }
}

/// Levels whose finest three are asymptotic (pairwise orders within 0.1 of
/// the fit): LDG at N = 2 is pre-asymptotic below 16 cells (2.48 on 8 → 16).
const LEVELS: [(usize, [usize; 3]); 4] = [(1, [16, 32, 64]), (2, [16, 32, 64]), (3, [8, 16, 32]), (4, [8, 16, 32])];

/// Pure diffusion on the periodic square: LDG at N + 1 for N = 1–4, BR1 at
/// N + 1 for N = 1, 2, 4 and N for N = 3; errors pinned (relative 1e-6).
#[test]
fn diffusion_converges_at_the_order_of_each_scheme() {
    // Reference L2 errors on the finest level, from this run (regenerate
    // only with an intended numerical change).
    let pinned = [
        (ViscousScheme::Br1, [6.293996746503e-4, 4.337895881873e-6, 1.884109301355e-6, 3.178712683578e-9]),
        (ViscousScheme::Ldg, [9.276666445546e-4, 6.707744781883e-6, 5.743343055686e-7, 5.250998878848e-9]),
    ];
    for (scheme, reference) in pinned {
        for (k, (degree, cells)) in LEVELS.iter().enumerate() {
            let (order, e) = check_order([0.0, 0.0], *degree, scheme, true, cells);
            let finest = *e.last().unwrap();
            eprintln!("diffusion {scheme} N={degree}: order {order:.3}, finest {finest:.12e}");
            {
                assert!(
                    (finest / reference[k] - 1.0).abs() < 1e-6,
                    "{scheme} N={degree}: {finest:e} vs {:e}",
                    reference[k]
                );
            }
        }
    }
}

/// Advection–diffusion with Dirichlet data on the bounded square, the same orders.
#[test]
fn advection_diffusion_with_dirichlet_boundaries_converges() {
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        for (degree, cells) in LEVELS.iter().take(3) {
            check_order(A, *degree, scheme, false, cells);
        }
    }
}

/// A constant state has no viscous term, on a perturbed mesh too.
#[test]
fn constant_state_has_zero_viscous_term() {
    let mut m = mesh(4, false);
    m.perturb(0.2, 7).unwrap();
    let space =
        DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Rayon, ..Default::default() }).unwrap();
    let law = AdvectionDiffusion::new(A, 1.0).unwrap();
    let bcs = BoundaryConditions::new().with_all(m.boundary_tags(), || Dirichlet(|_: &[f64; 2], _| [2.5]));
    let mut par = ParabolicOperator::new(&space, law, ViscousScheme::Br1, bcs).unwrap();
    let u = space.project(|_| [2.5]);
    let mut du = vec![[1.0]; u.len()];
    par.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap();
    // Round-off of terms of size nu u (N+1)^4 / h^2 ~ 1e4 (h = 0.5, N = 3).
    let worst = du.iter().map(|d| d[0].abs()).fold(0.0, f64::max);
    assert!(worst < 1e-10, "{worst:e}");
}

/// Degree 0 is refused with an error naming the degree; a space of another
/// shape and slices of another length are refused.
#[test]
fn degree_zero_and_mismatched_sizes_are_refused() {
    let law = AdvectionDiffusion::new(A, NU).unwrap();
    let m = mesh(4, true);
    let s0 = DgSpace::new(&m, DgParams { degree: 0, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let err = ParabolicOperator::new(&s0, law, ViscousScheme::Br1, BoundaryConditions::new()).err().unwrap();
    assert!(matches!(err, DgError::InvalidParameter { field: "degree", .. }), "{err}");
    let s2 = DgSpace::new(&m, DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let mut par = ParabolicOperator::new(&s2, law, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let u = s2.project(|x| exact(A, x, 0.0));
    let mut du = vec![[0.0]; u.len() - 1];
    assert!(matches!(
        par.apply(&s2, &u, 0.0, &mut du, Accumulate::Overwrite),
        Err(DgError::SizeMismatch { what: "du", .. })
    ));
    let s3 = DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let u3 = s3.project(|x| exact(A, x, 0.0));
    let mut du3 = vec![[0.0]; u3.len()];
    assert!(par.apply(&s3, &u3, 0.0, &mut du3, Accumulate::Overwrite).is_err());
    let mut dt = vec![0.0; 3];
    assert!(matches!(par.element_dt(&s2, &u, 0.0, 0.5, &mut dt), Err(DgError::SizeMismatch { what: "dt", .. })));
}

/// The step limit is FLEXI's form with alpha_v(N): on a uniform mesh of
/// spacing h, dt = cfl alpha_v h^2 / ((2N+1)^2 D nu); the element-local limit
/// equals it on every element of a uniform mesh.
#[test]
fn viscous_step_limit_and_element_steps() {
    let law = AdvectionDiffusion::new(A, NU).unwrap();
    let m = mesh(8, true);
    let space =
        DgSpace::new(&m, DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let par = ParabolicOperator::new(&space, law, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let u = space.project(|x| exact(A, x, 0.0));
    let dt = par.max_dt(&space, &u, 0.0, 0.7).unwrap();
    let h: f64 = 0.25;
    let expected = 0.7 * kinspray::dg::viscous_step_factor(3) * h * h / (49.0 * 2.0 * NU);
    assert!((dt / expected - 1.0).abs() < 1e-12, "{dt} vs {expected}");
    let mut local = vec![0.0; space.n_elements()];
    par.element_dt(&space, &u, 0.0, 0.7, &mut local).unwrap();
    assert!(local.iter().all(|d| (d / dt - 1.0).abs() < 1e-12));
    assert!(par.max_dt(&space, &u, 0.0, -1.0).is_err());
}

/// Serial and parallel evaluation give the same right-hand side bit for bit.
#[test]
fn serial_and_parallel_agree() {
    let law = AdvectionDiffusion::new(A, NU).unwrap();
    let mut m = mesh(5, false);
    m.perturb(0.15, 3).unwrap();
    let bcs = BoundaryConditions::new().with_all(m.boundary_tags(), || Dirichlet(|x: &[f64; 2], t| exact(A, x, t)));
    let mut out = Vec::new();
    for p in [Parallelism::Serial, Parallelism::Rayon] {
        let space = DgSpace::new(&m, DgParams { degree: 4, parallelism: p, ..Default::default() }).unwrap();
        let mut par = ParabolicOperator::new(&space, law, ViscousScheme::Ldg, bcs.clone()).unwrap();
        let u = space.project(|x| exact(A, x, 0.1));
        let mut du = vec![[0.0]; u.len()];
        par.apply(&space, &u, 0.1, &mut du, Accumulate::Overwrite).unwrap();
        out.push(du);
    }
    assert_eq!(out[0], out[1]);
}

/// LDG's boundary penalty, exactly: for $u = \alpha + \beta x + \gamma y$ on
/// anisotropic elements ($h_x = 0.5$, $h_y = 0.2$) with Dirichlet data
/// offset by $\delta$ ($g = u + \delta$), the lifted gradient at a face node
/// of `x+` is $\beta + N(N+1)\delta/h_x$ (the lifting $1/w_N$ of the jump,
/// $w_N = 2/(N(N+1))$), so the outward flux there is
/// $-K(\beta + N(N+1)\delta/h_x)$ with BR1 and
/// $-K(\beta + (N(N+1) + 1)\delta/h_x)$ with LDG, whose penalty is
/// $C_{11}(g - u^-) = \delta/h_n$ with $h_n = h_x$ the element's thickness
/// along the normal (not $h_y$); the same on `y+` with $\gamma$ and $h_y$.
/// Without the offset both schemes give the exact $-K\beta$.
#[test]
fn ldg_boundary_penalty_is_the_jump_over_the_normal_thickness() {
    let (k, alpha, beta, gamma) = (0.3, 2.0, 0.7, -1.1);
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.5, 0.4], [3, 2], [false, false]).build().unwrap();
    let (hx, hy) = (0.5, 0.2);
    for degree in 1..=3 {
        let nn1 = (degree * (degree + 1)) as f64;
        for delta in [0.0, 1e-3] {
            for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
                let space =
                    DgSpace::new(&m, DgParams { degree, parallelism: Parallelism::Serial, ..Default::default() })
                        .unwrap();
                let law = AdvectionDiffusion::new([0.0, 0.0], k).unwrap();
                let exact = move |x: &[f64; 2]| alpha + beta * x[0] + gamma * x[1];
                let bcs = BoundaryConditions::new()
                    .with_all(m.boundary_tags(), || Dirichlet(move |x: &[f64; 2], _| [exact(x) + delta]));
                let hyp = HyperbolicOperator::new(&space, law, Upwind, WeakForm, bcs.clone()).unwrap();
                let par = ParabolicOperator::new(&space, law, scheme, bcs).unwrap();
                let mut semi = Semidiscretization::from_operator(space, hyp).with_operator(par);
                let u = semi.project(|x| [exact(x)]);
                let f = semi.boundary_fluxes(&u, 0.0).unwrap();
                let extra = if scheme == ViscousScheme::Ldg { 1.0 } else { 0.0 };
                for (tag, slope, h) in [("x+", beta, hx), ("y+", gamma, hy)] {
                    let expected = -k * (slope + (nn1 + extra) * delta / h);
                    for p in f.points_of(tag).unwrap() {
                        // Corner nodes carry the other direction's lifting in the other gradient component only.
                        assert!(
                            (p.flux[0] - expected).abs() < 1e-12,
                            "{scheme} N={degree} delta={delta} {tag} at {:?}: {} vs {expected}",
                            p.x,
                            p.flux[0]
                        );
                    }
                }
            }
        }
    }
}
