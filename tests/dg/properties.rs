//! DG invariants: free-stream preservation, discrete conservation, clear
//! errors for bad setups and states, and pointwise physics in three scalar types.

use kinspray::dg::{BoundaryConditions, Dg, DgError, DgParams, Dirichlet, Extrapolation, FluxDifferencing, WeakForm};
use kinspray::equations::{Burgers, ConservationLaw, LinearAdvection};
use kinspray::mesh::{CartesianMesh, MeshGeometry, UnstructuredMesh, read_gmsh};
use kinspray::ode::{FnSystem, LowStorageRk};
use kinspray::riemann::{BurgersEntropyConservative, NumericalFlux, Rusanov, Upwind};
use kinspray_verification::drivers::free_stream_residual;
use num_dual::Dual64;
use std::path::PathBuf;

fn gmsh_mesh() -> UnstructuredMesh<2> {
    read_gmsh(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/square_h0.125.msh")).unwrap()
}

/// Shortest element edge scale, (volume / 2^D)^(1/D) minimised over elements.
fn h_min<const D: usize>(m: &UnstructuredMesh<D>) -> f64 {
    (0..m.n_elements()).map(|e| 2.0 * m.map_jacobian(e, [0.0; D]).powf(1.0 / D as f64)).fold(f64::INFINITY, f64::min)
}

/// A constant state must stay constant: |du/dt| h / (|a| c) at round-off.
/// Bound: metric terms carry ε (N+1)² relative round-off per term (ε = 2.2e-16),
/// the 3-D curl form sums six such products: 1e-12 covers N ≤ 4 with margin
/// (measured at most 9e-13 for the perturbed hexes at N = 4, 1.5e-13 in 2-D).
#[test]
fn free_stream_is_preserved_on_perturbed_unstructured_meshes() {
    let mut m2 = gmsh_mesh();
    m2.perturb(0.2, 5).unwrap();
    let mut m3 = CartesianMesh::<3>::cube(-1.0, 1.0, 5, false).build().unwrap();
    m3.perturb(0.25, 9).unwrap();
    let scale = 1.7 * (1.0f64 + 0.25 + 0.0625).sqrt(); // c |a|
    // Degree 0 (finite volume): each face's vector from the linear geometry, so
    // every cell's outward face vectors sum to zero (before: residuals 0.83 and 0.42).
    let (r2, r3) = (free_stream_residual(&m2, 0).unwrap(), free_stream_residual(&m3, 0).unwrap());
    let (r2, r3) = (r2 * h_min(&m2) / scale, r3 * h_min(&m3) / scale);
    assert!(r2 < 1e-13 && r3 < 1e-13, "N=0: 2-D {r2:e}, 3-D {r3:e}");
    for p in 1..=4 {
        let r2 = free_stream_residual(&m2, p).unwrap() * h_min(&m2) / scale;
        let r3 = free_stream_residual(&m3, p).unwrap() * h_min(&m3) / scale;
        assert!(r2 < 1e-12 && r3 < 1e-12, "N={p}: 2-D {r2:e}, 3-D {r3:e}");
        // The discrete metric identities themselves.
        let op = kinspray::dg::DgOperators::new(p).unwrap();
        let g3 = MeshGeometry::new(&m3, op.nodes(), op.d()).unwrap();
        assert!(g3.metric_identity_residual(op.d()) < 1e-14, "N={p}");
        assert!(g3.face_normal_mismatch(&m3) < 1e-14, "N={p}");
    }
}

/// A hexahedral Gmsh file (transfinite, extruded, skewed): read with its
/// physical surfaces as tags, the right volume, free stream preserved on it
/// and on its uniform refinement.
#[test]
fn gmsh_hex_mesh_is_read_and_usable() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/box_hex.msh");
    let mesh = read_gmsh::<3>(&path).unwrap();
    assert_eq!(mesh.n_elements(), 27);
    let mut tags = mesh.boundary_tags().to_vec();
    tags.sort();
    assert_eq!(tags, ["bottom", "sides", "top"]);
    let volume: f64 = (0..mesh.n_elements()).map(|e| 8.0 * mesh.map_jacobian(e, [0.0; 3])).sum();
    // Base parallelogram-ish quad (shoelace) times the extrusion height 1.
    let base = 0.5 * ((1.0f64 * 1.0 - 1.2 * 0.0) + (1.2 * 0.9 - 0.1 * 1.0) + (0.1 * 0.0 - 0.0 * 0.9));
    assert!((volume - base).abs() < 1e-12, "{volume} vs {base}");
    for p in 1..=3 {
        assert!(free_stream_residual(&mesh, p).unwrap() < 1e-11);
    }
    let fine = mesh.refine_uniform().unwrap();
    assert_eq!(fine.n_elements(), 216);
    assert!(free_stream_residual(&fine, 2).unwrap() < 1e-10);
}

