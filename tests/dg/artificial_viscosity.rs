//! Artificial viscosity (issue #14, item 2): the Persson–Peraire sensor and
//! ramp, the continuous viscosity field, the term through the second-order
//! operator, its step limit and its input checks.

use kinspray::basis::vandermonde::orthonormal_legendre;
use kinspray::dg::kernel::{Dynamic, LineLength};
use kinspray::dg::shock_capturing::{
    ArtificialViscosity, Density, DensityTimesPressure, ElementData, ElementViscosity, FixedViscosity, PerssonPeraire,
    SENSOR_FLOOR, ViscositySensor,
};
use kinspray::dg::{
    Accumulate, BoundaryConditions, DgError, DgOperators, DgParams, DgSpace, Dirichlet, ParabolicOperator, Parallelism,
    SpatialOperator, ViscousScheme,
};
use kinspray::equations::{AdvectionDiffusion, Euler, LinearAdvection, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};

fn euler<const D: usize>() -> Euler<D> {
    Euler::new(IdealGas::AIR)
}

fn state<const D: usize, const NV: usize>(rho: f64, v: [f64; D], p: f64) -> [f64; NV] {
    euler::<D>().conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

fn perturbed_square(n: usize) -> UnstructuredMesh<2> {
    let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, n, true).build().unwrap();
    mesh.perturb(0.2, 7).unwrap();
    mesh
}

/// A density jump on a circle of radius 0.3 at pressure 1e5 Pa, moving at (30, -20) m/s.
fn bubble(x: &[f64; 2]) -> [f64; 4] {
    let r = ((x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2)).sqrt();
    state::<2, 4>(if r < 0.3 { 1.2 } else { 0.15 }, [30.0, -20.0], 1e5)
}

type Pp = PerssonPeraire<Density>;

fn av2(space: &DgSpace<2>, sensor: Pp) -> ArtificialViscosity<2, 4, Euler<2>, Pp> {
    ArtificialViscosity::new(space, euler::<2>(), sensor, ViscousScheme::Br1, BoundaryConditions::new()).unwrap()
}

#[test]
fn threshold_and_ramp_have_the_persson_peraire_shape() {
    let pp = PerssonPeraire::new(Density);
    // s0 = -(c0 + 4 log10 N) with c0 = 3.
    assert_eq!(pp.threshold(1), -3.0);
    assert!((pp.threshold(3) - -(3.0 + 4.0 * 3f64.log10())).abs() < 1e-15);
    assert!((pp.threshold(10) - -7.0).abs() < 1e-15);
    let s0 = pp.threshold(3);
    assert_eq!(pp.ramp(s0 - 1.0 - 1e-12, 3), 0.0);
    assert!(pp.ramp(s0 - 1.0, 3).abs() < 1e-15);
    assert!((pp.ramp(s0, 3) - 0.5).abs() < 1e-15);
    assert!((pp.ramp(s0 + 0.5, 3) - 0.5 * (1.0 + (std::f64::consts::PI / 4.0).sin())).abs() < 1e-15);
    assert_eq!(pp.ramp(s0 + 1.0 + 1e-12, 3), 1.0);
    assert_eq!(pp.ramp(f64::NEG_INFINITY, 3), 0.0);
    assert_eq!(pp.ramp(f64::NAN, 3), 0.0);
    // Monotone across the ramp.
    let r: Vec<f64> = (0..=40).map(|k| pp.ramp(s0 - 1.0 + k as f64 / 20.0, 3)).collect();
    assert!(r.windows(2).all(|w| w[1] >= w[0]), "{r:?}");
    let wide = PerssonPeraire::new(Density).with_ramp_half_width(2.0).unwrap().with_threshold_offset(4.0).unwrap();
    assert!((wide.ramp(-(4.0 + 4.0 * 2f64.log10()) + 2.0, 2) - 1.0).abs() < 1e-15);
}

