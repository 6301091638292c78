//! The `peers` study: kinspray's side of issue #12's comparison with PyFR,
//! on PyFR's own vortex: the order of the scheme on the case, and the wall
//! time to reach $L^2(\rho) \le 10^{-4}$ after one period per degree,
//! on one and two threads.

use crate::drivers::{PYFR_VORTEX_PERIOD, PyfrVortexRun, pyfr_vortex_run};
use crate::study::{Study, StudyOutput, Tier};
use kinspray::dg::NodeSet;
use kinspray::verify::ConvergenceResult;
use std::fmt::Write;

/// The `peers` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct Peers;

impl Study for Peers {
    fn name(&self) -> &'static str {
        "peers"
    }
    fn description(&self) -> &'static str {
        "PyFR's Euler vortex: order at N = 3, time to L2(rho) <= 1e-4 over one period, N = 3-7, 1 and 2 threads"
    }
    fn intro(&self) -> &'static str {
        PEERS_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        peers(tier.is_quick())
    }
}

/// The accuracy a run must reach.
const TARGET: f64 = 1e-4;

/// The same-degree comparison points: degree, elements per
/// direction, PyFR's L2(ρ) there (issue #12).
const PYFR_SAME_DEGREE: [(usize, usize, f64); 2] = [(3, 40, 7.4e-5), (4, 20, 1.3e-4)];

/// Meshes tried per degree, coarsest first, for the time to accuracy (the
/// Lobatto lists start at the comparison points, N = 3 on 40², N = 4
/// on 20²; the Legendre ones lower, the scheme being about one degree more
/// accurate).
fn mesh_ladder(nodes: NodeSet, p: usize) -> &'static [usize] {
    match (nodes, p) {
        (NodeSet::GaussLegendre, 3) => &[24, 28, 32, 36, 40, 48, 56, 64, 72, 80],
        (NodeSet::GaussLegendre, 4) => &[14, 16, 18, 20, 22, 24, 28, 32, 36, 40],
        (NodeSet::GaussLegendre, 5) => &[10, 12, 14, 16, 18, 20, 24, 28],
        (NodeSet::GaussLegendre, 6) => &[8, 10, 12, 14, 16, 18, 20, 22],
        (NodeSet::GaussLegendre, _) => &[6, 8, 10, 12, 14, 16, 18],
        (_, 3) => &[40, 48, 56, 64, 72, 80, 96, 112],
        (_, 4) => &[20, 24, 28, 32, 36, 40, 48],
        (_, 5) => &[12, 14, 16, 18, 20, 24, 28, 32, 36, 40],
        (_, 6) => &[10, 12, 14, 16, 18, 20, 22, 24, 28],
        _ => &[8, 10, 12, 14, 16, 18],
    }
}

