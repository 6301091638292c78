//! The registry of studies. Each study is a list of jobs; a job returns one
//! or more convergence series. The jobs call the same drivers
//! (`kinspray_verification::drivers`) as the test suite.

use indicatif::{ProgressBar, ProgressStyle};
use kinspray::ode::AbmMode;
use kinspray::ode::stability::{AdamsScheme, adams_real_stability_interval};
use kinspray::verify::ConvergenceResult;
use kinspray_verification::drivers::{
    DragRelaxation, MeshSpec, RkMethod, ScalarCase, TestProblem, adams_convergence, adams_stepping_stability,
    adams_steps, cheapest_per_error, default_steps, ode_work_precision, rk_convergence, rk_stability_interval,
    scalar_convergence,
};
use std::path::PathBuf;

pub type Job = Box<dyn Fn() -> Result<Vec<ConvergenceResult>, String>>;

/// A study: name, description, and its jobs (full or quick).
pub struct Study {
    pub name: &'static str,
    pub description: &'static str,
    pub intro: &'static str,
    jobs: fn(bool) -> Vec<(String, Job)>,
    extra: fn() -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>),
    /// A study that produces its whole output itself (given `quick`).
    custom: Option<fn(bool) -> Result<StudyOutput, String>>,
}

/// What a study produced.
pub struct StudyOutput {
    pub results: Vec<ConvergenceResult>,
    pub extra_markdown: String,
    /// Further JSON rows (work-precision points), printed with `--json`.
    pub json_rows: Vec<serde_json::Value>,
    /// Extra plots to draw: (file stem, kind).
    pub plots: Vec<ExtraPlot>,
}

/// A plot that is not a convergence plot.
pub enum ExtraPlot {
    /// Error against RHS evaluations per method (file stem suffix, points).
    WorkPrecision(String, Vec<kinspray_verification::drivers::WorkPoint>),
    /// Stability regions of Adams methods in the complex plane.
    AdamsStability,
    /// Named line series on linear axes.
    Lines {
        /// File stem suffix.
        stem: String,
        /// Title.
        title: String,
        /// x-axis label.
        x: String,
        /// y-axis label.
        y: String,
        /// (label, points).
        series: Vec<(String, Vec<(f64, f64)>)>,
    },
}

pub fn all() -> Vec<Study> {
    vec![
        Study {
            name: "advection",
            description: "DGSEM, linear advection, upwind flux: 1-D/2-D/3-D Cartesian, perturbed and Gmsh hierarchies",
            intro: ADVECTION_INTRO,
            jobs: advection_jobs,
            extra: no_extra,
            custom: None,
        },
        Study {
            name: "burgers-mms",
            description: "DGSEM, Burgers' equation, manufactured solution with AD sources, weak and entropy-conservative split form",
            intro: BURGERS_INTRO,
            jobs: burgers_jobs,
            extra: no_extra,
            custom: None,
        },
        Study {
            name: "rk-order",
            description: "explicit Runge-Kutta methods: observed order, real stability intervals, adaptive step counts",
            intro: RK_INTRO,
            jobs: rk_jobs,
            extra: || (rk_extra(), vec![], vec![]),
            custom: None,
        },
        Study {
            name: "adams-order",
            description: "Adams-Bashforth-Moulton: observed order of every order and mode, stability intervals and regions",
            intro: ADAMS_INTRO,
            jobs: adams_jobs,
            extra: || (adams_extra(), vec![], vec![ExtraPlot::AdamsStability]),
            custom: None,
        },
        Study {
            name: "drag-laws",
            description: "particle drag coefficients (Stokes to Loth) over Re and Mach; viscosity laws for air",
            intro: crate::drag_study::DRAG_INTRO,
            jobs: |_| vec![],
            extra: crate::drag_study::drag_extra,
            custom: None,
        },
        Study {
            name: "particles-analytic",
            description: "particle tracker: integrator order, impact efficiency vs theory, drag/viscosity law in the nozzle jet",
            intro: crate::particles_study::PARTICLES_INTRO,
            jobs: |_| vec![],
            extra: crate::particles_study::particles_extra,
            custom: None,
        },
        Study {
            name: "materials",
            description: "material models: Hugoniot tables, Johnson-Cook and JH-2 curves, stress-strain paths at 1e3-1e9 /s",
            intro: crate::materials_study::MATERIALS_INTRO,
            jobs: |_| vec![],
            extra: crate::materials_study::materials_extra,
            custom: None,
        },
        Study {
            name: "ode-work-precision",
            description: "ODE integrators on particle-drag relaxation: error against RHS evaluations and wall time",
            intro: WORK_INTRO,
            jobs: |_| vec![],
            extra: work_extra,
            custom: None,
        },
        Study {
            name: "shock-tubes",
            description: "first-order Euler fluxes (DG p = 0) on Sod, Lax, Toro 1-5 and Leblanc against the exact solution",
            intro: crate::euler_study::SHOCK_TUBES_INTRO,
            jobs: |_| vec![],
            extra: no_extra,
            custom: Some(crate::euler_study::shock_tubes),
        },
        Study {
            name: "euler-vortex",
            description: "Euler DGSEM, isentropic vortex, N = 1-5, Cartesian and perturbed unstructured meshes",
            intro: crate::euler_study::VORTEX_INTRO,
            jobs: crate::euler_study::vortex_jobs,
            extra: no_extra,
            custom: None,
        },
        Study {
            name: "euler-mms",
            description: "Euler DGSEM, manufactured solutions in 1-D/2-D/3-D (weak and split form) and a supersonic SI case",
            intro: crate::euler_study::MMS_INTRO,
            jobs: crate::euler_study::mms_jobs,
            extra: no_extra,
            custom: None,
        },
        Study {
            name: "free-stream",
            description: "Euler DGSEM, constant state on perturbed and Gmsh meshes in 2-D and 3-D: residual at round-off",
            intro: crate::euler_study::FREE_STREAM_INTRO,
            jobs: |_| vec![],
            extra: no_extra,
            custom: Some(crate::euler_study::free_stream),
        },
        Study {
            name: "work-precision",
            description: "Euler DGSEM, isentropic vortex: error against wall time across degree, mesh, RK scheme and flux",
            intro: crate::euler_study::WORK_PRECISION_INTRO,
            jobs: |_| vec![],
            extra: no_extra,
            custom: Some(crate::euler_study::work_precision),
        },
    ]
}

