//! Hartmann's residual-based viscosity (issue #14, item 2): the interface
//! residual against hand values, its decay in smooth flow at the expected
//! rate, the jump on an element face that the modal sensor misses, unit
//! invariance, conservation and the input checks.

use kinspray::dg::kernel::Dynamic;
use kinspray::dg::shock_capturing::{
    ArtificialViscosity, Density, ElementData, HARTMANN_EXPONENT, HartmannResidual, PerssonPeraire, ViscositySensor,
};
use kinspray::dg::{
    Accumulate, BoundaryConditions, Dg, DgError, DgOperators, DgParams, DgSpace, SpatialOperator, ViscousScheme,
    WeakForm,
};
use kinspray::equations::{Euler, LinearAdvection, Primitive};
use kinspray::gas::IdealGas;
use kinspray::mesh::CartesianMesh;
use kinspray::ode::LowStorageRk;
use kinspray::riemann::Hllc;

fn euler<const D: usize>() -> Euler<D> {
    Euler::new(IdealGas::AIR)
}

fn state<const D: usize, const NV: usize>(rho: f64, v: [f64; D], p: f64) -> [f64; NV] {
    euler::<D>().conservative(&Primitive { density: rho, velocity: v, pressure: p })
}

/// Reference scales of air at 1 kg/m³ and 1e5 Pa: ρ, ρc, ρc².
fn air_scales<const NV: usize>() -> [f64; NV] {
    let c = (1.4f64 * 1e5).sqrt();
    std::array::from_fn(|i| {
        if i == 0 {
            1.0
        } else if i + 1 == NV {
            c * c
        } else {
            c
        }
    })
}

/// The state `f` of each element's centroid at all its nodes: piecewise
/// constant, with jumps on the element faces (a projected field has none:
/// the face nodes are shared points).
fn per_element<const D: usize, const NV: usize>(
    space: &DgSpace<D>,
    f: impl Fn(&[f64; D]) -> [f64; NV],
) -> Vec<[f64; NV]> {
    let nn = space.nodes_per_element();
    space
        .node_coordinates()
        .chunks(nn)
        .flat_map(|x| {
            let c: [f64; D] = std::array::from_fn(|d| x.iter().map(|p| p[d]).sum::<f64>() / nn as f64);
            std::iter::repeat_n(f(&c), nn)
        })
        .collect()
}

fn field(e: DgError) -> &'static str {
    match e {
        DgError::InvalidParameter { field, .. } => field,
        other => panic!("{other}"),
    }
}

