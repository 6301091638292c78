//! The `particles-analytic` study: the tracker on flows with known answers
//! and the drag/viscosity sensitivity in the nozzle-and-jet field.

use crate::study::{Extra, ExtraPlot, Study, Tier};
use kinspray::gas::{Keyes, R_AIR, Sutherland, ViscosityLaw};
use kinspray::ode::{AbmParams, StepControl, StiffnessPolicy};
use kinspray::particles::drag::{CunninghamConstants, Epstein};
use kinspray::particles::flow_field::{
    CHANNEL_WALL_TAG, FlowField, GasState, NOZZLE_WALL_TAG, NozzleJet, StagnationFlow, UniformFlow,
};
use kinspray::particles::tracker::{
    DragModel, Outcome, ParticleProps, ParticleStart, TrackerParams, Wall, at_gas_state, inject_on_segment, track,
};
use kinspray::verify::ConvergenceResult;
use serde_json::{Value, json};
use std::fmt::Write;
use std::time::Instant;

/// The `particles-analytic` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct ParticlesAnalytic;

impl Study for ParticlesAnalytic {
    fn name(&self) -> &'static str {
        "particles-analytic"
    }
    fn description(&self) -> &'static str {
        "particle tracker: integrator order, impact efficiency vs theory, drag/viscosity law in the nozzle jet"
    }
    fn intro(&self) -> &'static str {
        PARTICLES_INTRO
    }
    fn extra(&self, _tier: Tier) -> Extra {
        particles_extra()
    }
}

fn air(u: [f64; 2]) -> GasState<2> {
    GasState { density: 1.177, velocity: u, pressure: 101_325.0, temperature: 300.0, viscosity: 1.846e-5 }
}

fn adaptive(tol: f64) -> AbmParams {
    AbmParams::adaptive(tol, tol)
}

/// The aerosol-deposition nozzle (`NozzleJet::aerosol_deposition`, geometry in
/// `docs/theory/particles.md`) with a model jet.
fn ad_nozzle<V: ViscosityLaw>(viscosity: V) -> NozzleJet<V> {
    NozzleJet::aerosol_deposition(viscosity)
}

/// The target: the substrate face 10 mm downstream of the throat, 7.5 mm high
/// (centred on the axis), its 0.4 mm side faces, and the exposed front face of
/// the 29.5 mm backplate (4.2 mm thick) it is mounted on, as in the AD study
/// (`docs/theory/particles.md`). Walls are solid from both sides, so the
/// orientation of these segments only fixes their coordinate axes.
fn target() -> Vec<Wall> {
    let w = |a: [f64; 2], b: [f64; 2], tag: &str| Wall { a, b, tag: tag.into() };
    let (x_s, x_b, h_s, h_b) = (10e-3, 10.4e-3, 3.75e-3, 14.75e-3);
    vec![
        w([x_s, -h_s], [x_s, h_s], "substrate"),
        w([x_b, h_s], [x_s, h_s], "substrate-side"),
        w([x_s, -h_s], [x_b, -h_s], "substrate-side"),
        w([x_b, h_b], [x_b, h_s], "backplate"),
        w([x_b, -h_s], [x_b, -h_b], "backplate"),
    ]
}

/// Outcomes of one nozzle run.
pub struct NozzleRun {
    /// Mean normal impact velocity on the substrate face (m/s).
    pub mean_normal_velocity: f64,
    /// Fractions: substrate face, nozzle or channel wall, other walls, left the
    /// domain box, left the field (past the jet edge), trapped, failed.
    pub fractions: [f64; 7],
    /// Particle-steps.
    pub steps: u64,
    /// Wall time (s).
    pub wall_time: f64,
}

impl NozzleRun {
    /// Fraction of particles hitting the substrate face.
    pub fn hit_fraction(&self) -> f64 {
        self.fractions[0]
    }
}

/// Runs `n` particles of diameter `d` through the AD nozzle and jet (exact, or
/// tabulated on 2048 nodes per side), with the nozzle walls, the substrate and
/// the backplate as surfaces, with adaptive steps at tolerance 1e-6.
fn nozzle_run<V: ViscosityLaw>(viscosity: V, drag: DragModel, d: f64, n: usize, tabulated: bool) -> NozzleRun {
    nozzle_run_with(viscosity, drag, d, n, tabulated, adaptive(1e-6))
}

