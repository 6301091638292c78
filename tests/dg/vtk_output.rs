//! VTK output: what `Dg::write_vtu` and `PvdSeries` write is read back with
//! vtkio's reader and checked against the solver's nodes and states, and every
//! sub-cell has the orientation of its element (positive area / volume).

use kinspray::dg::{BoundaryConditions, Dg, DgParams, WeakForm};
use kinspray::equations::{ConservationLaw, Euler, Primitive};
use kinspray::gas::IdealGas;
use kinspray::io::vtk::{PointField, PvdSeries, VtkError};
use kinspray::mesh::{CartesianMesh, UnstructuredMesh};
use kinspray::riemann::Hllc;
use std::path::PathBuf;
use vtkio::model::{Attribute, CellType, DataSet, IOBuffer, VertexNumbers, Vtk};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kinspray-vtk-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

struct Grid {
    points: Vec<f64>,
    conn: Vec<u64>,
    offsets: Vec<u64>,
    types: Vec<CellType>,
    point: Vec<(String, Vec<f64>)>,
    element: Vec<f64>,
}

fn floats(b: &IOBuffer) -> Vec<f64> {
    match b {
        IOBuffer::F64(v) => v.clone(),
        IOBuffer::U32(v) => v.iter().map(|&x| x as f64).collect(),
        other => panic!("unexpected buffer {other:?}"),
    }
}

fn read(path: &std::path::Path) -> Grid {
    let vtk = Vtk::import(path).expect("vtkio reads the file back");
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("not an unstructured grid") };
    let piece = pieces.into_iter().next().unwrap().into_loaded_piece_data(None).unwrap();
    let (conn, offsets) = match piece.cells.cell_verts {
        VertexNumbers::XML { connectivity, offsets } => (connectivity, offsets),
        VertexNumbers::Legacy { .. } => panic!("legacy cells in an XML file"),
    };
    let arrays = |a: &[Attribute]| -> Vec<(String, Vec<f64>)> {
        a.iter()
            .map(|x| match x {
                Attribute::DataArray(d) => (d.name.clone(), floats(&d.data)),
                Attribute::Field { name, .. } => panic!("unexpected field {name}"),
            })
            .collect()
    };
    let cell = arrays(&piece.data.cell);
    assert_eq!(cell.len(), 1);
    Grid {
        points: floats(&piece.points),
        conn,
        offsets,
        types: piece.cells.types,
        point: arrays(&piece.data.point),
        element: cell[0].1.clone(),
    }
}

fn state<const D: usize, const NV: usize>(law: &Euler<D>, x: &[f64; D]) -> [f64; NV] {
    law.conservative(&Primitive {
        density: 1.2 + 0.1 * x[0].sin(),
        velocity: std::array::from_fn(|d| 50.0 * (x[d] + 0.3 * d as f64).cos()),
        pressure: 1e5 * (1.0 + 0.05 * x[D - 1].cos()),
    })
}

type EulerDg<const D: usize, const NV: usize> = Dg<D, NV, Euler<D>, Hllc, WeakForm>;

/// An Euler solution of `degree` on `mesh` with its pressure, written to `name` and read back.
fn write_and_read<const D: usize, const NV: usize>(
    mesh: &UnstructuredMesh<D>,
    degree: usize,
    name: &str,
) -> (EulerDg<D, NV>, Vec<[f64; NV]>, Vec<f64>, Grid)
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let params = DgParams { degree, ..Default::default() };
    let dg = Dg::new(mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), params).unwrap();
    let u = dg.project(|x| state::<D, NV>(&law, x));
    let p: Vec<f64> = u.iter().map(|s| law.pressure(s)).collect();
    let path = scratch(name);
    dg.write_vtu(&path, &u, &[PointField { name: "pressure", components: 1, values: &p }]).unwrap();
    let g = read(&path);
    (dg, u, p, g)
}

