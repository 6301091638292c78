//! Shock capturing: the modal indicator, subcell finite-volume blending and
//! the Zhang–Shu limiter (issue #14, items 1 and 3).

use kinspray::basis::vandermonde::orthonormal_legendre;
use kinspray::dg::shock_capturing::{
    Component, DensityTimesPressure, FixedBlending, HennemannGassner, IndicatorVariable, SHARPNESS, SubcellBlending,
    ZhangShuLimiter, modal_energy,
};
use kinspray::dg::{
    BoundaryConditions, Dg, DgError, DgOperators, DgParams, DgSpace, Extrapolation, FluxDifferencing, Parallelism,
    StageLimiter, WeakForm,
};
use kinspray::equations::{Burgers, Euler, Primitive, WaveSpeedEstimate};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::{Hllc, Hlle, LocalLaxFriedrichs, NumericalFlux, Ranocha, Rusanov};
use proptest::prelude::*;

fn euler<const D: usize>() -> Euler<D> {
    Euler::new(IdealGas::AIR)
}

fn state<const D: usize, const NV: usize>(rho: f64, v: [f64; D], p: f64) -> [f64; NV] {
    euler::<D>().conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

/// A smooth, non-trivial 2-D Euler field (SI magnitudes).
fn smooth2(x: &[f64; 2]) -> [f64; 4] {
    let s = (3.0 * x[0] + 2.0 * x[1]).sin();
    state::<2, 4>(1.2 + 0.3 * s, [100.0 * s, -50.0 + 20.0 * x[0]], 1e5 * (1.0 + 0.2 * (x[1] * 4.0).cos()))
}

fn perturbed_square(n: usize, periodic: bool) -> UnstructuredMesh<2> {
    let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, n, periodic).build().unwrap();
    mesh.perturb(0.2, 7).unwrap();
    mesh
}

// ---------------------------------------------------------------- indicator

fn energy<const D: usize>(ops: &DgOperators, values: &[f64]) -> f64 {
    modal_energy::<D>(ops, values).unwrap()
}

#[test]
fn modal_energy_checks_its_input() {
    let ops = DgOperators::new(2).unwrap();
    assert!(matches!(modal_energy::<2>(&ops, &[1.0; 8]), Err(DgError::SizeMismatch { expected: 9, got: 8, .. })));
    assert!(matches!(modal_energy::<4>(&ops, &[1.0; 81]), Err(DgError::InvalidParameter { .. })));
    let mut v = [1.0; 9];
    v[4] = f64::NAN;
    assert!(matches!(modal_energy::<2>(&ops, &v), Err(DgError::InvalidParameter { field: "values", .. })));
    v[4] = f64::INFINITY;
    assert!(modal_energy::<2>(&ops, &v).is_err());
    // An energy that is not a fraction is an error, not a factor.
    let hg = HennemannGassner::new(DensityTimesPressure);
    for e in [f64::NAN, -0.1, 1.5, f64::INFINITY] {
        assert!(matches!(hg.alpha_of_energy(e, 3), Err(DgError::InvalidParameter { field: "energy", .. })), "{e}");
    }
}

#[test]
fn threshold_has_the_published_values() {
    // Hennemann et al. 2021, eq. (42); values as in ../shared/reference (N = 1..4).
    let expected = [3.62e-3, 2.14e-3, 1.42e-3, 1.02e-3];
    for (k, e) in expected.iter().enumerate() {
        let t = HennemannGassner::<DensityTimesPressure>::threshold(k + 1);
        assert!((t / e - 1.0).abs() < 5e-3, "N = {}: {t}", k + 1);
    }
    // alpha(E = 0) = 1e-4 < alpha_min -> 0; alpha(T) = 1/2 -> capped at alpha_max.
    let hg = HennemannGassner::new(DensityTimesPressure);
    assert_eq!(hg.alpha_of_energy(0.0, 3).unwrap(), 0.0);
    let t = HennemannGassner::<DensityTimesPressure>::threshold(3);
    assert!((hg.alpha_of_energy(t, 3).unwrap() - 0.5).abs() < 1e-15);
    let wide = hg.with_alpha_bounds(0.001, 1.0).unwrap();
    assert!((wide.alpha_of_energy(t, 3).unwrap() - 0.5).abs() < 1e-15);
    assert_eq!(wide.alpha_of_energy(1.0, 3).unwrap(), 1.0, "above 1 - alpha_min the factor is 1");
    assert!(wide.alpha_of_energy(0.8 * t, 3).unwrap() < 0.5 && wide.alpha_of_energy(0.8 * t, 3).unwrap() > 0.0);
}