fn peers(quick: bool) -> Result<StudyOutput, String> {
    // The order on the case: N = 3 over a short time (one period would take the coarse
    // meshes far out of the asymptotic range), one thread.
    // Pre-asymptotic at these sizes (pairwise orders 3.42 on 16²-64², 3.65 on
    // 64²-128², rising towards 4): the required order says where each tier is.
    let (t_order, levels, required) = if quick { (1.0, vec![16, 32, 64], 3.3) } else { (1.0, vec![32, 64, 128], 3.5) };
    let runs: Vec<PyfrVortexRun> =
        levels.iter().map(|&c| pyfr_vortex_run(NodeSet::GaussLobatto, 3, c, t_order, 1)).collect::<Result<_, _>>()?;
    let order = ConvergenceResult::new(
        "peers",
        "PyFR vortex, t = 1",
        2,
        3,
        "cartesian",
        "L2(rho), not normalised",
        levels.iter().map(|&c| 20.0 / c as f64).collect(),
        runs.iter().map(|r| r.dofs).collect(),
        runs.iter().map(|r| r.error).collect(),
        4.0,
        required,
    );
    let mut md = String::new();
    let mut rows: Vec<serde_json::Value> = Vec::new();
    if !quick {
        let _ = writeln!(
            md,
            "\n## Time to L2(ρ) ≤ 1e-4 after one period (t = 20)\n\nFor each node set and degree the coarsest mesh of its ladder that reaches the target on one thread, then the same run on two threads; wall time of the time integration only. PyFR's figures are the issue's (PyFR 3.1, OpenMP, Gauss–Legendre points, Rusanov; same machine, not re-run here).\n\n| nodes | N | mesh | DOF | L2(ρ) | wall time, 1 thread (s) | 2 threads (s) | speed-up | RHS evaluations |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        let mut comparison = Vec::new();
        for nodes in [NodeSet::GaussLobatto, NodeSet::GaussLegendre] {
            let mut ladder: Vec<PyfrVortexRun> = Vec::new();
            for p in 3..=7 {
                let mut found = None;
                for &cells in mesh_ladder(nodes, p) {
                    let run = pyfr_vortex_run(nodes, p, cells, PYFR_VORTEX_PERIOD, 1)?;
                    rows.push(serde_json::json!({ "kind": "ladder", "run": run }));
                    ladder.push(run.clone());
                    if run.error <= TARGET {
                        found = Some(run);
                        break;
                    }
                }
                match found {
                    Some(one) => {
                        let two = pyfr_vortex_run(nodes, p, one.cells, PYFR_VORTEX_PERIOD, 2)?;
                        let _ = writeln!(
                            md,
                            "| {nodes} | {p} | {c}² | {} | {:.2e} | {:.2} | {:.2} | {:.2} | {} |",
                            one.dofs,
                            one.error,
                            one.wall_time,
                            two.wall_time,
                            one.wall_time / two.wall_time,
                            one.rhs_evaluations,
                            c = one.cells
                        );
                        rows.push(
                            serde_json::json!({ "kind": "time-to-accuracy", "one_thread": one, "two_threads": two }),
                        );
                    }
                    None => {
                        let _ = writeln!(md, "| {nodes} | {p} | not reached on its ladder | | | | | | |");
                    }
                }
            }
            // The same-degree comparison points (on the ladder, or run).
            for (p, cells, pyfr) in PYFR_SAME_DEGREE {
                let error = match ladder.iter().find(|r| (r.degree, r.cells) == (p, cells)) {
                    Some(r) => r.error,
                    None => pyfr_vortex_run(nodes, p, cells, PYFR_VORTEX_PERIOD, 1)?.error,
                };
                comparison.push((nodes, p, cells, error, pyfr));
            }
        }
        let _ = writeln!(
            md,
            "\nPyFR (issue #12): 1.4–1.9 s at N = 4 on 20²; best 2.5–3.0 s at N = 5 on 20² (5.1e-5).\n\n## Same degree, same mesh (t = 20, one thread)\n\n| nodes | N | mesh | kinspray L2(ρ) | PyFR L2(ρ) (issue) | ratio |\n|---|---:|---:|---:|---:|---:|"
        );
        for (nodes, p, cells, error, pyfr) in comparison {
            let _ = writeln!(md, "| {nodes} | {p} | {cells}² | {error:.2e} | {pyfr:.1e} | {:.2} |", error / pyfr);
        }
    }
    Ok(StudyOutput { results: vec![order], extra_markdown: md, json_rows: rows, plots: Vec::new() })
}

const PEERS_INTRO: &str = "Kinspray's side of issue #12's comparison with PyFR, on PyFR's example vortex \
(doubly periodic [-10, 10]^2, γ = 1.4, S = 13.5, M = 0.4, R = 1.5; ρ = (1 − S²M²(γ−1)e^{2f}/(8π²))^{1/(γ−1)}, \
u = S y e^f/(2πR), v = 1 − S x e^f/(2πR), p = ρ^γ/(γM²), f = (1 − x² − y²)/(2R²)), which travels unchanged at \
(0, 1): the error is the un-normalised L2 norm of density, √∫(ρ − ρ_exact)² dA. DGSEM on Gauss–Lobatto and on \
Gauss–Legendre nodes (PyFR's points), weak form, Rusanov flux, Carpenter–Kennedy RK4(5) at Courant number 0.5. First the order at N = 3 over t = 1 on 32²–128² \
on Gauss–Lobatto nodes (required ≥ 3.5 of the expected 4: the pairwise orders still rise, 3.42 on 16²–64², 3.65 on 64²–128², as the \
euler-vortex study's N = 3 hierarchy needs five levels; the quick tier fits 16²–64² against 3.3), then per node set and degree N = 3–7 the coarsest mesh reaching L2(ρ) ≤ 1e-4 after one \
period and its wall time on one and two threads (one run each, this 2-core machine otherwise idle).";