/// [`nozzle_run`] with the given integrator settings.
fn nozzle_run_with<V: ViscosityLaw>(
    viscosity: V,
    drag: DragModel,
    d: f64,
    n: usize,
    tabulated: bool,
    integrator: AbmParams,
) -> NozzleRun {
    let exact = ad_nozzle(viscosity);
    let mut walls = target();
    walls.extend(exact.walls());
    if tabulated {
        run_through(&exact.tabulate(2048).expect("valid nozzle"), &walls, drag, d, n, integrator)
    } else {
        run_through(&exact, &walls, drag, d, n, integrator)
    }
}

fn run_through<F: FlowField<2>>(
    field: &F,
    walls: &[Wall],
    drag: DragModel,
    d: f64,
    n: usize,
    integrator: AbmParams,
) -> NozzleRun {
    // As in the AD study: 10.6 mm ahead of the throat, in the channel; the first
    // ten evenly spaced from the axis to 25 um off the wall, the rest random.
    let points = inject_on_segment([-10.6e-3, 0.0], [-10.6e-3, 2.45e-3], n, 10.min(n), 2021);
    let starts = at_gas_state(field, &points).expect("injection inside the nozzle");
    let params = TrackerParams {
        drag,
        integrator,
        t_max: 1e-3,
        domain_lower: [-12e-3, -10e-3],
        domain_upper: [12e-3, 10e-3],
        // Half the throat half-height: no adaptive step jumps over the turn into
        // the constriction (fixed steps are the caller's choice).
        max_travel: 0.1e-3,
        ..Default::default()
    };
    let t0 = Instant::now();
    let r = track(field, walls, ParticleProps { diameter: d, density: 3950.0 }, &starts, params).expect("tracking");
    let wall_time = t0.elapsed().as_secs_f64();
    let on_substrate: Vec<f64> = r.impacts.iter().filter(|i| i.tag == "substrate").map(|i| i.normal_velocity).collect();
    let mean_normal_velocity =
        if on_substrate.is_empty() { f64::NAN } else { on_substrate.iter().sum::<f64>() / on_substrate.len() as f64 };
    let mut fractions = [0.0; 7];
    for o in &r.outcomes {
        let k = match o {
            Outcome::Hit { wall } if walls[*wall].tag == "substrate" => 0,
            Outcome::Hit { wall } if walls[*wall].tag == NOZZLE_WALL_TAG || walls[*wall].tag == CHANNEL_WALL_TAG => 1,
            Outcome::Hit { .. } => 2,
            Outcome::LeftDomain => 3,
            Outcome::LeftField { .. } => 4,
            Outcome::Trapped => 5,
            _ => 6,
        };
        fractions[k] += 1.0 / n as f64;
    }
    NozzleRun { mean_normal_velocity, fractions, steps: r.stats.steps, wall_time }
}

