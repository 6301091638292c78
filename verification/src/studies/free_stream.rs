//! The `free-stream` study: a constant state on perturbed and Gmsh meshes must have a round-off residual.

use crate::drivers::euler_free_stream_residual;
use crate::study::{Study, StudyOutput, Tier, data};
use kinspray::mesh::{CartesianMesh, UnstructuredMesh, read_gmsh};
use serde_json::json;
use std::fmt::Write;

/// The `free-stream` study.
#[derive(Clone, Copy, Debug, Default)]
pub struct FreeStream;

impl Study for FreeStream {
    fn name(&self) -> &'static str {
        "free-stream"
    }
    fn description(&self) -> &'static str {
        "Euler DGSEM, constant state on perturbed and Gmsh meshes in 2-D and 3-D: residual at round-off"
    }
    fn intro(&self) -> &'static str {
        FREE_STREAM_INTRO
    }
    fn run(&self, tier: Tier) -> Result<StudyOutput, String> {
        free_stream(tier.is_quick())
    }
}

/// The free-stream residual must stay at round-off: at most this, relative to the flux-divergence scale.
const FREE_STREAM_TOLERANCE: f64 = 1e-12;

fn free_stream(quick: bool) -> Result<StudyOutput, String> {
    let mut md = String::from(
        "\n## Residual of a constant state\n\nmax |du/dt| relative to (|v| + a) max|u| / h, the largest of the weak and split forms (HLLC) on Gauss–Lobatto nodes and the weak form on Gauss–Legendre nodes, constant supersonic SI state with Dirichlet data on every boundary; required ≤ 1e-12.\n\n| mesh | dim | N | residual | |\n|---|---:|---:|---:|---|\n",
    );
    let mut rows = Vec::new();
    let mut bad = Vec::new();
    let e = |x: kinspray::mesh::MeshError| x.to_string();
    let gmsh2: UnstructuredMesh<2> = read_gmsh(data("square_h0.25.msh")).map_err(e)?;
    let mut pert2 = CartesianMesh::<2>::cube(-1.0, 1.0, 6, false).build().map_err(e)?;
    pert2.perturb(0.2, 11).map_err(e)?;
    let hex3: UnstructuredMesh<3> = read_gmsh(data("box_hex.msh")).map_err(e)?;
    let mut pert3 = CartesianMesh::<3>::cube(-1.0, 1.0, 3, false).build().map_err(e)?;
    pert3.perturb(0.2, 11).map_err(e)?;
    // Degree 0 (finite volume) included: its face vectors come from the linear geometry.
    let degrees: Vec<usize> = if quick { vec![0, 1, 3] } else { (0..=5).collect() };
    let mut record = |name: &str, dim: usize, p: usize, r: Result<f64, kinspray::dg::DgError>| -> Result<(), String> {
        let r = r.map_err(|e| e.to_string())?;
        let ok = r <= FREE_STREAM_TOLERANCE;
        if !ok {
            bad.push(format!("{name} N = {p}: {r:e}"));
        }
        let _ = writeln!(md, "| {name} | {dim} | {p} | {r:.2e} | {} |", if ok { "✅" } else { "❌" });
        rows.push(json!({"mesh": name, "dim": dim, "degree": p, "residual": r}));
        Ok(())
    };
    for &p in &degrees {
        record("gmsh square_h0.25 (quads)", 2, p, euler_free_stream_residual::<2, 4>(&gmsh2, p))?;
        record("perturbed 6x6", 2, p, euler_free_stream_residual::<2, 4>(&pert2, p))?;
        record("gmsh box_hex (hexes)", 3, p, euler_free_stream_residual::<3, 5>(&hex3, p))?;
        record("perturbed 3x3x3", 3, p, euler_free_stream_residual::<3, 5>(&pert3, p))?;
    }
    if !bad.is_empty() {
        return Err(format!("free-stream residual above {FREE_STREAM_TOLERANCE:e}: {}", bad.join("; ")));
    }
    Ok(StudyOutput { results: vec![], extra_markdown: md, json_rows: rows, plots: vec![] })
}

const FREE_STREAM_INTRO: &str = "Free-stream preservation: a constant supersonic SI state must have a zero \
right-hand side to round-off on randomly perturbed and Gmsh unstructured meshes in 2-D and 3-D, weak and \
split form on Gauss–Lobatto nodes and the weak form on Gauss–Legendre nodes, degrees 0–5 (the metric terms \
are computed in conservative curl form, so the discrete metric identities hold; on Gauss–Legendre nodes \
they are those of the Lobatto nodes interpolated, and the face vectors the interpolants of the volume \
terms).";
