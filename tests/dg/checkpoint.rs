//! Checkpoints (`io::checkpoint`): a run split by a checkpoint ends bit for bit
//! where the uninterrupted run does; damaged, truncated or foreign files are
//! errors naming the problem; writes replace the previous file atomically.

use kinspray::dg::{BoundaryConditions, Dg, DgParams, Parallelism, WeakForm};
use kinspray::equations::{Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::io::checkpoint::{Checkpoint, CheckpointError};
use kinspray::mesh::CartesianMesh;
use kinspray::ode::LowStorageRk;
use kinspray::riemann::Hllc;
use std::path::PathBuf;

type EulerDg = Dg<2, 4, Euler<2>, Hllc, WeakForm>;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kinspray-ckpt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn setup(cells: usize) -> (EulerDg, Vec<[f64; 4]>) {
    let law = Euler::<2>::new(IdealGas::AIR);
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, cells, true).build().unwrap();
    let params = DgParams { degree: 3, parallelism: Parallelism::Rayon, ..Default::default() };
    let dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), params).unwrap();
    let u = dg.project(|x| {
        let s = (2.0 * std::f64::consts::PI * (x[0] + x[1])).sin();
        law.conservative(&Primitive {
            density: 1.2 + 0.2 * s,
            velocity: [80.0, -40.0],
            pressure: 1e5 * (1.0 + 0.1 * s),
        })
    });
    (dg, u)
}

#[test]
fn a_resumed_run_ends_bit_for_bit_where_the_uninterrupted_run_does() {
    let (mut dg, u0) = setup(4);
    let dt = dg.max_dt(&u0, 0.0, 0.5).unwrap();
    let n = u0.len() * 4;
    // Uninterrupted: 20 steps.
    let mut y: Vec<f64> = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(n);
    for k in 0..20 {
        rk.step(&mut dg, k as f64 * dt, &mut y, dt, None).unwrap();
    }
    // Interrupted after 8 steps; a new solver and integrator resume from the file.
    let path = scratch("resume.ckpt");
    let mut z: Vec<f64> = u0.as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(n);
    for k in 0..8 {
        rk.step(&mut dg, k as f64 * dt, &mut z, dt, None).unwrap();
    }
    let (u, _) = z.as_chunks::<4>();
    Checkpoint::of_state("euler wave", 8.0 * dt, 8, dg.fingerprint(), u).write(&path).unwrap();
    drop(dg);
    let (mut dg, _) = setup(4);
    let c = Checkpoint::read(&path).unwrap();
    c.expect(dg.fingerprint(), 4, n).unwrap();
    assert_eq!((c.label.as_str(), c.step, c.time), ("euler wave", 8, 8.0 * dt));
    let mut z: Vec<f64> = c.state::<4>().unwrap().as_flattened().to_vec();
    let mut rk = LowStorageRk::carpenter_kennedy_rk45(n);
    for k in c.step as usize..20 {
        rk.step(&mut dg, k as f64 * dt, &mut z, dt, None).unwrap();
    }
    assert!(y.iter().zip(&z).all(|(a, b)| a.to_bits() == b.to_bits()), "resumed run differs");
    assert!(y.iter().zip(u0.as_flattened()).any(|(a, b)| a != b), "the run must have changed the state");
}

#[test]
fn damaged_truncated_and_foreign_files_are_errors() {
    let (dg, u) = setup(3);
    let path = scratch("damage.ckpt");
    let c = Checkpoint::of_state("x", 0.5, 3, dg.fingerprint(), &u);
    c.write(&path).unwrap();
    assert_eq!(Checkpoint::read(&path).unwrap(), c);
    let good = std::fs::read(&path).unwrap();
    let reason = |bytes: &[u8]| {
        std::fs::write(&path, bytes).unwrap();
        match Checkpoint::read(&path).unwrap_err() {
            CheckpointError::Format { reason, .. } => reason,
            other => panic!("{other}"),
        }
    };
    let mut flipped = good.clone();
    let k = good.len() - 100;
    flipped[k] ^= 0x10;
    assert!(reason(&flipped).contains("checksum"));
    assert!(reason(&good[..good.len() - 5]).contains("truncated"));
    assert!(reason(&good[..10]).contains("truncated"));
    assert!(reason(b"not a checkpoint at all").contains("magic"));
    let mut longer = good.clone();
    longer.push(0);
    assert!(reason(&longer).contains("after the checksum"));
    let mut version = good.clone();
    version[8] = 9;
    assert!(reason(&version).contains("version 9"));
    // Another discretisation (finer mesh): the fingerprint differs.
    std::fs::write(&path, &good).unwrap();
    let (other, _) = setup(4);
    let e = Checkpoint::read(&path).unwrap().expect(other.fingerprint(), 4, other.n_nodes() * 4).unwrap_err();
    assert!(matches!(e, CheckpointError::Mismatch { field: "fingerprint", .. }), "{e}");
    assert!(matches!(c.state::<5>(), Err(CheckpointError::Mismatch { field: "components", .. })));
    let missing = Checkpoint::read(&scratch("missing.ckpt")).unwrap_err();
    assert!(matches!(missing, CheckpointError::Io { .. }) && missing.to_string().contains("missing.ckpt"));
    let nan = Checkpoint { time: f64::NAN, ..c.clone() };
    assert!(nan.write(&path).is_err());
}

#[test]
fn writes_replace_the_previous_checkpoint_and_leave_no_temporary_file() {
    let (dg, u) = setup(2);
    let path = scratch("replace.ckpt");
    Checkpoint::of_state("a", 1.0, 1, dg.fingerprint(), &u).write(&path).unwrap();
    Checkpoint::of_state("b", 2.0, 2, dg.fingerprint(), &u).write(&path).unwrap();
    assert_eq!(Checkpoint::read(&path).unwrap().label, "b");
    let dir = path.parent().unwrap();
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| {
            e.file_name().to_string_lossy().contains("replace.ckpt")
                && e.file_name().to_string_lossy().ends_with(".tmp")
        })
        .collect();
    assert!(leftovers.is_empty());
    // A directory that does not exist: an I/O error naming the temporary file's place.
    let bad = std::path::Path::new("/nonexistent-kinspray-dir/run.ckpt");
    assert!(matches!(Checkpoint::of_state("c", 0.0, 0, 0, &u).write(bad), Err(CheckpointError::Io { .. })));
}