/// A step u = 1 on [0, 0.5), 0 on [0.5, 1), periodic, advected at a = 3 m/s,
/// on 4 elements of N = 3: with the local Lax–Friedrichs flux (upwind here)
/// the upwind element of each jump sees no mismatch and the downwind one
/// sees |F* − F(u⁻)| = a; per volume 0.25 m that is 4a = 12 (1/s in units
/// of u). The viscosity is the formula's, and the cap holds.
#[test]
fn the_interface_residual_of_a_step_is_the_upwind_flux_jump_per_volume() {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 4, true).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let a = 3.0;
    let law = LinearAdvection::new([a]);
    let u = per_element(&space, |x| [if x[0] < 0.5 { 1.0 } else { 0.0 }]);
    let (ell, q) = (0.1, 0.5);
    let sensor = HartmannResidual::new(ell, [q]).unwrap().with_cap_scale(f64::INFINITY).unwrap();
    let av =
        ArtificialViscosity::new(&space, law, sensor.clone(), ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let f = av.fields(&space, &u, 0.0).unwrap();
    let nn = space.nodes_per_element();
    let rate: Vec<f64> = (0..4).map(|e| f.sensor[e * nn]).collect();
    let want = [4.0 * a / q, 0.0, 4.0 * a / q, 0.0];
    for (got, want) in rate.iter().zip(want) {
        assert!((got - want).abs() <= 1e-13 * (4.0 * a / q), "{rate:?} vs {want:?}");
    }
    // ε = C h̃² (h̃/ℓ)^-β r with h̃ = h/N.
    let h = 0.25 / 3.0;
    let eps = h * h * (h / ell).powf(-HARTMANN_EXPONENT) * 4.0 * a / q;
    assert!((f.element_viscosity[0] - eps).abs() <= 1e-13 * eps, "{:?} vs {eps}", f.element_viscosity);
    assert!(f.element_viscosity[1] <= 1e-12 * eps, "{:?}", f.element_viscosity);
    assert!((sensor.residual_viscosity(0.25, 3, 4.0 * a / q).unwrap() - eps).abs() <= 1e-15 * eps);
    // Its arguments are checked: an error naming each, not a number.
    for h in [0.0, -0.25, f64::NAN, f64::INFINITY] {
        assert_eq!(field(sensor.residual_viscosity(h, 3, 1.0).unwrap_err()), "size");
    }
    assert_eq!(field(sensor.residual_viscosity(0.25, 0, 1.0).unwrap_err()), "degree");
    for r in [-1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(field(sensor.residual_viscosity(0.25, 3, r).unwrap_err()), "rate");
    }
    // The cap c λ h / N.
    let capped = HartmannResidual::new(ell, [q]).unwrap().with_cap_scale(1e-3).unwrap();
    let av = ArtificialViscosity::new(&space, law, capped, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let f = av.fields(&space, &u, 0.0).unwrap();
    let cap = 1e-3 * a * 0.25 / 3.0;
    assert!(cap < eps && (f.element_viscosity[0] - cap).abs() <= 1e-15 * cap, "{:?}", f.element_viscosity);
}

/// Non-affine elements: on perturbed 2-D meshes a free stream gets no
/// viscosity (the metric identities' round-off is below the floor). The
/// volume residual of a smooth nonlinear field (interpolated, so the faces
/// do not jump) at N = 3 on 12², 24², 48² elements falls at order N on the
/// Cartesian mesh and at order N − 1 on the perturbed one: on a bilinear
/// element the contravariant flux $J\mathbf a^k\cdot\mathbf F$ has degree
/// N + 1 along $\xi_k$, and its collocation error, differentiated and
/// divided by $J \sim h^2$, is $O(h^{N-1})$ (the scheme's global error is
/// still $O(h^{N+1})$). Tolerance 0.3 on each order. Measured: Cartesian
/// 2.76, 2.95; perturbed 1.82, 1.73.
#[test]
fn the_volume_residual_converges_on_affine_and_perturbed_meshes() {
    let two_pi = 2.0 * std::f64::consts::PI;
    for perturbed in [false, true] {
        let mut rates = Vec::new();
        for cells in [12, 24, 48] {
            let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, cells, true).build().unwrap();
            if perturbed {
                mesh.perturb(0.2, 11).unwrap();
            }
            let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
            let sensor = HartmannResidual::new(1.0, air_scales()).unwrap();
            let bcs = BoundaryConditions::new();
            let av = ArtificialViscosity::new(&space, euler::<2>(), sensor, ViscousScheme::Br1, bcs).unwrap();
            let free = space.project(|_| state::<2, 4>(1.2, [300.0, -150.0], 1e5));
            let f = av.fields(&space, &free, 0.0).unwrap();
            assert!(f.element_viscosity.iter().all(|&v| v == 0.0), "{cells}: free stream");
            let smooth = space.project(|x| {
                let s = (two_pi * x[0]).sin() * (two_pi * x[1]).cos();
                state::<2, 4>(1.2 + 0.3 * s, [100.0 * s, 50.0], 1e5 * (1.0 + 0.2 * s))
            });
            let f = av.fields(&space, &smooth, 0.0).unwrap();
            rates.push(f.sensor.iter().copied().fold(0.0, f64::max));
        }
        let want = if perturbed { 2.0 } else { 3.0 };
        for w in rates.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(order >= want - 0.3, "perturbed {perturbed}: volume residual order {order} ({rates:?})");
        }
    }
}

