//! The DGSEM on Gauss–Legendre nodes (issue #12): discrete conservation,
//! free-stream geometry, refusals of the parts that need Gauss–Lobatto
//! nodes, the error for an inadmissible interpolated face state, point
//! sampling, checkpoint fingerprints and the scene setting. Orders and
//! pinned errors: the `gauss-legendre` quick tier (tests/quick_tier.rs);
//! free stream on perturbed and Gmsh meshes: the `free-stream` quick tier.

use kinspray::dg::shock_capturing::{
    ArtificialViscosity, DensityTimesPressure, HennemannGassner, PerssonPeraire, SubcellBlending, ZhangShuLimiter,
};
use kinspray::dg::{
    BoundaryConditions, Dg, DgError, DgParams, DgSpace, FluxDifferencing, NodeSet, ParabolicOperator, Parallelism,
    Sampler, StageLimiter, ViscousScheme, WeakForm,
};
use kinspray::equations::{AdvectionDiffusion, ConservationLaw, Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, MeshGeometry, UnstructuredMesh};
use kinspray::riemann::{Hllc, Ranocha};

fn gl(degree: usize, parallelism: Parallelism) -> DgParams {
    DgParams { degree, parallelism, nodes: NodeSet::GaussLegendre }
}

fn perturbed_periodic<const D: usize>(cells: usize) -> UnstructuredMesh<D> {
    let mut m = CartesianMesh::<D>::cube(0.0, 1.0, cells, true).build().unwrap();
    m.perturb(0.2, 7).unwrap();
    m
}

fn smooth_state<const D: usize, const NV: usize>(law: &Euler<D>, x: &[f64; D]) -> [f64; NV]
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let s: f64 = x.iter().map(|v| (2.0 * std::f64::consts::PI * v).sin()).sum();
    law.conservative(&Primitive {
        density: 1.2 + 0.2 * s / D as f64,
        velocity: std::array::from_fn(|d| 80.0 - 30.0 * d as f64),
        pressure: 1e5 * (1.0 + 0.1 * s / D as f64),
    })
}

/// Periodic Euler on perturbed meshes: the integral of du/dt (the change
/// of the conserved totals) is round-off against the sum of its magnitudes,
/// in 2-D and 3-D, serial and parallel alike (bitwise).
#[test]
fn totals_are_conserved_on_perturbed_periodic_meshes() {
    fn check<const D: usize, const NV: usize>(cells: usize)
    where
        Euler<D>: ConservationLaw<D, NV>,
    {
        let law = Euler::<D>::new(IdealGas::AIR);
        let mesh = perturbed_periodic::<D>(cells);
        for p in 1..=4 {
            let mut results = Vec::new();
            for par in [Parallelism::Serial, Parallelism::Rayon] {
                let mut dg =
                    Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), gl(p, par)).unwrap();
                let u = dg.project(|x| smooth_state::<D, NV>(&law, x));
                let mut du = vec![[0.0; NV]; u.len()];
                dg.rhs(&u, 0.0, &mut du).unwrap();
                let total = dg.space().integral(&du).unwrap();
                let abs: Vec<[f64; NV]> = du.iter().map(|v| v.map(f64::abs)).collect();
                let scale = dg.space().integral(&abs).unwrap();
                for k in 0..NV {
                    assert!(
                        total[k].abs() <= 1e-13 * scale[k],
                        "{D}-D N={p} var {k}: {:e} of {:e}",
                        total[k],
                        scale[k]
                    );
                }
                results.push(du);
            }
            assert_eq!(results[0], results[1], "{D}-D N={p}: serial and rayon differ");
        }
    }
    check::<2, 4>(4);
    check::<3, 5>(2);
}