/// One 1-D element of degree 3 with density $1\,\tilde P_0 + c\,\tilde P_3$
/// (orthonormal Legendre) at rest and 1e5 Pa: $S = c^2/(1 + c^2)$, and
/// $\varepsilon = r(s)\,\lambda h / N$ with $\lambda$ the largest sound speed.
#[test]
fn the_sensor_is_the_highest_mode_share_and_the_viscosity_its_ramp() {
    let ops = DgOperators::new(3).unwrap();
    let law = euler::<1>();
    let element = |c: f64| -> Vec<[f64; 3]> {
        ops.nodes()
            .iter()
            .map(|&xi| {
                let rho = orthonormal_legendre(0, xi) + c * orthonormal_legendre(3, xi);
                state::<1, 3>(rho, [0.0], 1e5)
            })
            .collect()
    };
    let speed = |u: &[[f64; 3]]| u.iter().map(|s| (1.4 * 1e5 / s[0]).sqrt()).fold(0.0, f64::max);
    let pp = PerssonPeraire::new(Density);
    let h = 2e-3;
    // Well above the ramp: the full viscosity.
    let u = element(0.1);
    let got: ElementViscosity = pp.element_viscosity(&law, &ops, Dynamic(4), &u, &ElementData::of_size(h)).unwrap();
    assert!((got.sensor - (0.01f64 / 1.01).log10()).abs() < 1e-12, "{got:?}");
    let full = speed(&u) * h / 3.0;
    assert!((got.viscosity - full).abs() < 1e-13 * full, "{got:?} vs {full}");
    // At s = s0: half of it.
    let s = 10f64.powf(pp.threshold(3));
    let u = element((s / (1.0 - s)).sqrt());
    let got = pp.element_viscosity(&law, &ops, Dynamic(4), &u, &ElementData::of_size(h)).unwrap();
    assert!((got.sensor - pp.threshold(3)).abs() < 1e-9, "{got:?}");
    let half = 0.5 * speed(&u) * h / 3.0;
    assert!((got.viscosity - half).abs() < 1e-7 * half, "{got:?} vs {half}");
    // The scale and the cap.
    let scaled = PerssonPeraire::new(Density).with_viscosity_scale(0.25).unwrap();
    let u = element(0.1);
    assert!(
        (scaled.element_viscosity(&law, &ops, Dynamic(4), &u, &ElementData::of_size(h)).unwrap().viscosity
            - 0.25 * full)
            .abs()
            < 1e-13 * full
    );
    let capped = PerssonPeraire::new(Density).with_max_viscosity(0.1 * full).unwrap();
    assert_eq!(
        capped.element_viscosity(&law, &ops, Dynamic(4), &u, &ElementData::of_size(h)).unwrap().viscosity,
        0.1 * full
    );
    // A linear density has no highest mode: no viscosity, the floor as sensor.
    let linear: Vec<[f64; 3]> = ops.nodes().iter().map(|&xi| state::<1, 3>(1.0 + 0.5 * xi, [0.0], 1e5)).collect();
    let got = pp.element_viscosity(&law, &ops, Dynamic(4), &linear, &ElementData::of_size(h)).unwrap();
    assert_eq!(got.viscosity, 0.0);
    assert!(got.sensor < -12.0, "{got:?}");
    // Bad element size or too few states: errors, not numbers.
    for bad in [0.0, -h, f64::NAN, f64::INFINITY] {
        let (node, reason) = pp.element_viscosity(&law, &ops, Dynamic(4), &u, &ElementData::of_size(bad)).unwrap_err();
        assert!(node == 0 && reason.contains("element size"), "{reason}");
    }
    assert!(
        pp.element_viscosity(&law, &ops, Dynamic(4), &u[..3], &ElementData::of_size(h))
            .unwrap_err()
            .1
            .contains("3 states")
    );
    assert!(pp.element_viscosity(&law, &ops, Dynamic(4), &[] as &[[f64; 3]], &ElementData::of_size(h)).is_err());
    let uniform = vec![state::<1, 3>(1.0, [0.0], 1e5); 4];
    assert_eq!(
        pp.element_viscosity(&law, &ops, Dynamic(4), &uniform, &ElementData::of_size(h)).unwrap(),
        ElementViscosity { sensor: SENSOR_FLOOR, viscosity: 0.0 }
    );
}