/// The volume part: Burgers, N = 1, two periodic elements of h = 0.5 with a
/// continuous tent (u = 1 → 3 → 1), so no face jump. The collocated flux
/// I₁(u²/2) has the slope (u₁² − u₀²)/(2h), the exact divergence is u_i
/// (u₁ − u₀)/h; they differ by (Δu)²/(2h) at both nodes, so the element mean
/// is (Δu)²/(2h) = 4 (1/s with q = 1).
#[test]
fn the_volume_residual_is_the_collocation_error_of_the_flux() {
    use kinspray::equations::Burgers;
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 2, true).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 1, ..Default::default() }).unwrap();
    let u = space.project(|x| [1.0 + 2.0 * (1.0 - (2.0 * x[0] - 1.0).abs())]);
    assert_eq!(u, vec![[1.0], [3.0], [3.0], [1.0]]);
    let sensor = HartmannResidual::new(1.0, [1.0]).unwrap();
    let av =
        ArtificialViscosity::new(&space, Burgers::<1>::new(), sensor, ViscousScheme::Br1, BoundaryConditions::new())
            .unwrap();
    let f = av.fields(&space, &u, 0.0).unwrap();
    for e in 0..2 {
        assert!((f.sensor[2 * e] - 4.0).abs() <= 1e-14, "{:?}", f.sensor);
    }
}

/// Smooth flow: an Euler density wave evolved by the plain weak form for a
/// fifth of its period at N = 3 on 8, 16, 32 elements. The interface
/// residual comes from the scheme's own face jumps, so it vanishes as the
/// mesh is refined, at order N or better, and the viscosity at order
/// N + 2 − β or better (tolerance 0.3 on each observed order). Measured:
/// largest rate 1.006, 0.1375, 0.01767 1/s (orders 2.87, 2.96), largest
/// viscosity 2.40e-3, 8.79e-5, 3.03e-6 m²/s (orders 4.77, 4.86).
#[test]
fn in_smooth_flow_the_viscosity_vanishes_faster_than_the_error() {
    let degree = 3;
    let law = euler::<1>();
    let wave = |x: &[f64; 1]| state::<1, 3>(1.0 + 0.2 * (2.0 * std::f64::consts::PI * x[0]).sin(), [100.0], 1e5);
    let end: f64 = 0.002;
    let mut worst = Vec::new();
    for cells in [8, 16, 32] {
        let mesh = CartesianMesh::<1>::cube(0.0, 1.0, cells, true).build().unwrap();
        let params = DgParams { degree, ..Default::default() };
        let mut dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), params).unwrap();
        let u0 = dg.project(wave);
        let steps = (end / dg.max_dt(&u0, 0.0, 0.5).unwrap()).ceil() as usize;
        let dt = end / steps as f64;
        let mut y: Vec<f64> = u0.as_flattened().to_vec();
        let mut rk = LowStorageRk::carpenter_kennedy_rk45(y.len());
        for k in 0..steps {
            rk.step(&mut dg, k as f64 * dt, &mut y, dt, None).unwrap();
        }
        let (u, _) = y.as_chunks::<3>();
        let sensor = HartmannResidual::new(1.0, air_scales()).unwrap();
        let av =
            ArtificialViscosity::new(dg.space(), law, sensor, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
        let f = av.fields(dg.space(), u, end).unwrap();
        let rate = f.sensor.iter().copied().fold(0.0, f64::max);
        let eps = f.element_viscosity.iter().copied().fold(0.0, f64::max);
        assert!(rate > 0.0 && eps > 0.0, "{cells}: the evolved state has face jumps");
        // A floor of 1e-4 of λh/N leaves this smooth flow without viscosity from 16 elements on
        // (ε / (λh/N) = 1.2e-4, 8.9e-6, 6e-7 on 8, 16, 32).
        let floored = HartmannResidual::new(1.0, air_scales()).unwrap().with_floor(1e-4).unwrap();
        let av =
            ArtificialViscosity::new(dg.space(), law, floored, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
        let off = av.fields(dg.space(), u, end).unwrap().element_viscosity.iter().all(|&v| v == 0.0);
        assert_eq!(off, cells >= 16, "{cells}");
        worst.push((rate, eps));
    }
    let order = |a: f64, b: f64| (a / b).log2();
    for w in worst.windows(2) {
        let (r, e) = (order(w[0].0, w[1].0), order(w[0].1, w[1].1));
        assert!(r >= degree as f64 - 0.3, "residual order {r} ({worst:?})");
        assert!(e >= degree as f64 + 2.0 - HARTMANN_EXPONENT - 0.3, "viscosity order {e} ({worst:?})");
    }
}