#[test]
fn matched_face_nodes_coincide_on_gmsh_and_hex_meshes() {
    fn check<const D: usize>(m: &UnstructuredMesh<D>, p: usize) {
        let op = kinspray::dg::DgOperators::new(p).unwrap();
        let g = MeshGeometry::new(m, op.nodes(), op.d()).unwrap();
        let t = kinspray::basis::TensorIndex::<D>::new(p + 1);
        let nn = t.len();
        for fc in m.interior_faces() {
            for k in 0..t.face_len() {
                let k1 = fc.orientation.map_node(k, p + 1, D - 1);
                let a = g.x()[fc.elements[0] * nn + t.face_to_volume(fc.local[0] / 2, fc.local[0] % 2, k)];
                let b = g.x()[fc.elements[1] * nn + t.face_to_volume(fc.local[1] / 2, fc.local[1] % 2, k1)];
                let d: f64 = (0..D).map(|c| (a[c] - b[c]).powi(2)).sum::<f64>().sqrt();
                assert!(d < 1e-13, "face {fc:?} node {k}: {a:?} vs {b:?}");
            }
        }
    }
    check(&gmsh_mesh(), 3);
    check(&read_gmsh::<3>(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/box_hex.msh")).unwrap(), 3);
    // A hex mesh whose elements are numbered with rotated and mirrored corner
    // orders exercises all face orientations.
    let base = CartesianMesh::<3>::cube(0.0, 1.0, 3, false).build().unwrap();
    let mut elements = Vec::new();
    for e in 0..base.n_elements() {
        let v = base.element_vertices(e);
        // Rotate about the z axis by 90° e times and swap x/y for odd elements:
        // permutations of the tensor corner order that keep a right-handed map.
        let rot = |c: usize| -> usize {
            let (x, y, z) = (c & 1, (c >> 1) & 1, c >> 2);
            (1 - y) | (x << 1) | (z << 2)
        };
        let mut order: Vec<usize> = (0..8).collect();
        for _ in 0..e % 4 {
            order = order.iter().map(|&c| rot(c)).collect();
        }
        if e % 3 == 1 {
            // Turn upside down: (x, y, z) -> (y, x, 1 - z) keeps orientation.
            order = order
                .iter()
                .map(|&c| {
                    let (x, y, z) = (c & 1, (c >> 1) & 1, c >> 2);
                    y | (x << 1) | ((1 - z) << 2)
                })
                .collect();
        }
        elements.extend(order.iter().map(|&c| v[c]));
    }
    let tags: Vec<(Vec<usize>, String)> = base
        .boundary_faces()
        .iter()
        .map(|bf| {
            let v = base.element_vertices(bf.element);
            let corners: Vec<usize> =
                (0..8).filter(|&c| (c >> (bf.local / 2)) & 1 == bf.local % 2).map(|c| v[c]).collect();
            (corners, "wall".to_string())
        })
        .collect();
    let twisted = UnstructuredMesh::<3>::from_parts(base.vertices().to_vec(), elements, &tags, &[]).unwrap();
    let kinds: std::collections::HashSet<_> = twisted.interior_faces().iter().map(|f| f.orientation).collect();
    assert!(kinds.len() >= 4, "only {} orientations exercised", kinds.len());
    for p in 1..=3 {
        check(&twisted, p);
    }
    assert!(free_stream_residual(&twisted, 3).unwrap() < 1e-11);
}

/// With periodic boundaries the discrete integral \sum w J u changes only by
/// round-off: for the weak and the split form, on a perturbed periodic mesh.
#[test]
fn totals_are_conserved_to_round_off_with_periodic_boundaries() {
    let mut mesh = CartesianMesh::<2>::cube(-1.0, 1.0, 8, true).build().unwrap();
    mesh.perturb(0.2, 11).unwrap();
    fn drift<V: kinspray::dg::VolumeIntegral<2, 1, Burgers<2>>>(mesh: &UnstructuredMesh<2>, v: V) -> f64 {
        let params = DgParams { degree: 3, ..Default::default() };
        let mut dg = Dg::new(mesh, Burgers::<2>::new(), Rusanov, v, BoundaryConditions::new(), params).unwrap();
        let u0 =
            dg.project(|x| [1.0 + 0.5 * (std::f64::consts::PI * x[0]).sin() * (std::f64::consts::PI * x[1]).cos()]);
        let total0 = dg.space().integral(&u0).unwrap()[0];
        let dt = dg.max_dt(&u0, 0.0, 0.5).unwrap();
        let mut y: Vec<f64> = u0.as_flattened().to_vec();
        let mut du = vec![[0.0]; u0.len()];
        let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
        let mut sys = FnSystem(|t, y: &[f64], dy: &mut [f64]| {
            dg.rhs(y.as_chunks::<1>().0, t, &mut du).unwrap();
            dy.copy_from_slice(du.as_flattened());
        });
        rk.integrate(&mut sys, &mut y, 0.0, 100.0 * dt, dt, None).unwrap();
        let u = y.as_chunks::<1>().0;
        (dg.space().integral(u).unwrap()[0] - total0).abs() / total0.abs()
    }
    // 100 steps x 5 stages, each adding O(ε) per node: 1e-13 relative.
    let weak = drift(&mesh, WeakForm);
    let split = drift(&mesh, FluxDifferencing(BurgersEntropyConservative));
    assert!(weak < 1e-13 && split < 1e-13, "weak {weak:e}, split {split:e}");
}

#[test]
fn setup_errors_name_the_tag() {
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 2, false).build().unwrap();
    let law = LinearAdvection::new([1.0, 0.0]);
    let p = DgParams::default();
    let bcs = BoundaryConditions::new().with_all(&["x-".into(), "x+".into(), "y-".into()], || Extrapolation);
    let err = Dg::new(&mesh, law, Upwind, WeakForm, bcs, p).err().unwrap();
    assert!(matches!(&err, DgError::MissingBoundaryCondition { tag, .. } if tag == "y+"), "{err}");
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation).with("inlet", Extrapolation);
    let err = Dg::new(&mesh, law, Upwind, WeakForm, bcs, p).err().unwrap();
    assert!(err.to_string().contains("`inlet`"), "{err}");
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let err = Dg::new(&mesh, law, Upwind, WeakForm, bcs, DgParams { degree: 16, ..p }).err().unwrap();
    assert!(matches!(err, DgError::InvalidParameter { field: "degree", .. }));
}