fn no_extra() -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>) {
    (String::new(), vec![], vec![])
}

pub fn run(study: &Study, quick: bool) -> Result<StudyOutput, String> {
    if let Some(custom) = study.custom {
        return custom(quick);
    }
    let jobs = (study.jobs)(quick);
    let bar = ProgressBar::new(jobs.len() as u64).with_style(
        ProgressStyle::with_template("{prefix:>12} [{bar:30}] {pos}/{len} {msg} ({elapsed})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix(study.name);
    let mut results = Vec::new();
    for (label, job) in jobs {
        bar.set_message(label.clone());
        results.extend(job().map_err(|e| format!("{}: {label}: {e}", study.name))?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let (extra_markdown, json_rows, plots) = (study.extra)();
    Ok(StudyOutput { results, extra_markdown, json_rows, plots })
}

fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data").join(file)
}

/// Three (quick) or four (full) levels whose coarsest is asymptotic for degree `p`.
fn cells(p: usize, finest_for_p1: usize, quick: bool) -> Vec<usize> {
    let n = match p {
        1 => finest_for_p1,
        2 => finest_for_p1 / 2,
        _ => finest_for_p1 / 4,
    };
    if quick { vec![n / 4, n / 2, n] } else { vec![n / 4, n / 2, n, 2 * n] }
}

fn scalar_job<const D: usize>(case: ScalarCase, p: usize, mesh: MeshSpec, fit_last: Option<usize>) -> Job {
    Box::new(move || {
        let r = scalar_convergence::<D>(case, p, &mesh).map_err(|e| e.to_string())?;
        Ok(match fit_last {
            Some(k) => r
                .into_iter()
                .map(|x| {
                    let n = x.h.len();
                    x.with_fit_from(n - k)
                })
                .collect(),
            None => r,
        })
    })
}

fn advection_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    let a = ScalarCase::Advection;
    for p in 1..=5 {
        jobs.push((format!("1-D N={p}"), scalar_job::<1>(a, p, MeshSpec::Cartesian(cells(p, 128, quick)), None)));
    }
    for p in 1..=5 {
        jobs.push((format!("2-D N={p}"), scalar_job::<2>(a, p, MeshSpec::Cartesian(cells(p, 128, quick)), None)));
    }
    for p in 1..=3 {
        // 3-D: the quick levels, plus one finer level in the full study.
        let c = if quick {
            cells(p, 64, true)
        } else if p == 1 {
            vec![8, 16, 32, 64]
        } else {
            vec![4, 8, 16, 32]
        };
        jobs.push((format!("3-D N={p}"), scalar_job::<3>(a, p, MeshSpec::Cartesian(c), None)));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 } + usize::from(!quick && p > 2);
        let mesh = MeshSpec::Perturbed { cells: 4, levels, amplitude: 0.2, seed: 2026 };
        jobs.push((format!("perturbed N={p}"), scalar_job::<2>(a, p, mesh, Some(3))));
    }
    for p in 1..=4 {
        let levels = if p == 1 { 5 } else { 4 };
        let mesh = MeshSpec::Gmsh { path: data("square_h0.5.msh"), levels };
        jobs.push((format!("gmsh N={p}"), scalar_job::<2>(a, p, mesh, None)));
    }
    if !quick {
        for p in 1..=4 {
            let mesh = MeshSpec::SmoothlyDistorted { cells: cells(p, 64, false), amplitude: 0.1 };
            jobs.push((format!("smooth N={p}"), scalar_job::<2>(a, p, mesh, Some(3))));
        }
    }
    jobs
}

fn burgers_jobs(quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for case in [ScalarCase::BurgersWeak, ScalarCase::BurgersSplit] {
        for p in 1..=4 {
            // The AD source costs three dual-number evaluations per node and
            // stage: the 2-D series keep the quick levels in the full study.
            jobs.push((
                format!("{} 1-D N={p}", case.name()),
                scalar_job::<1>(case, p, MeshSpec::Cartesian(cells(p, 128, quick)), None),
            ));
            jobs.push((
                format!("{} 2-D N={p}", case.name()),
                scalar_job::<2>(case, p, MeshSpec::Cartesian(cells(p, 128, true)), None),
            ));
        }
    }
    jobs
}

fn rk_jobs(_quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for m in RkMethod::ALL {
        for prob in [TestProblem::ExpSin, TestProblem::Kepler(0.5)] {
            jobs.push((
                format!("{} / {}", m.name(), prob.name()),
                Box::new(move || {
                    rk_convergence(m, prob, &default_steps(m, prob)).map(|r| vec![r]).map_err(|e| e.to_string())
                }),
            ));
        }
    }
    jobs
}

fn rk_extra() -> String {
    use kinspray::ode::{AdaptiveParams, ButcherTableau, ExplicitRungeKutta, FnSystem};
    let mut s = String::from(
        "## Real stability intervals\n\nLargest $r$ with $|R(-x)| \\le 1$ on $[0, r]$, from the stability polynomial and, \
         independently, by stepping $y' = -xy$ with the method's own execution path.\n\n\
         | method | stages | polynomial | stepping | published |\n|---|---:|---:|---:|---|\n",
    );
    for m in RkMethod::ALL {
        let (a, b) = rk_stability_interval(m);
        let published = match m {
            RkMethod::ForwardEuler | RkMethod::Ssprk22 => "2 (exact)",
            RkMethod::Ssprk33 | RkMethod::BogackiShampine32 => "2.5127 (Hairer & Wanner II, §IV.2)",
            RkMethod::Rk4 => "2.7853 (Hairer & Wanner II, §IV.2)",
            RkMethod::DormandPrince54 => "3.3066 (Hairer & Wanner II, §IV.2)",
            _ => "not located; two independent computations agree",
        };
        s.push_str(&format!("| {} | {} | {a:.6} | {b:.6} | {published} |\n", m.name(), m.tableau().stages()));
    }
    s.push_str(
        "\n## Adaptive integration\n\nKepler problem, $e = 0.5$, one period, PI controller (β₁ = 0.7, β₂ = 0.4, safety 0.9), \
         global max-norm error at $t = 2\\pi$.\n\n| method | tol | steps | rejected | RHS evaluations | error |\n|---|---:|---:|---:|---:|---:|\n",
    );
    let prob = TestProblem::Kepler(0.5);
    for t in [ButcherTableau::bogacki_shampine32(), ButcherTableau::dormand_prince54()] {
        for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let (t0, t1) = prob.interval();
            let mut y = prob.exact(t0);
            let name = t.name;
            let mut rk = ExplicitRungeKutta::new(t.clone(), 4);
            let p = AdaptiveParams { atol: tol, rtol: tol, ..Default::default() };
            let st = rk.integrate_adaptive(
                &mut FnSystem(|t, y: &[f64], dy: &mut [f64]| prob.rhs(t, y, dy)),
                &mut y,
                t0,
                t1,
                &p,
                None,
            );
            match st {
                Ok(st) => {
                    let err = y.iter().zip(prob.exact(t1)).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                    s.push_str(&format!(
                        "| {name} | {tol:.0e} | {} | {} | {} | {err:.3e} |\n",
                        st.steps, st.rejected, st.rhs_evaluations
                    ));
                }
                Err(e) => s.push_str(&format!("| {name} | {tol:.0e} | failed: {e} | | | |\n")),
            }
        }
    }
    s
}