/// A density jump exactly on an element face (Sod's left and right states at
/// x = 0.5, 8 elements of N = 3): both neighbours are polynomials without
/// high modes, so Persson–Peraire gives no viscosity; the interface
/// residual sees the jump and gives viscosity to its neighbours only.
#[test]
fn a_jump_on_an_element_face_gets_viscosity_the_modal_sensor_misses() {
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 8, true).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let sod = |x: &[f64; 1]| {
        let (r, p) = if (0.25..0.5).contains(&x[0]) { (1.0, 1e5) } else { (0.125, 1e4) };
        state::<1, 3>(r, [0.0], p)
    };
    let u = per_element(&space, sod);
    let bcs = BoundaryConditions::new;
    let pp = ArtificialViscosity::new(&space, euler::<1>(), PerssonPeraire::new(Density), ViscousScheme::Br1, bcs())
        .unwrap();
    assert!(pp.fields(&space, &u, 0.0).unwrap().element_viscosity.iter().all(|&v| v == 0.0));
    let sensor = HartmannResidual::new(1.0, air_scales()).unwrap();
    let av = ArtificialViscosity::new(&space, euler::<1>(), sensor, ViscousScheme::Br1, bcs()).unwrap();
    let f = av.fields(&space, &u, 0.0).unwrap();
    // Jumps at x = 0.25 (between elements 1 and 2) and 0.5 (between 3 and 4).
    for (e, &v) in f.element_viscosity.iter().enumerate() {
        assert_eq!(v > 0.0, (1..=4).contains(&e), "element {e}: {:?}", f.element_viscosity);
    }
    // Below the first-order λ h / N (largest sound speed √(1.4e5) = 374 m/s), and equal to a binding cap.
    let cap = (1.4f64 * 1e5).sqrt() * 0.125 / 3.0;
    assert!(f.element_viscosity.iter().all(|&v| v <= cap * (1.0 + 1e-12)), "{:?} vs {cap}", f.element_viscosity);
    let tight = HartmannResidual::new(1.0, air_scales()).unwrap().with_cap_scale(1e-3).unwrap();
    let av = ArtificialViscosity::new(&space, euler::<1>(), tight, ViscousScheme::Br1, bcs()).unwrap();
    let g = av.fields(&space, &u, 0.0).unwrap();
    let nn = space.nodes_per_element();
    for e in 1..=4 {
        let speed =
            u[e * nn..(e + 1) * nn].iter().map(|s| (1.4 * euler::<1>().pressure(s) / s[0]).sqrt()).fold(0.0, f64::max);
        let want = 1e-3 * speed * 0.125 / 3.0;
        assert!((g.element_viscosity[e] - want).abs() <= 1e-12 * want, "{e}: {:?} vs {want}", g.element_viscosity);
    }
}