#[test]
fn modal_energy_sees_the_highest_modes() {
    let ops = DgOperators::new(3).unwrap();
    let x = ops.nodes().to_vec();
    let p = |k: usize, xi: f64| orthonormal_legendre(k, xi);
    // 1-D: a cubic mode alone is all "top" energy; a quadratic plus mean gives the second ratio.
    let top: Vec<f64> = x.iter().map(|&xi| p(3, xi)).collect();
    assert!((energy::<1>(&ops, &top) - 1.0).abs() < 1e-12);
    let mixed: Vec<f64> = x.iter().map(|&xi| p(0, xi) + p(3, xi)).collect();
    assert!((energy::<1>(&ops, &mixed) - 0.5).abs() < 1e-12);
    let second: Vec<f64> = x.iter().map(|&xi| 3.0 * p(0, xi) + p(2, xi)).collect();
    assert!((energy::<1>(&ops, &second) - 0.1).abs() < 1e-12, "(E1 - E2)/E1 = 1/10");
    let linear: Vec<f64> = x.iter().map(|&xi| 2.0 + xi).collect();
    assert!(energy::<1>(&ops, &linear).abs() < 1e-14, "a linear field has no energy in modes N, N-1");
    // 2-D: the largest of the two indices counts; P2(x)P1(y) is a mode of top index N - 1 = 2.
    let mut field = Vec::new();
    let mut corner = Vec::new();
    for &y in &x {
        for &xi in &x {
            field.push(p(2, xi) * p(1, y));
            corner.push(1.0 + p(1, xi) * p(3, y));
        }
    }
    assert!((energy::<2>(&ops, &field) - 1.0).abs() < 1e-12);
    assert!((energy::<2>(&ops, &corner) - 0.2).abs() < 1e-12, "m00 = 2, m13 = 1: 1/5");
    // Zero field and degree 0: no energy.
    assert_eq!(energy::<2>(&ops, &[0.0; 16]), 0.0);
    assert_eq!(energy::<1>(&DgOperators::new(0).unwrap(), &[3.0]), 0.0);
    // N = 1 uses only the first ratio (documented deviation): a linear field is smooth.
    let ops1 = DgOperators::new(1).unwrap();
    // f = 1.1 + 0.1 x: m0² = 2 * 1.1², m1² = 0.1² * 2/3.
    let (m0, m1) = (2.0 * 1.21, 0.01 * 2.0 / 3.0);
    assert!((energy::<1>(&ops1, &[1.0, 1.2]) - m1 / (m0 + m1)).abs() < 1e-15);
}

/// A non-finite indicator value of an admissible state (ρp overflows at
/// ρ = p = 1e160) is an error naming the element and the first such node.
#[test]
fn an_overflowing_indicator_names_its_first_node() {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 4, true).build().unwrap();
    let law = euler::<1>();
    let vol = SubcellBlending::new(WeakForm, Rusanov, HennemannGassner::new(DensityTimesPressure));
    let params = DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() };
    let mut dg = Dg::new(&mesh, law, Rusanov, vol, BoundaryConditions::new(), params).unwrap();
    let mut u = dg.project(|_| state::<1, 3>(1.0, [0.0], 1e5));
    for node in [1, 3] {
        u[2 * 4 + node] = state::<1, 3>(1e160, [0.0], 1e160);
    }
    let mut du = vec![[0.0; 3]; u.len()];
    let e = dg.rhs(&u, 0.0, &mut du).unwrap_err().to_string();
    assert!(e.contains("element 2") && e.contains("node 1") && e.contains("density_pressure` is inf"), "{e}");
}

#[test]
fn bad_indicator_settings_are_errors() {
    let hg = HennemannGassner::new(DensityTimesPressure);
    for (lo, hi, field) in [(-0.1, 0.5, "alpha_min"), (0.5, 0.9, "alpha_min"), (0.001, 1.5, "alpha_max")] {
        match hg.with_alpha_bounds(lo, hi) {
            Err(DgError::InvalidParameter { field: f, .. }) => assert_eq!(f, field),
            other => panic!("({lo}, {hi}): {other:?}"),
        }
    }
    assert!(hg.with_alpha_bounds(0.3, 0.2).is_err());
    assert!(hg.with_alpha_bounds(0.001, f64::NAN).is_err());
    assert!(FixedBlending::new(1.5).is_err() && FixedBlending::new(f64::NAN).is_err());
    // A component index beyond the law's variables is an error at the first right-hand side.
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 4, true).build().unwrap();
    let vol = SubcellBlending::new(WeakForm, Rusanov, HennemannGassner::new(Component(3)));
    let mut dg =
        Dg::new(&mesh, Burgers::<1>::new(), Rusanov, vol, BoundaryConditions::new(), DgParams::default()).unwrap();
    let u = dg.project(|x| [x[0]]);
    let mut du = vec![[0.0]; u.len()];
    match dg.rhs(&u, 0.0, &mut du) {
        Err(DgError::InvalidParameter { field, .. }) => assert_eq!(field, "indicator variable"),
        other => panic!("{other:?}"),
    }
}

/// The jump of a shock tube is flagged at alpha_max, its neighbours at half
/// (smoothing), the smooth far field not at all.
#[test]
fn a_discontinuity_is_flagged_and_smoothed() {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 10, false).build().unwrap();
    let law = euler::<1>();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let vol = SubcellBlending::new(WeakForm, Hllc::default(), HennemannGassner::new(DensityTimesPressure));
    let mut dg = Dg::new(&mesh, law, Hllc::default(), vol, bcs, DgParams { degree: 3, ..Default::default() }).unwrap();
    let (l, r) = (state::<1, 3>(1.0, [0.0], 1.0), state::<1, 3>(0.125, [0.0], 0.1));
    let u = dg.project(|x| if x[0] < 0.55 { l } else { r });
    let mut du = vec![[0.0; 3]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    let cache = dg.first_operator().volume_cache();
    let alpha: Vec<f64> = cache.chunks(2).map(|c| c[0]).collect();
    let raw: Vec<f64> = cache.chunks(2).map(|c| c[1]).collect();
    assert_eq!(raw[5], 0.5, "the element with the jump");
    assert_eq!(alpha[5], 0.5);
    assert_eq!((alpha[4], alpha[6]), (0.25, 0.25), "neighbours get half by smoothing");
    for e in [0, 1, 2, 3, 7, 8, 9] {
        assert_eq!((raw[e], alpha[e]), (0.0, 0.0), "element {e}");
    }
    let per_node = SubcellBlending::<WeakForm, Hllc, FixedBlending>::alpha_per_node(dg.space(), cache).unwrap();
    assert_eq!(per_node.len(), u.len());
    assert_eq!(per_node[5 * 4 + 2], 0.5);
    assert!(SubcellBlending::<WeakForm, Hllc, FixedBlending>::alpha_per_node(dg.space(), &cache[1..]).is_err());
}