fn particles_extra() -> (String, Vec<Value>, Vec<ExtraPlot>) {
    let mut md = String::new();
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    // (a) Observed order of the integrator through the tracker: fixed-step ABM4 PECE,
    // Stokes relaxation in uniform flow, error of the impact velocity.
    let field = UniformFlow { state: air([10.0, 0.0]), gamma: 1.4, r_gas: R_AIR };
    let p = ParticleProps { diameter: 20e-6, density: 2500.0 };
    let tau = p.density * p.diameter * p.diameter / (18.0 * 1.846e-5);
    let walls = vec![Wall { a: [0.05, -1.0], b: [0.05, 1.0], tag: "target".into() }];
    let mut h = vec![];
    let mut err = vec![];
    for k in 0..4 {
        let dt = tau / (10.0 * 2f64.powi(k));
        let params = TrackerParams {
            drag: DragModel::Stokes,
            thermal: None,
            trajectories: None,
            integrator: AbmParams {
                control: StepControl::Fixed { h: dt },
                stiffness: StiffnessPolicy::Ignore,
                ..Default::default()
            },
            t_max: 1.0,
            domain_lower: [-1.0, -1.0],
            domain_upper: [1.0, 1.0],
            max_travel: f64::INFINITY,
        };
        let r = track(
            &field,
            &walls,
            p,
            &[ParticleStart { position: [0.0, 0.0], velocity: [0.0, 0.0], temperature: 300.0 }],
            params,
        )
        .expect("tracking");
        let hit = &r.impacts[0];
        let exact = 10.0 * (1.0 - (-hit.time / tau).exp());
        h.push(dt);
        err.push((hit.normal_velocity - exact).abs() / exact);
    }
    let order = ConvergenceResult::new(
        "particles-analytic",
        "ABM4 PECE through the tracker",
        0,
        4,
        "-",
        "rel. impact velocity",
        h,
        vec![0; 4],
        err,
        4.0,
        3.8,
    );
    let _ = writeln!(
        md,
        "## Integrator order through the tracker\n\nFixed-step ABM4 PECE, Stokes relaxation in uniform flow (U = 10 m/s, tau = {tau:.3e} s) onto a wall at 50 mm; error of the impact velocity against the exact $U(1 - e^{{-t/\\tau}})$ at the located impact time.\n\n{}",
        order.markdown()
    );
    rows.push(serde_json::to_value(&order).expect("serialisable"));
    // (b) Impact efficiency in plane stagnation flow against the theory St_c = 1/4.
    md.push_str("\n## Impact efficiency in plane stagnation flow\n\nu = (a x, -a y), a = 100 /s, Stokes drag; 64 particles started at the gas velocity at y = 10 mm, x in [-50, 50] mm, for 40/a. Theory: every particle hits for St = a tau > 1/4, none below.\n\n| St | hit fraction | theory |\n|---:|---:|---:|\n");
    let strain = 100.0;
    let sf = StagnationFlow { base: air([0.0, 0.0]), strain_rate: strain, gamma: 1.4, r_gas: R_AIR };
    let plate = vec![Wall { a: [-100.0, 0.0], b: [100.0, 0.0], tag: "plate".into() }];
    let mut eff = vec![];
    for st in [0.05, 0.1, 0.15, 0.2, 0.23, 0.245, 0.255, 0.27, 0.3, 0.4, 0.6, 1.0, 2.0] {
        let tau = st / strain;
        let d = (18.0 * 1.846e-5 * tau / 2500.0f64).sqrt();
        let starts = at_gas_state(&sf, &inject_on_segment([-0.05, 0.01], [0.05, 0.01], 64, 64, 1)).expect("inside");
        let params = TrackerParams {
            drag: DragModel::Stokes,
            thermal: None,
            trajectories: None,
            integrator: adaptive(1e-9),
            t_max: 40.0 / strain,
            domain_lower: [-100.0, -1.0],
            domain_upper: [100.0, 1.0],
            max_travel: f64::INFINITY,
        };
        let r = track(&sf, &plate, ParticleProps { diameter: d, density: 2500.0 }, &starts, params).expect("tracking");
        let frac = r.outcomes.iter().filter(|o| matches!(o, Outcome::Hit { .. })).count() as f64 / 64.0;
        let theory = if st > 0.25 { 1.0 } else { 0.0 };
        let _ = writeln!(md, "| {st} | {frac:.3} | {theory} |");
        rows.push(json!({"kind": "impact-efficiency", "stokes_number": st, "hit_fraction": frac, "theory": theory}));
        eff.push((st, frac));
    }
    plots.push(ExtraPlot::Lines {
        stem: "efficiency".into(),
        title: "impact efficiency, plane stagnation flow".into(),
        x: "Stokes number a tau".into(),
        y: "hit fraction".into(),
        series: vec![("tracker".into(), eff)],
    });
    md.push_str("\n![efficiency](particles-analytic-efficiency.svg)\n");
    // (c) Drag and viscosity law in the nozzle-and-jet field.
    md.push_str("\n## Drag law and viscosity law in the nozzle-and-jet field\n\nThe AD slit nozzle (660 mbar, 293 K, throat 0.41 mm, 1.33 mbar chamber) with the model jet (15° half-angle, isentropic expansion to the back pressure), alumina particles (3950 kg/m^3) injected across the channel 10.6 mm ahead of the throat at the gas velocity (10 evenly spaced from the axis to 25 um off the wall, then seeded random), the nozzle walls, the substrate face 10 mm downstream (with its side faces and the backplate) as surfaces. Mean normal impact velocity (m/s) on the substrate face over the particles that reach it, of 256 per size; the model jet has no bow shock, so these are upper estimates.\n\n| d (um) | Henderson/Keyes | Loth/Keyes | Loth/Sutherland | Cunningham/Keyes | Epstein/Keyes |\n|---:|---:|---:|---:|---:|---:|\n");
    let mut series: Vec<(String, Vec<(f64, f64)>)> =
        ["Henderson/Keyes", "Loth/Keyes", "Loth/Sutherland", "Cunningham/Keyes", "Epstein/Keyes"]
            .iter()
            .map(|n| (n.to_string(), vec![]))
            .collect();
    let mut outcome_rows = Vec::new();
    for d_um in [0.25, 0.5, 0.75, 1.0, 2.0] {
        let d = d_um * 1e-6;
        let runs = [
            nozzle_run(Keyes::AIR, DragModel::Henderson, d, 256, false),
            nozzle_run(Keyes::AIR, DragModel::Loth, d, 256, false),
            nozzle_run(Sutherland::AIR, DragModel::Loth, d, 256, false),
            nozzle_run(Keyes::AIR, DragModel::Cunningham(CunninghamConstants::DAVIES), d, 256, false),
            nozzle_run(Keyes::AIR, DragModel::Epstein(Epstein::DIFFUSE), d, 256, false),
        ];
        let vals = runs.each_ref().map(|r| r.mean_normal_velocity);
        let _ = writeln!(md, "| {d_um} | {} |", vals.iter().map(|v| format!("{v:.1}")).collect::<Vec<_>>().join(" | "));
        for (k, v) in vals.iter().enumerate() {
            series[k].1.push((d_um, *v));
            rows.push(json!({"kind": "nozzle-impact", "diameter": d, "model": series[k].0, "mean_normal_velocity": v, "hit_fraction": runs[k].hit_fraction()}));
        }
        let f = runs[1].fractions;
        outcome_rows.push(format!(
            "| {d_um} | {} | {:.1} |",
            f.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(" | "),
            runs[1].mean_normal_velocity
        ));
        rows.push(json!({"kind": "nozzle-outcomes", "diameter": d, "model": "Loth/Keyes", "substrate": f[0], "nozzle_wall": f[1], "other_wall": f[2], "left_domain": f[3], "left_field": f[4], "trapped": f[5], "failed": f[6], "mean_normal_velocity": runs[1].mean_normal_velocity}));
    }
    md.push_str("\n### Where the particles go (Loth/Keyes, 256 per size)\n\nFractions of all particles: the substrate face; the nozzle or channel wall (the field's streamlines follow the converging walls, tan phi = (y/h) h'(x), and particles too heavy to follow the turn into the constriction hit the wall); other walls (substrate sides, backplate); left the domain box; left the field (past the model jet's edge); trapped; failed. Each row sums to 1. The mean normal velocity is over the substrate-face impacts only.\n\n| d (um) | substrate | nozzle wall | other wall | left domain | left field | trapped | failed | mean v_n (m/s) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in &outcome_rows {
        md.push_str(r);
        md.push('\n');
    }
    plots.push(ExtraPlot::Lines {
        stem: "nozzle".into(),
        title: "mean impact velocity, AD nozzle + model jet".into(),
        x: "particle diameter (um)".into(),
        y: "normal impact velocity (m/s)".into(),
        series,
    });
    md.push_str("\n![nozzle](particles-analytic-nozzle.svg)\n");
    // (d) Scale: 2^20 particles, 1 um, Loth drag, Keyes viscosity, on 1 and 2 threads.
    // The tabulated field against the exact one (4096 particles): same statistics to the tolerance.
    let (exact, tab) = (
        nozzle_run(Keyes::AIR, DragModel::Loth, 1e-6, FIXED_STEP_PARTICLES, false),
        nozzle_run(Keyes::AIR, DragModel::Loth, 1e-6, FIXED_STEP_PARTICLES, true),
    );
    let (v_exact, f_exact, v_tab, f_tab) =
        (exact.mean_normal_velocity, exact.hit_fraction(), tab.mean_normal_velocity, tab.hit_fraction());
    md.push_str("\n## Scale: 2^20 particles through the nozzle and jet\n\n1 um alumina, Loth drag, Keyes viscosity, ABM4 PECE at tolerance 1e-6, through the field tabulated on 2048 nodes per side (`NozzleJet::tabulate`; fourth-order table, relative error 1e-11). ");
    let _ = writeln!(
        md,
        "On 4096 particles the exact and the tabulated field give mean impact velocities {v_exact:.4} and {v_tab:.4} m/s and hit fractions {f_exact:.4} and {f_tab:.4}. One run per thread count (wall time on this machine; see docs/performance.md).\n\n| threads | wall time (s) | particle-steps | particle-steps/s | hit fraction |\n|---:|---:|---:|---:|---:|"
    );
    rows.push(json!({"kind": "tabulation", "particles": 4096, "mean_normal_velocity_exact": v_exact, "mean_normal_velocity_tabulated": v_tab, "hit_fraction_exact": f_exact, "hit_fraction_tabulated": f_tab, "particle_steps_tabulated": tab.steps, "wall_time_tabulated": tab.wall_time}));
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
        let run = pool.install(|| nozzle_run(Keyes::AIR, DragModel::Loth, 1e-6, 1 << 20, true));
        let (frac, steps, wall) = (run.hit_fraction(), run.steps, run.wall_time);
        let _ = writeln!(md, "| {threads} | {wall:.1} | {steps} | {:.3e} | {frac:.4} |", steps as f64 / wall);
        rows.push(json!({"kind": "scale", "particles": 1u64 << 20, "threads": threads, "wall_time": wall, "particle_steps": steps, "hit_fraction": frac}));
    }
    // Fixed steps (the tracker's block path, `AdamsFixedBatch`) against the adaptive run above.
    md.push_str("\n### Fixed steps on the same case (4096 particles)\n\nABM4 PECE with a constant step h (`StepControl::Fixed`: the tracker's block path, `AdamsFixedBatch`, constant weights, RK4 start-up) against the adaptive run above (tolerance 1e-6, `max_travel` 0.1 mm). The fixed step must resolve the fastest part of the flight (the throat and jet), so the slow channel takes many more steps than adaptive steps do. Wall time on the default rayon pool.\n\n| steps | particle-steps per particle | wall time (s) | cost per particle-step (s) | mean v_n (m/s) | hit fraction |\n|---|---:|---:|---:|---:|---:|\n");
    let fixed_row = |name: String, run: &NozzleRun, md: &mut String| {
        let per = run.steps as f64 / FIXED_STEP_PARTICLES as f64;
        let cost = run.wall_time / run.steps as f64;
        let _ = writeln!(
            md,
            "| {name} | {per:.0} | {:.2} | {cost:.2e} | {:.4} | {:.4} |",
            run.wall_time,
            run.mean_normal_velocity,
            run.hit_fraction()
        );
    };
    fixed_row("adaptive, tolerance 1e-6".into(), &tab, &mut md);
    for h in [4e-7, 2e-7, 1e-7, 5e-8] {
        let integrator = AbmParams { control: StepControl::Fixed { h }, ..Default::default() };
        let run = nozzle_run_with(Keyes::AIR, DragModel::Loth, 1e-6, FIXED_STEP_PARTICLES, true, integrator);
        fixed_row(format!("fixed, h = {h:.0e} s"), &run, &mut md);
        rows.push(json!({"kind": "fixed-step", "particles": FIXED_STEP_PARTICLES, "h": h, "wall_time": run.wall_time, "particle_steps": run.steps, "mean_normal_velocity": run.mean_normal_velocity, "hit_fraction": run.hit_fraction()}));
    }
    (md, rows, plots)
}

/// Particles of the exact-against-tabulated comparison and of the fixed-step table.
const FIXED_STEP_PARTICLES: usize = 4096;

const PARTICLES_INTRO: &str = "The Lagrangian tracker (ABM4 PECE through `AdamsBatch`, through `AdamsFixedBatch` for fixed steps) on flows with known \
answers, and the sensitivity of impact velocity to the drag and viscosity law in the cheapest (analytic) \
nozzle-and-jet field.";