/// SI units: the same flow in metres and in millimetres (lengths and speeds
/// × 1000, time unchanged, so momenta × 1000 and energies × 10⁶, with the
/// reference length and scales converted) gives the same viscosity, × 10⁶ in
/// mm²/s.
#[test]
fn the_viscosity_does_not_depend_on_the_units() {
    let k = 1000.0;
    let field_in = |scale: f64| {
        let mesh = CartesianMesh::<2>::cube(0.0, scale, 6, true).build().unwrap();
        let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
        let gas = IdealGas::new(1.4, 287.0 * scale * scale).unwrap();
        let law = Euler::<2>::new(gas);
        let u = per_element(&space, |x| {
            let r = ((x[0] / scale - 0.5).powi(2) + (x[1] / scale - 0.45).powi(2)).sqrt();
            let rho = if r < 0.3 { 1.2 } else { 0.15 };
            law.conservative(&Primitive {
                density: rho,
                velocity: [30.0 * scale, -20.0 * scale],
                pressure: 1e5 * scale * scale,
            })
        });
        let c = (1.4f64 * 1e5).sqrt() * scale;
        let sensor = HartmannResidual::new(0.3 * scale, [1.0, c, c, c * c]).unwrap();
        let av = ArtificialViscosity::new(&space, law, sensor, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
        av.fields(&space, &u, 0.0).unwrap()
    };
    let (si, mm) = (field_in(1.0), field_in(k));
    assert!(si.element_viscosity.iter().any(|&v| v > 0.0));
    for (a, b) in si.element_viscosity.iter().zip(&mm.element_viscosity) {
        assert!((b - k * k * a).abs() <= 1e-10 * k * k * a.max(1e-300), "{a} m^2/s vs {b} mm^2/s");
    }
    // Rates agree to round-off of the largest (elements far from the jump
    // see only the metric's round-off, below HARTMANN_ROUND_OFF).
    let top = si.sensor.iter().copied().fold(0.0, f64::max);
    for (a, b) in si.sensor.iter().zip(&mm.sensor) {
        assert!((a - b).abs() <= 1e-10 * top, "rate {a} vs {b} 1/s");
    }
}

/// The term conserves every variable on a periodic mesh with the jump.
#[test]
fn the_hartmann_term_conserves_every_variable() {
    let mut mesh = CartesianMesh::<2>::cube(0.0, 1.0, 6, true).build().unwrap();
    mesh.perturb(0.2, 7).unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 3, ..Default::default() }).unwrap();
    let sensor = HartmannResidual::new(1.0, air_scales()).unwrap();
    let mut av =
        ArtificialViscosity::new(&space, euler::<2>(), sensor, ViscousScheme::Ldg, BoundaryConditions::new()).unwrap();
    let u = per_element(&space, |x| {
        let r = ((x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2)).sqrt();
        state::<2, 4>(if r < 0.3 { 1.2 } else { 0.15 }, [30.0, -20.0], 1e5)
    });
    let mut du = vec![[0.0; 4]; u.len()];
    av.apply(&space, &u, 0.0, &mut du, Accumulate::Overwrite).unwrap();
    let total = space.integral(&du).unwrap();
    let size = space.integral(&du.iter().map(|v| v.map(f64::abs)).collect::<Vec<_>>()).unwrap();
    for k in 0..4 {
        assert!(size[k] > 0.0 && total[k].abs() <= 1e-12 * size[k], "variable {k}: {} of {}", total[k], size[k]);
    }
    let dt = av.max_dt(&space, &u, 0.0, 1.0).unwrap();
    assert!(dt > 0.0 && dt.is_finite());
}