/// Face vectors interpolated from the volume metric terms agree on both
/// sides of every face of perturbed hexes, and the metric identities hold
/// at the Gauss nodes: the two conditions of free-stream preservation.
#[test]
fn interpolated_face_normals_agree_across_faces() {
    let mut m3 = CartesianMesh::<3>::cube(-1.0, 1.0, 4, false).build().unwrap();
    m3.perturb(0.25, 9).unwrap();
    for p in 1..=5 {
        let op = kinspray::dg::DgOperators::with_nodes(p, NodeSet::GaussLegendre).unwrap();
        let g3 = MeshGeometry::new(&m3, op.nodes(), op.d()).unwrap();
        assert!(g3.metric_identity_residual(op.d()) < 1e-13, "N={p}");
        assert!(g3.face_normal_mismatch(&m3) < 1e-14, "N={p}: {:e}", g3.face_normal_mismatch(&m3));
    }
}

/// The parts that read face states at volume nodes refuse a Gauss–Legendre
/// space with an error naming the node set; degree 0 is the same
/// finite-volume scheme on both node sets and refuses nothing.
#[test]
fn parts_that_need_lobatto_nodes_refuse_a_legendre_space() {
    let law = Euler::<2>::new(IdealGas::AIR);
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 3, true).build().unwrap();
    let names_nodes = |e: DgError| {
        let s = e.to_string();
        assert!(s.contains("Gauss-Lobatto") && s.contains("gauss-legendre"), "{s}");
    };
    let split = Dg::new(
        &mesh,
        law,
        Hllc::default(),
        FluxDifferencing(Ranocha),
        BoundaryConditions::<2, 4>::new(),
        gl(3, Parallelism::Serial),
    );
    names_nodes(split.err().unwrap());
    let blend =
        SubcellBlending::new(FluxDifferencing(Ranocha), Hllc::default(), HennemannGassner::new(DensityTimesPressure));
    names_nodes(
        Dg::new(&mesh, law, Hllc::default(), blend, BoundaryConditions::<2, 4>::new(), gl(3, Parallelism::Serial))
            .err()
            .unwrap(),
    );
    let space = DgSpace::new(&mesh, gl(3, Parallelism::Serial)).unwrap();
    assert!(space.interpolates_faces() && space.node_set() == NodeSet::GaussLegendre);
    let ad = AdvectionDiffusion::new([1.0, 0.5], 1e-3).unwrap();
    names_nodes(
        ParabolicOperator::new(&space, ad, ViscousScheme::Br1, BoundaryConditions::<2, 1>::new()).err().unwrap(),
    );
    let av = ArtificialViscosity::new(
        &space,
        law,
        PerssonPeraire::new(kinspray::dg::shock_capturing::Density),
        ViscousScheme::Br1,
        BoundaryConditions::<2, 4>::new(),
    );
    names_nodes(av.err().unwrap());
    let mut u = space.project(|x| smooth_state::<2, 4>(&law, x));
    names_nodes(StageLimiter::<2, 4>::limit(&mut ZhangShuLimiter::new(law), &space, &mut u, 0.0).unwrap_err());
    // Degree 0: one Gauss point either way, nothing is interpolated.
    let fv = DgSpace::new(&mesh, gl(0, Parallelism::Serial)).unwrap();
    assert!(!fv.interpolates_faces());
    assert!(
        Dg::new(
            &mesh,
            law,
            Hllc::default(),
            FluxDifferencing(Ranocha),
            BoundaryConditions::<2, 4>::new(),
            gl(0, Parallelism::Serial)
        )
        .is_ok()
    );
}

/// Admissible nodes whose interpolant is not admissible at a face: the
/// error names the time, the element, the face node and the interpolated
/// state, in serial and parallel mode alike.
#[test]
fn an_inadmissible_face_trace_is_an_error_naming_element_and_face() {
    let law = Euler::<1>::new(IdealGas::AIR);
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 4, true).build().unwrap();
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let mut dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), gl(2, par)).unwrap();
        let mut u = dg.project(|_| law.conservative(&Primitive { density: 1.2, velocity: [10.0], pressure: 1e5 }));
        // Element 2: density 2, 1, 0.05 at the three Gauss nodes extrapolates
        // to about -0.22 at xi = +1; every node is admissible.
        for (j, rho) in [2.0, 1.0, 0.05].into_iter().enumerate() {
            u[2 * 3 + j] = law.conservative(&Primitive { density: rho, velocity: [10.0], pressure: 1e5 });
        }
        assert!(u.iter().all(|s| law.check_state(s).is_ok()));
        let mut du = vec![[0.0; 3]; u.len()];
        match dg.rhs(&u, 0.25, &mut du).unwrap_err() {
            DgError::InvalidState { time, element, node, state, reason, .. } => {
                assert_eq!((time, element, node), (0.25, 2, 2), "{reason}");
                assert!(reason.contains("interpolated to face 1"), "{reason}");
                assert!(state[0] < 0.0 && (state[0] + 0.22).abs() < 0.01, "{state:?}");
            }
            other => panic!("{other}"),
        }
    }
}