const ADVECTION_INTRO: &str = "Linear advection $\\partial_t u + \\nabla\\cdot(\\mathbf a u) = 0$ with \
$\\mathbf a = (1, 0.5, 0.25)$ m/s of $u = 1 + \\tfrac12\\prod_d \\sin(\\pi(x_d - a_d t))$ on $[-1,1]^D$ to $t = 0.5$ s; \
DGSEM on LGL nodes, weak form, upwind surface flux, Carpenter–Kennedy RK4(5) at CFL 0.8 (time step reduced as \
$(h/h_0)^{(N+1)/4-1}$ for $N > 3$ so the time error converges at the spatial order). Errors with over-integration \
($2(N+1)$ Gauss points per direction). Cartesian meshes are periodic; the others carry the exact solution as \
Dirichlet data (upwind: inflow only). *perturbed+refined*: a 4×4 mesh with interior vertices moved randomly by 20 % \
of the edge length, then refined uniformly; *gmsh+refined*: the committed `tests/data/square_h0.5.msh` (Gmsh 4.8, \
Frontal-Delaunay + Blossom recombination, all quads) refined uniformly; *smooth-distorted*: vertices moved by \
$x_d + 0.1\\prod_k \\sin(\\pi x_k)$. Orders are least-squares fits over the levels marked fitted.\n\n\
On the Gmsh hierarchy L1 converges at the design order, L2 near $N + 3/4$ and L∞ near $N$: the error concentrates \
along faces nearly parallel to the characteristics (the hot spot moves with $\\mathbf a$), which refinement keeps. \
This is the sharp estimate of upwind DG on general meshes, $N + 1/2$ in L2 (Johnson & Pitkäranta 1986; Peterson 1991); \
$N + 1$ needs faces bounded away from the flow direction (Richter 1988), as in the Cartesian-derived hierarchies.";