#[test]
fn bad_hartmann_settings_and_states_are_errors() {
    for l in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(field(HartmannResidual::new(l, [1.0; 3]).unwrap_err()), "reference_length");
    }
    for q in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        match HartmannResidual::new(1.0, [1.0, q, 1.0]).unwrap_err() {
            DgError::InvalidParameter { field, reason } => {
                assert!(field == "scales" && reason.contains("scales[1]"), "{reason}")
            }
            other => panic!("{other}"),
        }
    }
    let ok = || HartmannResidual::new(1.0, [1.0; 3]).unwrap();
    for c in [-1.0, f64::INFINITY, f64::NAN] {
        assert_eq!(field(ok().with_constant(c).unwrap_err()), "constant");
    }
    for b in [-0.1, 0.5, 1.0, f64::NAN] {
        assert_eq!(field(ok().with_exponent(b).unwrap_err()), "exponent");
    }
    for f in [-0.1, 1.0, f64::NAN] {
        assert_eq!(field(ok().with_floor(f).unwrap_err()), "floor");
    }
    for c in [0.0, -1.0, f64::NAN] {
        assert_eq!(field(ok().with_cap_scale(c).unwrap_err()), "cap_scale");
        assert_eq!(field(ok().with_max_viscosity(c).unwrap_err()), "max_viscosity");
    }
    assert_eq!(ok().with_exponent(0.0).unwrap().parameters(), (1.0, 1.0, 0.0, 1.0, f64::INFINITY));
    // The element entry refuses a bad size, a bad residual and too few states.
    let (law, ops) = (euler::<1>(), DgOperators::new(3).unwrap());
    let u = vec![state::<1, 3>(1.0, [0.0], 1e5); 4];
    let sensor = ok();
    let call = |u: &[[f64; 3]], data: ElementData<3>| {
        <HartmannResidual<3> as ViscositySensor<1, 3, Euler<1>>>::element_viscosity(
            &sensor,
            &law,
            &ops,
            Dynamic(4),
            u,
            &data,
        )
    };
    for h in [0.0, -1.0, f64::NAN] {
        assert!(call(&u, ElementData::of_size(h)).unwrap_err().1.contains("element size"));
    }
    for r in [f64::NAN, -1.0, f64::INFINITY] {
        let (node, reason) = call(&u, ElementData { size: 0.1, residual: [0.0, r, 0.0] }).unwrap_err();
        assert!(node == 0 && reason.contains("residual") && reason.contains("variable 1"), "{reason}");
    }
    assert!(call(&u[..3], ElementData::of_size(0.1)).unwrap_err().1.contains("3 states"));
    assert_eq!(call(&u, ElementData::of_size(0.1)).unwrap().viscosity, 0.0);
    // Degree 0 has no residual viscosity.
    let p0 = DgOperators::new(0).unwrap();
    let r = <HartmannResidual<3> as ViscositySensor<1, 3, Euler<1>>>::element_viscosity(
        &sensor,
        &law,
        &p0,
        Dynamic(1),
        &u[..1],
        &ElementData::of_size(0.1),
    );
    assert!(r.unwrap_err().1.contains("degree"));
    // A NaN state is an error naming its time and element, not a viscosity.
    let mesh = CartesianMesh::<1>::cube(0.0, 1.0, 6, true).build().unwrap();
    let space = DgSpace::new(&mesh, DgParams { degree: 2, ..Default::default() }).unwrap();
    let mut av = ArtificialViscosity::new(&space, law, ok(), ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let mut u = space.project(|x| state::<1, 3>(1.0 + x[0], [0.0], 1e5));
    u[3 * 3][0] = f64::NAN;
    let mut du = vec![[0.0; 3]; u.len()];
    match av.apply(&space, &u, 2.5, &mut du, Accumulate::Overwrite).unwrap_err() {
        DgError::InvalidState { time, element, node, .. } => assert_eq!((time, element, node), (2.5, 3, 0)),
        other => panic!("{other}"),
    }
    // At an interior node only the volume part sees it.
    let mut u = space.project(|x| state::<1, 3>(1.0 + x[0], [0.0], 1e5));
    u[3 * 3 + 1][2] = f64::NAN;
    match av.apply(&space, &u, 2.5, &mut du, Accumulate::Overwrite).unwrap_err() {
        DgError::InvalidState { time, element, node, reason, .. } => {
            assert_eq!((time, element, node), (2.5, 3, 1), "{reason}");
            assert!(reason.contains("volume residual"), "{reason}");
        }
        other => panic!("{other}"),
    }
}
