//! Meshes and files (issue #11): tangled and truncated Gmsh files say what is
//! wrong, and a non-finite state is never checkpointed.

use kinspray::io::checkpoint::Checkpoint;
use kinspray::mesh::read_gmsh_bytes;

const TWO_QUADS: &str = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 \"wall\"\n2 2 \"fluid\"\n$EndPhysicalNames\n$Entities\n0 1 1 0\n1 0 0 0 2 1 0 1 1 0\n1 0 0 0 2 1 0 1 2 0\n$EndEntities\n$Nodes\n2 6 1 6\n1 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 1 0 2\n5\n6\n2 0 0\n2 1 0\n$EndNodes\n$Elements\n2 8 1 8\n1 1 1 6\n1 1 2\n2 2 5\n3 5 6\n4 6 3\n5 3 4\n6 4 1\n2 1 3 2\n7 1 2 3 4\n8 2 5 6 3\n$EndElements\n";

#[test]
fn gmsh_errors_say_what_is_wrong() {
    assert!(read_gmsh_bytes::<2>(TWO_QUADS.as_bytes()).is_ok());
    // A bow-tie quad (corners 1 3 2 4) was reported as an untagged boundary face.
    let tangled = TWO_QUADS.replace("7 1 2 3 4", "7 1 3 2 4");
    let err = read_gmsh_bytes::<2>(tangled.as_bytes()).unwrap_err().to_string();
    assert!(err.contains("tangled") && err.contains("Gmsh tag 7") && !err.contains("untagged"), "{err}");
    // A truncated file gave mshio's hex dump or "Unknown error occurred".
    for cut in [60, 200, 320, TWO_QUADS.len() - 20] {
        let err = read_gmsh_bytes::<2>(&TWO_QUADS.as_bytes()[..cut]).unwrap_err().to_string();
        assert!(!err.contains("Hex dump") && !err.contains("Unknown error"), "cut {cut}: {err}");
        assert!(!err.contains('\n'), "one line: {err}");
        assert!(err.contains("at line") || err.contains("truncated") || err.contains("no $"), "cut {cut}: {err}");
    }
}

#[test]
fn a_non_finite_state_is_never_checkpointed() {
    let dir = std::env::temp_dir().join(format!("kinspray-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("nan.ckpt");
    let mut cp = Checkpoint {
        label: "x".into(),
        time: 1.0,
        step: 3,
        fingerprint: 7,
        components: 2,
        values: vec![1.0, f64::NAN],
    };
    let err = cp.write(&path).unwrap_err().to_string();
    assert!(err.contains("node 0, component 1") && err.contains("NaN"), "{err}");
    assert!(!path.exists());
    cp.values = vec![1.0, 2.0, 3.0];
    assert!(cp.write(&path).unwrap_err().to_string().contains("whole nodes"));
    cp.values = vec![1.0, 2.0];
    cp.write(&path).unwrap();
    assert_eq!(Checkpoint::read(&path).unwrap().values, vec![1.0, 2.0]);
}