#[test]
fn a_nan_state_is_an_error_with_time_element_and_state() {
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 3, false).build().unwrap();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(|_: &[f64; 2], _| [1.0]));
    let mut dg = Dg::new(&mesh, Burgers::<2>::new(), Rusanov, WeakForm, bcs, DgParams::default()).unwrap();
    let mut u = dg.project(|_| [1.0]);
    u[4 * 16 + 5] = [f64::NAN];
    let mut du = vec![[0.0]; u.len()];
    match dg.rhs(&u, 0.25, &mut du) {
        Err(DgError::InvalidState { time, element, node, .. }) => {
            assert_eq!((time, element, node), (0.25, 4, 5));
        }
        other => panic!("expected InvalidState, got {other:?}"),
    }
}

#[test]
fn pointwise_flux_runs_in_f64_f32_and_dual_numbers() {
    let law = Burgers::<2>::new();
    let n = [0.6, 0.8];
    let (ul, ur) = (1.3, -0.4);
    let f64v = Rusanov.flux(&law, &[ul], &[ur], &n)[0];
    let f32v = Rusanov.flux(&law, &[ul as f32], &[ur as f32], &[0.6f32, 0.8])[0];
    assert!((f64v - f32v as f64).abs() < 1e-6);
    let d =
        Rusanov.flux(&law, &[Dual64::new(ul, 1.0)], &[Dual64::from(ur)], &[Dual64::from(0.6), Dual64::from(0.8)])[0];
    assert_eq!(d.re, f64v);
    // ∂F/∂u_L = 0.5 (u_L s + λ) + 0.5 (u_R - u_L) ∂λ/∂u_L with s = n_x + n_y, λ = |u_L s|.
    let s = 1.4;
    let exact = 0.5 * (ul * s + ul * s) - 0.5 * (ur - ul) * s;
    assert!((d.eps - exact).abs() < 1e-14, "{} vs {exact}", d.eps);
    let _ = law.variable_names();
}