/// A smooth flow does not switch the blending on: the isentropic vortex at
/// N = 3 on 8² to 32² elements of [-5, 5]² has alpha = 0 in every element.
#[test]
fn the_indicator_leaves_the_isentropic_vortex_alone() {
    use kinspray::verify::ExactSolution;
    use kinspray::verify::cases::IsentropicVortex;
    let vortex = IsentropicVortex::standard();
    for cells in [8, 16, 32] {
        let mesh = CartesianMesh::<2>::cube(-5.0, 5.0, cells, true).build().unwrap();
        let vol = SubcellBlending::new(
            FluxDifferencing(Ranocha),
            Hllc::default(),
            HennemannGassner::new(DensityTimesPressure),
        );
        let mut dg = dg2(&mesh, vol, 3);
        let u = dg.project(|x| vortex.at(x, 0.0));
        let mut du = vec![[0.0; 4]; u.len()];
        dg.rhs(&u, 0.0, &mut du).unwrap();
        let worst = dg.first_operator().volume_cache().chunks(2).fold(0.0f64, |a, c| a.max(c[1]));
        assert_eq!(worst, 0.0, "{cells}² elements");
    }
}

// ---------------------------------------------------------------- blending

/// The Euler semidiscretization on `mesh` with HLLC and `vol`, extrapolation on every boundary tag (none if periodic).
fn dg2<V: kinspray::dg::VolumeIntegral<2, 4, Euler<2>>>(
    mesh: &UnstructuredMesh<2>,
    vol: V,
    degree: usize,
) -> Dg<2, 4, Euler<2>, Hllc, V> {
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    Dg::new(mesh, euler::<2>(), Hllc::default(), vol, bcs, DgParams { degree, ..Default::default() }).unwrap()
}

