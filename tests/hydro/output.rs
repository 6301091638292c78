//! VTK output that vtkio reads back, and checkpoints that resume bit for bit.

use super::common::{ball, water_air};
use kinspray::hydro::MixedCellClosure;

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

#[test]
fn vtk_output_holds_every_field_and_reads_back() {
    use vtkio::model::{DataSet, Vtk};
    let dir = std::env::temp_dir().join(format!("kinspray-hydro-vtk-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("disc.vtu");
    let h = ball::<2>(16, 4).unwrap();
    h.write_vtu(&path).unwrap();
    let vtk = Vtk::import(&path).unwrap();
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("not an unstructured grid") };
    let piece = pieces[0].load_piece_data(None).unwrap();
    assert_eq!(piece.cells.types.len(), 256);
    let names: Vec<String> = piece
        .data
        .point
        .iter()
        .map(|a| match a {
            vtkio::model::Attribute::DataArray(d) => d.name.clone(),
            vtkio::model::Attribute::Field { name, .. } => name.clone(),
        })
        .collect();
    for want in ["fraction ideal gas 0", "density ideal gas 1", "density", "pressure", "temperature", "velocity"] {
        assert!(names.iter().any(|n| n == want), "{want} missing from {names:?}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
