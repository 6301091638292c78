//! The tracker through a DG solution (`EulerDgField`): on a field the DG space
//! holds exactly (linear shear of uniform density and pressure on a Cartesian
//! mesh, degree 2), impacts agree with the analytic `LinearShear` field; points
//! outside the mesh and inadmissible interpolated states are reported.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, Extrapolation, WeakForm};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::{ConstantViscosity, IdealGas};
use kinspray::mesh::CartesianMesh;
use kinspray::ode::AbmParams;
use kinspray::particles::flow_field::{EulerDgField, FlowField, GasState, LinearShear};
use kinspray::particles::tracker::{DragModel, Outcome, ParticleProps, ParticleStart, TrackerParams, Wall, track};
use kinspray::riemann::Hllc;

const MU: f64 = 1.846e-5;
const SHEAR: f64 = 200.0;

fn field() -> EulerDgField<2, 4, ConstantViscosity> {
    let gas = IdealGas::new(1.4, 287.05).unwrap();
    let law = Euler::<2>::new(gas);
    let mesh = CartesianMesh::<2>::new([-0.02, -0.02], [0.1, 0.06], [6, 4], [false, false]).build().unwrap();
    let bcs = ["x-", "x+", "y-", "y+"].iter().fold(BoundaryConditions::new(), |b, t| b.with(t, Extrapolation));
    let dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, bcs, DgParams { degree: 2, ..Default::default() }).unwrap();
    let u = dg.project(|x| {
        law.conservative(&Primitive { density: 1.177, velocity: [SHEAR * x[1], 0.0], pressure: 101_325.0 })
    });
    EulerDgField::new(dg.space(), *dg.law(), &u, ConstantViscosity(MU)).unwrap()
}

#[test]
fn impacts_through_a_dg_field_match_the_analytic_field() {
    let dg_field = field();
    let base =
        GasState { density: 1.177, velocity: [0.0, 0.0], pressure: 101_325.0, temperature: 300.0, viscosity: MU };
    let exact = LinearShear { base, shear_rate: SHEAR, gamma: 1.4, r_gas: 287.05 };
    let s = dg_field.state(&[0.03, 0.017], 0.0).unwrap();
    assert!((s.velocity[0] - SHEAR * 0.017).abs() < 1e-12 && s.velocity[1].abs() < 1e-12);
    assert!(
        (s.pressure / 101_325.0 - 1.0).abs() < 1e-12 && (s.temperature - 101_325.0 / (1.177 * 287.05)).abs() < 1e-9
    );
    let p = ParticleProps { diameter: 30e-6, density: 2500.0 };
    let walls = vec![Wall { a: [0.08, -1.0], b: [0.08, 1.0], tag: "wall".into() }];
    let params = TrackerParams {
        drag: DragModel::Stokes,
        thermal: None,
        trajectories: None,
        integrator: AbmParams::adaptive(1e-12, 1e-10),
        t_max: 1.0,
        domain_lower: [-0.02, -0.02],
        domain_upper: [0.1, 0.06],
        max_travel: f64::INFINITY,
    };
    let starts: Vec<ParticleStart<2>> = [0.0, 0.005, 0.01]
        .iter()
        .map(|&y| ParticleStart { position: [0.0, y], velocity: [SHEAR * y, 1.5], temperature: 300.0 })
        .collect();
    let a = track(&dg_field, &walls, p, &starts, params).unwrap();
    let b = track(&exact, &walls, p, &starts, params).unwrap();
    assert_eq!(a.outcomes, vec![Outcome::Hit { wall: 0 }; 3]);
    assert_eq!(a.outcomes, b.outcomes);
    for (x, y) in a.impacts.iter().zip(&b.impacts) {
        assert!((x.time - y.time).abs() < 1e-9 * y.time, "{} vs {}", x.time, y.time);
        assert!((x.normal_velocity - y.normal_velocity).abs() < 1e-8 * y.normal_velocity.abs());
        assert!((x.tangential_velocity - y.tangential_velocity).abs() < 1e-8);
        assert!((x.position - y.position).abs() < 1e-9);
    }
}

#[test]
fn outside_points_and_inadmissible_states_are_reported() {
    let f = field();
    assert!(f.state(&[0.2, 0.0], 0.0).is_none());
    assert!(f.checked_state(&[0.2, 0.0]).unwrap().is_none());
    // A state with negative pressure everywhere: the error names it.
    let gas = IdealGas::new(1.4, 287.05).unwrap();
    let law = Euler::<2>::new(gas);
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 2, true).build().unwrap();
    let dg =
        Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::<2, 4>::new(), DgParams::default()).unwrap();
    let bad = vec![[1.0, 100.0, 0.0, 1.0]; dg.n_nodes()];
    let g = EulerDgField::new(dg.space(), *dg.law(), &bad, ConstantViscosity(MU)).unwrap();
    let err = g.checked_state(&[0.5, 0.5]).unwrap_err();
    assert!(err.reason.contains("pressure"), "{err:?}");
    assert!(g.state(&[0.5, 0.5], 0.0).is_none());
}