/// The viscosity is continuous across every face of a perturbed periodic
/// mesh (the periodic seam included), never above the largest element value,
/// and reaches the neighbours of a flagged element.
#[test]
fn the_viscosity_is_continuous_and_bounded_by_the_element_values() {
    let mesh = perturbed_square(6);
    for par in [Parallelism::Serial, Parallelism::Rayon] {
        let space = DgSpace::new(&mesh, DgParams { degree: 3, parallelism: par, ..Default::default() }).unwrap();
        let av = av2(&space, PerssonPeraire::new(Density));
        let u = space.project(bubble);
        let f = av.fields(&space, &u, 0.0).unwrap();
        let top = f.element_viscosity.iter().copied().fold(0.0, f64::max);
        let flagged = f.element_viscosity.iter().filter(|&&v| v > 0.0).count();
        assert!(top > 0.0 && flagged < space.n_elements(), "{flagged} of {} flagged", space.n_elements());
        assert!(f.viscosity.iter().all(|&v| (0.0..=top * (1.0 + 1e-14)).contains(&v)));
        // Group nodes by position modulo the period.
        let key = |x: &[f64; 2]| x.map(|c| ((c * 1e9).round() as i64).rem_euclid(1_000_000_000));
        let mut groups = std::collections::HashMap::<[i64; 2], Vec<f64>>::new();
        for (x, v) in space.node_coordinates().iter().zip(&f.viscosity) {
            groups.entry(key(x)).or_default().push(*v);
        }
        let shared = groups.values().filter(|g| g.len() > 1).count();
        assert!(shared > 100, "{shared} shared positions");
        for g in groups.values() {
            let (lo, hi) = g.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
            assert!(hi - lo <= 1e-13 * top, "a jump of {} in {g:?}", hi - lo);
        }
        // Some node of an unflagged element is viscous (it touches a flagged one).
        let nn = space.nodes_per_element();
        let reached = (0..space.n_elements())
            .filter(|&e| f.element_viscosity[e] == 0.0 && f.viscosity[e * nn..(e + 1) * nn].iter().any(|&v| v > 0.0))
            .count();
        assert!(reached > 0);
        assert_eq!(f.sensor.len(), space.n_nodes());
    }
}

/// A constant viscosity on linear advection is the advection–diffusion
/// operator with that diffusivity: the same right-hand side and step limit,
/// on a periodic mesh and on a bounded one with Dirichlet data (the
/// boundary flux path).
#[test]
fn a_constant_viscosity_is_the_advection_diffusion_operator() {
    let nu = 2.5e-3;
    let g = |x: &[f64; 2], _t: f64| [(6.0 * x[0]).sin() * (4.0 * x[1]).cos() + x[0] * x[1]];
    for (mesh, bounded) in [(perturbed_square(4), false), (bounded_square(4), true)] {
        for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
            let space =
                DgSpace::new(&mesh, DgParams { degree: 4, parallelism: Parallelism::Serial, ..Default::default() })
                    .unwrap();
            let law = LinearAdvection::new([1.0, -0.5]);
            let bcs = || BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(g));
            let mut av =
                ArtificialViscosity::new(&space, law, FixedViscosity::new(nu).unwrap(), scheme, bcs()).unwrap();
            let ad = AdvectionDiffusion::new([1.0, -0.5], nu).unwrap();
            let mut visc = ParabolicOperator::new(&space, ad, scheme, bcs()).unwrap();
            assert_eq!(!mesh.boundary_tags().is_empty(), bounded);
            let u = space.project(|x| [(6.0 * x[0]).sin() * (4.0 * x[1]).cos() + x[0] * x[1]]);
            let (mut a, mut b) = (vec![[0.0]; u.len()], vec![[0.0]; u.len()]);
            av.apply(&space, &u, 0.0, &mut a, Accumulate::Overwrite).unwrap();
            visc.apply(&space, &u, 0.0, &mut b, Accumulate::Overwrite).unwrap();
            let scale = b.iter().map(|v| v[0].abs()).fold(0.0, f64::max);
            assert!(scale > 0.0);
            for (x, y) in a.iter().zip(&b) {
                assert!((x[0] - y[0]).abs() <= 1e-14 * scale, "{scheme}: {} vs {}", x[0], y[0]);
            }
            let (da, db) = (av.max_dt(&space, &u, 0.0, 0.9).unwrap(), visc.max_dt(&space, &u, 0.0, 0.9).unwrap());
            assert!((da - db).abs() <= 1e-15 * db, "{scheme}: {da} vs {db}");
            let (mut ea, mut eb) = (vec![0.0; space.n_elements()], vec![0.0; space.n_elements()]);
            av.element_dt(&space, &u, 0.0, 0.9, &mut ea).unwrap();
            visc.element_dt(&space, &u, 0.0, 0.9, &mut eb).unwrap();
            assert_eq!(ea, eb);
            // Add mode adds the same term.
            let mut c = vec![[1.0]; u.len()];
            av.apply(&space, &u, 0.0, &mut c, Accumulate::Add).unwrap();
            assert!(c.iter().zip(&a).all(|(c, a)| (c[0] - 1.0 - a[0]).abs() <= 1e-14 * scale.max(1.0)));
            // The same boundary fluxes.
            let nb = space.n_boundary_faces() * space.nodes_per_face();
            let (mut fa, mut fb) = (vec![[0.0]; nb], vec![[0.0]; nb]);
            av.add_boundary_flux(&space, &mut fa).unwrap();
            visc.add_boundary_flux(&space, &mut fb).unwrap();
            assert!(fa.iter().zip(&fb).all(|(x, y)| (x[0] - y[0]).abs() <= 1e-14 * scale));
            assert_eq!(fa.iter().any(|v| v[0] != 0.0), bounded);
        }
    }
}