fn rhs2<V: kinspray::dg::VolumeIntegral<2, 4, Euler<2>>>(
    mesh: &UnstructuredMesh<2>,
    vol: V,
    f: impl Fn(&[f64; 2]) -> [f64; 4],
    degree: usize,
) -> (Vec<[f64; 4]>, Dg<2, 4, Euler<2>, Hllc, V>) {
    let mut dg = dg2(mesh, vol, degree);
    let u = dg.project(f);
    let mut du = vec![[0.0; 4]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    (du, dg)
}

#[test]
fn zero_blending_is_the_high_order_scheme_bit_for_bit() {
    let mesh = perturbed_square(4, false);
    for degree in [1, 3, 6] {
        let (weak, _) = rhs2(&mesh, WeakForm, smooth2, degree);
        let (blend, _) =
            rhs2(&mesh, SubcellBlending::new(WeakForm, Hlle, FixedBlending::new(0.0).unwrap()), smooth2, degree);
        assert_eq!(weak, blend, "weak form, N = {degree}");
        let (split, _) = rhs2(&mesh, FluxDifferencing(Ranocha), smooth2, degree);
        let high = FluxDifferencing(Ranocha);
        let (blend, _) =
            rhs2(&mesh, SubcellBlending::new(high, Hlle, FixedBlending::new(0.0).unwrap()), smooth2, degree);
        assert_eq!(split, blend, "split form, N = {degree}");
    }
}

/// The blend is affine in alpha: du(alpha) = (1 - alpha) du(0) + alpha du(1).
#[test]
fn blending_is_affine_in_alpha() {
    let mesh = perturbed_square(3, false);
    let vol = |a: f64| SubcellBlending::new(FluxDifferencing(Ranocha), Hlle, FixedBlending::new(a).unwrap());
    let (d0, _) = rhs2(&mesh, vol(0.0), smooth2, 3);
    let (d1, _) = rhs2(&mesh, vol(1.0), smooth2, 3);
    let (da, _) = rhs2(&mesh, vol(0.3), smooth2, 3);
    for ((a, b), c) in d0.iter().zip(&d1).zip(&da) {
        for k in 0..4 {
            let expected = 0.7 * a[k] + 0.3 * b[k];
            assert!((c[k] - expected).abs() <= 1e-12 * (a[k].abs() + b[k].abs() + 1.0), "{} vs {expected}", c[k]);
        }
    }
    // A high-order part with a pre-pass of its own is refused.
    let nested = SubcellBlending::new(vol(0.5), Hlle, FixedBlending::new(0.5).unwrap());
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let mut dg = Dg::new(&mesh, euler::<2>(), Hllc::default(), nested, bcs, DgParams::default()).unwrap();
    let u = dg.project(smooth2);
    let mut du = vec![[0.0; 4]; u.len()];
    match dg.rhs(&u, 0.0, &mut du) {
        Err(DgError::InvalidParameter { field, .. }) => assert_eq!(field, "volume integral"),
        other => panic!("{other:?}"),
    }
}

/// alpha = 1 in 1-D on a uniform mesh is the first-order finite volume on
/// the subcells of widths w_i h / 2, written out by hand.
#[test]
fn full_blending_is_the_subcell_finite_volume() {
    let (n_el, degree) = (5, 3);
    let mesh = CartesianMesh::<1>::cube(0.0, 2.0, n_el, true).build().unwrap();
    let law = euler::<1>();
    let vol = SubcellBlending::new(WeakForm, Rusanov, FixedBlending::new(1.0).unwrap());
    let mut dg =
        Dg::new(&mesh, law, Rusanov, vol, BoundaryConditions::new(), DgParams { degree, ..Default::default() })
            .unwrap();
    let f = |x: &[f64; 1]| state::<1, 3>(1.0 + 0.5 * (3.0 * x[0]).sin(), [20.0 * x[0].cos()], 1e5 + 3e4 * x[0].sin());
    let u = dg.project(f);
    let mut du = vec![[0.0; 3]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    // Hand-written FV on the subcell grid (periodic).
    let ops = DgOperators::new(degree).unwrap();
    let h = 2.0 / n_el as f64;
    let widths: Vec<f64> = (0..u.len()).map(|g| ops.weights()[g % (degree + 1)] * h / 2.0).collect();
    let m = u.len();
    for g in 0..m {
        let fr = Rusanov.flux(&law, &u[g], &u[(g + 1) % m], &[1.0]);
        let fl = Rusanov.flux(&law, &u[(g + m - 1) % m], &u[g], &[1.0]);
        for k in 0..3 {
            let expected = -(fr[k] - fl[k]) / widths[g];
            let scale = (fr[k].abs() + fl[k].abs()) / widths[g];
            assert!((du[g][k] - expected).abs() <= 1e-13 * scale, "node {g} var {k}: {} vs {expected}", du[g][k]);
        }
    }
}

/// The Rusanov subcell blend takes its fused, nodal-parts path on affine
/// elements (Cartesian and sheared meshes) and gives the per-interface
/// blend of the same flux (`LocalLaxFriedrichs` with the naive speeds, which
/// never takes the fused path) to round-off, with the weak and the split
/// form, at α = 0.3 and 1; a perturbed mesh is not affine.
#[test]
fn the_fused_rusanov_blend_is_the_per_interface_blend() {
    let cartesian = CartesianMesh::<2>::cube(0.0, 1.0, 4, true).build().unwrap();
    let sheared = CartesianMesh::<2>::cube(0.0, 1.0, 4, false)
        .build()
        .unwrap()
        .map_vertices(|x| [1.3 * x[0] + 0.4 * x[1], -0.2 * x[0] + 0.8 * x[1]])
        .unwrap();
    let naive = LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Naive };
    for (mesh, name) in [(&cartesian, "cartesian"), (&sheared, "sheared")] {
        let space = DgSpace::new(mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
        assert!((0..space.n_elements()).all(|e| space.is_affine(e)), "{name}");
        for degree in [1, 3, 5] {
            for alpha in [0.3, 1.0] {
                let fixed = || FixedBlending::new(alpha).unwrap();
                let pairs = [
                    (
                        rhs2(mesh, SubcellBlending::new(WeakForm, Rusanov, fixed()), smooth2, degree).0,
                        rhs2(mesh, SubcellBlending::new(WeakForm, naive, fixed()), smooth2, degree).0,
                    ),
                    (
                        rhs2(mesh, SubcellBlending::new(FluxDifferencing(Ranocha), Rusanov, fixed()), smooth2, degree)
                            .0,
                        rhs2(mesh, SubcellBlending::new(FluxDifferencing(Ranocha), naive, fixed()), smooth2, degree).0,
                    ),
                ];
                for (form, (fused, generic)) in ["weak", "split"].iter().zip(pairs) {
                    let scale = generic.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
                    let worst = fused
                        .iter()
                        .flatten()
                        .zip(generic.iter().flatten())
                        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
                    assert!(worst <= 1e-12 * scale, "{name} {form} N = {degree} α = {alpha}: {worst:e} of {scale:e}");
                }
            }
        }
    }
    let perturbed = DgSpace::new(&perturbed_square(4, true), DgParams { degree: 3, ..Default::default() }).unwrap();
    assert!((0..perturbed.n_elements()).all(|e| !perturbed.is_affine(e)));
    assert!(!perturbed.is_affine(perturbed.n_elements()));
}

/// The subcell finite volume keeps a uniform flow uniform on perturbed 2-D
/// and 3-D meshes (the cumulative subcell normals).
#[test]
fn subcell_finite_volume_preserves_the_free_stream_on_perturbed_meshes() {
    let u0 = state::<2, 4>(1.2, [300.0, -120.0], 1e5);
    for degree in [2, 4] {
        let (du, _) = rhs2(
            &perturbed_square(4, false),
            SubcellBlending::new(WeakForm, Hllc::default(), FixedBlending::new(1.0).unwrap()),
            |_| u0,
            degree,
        );
        let worst = du.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        // Scale: flux magnitude / element size ~ (ρ v² + p) / h = 2e5 / 0.25.
        assert!(worst < 1e-10 * 8e5, "2-D N = {degree}: {worst:e}");
    }
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1.0, 3, false).build().unwrap();
    mesh.perturb(0.2, 3).unwrap();
    let u3 = state::<3, 5>(1.2, [300.0, -120.0, 50.0], 1e5);
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let vol = SubcellBlending::new(WeakForm, Hlle, FixedBlending::new(0.7).unwrap());
    let mut dg = Dg::new(&mesh, euler::<3>(), Hlle, vol, bcs, DgParams { degree: 3, ..Default::default() }).unwrap();
    let u = dg.project(|_| u3);
    let mut du = vec![[0.0; 5]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    let worst = du.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(worst < 1e-10 * 6e5, "3-D: {worst:e}");
}

/// On a periodic perturbed mesh the blended scheme conserves every variable
/// for any factor (sum of w J du = 0 to round-off), with the indicator active.
#[test]
fn blending_is_conservative() {
    let mesh = perturbed_square(5, true);
    let jump = |x: &[f64; 2]| {
        let inside = (x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2) < 0.06;
        if inside { state::<2, 4>(2.0, [80.0, 10.0], 3e5) } else { smooth2(x) }
    };
    let high = FluxDifferencing(Ranocha);
    let vol = SubcellBlending::new(high, LocalLaxFriedrichs::default(), HennemannGassner::new(DensityTimesPressure));
    let mut dg = dg2(&mesh, vol, 3);
    let u = dg.project(jump);
    let mut du = vec![[0.0; 4]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    let alpha: Vec<f64> = dg.first_operator().volume_cache().chunks(2).map(|c| c[0]).collect();
    assert!(alpha.iter().any(|&a| a > 0.1) && alpha.contains(&0.0), "{alpha:?}");
    assert_conserves(dg.space(), &du, "indicator");
    // The pure subcell finite volume too.
    let vol = SubcellBlending::new(high, LocalLaxFriedrichs::default(), FixedBlending::new(1.0).unwrap());
    let mut dg = dg2(&mesh, vol, 3);
    dg.rhs(&u, 0.0, &mut du).unwrap();
    assert_conserves(dg.space(), &du, "alpha = 1");
    // The Rusanov subcell flux (its nodal-parts kernel on these curved elements), against the
    // per-interface loop of the same flux (LLF with the naive speeds) and for conservation.
    let naive = LocalLaxFriedrichs { speeds: WaveSpeedEstimate::Naive };
    for alpha in [0.4, 1.0] {
        let fixed = || FixedBlending::new(alpha).unwrap();
        let (nodal, dg) = rhs2(&mesh, SubcellBlending::new(WeakForm, Rusanov, fixed()), jump, 3);
        assert_conserves(dg.space(), &nodal, "Rusanov, curved kernel");
        let (generic, _) = rhs2(&mesh, SubcellBlending::new(WeakForm, naive, fixed()), jump, 3);
        let scale = generic.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let worst = nodal.iter().flatten().zip(generic.iter().flatten()).fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        assert!(worst <= 1e-12 * scale, "α = {alpha}: {worst:e} of {scale:e}");
    }
}

/// sum of w J du over the (periodic) mesh vanishes to round-off for every variable.
fn assert_conserves(space: &DgSpace<2>, du: &[[f64; 4]], what: &str) {
    let total = space.integral(du).unwrap();
    let scale = space.integral(&du.iter().map(|d| d.map(f64::abs)).collect::<Vec<_>>()).unwrap();
    for k in 0..4 {
        assert!(total[k].abs() <= 1e-13 * scale[k], "{what}, variable {k}: {:e} of {:e}", total[k], scale[k]);
    }
}

// ---------------------------------------------------------------- Zhang–Shu

fn space1(degree: usize, parallelism: Parallelism) -> DgSpace<1> {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 3, false).build().unwrap();
    DgSpace::new(&mesh, DgParams { degree, parallelism, ..Default::default() }).unwrap()
}

fn mean(space: &DgSpace<1>, ue: &[[f64; 3]]) -> [f64; 3] {
    let w = space.operators().weights();
    std::array::from_fn(|k| ue.iter().zip(w).map(|(u, w)| u[k] * w).sum::<f64>() / 2.0)
}

#[test]
fn zhang_shu_keeps_the_mean_and_lifts_the_nodes() {
    let law = euler::<1>();
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let space = space1(3, par);
        let mut u: Vec<[f64; 3]> = (0..12).map(|g| state::<1, 3>(1.0 + 0.1 * g as f64, [50.0], 1e5)).collect();
        // Element 1: a negative density node; element 2: a negative pressure node.
        u[5][0] = -0.2;
        u[9] = [1.0, 0.0, -1e3];
        let before = u.clone();
        let mut limiter = ZhangShuLimiter::new(law);
        let monitor = limiter.monitor();
        limiter.limit(&space, &mut u, 0.0).unwrap();
        assert_eq!(u[..4], before[..4], "an admissible element is untouched");
        for e in 1..3 {
            let (m0, m1) = (mean(&space, &before[e * 4..e * 4 + 4]), mean(&space, &u[e * 4..e * 4 + 4]));
            for k in 0..3 {
                assert!((m0[k] - m1[k]).abs() <= 1e-14 * m0[k].abs().max(1.0), "element {e} var {k}");
            }
            let (rho_bar, p_bar) = (m0[0], law.pressure(&m0));
            // Every node clears the floors (the test's mean differs from the limiter's by roundings only).
            for ui in &u[e * 4..e * 4 + 4] {
                assert!(ui[0] >= 1e-10 * rho_bar * (1.0 - 1e-9), "{ui:?}");
                assert!(law.pressure(ui) >= 1e-10 * p_bar * (1.0 - 1e-12), "{ui:?}: p = {}", law.pressure(ui));
            }
        }
        // The pressure root is exact: the limited node sits at the floor, not far above.
        let m2 = mean(&space, &before[8..12]);
        let p9 = law.pressure(&u[9]);
        assert!((p9 / (1e-10 * law.pressure(&m2)) - 1.0).abs() < 1e-4, "p = {p9:e}");
        // Element 1's density-limited node, near vacuum with its momentum kept, needed the pressure step too.
        assert!(law.pressure(&u[5]) >= 1e-10 * law.pressure(&mean(&space, &before[4..8])) * (1.0 - 1e-12));
        let b = monitor.bounds();
        assert_eq!((b.limited_elements, b.calls), (2, 1));
        assert!(b.min_density > 0.0 && b.min_pressure > 0.0 && b.min_entropy > 0.0);
        monitor.reset();
        assert_eq!(monitor.bounds().calls, 0);
    }
}

#[test]
fn zhang_shu_refuses_an_inadmissible_mean_naming_the_element() {
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let space = space1(2, par);
        let mut u: Vec<[f64; 3]> = vec![state::<1, 3>(1.0, [0.0], 1e5); 9];
        for g in [3, 4, 5, 6, 7, 8] {
            u[g][0] = -1.0;
        }
        match ZhangShuLimiter::new(euler::<1>()).limit(&space, &mut u, 2.5) {
            Err(DgError::InvalidState { element, time, reason, .. }) => {
                assert_eq!((element, time), (1, 2.5), "the first bad element in order");
                assert!(reason.contains("element mean"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
    }
    let space = space1(2, Parallelism::Serial);
    let mut short = vec![state::<1, 3>(1.0, [0.0], 1e5); 8];
    assert!(matches!(
        ZhangShuLimiter::new(euler::<1>()).limit(&space, &mut short, 0.0),
        Err(DgError::SizeMismatch { expected: 9, got: 8, .. })
    ));
    assert!(ZhangShuLimiter::new(euler::<1>()).with_relative_floor(0.0).is_err());
    assert!(ZhangShuLimiter::new(euler::<1>()).with_relative_floor(f64::NAN).is_err());
    assert_eq!(ZhangShuLimiter::<1>::courant_number(3), 1.0 / 3.0);
    assert_eq!(ZhangShuLimiter::<1>::courant_number(0), 1.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    /// The factor skips the `exp` of the ramp where α < α_min: it equals the
    /// published formula (logistic ramp, the α_min cut to 0 and to 1, the
    /// α_max cap) for any energy, degree and bounds.
    #[test]
    fn alpha_equals_the_published_ramp(
        energy in 0.0f64..=1.0,
        near in 0.0f64..3.0,
        degree in 1usize..=8,
        alpha_min in 0.0f64..0.4,
        alpha_max in 0.45f64..=1.0,
    ) {
        let hg = HennemannGassner::new(DensityTimesPressure).with_alpha_bounds(alpha_min, alpha_max).unwrap();
        let t = HennemannGassner::<DensityTimesPressure>::threshold(degree);
        // Half the cases near the threshold, where the ramp is neither 0 nor 1.
        for e in [energy, (near * t).min(1.0)] {
            let a = 1.0 / (1.0 + (-SHARPNESS / t * (e - t)).exp());
            let a = if a < alpha_min { 0.0 } else if a > 1.0 - alpha_min { 1.0 } else { a };
            let expected = a.min(alpha_max);
            let got = hg.alpha_of_energy(e, degree).unwrap();
            // Equal, except within round-off of the α_min cut, where the cut may fall either side.
            prop_assert!(got == expected || (expected - alpha_min).abs() < 1e-12, "E = {e}: {got} against {expected}");
        }
    }

    /// ρp without the division by ρ equals ρ times the law's pressure.
    #[test]
    fn density_times_pressure_is_rho_p(rho in 1e-8f64..1e3, v in -3e3f64..3e3, w in -3e3f64..3e3, p in 1e-6f64..1e8) {
        let law = euler::<2>();
        let u = state::<2, 4>(rho, [v, w], p);
        let got = IndicatorVariable::<2, 4, Euler<2>>::value(&DensityTimesPressure, &law, &u);
        let scale = rho * (p + 0.5 * rho * (v * v + w * w));
        prop_assert!((got - rho * law.pressure(&u)).abs() <= 1e-13 * scale, "{got} against {}", rho * law.pressure(&u));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Any element with an admissible mean comes out with every node above
    /// the floors and the same mean.
    #[test]
    fn zhang_shu_output_is_admissible(
        rho in proptest::collection::vec(-1.0f64..3.0, 4),
        v in proptest::collection::vec(-500.0f64..500.0, 4),
        e in proptest::collection::vec(-1e5f64..5e5, 4),
    ) {
        let law = euler::<1>();
        let space = space1(3, Parallelism::Serial);
        let mut u: Vec<[f64; 3]> = vec![state::<1, 3>(1.0, [0.0], 1e5); 12];
        for i in 0..4 {
            u[4 + i] = [rho[i], rho[i] * v[i], e[i] + 0.5 * rho[i].abs() * v[i] * v[i]];
        }
        let m = mean(&space, &u[4..8]);
        // Mean pressure well above the round-off of p near the floor (4e-11 Pa here).
        prop_assume!(m[0] > 1e-3 && law.pressure(&m) > 1e3);
        let before = u.clone();
        ZhangShuLimiter::new(law).limit(&space, &mut u, 0.0).unwrap();
        let m1 = mean(&space, &u[4..8]);
        for k in 0..3 {
            prop_assert!((m[k] - m1[k]).abs() <= 1e-12 * (m[k].abs() + before[4..8].iter().map(|x| x[k].abs()).sum::<f64>()));
        }
        for ui in &u[4..8] {
            prop_assert!(ui[0] >= 1e-10 * m[0] * (1.0 - 1e-9));
            prop_assert!(law.pressure(ui) >= 1e-10 * law.pressure(&m) * (1.0 - 1e-12));
        }
    }

    /// The same in 2-D on a perturbed mesh (the mean weighted by the
    /// Jacobian, two momentum components), with a near-vacuum floor.
    #[test]
    fn zhang_shu_output_is_admissible_on_a_perturbed_2d_mesh(
        rho in proptest::collection::vec(-0.5f64..2.0, 9),
        v in proptest::collection::vec(-800.0f64..800.0, 18),
        e in proptest::collection::vec(-2e5f64..5e5, 9),
    ) {
        let law = euler::<2>();
        let mesh = perturbed_square(2, false);
        let space = DgSpace::new(&mesh, DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
        let mut u = space.project(smooth2);
        for i in 0..9 {
            let (vx, vy) = (v[2 * i], v[2 * i + 1]);
            u[9 + i] = [rho[i], rho[i] * vx, rho[i] * vy, e[i] + 0.5 * rho[i].abs() * (vx * vx + vy * vy)];
        }
        let w = space.operators().weights().to_vec();
        let mean2 = |u: &[[f64; 4]]| -> [f64; 4] {
            let (mut s, mut vol) = ([0.0; 4], 0.0);
            for (i, ui) in u[9..18].iter().enumerate() {
                let wj = w[i % 3] * w[i / 3] / space.inverse_jacobian()[9 + i];
                vol += wj;
                for k in 0..4 {
                    s[k] += wj * ui[k];
                }
            }
            s.map(|x| x / vol)
        };
        let m = mean2(&u);
        prop_assume!(m[0] > 1e-3 && law.pressure(&m) > 1e3);
        let mut limiter = ZhangShuLimiter::new(law).with_relative_floor(1e-12).unwrap();
        limiter.limit(&space, &mut u, 0.0).unwrap();
        let m1 = mean2(&u);
        for k in 0..4 {
            prop_assert!((m[k] - m1[k]).abs() <= 1e-12 * (m[k].abs() + 1e3), "variable {}: {} vs {}", k, m[k], m1[k]);
        }
        for ui in &u[9..18] {
            prop_assert!(ui[0] >= 1e-12 * m[0] * (1.0 - 1e-9), "{:?}", ui);
            prop_assert!(law.pressure(ui) >= 1e-12 * law.pressure(&m) * (1.0 - 1e-9), "{:?}", ui);
        }
    }
}

// ------------------------------------------------ blending factors per step

/// A 1-D Sod tube at N = 3 on 20 elements with Hennemann–Gassner blending at
/// the given frequency, and its initial state.
fn sod_blended(frequency: kinspray::dg::PrePassFrequency) -> (Dg<1, 3, Euler<1>, Hllc, SodBlend>, Vec<[f64; 3]>) {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 20, false).build().unwrap();
    let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Extrapolation);
    let vol = SubcellBlending::new(WeakForm, Hllc::default(), HennemannGassner::new(DensityTimesPressure))
        .with_pre_pass_frequency(frequency);
    let dg =
        Dg::new(&mesh, euler::<1>(), Hllc::default(), vol, bcs, DgParams { degree: 3, ..Default::default() }).unwrap();
    let (l, r) = (state::<1, 3>(1.0, [0.0], 1e5), state::<1, 3>(0.125, [0.0], 1e4));
    let u = dg.project(|x| if x[0] < 0.5 { l } else { r });
    (dg, u)
}

type SodBlend = SubcellBlending<WeakForm, Hllc, HennemannGassner<DensityTimesPressure>>;

#[test]
fn blending_factors_once_per_step_are_those_of_the_step_start() {
    use kinspray::dg::PrePassFrequency::{EveryStage, EveryStep};
    use kinspray::ode::{ButcherTableau, ExplicitRungeKutta, LowStorageRk};
    let (_, u0) = sod_blended(EveryStep);
    let n = u0.len() * 3;
    let mut du = vec![[0.0; 3]; u0.len()];
    // Low-storage (5 stages) and classical RK4: after each step the factors
    // are the step-start state's, bit for bit, with the factors once per step.
    for scheme in ["low-storage", "rk4"] {
        let (mut per_step, _) = sod_blended(EveryStep);
        let (mut per_stage, _) = sod_blended(EveryStage);
        let (mut reference, _) = sod_blended(EveryStage);
        let dt = per_step.max_dt(&u0, 0.0, 0.4).unwrap();
        let mut ls = LowStorageRk::carpenter_kennedy_rk45(n);
        let mut rk4 = ExplicitRungeKutta::new(ButcherTableau::rk4(), n);
        let (mut y, mut z) = (u0.as_flattened().to_vec(), u0.as_flattened().to_vec());
        let mut differ = false;
        for k in 0..10 {
            let t = k as f64 * dt;
            let (start, _) = y.as_chunks::<3>();
            reference.rhs(start, t, &mut du).unwrap();
            if scheme == "rk4" {
                rk4.step(&mut per_step, t, &mut y, dt, None).unwrap();
                rk4.step(&mut per_stage, t, &mut z, dt, None).unwrap();
            } else {
                ls.step(&mut per_step, t, &mut y, dt, None).unwrap();
                ls.step(&mut per_stage, t, &mut z, dt, None).unwrap();
            }
            let want = reference.first_operator().volume_cache();
            assert_eq!(per_step.first_operator().volume_cache(), want, "{scheme} step {k}");
            // Per stage they are the last stage's, which differ from the start state's in some steps
            // (the factors are clamped to 0 and 0.5 in most elements, so not in every step).
            differ |= per_stage.first_operator().volume_cache() != want;
        }
        assert!(differ, "{scheme}: the per-stage factors never differed from the step-start ones");
        // Both runs stay close. Measured relative L1 differences after 10
        // low-storage steps: 7.2e-4 (density), 7.2e-3 (momentum, which lives
        // only between the waves), 8.9e-4 (energy).
        for (c, bound) in [(0, 1.5e-3), (1, 1.5e-2), (2, 2e-3)] {
            let (a, b) = (y.iter().skip(c).step_by(3), z.iter().skip(c).step_by(3));
            let diff: f64 = a.zip(b.clone()).map(|(a, b)| (a - b).abs()).sum();
            let scale: f64 = b.map(|b| b.abs()).sum();
            assert!(diff > 0.0 && diff < bound * scale, "{scheme} variable {c}: relative L1 {:e}", diff / scale);
        }
    }
}

#[test]
fn per_step_factors_are_kept_only_for_the_step_own_evaluations() {
    use kinspray::dg::PrePassFrequency::{EveryStage, EveryStep};
    let (mut per_step, u0) = sod_blended(EveryStep);
    let (mut per_stage, _) = sod_blended(EveryStage);
    let (mut a, mut b) = (vec![[0.0; 3]; u0.len()], vec![[0.0; 3]; u0.len()]);
    // Another state with other factors: the jump one element to the right.
    let (l, r) = (state::<1, 3>(1.0, [0.0], 1e5), state::<1, 3>(0.125, [0.0], 1e4));
    let u = per_stage.project(|x| if x[0] < 0.55 { l } else { r });
    // Without an announced step: the same as per stage, bit for bit.
    for v in [&u0, &u] {
        per_step.rhs(v, 0.0, &mut a).unwrap();
        per_stage.rhs(v, 0.0, &mut b).unwrap();
        assert_eq!(a, b);
        assert_eq!(per_step.first_operator().volume_cache(), per_stage.first_operator().volume_cache());
    }
    per_stage.rhs(&u0, 0.0, &mut b).unwrap();
    let start = per_stage.first_operator().volume_cache().to_vec();
    per_stage.rhs(&u, 0.0, &mut b).unwrap();
    let moved = per_stage.first_operator().volume_cache().to_vec();
    assert_ne!(start, moved, "the test needs states with different factors");
    // A step of two evaluations from u0: both keep u0's factors, the third evaluates afresh.
    per_step.begin_step(&u0, 0.0, 2).unwrap();
    assert_eq!(per_step.first_operator().volume_cache(), &start[..]);
    for k in 0..2 {
        per_step.rhs(&u, 0.0, &mut a).unwrap();
        assert_eq!(per_step.first_operator().volume_cache(), &start[..], "evaluation {k}");
    }
    per_step.rhs(&u, 0.0, &mut a).unwrap();
    assert_eq!(per_step.first_operator().volume_cache(), &moved[..]);
    assert_eq!(a, b);
    // With the factors per stage, an announced step changes nothing.
    per_stage.begin_step(&u0, 0.0, 2).unwrap();
    per_stage.rhs(&u, 0.0, &mut b).unwrap();
    assert_eq!(per_stage.first_operator().volume_cache(), &moved[..]);
}

#[test]
fn begin_step_refuses_a_state_of_another_size() {
    use kinspray::dg::PrePassFrequency::{EveryStage, EveryStep};
    use kinspray::ode::OdeSystem;
    for frequency in [EveryStage, EveryStep] {
        let (mut dg, u0) = sod_blended(frequency);
        match dg.begin_step(&u0[1..], 0.0, 5) {
            Err(DgError::SizeMismatch { what, .. }) => assert_eq!(what, "u", "{frequency:?}"),
            other => panic!("{frequency:?}: {other:?}"),
        }
        let y = u0.as_flattened();
        assert!(OdeSystem::begin_step(&mut dg, 0.0, &y[1..], 5).is_err(), "{frequency:?}");
        // Nothing was kept: the next right-hand side evaluates the factors afresh.
        let mut du = vec![[0.0; 3]; u0.len()];
        dg.rhs(&u0, 0.0, &mut du).unwrap();
    }
}
