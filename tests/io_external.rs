//! The exports read by an independent reader: Python's meshio (MSH 4.1, MSH 2.2, VTK legacy, VTU)
//! must see the same points (bit for bit), cell types, connectivity and data. meshio is installed
//! by scripts/setup.sh; when python3 or meshio is missing this test FAILS (it never skips).
//! Triangle files are checked by the small parser in io_formats.rs (meshio cannot read them).

mod io_support;

use io_support::meshes;
use p2mesh::{element_quality, write, Format, Mesh};
use std::path::PathBuf;
use std::process::Command;

/// Reads each file given on the command line with meshio and prints, per file:
/// `file NAME`, `points N x y …` (repr floats, shortest round trip), one `cell TYPE COUNT ids…`
/// per cell block, and `celldata NAME BLOCK values…` / `pointdata NAME values…`.
const SCRIPT: &str = r#"
import sys
import meshio
import numpy
for path in sys.argv[1:]:
    m = meshio.read(path)
    print("file", path)
    pts = m.points
    print("points", len(pts), " ".join(repr(float(v)) for p in pts for v in p[:2]))
    for p in pts:
        assert float(p[2]) == 0.0 if len(p) > 2 else True
    for block in m.cells:
        print("cell", block.type, len(block.data), " ".join(str(int(v)) for row in block.data for v in row))
    for name, blocks in m.cell_data.items():
        for i, values in enumerate(blocks):
            print("celldata", name, i, " ".join(repr(float(v)) for v in numpy.ravel(values)))
    for name, values in m.point_data.items():
        print("pointdata", name, " ".join(repr(float(v)) for v in numpy.ravel(values)))
"#;

#[derive(Debug, Default)]
struct Read {
    points: Vec<f64>,
    cells: Vec<(String, usize, Vec<u64>)>,
    cell_data: Vec<(String, usize, Vec<f64>)>,
    point_data: Vec<(String, Vec<f64>)>,
}

fn run_meshio(paths: &[PathBuf]) -> Vec<Read> {
    let out = Command::new("python3").arg("-c").arg(SCRIPT).args(paths).output().unwrap_or_else(|e| {
        panic!("cannot run python3 ({e}); run scripts/setup.sh to install python3 and meshio")
    });
    let stderr = String::from_utf8_lossy(&out.stderr);
    if stderr.contains("No module named 'meshio'") {
        panic!("python3 has no meshio; run scripts/setup.sh (it runs `pip install meshio`)");
    }
    assert!(out.status.success(), "meshio failed:\n{stderr}");
    let text = String::from_utf8(out.stdout).unwrap();
    let mut files: Vec<Read> = Vec::new();
    for line in text.lines() {
        let mut it = line.split(' ');
        match it.next() {
            Some("file") => files.push(Read::default()),
            Some("points") => {
                let n: usize = it.next().unwrap().parse().unwrap();
                let r = files.last_mut().unwrap();
                r.points = it.filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect();
                assert_eq!(r.points.len(), 2 * n);
            }
            Some("cell") => {
                let ty = it.next().unwrap().to_string();
                let n: usize = it.next().unwrap().parse().unwrap();
                let ids = it.filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect();
                files.last_mut().unwrap().cells.push((ty, n, ids));
            }
            Some("celldata") => {
                let name = it.next().unwrap().to_string();
                let block: usize = it.next().unwrap().parse().unwrap();
                let v = it.filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect();
                files.last_mut().unwrap().cell_data.push((name, block, v));
            }
            Some("pointdata") => {
                let name = it.next().unwrap().to_string();
                let v = it.filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect();
                files.last_mut().unwrap().point_data.push((name, v));
            }
            _ => {}
        }
    }
    assert_eq!(files.len(), paths.len(), "meshio output:\n{text}");
    files
}

fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

fn check(m: &Mesh, format: Format, r: &Read, what: &str) {
    assert_eq!(bits(&r.points), bits(&m.coords), "{what}: points");
    let (tri, line) = if m.order == 2 { ("triangle6", "line3") } else { ("triangle", "line") };
    let tris: Vec<&(String, usize, Vec<u64>)> = r.cells.iter().filter(|c| c.0 == tri).collect();
    assert_eq!(
        tris.len(),
        1,
        "{what}: one {tri} block in {:?}",
        r.cells.iter().map(|c| &c.0).collect::<Vec<_>>()
    );
    assert_eq!(tris[0].1, m.element_count(), "{what}: element count");
    assert_eq!(tris[0].2, m.elements.iter().map(|&v| v as u64).collect::<Vec<_>>(), "{what}: connectivity");
    match format {
        Format::Msh41 | Format::Msh22 => {
            let lines: usize = r.cells.iter().filter(|c| c.0 == line).map(|c| c.1).sum();
            assert_eq!(lines, m.boundary_markers.len(), "{what}: boundary lines");
            assert_eq!(
                r.cells.len(),
                1 + r.cells.iter().filter(|c| c.0 == line).count(),
                "{what}: other cells"
            );
            // The triangles' physical group is the surface "domain", tag 1.
            let block = r.cells.iter().position(|c| c.0 == tri).unwrap();
            let phys =
                r.cell_data.iter().find(|d| d.0 == "gmsh:physical" && d.1 == block).expect("physical tags");
            assert!(phys.2.iter().all(|&t| t == 1.0), "{what}: triangle physical tags");
        }
        _ => {
            assert_eq!(r.cells.len(), 1, "{what}: only element cells");
            let q = r.cell_data.iter().find(|d| d.0 == "quality").expect("quality cell data");
            assert_eq!(bits(&q.2), bits(&element_quality(m)), "{what}: quality");
            let mk = r.point_data.iter().find(|d| d.0 == "marker").expect("marker point data");
            assert_eq!(mk.1, m.node_markers.iter().map(|&v| v as f64).collect::<Vec<_>>(), "{what}: markers");
        }
    }
}

#[test]
fn meshio_reads_every_export() {
    let dir = std::env::temp_dir().join(format!("p2mesh-io-external-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let formats =
        [(Format::Msh41, "msh"), (Format::Msh22, "msh"), (Format::Vtk, "vtk"), (Format::Vtu, "vtu")];
    let mut cases = Vec::new();
    let mut paths = Vec::new();
    for (name, m) in meshes() {
        for (i, &(format, ext)) in formats.iter().enumerate() {
            let path = dir.join(format!("{}-{i}.{ext}", name.replace(' ', "_")));
            std::fs::write(&path, write(&m, format).unwrap()).unwrap();
            paths.push(path);
            cases.push((name, m.clone(), format));
        }
    }
    let read = run_meshio(&paths);
    for ((name, m, format), r) in cases.iter().zip(&read) {
        check(m, *format, r, &format!("{name} {format:?}"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}