fn bounded_square(n: usize) -> UnstructuredMesh<2> {
    let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, n, false).build().unwrap();
    mesh.perturb(0.2, 7).unwrap();
    mesh
}

/// A sensor whose viscosity is 1e-3 m²/s times the element's mean nodal
/// state: on $u = x^2$ over [0.5, 1.5] it rises from element to element.
#[derive(Clone, Copy, Debug)]
struct MeanState;

impl ViscositySensor<1, 1, LinearAdvection<1>> for MeanState {
    fn element_viscosity<N: LineLength>(
        &self,
        _: &LinearAdvection<1>,
        _: &DgOperators,
        _: N,
        u: &[[f64; 1]],
        _: &ElementData<1>,
    ) -> Result<ElementViscosity, (usize, String)> {
        Ok(ElementViscosity { sensor: 0.0, viscosity: 1e-3 * u.iter().map(|v| v[0]).sum::<f64>() / u.len() as f64 })
    }
    fn name(&self) -> &'static str {
        "mean-state"
    }
}

/// A viscosity that varies: with the element values rising left to right,
/// each vertex takes its right element's value and ε is linear inside each
/// element; on $u = x^2$ (Dirichlet ends) $\varepsilon u'$ is quadratic, so
/// at N = 3 the term is exactly $(\varepsilon\,2x)' = 2\varepsilon + 2x\varepsilon'$
/// at every node, for BR1 and LDG.
#[test]
fn a_varying_viscosity_gives_the_exact_divergence_of_a_polynomial_flux() {
    let mesh = CartesianMesh::<1>::new([0.5], [1.5], [6], [false]).build().unwrap();
    let space =
        DgSpace::new(&mesh, DgParams { degree: 3, parallelism: Parallelism::Serial, ..Default::default() }).unwrap();
    let exact = |x: &[f64; 1], _t: f64| [x[0] * x[0]];
    let u = space.project(|x| exact(x, 0.0));
    let nn = space.nodes_per_element();
    let element: Vec<f64> = u.chunks(nn).map(|e| 1e-3 * e.iter().map(|v| v[0]).sum::<f64>() / nn as f64).collect();
    assert!(element.windows(2).all(|w| w[1] > w[0]));
    let vertex: Vec<f64> = (0..=6).map(|k| element[k.min(5)]).collect();
    let h = 1.0 / 6.0;
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        let bcs = BoundaryConditions::new().with_all(mesh.boundary_tags(), || Dirichlet(exact));
        let mut av = ArtificialViscosity::new(&space, LinearAdvection::new([1.0]), MeanState, scheme, bcs).unwrap();
        let f = av.fields(&space, &u, 0.0).unwrap();
        let mut du = vec![[0.0]; u.len()];
        av.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap();
        for (i, (x, d)) in space.node_coordinates().iter().zip(&du).enumerate() {
            let e = i / nn;
            let slope = (vertex[e + 1] - vertex[e]) / h;
            let eps = vertex[e] + (x[0] - (0.5 + e as f64 * h)) * slope;
            assert!((f.viscosity[i] - eps).abs() <= 1e-15, "{scheme}: node {i}: ε {} vs {eps}", f.viscosity[i]);
            let want = 2.0 * eps + 2.0 * x[0] * slope;
            assert!((d[0] - want).abs() <= 1e-9 * want.abs(), "{scheme}: node {i}: {} vs {want}", d[0]);
        }
    }
}