fn check<const D: usize, const NV: usize>(mesh: &UnstructuredMesh<D>, degree: usize, name: &str) -> Grid
where
    Euler<D>: ConservationLaw<D, NV>,
{
    let law = Euler::<D>::new(IdealGas::AIR);
    let (dg, u, p, g) = write_and_read::<D, NV>(mesh, degree, name);
    // Points: every node, z padded with zeros; arrays: every conserved variable and the extra field, exactly.
    assert_eq!(g.points.len(), 3 * dg.n_nodes());
    for (i, x) in dg.space().node_coordinates().iter().enumerate() {
        for c in 0..3 {
            assert_eq!(g.points[3 * i + c], if c < D { x[c] } else { 0.0 });
        }
    }
    let names: Vec<&str> = g.point.iter().map(|(n, _)| n.as_str()).collect();
    let mut expected: Vec<&str> = law.variable_names().to_vec();
    expected.push("pressure");
    assert_eq!(names, expected);
    for k in 0..NV {
        assert!(g.point[k].1.iter().zip(&u).all(|(a, s)| *a == s[k]), "{}", names[k]);
    }
    assert_eq!(g.point[NV].1, p);
    let cells = if degree == 0 { dg.space().n_elements() } else { dg.space().n_elements() * degree.pow(D as u32) };
    assert_eq!((g.types.len(), g.offsets.len(), g.element.len()), (cells, cells, cells));
    assert_eq!(g.element[cells - 1] as usize, dg.space().n_elements() - 1);
    assert_eq!(*g.offsets.last().unwrap() as usize, g.conn.len());
    g
}

