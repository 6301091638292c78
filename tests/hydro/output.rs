//! VTK output that vtkio reads back, and checkpoints that resume bit for bit.

use super::common::{ball, water_air};
use kinspray::hydro::{InterfaceReconstruction, MixedCellClosure};

#[test]
fn a_resumed_run_is_bit_identical() {
    let dir = std::env::temp_dir().join(format!("kinspray-hydro-cp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.json");
    let closure = MixedCellClosure::pressure_equilibrium();
    // One run stopping at 100 us and going on to 150 us, and the same in two
    // processes' worth: a checkpoint at 100 us read into a fresh run.
    let mut full = water_air(200, closure, 100e-6).unwrap();
    full.run_to(150e-6).unwrap();
    let first = water_air(200, closure, 100e-6).unwrap();
    first.write_checkpoint(&path, "water-air").unwrap();
    let mut second = water_air(200, closure, 1e-9).unwrap();
    second.resume(&path).unwrap();
    assert_eq!(second.time(), first.time());
    second.run_to(150e-6).unwrap();
    assert_eq!(second.time(), full.time());
    assert_eq!(second.velocity(), full.velocity());
    for k in 0..2 {
        assert_eq!(second.material(k), full.material(k), "material {k}");
    }
    assert_eq!(second.stats().steps, full.stats().steps);
    // A run with other parameters refuses the file.
    let mut other = water_air(100, closure, 1e-9).unwrap();
    assert!(other.resume(&path).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

/// The point-field names of a `.vtu` file, read back by vtkio, and its cell count.
fn vtu_field_names(path: &std::path::Path) -> (Vec<String>, usize) {
    use vtkio::model::{Attribute, DataSet, Vtk};
    let vtk = Vtk::import(path).unwrap();
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("not an unstructured grid") };
    let piece = pieces[0].load_piece_data(None).unwrap();
    let names = piece
        .data
        .point
        .iter()
        .map(|a| match a {
            Attribute::DataArray(d) => d.name.clone(),
            Attribute::Field { name, .. } => name.clone(),
        })
        .collect();
    (names, piece.cells.types.len())
}

#[test]
fn vtk_output_holds_every_field_and_reads_back() {
    let dir = std::env::temp_dir().join(format!("kinspray-hydro-vtk-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("disc.vtu");
    let h = ball::<2>(16, InterfaceReconstruction::Youngs).unwrap();
    h.write_vtu(&path).unwrap();
    let (names, cells) = vtu_field_names(&path);
    assert_eq!(cells, 256);
    for want in ["fraction ideal gas 0", "density ideal gas 1", "density", "pressure", "temperature", "velocity"] {
        assert!(names.iter().any(|n| n == want), "{want} missing from {names:?}");
    }
    // A material with strength adds its equivalent stress, plastic strain and damage.
    let piston = kinspray_verification::drivers::impact::piston::<1>(50, Default::default()).unwrap();
    let path = dir.join("piston.vtu");
    piston.write_vtu(&path).unwrap();
    let (names, _) = vtu_field_names(&path);
    for want in ["equivalent stress piston solid", "plastic strain piston solid", "damage piston solid"] {
        assert!(names.iter().any(|n| n == want), "{want} missing from {names:?}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn tracers_follow_the_flow_and_record_pressure_histories() {
    use kinspray::hydro::{BoxBoundaries, BoxBoundary, CellFill, Geometry, Hydro, HydroGrid, HydroParams};
    // Uniform flow: a tracer moves exactly u t and records the uniform pressure.
    let mut h = ball::<2>(16, InterfaceReconstruction::Youngs).unwrap();
    let t0 = h.time();
    let steps0 = h.stats().steps;
    let k = h.add_tracer([0.5, 0.2]).unwrap();
    h.run_to(t0 + 0.3).unwrap();
    let tr = &h.tracers()[k];
    assert!(
        tr.inside && (tr.position[0] - 0.8).abs() < 1e-9 && (tr.position[1] - 0.5).abs() < 1e-9,
        "{:?}",
        tr.position
    );
    assert_eq!(tr.history.len() as u64, 1 + h.stats().steps - steps0);
    assert!(tr.history.iter().all(|s| (s.pressure - 1.0).abs() < 1e-9 && (s.velocity[0] - 1.0).abs() < 1e-9));
    assert!(h.add_tracer([2.0, 0.5]).is_err());
    // Sod: a tracer on the initial contact moves with the contact (u* = 0.92745,
    // Toro table 4.3) and ends at p* = 0.30313.
    let grid = HydroGrid::<1>::new([0.0], [1.0], [400], Geometry::Planar).unwrap();
    let mut sod = Hydro::new(
        grid,
        vec![super::common::gas(1.4)],
        BoxBoundaries::all(BoxBoundary::Reflecting),
        HydroParams::default(),
    )
    .unwrap();
    sod.fill(|x, c| c[0] = if x[0] < 0.5 { CellFill::full(1.0, 2.5) } else { CellFill::full(0.125, 2.0) }).unwrap();
    sod.add_tracer([0.5]).unwrap();
    sod.run_to(0.2).unwrap();
    let last = sod.tracers()[0].history.last().copied().unwrap();
    assert!((last.position[0] - (0.5 + 0.92745 * 0.2)).abs() < 2.0 / 400.0, "{:?}", last.position);
    assert!((last.pressure / 0.30313 - 1.0).abs() < 0.02, "{}", last.pressure);
}

#[test]
fn the_default_normals_leave_the_serialised_parameters_as_before() {
    use kinspray::hydro::HydroParams;
    // Checkpoint fingerprints hash the serialised parameters: the default
    // (Youngs) must not add a field, ELVIRA must, and both must read back.
    let youngs = serde_json::to_string(&HydroParams::default()).unwrap();
    assert!(!youngs.contains("interface"), "{youngs}");
    let back: HydroParams = serde_json::from_str(&youngs).unwrap();
    assert_eq!(back, HydroParams::default());
    let elvira = HydroParams { interface: InterfaceReconstruction::Elvira, ..Default::default() };
    let text = serde_json::to_string(&elvira).unwrap();
    assert!(text.contains("\"interface\":\"Elvira\""), "{text}");
    assert_eq!(serde_json::from_str::<HydroParams>(&text).unwrap(), elvira);
}
