//! ODE test problems with exact or reference solutions: [`TestProblem`]
//! (scalar growth, Kepler's two-body problem, Prothero–Robinson) and
//! [`DragRelaxation`] (a particle relaxing to a periodic gas flow, stiff for
//! small relaxation times).

use crate::ode::{AdaptiveParams, ButcherTableau, ExplicitRungeKutta, FnSystem, RelaxationSystem};

/// ODE test problems with exact solutions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TestProblem {
    /// $y' = y \cos t$, $y(0) = 1$: $y = e^{\sin t}$, on $[0, 2]$.
    ExpSin,
    /// The Kepler two-body problem $\ddot{\mathbf q} = -\mathbf q/|\mathbf q|^3$
    /// with eccentricity `e`, from pericentre, over one period $2\pi$; exact
    /// solution from Kepler's equation $E - e\sin E = t$ solved by Newton.
    Kepler(f64),
    /// Prothero–Robinson, $y' = \lambda (y - \sin t) + \cos t$, $y(0) = 0$:
    /// relaxation at rate $-\lambda$ (1/s) towards a moving target; $y = \sin t$
    /// on $[0, 2]$ (Prothero & Robinson, Math. Comp. 28 (1974) 145–162).
    ProtheroRobinson(f64),
}

impl TestProblem {
    /// Name for reports.
    pub fn name(&self) -> String {
        match self {
            TestProblem::ExpSin => "y'=y cos t".into(),
            TestProblem::Kepler(e) => format!("Kepler e={e}"),
            TestProblem::ProtheroRobinson(l) => format!("Prothero-Robinson lambda={l}"),
        }
    }

    /// Time interval.
    pub fn interval(&self) -> (f64, f64) {
        match self {
            TestProblem::ExpSin | TestProblem::ProtheroRobinson(_) => (0.0, 2.0),
            TestProblem::Kepler(_) => (0.0, 2.0 * std::f64::consts::PI),
        }
    }

    /// The exact solution at `t`.
    pub fn exact(&self, t: f64) -> Vec<f64> {
        match *self {
            TestProblem::ExpSin => vec![t.sin().exp()],
            TestProblem::ProtheroRobinson(_) => vec![t.sin()],
            TestProblem::Kepler(e) => {
                let mut ea = t;
                for _ in 0..50 {
                    let d = (ea - e * ea.sin() - t) / (1.0 - e * ea.cos());
                    ea -= d;
                    if d.abs() < 1e-16 {
                        break;
                    }
                }
                let (s, c) = ea.sin_cos();
                let r = 1.0 - e * c;
                let b = (1.0 - e * e).sqrt();
                vec![c - e, b * s, -s / r, b * c / r]
            }
        }
    }

    /// Right-hand side.
    pub fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        match self {
            TestProblem::ExpSin => dy[0] = y[0] * t.cos(),
            TestProblem::ProtheroRobinson(l) => dy[0] = l * (y[0] - t.sin()) + t.cos(),
            TestProblem::Kepler(_) => {
                let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
                dy[0] = y[2];
                dy[1] = y[3];
                dy[2] = -y[0] / r3;
                dy[3] = -y[1] / r3;
            }
        }
    }
}

/// The drag-relaxation problem (SI: m, s).
#[derive(Clone, Copy, Debug)]
pub struct DragRelaxation {
    /// Gas speed scale $U$ (m/s).
    pub speed: f64,
    /// Flow wavelength $L$ (m).
    pub wavelength: f64,
    /// Particle relaxation time $\tau$ (s).
    pub tau: f64,
    /// End time $T$ (s).
    pub t_end: f64,
}

impl Default for DragRelaxation {
    fn default() -> Self {
        // A 1 µm alumina particle in a 300 m/s jet has tau ~ 1e-5 s; over a
        // 1 mm flow feature the transit takes a few microseconds.
        Self { speed: 300.0, wavelength: 1e-3, tau: 2e-6, t_end: 2e-5 }
    }
}

impl DragRelaxation {
    fn gas(&self, x: f64) -> f64 {
        self.speed * (1.0 + 0.5 * (2.0 * std::f64::consts::PI * x / self.wavelength).sin())
    }
    /// Right-hand side.
    pub fn rhs(&self, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = (self.gas(y[0]) - y[1]) / self.tau;
    }
    /// Reference solution at `t_end`.
    pub fn reference(&self) -> [f64; 2] {
        let mut y = [0.0, 0.0];
        let mut rk = ExplicitRungeKutta::new(ButcherTableau::dormand_prince54(), 2);
        let p = AdaptiveParams { atol: 1e-14, rtol: 1e-14, ..Default::default() };
        rk.integrate_adaptive(
            &mut FnSystem(|_t, y: &[f64], dy: &mut [f64]| self.rhs(y, dy)),
            &mut y,
            0.0,
            self.t_end,
            &p,
            None,
        )
        .expect("reference integration");
        y
    }
}

impl RelaxationSystem for DragRelaxation {
    type Error = std::convert::Infallible;
    fn split(&mut self, _t: f64, y: &[f64], k: &mut [f64], n: &mut [f64]) -> Result<(), Self::Error> {
        k[0] = 0.0;
        n[0] = y[1];
        k[1] = 1.0 / self.tau;
        n[1] = self.gas(y[0]) / self.tau;
        Ok(())
    }
}