fn corner(g: &Grid, cell: usize, k: usize) -> [f64; 3] {
    let per = g.conn.len() / g.types.len();
    let i = g.conn[cell * per + k] as usize;
    [g.points[3 * i], g.points[3 * i + 1], g.points[3 * i + 2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[test]
fn two_d_solution_reads_back_with_positively_oriented_quads() {
    let mut mesh = CartesianMesh::<2>::new([0.0, 0.0], [2.0, 3.0], [2, 3], [true, true]).build().unwrap();
    mesh.perturb(0.2, 7).unwrap();
    let g = check::<2, 4>(&mesh, 3, "euler-2d.vtu");
    assert!(g.types.iter().all(|t| *t == CellType::Quad));
    for c in 0..g.types.len() {
        let p: Vec<[f64; 3]> = (0..4).map(|k| corner(&g, c, k)).collect();
        let area: f64 = (0..4).map(|k| p[k][0] * p[(k + 1) % 4][1] - p[(k + 1) % 4][0] * p[k][1]).sum::<f64>() / 2.0;
        assert!(area > 0.0, "sub-cell {c} has area {area}");
    }
}

#[test]
fn three_d_solution_reads_back_with_positively_oriented_hexahedra() {
    let mut mesh = CartesianMesh::<3>::cube(0.0, 1.0, 2, true).build().unwrap();
    mesh.perturb(0.15, 11).unwrap();
    let g = check::<3, 5>(&mesh, 2, "euler-3d.vtu");
    assert!(g.types.iter().all(|t| *t == CellType::Hexahedron));
    for c in 0..g.types.len() {
        // VTK hexahedron: base 0-1-2-3 counter-clockwise seen from the top face 4-7.
        let p0 = corner(&g, c, 0);
        let (a, b, h) = (sub(corner(&g, c, 1), p0), sub(corner(&g, c, 3), p0), sub(corner(&g, c, 4), p0));
        let vol = (a[1] * b[2] - a[2] * b[1]) * h[0]
            + (a[2] * b[0] - a[0] * b[2]) * h[1]
            + (a[0] * b[1] - a[1] * b[0]) * h[2];
        assert!(vol > 0.0, "sub-cell {c} has volume {vol}");
    }
}

#[test]
fn one_d_lines_and_degree_zero_vertices() {
    let mesh = CartesianMesh::<1>::new([0.0], [1.0], [5], [true]).build().unwrap();
    let g = check::<1, 3>(&mesh, 4, "euler-1d.vtu");
    assert!(g.types.iter().all(|t| *t == CellType::Line));
    for c in 0..g.types.len() {
        assert!(corner(&g, c, 1)[0] > corner(&g, c, 0)[0]);
    }
}

/// Degree 0 (finite volume): one cell per element on the element's vertices
/// (ParaView shows cells, not points), every corner carrying the element's
/// value; the cells are oriented like the elements. Fails on the old output,
/// which wrote one vertex per element.
#[test]
fn degree_zero_writes_one_cell_per_element() {
    fn run<const D: usize, const NV: usize>(mesh: &UnstructuredMesh<D>, kind: CellType, name: &str)
    where
        Euler<D>: ConservationLaw<D, NV>,
    {
        let (dg, u, p, g) = write_and_read::<D, NV>(mesh, 0, name);
        let m = 1 << D;
        assert_eq!(g.types, vec![kind; mesh.n_elements()]);
        assert_eq!(g.points.len(), 3 * m * mesh.n_elements());
        assert_eq!(g.element, (0..mesh.n_elements()).map(|e| e as f64).collect::<Vec<_>>());
        for e in 0..mesh.n_elements() {
            // The cell's corners are the element's vertices (in some order), its centre the node.
            let verts = mesh.element_vertices(e);
            let cell = &g.conn[e * m..(e + 1) * m];
            let mut centre = [0.0; 3];
            for &c in cell {
                let x = &g.points[3 * c as usize..3 * c as usize + 3];
                assert!(verts.iter().any(|&v| (0..D).all(|d| mesh.vertices()[v][d] == x[d])), "element {e}: {x:?}");
                for d in 0..3 {
                    centre[d] += x[d] / m as f64;
                }
                for k in 0..NV {
                    assert_eq!(g.point[k].1[c as usize], u[e][k]);
                }
                assert_eq!(g.point[NV].1[c as usize], p[e]);
            }
            for d in 0..D {
                assert!((centre[d] - dg.space().node_coordinates()[e][d]).abs() < 1e-12);
            }
        }
        if D == 2 {
            for c in 0..g.types.len() {
                let (a, b, d) = (corner(&g, c, 0), corner(&g, c, 1), corner(&g, c, 3));
                let area = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
                assert!(area > 0.0, "cell {c} has area {area}");
            }
        }
    }
    run::<1, 3>(&CartesianMesh::<1>::new([0.0], [1.0], [4], [true]).build().unwrap(), CellType::Line, "p0-1d.vtu");
    let mut quads = CartesianMesh::<2>::cube(0.0, 1.0, 4, true).build().unwrap();
    quads.perturb(0.2, 7).unwrap();
    run::<2, 4>(&quads, CellType::Quad, "p0-2d.vtu");
    run::<3, 5>(&CartesianMesh::<3>::cube(0.0, 1.0, 2, true).build().unwrap(), CellType::Hexahedron, "p0-3d.vtu");
}

#[test]
fn bad_arguments_are_errors_naming_them() {
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 2, true).build().unwrap();
    let law = Euler::<2>::new(IdealGas::AIR);
    let dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), DgParams::default()).unwrap();
    let u = dg.project(|x| state::<2, 4>(&law, x));
    let short = vec![1.0; 3];
    let err = |r: Result<(), VtkError>| r.unwrap_err().to_string();
    let e = err(dg.write_vtu(&scratch("bad.vtu"), &u, &[PointField { name: "p", components: 1, values: &short }]));
    assert!(e.contains("`fields`") && e.contains("`p` has 3 values"), "{e}");
    let p = vec![1.0; u.len()];
    let e = err(dg.write_vtu(&scratch("bad.vtu"), &u, &[PointField { name: "density", components: 1, values: &p }]));
    assert!(e.contains("distinct"), "{e}");
    assert!(err(dg.write_vtu(&scratch("bad.vtk"), &u, &[])).contains("`path`"));
    // On the space, the variable names must match the number of variables.
    let e = err(dg.space().write_vtu(&scratch("bad.vtu"), &["rho", "m"], &u, &[]));
    assert!(e.contains("`names`") && e.contains("2 names for 4 variables"), "{e}");
    assert!(err(dg.write_vtu(&scratch("bad.vtu"), &u[1..], &[])).contains("`u`"));
    let missing = std::path::Path::new("/nonexistent-kinspray-dir/out.vtu");
    assert!(err(dg.write_vtu(missing, &u, &[])).contains("writing /nonexistent-kinspray-dir/out.vtu"));
}