/// The vertex maximum in 3-D: continuous across every face of a perturbed
/// periodic hex mesh.
#[test]
fn the_viscosity_is_continuous_in_three_dimensions() {
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1.0, 4, true).build().unwrap();
    mesh.perturb(0.2, 3).unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
    let law = euler::<3>();
    let sensor = PerssonPeraire::new(Density);
    let av = ArtificialViscosity::new(&space, law, sensor, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let u = space.project(|x| {
        let r = ((x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2) + (x[2] - 0.4).powi(2)).sqrt();
        state::<3, 5>(if r < 0.3 { 1.2 } else { 0.15 }, [30.0, -20.0, 10.0], 1e5)
    });
    let f = av.fields(&space, &u, 0.0).unwrap();
    let top = f.element_viscosity.iter().copied().fold(0.0, f64::max);
    assert!(top > 0.0 && f.element_viscosity.contains(&0.0));
    let key = |x: &[f64; 3]| x.map(|c| ((c * 1e9).round() as i64).rem_euclid(1_000_000_000));
    let mut groups = std::collections::HashMap::<[i64; 3], Vec<f64>>::new();
    for (x, v) in space.node_coordinates().iter().zip(&f.viscosity) {
        groups.entry(key(x)).or_default().push(*v);
    }
    assert!(groups.values().filter(|g| g.len() == 8).count() > 10, "vertices shared by eight elements");
    for g in groups.values() {
        let (lo, hi) = g.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        assert!(hi - lo <= 1e-13 * top, "a jump of {} in {g:?}", hi - lo);
    }
}

/// A sensor that returns a viscosity outside [0, inf) is an error naming the element.
#[test]
fn a_sensor_giving_a_bad_viscosity_is_an_error() {
    #[derive(Clone, Copy, Debug)]
    struct Bad(f64);
    impl ViscositySensor<1, 1, LinearAdvection<1>> for Bad {
        fn element_viscosity<N: LineLength>(
            &self,
            _: &LinearAdvection<1>,
            _: &DgOperators,
            _: N,
            _: &[[f64; 1]],
            _: &ElementData<1>,
        ) -> Result<ElementViscosity, (usize, String)> {
            Ok(ElementViscosity { sensor: 0.0, viscosity: self.0 })
        }
        fn name(&self) -> &'static str {
            "bad"
        }
    }
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 4, true).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
    let u = space.project(|x| [x[0]]);
    for v in [f64::NAN, -1.0, f64::INFINITY] {
        let law = LinearAdvection::new([1.0]);
        let mut av =
            ArtificialViscosity::new(&space, law, Bad(v), ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
        let mut du = vec![[0.0]; u.len()];
        match av.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap_err() {
            DgError::InvalidState { element, reason, .. } => {
                assert_eq!(element, 0);
                assert!(reason.contains("sensor `bad`"), "{reason}");
            }
            other => panic!("{other}"),
        }
        assert!(av.max_dt(&space, &u, 0.0, 1.0).is_err());
    }
}

/// The term is a divergence: on a periodic mesh it changes no total, for
/// the sensor's continuous viscosity on the bubble.
#[test]
fn the_term_conserves_every_variable() {
    let mesh = perturbed_square(6);
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    for scheme in [ViscousScheme::Br1, ViscousScheme::Ldg] {
        let sensor = PerssonPeraire::new(Density);
        let mut av = ArtificialViscosity::new(&space, euler::<2>(), sensor, scheme, BoundaryConditions::new()).unwrap();
        let u = space.project(bubble);
        let mut du = vec![[0.0; 4]; u.len()];
        av.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap();
        let total = space.integral(&du).unwrap();
        let size = space.integral(&du.iter().map(|v| v.map(f64::abs)).collect::<Vec<_>>()).unwrap();
        for k in 0..4 {
            assert!(size[k] > 0.0, "{scheme}: variable {k} untouched");
            assert!(total[k].abs() <= 1e-12 * size[k], "{scheme}: variable {k}: {} of {}", total[k], size[k]);
        }
        // The density spreads: it falls inside the bubble's edge and rises outside.
        let nn = space.nodes_per_element();
        assert!(du.iter().any(|v| v[0] < 0.0) && du.iter().any(|v| v[0] > 0.0), "{nn}");
    }
}

