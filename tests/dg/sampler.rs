//! Point location and evaluation of DG fields (`dg::Sampler`): exact
//! reproduction of polynomials the element space contains, the inverse map on
//! perturbed (non-affine) meshes, the interpolation order N + 1 on three
//! resolutions, and points outside the mesh.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, Sampler, WeakForm};
use kinspray::equations::LinearAdvection;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::Upwind;
use kinspray::verify::least_squares_order;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

type Scalar<const D: usize> = Dg<D, 1, LinearAdvection<D>, Upwind, WeakForm>;

fn dg<const D: usize>(mesh: &UnstructuredMesh<D>, degree: usize) -> Scalar<D> {
    let law = LinearAdvection::new([1.0; D]);
    Dg::new(mesh, law, Upwind, WeakForm, BoundaryConditions::new(), DgParams { degree, ..Default::default() }).unwrap()
}

fn bounded(mesh: &UnstructuredMesh<2>, degree: usize) -> Scalar<2> {
    let bcs =
        ["x-", "x+", "y-", "y+"].iter().fold(BoundaryConditions::new(), |b, t| b.with(t, kinspray::dg::Extrapolation));
    let params = DgParams { degree, ..Default::default() };
    Dg::new(mesh, LinearAdvection::new([1.0; 2]), Upwind, WeakForm, bcs, params).unwrap()
}

fn points<const D: usize>(k: usize, lo: f64, hi: f64, seed: u64) -> Vec<[f64; D]> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..k).map(|_| std::array::from_fn(|_| lo + (hi - lo) * rng.random::<f64>())).collect()
}

#[test]
fn polynomials_of_the_element_space_are_reproduced_exactly() {
    // Affine (non-uniform Cartesian) elements: tensor polynomials of degree <= N in x are in the space.
    let mesh = CartesianMesh::<2>::new([-1.0, 0.0], [2.0, 1.5], [3, 4], [true, true]).build().unwrap();
    let d = dg(&mesh, 3);
    let p =
        |x: &[f64; 2]| 1.0 + x[0] - 2.0 * x[1] + x[0] * x[0] * x[1] - 0.5 * x[0].powi(3) + x[1].powi(3) * x[0].powi(2);
    let u = d.project(|x| [p(x)]);
    let s = Sampler::new(d.space());
    for x in points::<2>(500, 0.0, 1.0, 1).iter().map(|q| [-1.0 + 3.0 * q[0], 1.5 * q[1]]) {
        let v = s.sample(&u, &x).unwrap().expect("inside")[0];
        assert!((v - p(&x)).abs() <= 1e-12 * (1.0 + p(&x).abs()), "at {x:?}: {v} vs {}", p(&x));
    }
    let mesh = CartesianMesh::<3>::new([0.0; 3], [1.0, 2.0, 0.5], [2, 3, 2], [true; 3]).build().unwrap();
    let d = dg(&mesh, 2);
    let q = |x: &[f64; 3]| x[0] * x[0] * x[1] - x[2] * x[1] * x[1] + 3.0 * x[0] * x[1] * x[2];
    let u = d.project(|x| [q(x)]);
    let s = Sampler::new(d.space());
    for x in points::<3>(300, 0.0, 1.0, 2).iter().map(|r| [r[0], 2.0 * r[1], 0.5 * r[2]]) {
        assert!((s.sample(&u, &x).unwrap().unwrap()[0] - q(&x)).abs() <= 1e-12);
    }
}

#[test]
fn the_inverse_map_is_exact_on_perturbed_meshes() {
    // Sampling the coordinate field returns the point itself: locate() solved x(xi) = x.
    let mut mesh2 = CartesianMesh::<2>::cube(0.0, 1.0, 6, true).build().unwrap();
    mesh2.perturb(0.25, 5).unwrap();
    for degree in [1, 3, 5] {
        let d = dg(&mesh2, degree);
        let s = Sampler::new(d.space());
        let coords: Vec<[f64; 2]> = d.space().node_coordinates().to_vec();
        for x in points::<2>(400, 0.0, 1.0, 3) {
            let at = s.locate(&x).expect("inside");
            assert!(at.reference.iter().all(|v| v.abs() <= 1.0));
            let back = s.evaluate(&coords, &at).unwrap();
            assert!(
                (back[0] - x[0]).abs() < 1e-12 && (back[1] - x[1]).abs() < 1e-12,
                "N = {degree}: {x:?} -> {back:?}"
            );
        }
        // Nodes, including element corners shared by four elements, are found.
        for x in coords.iter().step_by(7) {
            assert!(s.locate(x).is_some(), "node {x:?} not found");
        }
    }
    let mut mesh3 = CartesianMesh::<3>::cube(0.0, 1.0, 3, true).build().unwrap();
    mesh3.perturb(0.2, 9).unwrap();
    let d = dg(&mesh3, 2);
    let s = Sampler::new(d.space());
    let coords: Vec<[f64; 3]> = d.space().node_coordinates().to_vec();
    for x in points::<3>(300, 0.0, 1.0, 4) {
        let back = s.evaluate(&coords, &s.locate(&x).expect("inside")).unwrap();
        assert!((0..3).all(|c| (back[c] - x[c]).abs() < 1e-12), "{x:?} -> {back:?}");
    }
}