/// Point sampling reproduces a polynomial of the degree exactly anywhere in
/// an element, on faces and at corners (where the Gauss nodes stop short).
#[test]
fn sampling_reaches_faces_and_corners() {
    let mesh = perturbed_periodic::<2>(3);
    let space = DgSpace::new(&mesh, gl(3, Parallelism::Serial)).unwrap();
    let f = |x: &[f64; 2]| [1.0 + x[0] - 2.0 * x[1] + 0.5 * x[0] * x[1]];
    let u = space.project(f);
    let sampler = Sampler::new(&space);
    for x in [[0.0, 0.0], [1.0, 1.0], [0.0, 0.37], [0.999_999, 0.5], [0.5, 0.0], [0.3, 0.7]] {
        let v = sampler.sample(&u, &x).unwrap().unwrap_or_else(|| panic!("{x:?} not found"));
        assert!((v[0] - f(&x)[0]).abs() < 1e-12, "{x:?}: {v:?}");
    }
}

/// A checkpoint of a Lobatto run does not fit a Legendre run on the same
/// mesh and degree; the node set is a scene setting with a default.
#[test]
fn the_node_set_is_part_of_the_fingerprint_and_of_the_settings() {
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 3, true).build().unwrap();
    let lobatto = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let legendre = DgSpace::new(&mesh, gl(3, Parallelism::Rayon)).unwrap();
    assert_ne!(lobatto.fingerprint(4), legendre.fingerprint(4));
    assert_eq!(DgParams::default().nodes, NodeSet::GaussLobatto);
    assert_eq!(NodeSet::GaussLegendre.to_string(), "gauss-legendre");
    let read = |s: &str| serde_json::from_str::<DgParams>(s);
    let p = read(r#"{"degree": 4, "parallelism": "Serial", "nodes": "gauss-legendre"}"#).unwrap();
    assert_eq!((p.degree, p.nodes), (4, NodeSet::GaussLegendre));
    assert_eq!(read(r#"{"degree": 4, "parallelism": "Serial"}"#).unwrap().nodes, NodeSet::GaussLobatto);
    let bad = read(r#"{"degree": 4, "parallelism": "Serial", "nodes": "chebyshev"}"#).unwrap_err().to_string();
    assert!(bad.contains("chebyshev") && bad.contains("gauss-legendre"), "{bad}");
}

/// The compressible boundary conditions' inviscid parts on Gauss–Legendre
/// faces: a uniform flow along slip walls, entering and leaving through a
/// characteristic far field, stays uniform (round-off residual) on a
/// perturbed mesh; a pressure outlet at the flow's own pressure and a
/// supersonic inflow of the state itself do the same.
#[test]
fn compressible_boundary_conditions_keep_a_uniform_flow() {
    use kinspray::dg::boundary_conditions::{FarField, PressureOutlet, SlipWall, SupersonicInflow};
    let law = Euler::<2>::new(IdealGas::AIR);
    let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, 4, false).build().unwrap();
    mesh.perturb(0.2, 3).unwrap();
    let (rho, v, p) = (1.2, [120.0, 0.0], 1e5);
    let state = law.conservative(&Primitive { density: rho, velocity: v, pressure: p });
    let supersonic = law.conservative(&Primitive { density: rho, velocity: [600.0, 0.0], pressure: p });
    for (inflow, u0) in [(false, state), (true, supersonic)] {
        let mut bcs = BoundaryConditions::new()
            .with("y-", SlipWall::new(law))
            .with("y+", SlipWall::new(law))
            .with("x+", PressureOutlet::new(law, p, 300.0).unwrap());
        bcs = if inflow {
            bcs.with("x-", SupersonicInflow::new(law, supersonic).unwrap())
        } else {
            bcs.with("x-", FarField::new(law, rho, v, p).unwrap())
        };
        let mut dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, bcs, gl(3, Parallelism::Serial)).unwrap();
        let u = dg.project(|_| u0);
        let mut du = vec![[0.0; 4]; u.len()];
        dg.rhs(&u, 0.0, &mut du).unwrap();
        // Relative to the flux-divergence scale (|v| + a) max|u| / h.
        let scale = (600.0 + 350.0) * u0.iter().fold(0.0f64, |m, x| m.max(x.abs())) / (0.25 / 4.0);
        let worst = du.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(worst < 1e-12 * scale, "supersonic inflow {inflow}: {worst:e} of {scale:e}");
    }
}

/// Upwind advection of a linear field is exact on Gauss–Legendre nodes: on
/// Gmsh meshes (faces of every orientation, 2-D quads and 3-D hexes) and
/// perturbed quads and hexes, du/dt = -a·∇u at every node to round-off. A
/// wrong trace line, side, face-node orientation or lifting weight breaks
/// it. From N = 1 in 2-D (the Gauss rule integrates the bilinear-map
/// products exactly) and N = 2 in 3-D (at N = 1 the trilinear metric terms
/// are not degree 1: 4e-3 on box_hex). Measured on Gauss–Lobatto nodes for
/// comparison: 1.2 (N = 1, 2-D) and 0.28 (N = 2, perturbed hexes), the
/// under-integration of the LGL rule.
#[test]
fn a_linear_field_is_advected_exactly_on_gmsh_and_perturbed_meshes() {
    use kinspray::dg::Dirichlet;
    use kinspray::equations::LinearAdvection;
    use kinspray::mesh::read_gmsh;
    use kinspray::riemann::Upwind;
    fn check<const D: usize>(mesh: &UnstructuredMesh<D>, what: &str, lowest: usize) {
        let a: [f64; D] = std::array::from_fn(|d| [1.0, -0.6, 0.35][d]);
        let g: [f64; D] = std::array::from_fn(|d| [0.7, 1.3, -0.9][d]);
        let exact = move |x: &[f64; D], t: f64| [2.0 + (0..D).map(|d| g[d] * (x[d] - a[d] * t)).sum::<f64>()];
        let rate: f64 = -(0..D).map(|d| a[d] * g[d]).sum::<f64>();
        for p in lowest..=4 {
            let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(exact));
            let mut dg =
                Dg::new(mesh, LinearAdvection::new(a), Upwind, WeakForm, bcs, gl(p, Parallelism::Rayon)).unwrap();
            let u = dg.project(|x| exact(x, 0.0));
            let mut du = vec![[0.0]; u.len()];
            dg.rhs(&u, 0.0, &mut du).unwrap();
            let worst = du.iter().fold(0.0f64, |m, v| m.max((v[0] - rate).abs()));
            assert!(worst < 1e-11, "{what} N={p}: |du/dt + a.grad u| = {worst:e}");
        }
    }
    let data = |f: &str| std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(f);
    let mut square: UnstructuredMesh<2> = read_gmsh(data("square_h0.25.msh")).unwrap();
    check(&square, "gmsh square_h0.25", 1);
    square.perturb(0.2, 5).unwrap();
    check(&square, "perturbed gmsh square", 1);
    check::<3>(&read_gmsh(data("box_hex.msh")).unwrap(), "gmsh box_hex", 2);
    let mut hexes = CartesianMesh::<3>::cube(-1.0, 1.0, 3, false).build().unwrap();
    hexes.perturb(0.25, 9).unwrap();
    check(&hexes, "perturbed hexes", 2);
}
