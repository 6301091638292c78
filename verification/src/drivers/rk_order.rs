//! Observed order and stability intervals of the explicit Runge–Kutta methods.

use kinspray::ode::stability::{real_stability_interval, tableau_real_stability_interval};
use kinspray::ode::{
    ButcherTableau, ExplicitRungeKutta, FnSystem, IntegrationStats, LowStorageRk, OdeError, OdeSystem,
};
use kinspray::verify::ConvergenceResult;
use kinspray::verify::cases::TestProblem;

/// The explicit Runge–Kutta methods of the library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RkMethod {
    /// Forward Euler.
    ForwardEuler,
    /// SSPRK(2,2).
    Ssprk22,
    /// SSPRK(3,3).
    Ssprk33,
    /// Classic RK4.
    Rk4,
    /// SSPRK(10,4).
    Ssprk104,
    /// Carpenter–Kennedy 2N RK4(5), low-storage execution.
    CarpenterKennedy45,
    /// Bogacki–Shampine 3(2) (main solution, fixed steps).
    BogackiShampine32,
    /// Dormand–Prince 5(4) (main solution, fixed steps).
    DormandPrince54,
}

impl RkMethod {
    /// Every method.
    pub const ALL: [RkMethod; 8] = [
        RkMethod::ForwardEuler,
        RkMethod::Ssprk22,
        RkMethod::Ssprk33,
        RkMethod::Rk4,
        RkMethod::Ssprk104,
        RkMethod::CarpenterKennedy45,
        RkMethod::BogackiShampine32,
        RkMethod::DormandPrince54,
    ];

    /// The method's tableau (for the low-storage scheme, its equivalent).
    pub fn tableau(&self) -> ButcherTableau {
        match self {
            RkMethod::ForwardEuler => ButcherTableau::forward_euler(),
            RkMethod::Ssprk22 => ButcherTableau::ssprk22(),
            RkMethod::Ssprk33 => ButcherTableau::ssprk33(),
            RkMethod::Rk4 => ButcherTableau::rk4(),
            RkMethod::Ssprk104 => ButcherTableau::ssprk104(),
            RkMethod::CarpenterKennedy45 => LowStorageRk::carpenter_kennedy_rk45(0).to_tableau(),
            RkMethod::BogackiShampine32 => ButcherTableau::bogacki_shampine32(),
            RkMethod::DormandPrince54 => ButcherTableau::dormand_prince54(),
        }
    }

    /// Display name.
    pub fn name(&self) -> &'static str {
        self.tableau().name
    }

    /// Theoretical order.
    pub fn order(&self) -> usize {
        self.tableau().order
    }

    /// Integrates with fixed steps through the method's own execution path.
    pub fn integrate<S: OdeSystem>(
        &self,
        sys: &mut S,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        dt: f64,
    ) -> Result<IntegrationStats, OdeError> {
        match self {
            RkMethod::CarpenterKennedy45 => {
                LowStorageRk::carpenter_kennedy_rk45(y.len()).integrate(sys, y, t0, t1, dt, None)
            }
            m => ExplicitRungeKutta::new(m.tableau(), y.len()).integrate(sys, y, t0, t1, dt, None),
        }
    }
}

/// Step counts that put a method's error on a problem in its asymptotic
/// range and well above round-off (errors between about 1e-3 and 1e-11).
pub fn default_steps(method: RkMethod, problem: TestProblem) -> Vec<usize> {
    let base = match (method.order(), problem) {
        (1, TestProblem::Kepler(_)) => 40000,
        (1, _) => 2000,
        (2, _) => 200,
        (5, TestProblem::ExpSin) => 10,
        (4, TestProblem::Kepler(_)) => 200,
        _ => 100,
    };
    (0..4).map(|k| base << k).collect()
}

/// Max-norm error at the final time for each number of steps.
pub fn rk_convergence(method: RkMethod, problem: TestProblem, steps: &[usize]) -> Result<ConvergenceResult, OdeError> {
    let (t0, t1) = problem.interval();
    let exact = problem.exact(t1);
    let mut h = Vec::new();
    let mut err = Vec::new();
    for &n in steps {
        let dt = (t1 - t0) / n as f64;
        let mut y = problem.exact(t0);
        method.integrate(&mut FnSystem(|t, y: &[f64], dy: &mut [f64]| problem.rhs(t, y, dy)), &mut y, t0, t1, dt)?;
        h.push(dt);
        err.push(y.iter().zip(&exact).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())));
    }
    let p = method.order() as f64;
    Ok(ConvergenceResult::new(
        "rk-order",
        &format!("{} / {}", method.name(), problem.name()),
        0,
        method.order(),
        "-",
        "max",
        h,
        steps.to_vec(),
        err,
        p,
        p - 0.1,
    ))
}

/// The real stability interval of a method, computed twice: from its
/// stability polynomial, and by stepping $y' = -x y$ with the method's own
/// execution path and measuring the amplification factor.
pub fn rk_stability_interval(method: RkMethod) -> (f64, f64) {
    let from_polynomial = tableau_real_stability_interval(&method.tableau());
    let amplification = |z: f64| {
        let mut y = [1.0];
        method
            .integrate(&mut FnSystem(|_t, y: &[f64], dy: &mut [f64]| dy[0] = z * y[0]), &mut y, 0.0, 1.0, 1.0)
            .map(|_| y[0])
            .unwrap_or(f64::INFINITY)
    };
    let s = method.tableau().stages() as f64;
    (from_polynomial, real_stability_interval(amplification, 2.0 * s * s + 1.0, 1e-3))
}