#[test]
fn interpolation_converges_at_order_n_plus_one_on_three_resolutions() {
    // A perturbed coarse mesh refined uniformly; max error of the sampled
    // interpolant of a smooth field at fixed random points. Required: N + 1 - 0.2.
    let f = |x: &[f64; 2]| (2.0 * x[0]).sin() * (1.5 * x[1] + 0.3).cos();
    let probe = points::<2>(300, 0.02, 0.98, 6);
    for degree in [1, 2, 3] {
        let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, 3, false).build().unwrap();
        mesh.perturb(0.2, 8).unwrap();
        let mut errors = Vec::new();
        let mut h = Vec::new();
        for level in 0..4 {
            if level > 0 {
                mesh = mesh.refine_uniform().unwrap();
            }
            let d = bounded(&mesh, degree);
            let u = d.project(|x| [f(x)]);
            let s = Sampler::new(d.space());
            let e = probe.iter().map(|x| (s.sample(&u, x).unwrap().unwrap()[0] - f(x)).abs()).fold(0.0, f64::max);
            errors.push(e);
            h.push(1.0 / (3 << level) as f64);
        }
        let order = least_squares_order(&h[1..], &errors[1..]);
        assert!(order >= degree as f64 + 1.0 - 0.2, "N = {degree}: order {order:.2}, errors {errors:?}");
    }
}

#[test]
fn points_outside_the_mesh_are_none() {
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 4, false).build().unwrap();
    let d = bounded(&mesh, 3);
    let s = Sampler::new(d.space());
    let u = d.project(|x| [x[0]]);
    for x in [[-0.01, 0.5], [0.5, 1.01], [2.0, 2.0], [f64::NAN, 0.5], [0.5, f64::INFINITY]] {
        assert!(s.sample(&u, &x).unwrap().is_none(), "{x:?}");
    }
    // The boundary itself belongs to the mesh.
    for x in [[0.0, 0.5], [1.0, 1.0], [0.25, 0.0]] {
        assert!((s.sample(&u, &x).unwrap().expect("on the boundary")[0] - x[0]).abs() < 1e-13);
    }
}

/// Small elements far from the origin: every point of the mesh is located
/// and evaluated exactly (a linear field). Newton's step there stalls at the
/// rounding of the coordinates (ξ resolution ~3e-13 for h = 0.02 m at
/// x = −5 m), which an absolute step tolerance of 1e-13 used to reject: 492
/// of 100 000 points were "outside the mesh" before the fix.
#[test]
fn points_are_found_in_small_elements_far_from_the_origin() {
    use kinspray::dg::DgSpace;
    let mesh = CartesianMesh::<1>::cube(-5.0, 5.0, 512, false).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let s = Sampler::new(&space);
    let u: Vec<[f64; 1]> = space.project(|x| [2.0 + 3.0 * x[0]]);
    for k in 0..100_000 {
        let x = -5.0 + 10.0 * (k as f64 + 0.5) / 100_000.0;
        let v = s.sample(&u, &[x]).unwrap().unwrap_or_else(|| panic!("{x} not located"));
        assert!((v[0] - (2.0 + 3.0 * x)).abs() < 1e-12, "{x}: {}", v[0]);
    }
    // 2-D: 1 mm elements 1 m from the origin.
    let mesh = CartesianMesh::<2>::new([1.0, 1.0], [1.064, 1.064], [64, 64], [false, false]).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 4, ..Default::default() }).unwrap();
    let s = Sampler::new(&space);
    for k in 0..20_000 {
        let x = [1.0 + 0.064 * ((k as f64 * 0.6180339887) % 1.0), 1.0 + 0.064 * ((k as f64 * 0.41421356) % 1.0)];
        assert!(s.locate(&x).is_some(), "{x:?} not located");
    }
}

/// Degree 0: the single node (the element centre) cannot describe the element,
/// so points are located by the multilinear map of its vertices, the same map
/// as degree 1 on these straight-sided meshes, and the value is the element's
/// constant, on both node sets. Before the fix every point was "outside".
#[test]
fn degree_zero_locates_points_by_the_vertices_and_returns_the_element_constant() {
    use kinspray::dg::{DgSpace, NodeSet};
    fn check<const D: usize>(mesh: &UnstructuredMesh<D>, seed: u64) {
        let linear = Sampler::new(&DgSpace::new(mesh, DgParams { degree: 1, ..Default::default() }).unwrap());
        for nodes in [NodeSet::GaussLobatto, NodeSet::GaussLegendre] {
            let space = DgSpace::new(mesh, DgParams { degree: 0, nodes, ..Default::default() }).unwrap();
            let s = Sampler::new(&space);
            let u: Vec<[f64; 1]> = (0..space.n_elements()).map(|e| [e as f64]).collect();
            for x in points::<D>(300, 0.0, 1.0, seed) {
                let at = s.locate(&x).unwrap_or_else(|| panic!("D = {D}, {nodes:?}: {x:?} not located"));
                // The same map, boxes and Newton steps as degree 1: the same location, bitwise.
                assert_eq!(Some(at), linear.locate(&x), "D = {D}, {nodes:?}: {x:?}");
                assert_eq!(s.sample(&u, &x).unwrap(), Some([at.element as f64]));
            }
            // The element centre (the node) and the corners are found too.
            assert!(space.node_coordinates().iter().all(|x| s.locate(x).is_some()));
            assert!(s.locate(&[0.0; D]).is_some() && s.locate(&[1.0; D]).is_some());
        }
    }
    check(&CartesianMesh::<1>::cube(0.0, 1.0, 17, false).build().unwrap(), 11);
    let mut mesh2 = CartesianMesh::<2>::cube(0.0, 1.0, 6, true).build().unwrap();
    mesh2.perturb(0.25, 5).unwrap();
    check(&mesh2, 12);
    let mut mesh3 = CartesianMesh::<3>::cube(0.0, 1.0, 3, true).build().unwrap();
    mesh3.perturb(0.2, 9).unwrap();
    check(&mesh3, 13);
}