const BURGERS_INTRO: &str = "Burgers' equation $\\partial_t u + \\sum_d \\partial_{x_d}(u^2/2) = s$ with the manufactured \
solution $u = 2 + \\tfrac12\\prod_d\\sin(\\pi x_d - t)$ on periodic $[-1,1]^D$ to $t = 0.5$ s. The source $s$ is \
computed by forward-mode automatic differentiation (num-dual) of the exact solution through the equation's own flux. \
Rusanov surface flux; weak form, and the flux-differencing form with Tadmor's entropy-conservative two-point flux.";

const RK_INTRO: &str = "Fixed-step integration of $y' = y\\cos t$ ($y = e^{\\sin t}$, $t \\in [0, 2]$) and the Kepler \
two-body problem with eccentricity 0.5 over one period (exact solution from Kepler's equation). Max-norm error at the \
final time; the Carpenter–Kennedy scheme runs through its 2N-storage path, the others by tableau. Required: \
least-squares order ≥ p − 0.1.";

fn adams_jobs(_quick: bool) -> Vec<(String, Job)> {
    let mut jobs: Vec<(String, Job)> = Vec::new();
    for k in 1..=5 {
        for mode in [AbmMode::Explicit, AbmMode::Pec, AbmMode::Pece, AbmMode::Iterated(2)] {
            for prob in [TestProblem::Kepler(0.3), TestProblem::ProtheroRobinson(-1.0), TestProblem::ExpSin] {
                jobs.push((
                    format!("k={k} {} {}", mode, prob.name()),
                    Box::new(move || {
                        adams_convergence(k, mode, prob, &adams_steps(k, mode, prob))
                            .map(|r| vec![r])
                            .map_err(|e| e.to_string())
                    }),
                ));
            }
        }
    }
    jobs
}