#[test]
fn pvd_series_lists_every_output_and_rejects_time_going_back() {
    let pvd = scratch("series.pvd");
    let mut series = PvdSeries::new(&pvd).unwrap();
    let mesh = CartesianMesh::<2>::cube(0.0, 1.0, 2, true).build().unwrap();
    let law = Euler::<2>::new(IdealGas::AIR);
    let dg = Dg::new(&mesh, law, Hllc::default(), WeakForm, BoundaryConditions::new(), DgParams::default()).unwrap();
    let u = dg.project(|x| state::<2, 4>(&law, x));
    for (k, t) in [0.0, 1e-3].into_iter().enumerate() {
        let vtu = scratch(&format!("series-{k}.vtu"));
        dg.write_vtu(&vtu, &u, &[]).unwrap();
        series.add(t, &vtu).unwrap();
    }
    let text = std::fs::read_to_string(&pvd).unwrap();
    assert!(text.contains(r#"timestep="0e0" part="0" file="series-0.vtu""#), "{text}");
    assert!(text.contains(r#"timestep="1e-3" part="0" file="series-1.vtu""#), "{text}");
    assert_eq!(series.entries().len(), 2);
    assert!(series.add(5e-4, &scratch("series-2.vtu")).unwrap_err().to_string().contains("`time`"));
    assert!(series.add(f64::NAN, &scratch("series-2.vtu")).is_err());
    assert!(PvdSeries::new(scratch("series.xml")).is_err());
}

/// The derived flow fields go out next to the solution and read back at the nodes.
#[test]
fn flow_fields_are_written_next_to_the_solution() {
    use kinspray::dg::diagnostics::{FLOW_FIELD_NAMES, FlowFields};
    use kinspray::dg::{DgSpace, Extrapolation, Parallelism};
    use kinspray::equations::NavierStokes;
    use kinspray::gas::Sutherland;
    let euler = Euler::<2>::new(IdealGas::AIR);
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1e-3, 1e-3], [2, 2], [false, false]).build().unwrap();
    let space =
        DgSpace::new(&m, kinspray::dg::DgParams { degree: 2, parallelism: Parallelism::Serial, ..Default::default() })
            .unwrap();
    let u: Vec<[f64; 4]> = space.project(|x| state(&euler, x));
    let ns = NavierStokes::<2, _>::new(IdealGas::AIR, 0.72, Sutherland::AIR).unwrap();
    let bcs = BoundaryConditions::new().with_all(space.boundary_tags(), || Extrapolation);
    let ff = FlowFields::compute(&space, &ns, bcs, &u, 0.0, 1e-3).unwrap();
    let path = scratch("flow_fields.vtu");
    let names = ConservationLaw::<2, 4>::variable_names(&euler);
    space.write_vtu(&path, &names, &u, &ff.point_fields()).unwrap();
    let g = read(&path);
    assert_eq!(g.point.len(), 4 + FLOW_FIELD_NAMES.len());
    for name in FLOW_FIELD_NAMES {
        let (_, values) = g.point.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!(values.as_slice(), ff.column(name).unwrap(), "{name}");
    }
}

/// The blending factor goes out as a node field and reads back per element.
#[test]
fn blending_factor_is_an_output_field() {
    use kinspray::dg::Extrapolation;
    use kinspray::dg::shock_capturing::{DensityTimesPressure, HennemannGassner, SubcellBlending};
    let law = Euler::<2>::new(IdealGas::AIR);
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [4, 4], [false, false]).build().unwrap();
    let bcs = BoundaryConditions::new().with_all(m.boundary_tags(), || Extrapolation);
    let vol = SubcellBlending::new(WeakForm, Hllc::default(), HennemannGassner::new(DensityTimesPressure));
    let params = DgParams { degree: 3, ..Default::default() };
    let mut dg = Dg::new(&m, law, Hllc::default(), vol, bcs, params).unwrap();
    let (hi, lo) = (
        law.conservative(&Primitive { density: 1.0, velocity: [0.0, 0.0], pressure: 1e5 }),
        law.conservative(&Primitive { density: 0.125, velocity: [0.0, 0.0], pressure: 1e4 }),
    );
    let u = dg.project(|x| if x[0] < 0.4 { hi } else { lo });
    let mut du = vec![[0.0; 4]; u.len()];
    dg.rhs(&u, 0.0, &mut du).unwrap();
    let alpha = SubcellBlending::<WeakForm, Hllc, DensityTimesPressure>::alpha_per_node(
        dg.space(),
        dg.first_operator().volume_cache(),
    )
    .unwrap();
    let path = scratch("blending.vtu");
    dg.write_vtu(&path, &u, &[PointField { name: "alpha", components: 1, values: &alpha }]).unwrap();
    let g = read(&path);
    let (_, values) = g.point.iter().find(|(n, _)| n == "alpha").expect("alpha written");
    assert_eq!(values, &alpha);
    // The jump at x = 0.4 lies in the second column of elements: flagged at alpha_max, the rest at most half.
    assert!(values.contains(&0.5) && values.contains(&0.0), "{values:?}");
}

/// The artificial viscosity and its sensor go out as node fields and read
/// back; the viscosity is positive near the jump and zero far from it.
#[test]
fn artificial_viscosity_is_an_output_field() {
    use kinspray::dg::ViscousScheme;
    use kinspray::dg::shock_capturing::{ArtificialViscosity, Density, PerssonPeraire};
    let law = Euler::<2>::new(IdealGas::AIR);
    let m = CartesianMesh::<2>::new([0.0, 0.0], [1.0, 1.0], [6, 6], [true, true]).build().unwrap();
    let params = DgParams { degree: 3, ..Default::default() };
    let dg = Dg::new(&m, law, Hllc::default(), WeakForm, BoundaryConditions::<2, 4>::new(), params).unwrap();
    let sensor = PerssonPeraire::new(Density);
    let av = ArtificialViscosity::new(dg.space(), law, sensor, ViscousScheme::Br1, BoundaryConditions::new()).unwrap();
    let (hi, lo) = (
        law.conservative(&Primitive { density: 1.0, velocity: [0.0, 0.0], pressure: 1e5 }),
        law.conservative(&Primitive { density: 0.125, velocity: [0.0, 0.0], pressure: 1e4 }),
    );
    let u = dg.project(|x| if x[0] < 0.4 { hi } else { lo });
    let f = av.fields(dg.space(), &u, 0.0).unwrap();
    let path = scratch("artificial_viscosity.vtu");
    let fields = [
        PointField { name: "artificial viscosity", components: 1, values: &f.viscosity },
        PointField { name: "viscosity sensor", components: 1, values: &f.sensor },
    ];
    dg.write_vtu(&path, &u, &fields).unwrap();
    let g = read(&path);
    for field in &fields {
        let (_, values) = g.point.iter().find(|(n, _)| n == field.name).expect("field written");
        assert_eq!(values, &field.values.to_vec(), "{}", field.name);
    }
    assert!(f.viscosity.iter().any(|&v| v > 0.0) && f.viscosity.contains(&0.0));
}

/// Gauss–Legendre nodes: every element is written on its Gauss–Lobatto
/// points (interpolated), so the sub-cells reach the faces and tile the
/// domain, and a field of the degree is exact at every written point.
#[test]
fn gauss_legendre_elements_are_written_whole() {
    use kinspray::dg::NodeSet;
    let law = Euler::<2>::new(IdealGas::AIR);
    let mut m = CartesianMesh::<2>::cube(0.0, 1.0, 3, false).build().unwrap();
    m.perturb(0.2, 4).unwrap();
    let params = DgParams { degree: 3, nodes: NodeSet::GaussLegendre, ..Default::default() };
    let bcs = BoundaryConditions::<2, 4>::new().with_all(m.boundary_tags(), || kinspray::dg::Extrapolation);
    let dg = Dg::new(&m, law, Hllc::default(), WeakForm, bcs, params).unwrap();
    let f = |x: &[f64; 2]| 1.0 + x[0] - 0.5 * x[1] + 2.0 * x[0] * x[1] * x[1];
    let u = dg.project(|x| law.conservative(&Primitive { density: f(x), velocity: [0.0, 0.0], pressure: 1e5 }));
    let path = scratch("gauss_legendre.vtu");
    dg.write_vtu(&path, &u, &[]).unwrap();
    let g = read(&path);
    assert_eq!(g.points.len(), 3 * dg.n_nodes());
    let pts: Vec<[f64; 2]> = g.points.chunks(3).map(|p| [p[0], p[1]]).collect();
    // The corners of the domain and of every element are written points.
    for corner in [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]] {
        assert!(pts.iter().any(|p| (p[0] - corner[0]).abs() + (p[1] - corner[1]).abs() < 1e-14), "{corner:?}");
    }
    let (_, rho) = &g.point[0];
    for (p, r) in pts.iter().zip(rho) {
        assert!((r - f(p)).abs() < 1e-12, "{p:?}: {r} vs {}", f(p));
    }
    // Sub-cell areas sum to the domain's (no gaps between elements).
    let area: f64 = g
        .offsets
        .iter()
        .scan(0usize, |start, &end| {
            let c: Vec<[f64; 2]> = g.conn[*start..end as usize].iter().map(|&i| pts[i as usize]).collect();
            *start = end as usize;
            let s: f64 = (0..c.len())
                .map(|k| {
                    let (a, b) = (c[k], c[(k + 1) % c.len()]);
                    a[0] * b[1] - a[1] * b[0]
                })
                .sum();
            Some(0.5 * s)
        })
        .sum();
    assert!((area - 1.0).abs() < 1e-12, "area {area}");
}