/// A smooth flow gets no viscosity: the isentropic vortex at N = 3 on
/// 8² to 32² elements of [-5, 5]²; the term is zero and sets no step limit.
#[test]
fn a_smooth_flow_gets_no_viscosity() {
    use kinspray::verify::ExactSolution;
    use kinspray::verify::cases::IsentropicVortex;
    let vortex = IsentropicVortex::standard();
    for cells in [8, 16, 32] {
        let mesh = CartesianMesh::<2>::cube(-5.0, 5.0, cells, true).build().unwrap();
        let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
        let mut av = av2(&space, PerssonPeraire::new(Density));
        let u = space.project(|x| vortex.at(x, 0.0));
        let f = av.fields(&space, &u, 0.0).unwrap();
        let worst = f.sensor.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(f.viscosity.iter().all(|&v| v == 0.0), "{cells}²: sensor up to {worst}");
        let mut du = vec![[7.0; 4]; u.len()];
        av.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap();
        assert!(du.iter().all(|v| *v == [0.0; 4]));
        assert_eq!(av.max_dt(&space, &u, 0.0, 1.0).unwrap(), f64::INFINITY);
    }
}

/// The step limit follows the viscosity: finite with a jump, longer when
/// the viscosity is capped, per element no shorter than the global one.
#[test]
fn the_step_limit_follows_the_viscosity() {
    let mesh = perturbed_square(10);
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let u = space.project(bubble);
    let free = av2(&space, PerssonPeraire::new(Density));
    let dt = free.max_dt(&space, &u, 0.0, 1.0).unwrap();
    assert!(dt > 0.0 && dt.is_finite());
    let top = free.fields(&space, &u, 0.0).unwrap().viscosity.iter().copied().fold(0.0, f64::max);
    let capped = av2(&space, PerssonPeraire::new(Density).with_max_viscosity(0.1 * top).unwrap());
    let f = capped.fields(&space, &u, 0.0).unwrap();
    assert!(f.viscosity.iter().all(|&v| v <= 0.1 * top * (1.0 + 1e-14)));
    let dt_capped = capped.max_dt(&space, &u, 0.0, 1.0).unwrap();
    assert!(dt_capped > 5.0 * dt, "{dt_capped} vs {dt}");
    let mut local = vec![0.0; space.n_elements()];
    free.element_dt(&space, &u, 0.0, 1.0, &mut local).unwrap();
    let smallest = local.iter().copied().fold(f64::INFINITY, f64::min);
    assert!((smallest - dt).abs() <= 1e-14 * dt);
    assert!(local.contains(&f64::INFINITY), "an element far from the jump has no viscous limit");
    assert!(matches!(free.max_dt(&space, &u, 0.0, 0.0), Err(DgError::InvalidParameter { field: "cfl", .. })));
}