fn adams_extra() -> String {
    let mut s = String::from(
        "## Real stability intervals\n\nLargest $r$ with every root of the step map inside the unit disc for \
         $h\\lambda \\in [-r, 0]$: from the spectral radius of the step matrix, and (in brackets) by stepping the \
         integrator itself on $y' = -xy$, $h = 1$, for 3000 steps. Published: AB 2, 1, 6/11, 3/10, 90/551; AM (order \
         3–5) 6, 3, 90/49 (Hairer & Wanner, *Solving ODEs II*, §V.1); ABM4 PECE ≈ 1.28. AM of order 1 and 2 is \
         A-stable (∞).\n\n| order | AB | AM | PEC | PECE | P(EC)²E |\n|---:|---:|---:|---:|---:|---:|\n",
    );
    for k in 1..=5 {
        let am = adams_real_stability_interval(k, AdamsScheme::Moulton);
        let am = if am >= 19.9 { "∞".to_string() } else { format!("{am:.4}") };
        let cell = |mode: AbmMode| {
            let scheme =
                if mode == AbmMode::Explicit { AdamsScheme::Bashforth } else { AdamsScheme::PredictorCorrector(mode) };
            format!("{:.4} ({:.4})", adams_real_stability_interval(k, scheme), adams_stepping_stability(k, mode))
        };
        s.push_str(&format!(
            "| {k} | {} | {am} | {} | {} | {} |\n",
            cell(AbmMode::Explicit),
            cell(AbmMode::Pec),
            cell(AbmMode::Pece),
            cell(AbmMode::Iterated(2))
        ));
    }
    s.push_str("\n![Stability regions](adams-order-stability-regions.svg)\n");
    s
}

fn work_extra() -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>) {
    let (mut s, mut rows, mut plots) = work_case(DragRelaxation::default(), "moderate", "work");
    let stiff = DragRelaxation { tau: 2e-9, ..DragRelaxation::default() };
    s.push_str("\n# Stiff case: a 10 nm-class particle\n\n");
    let (s2, r2, p2) = work_case(stiff, "stiff", "work-stiff");
    s.push_str(&s2);
    rows.extend(r2);
    plots.extend(p2);
    (s, rows, plots)
}

fn work_case(prob: DragRelaxation, label: &str, plot: &str) -> (String, Vec<serde_json::Value>, Vec<ExtraPlot>) {
    let pts = ode_work_precision(prob);
    let mut s = format!(
        "Problem: $u(x) = U(1 + \\tfrac12\\sin(2\\pi x/L))$, $U$ = {} m/s, $L$ = {} m, $\\tau$ = {} s, $T$ = {} s \
         (ten relaxation times). Fixed-step runs from $h = 4\\tau$ down; runs that blow up (explicit methods \
         beyond their stability limit) are left out.\n\n\
         ![work-precision](ode-work-precision-{plot}.svg)\n\n## Cheapest setting per error level ({label})\n\n\
         | error ≤ | method | setting | RHS evaluations | wall time (s) |\n|---:|---|---:|---:|---:|\n",
        prob.speed, prob.wavelength, prob.tau, prob.t_end
    );
    let _ = label;
    for (target, method, best) in cheapest_per_error(&pts) {
        match best {
            Some(p) => s.push_str(&format!(
                "| {target:.0e} | {method} | {:.3e} | {} | {:.2e} |\n",
                p.setting, p.rhs_evaluations, p.wall_time
            )),
            None => s.push_str(&format!("| {target:.0e} | {method} | not reached | | |\n")),
        }
    }
    s.push_str("\n## All points\n\n| method | setting | error | RHS evaluations | wall time (s) |\n|---|---:|---:|---:|---:|\n");
    for p in &pts {
        s.push_str(&format!(
            "| {} | {:.3e} | {:.3e} | {} | {:.2e} |\n",
            p.method, p.setting, p.error, p.rhs_evaluations, p.wall_time
        ));
    }
    let rows = pts
        .iter()
        .map(|p| {
            let mut v = serde_json::to_value(p).expect("serialisable");
            v["case"] = serde_json::Value::from(label);
            v["tau"] = serde_json::Value::from(prob.tau);
            v
        })
        .collect();
    (s, rows, vec![ExtraPlot::WorkPrecision(plot.to_string(), pts)])
}

const ADAMS_INTRO: &str = "Fixed-step Adams integration (orders 1–5; AB alone, PEC, PECE, P(EC)²E) of the Kepler \
problem with eccentricity 0.3 over one period, the Prothero–Robinson relaxation $y' = -(y - \\sin t) + \\cos t$ and \
$y' = y\\cos t$; start-up by Dormand–Prince 5(4) steps. Max-norm error at the final time; four step sizes shown, \
least-squares order over the finest three, required ≥ k − 0.1. JSON rows carry `method`, `order`, `mode`.";

const WORK_INTRO: &str = "Work–precision of the integrators on particle-drag relaxation (1 µm-class particle, \
$\\tau$ = 2 µs, in a 300 m/s flow with a 1 mm feature): ABM4 PECE with fixed and variable steps, RK4, \
Dormand–Prince 5(4) and the exponential ETD2 integrator (the stiffness remedy). Error: relative error of the final \
velocity against Dormand–Prince at tolerance 1e-14. Wall times are the best of three on this machine (see \
`docs/performance.md`).";