#[test]
fn bad_settings_and_states_are_errors() {
    let field = |e: DgError| match e {
        DgError::InvalidParameter { field, .. } => field,
        other => panic!("{other}"),
    };
    assert_eq!(field(PerssonPeraire::new(Density).with_threshold_offset(f64::NAN).unwrap_err()), "threshold_offset");
    for k in [0.0, -1.0, f64::INFINITY, f64::NAN] {
        assert_eq!(field(PerssonPeraire::new(Density).with_ramp_half_width(k).unwrap_err()), "ramp_half_width");
    }
    for c in [-1.0, f64::INFINITY, f64::NAN] {
        assert_eq!(field(PerssonPeraire::new(Density).with_viscosity_scale(c).unwrap_err()), "viscosity_scale");
        assert_eq!(field(FixedViscosity::new(c).unwrap_err()), "viscosity");
    }
    for c in [0.0, -1.0, f64::NAN] {
        assert_eq!(field(PerssonPeraire::new(Density).with_max_viscosity(c).unwrap_err()), "max_viscosity");
    }
    assert!(PerssonPeraire::new(Density).with_max_viscosity(f64::INFINITY).is_ok());
    // Degree 0 has no gradient.
    let mesh = perturbed_square(3);
    let p0 = DgSpace::new(&mesh, DgParams { degree: 0, ..Default::default() }).unwrap();
    let err = ArtificialViscosity::<2, 4, _, _>::new(
        &p0,
        euler::<2>(),
        PerssonPeraire::new(DensityTimesPressure),
        ViscousScheme::Br1,
        BoundaryConditions::new(),
    )
    .err()
    .unwrap();
    assert_eq!(field(err), "degree");
    // A NaN density is named with its element and node.
    let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
    let mut av = av2(&space, PerssonPeraire::new(Density));
    let mut u = space.project(bubble);
    let nn = space.nodes_per_element();
    u[4 * nn + 2][0] = f64::NAN;
    let mut du = vec![[0.0; 4]; u.len()];
    match av.apply(&space, &u, 1.5, &mut du, Accumulate::Overwrite).unwrap_err() {
        DgError::InvalidState { time, element, node, .. } => assert_eq!((time, element, node), (1.5, 4, 2)),
        other => panic!("{other}"),
    }
    assert!(av.max_dt(&space, &u, 0.0, 1.0).is_err());
    // Sizes are checked.
    assert!(av.fields(&space, &u[1..], 0.0).is_err());
    let other = DgSpace::new(&perturbed_square(4), DgParams { degree: 2, ..Default::default() }).unwrap();
    let v = other.project(bubble);
    assert!(av.max_dt(&other, &v, 0.0, 1.0).is_err());
}

/// With the viscosity once per step, the step's own right-hand sides use the
/// viscosity of the step's start state, and every other evaluation its own.
#[test]
fn per_step_viscosity_is_kept_only_for_the_step_own_evaluations() {
    use kinspray::dg::PrePassFrequency::{EveryStage, EveryStep};
    let mesh = perturbed_square(8);
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let pp = || PerssonPeraire::new(Density);
    let mut per_step = av2(&space, pp()).with_pre_pass_frequency(EveryStep);
    let mut per_stage = av2(&space, pp()).with_pre_pass_frequency(EveryStage);
    let u0 = space.project(bubble);
    // Another state with another viscosity: the bubble shifted by an element.
    let u = space.project(|x: &[f64; 2]| bubble(&[x[0] - 0.125, x[1]]));
    let (mut a, mut b) = (vec![[0.0; 4]; u0.len()], vec![[0.0; 4]; u0.len()]);
    let rhs = |op: &mut ArtificialViscosity<2, 4, Euler<2>, Pp>, v: &[[f64; 4]], out: &mut Vec<[f64; 4]>| {
        op.apply(&space, v, 0.0, out, Accumulate::Overwrite).unwrap();
    };
    // Without an announced step: the same as per stage, bit for bit.
    for v in [&u0, &u] {
        rhs(&mut per_step, v, &mut a);
        rhs(&mut per_stage, v, &mut b);
        assert_eq!(a, b);
    }
    assert!(a.iter().any(|d| d.iter().any(|x| *x != 0.0)), "the states must get viscosity");
    // A step of two evaluations from u0: the first at u0 is the per-stage one,
    // the second (at u) keeps u0's viscosity, the third evaluates afresh.
    per_step.begin_step(&space, &u0, 0.0, 2).unwrap();
    rhs(&mut per_step, &u0, &mut a);
    rhs(&mut per_stage, &u0, &mut b);
    assert_eq!(a, b);
    rhs(&mut per_step, &u, &mut a);
    rhs(&mut per_stage, &u, &mut b);
    assert_ne!(a, b, "u0's viscosity applied to u differs from u's own");
    rhs(&mut per_step, &u, &mut a);
    assert_eq!(a, b);
    // Per stage an announced step changes nothing.
    per_stage.begin_step(&space, &u0, 0.0, 2).unwrap();
    rhs(&mut per_stage, &u, &mut a);
    assert_eq!(a, b);
}
